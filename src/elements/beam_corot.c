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
 * and rotated at the end: K = E K_l E^T block by block.
 *
 * Local 12-vectors are ordered [u1 (0-2), w1 (3-5), u2 (6-8), w2 (9-11)].
 * No dynamic memory: fixed-size arrays on the stack.
 */
#include "elements/beam_corot.h"

#include <math.h>
#include <string.h>

#include "core/so3.h"
#include "elements/beam_local.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Local rotations beyond this are outside the formulation. */
#define BEAM_THETA_MAX (0.95 * M_PI)

/*
 * eta(t) = (1 - (t/2) cot(t/2)) / t^2, the [theta]x^2 coefficient of Ts^-1,
 * and mu(t) = eta'(t) / t (Battini's eta and mu of K_h).  Both suffer severe
 * cancellation at small t (mu's closed form subtracts terms of size 2/t^4 to
 * get 1/360), so a Taylor series is used below t = 0.5 (truncation error
 * there ~1e-15 relative; coefficients checked with sympy).
 */
static void tinv_coefs(double t, double *eta, double *mu)
{
  if (t < 0.5) {
    const double t2 = t * t;
    *eta = 1.0 / 12.0 + t2 * (1.0 / 720.0 + t2 * (1.0 / 30240.0 + t2 * (1.0 / 1209600.0
         + t2 * (1.0 / 47900160.0 + t2 * (691.0 / 1307674368000.0)))));
    *mu = 1.0 / 360.0 + t2 * (1.0 / 7560.0 + t2 * (1.0 / 201600.0 + t2 * (1.0 / 5987520.0
        + t2 * (691.0 / 130767436800.0 + t2 * (1.0 / 6227020800.0)))));
  } else {
    const double h = 0.5 * t, sh = sin(h), cot = cos(h) / sh;
    const double t2 = t * t;
    *eta = (1.0 - h * cot) / t2;
    *mu = -2.0 / (t2 * t2) + cot / (2.0 * t2 * t) + 1.0 / (4.0 * t2 * sh * sh);
  }
}

/*
 * Kh = d(Ts^-T(th) m)/d th * Ts^-1(th), m held fixed (Battini's K_h block):
 *   d(Ts^-T m)/dth = -1/2 [m]x + eta (th m^T - 2 m th^T + (th.m) I)
 *                    + mu ([th]x^2 m) th^T.
 */
static void kh_block(const double th[3], const double m[3], const double Tinv[9],
                     double Kh[9])
{
  double eta, mu, A[9], S[9], th2m[3], tmp[3];
  tinv_coefs(vec3_norm(th), &eta, &mu);
  const double tm = vec3_dot(th, m);
  vec3_cross(th, m, tmp);
  vec3_cross(th, tmp, th2m);  /* [th]x^2 m */
  so3_skew(m, S);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      A[3 * i + j] = -0.5 * S[3 * i + j]
                   + eta * (th[i] * m[j] - 2.0 * m[i] * th[j] + (i == j ? tm : 0.0))
                   + mu * th2m[i] * th[j];
  mat3_mul(A, Tinv, Kh);
}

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
  /* ---- element frame ---------------------------------------------------- */
  double d[3] = { x2[0] - x1[0], x2[1] - x1[1], x2[2] - x1[2] };
  const double ln = vec3_norm(d);
  if (!(ln > 0.0)) return degenerate(ln, f, K, loc);
  const double r1[3] = { d[0] / ln, d[1] / ln, d[2] / ln };

  const double e2ref1[3] = { T1[1], T1[4], T1[7] };  /* T1 [0 1 0]^T */
  const double e2ref2[3] = { T2[1], T2[4], T2[7] };
  double q1[3], q2[3], q[3], c[3], r2[3], r3[3];
  mat3_vec(R1, e2ref1, q1);
  mat3_vec(R2, e2ref2, q2);
  for (int i = 0; i < 3; i++) q[i] = 0.5 * (q1[i] + q2[i]);
  vec3_cross(r1, q, c);
  const double nc = vec3_norm(c), nq = vec3_norm(q);
  if (!(nc > 1e-10 * nq) || !(nc > 0.0)) return degenerate(ln, f, K, loc);
  /* The frame needs q well defined and away from the chord: flag nodal
   * y-axes more than 0.95 pi apart (|q| = cos of half that angle; a twist of
   * pi between the nodes flips the frame) or q within 0.05 rad of the chord
   * (eta = q_1/q_2 blows up). */
  int ret = (nq < cos(0.5 * BEAM_THETA_MAX) || nc < 0.05 * nq);
  for (int i = 0; i < 3; i++) r3[i] = c[i] / nc;
  vec3_cross(r3, r1, r2);
  double Rr[9];
  for (int i = 0; i < 3; i++) {
    Rr[3 * i + 0] = r1[i];
    Rr[3 * i + 1] = r2[i];
    Rr[3 * i + 2] = r3[i];
  }

  /* ---- local rotations and local element --------------------------------- */
  double th1[3], th2[3], RE[9], Rb[9];
  mat3_mul(R1, T1, RE);
  mat3_tmul(Rr, RE, Rb);
  so3_log(Rb, th1);
  mat3_mul(R2, T2, RE);
  mat3_tmul(Rr, RE, Rb);
  so3_log(Rb, th2);
  if (vec3_norm(th1) > BEAM_THETA_MAX || vec3_norm(th2) > BEAM_THETA_MAX) ret = 1;

  const double a[7] = { ln - L0, th1[0], th1[1], th1[2], th2[0], th2[1], th2[2] };
  double fl[7], Kl[49];
  const double a0[7] = { 0.0, cv ? cv->th01[0] : 0.0, cv ? cv->th01[1] : 0.0, cv ? cv->th01[2] : 0.0,
                        cv ? cv->th02[0] : 0.0, cv ? cv->th02[1] : 0.0, cv ? cv->th02[2] : 0.0 };
  const double N = beam_local_eval_ref(s, L0, a, cv ? a0 : NULL, opts, fl, K ? Kl : NULL);

  if (loc) {
    loc->length = ln;
    loc->N = N;
    for (int i = 0; i < 3; i++) {
      loc->theta1[i] = th1[i];
      loc->theta2[i] = th2[i];
    }
  }

  double Ti1[9], Ti2[9], m[6];
  so3_tangent_inv(th1, Ti1);
  so3_tangent_inv(th2, Ti2);
  mat3_tvec(Ti1, fl + 1, m);      /* m_i = Ts^-T(theta_i) m_ibar */
  mat3_tvec(Ti2, fl + 4, m + 3);

  /* ---- G^T (3x12) and P (6x12), local components ---------------------- */
  double qb[3], q1b[3], q2b[3];
  mat3_tvec(Rr, q, qb);
  mat3_tvec(Rr, q1, q1b);
  mat3_tvec(Rr, q2, q2b);
  const double qy = qb[1];        /* = |r1 x q| > 0 */
  const double eta = qb[0] / qy;
  const double eta11 = q1b[0] / qy, eta12 = q1b[1] / qy;
  const double eta21 = q2b[0] / qy, eta22 = q2b[1] / qy;
  const double il = 1.0 / ln;

  double Gt[3][12] = { { 0 } };
  Gt[0][2] = eta * il;   Gt[0][3] = 0.5 * eta12;  Gt[0][4] = -0.5 * eta11;
  Gt[0][8] = -eta * il;  Gt[0][9] = 0.5 * eta22;  Gt[0][10] = -0.5 * eta21;
  Gt[1][2] = il;         Gt[1][8] = -il;
  Gt[2][1] = -il;        Gt[2][7] = il;

  double P[6][12];
  for (int k = 0; k < 3; k++)
    for (int j = 0; j < 12; j++) {
      P[k][j] = -Gt[k][j];
      P[3 + k][j] = -Gt[k][j];
    }
  for (int k = 0; k < 3; k++) {
    P[k][3 + k] += 1.0;
    P[3 + k][9 + k] += 1.0;
  }

  /* ---- internal force: f = E (r_l N + P^T m) ----------------------------- */
  double Qv[12], fl12[12];
  for (int j = 0; j < 12; j++) {
    double acc = 0.0;
    for (int k = 0; k < 6; k++) acc += P[k][j] * m[k];
    Qv[j] = acc;
    fl12[j] = acc;
  }
  fl12[0] -= N;
  fl12[6] += N;
  for (int b = 0; b < 4; b++) mat3_vec(Rr, fl12 + 3 * b, f + 3 * b);

  if (!K) return ret;

  /* ---- tangent in local components ---------------------------------------- */
  double Kc[12][12];

  /* B^T Kl B + P^T Kh P with B = [r_l; Tb P], Tb = diag(Ts^-1(theta_1),
   * Ts^-1(theta_2)) and Kh the variation of Ts^-T at fixed local moments:
   *   = Kl_uu r r^T + r c^T + c r^T + P^T M P,
   *   c = P^T Tb^T Kl_tu,  M = Tb^T Kl_tt Tb + Kh   (6x6). */
  double Kh1[9], Kh2[9];
  kh_block(th1, fl + 1, Ti1, Kh1);
  kh_block(th2, fl + 4, Ti2, Kh2);
  double Tb[6][6] = { { 0 } };
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      Tb[i][j] = Ti1[3 * i + j];
      Tb[3 + i][3 + j] = Ti2[3 * i + j];
    }
  double KT[6][6], M6[6][6], c6[6];
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++) {
      double acc = 0.0; /* Tb is block diagonal */
      const int k0 = (j < 3) ? 0 : 3;
      for (int k = k0; k < k0 + 3; k++) acc += Kl[7 * (1 + i) + 1 + k] * Tb[k][j];
      KT[i][j] = acc;
    }
  for (int i = 0; i < 6; i++) {
    const int k0 = (i < 3) ? 0 : 3;
    double acc = 0.0;
    for (int k = k0; k < k0 + 3; k++) acc += Tb[k][i] * Kl[7 * (1 + k)];
    c6[i] = acc;
    for (int j = 0; j < 6; j++) {
      acc = 0.0;
      for (int k = k0; k < k0 + 3; k++) acc += Tb[k][i] * KT[k][j];
      M6[i][j] = acc;
    }
  }
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      M6[i][j] += Kh1[3 * i + j];
      M6[3 + i][3 + j] += Kh2[3 * i + j];
    }
  double MP[6][12], cP[12];
  for (int j = 0; j < 12; j++) {
    double acc = 0.0;
    for (int k = 0; k < 6; k++) acc += c6[k] * P[k][j];
    cP[j] = acc;
    for (int i = 0; i < 6; i++) {
      acc = 0.0;
      for (int k = 0; k < 6; k++) acc += M6[i][k] * P[k][j];
      MP[i][j] = acc;
    }
  }
  for (int i = 0; i < 12; i++)
    for (int j = 0; j < 12; j++) {
      double acc = 0.0;
      for (int k = 0; k < 6; k++) acc += P[k][i] * MP[k][j];
      Kc[i][j] = acc;
    }
  {
    const double kuu = Kl[0];
    const int ir[2] = { 0, 6 };
    const double rv[2] = { -1.0, 1.0 };
    for (int a = 0; a < 2; a++) {
      for (int j = 0; j < 12; j++) {
        Kc[ir[a]][j] += rv[a] * cP[j];
        Kc[j][ir[a]] += cP[j] * rv[a];
      }
      for (int b = 0; b < 2; b++) Kc[ir[a]][ir[b]] += kuu * rv[a] * rv[b];
    }
  }

  /* + D N: the axial force turns with the chord, D3 = (I - r1 r1^T)/l_n */
  if (!(opts & BEAM_OPT_NO_DN)) {
    const double dn = N * il;
    for (int i = 1; i < 3; i++) {
      Kc[i][i] += dn;
      Kc[6 + i][6 + i] += dn;
      Kc[i][6 + i] -= dn;
      Kc[6 + i][i] -= dn;
    }
  }

  /* - Qx G^T: the moments P^T m turn with the element frame */
  for (int b = 0; b < 4; b++) {
    const double *Qb = Qv + 3 * b;
    for (int j = 0; j < 12; j++) {
      /* row i of [Qb]x times G^T */
      Kc[3 * b + 0][j] -= -Qb[2] * Gt[1][j] + Qb[1] * Gt[2][j];
      Kc[3 * b + 1][j] -= Qb[2] * Gt[0][j] - Qb[0] * Gt[2][j];
      Kc[3 * b + 2][j] -= -Qb[1] * Gt[0][j] + Qb[0] * Gt[1][j];
    }
  }

  /* - dG (m1 + m2): variation of G at fixed m.  G's coefficients depend on
   * l_n (Battini's E G a r^T term) and on eta, eta11, ... , which change with
   * the nodal spins and the frame: in local components
   *   d q1b = -[q1b]x P_1 d,  d q2b = -[q2b]x P_2 d,  d qb = (d q1b + d q2b)/2. */
  {
    double gq1[3][12], gq2[3][12], gq[3][12];
    const double *v1 = q1b, *v2 = q2b;
    for (int j = 0; j < 12; j++) {
      /* -[v]x p = p x v, p = column j of P_1 (resp. P_2) */
      const double p0 = P[0][j], p1 = P[1][j], p2 = P[2][j];
      gq1[0][j] = p1 * v1[2] - p2 * v1[1];
      gq1[1][j] = p2 * v1[0] - p0 * v1[2];
      gq1[2][j] = p0 * v1[1] - p1 * v1[0];
      const double s0 = P[3][j], s1 = P[4][j], s2 = P[5][j];
      gq2[0][j] = s1 * v2[2] - s2 * v2[1];
      gq2[1][j] = s2 * v2[0] - s0 * v2[2];
      gq2[2][j] = s0 * v2[1] - s1 * v2[0];
      for (int i = 0; i < 3; i++) gq[i][j] = 0.5 * (gq1[i][j] + gq2[i][j]);
    }
    const double sm0 = m[0] + m[3], sm1 = m[1] + m[4], sm2 = m[2] + m[5];
    const double il2 = il * il;
    for (int j = 0; j < 12; j++) {
      const double rl = (j == 0) ? -1.0 : (j == 6) ? 1.0 : 0.0;
      const double dqy = gq[1][j];
      const double geta = (gq[0][j] - eta * dqy) / qy;
      const double geta11 = (gq1[0][j] - eta11 * dqy) / qy;
      const double geta12 = (gq1[1][j] - eta12 * dqy) / qy;
      const double geta21 = (gq2[0][j] - eta21 * dqy) / qy;
      const double geta22 = (gq2[1][j] - eta22 * dqy) / qy;
      const double t2 = sm0 * (geta * il - eta * rl * il2) - sm1 * rl * il2;
      Kc[2][j] -= t2;
      Kc[8][j] += t2;
      Kc[1][j] -= sm2 * rl * il2;
      Kc[7][j] += sm2 * rl * il2;
      Kc[3][j] -= 0.5 * sm0 * geta12;
      Kc[4][j] += 0.5 * sm0 * geta11;
      Kc[9][j] -= 0.5 * sm0 * geta22;
      Kc[10][j] += 0.5 * sm0 * geta21;
    }
  }

  /* ---- K = E Kc E^T, block by block --------------------------------------- */
  for (int bi = 0; bi < 4; bi++)
    for (int bj = 0; bj < 4; bj++) {
      double A[9], RA[9], RAR[9];
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) A[3 * i + j] = Kc[3 * bi + i][3 * bj + j];
      mat3_mul(Rr, A, RA);
      mat3_mult(RA, Rr, RAR);
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) K[12 * (3 * bi + i) + 3 * bj + j] = RAR[3 * i + j];
    }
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
