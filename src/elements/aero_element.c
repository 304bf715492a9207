/*
 * aero_element.c -- the three-node quasi-steady aerodynamic element (see
 * aero_element.h and docs/theory-aero.md for the equations).
 *
 * Per Gauss point s (reference coordinate in [-1, 1]):
 *   N  = [s(s-1)/2, 1-s^2, s(s+1)/2],   N' = [s-1/2, -2s, s+1/2]
 *   x' = sum N_i' x_i,  J = |x'|,  t = x'/J,  P = I - t t^T
 *   U  = W e - sum N_i v_i,   U_n = P U,   n = |U_n|
 *   a~ = sum N_i R_i A0_i,    a = P a~ / |P a~|
 *   alpha = atan2(t . (a x U_n), a . U_n)      (from a to U_n, about +t)
 *   f = q n (C_D U_n + C_L t x U_n),   m = q D n^2 C_M t,   q = rho D / 2
 * and the nodal loads F_i = sum_g w_g |X0'(s_g)| N_i(s_g) f_g (same for M_i).
 *
 * The tangents are exact: the Gauss-point kernel returns the derivatives of f
 * and m with respect to x'(s), a~(s) and U(s); the element chains them with
 * dx' = sum N_j' dx_j, da~ = -sum N_j [R_j A0_j]x dw_j, dU = e dW - sum N_j dv_j.
 *
 * Below |U_n| = AERO_UN_MIN a Gauss point contributes nothing (forces and
 * their derivatives are O(|U_n|^2) and O(|U_n|) there).  If the geometry is
 * degenerate at a Gauss point (x' = 0, or the interpolated ice axis parallel
 * to the tangent or vanishing), every output is zeroed and 1 is returned.
 *
 * No allocation: everything lives on the stack.
 */
#include "aero_element.h"

#include <math.h>
#include <string.h>

#include "core/so3.h"

#define AERO_NGAUSS 4
#define AERO_UN_MIN 1e-10     /* m/s: below this a Gauss point is skipped  */
#define AERO_AXIS_MIN 1e-8    /* |P a~| / |a~| below this: degenerate axis */

/* 4-point Gauss-Legendre rule on [-1, 1]: exact for polynomials of degree 7. */
static const double gauss_s[AERO_NGAUSS] = {
  -0.86113631159405257522, -0.33998104358485626480,
   0.33998104358485626480,  0.86113631159405257522 };
static const double gauss_w[AERO_NGAUSS] = {
   0.34785484513745385737,  0.65214515486254614263,
   0.65214515486254614263,  0.34785484513745385737 };

static void shape(double s, double N[3], double dN[3])
{
  N[0] = 0.5 * s * (s - 1.0);
  N[1] = 1.0 - s * s;
  N[2] = 0.5 * s * (s + 1.0);
  dN[0] = s - 0.5;
  dN[1] = -2.0 * s;
  dN[2] = s + 0.5;
}

/* C = A B (3x3 row-major), written so that C may not alias A or B. */
#define M3MUL(A, B, C) mat3_mul((A), (B), (C))

/* A += alpha * u v^T */
static void add_outer(double A[9], double alpha, const double u[3], const double v[3])
{
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) A[3 * i + j] += alpha * u[i] * v[j];
}

/* w^T = u^T A  (row vector times matrix) */
static void rowvec_mat(const double u[3], const double A[9], double w[3])
{
  for (int j = 0; j < 3; j++) w[j] = u[0] * A[j] + u[1] * A[3 + j] + u[2] * A[6 + j];
}

/* What one Gauss point gives, per unit reference length. */
typedef struct {
  double f[3], m[3];
  double FT[9], FA[9], FU[9];  /* dF/dx', dF/da~, dF/dU */
  double MT[9], MA[9], MU[9];  /* same for the moment   */
} gp_out;

/*
 * Loads and (if want_tan) their derivatives at one Gauss point.
 * Returns 0: contributes; 1: |U_n| below AERO_UN_MIN (no contribution);
 * -1: degenerate geometry.
 */
static int gauss_point(const aero_params *p, const double xp[3], const double U[3],
                       const double at[3], int want_tan, gp_out *o)
{
  const double J = vec3_norm(xp);
  if (!(J > 0.0)) return -1;
  double t[3] = { xp[0] / J, xp[1] / J, xp[2] / J };

  const double ut = vec3_dot(U, t);
  double Un[3];
  for (int k = 0; k < 3; k++) Un[k] = U[k] - ut * t[k];
  const double n = vec3_norm(Un);

  const double atd = vec3_dot(at, t);
  double ap[3];
  for (int k = 0; k < 3; k++) ap[k] = at[k] - atd * t[k];
  const double na = vec3_norm(ap);
  if (!(na > AERO_AXIS_MIN * vec3_norm(at))) return -1;
  if (n < AERO_UN_MIN) return 1;
  double a[3] = { ap[0] / na, ap[1] / na, ap[2] / na };

  double ta[3], tUn[3];
  vec3_cross(t, a, ta);
  vec3_cross(t, Un, tUn);
  const double c = vec3_dot(a, Un);    /* n cos(alpha) */
  const double s = vec3_dot(ta, Un);   /* n sin(alpha) */
  const double alpha = atan2(s, c);

  double C[3], dC[3];
  aero_table_eval(p->table, alpha, C, want_tan ? dC : NULL);

  const double q = 0.5 * p->rho * p->D;
  double g[3];
  for (int k = 0; k < 3; k++) {
    g[k] = C[0] * Un[k] + C[1] * tUn[k];
    o->f[k] = q * n * g[k];
    o->m[k] = p->with_moment ? q * p->D * n * n * C[2] * t[k] : 0.0;
  }
  if (!want_tan) return 0;

  /* ---- derivatives of the kinematic quantities ---- */
  double u[3] = { Un[0] / n, Un[1] / n, Un[2] / n };
  double P[9], dUn_dt[9], Pa[9], da_dat[9], da_dt[9], tmp[9];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      const double d = (i == j) ? 1.0 : 0.0;
      P[3 * i + j] = d - t[i] * t[j];
      dUn_dt[3 * i + j] = -(ut * d + t[i] * U[j]);             /* dU_n/dt   */
      Pa[3 * i + j] = (d - a[i] * a[j]) / na;                    /* da/d(ap)  */
      tmp[3 * i + j] = -(atd * d + t[i] * at[j]);                /* d(ap)/dt  */
    }
  M3MUL(Pa, P, da_dat);       /* da/da~ */
  M3MUL(Pa, tmp, da_dt);      /* da/dt  */

  /* alpha = atan2(s, c): d alpha = (c ds - s dc) / (s^2 + c^2) with
   *   ds = (t x a).dU_n + (U_n x t).da + (a x U_n).dt,  dc = a.dU_n + U_n.da */
  const double D2 = s * s + c * c;
  double aUn[3], Unt[3], gU[3], gA[3], gT[3];
  vec3_cross(a, Un, aUn);
  vec3_cross(Un, t, Unt);
  for (int k = 0; k < 3; k++) {
    gU[k] = (c * ta[k] - s * a[k]) / D2;
    gA[k] = (c * Unt[k] - s * Un[k]) / D2;
    gT[k] = c * aUn[k] / D2;
  }
  double dal_dU[3], dal_dt[3], dal_dat[3], r1[3], r2[3];
  rowvec_mat(gU, P, dal_dU);
  rowvec_mat(gU, dUn_dt, r1);
  rowvec_mat(gA, da_dt, r2);
  for (int k = 0; k < 3; k++) dal_dt[k] = r1[k] + r2[k] + gT[k];
  rowvec_mat(gA, da_dat, dal_dat);

  /* ---- force: df = FUn dU_n + Fal dalpha + Ft_exp dt ---- */
  double FUn[9], Fal[3], Ft[9], T[9];
  so3_skew(t, T);
  for (int k = 0; k < 9; k++) FUn[k] = q * n * C[1] * T[k];
  for (int k = 0; k < 3; k++) FUn[4 * k] += q * n * C[0];
  add_outer(FUn, q, g, u);
  for (int k = 0; k < 3; k++) Fal[k] = q * n * (dC[0] * Un[k] + dC[1] * tUn[k]);

  M3MUL(FUn, P, o->FU);
  add_outer(o->FU, 1.0, Fal, dal_dU);

  double S[9];
  so3_skew(Un, S);
  M3MUL(FUn, dUn_dt, Ft);
  for (int k = 0; k < 9; k++) Ft[k] -= q * n * C[1] * S[k];
  add_outer(Ft, 1.0, Fal, dal_dt);
  M3MUL(Ft, P, o->FT);
  for (int k = 0; k < 9; k++) o->FT[k] /= J;

  memset(o->FA, 0, sizeof o->FA);
  add_outer(o->FA, 1.0, Fal, dal_dat);

  /* ---- moment: m = q D n^2 C_M t ---- */
  if (p->with_moment) {
    double MUn[9] = { 0 }, Mal[3], Mt[9];
    add_outer(MUn, 2.0 * q * p->D * n * C[2], t, u);
    for (int k = 0; k < 3; k++) Mal[k] = q * p->D * n * n * dC[2] * t[k];

    M3MUL(MUn, P, o->MU);
    add_outer(o->MU, 1.0, Mal, dal_dU);

    M3MUL(MUn, dUn_dt, Mt);
    for (int k = 0; k < 3; k++) Mt[4 * k] += q * p->D * n * n * C[2];
    add_outer(Mt, 1.0, Mal, dal_dt);
    M3MUL(Mt, P, o->MT);
    for (int k = 0; k < 9; k++) o->MT[k] /= J;

    memset(o->MA, 0, sizeof o->MA);
    add_outer(o->MA, 1.0, Mal, dal_dat);
  } else {
    memset(o->MT, 0, sizeof o->MT);
    memset(o->MA, 0, sizeof o->MA);
    memset(o->MU, 0, sizeof o->MU);
  }
  return 0;
}

int aero_element_eval(const aero_params *p, const double X0[9], const double A0[9],
                      const double x[9], const double v[9], const double R[27],
                      double W, const double e[3],
                      double f[18], double *Kq, double *Kv, double *fW)
{
  memset(f, 0, 18 * sizeof *f);
  if (Kq != NULL) memset(Kq, 0, 18 * 18 * sizeof *Kq);
  if (Kv != NULL) memset(Kv, 0, 18 * 9 * sizeof *Kv);
  if (fW != NULL) memset(fW, 0, 18 * sizeof *fW);
  const int want_tan = (Kq != NULL || Kv != NULL || fW != NULL);

  double b[9];                       /* current nodal ice axes R_i A0_i */
  for (int i = 0; i < 3; i++) mat3_vec(R + 9 * i, A0 + 3 * i, b + 3 * i);
  double Bx[27];                     /* [b_i]x */
  for (int i = 0; i < 3; i++) so3_skew(b + 3 * i, Bx + 9 * i);

  for (int gp = 0; gp < AERO_NGAUSS; gp++) {
    double N[3], dN[3];
    shape(gauss_s[gp], N, dN);
    double xp[3] = { 0 }, X0p[3] = { 0 }, vv[3] = { 0 }, at[3] = { 0 };
    for (int i = 0; i < 3; i++)
      for (int k = 0; k < 3; k++) {
        xp[k] += dN[i] * x[3 * i + k];
        X0p[k] += dN[i] * X0[3 * i + k];
        vv[k] += N[i] * v[3 * i + k];
        at[k] += N[i] * b[3 * i + k];
      }
    double U[3];
    for (int k = 0; k < 3; k++) U[k] = W * e[k] - vv[k];

    gp_out o;
    const int r = gauss_point(p, xp, U, at, want_tan, &o);
    if (r < 0) {
      memset(f, 0, 18 * sizeof *f);
      if (Kq != NULL) memset(Kq, 0, 18 * 18 * sizeof *Kq);
      if (Kv != NULL) memset(Kv, 0, 18 * 9 * sizeof *Kv);
      if (fW != NULL) memset(fW, 0, 18 * sizeof *fW);
      return 1;
    }
    if (r > 0) continue;

    const double ww = gauss_w[gp] * vec3_norm(X0p);   /* w_g ds_ref/ds */
    for (int i = 0; i < 3; i++)
      for (int k = 0; k < 3; k++) {
        f[6 * i + k] += ww * N[i] * o.f[k];
        f[6 * i + 3 + k] += ww * N[i] * o.m[k];
      }

    if (Kq != NULL) {
      /* columns of the spins: d a~ / d w_j = -N_j [b_j]x */
      double FAB[27], MAB[27];
      for (int j = 0; j < 3; j++) {
        M3MUL(o.FA, Bx + 9 * j, FAB + 9 * j);
        M3MUL(o.MA, Bx + 9 * j, MAB + 9 * j);
      }
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
          const double cx = ww * N[i] * dN[j];
          const double cw = -ww * N[i] * N[j];
          for (int r3 = 0; r3 < 3; r3++)
            for (int c3 = 0; c3 < 3; c3++) {
              const int rf = 6 * i + r3, rm = 6 * i + 3 + r3;
              const int cdx = 6 * j + c3, cdw = 6 * j + 3 + c3;
              Kq[18 * rf + cdx] += cx * o.FT[3 * r3 + c3];
              Kq[18 * rf + cdw] += cw * FAB[9 * j + 3 * r3 + c3];
              Kq[18 * rm + cdx] += cx * o.MT[3 * r3 + c3];
              Kq[18 * rm + cdw] += cw * MAB[9 * j + 3 * r3 + c3];
            }
        }
    }
    if (Kv != NULL) {
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
          const double cv = -ww * N[i] * N[j];
          for (int r3 = 0; r3 < 3; r3++)
            for (int c3 = 0; c3 < 3; c3++) {
              Kv[9 * (6 * i + r3) + 3 * j + c3] += cv * o.FU[3 * r3 + c3];
              Kv[9 * (6 * i + 3 + r3) + 3 * j + c3] += cv * o.MU[3 * r3 + c3];
            }
        }
    }
    if (fW != NULL) {
      double FUe[3], MUe[3];
      mat3_vec(o.FU, e, FUe);
      mat3_vec(o.MU, e, MUe);
      for (int i = 0; i < 3; i++)
        for (int k = 0; k < 3; k++) {
          fW[6 * i + k] += ww * N[i] * FUe[k];
          fW[6 * i + 3 + k] += ww * N[i] * MUe[k];
        }
    }
  }
  return 0;
}

void aero_element_state_at_node(const double x[9], const double v[9], const double R[27],
                                const double A0[9], int node, double W, const double e[3],
                                double *alpha, double *Un)
{
  if (node < 0 || node > 2) {
    *alpha = NAN;
    *Un = NAN;
    return;
  }
  double N[3], dN[3];
  shape((double)(node - 1), N, dN);
  double xp[3] = { 0 };
  for (int i = 0; i < 3; i++)
    for (int k = 0; k < 3; k++) xp[k] += dN[i] * x[3 * i + k];
  const double J = vec3_norm(xp);
  double t[3] = { xp[0] / J, xp[1] / J, xp[2] / J };

  double U[3], Unv[3], b[3], ap[3];
  for (int k = 0; k < 3; k++) U[k] = W * e[k] - v[3 * node + k];
  const double ut = vec3_dot(U, t);
  for (int k = 0; k < 3; k++) Unv[k] = U[k] - ut * t[k];
  mat3_vec(R + 9 * node, A0 + 3 * node, b);
  const double bt = vec3_dot(b, t);
  for (int k = 0; k < 3; k++) ap[k] = b[k] - bt * t[k];

  double ta[3];
  vec3_cross(t, ap, ta);
  *alpha = atan2(vec3_dot(ta, Unv), vec3_dot(ap, Unv));  /* |ap| cancels */
  *Un = vec3_norm(Unv);
}
