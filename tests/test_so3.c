/*
 * test_so3.c -- the SO(3) maps of src/core/so3.c: exp/log round trip (up to
 * 3.1 rad, and across the small-angle and near-pi branches), the tangent
 * operator T against central differences of exp in the left-spin convention,
 * T^-1 against central differences of log, and T T^-1 = I.
 */
#include <criterion/criterion.h>
#include <math.h>

#include "core/so3.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* deterministic generator (splitmix64), uniform in [0, 1) */
static unsigned long long so3t_state = 0x9e3779b97f4a7c15ULL;
static double so3t_rand(void)
{
  unsigned long long z = (so3t_state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return (double)(z >> 11) * (1.0 / 9007199254740992.0);
}

static void so3t_axis(double n[3])
{
  double r;
  do {
    for (int i = 0; i < 3; i++) n[i] = 2.0 * so3t_rand() - 1.0;
    r = vec3_norm(n);
  } while (r < 0.1 || r > 1.0);
  for (int i = 0; i < 3; i++) n[i] /= r;
}

static double so3t_maxdiff(const double *a, const double *b, int n)
{
  double m = 0.0;
  for (int i = 0; i < n; i++) m = fmax(m, fabs(a[i] - b[i]));
  return m;
}

/* angles that exercise every branch of exp, log, T, T^-1 */
static const double so3t_angles[] = {
  0.0, 1e-12, 1e-8, 3e-5, 9.99e-5, 1.0001e-4, 1e-3, 0.1, 0.5, 1.0, 2.0,
  2.5, 3.0, 3.1
};
#define SO3T_NANG (sizeof so3t_angles / sizeof so3t_angles[0])

Test(so3, skew_is_cross_product)
{
  const double w[3] = { 0.3, -1.2, 2.0 }, v[3] = { -0.7, 0.4, 1.1 };
  double S[9], Sv[3], c[3];
  so3_skew(w, S);
  mat3_vec(S, v, Sv);
  vec3_cross(w, v, c);
  cr_assert_lt(so3t_maxdiff(Sv, c, 3), 1e-15);
}

Test(so3, exp_is_rotation_and_log_round_trip)
{
  double worst = 0.0;
  for (unsigned ia = 0; ia < SO3T_NANG; ia++)
    for (int rep = 0; rep < 20; rep++) {
      double n[3], th[3], R[9], RtR[9], I[9], back[3];
      so3t_axis(n);
      for (int i = 0; i < 3; i++) th[i] = so3t_angles[ia] * n[i];
      so3_exp(th, R);
      mat3_tmul(R, R, RtR);
      mat3_identity(I);
      cr_assert_lt(so3t_maxdiff(RtR, I, 9), 1e-14, "R^T R != I at angle %g", so3t_angles[ia]);
      so3_log(R, back);
      const double e = so3t_maxdiff(back, th, 3) / fmax(1.0, so3t_angles[ia]);
      worst = fmax(worst, e);
      cr_assert_lt(e, 1e-13, "log(exp(theta)) != theta at angle %g: error %g",
                   so3t_angles[ia], e);
    }
  cr_log_info("so3 exp/log round trip: max error %.2e\n", worst);
}

/* exp of the known small-angle limit: exp(theta) ~ I + [theta]x + [theta]x^2/2 */
Test(so3, exp_small_angle_series)
{
  const double th[3] = { 3e-6, -1e-6, 2e-6 };
  double R[9], S[9], S2[9], ref[9];
  so3_exp(th, R);
  so3_skew(th, S);
  mat3_mul(S, S, S2);
  mat3_identity(ref);
  for (int i = 0; i < 9; i++) ref[i] += S[i] + 0.5 * S2[i];
  cr_assert_lt(so3t_maxdiff(R, ref, 9), 1e-17);
}

Test(so3, log_near_pi)
{
  const double d[] = { 1e-2, 1.001e-3, 9.99e-4, 1e-4, 1e-6, 1e-8, 1e-10 };
  double worst = 0.0;
  for (unsigned k = 0; k < sizeof d / sizeof d[0]; k++)
    for (int rep = 0; rep < 20; rep++) {
      double n[3], th[3], R[9], back[3];
      so3t_axis(n);
      const double t = M_PI - d[k];
      for (int i = 0; i < 3; i++) th[i] = t * n[i];
      so3_exp(th, R);
      so3_log(R, back);
      const double e = so3t_maxdiff(back, th, 3);
      worst = fmax(worst, e);
      cr_assert_lt(e, 1e-12, "log near pi (pi - %g): error %g", d[k], e);
    }
  /* exactly pi: either of the two equivalent vectors, with norm pi */
  for (int rep = 0; rep < 20; rep++) {
    double n[3], th[3], R[9], back[3], R2[9];
    so3t_axis(n);
    for (int i = 0; i < 3; i++) th[i] = M_PI * n[i];
    so3_exp(th, R);
    so3_log(R, back);
    cr_assert_lt(fabs(vec3_norm(back) - M_PI), 1e-12);
    so3_exp(back, R2);
    cr_assert_lt(so3t_maxdiff(R, R2, 9), 1e-12);
  }
  cr_log_info("so3 log near pi: max error %.2e\n", worst);
}

/* T: (exp(th + h dth) - exp(th - h dth)) exp(th)^T / 2h = [T dth]x + O(h^2) */
Test(so3, tangent_matches_fd_of_exp)
{
  const double h = 1e-5;
  double worst = 0.0;
  for (unsigned ia = 0; ia < SO3T_NANG; ia++)
    for (int rep = 0; rep < 10; rep++) {
      double n[3], th[3], dth[3], T[9], Tdth[3];
      so3t_axis(n);
      so3t_axis(dth);
      for (int i = 0; i < 3; i++) th[i] = so3t_angles[ia] * n[i];
      so3_tangent(th, T);
      mat3_vec(T, dth, Tdth);
      double tp[3], tm[3], Rp[9], Rm[9], R[9], D[9], W[9], S[9];
      for (int i = 0; i < 3; i++) {
        tp[i] = th[i] + h * dth[i];
        tm[i] = th[i] - h * dth[i];
      }
      so3_exp(tp, Rp);
      so3_exp(tm, Rm);
      so3_exp(th, R);
      for (int i = 0; i < 9; i++) D[i] = (Rp[i] - Rm[i]) / (2.0 * h);
      mat3_mult(D, R, W);  /* W = dR R^T, must be [T dth]x */
      so3_skew(Tdth, S);
      const double e = so3t_maxdiff(W, S, 9);
      worst = fmax(worst, e);
      cr_assert_lt(e, 1e-9, "T vs FD of exp at angle %g: error %g", so3t_angles[ia], e);
    }
  cr_log_info("so3 T vs FD(exp): max error %.2e\n", worst);
}

/* T^-1: (log(exp(h[dw]) R) - log(exp(-h[dw]) R)) / 2h = T^-1(theta) dw */
Test(so3, tangent_inv_matches_fd_of_log)
{
  const double h = 1e-6;
  double worst = 0.0;
  for (unsigned ia = 0; ia < SO3T_NANG; ia++) {
    if (so3t_angles[ia] > 3.05) continue; /* log's derivative blows up at pi */
    for (int rep = 0; rep < 10; rep++) {
      double n[3], th[3], dw[3], R[9], Ti[9], ref[3];
      so3t_axis(n);
      so3t_axis(dw);
      for (int i = 0; i < 3; i++) th[i] = so3t_angles[ia] * n[i];
      so3_exp(th, R);
      so3_tangent_inv(th, Ti);
      mat3_vec(Ti, dw, ref);
      double hw[3], Ep[9], Em[9], Rp[9], Rm[9], lp[3], lm[3], fd[3];
      for (int i = 0; i < 3; i++) hw[i] = h * dw[i];
      so3_exp(hw, Ep);
      for (int i = 0; i < 3; i++) hw[i] = -h * dw[i];
      so3_exp(hw, Em);
      mat3_mul(Ep, R, Rp);
      mat3_mul(Em, R, Rm);
      so3_log(Rp, lp);
      so3_log(Rm, lm);
      for (int i = 0; i < 3; i++) fd[i] = (lp[i] - lm[i]) / (2.0 * h);
      const double e = so3t_maxdiff(fd, ref, 3);
      worst = fmax(worst, e);
      cr_assert_lt(e, 1e-8, "T^-1 vs FD of log at angle %g: error %g", so3t_angles[ia], e);
    }
  }
  cr_log_info("so3 T^-1 vs FD(log): max error %.2e\n", worst);
}

Test(so3, tangent_times_inverse_is_identity)
{
  double worst = 0.0;
  for (unsigned ia = 0; ia < SO3T_NANG; ia++)
    for (int rep = 0; rep < 10; rep++) {
      double n[3], th[3], T[9], Ti[9], P[9], I[9];
      so3t_axis(n);
      for (int i = 0; i < 3; i++) th[i] = so3t_angles[ia] * n[i];
      so3_tangent(th, T);
      so3_tangent_inv(th, Ti);
      mat3_mul(T, Ti, P);
      mat3_identity(I);
      const double e = so3t_maxdiff(P, I, 9);
      worst = fmax(worst, e);
      cr_assert_lt(e, 1e-13, "T T^-1 != I at angle %g: error %g", so3t_angles[ia], e);
    }
  cr_log_info("so3 T T^-1 - I: max error %.2e\n", worst);
}

/* T(theta) theta = theta and the known closed form at a simple point */
Test(so3, tangent_known_values)
{
  const double th[3] = { 0.0, 0.0, M_PI / 2 };
  double T[9], v[3];
  so3_tangent(th, T);
  mat3_vec(T, th, v);
  for (int i = 0; i < 3; i++) cr_assert_lt(fabs(v[i] - th[i]), 1e-15);
  /* about z by t: T_xx = sin t / t, T_yx = (1 - cos t)/t */
  const double t = M_PI / 2;
  cr_assert_lt(fabs(T[0] - sin(t) / t), 1e-15);
  cr_assert_lt(fabs(T[3] - (1.0 - cos(t)) / t), 1e-15);
}
