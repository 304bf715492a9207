/*
 * so3.c -- rotations in 3D (see so3.h for the conventions).
 *
 * The coefficient functions of exp, T and T^-1 lose accuracy as the angle goes
 * to zero; below a small angle their Taylor series are used instead.
 */
#include "so3.h"

#include <math.h>

void so3_skew(const double w[3], double S[9])
{
  S[0] = 0.0;   S[1] = -w[2]; S[2] = w[1];
  S[3] = w[2];  S[4] = 0.0;   S[5] = -w[0];
  S[6] = -w[1]; S[7] = w[0];  S[8] = 0.0;
}

/* A = I + a [w]x + b [w]x^2, the form shared by exp, T and T^-1. */
static void so3_series(const double w[3], double a, double b, double A[9])
{
  /* [w]x^2 = w w^T - |w|^2 I written out (a 3x3 product costs 27 multiplications);
   * each entry is summed in the order the product would sum it, so the
   * result is the same to the bit. */
  const double x = w[0], y = w[1], z = w[2];
  const double xy = b * (x * y), xz = b * (x * z), yz = b * (y * z);
  A[0] = 1.0 + b * (-(z * z) - y * y);
  A[4] = 1.0 + b * (-(z * z) - x * x);
  A[8] = 1.0 + b * (-(y * y) - x * x);
  A[1] = -a * z + xy;  A[3] = a * z + xy;
  A[2] = a * y + xz;   A[6] = -a * y + xz;
  A[5] = -a * x + yz;  A[7] = a * x + yz;
}

void so3_exp(const double theta[3], double R[9])
{
  const double t = vec3_norm(theta), t2 = t * t;
  double a, b;
  if (t < 1e-4) {
    a = 1.0 - t2 / 6.0;
    b = 0.5 - t2 / 24.0;
  } else {
    const double sh = sin(0.5 * t);
    a = sin(t) / t;
    b = 2.0 * sh * sh / t2;   /* (1 - cos t)/t^2 without cancellation */
  }
  so3_series(theta, a, b, R);
}

void so3_log(const double R[9], double theta[3])
{
  /* 2 sin(t) * axis = vee(R - R^T) and 2 cos(t) + 1 = trace(R).  The angle
   * comes from atan2 of both, which is accurate to round-off over [0, pi]
   * (acos of the trace alone loses half the digits near 0 and near pi). */
  const double v[3] = { R[7] - R[5], R[2] - R[6], R[3] - R[1] };
  const double s = 0.5 * vec3_norm(v);
  const double c = 0.5 * (R[0] + R[4] + R[8] - 1.0);
  const double t = atan2(s, c);
  if (t < 1e-4) {
    const double f = 0.5 * (1.0 + t * t / 6.0);
    for (int i = 0; i < 3; i++) theta[i] = f * v[i];
    return;
  }
  if (t < 0.75 * M_PI) {
    const double f = 0.5 * t / s;
    for (int i = 0; i < 3; i++) theta[i] = f * v[i];
    return;
  }
  /* Towards pi the antisymmetric part vanishes: take the axis from the
   * symmetric part, (R + R^T)/2 = cos t I + (1 - cos t) n n^T, and its sign
   * from v. */
  const double oc = 1.0 - c;
  int k = 0;
  for (int i = 1; i < 3; i++)
    if (R[4 * i] > R[4 * k]) k = i;
  double n[3];
  n[k] = sqrt(fmax((R[4 * k] - c) / oc, 0.0));
  for (int i = 0; i < 3; i++)
    if (i != k) n[i] = 0.5 * (R[3 * i + k] + R[3 * k + i]) / (oc * n[k]);
  if (vec3_dot(n, v) < 0.0)
    for (int i = 0; i < 3; i++) n[i] = -n[i];
  const double nn = vec3_norm(n);
  for (int i = 0; i < 3; i++) theta[i] = t * n[i] / nn;
}

void so3_tangent(const double theta[3], double T[9])
{
  const double t = vec3_norm(theta), t2 = t * t;
  double a, b;
  if (t < 1e-4) {
    a = 0.5 - t2 / 24.0;
    b = 1.0 / 6.0 - t2 / 120.0;
  } else {
    const double sh = sin(0.5 * t);
    a = 2.0 * sh * sh / t2;   /* (1 - cos t)/t^2 without cancellation */
    b = (t - sin(t)) / (t2 * t);
  }
  so3_series(theta, a, b, T);
}

void so3_tangent_inv(const double theta[3], double Tinv[9])
{
  const double t = vec3_norm(theta), t2 = t * t;
  double b;
  if (t < 1e-4)
    b = 1.0 / 12.0 + t2 / 720.0;
  else
    b = (1.0 - 0.5 * t / tan(0.5 * t)) / t2;
  so3_series(theta, -0.5, b, Tinv);
}
