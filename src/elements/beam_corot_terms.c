/*
 * beam_corot_terms.c -- the pieces of the corotational beam element
 * (beam_corot.c composes them): element frame, local rotations, G^T and P,
 * the internal force and the five terms of the tangent, one function each,
 * in the order and notation of docs/theory.md, "Corotational beam element"
 * (Battini & Pacoste, CMAME 191 (2002) 1755-1789; Battini's thesis, KTH 2002).
 * Everything is in element-frame components (d_l = E^T d) until
 * beam_corot_to_global.  No dynamic memory.
 */
#include "elements/beam_corot_terms.h"

#include <math.h>
#include <string.h>

#include "core/so3.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Local rotations beyond this are outside the formulation. */
#define BEAM_THETA_MAX (0.95 * M_PI)

/* ---- element frame ------------------------------------------------------- */

int beam_corot_frame(const double x1[3], const double x2[3], const double R1[9],
                     const double R2[9], const double T1[9], const double T2[9],
                     beam_corot_kin *k)
{
  const double d[3] = { x2[0] - x1[0], x2[1] - x1[1], x2[2] - x1[2] };
  k->ln = vec3_norm(d);
  if (!(k->ln > 0.0)) return -1;
  const double r1[3] = { d[0] / k->ln, d[1] / k->ln, d[2] / k->ln };

  const double e2ref1[3] = { T1[1], T1[4], T1[7] };  /* T1 [0 1 0]^T */
  const double e2ref2[3] = { T2[1], T2[4], T2[7] };
  double q1[3], q2[3], q[3], c[3], r2[3], r3[3];
  mat3_vec(R1, e2ref1, q1);
  mat3_vec(R2, e2ref2, q2);
  for (int i = 0; i < 3; i++) q[i] = 0.5 * (q1[i] + q2[i]);
  vec3_cross(r1, q, c);
  const double nc = vec3_norm(c), nq = vec3_norm(q);
  if (!(nc > 1e-10 * nq) || !(nc > 0.0)) return -1;
  /* The frame needs q well defined and away from the chord: flag nodal
   * y-axes more than 0.95 pi apart (|q| = cos of half that angle; a twist of
   * pi between the nodes flips the frame) or q within 0.05 rad of the chord
   * (eta = q_1/q_2 blows up). */
  const int ret = (nq < cos(0.5 * BEAM_THETA_MAX) || nc < 0.05 * nq);
  for (int i = 0; i < 3; i++) r3[i] = c[i] / nc;
  vec3_cross(r3, r1, r2);
  for (int i = 0; i < 3; i++) {
    k->Rr[3 * i + 0] = r1[i];
    k->Rr[3 * i + 1] = r2[i];
    k->Rr[3 * i + 2] = r3[i];
  }
  double qb[3];
  mat3_tvec(k->Rr, q, qb);
  mat3_tvec(k->Rr, q1, k->q1b);
  mat3_tvec(k->Rr, q2, k->q2b);
  k->qx = qb[0];
  k->qy = qb[1];  /* = |r1 x q| > 0 */
  return ret;
}

/* ---- local deformations -------------------------------------------------- */

int beam_corot_local_rotations(const double R1[9], const double R2[9], const double T1[9],
                               const double T2[9], beam_corot_kin *k)
{
  double RE[9], Rb[9];
  mat3_mul(R1, T1, RE);
  mat3_tmul(k->Rr, RE, Rb);
  so3_log(Rb, k->th1);
  mat3_mul(R2, T2, RE);
  mat3_tmul(k->Rr, RE, Rb);
  so3_log(Rb, k->th2);
  return vec3_norm(k->th1) > BEAM_THETA_MAX || vec3_norm(k->th2) > BEAM_THETA_MAX;
}

/* ---- variations: G^T (3x12) and P (6x12) ------------------------------- */

void beam_corot_gp(beam_corot_kin *k)
{
  const double qy = k->qy, il = 1.0 / k->ln;
  k->eta = k->qx / qy;
  k->eta11 = k->q1b[0] / qy;
  k->eta12 = k->q1b[1] / qy;
  k->eta21 = k->q2b[0] / qy;
  k->eta22 = k->q2b[1] / qy;

  double (*Gt)[12] = k->Gt;
  memset(k->Gt, 0, sizeof k->Gt);
  Gt[0][2] = k->eta * il;   Gt[0][3] = 0.5 * k->eta12;  Gt[0][4] = -0.5 * k->eta11;
  Gt[0][8] = -k->eta * il;  Gt[0][9] = 0.5 * k->eta22;  Gt[0][10] = -0.5 * k->eta21;
  Gt[1][2] = il;            Gt[1][8] = -il;
  Gt[2][1] = -il;           Gt[2][7] = il;

  for (int r = 0; r < 3; r++)
    for (int j = 0; j < 12; j++) {
      k->P[r][j] = -Gt[r][j];
      k->P[3 + r][j] = -Gt[r][j];
    }
  for (int r = 0; r < 3; r++) {
    k->P[r][3 + r] += 1.0;
    k->P[3 + r][9 + r] += 1.0;
  }
}

int beam_corot_kinematics(const double x1[3], const double x2[3], const double R1[9],
                          const double R2[9], const double T1[9], const double T2[9],
                          beam_corot_kin *k)
{
  int ret = beam_corot_frame(x1, x2, R1, R2, T1, T2, k);
  if (ret < 0) return ret;
  if (beam_corot_local_rotations(R1, R2, T1, T2, k)) ret = 1;
  beam_corot_gp(k);
  return ret;
}

/* ---- internal force: fl12 = r_l N + P^T m -------------------------------- */

void beam_corot_force_local(const beam_corot_kin *k, double N, const double m[6],
                            double Q[12], double fl12[12])
{
  for (int j = 0; j < 12; j++) {
    double acc = 0.0;
    for (int r = 0; r < 6; r++) acc += k->P[r][j] * m[r];
    Q[j] = acc;
    fl12[j] = acc;
  }
  fl12[0] -= N;
  fl12[6] += N;
}

/* ---- tangent terms ------------------------------------------------------- */

/* Kc += P^T M P (M 6x6) */
static void add_pt_m_p(const double P[6][12], const double M[6][6], double Kc[12][12])
{
  double MP[6][12];
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 12; j++) {
      double acc = 0.0;
      for (int r = 0; r < 6; r++) acc += M[i][r] * P[r][j];
      MP[i][j] = acc;
    }
  for (int i = 0; i < 12; i++)
    for (int j = 0; j < 12; j++) {
      double acc = 0.0;
      for (int r = 0; r < 6; r++) acc += P[r][i] * MP[r][j];
      Kc[i][j] += acc;
    }
}

/* (1) B^T Kl B with B = [r_l; Tb P]:
 *   = Kl_uu r r^T + r c^T + c r^T + P^T (Tb^T Kl_tt Tb) P,  c = P^T Tb^T Kl_tu. */
void beam_corot_k_material(const beam_corot_kin *k, const double Kl[49], const double Ti1[9],
                           const double Ti2[9], double Kc[12][12])
{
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
      for (int r = k0; r < k0 + 3; r++) acc += Kl[7 * (1 + i) + 1 + r] * Tb[r][j];
      KT[i][j] = acc;
    }
  for (int i = 0; i < 6; i++) {
    const int k0 = (i < 3) ? 0 : 3;
    double acc = 0.0;
    for (int r = k0; r < k0 + 3; r++) acc += Tb[r][i] * Kl[7 * (1 + r)];
    c6[i] = acc;
    for (int j = 0; j < 6; j++) {
      acc = 0.0;
      for (int r = k0; r < k0 + 3; r++) acc += Tb[r][i] * KT[r][j];
      M6[i][j] = acc;
    }
  }
  add_pt_m_p(k->P, M6, Kc);

  double cP[12];
  for (int j = 0; j < 12; j++) {
    double acc = 0.0;
    for (int r = 0; r < 6; r++) acc += c6[r] * k->P[r][j];
    cP[j] = acc;
  }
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
void beam_corot_kh_block(const double th[3], const double m[3], const double Tinv[9],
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

/* (2) P^T Kh P, Kh = diag(Kh1, Kh2) */
void beam_corot_k_h(const beam_corot_kin *k, const double mbar[6], const double Ti1[9],
                    const double Ti2[9], double Kc[12][12])
{
  double Kh1[9], Kh2[9], M6[6][6] = { { 0 } };
  beam_corot_kh_block(k->th1, mbar, Ti1, Kh1);
  beam_corot_kh_block(k->th2, mbar + 3, Ti2, Kh2);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      M6[i][j] = Kh1[3 * i + j];
      M6[3 + i][3 + j] = Kh2[3 * i + j];
    }
  add_pt_m_p(k->P, M6, Kc);
}

/* (3) D N: D3 = (I - r1 r1^T)/l_n in the (u1,u1), (u2,u2) blocks, -D3 in
 * (u1,u2), (u2,u1); in local components I - e1 e1^T. */
void beam_corot_k_dn(const beam_corot_kin *k, double N, double Kc[12][12])
{
  const double dn = N / k->ln;
  for (int i = 1; i < 3; i++) {
    Kc[i][i] += dn;
    Kc[6 + i][6 + i] += dn;
    Kc[i][6 + i] -= dn;
    Kc[6 + i][i] -= dn;
  }
}

/* (4) -Q~ G^T: the moments Q = P^T m turn with the element frame */
void beam_corot_k_frame(const beam_corot_kin *k, const double Q[12], double Kc[12][12])
{
  const double (*Gt)[12] = k->Gt;
  for (int b = 0; b < 4; b++) {
    const double *Qb = Q + 3 * b;
    for (int j = 0; j < 12; j++) {
      /* row i of [Qb]x times G^T */
      Kc[3 * b + 0][j] -= -Qb[2] * Gt[1][j] + Qb[1] * Gt[2][j];
      Kc[3 * b + 1][j] -= Qb[2] * Gt[0][j] - Qb[0] * Gt[2][j];
      Kc[3 * b + 2][j] -= -Qb[1] * Gt[0][j] + Qb[0] * Gt[1][j];
    }
  }
}

/* (5) - dG (m1 + m2): variation of G at fixed m.  G's coefficients depend on
 * l_n (Battini's E G a r^T term) and on eta, eta11, ... , which change with
 * the nodal spins and the frame: in local components
 *   d q1b = -[q1b]x P_1 d,  d q2b = -[q2b]x P_2 d,  d qb = (d q1b + d q2b)/2. */
void beam_corot_k_dg(const beam_corot_kin *k, const double m[6], double Kc[12][12])
{
  const double (*P)[12] = k->P;
  const double *v1 = k->q1b, *v2 = k->q2b;
  const double qy = k->qy, il = 1.0 / k->ln;
  double gq1[3][12], gq2[3][12], gq[3][12];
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
    const double geta = (gq[0][j] - k->eta * dqy) / qy;
    const double geta11 = (gq1[0][j] - k->eta11 * dqy) / qy;
    const double geta12 = (gq1[1][j] - k->eta12 * dqy) / qy;
    const double geta21 = (gq2[0][j] - k->eta21 * dqy) / qy;
    const double geta22 = (gq2[1][j] - k->eta22 * dqy) / qy;
    const double t2 = sm0 * (geta * il - k->eta * rl * il2) - sm1 * rl * il2;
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

void beam_corot_to_global(const double Rr[9], const double Kc[12][12], double K[144])
{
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
}
