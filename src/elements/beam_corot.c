/*
 * beam_corot.c -- the 3D corotational Euler-Bernoulli beam element
 * (Battini & Pacoste, CMAME 191 (2002) 1755-1789; Battini's thesis, KTH 2002;
 * Crisfield vol. 2 ch. 17).  Equations, notation and signs: docs/theory.md,
 * section "Corotational beam element".
 *
 * Outline.  Element frame R_r = [r1 r2 r3] from the chord and the mean q of
 * the nodal y-axes; local rotations theta_i = log(R_r^T R_i E0); local
 * elongation u = l_n - L0; the local element (beam_local.c) gives the local
 * forces fl = [N, m1bar, m2bar] and Kl.  With d = [du1 dw1 du2 dw2] (spins),
 *   du = r d,  dtheta_i = Ts^-1(theta_i) (P E^T d)_i,  B = [r; Ts^-1 P E^T],
 *   f  = B^T fl = r^T N + E P^T m,       m_i = Ts^-T(theta_i) m_ibar,
 *   K  = B^T Kl B + E P^T Kh P E^T + D N - E Qx G^T E^T + E dG,
 * where the last term is the full variation of G (its 1/l_n factors, which is
 * Battini's E G a r^T, and its eta coefficients, which turn with the nodes).
 * Everything is assembled in the element frame (local components, d_l = E^T d)
 * and rotated at the end: K = E K_l E^T block by block.  Each step and each
 * tangent term is one function of beam_corot_terms.c; this file composes them
 * and builds the curved reference.
 *
 * Local 12-vectors are ordered [u1 (0-2), w1 (3-5), u2 (6-8), w2 (9-11)].
 * No dynamic memory: fixed-size arrays on the stack.
 */
#include "elements/beam_corot.h"

#include <math.h>
#include <string.h>

#include "core/so3.h"
#include "elements/beam_corot_terms.h"
#include "elements/beam_local.h"

static int degenerate(double ln, double f[12], double *K, beam_corot_local *loc)
{
  memset(f, 0, 12 * sizeof(double));
  if (K) memset(K, 0, 144 * sizeof(double));
  if (loc) {
    memset(loc, 0, sizeof(*loc));
    loc->length = ln;
  }
  return 1;
}

int beam_corot_eval_opt(const beam_section *s, double L0, const double E0[9],
                        const double x1[3], const double x2[3],
                        const double R1[9], const double R2[9],
                        const beam_curvature *cv, int opts,
                        double f[12], double *K, beam_corot_local *loc)
{
  /* the nodes' reference triads as this element sees them */
  const double *T1 = cv ? cv->T1 : E0, *T2 = cv ? cv->T2 : E0;
  beam_corot_kin k;
  const int ret = beam_corot_kinematics(x1, x2, R1, R2, T1, T2, &k);
  if (ret < 0) return degenerate(k.ln, f, K, loc);

  /* local element: a = [u, theta1, theta2] about the reference a0 */
  const double a[7] = { k.ln - L0, k.th1[0], k.th1[1], k.th1[2], k.th2[0], k.th2[1], k.th2[2] };
  const double a0[7] = { 0.0, cv ? cv->th01[0] : 0.0, cv ? cv->th01[1] : 0.0, cv ? cv->th01[2] : 0.0,
                        cv ? cv->th02[0] : 0.0, cv ? cv->th02[1] : 0.0, cv ? cv->th02[2] : 0.0 };
  double fl[7], Kl[49];
  const double N = beam_local_eval_ref(s, L0, a, cv ? a0 : NULL, opts, fl, K ? Kl : NULL);
  if (loc) {
    loc->length = k.ln;
    loc->N = N;
    memcpy(loc->theta1, k.th1, sizeof loc->theta1);
    memcpy(loc->theta2, k.th2, sizeof loc->theta2);
  }

  /* internal force f = E (r_l N + P^T m), m_i = Ts^-T(theta_i) m_ibar */
  double Ti1[9], Ti2[9], m[6], Q[12], fl12[12];
  so3_tangent_inv(k.th1, Ti1);
  so3_tangent_inv(k.th2, Ti2);
  mat3_tvec(Ti1, fl + 1, m);
  mat3_tvec(Ti2, fl + 4, m + 3);
  beam_corot_force_local(&k, N, m, Q, fl12);
  for (int b = 0; b < 4; b++) mat3_vec(k.Rr, fl12 + 3 * b, f + 3 * b);
  if (!K) return ret;

  /* tangent: the five terms of docs/theory.md, then K = E Kc E^T */
  double Kc[12][12] = { { 0 } };
  beam_corot_k_material(&k, Kl, Ti1, Ti2, Kc);          /* (1) B^T K_l B   */
  beam_corot_k_h(&k, fl + 1, Ti1, Ti2, Kc);              /* (2) P^T K_h P   */
  if (!(opts & BEAM_OPT_NO_DN)) beam_corot_k_dn(&k, N, Kc); /* (3) D N     */
  beam_corot_k_frame(&k, Q, Kc);                         /* (4) -Q~ G^T     */
  beam_corot_k_dg(&k, m, Kc);                            /* (5) -dG (m1+m2) */
  beam_corot_to_global(k.Rr, Kc, K);
  return ret;
}

int beam_corot_eval(const beam_section *s, double L0, const double E0[9],
                    const double x1[3], const double x2[3],
                    const double R1[9], const double R2[9],
                    double f[12], double *K, beam_corot_local *loc)
{
  return beam_corot_eval_opt(s, L0, E0, x1, x2, R1, R2, NULL, 0, f, K, loc);
}

int beam_corot_eval_curved(const beam_section *s, double L0, const double E0[9],
                           const beam_curvature *cv,
                           const double x1[3], const double x2[3],
                           const double R1[9], const double R2[9],
                           double f[12], double *K, beam_corot_local *loc)
{
  return beam_corot_eval_opt(s, L0, E0, x1, x2, R1, R2, cv, 0, f, K, loc);
}

/* The smallest rotation taking the unit vector a to the unit vector b. */
static void rotation_between(const double a[3], const double b[3], double R[9])
{
  double w[3];
  vec3_cross(a, b, w);
  const double sn = vec3_norm(w), ang = atan2(sn, vec3_dot(a, b));
  if (sn > 0.0)
    for (int i = 0; i < 3; i++) w[i] *= ang / sn;
  so3_exp(w, R);
}

int beam_curvature_init(beam_curvature *cv, const double E0[9], const double X1[3],
                        const double X2[3], const double t1[3], const double t2[3])
{
  const double e1[3] = { E0[0], E0[3], E0[6] };
  double C[9];
  rotation_between(e1, t1, C);
  mat3_mul(C, E0, cv->T1);
  rotation_between(e1, t2, C);
  mat3_mul(C, E0, cv->T2);
  memset(cv->th01, 0, sizeof cv->th01);
  memset(cv->th02, 0, sizeof cv->th02);
  /* the reference local rotations are whatever the element's own kinematics
   * read in the reference configuration (R = I) */
  const beam_section unit = { 1.0, 1.0, 1.0, 1.0 };
  double I[9], f[12], dx[3];
  beam_corot_local loc;
  mat3_identity(I);
  for (int i = 0; i < 3; i++) dx[i] = X2[i] - X1[i];
  const int rc = beam_corot_eval_opt(&unit, vec3_norm(dx), E0, X1, X2, I, I, cv, 0, f, NULL, &loc);
  memcpy(cv->th01, loc.theta1, sizeof cv->th01);
  memcpy(cv->th02, loc.theta2, sizeof cv->th02);
  return rc;
}
