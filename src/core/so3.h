/*
 * so3.h -- rotations in 3D: skew matrices, the exponential and logarithm of
 * SO(3), and the tangent operator of the exponential map.
 *
 * Conventions used throughout gallop:
 *   - 3x3 matrices are double[9], row-major: A[3*i + j] = A_ij.
 *   - A rotation vector theta (|theta| = angle, theta/|theta| = axis) maps to
 *     R = exp([theta]x) by Rodrigues' formula.
 *   - Spin variations: a variation of a rotation is written delta R = [dw]x R
 *     (dw is the spatial, i.e. left, spin).  For R = exp([theta]x) one has
 *     dw = T(theta) dtheta with T the tangent operator below.
 */
#ifndef GALLOP_SO3_H
#define GALLOP_SO3_H

#include <math.h>

/* S = [w]x, the skew matrix with S v = w x v. */
void so3_skew(const double w[3], double S[9]);

/* R = exp([theta]x). Accurate for small and large angles. */
void so3_exp(const double theta[3], double R[9]);

/* theta = log(R), |theta| in [0, pi]. R must be a rotation matrix. */
void so3_log(const double R[9], double theta[3]);

/* T(theta) with dw = T(theta) dtheta:
 * T = I + (1 - cos t)/t^2 [theta]x + (t - sin t)/t^3 [theta]x^2. */
void so3_tangent(const double theta[3], double T[9]);

/* Tinv = T(theta)^-1 = I - 1/2 [theta]x + (1 - (t/2) cot(t/2))/t^2 [theta]x^2. */
void so3_tangent_inv(const double theta[3], double Tinv[9]);

/* Small dense helpers (row-major).  Inline: the elements call them a few
 * hundred times per residual, and out of line their call overhead was 10 %
 * of a residual (perf, docs/performance.md).  No argument may alias the
 * output. */
static inline void mat3_mul(const double A[9], const double B[9], double C[9])   /* C = A B   */
{
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      C[3 * i + j] = A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j] + A[3 * i + 2] * B[6 + j];
}

static inline void mat3_tmul(const double A[9], const double B[9], double C[9])  /* C = A^T B */
{
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      C[3 * i + j] = A[i] * B[j] + A[3 + i] * B[3 + j] + A[6 + i] * B[6 + j];
}

static inline void mat3_mult(const double A[9], const double B[9], double C[9])  /* C = A B^T */
{
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      C[3 * i + j] = A[3 * i] * B[3 * j] + A[3 * i + 1] * B[3 * j + 1] + A[3 * i + 2] * B[3 * j + 2];
}

static inline void mat3_vec(const double A[9], const double v[3], double w[3])   /* w = A v   */
{
  for (int i = 0; i < 3; i++) w[i] = A[3 * i] * v[0] + A[3 * i + 1] * v[1] + A[3 * i + 2] * v[2];
}

static inline void mat3_tvec(const double A[9], const double v[3], double w[3])  /* w = A^T v */
{
  for (int i = 0; i < 3; i++) w[i] = A[i] * v[0] + A[3 + i] * v[1] + A[6 + i] * v[2];
}

static inline void mat3_identity(double A[9])
{
  for (int i = 0; i < 9; i++) A[i] = (i % 4 == 0) ? 1.0 : 0.0;
}

static inline void vec3_cross(const double a[3], const double b[3], double c[3]) /* c = a x b */
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

static inline double vec3_dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static inline double vec3_norm(const double a[3])
{
  return sqrt(vec3_dot(a, a));
}

#endif
