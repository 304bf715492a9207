/*
 * test_beam.c -- the corotational beam element (src/elements/beam_corot.c)
 * and its local element (beam_local.c).
 *
 *   - local element: forces = gradient of the energy written out here
 *     independently, K_l = FD of f_l;
 *   - global tangent against central differences (spin perturbations of the
 *     rotations) on 40 random large-rotation states, three sections incl. the
 *     benchmark cable, prestressed (L0 != chord);
 *   - objectivity: rigid motions give zero force, rotate forces and tangents;
 *   - patch tests: axial stretch, torsion, the linear Euler-Bernoulli beam
 *     matrix at the reference, the consistent geometric stiffness under
 *     prestress, the taut string (free and clamped rotations);
 *   - mutants (terms removed on purpose through beam_corot_eval_opt) that
 *     the string and geometric checks must reject;
 *   - suite beam_terms: each of the five tangent terms of beam_corot_terms.h
 *     against central differences of the one factor of f = E (r_l N + P^T m)
 *     that it differentiates, the others frozen; the five sum to K.
 */
#include <criterion/criterion.h>
#include <math.h>
#include <string.h>

#include "core/so3.h"
#include "elements/beam_corot.h"
#include "elements/beam_corot_terms.h"
#include "elements/beam_local.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* ---------------------------------------------------------------------- */
/* helpers                                                                 */

static unsigned long long bt_state = 0x243f6a8885a308d3ULL;
static double bt_rand(void) /* splitmix64, uniform [0, 1) */
{
  unsigned long long z = (bt_state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return (double)(z >> 11) * (1.0 / 9007199254740992.0);
}
static double bt_sym(void) { return 2.0 * bt_rand() - 1.0; }

/* a random vector of norm up to rmax (uniform direction) */
static void bt_vec(double rmax, double v[3])
{
  double r;
  do {
    for (int i = 0; i < 3; i++) v[i] = bt_sym();
    r = vec3_norm(v);
  } while (r > 1.0 || r < 1e-3);
  const double len = rmax * bt_rand();
  for (int i = 0; i < 3; i++) v[i] *= len / r;
}

static double bt_maxdiff3(const double a[3], const double b[3])
{
  return fmax(fabs(a[0] - b[0]), fmax(fabs(a[1] - b[1]), fabs(a[2] - b[2])));
}

static void bt_rot(double maxangle, double R[9])
{
  double v[3];
  bt_vec(maxangle, v);
  so3_exp(v, R);
}

typedef struct {
  beam_section s;
  double L0, E0[9], x1[3], x2[3], R1[9], R2[9];
} bt_elem;

static int bt_eval(const bt_elem *e, int opts, double f[12], double *K, beam_corot_local *loc)
{
  return beam_corot_eval_opt(&e->s, e->L0, e->E0, e->x1, e->x2, e->R1, e->R2, NULL, opts, f, K, loc);
}

/* The three sections of the random tests (length in [3] is the chord). */
typedef struct {
  beam_section s;
  double L;
  double tension; /* prestress force, N */
} bt_case;

static const bt_case bt_cases[] = {
  { { 1.0e3, 2.0, 3.0, 1.5 }, 1.0, 5.0 },          /* stocky, EIy != EIz */
  { { 10.0, 5.0, 0.5, 3.0 }, 2.0, -0.2 },          /* bending-dominated, compressed */
  { { 3.0e7, 740.0, 740.0, 180.0 }, 16.7, 25e3 },  /* the benchmark cable */
};

/* A random state: random E0, reference chord L along E0 e1 from a random X1,
 * a large rigid rotation Q (up to 2 rad) and translation, then deformation:
 * nodal rotations exp(phi_i) Q with |phi_i| <= phimax, node offsets up to
 * dmax * L (plus an axial stretch of the order of the prestrain). */
static void bt_random_state(const bt_case *c, double phimax, double dmax, bt_elem *e)
{
  double Q[9], X1[3], X2[3], cvec[3], E0[9];
  e->s = c->s;
  bt_rot(3.0, E0);
  memcpy(e->E0, E0, sizeof E0);
  bt_vec(2.0 * c->L, X1);
  for (int i = 0; i < 3; i++) X2[i] = X1[i] + c->L * E0[3 * i];
  e->L0 = c->L / (1.0 + c->tension / c->s.EA);
  bt_rot(2.0, Q);
  bt_vec(c->L, cvec);
  double d1[3], d2[3], y1[3], y2[3];
  bt_vec(dmax * c->L, d1);
  bt_vec(dmax * c->L, d2);
  mat3_vec(Q, X1, y1);
  mat3_vec(Q, X2, y2);
  for (int i = 0; i < 3; i++) {
    e->x1[i] = y1[i] + cvec[i] + d1[i];
    e->x2[i] = y2[i] + cvec[i] + d2[i];
  }
  double P1[9], P2[9];
  bt_rot(phimax, P1);
  bt_rot(phimax, P2);
  mat3_mul(P1, Q, e->R1);
  mat3_mul(P2, Q, e->R2);
}

/* Central differences of f: translations x_i += h_x e_k, rotations
 * R_i <- exp(h_w e_k) R_i (spatial spin). */
static bt_elem bt_perturbed(const bt_elem *e0, int col, int sgn, double hx, double hw)
{
  const int node = col / 6, rot = (col % 6) >= 3, k = col % 3;
  bt_elem e = *e0;
  if (!rot) {
    double *x = node ? e.x2 : e.x1;
    x[k] += sgn * hx;
  } else {
    double w[3] = { 0, 0, 0 }, Ew[9], Rn[9];
    double *R = node ? e.R2 : e.R1;
    w[k] = sgn * hw;
    so3_exp(w, Ew);
    mat3_mul(Ew, R, Rn);
    memcpy(R, Rn, sizeof Rn);
  }
  return e;
}

static void bt_fd_tangent(const bt_elem *e0, int opts, double hx, double hw, double Kfd[144])
{
  for (int col = 0; col < 12; col++) {
    const int rot = (col % 6) >= 3;
    double fp[12], fm[12];
    for (int sgn = -1; sgn <= 1; sgn += 2) {
      const bt_elem e = bt_perturbed(e0, col, sgn, hx, hw);
      bt_eval(&e, opts, sgn > 0 ? fp : fm, NULL, NULL);
    }
    for (int row = 0; row < 12; row++) Kfd[12 * row + col] = (fp[row] - fm[row]) / (2.0 * (rot ? hw : hx));
  }
}

typedef struct {
  double fro;   /* |K - Kfd|_F / |K|_F                         */
  double ent;   /* max |K - Kfd| / max |K|                       */
  double blk;   /* worst over the 16 3x3 blocks of max|dK_b| / max|K_b| (blocks
                 * with max|K_b| > 1e-8 max|K|) */
} bt_err;

static bt_err bt_compare(const double *K, const double *Kfd)
{
  double n2 = 0, d2 = 0, kmax = 0, dmax = 0;
  for (int i = 0; i < 144; i++) {
    const double dd = K[i] - Kfd[i];
    n2 += K[i] * K[i];
    d2 += dd * dd;
    kmax = fmax(kmax, fabs(K[i]));
    dmax = fmax(dmax, fabs(dd));
  }
  bt_err r = { sqrt(d2 / n2), dmax / kmax, 0.0 };
  if (!(n2 > 0)) r.fro = r.ent = NAN;
  for (int bi = 0; bi < 4; bi++)
    for (int bj = 0; bj < 4; bj++) {
      double bm = 0, bd = 0;
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
          const int ij = 12 * (3 * bi + i) + 3 * bj + j;
          bm = fmax(bm, fabs(K[ij]));
          bd = fmax(bd, fabs(K[ij] - Kfd[ij]));
        }
      if (bm > 1e-8 * kmax) r.blk = fmax(r.blk, bd / bm);
    }
  return r;
}

/* rotate a 12-vector / a 12x12 matrix by blockdiag(Q, Q, Q, Q) */
static void bt_rot12(const double Q[9], const double v[12], double w[12])
{
  for (int b = 0; b < 4; b++) mat3_vec(Q, v + 3 * b, w + 3 * b);
}
static void bt_rot144(const double Q[9], const double *K, double *Kq)
{
  for (int bi = 0; bi < 4; bi++)
    for (int bj = 0; bj < 4; bj++) {
      double A[9], QA[9], QAQ[9];
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) A[3 * i + j] = K[12 * (3 * bi + i) + 3 * bj + j];
      mat3_mul(Q, A, QA);
      mat3_mult(QA, Q, QAQ);
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) Kq[12 * (3 * bi + i) + 3 * bj + j] = QAQ[3 * i + j];
    }
}

/* K expressed in the frame E0: Ke = blockdiag(E0^T) K blockdiag(E0) */
static void bt_to_frame(const double E0[9], const double *K, double *Ke)
{
  double E0t[9];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) E0t[3 * i + j] = E0[3 * j + i];
  bt_rot144(E0t, K, Ke);
}

/* An element along E0 e1, reference state (R_i = I) with node 2 moved. */
static void bt_reference(const beam_section *s, double L, double L0, const double E0[9],
                         bt_elem *e)
{
  e->s = *s;
  e->L0 = L0;
  memcpy(e->E0, E0, 9 * sizeof(double));
  const double X1[3] = { 1.5, -0.3, 2.0 };
  for (int i = 0; i < 3; i++) {
    e->x1[i] = X1[i];
    e->x2[i] = X1[i] + L * E0[3 * i];
  }
  mat3_identity(e->R1);
  mat3_identity(e->R2);
}

static void bt_tilted_frame(double E0[9])
{
  const double v[3] = { 0.4, -1.1, 0.7 };
  so3_exp(v, E0);
}

/* ---------------------------------------------------------------------- */
/* local element                                                           */

/* The energy of the brief, written out independently of beam_local.c. */
static double bt_local_energy(const beam_section *s, double L0, const double a[7], int bowing)
{
  const double u = a[0], t1x = a[1], t1y = a[2], t1z = a[3], t2x = a[4], t2y = a[5], t2z = a[6];
  const double b = bowing ? 1.0 / 30.0 : 0.0;
  const double eps = u / L0 + b * (2 * t1z * t1z - t1z * t2z + 2 * t2z * t2z)
                   + b * (2 * t1y * t1y - t1y * t2y + 2 * t2y * t2y);
  return 0.5 * s->EA * L0 * eps * eps
       + (s->EIz / L0) * (2 * t1z * t1z + 2 * t1z * t2z + 2 * t2z * t2z)
       + (s->EIy / L0) * (2 * t1y * t1y + 2 * t1y * t2y + 2 * t2y * t2y)
       + 0.5 * (s->GJ / L0) * (t2x - t1x) * (t2x - t1x);
}

Test(beam, local_forces_and_tangent_match_energy)
{
  double worst_f = 0, worst_k = 0;
  for (unsigned ic = 0; ic < sizeof bt_cases / sizeof bt_cases[0]; ic++)
    for (int opts = 0; opts <= BEAM_OPT_NO_BOWING; opts++)
      for (int rep = 0; rep < 10; rep++) {
        const bt_case *c = &bt_cases[ic];
        const double L0 = c->L;
        double a[7];
        a[0] = 0.01 * L0 * bt_sym();
        for (int i = 1; i < 7; i++) a[i] = 0.5 * bt_sym();
        double fl[7], Kl[49];
        const double N = beam_local_eval(&c->s, L0, a, opts, fl, Kl);
        /* N = EA eps */
        double eps = a[0] / L0;
        if (!opts)
          eps += (2 * a[3] * a[3] - a[3] * a[6] + 2 * a[6] * a[6]) / 30.0
               + (2 * a[2] * a[2] - a[2] * a[5] + 2 * a[5] * a[5]) / 30.0;
        cr_assert_lt(fabs(N - c->s.EA * eps), 1e-12 * c->s.EA);
        /* symmetric */
        for (int i = 0; i < 7; i++)
          for (int j = 0; j < 7; j++) cr_assert_eq(Kl[7 * i + j], Kl[7 * j + i]);
        double fmax_ = 0, kmax_ = 0, df = 0, dk = 0;
        for (int i = 0; i < 49; i++) kmax_ = fmax(kmax_, fabs(Kl[i]));
        for (int k = 0; k < 7; k++) {
          const double h = (k == 0 ? L0 : 1.0) * 1e-5;
          double ap[7], am[7], fp[7], fm[7];
          memcpy(ap, a, sizeof ap);
          memcpy(am, a, sizeof am);
          ap[k] += h;
          am[k] -= h;
          const double Up = bt_local_energy(&c->s, L0, ap, !opts);
          const double Um = bt_local_energy(&c->s, L0, am, !opts);
          fmax_ = fmax(fmax_, fabs(fl[k]));
          df = fmax(df, fabs((Up - Um) / (2 * h) - fl[k]) / (k == 0 ? 1.0 : 1.0 / L0));
          beam_local_eval(&c->s, L0, ap, opts, fp, NULL);
          beam_local_eval(&c->s, L0, am, opts, fm, NULL);
          for (int i = 0; i < 7; i++) dk = fmax(dk, fabs((fp[i] - fm[i]) / (2 * h) - Kl[7 * i + k]));
        }
        /* energy FD: error relative to the force scale */
        double fsc = 0;
        for (int k = 0; k < 7; k++) fsc = fmax(fsc, fabs(fl[k]) / (k == 0 ? 1.0 : 1.0 / L0));
        worst_f = fmax(worst_f, df / fsc);
        worst_k = fmax(worst_k, dk / kmax_);
        cr_assert_lt(df / fsc, 1e-6, "f_l != dU/da (case %u): %g", ic, df / fsc);
        cr_assert_lt(dk / kmax_, 1e-8, "K_l != df_l/da (case %u): %g", ic, dk / kmax_);
      }
  cr_log_info("beam local: f_l vs FD(U) %.2e, K_l vs FD(f_l) %.2e\n", worst_f, worst_k);
}

/* ---------------------------------------------------------------------- */
/* global tangent against central differences                              */

static double bt_check_tangent(const bt_elem *e, int opts, bt_err *out)
{
  double f[12], K[144], Kfd[144];
  const double L = vec3_norm((double[3]){ e->x2[0] - e->x1[0], e->x2[1] - e->x1[1],
                                          e->x2[2] - e->x1[2] });
  bt_eval(e, opts, f, K, NULL);
  bt_fd_tangent(e, opts, 1e-6 * L, 1e-6, Kfd);
  *out = bt_compare(K, Kfd);
  return fmax(out->fro, out->ent);
}

Test(beam, tangent_matches_central_differences)
{
  bt_err worst = { 0, 0, 0 };
  int n = 0;
  double maxnodal = 0, maxlocal = 0;
  for (unsigned ic = 0; ic < sizeof bt_cases / sizeof bt_cases[0]; ic++)
    for (int rep = 0; rep < 14; rep++) {
      bt_elem e;
      /* moderate (0.4 rad) and larger (1.2 rad) local rotations */
      bt_random_state(&bt_cases[ic], rep < 10 ? 0.4 : 1.2, 0.05, &e);
      beam_corot_local loc;
      double f[12], th[3];
      const int rc = bt_eval(&e, 0, f, NULL, &loc);
      cr_assert_eq(rc, 0);
      so3_log(e.R1, th);
      maxnodal = fmax(maxnodal, vec3_norm(th));
      so3_log(e.R2, th);
      maxnodal = fmax(maxnodal, vec3_norm(th));
      maxlocal = fmax(maxlocal, fmax(vec3_norm(loc.theta1), vec3_norm(loc.theta2)));
      bt_err r;
      bt_check_tangent(&e, 0, &r);
      cr_assert_lt(r.fro, 1e-6, "case %u rep %d: Frobenius error %g", ic, rep, r.fro);
      cr_assert_lt(r.ent, 1e-6, "case %u rep %d: entrywise error %g", ic, rep, r.ent);
      cr_assert_lt(r.blk, 1e-5, "case %u rep %d: blockwise error %g", ic, rep, r.blk);
      worst.fro = fmax(worst.fro, r.fro);
      worst.ent = fmax(worst.ent, r.ent);
      worst.blk = fmax(worst.blk, r.blk);
      n++;
    }
  cr_log_info("beam tangent vs FD over %d states (nodal |theta| up to %.2f, local up to %.2f): "
              "Frobenius %.2e, entrywise %.2e, blockwise %.2e\n",
              n, maxnodal, maxlocal, worst.fro, worst.ent, worst.blk);
}

/* Near the reference (tiny local rotations: the series branch of eta, mu)
 * and with large local rotations (up to ~2 rad: the closed forms). */
Test(beam, tangent_matches_central_differences_small_and_large_local_rotations)
{
  bt_err worst = { 0, 0, 0 };
  double minlocal = INFINITY, maxlocal = 0;
  int n = 0;
  for (unsigned ic = 0; ic < sizeof bt_cases / sizeof bt_cases[0]; ic++)
    for (int rep = 0; rep < 12; rep++) {
      bt_elem e;
      beam_corot_local loc;
      double f[12];
      if (rep < 4) {
        bt_random_state(&bt_cases[ic], 1e-4, 1e-5, &e);
      } else {
        do /* keep the states the element accepts */
          bt_random_state(&bt_cases[ic], 3.0, 0.05, &e);
        while (bt_eval(&e, 0, f, NULL, &loc) != 0 ||
               fmax(vec3_norm(loc.theta1), vec3_norm(loc.theta2)) < 1.5);
      }
      cr_assert_eq(bt_eval(&e, 0, f, NULL, &loc), 0);
      const double tl = fmax(vec3_norm(loc.theta1), vec3_norm(loc.theta2));
      minlocal = fmin(minlocal, tl);
      maxlocal = fmax(maxlocal, tl);
      bt_err r;
      bt_check_tangent(&e, 0, &r);
      cr_assert_lt(r.fro, 1e-6, "case %u rep %d: Frobenius error %g", ic, rep, r.fro);
      cr_assert_lt(r.ent, 1e-6, "case %u rep %d: entrywise error %g", ic, rep, r.ent);
      cr_assert_lt(r.blk, 1e-5, "case %u rep %d: blockwise error %g", ic, rep, r.blk);
      worst.fro = fmax(worst.fro, r.fro);
      worst.ent = fmax(worst.ent, r.ent);
      worst.blk = fmax(worst.blk, r.blk);
      n++;
    }
  cr_log_info("beam tangent vs FD over %d states (local |theta| from %.1e to %.2f): "
              "Frobenius %.2e, entrywise %.2e, blockwise %.2e\n",
              n, minlocal, maxlocal, worst.fro, worst.ent, worst.blk);
}

/* f must be the gradient of the strain energy U(a(x, R)) -- which checks the
 * kinematics B (G, P, Ts^-1), not only the consistency of K with f.  The
 * local rotations are recomputed here from the definition of the frame. */
static void bt_frame_and_local(const bt_elem *e, double a[7])
{
  double d[3], r1[3], q1[3], q2[3], q[3], r2[3], r3[3], c[3], Rr[9];
  const double e2[3] = { e->E0[1], e->E0[4], e->E0[7] };
  for (int i = 0; i < 3; i++) d[i] = e->x2[i] - e->x1[i];
  const double l = vec3_norm(d);
  for (int i = 0; i < 3; i++) r1[i] = d[i] / l;
  mat3_vec(e->R1, e2, q1);
  mat3_vec(e->R2, e2, q2);
  for (int i = 0; i < 3; i++) q[i] = 0.5 * (q1[i] + q2[i]);
  vec3_cross(r1, q, c);
  const double nc = vec3_norm(c);
  for (int i = 0; i < 3; i++) r3[i] = c[i] / nc;
  vec3_cross(r3, r1, r2);
  for (int i = 0; i < 3; i++) {
    Rr[3 * i] = r1[i];
    Rr[3 * i + 1] = r2[i];
    Rr[3 * i + 2] = r3[i];
  }
  double RE[9], Rb[9];
  a[0] = l - e->L0;
  mat3_mul(e->R1, e->E0, RE);
  mat3_tmul(Rr, RE, Rb);
  so3_log(Rb, a + 1);
  mat3_mul(e->R2, e->E0, RE);
  mat3_tmul(Rr, RE, Rb);
  so3_log(Rb, a + 4);
}

static double bt_energy(const bt_elem *e)
{
  double a[7];
  bt_frame_and_local(e, a);
  return bt_local_energy(&e->s, e->L0, a, 1);
}

Test(beam, force_is_gradient_of_energy)
{
  double worst = 0, worst_th = 0;
  for (unsigned ic = 0; ic < sizeof bt_cases / sizeof bt_cases[0]; ic++)
    for (int rep = 0; rep < 8; rep++) {
      bt_elem e;
      bt_random_state(&bt_cases[ic], rep < 6 ? 0.5 : 1.2, 0.05, &e);
      double f[12], a[7];
      beam_corot_local loc;
      cr_assert_eq(bt_eval(&e, 0, f, NULL, &loc), 0);
      bt_frame_and_local(&e, a);
      const double dth = fmax(bt_maxdiff3(loc.theta1, a + 1), bt_maxdiff3(loc.theta2, a + 4));
      worst_th = fmax(worst_th, dth);
      cr_assert_lt(dth, 1e-13, "local rotations differ from their definition: %g", dth);
      cr_assert_lt(fabs(loc.length - (a[0] + e.L0)), 1e-13 * e.L0);
      const double L = e.L0, hx = 1e-6 * L, hw = 1e-6;
      double err = 0, fsc = 0;
      for (int col = 0; col < 12; col++) {
        const int rot = (col % 6) >= 3;
        double U[2];
        for (int sgn = -1; sgn <= 1; sgn += 2) {
          const bt_elem ep = bt_perturbed(&e, col, sgn, hx, hw);
          U[sgn > 0] = bt_energy(&ep);
        }
        const double g = (U[1] - U[0]) / (2.0 * (rot ? hw : hx));
        const double sc = rot ? 1.0 / L : 1.0; /* moments compared as forces */
        err = fmax(err, fabs(g - f[col]) * sc);
        fsc = fmax(fsc, fabs(f[col]) * sc);
      }
      worst = fmax(worst, err / fsc);
      cr_assert_lt(err / fsc, 1e-6, "case %u rep %d: f vs FD of U: %g", ic, rep, err / fsc);
    }
  cr_log_info("beam f vs FD(energy): %.2e; local rotations vs definition %.2e\n", worst, worst_th);
}

/* The FD check must see a wrong tangent: the tangent of a mutant (a term
 * removed) against FD of the true f fails the acceptance criteria. */
Test(beam, tangent_check_detects_missing_terms)
{
  const int mut[2] = { BEAM_OPT_NO_BOWING, BEAM_OPT_NO_DN };
  for (unsigned ic = 0; ic < sizeof bt_cases / sizeof bt_cases[0]; ic++) {
    bt_elem e;
    bt_random_state(&bt_cases[ic], 0.4, 0.05, &e);
    const double L = e.L0;
    double f[12], K[144], Kfd[144];
    bt_fd_tangent(&e, 0, 1e-6 * L, 1e-6, Kfd);
    bt_eval(&e, 0, f, K, NULL);
    const bt_err good = bt_compare(K, Kfd);
    cr_assert(good.fro < 1e-6 && good.ent < 1e-6 && good.blk < 1e-5);
    for (int k = 0; k < 2; k++) {
      bt_eval(&e, mut[k], f, K, NULL);
      const bt_err bad = bt_compare(K, Kfd);
      cr_log_info("beam case %u mutant %d vs FD: Frobenius %.2e, entrywise %.2e, blockwise %.2e\n",
                  ic, mut[k], bad.fro, bad.ent, bad.blk);
      cr_assert(!(bad.fro < 1e-6 && bad.ent < 1e-6 && bad.blk < 1e-5),
                "the FD check does not see mutant %d (case %u)", mut[k], ic);
    }
  }
}

Test(beam, f_without_K_is_the_same)
{
  bt_elem e;
  bt_random_state(&bt_cases[0], 0.4, 0.05, &e);
  double f1[12], f2[12], K[144];
  bt_eval(&e, 0, f1, K, NULL);
  bt_eval(&e, 0, f2, NULL, NULL);
  for (int i = 0; i < 12; i++) cr_assert_eq(f1[i], f2[i]);
  /* and the public entry point is opts = 0 */
  double f3[12], K3[144];
  beam_corot_eval(&e.s, e.L0, e.E0, e.x1, e.x2, e.R1, e.R2, f3, K3, NULL);
  cr_assert_eq(memcmp(f1, f3, sizeof f1), 0);
  cr_assert_eq(memcmp(K, K3, sizeof K), 0);
}

/* ---------------------------------------------------------------------- */
/* objectivity                                                             */

Test(beam, rigid_motion_of_reference_gives_zero_force)
{
  double worst = 0;
  for (unsigned ic = 0; ic < sizeof bt_cases / sizeof bt_cases[0]; ic++)
    for (int rep = 0; rep < 10; rep++) {
      bt_elem e;
      bt_random_state(&bt_cases[ic], 0.0, 0.0, &e); /* rigid motion only */
      e.L0 = bt_cases[ic].L;                         /* stress-free */
      double f[12];
      beam_corot_local loc;
      cr_assert_eq(bt_eval(&e, 0, f, NULL, &loc), 0);
      double m = 0;
      for (int i = 0; i < 12; i++) m = fmax(m, fabs(f[i]));
      worst = fmax(worst, m / e.s.EA);
      cr_assert_lt(m, 1e-9 * e.s.EA, "case %u: |f| = %g", ic, m);
      cr_assert_lt(fmax(vec3_norm(loc.theta1), vec3_norm(loc.theta2)), 1e-12);
      /* prestressed: the force is the prestress along the chord, no moments */
      e.L0 = bt_cases[ic].L / (1.0 + bt_cases[ic].tension / e.s.EA);
      bt_eval(&e, 0, f, NULL, &loc);
      double r1[3], d[3];
      for (int i = 0; i < 3; i++) d[i] = e.x2[i] - e.x1[i];
      for (int i = 0; i < 3; i++) r1[i] = d[i] / vec3_norm(d);
      const double T = bt_cases[ic].tension;
      cr_assert_lt(fabs(loc.N - T), 1e-9 * e.s.EA);
      for (int i = 0; i < 3; i++) {
        cr_assert_lt(fabs(f[i] + T * r1[i]), 1e-9 * e.s.EA);
        cr_assert_lt(fabs(f[6 + i] - T * r1[i]), 1e-9 * e.s.EA);
        cr_assert_lt(fabs(f[3 + i]), 1e-9 * e.s.EA);
        cr_assert_lt(fabs(f[9 + i]), 1e-9 * e.s.EA);
      }
    }
  cr_log_info("beam rigid motion: max |f|/EA = %.2e\n", worst);
}

Test(beam, rigid_rotation_of_loaded_state_rotates_f_and_K)
{
  double worst_f = 0, worst_k = 0;
  for (unsigned ic = 0; ic < sizeof bt_cases / sizeof bt_cases[0]; ic++)
    for (int rep = 0; rep < 10; rep++) {
      bt_elem e, eq;
      bt_random_state(&bt_cases[ic], 0.6, 0.05, &e);
      double Q[9], c[3];
      bt_rot(3.0, Q);
      bt_vec(10.0, c);
      eq = e;
      mat3_vec(Q, e.x1, eq.x1);
      mat3_vec(Q, e.x2, eq.x2);
      for (int i = 0; i < 3; i++) {
        eq.x1[i] += c[i];
        eq.x2[i] += c[i];
      }
      mat3_mul(Q, e.R1, eq.R1);
      mat3_mul(Q, e.R2, eq.R2);
      double f[12], K[144], fq[12], Kq[144], fr[12], Kr[144];
      bt_eval(&e, 0, f, K, NULL);
      bt_eval(&eq, 0, fq, Kq, NULL);
      bt_rot12(Q, f, fr);
      bt_rot144(Q, K, Kr);
      double fm = 0, fd = 0, km = 0, kd = 0;
      for (int i = 0; i < 12; i++) {
        fm = fmax(fm, fabs(f[i]));
        fd = fmax(fd, fabs(fq[i] - fr[i]));
      }
      for (int i = 0; i < 144; i++) {
        km = fmax(km, fabs(K[i]));
        kd = fmax(kd, fabs(Kq[i] - Kr[i]));
      }
      worst_f = fmax(worst_f, fd / fm);
      worst_k = fmax(worst_k, kd / km);
      cr_assert_lt(fd / fm, 1e-10, "case %u: f not objective: %g", ic, fd / fm);
      cr_assert_lt(kd / km, 1e-10, "case %u: K not objective: %g", ic, kd / km);
    }
  cr_log_info("beam objectivity: f %.2e, K %.2e (relative)\n", worst_f, worst_k);
}

/* ---------------------------------------------------------------------- */
/* patch tests                                                             */

Test(beam, axial_stretch)
{
  const beam_section s = { 2.0e6, 30.0, 50.0, 20.0 };
  double E0[9];
  bt_tilted_frame(E0);
  const double L = 2.0, L0 = 1.9;
  for (int k = 0; k < 3; k++) {
    const double l = L * (1.0 + 0.01 * (k - 1)); /* shortened, equal, stretched */
    bt_elem e;
    bt_reference(&s, l, L0, E0, &e);
    double f[12];
    beam_corot_local loc;
    cr_assert_eq(bt_eval(&e, 0, f, NULL, &loc), 0);
    const double N = s.EA * (l - L0) / L0;
    cr_assert_lt(fabs(loc.N - N), 1e-12 * s.EA);
    cr_assert_lt(fabs(loc.length - l), 1e-14);
    for (int i = 0; i < 3; i++) {
      cr_assert_lt(fabs(f[i] + N * E0[3 * i]), 1e-10 * s.EA);
      cr_assert_lt(fabs(f[6 + i] - N * E0[3 * i]), 1e-10 * s.EA);
      cr_assert_lt(fabs(f[3 + i]), 1e-10 * s.EA);
      cr_assert_lt(fabs(f[9 + i]), 1e-10 * s.EA);
    }
  }
}

Test(beam, torsion)
{
  const beam_section s = { 2.0e6, 30.0, 50.0, 20.0 };
  double E0[9];
  bt_tilted_frame(E0);
  const double L = 2.0;
  const double phis[] = { 1e-4, 0.3, 1.0, 2.5 };
  for (unsigned k = 0; k < sizeof phis / sizeof phis[0]; k++) {
    bt_elem e;
    bt_reference(&s, L, L, E0, &e);
    double w[3];
    for (int i = 0; i < 3; i++) w[i] = phis[k] * E0[3 * i]; /* about the chord */
    so3_exp(w, e.R2);
    double f[12];
    beam_corot_local loc;
    cr_assert_eq(bt_eval(&e, 0, f, NULL, &loc), 0);
    const double M = s.GJ * phis[k] / L;
    for (int i = 0; i < 3; i++) {
      cr_assert_lt(fabs(f[9 + i] - M * E0[3 * i]), 1e-12 * s.GJ, "torque at node 2");
      cr_assert_lt(fabs(f[3 + i] + M * E0[3 * i]), 1e-12 * s.GJ, "torque at node 1");
      /* forces: zero up to the round-off of EA (l_n - L0)/L0 */
      cr_assert_lt(fabs(f[i]), 1e-14 * s.EA);
      cr_assert_lt(fabs(f[6 + i]), 1e-14 * s.EA);
    }
    /* the frame takes the mean: local twists -phi/2, +phi/2 */
    cr_assert_lt(fabs(loc.theta1[0] + 0.5 * phis[k]), 1e-14);
    cr_assert_lt(fabs(loc.theta2[0] - 0.5 * phis[k]), 1e-14);
  }
}

/* The textbook 12x12 Euler-Bernoulli frame matrix (local axes, DOFs
 * [u v w tx ty tz] per node) plus, for an axial force N, the consistent
 * geometric stiffness of the cubic beam without its torsional part:
 *   N/(30 L) [36 3L -36 3L; 3L 4L^2 -3L -L^2; -36 -3L 36 -3L; 3L -L^2 -3L 4L^2]
 * in (v1 tz1 v2 tz2) (Przemieniecki; Cook et al.), signs of the coupling
 * flipped in (w, ty) since w' = -ty. */
static void bt_textbook(const beam_section *s, double L, double N, double K[144])
{
  memset(K, 0, 144 * sizeof(double));
#define KK(i, j) K[12 * (i) + (j)]
  const double ka = s->EA / L, kt = s->GJ / L;
  KK(0, 0) = KK(6, 6) = ka;
  KK(0, 6) = KK(6, 0) = -ka;
  KK(3, 3) = KK(9, 9) = kt;
  KK(3, 9) = KK(9, 3) = -kt;
  for (int plane = 0; plane < 2; plane++) {
    const int d[4] = { plane ? 2 : 1, plane ? 4 : 5, plane ? 8 : 7, plane ? 10 : 11 };
    const double EI = plane ? s->EIy : s->EIz, sg = plane ? -1.0 : 1.0;
    const double L2 = L * L, L3 = L2 * L;
    const double kb[4][4] = {
      { 12 / L3, sg * 6 / L2, -12 / L3, sg * 6 / L2 },
      { sg * 6 / L2, 4 / L, -sg * 6 / L2, 2 / L },
      { -12 / L3, -sg * 6 / L2, 12 / L3, -sg * 6 / L2 },
      { sg * 6 / L2, 2 / L, -sg * 6 / L2, 4 / L } };
    const double g = N / (30.0 * L);
    const double kg[4][4] = {
      { 36 * g, sg * 3 * L * g, -36 * g, sg * 3 * L * g },
      { sg * 3 * L * g, 4 * L2 * g, -sg * 3 * L * g, -L2 * g },
      { -36 * g, -sg * 3 * L * g, 36 * g, -sg * 3 * L * g },
      { sg * 3 * L * g, -L2 * g, -sg * 3 * L * g, 4 * L2 * g } };
    for (int i = 0; i < 4; i++)
      for (int j = 0; j < 4; j++) KK(d[i], d[j]) = EI * kb[i][j] + kg[i][j];
  }
#undef KK
}

/* The same matrix written the corotational way, with the two lengths kept
 * apart: the local beam (length L0) sees the end rotations relative to the
 * chord, theta_i - sg (v2 - v1)/l, and the axial force N turning with the
 * chord adds N/l on the transverse translations.  With l = L0 this is
 * bt_textbook (test reference_matrix_is_textbook). */
static void bt_reference_matrix(const beam_section *s, double L0, double l, double N,
                                double K[144])
{
  memset(K, 0, 144 * sizeof(double));
#define KK(i, j) K[12 * (i) + (j)]
  const double ka = s->EA / L0, kt = s->GJ / L0;
  KK(0, 0) = KK(6, 6) = ka;
  KK(0, 6) = KK(6, 0) = -ka;
  KK(3, 3) = KK(9, 9) = kt;
  KK(3, 9) = KK(9, 3) = -kt;
  for (int plane = 0; plane < 2; plane++) {
    const int d[4] = { plane ? 2 : 1, plane ? 4 : 5, plane ? 8 : 7, plane ? 10 : 11 };
    const double EI = plane ? s->EIy : s->EIz, sg = plane ? -1.0 : 1.0;
    const double g = N * L0 / 30.0, b = EI / L0;
    const double kl[2][2] = { { 4 * b + 4 * g, 2 * b - g }, { 2 * b - g, 4 * b + 4 * g } };
    /* theta_bar_i = A_i . (v1, t1, v2, t2) */
    const double A[2][4] = { { sg / l, 1, -sg / l, 0 }, { sg / l, 0, -sg / l, 1 } };
    for (int i = 0; i < 4; i++)
      for (int j = 0; j < 4; j++) {
        double acc = 0;
        for (int p = 0; p < 2; p++)
          for (int q = 0; q < 2; q++) acc += A[p][i] * kl[p][q] * A[q][j];
        KK(d[i], d[j]) = acc;
      }
    KK(d[0], d[0]) += N / l;
    KK(d[2], d[2]) += N / l;
    KK(d[0], d[2]) -= N / l;
    KK(d[2], d[0]) -= N / l;
  }
#undef KK
}

static double bt_maxrel(const double *A, const double *B)
{
  double m = 0, d = 0;
  for (int i = 0; i < 144; i++) {
    m = fmax(m, fabs(B[i]));
    d = fmax(d, fabs(A[i] - B[i]));
  }
  return d / m;
}

Test(beam, reference_matrix_is_textbook)
{
  const beam_section s = { 2.0e6, 30.0, 50.0, 20.0 };
  double K1[144], K2[144];
  bt_textbook(&s, 2.0, 1.0e4, K1);
  bt_reference_matrix(&s, 2.0, 2.0, 1.0e4, K2);
  cr_assert_lt(bt_maxrel(K2, K1), 1e-15);
}

/* max |Ke - Kref| / max|Kref| for an element at its (prestressed) reference
 * state, K expressed in the frame E0. */
static double bt_reference_vs_textbook(const beam_section *s, double L, double L0, int opts)
{
  double E0[9];
  bt_tilted_frame(E0);
  bt_elem e;
  bt_reference(s, L, L0, E0, &e);
  double f[12], K[144], Ke[144], Kt[144];
  beam_corot_local loc;
  bt_eval(&e, opts, f, K, &loc);
  bt_to_frame(E0, K, Ke);
  if (L0 == L)
    bt_textbook(s, L, loc.N, Kt);
  else
    bt_reference_matrix(s, L0, loc.length, loc.N, Kt);
  return bt_maxrel(Ke, Kt);
}

Test(beam, linear_euler_bernoulli_at_reference)
{
  const beam_section s = { 2.0e6, 30.0, 50.0, 20.0 };
  const double e = bt_reference_vs_textbook(&s, 2.0, 2.0, 0);
  cr_log_info("beam reference vs textbook linear matrix: %.2e\n", e);
  cr_assert_lt(e, 1e-12, "K at the reference is not the linear beam matrix: %g", e);
}

/* A small tip rotation of an element clamped at node 1: moments 4EI/L phi at
 * the tip and 2EI/L phi at the root, shear 6 EI/L^2 phi. */
Test(beam, small_tip_rotation)
{
  const beam_section s = { 2.0e6, 30.0, 50.0, 20.0 };
  double E0[9];
  bt_tilted_frame(E0);
  const double L = 2.0, phi = 1e-6;
  for (int ax = 1; ax < 3; ax++) { /* about local y, local z */
    bt_elem e;
    bt_reference(&s, L, L, E0, &e);
    double w[3];
    for (int i = 0; i < 3; i++) w[i] = phi * E0[3 * i + ax];
    so3_exp(w, e.R2);
    double f[12], fl[12];
    bt_eval(&e, 0, f, NULL, NULL);
    double E0t[9];
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) E0t[3 * i + j] = E0[3 * j + i];
    bt_rot12(E0t, f, fl); /* components in the element axes */
    const double EI = (ax == 1) ? s.EIy : s.EIz;
    const double tol = 1e-5 * EI / L * phi;
    cr_assert_lt(fabs(fl[9 + ax] - 4 * EI / L * phi), tol, "tip moment");
    cr_assert_lt(fabs(fl[3 + ax] - 2 * EI / L * phi), tol, "root moment");
    /* shear: about z -> +y force at node 2 is -6EI/L^2 phi; about y -> z force +6EI/L^2 phi */
    const int shear = (ax == 1) ? 2 : 1;
    const double sg = (ax == 1) ? 1.0 : -1.0;
    cr_assert_lt(fabs(fl[6 + shear] - sg * 6 * EI / (L * L) * phi), tol / L, "tip shear");
    cr_assert_lt(fabs(fl[shear] + sg * 6 * EI / (L * L) * phi), tol / L, "root shear");
  }
}

/* Under prestress the reference tangent is the linear matrix plus the
 * consistent geometric stiffness N/(30L)[36 3L; 3L 4L^2 ...]: the bowing term
 * gives the rotational part N L/30 [4 -1; -1 4] and the shear/rotation
 * coupling, the D N term the chord-rotation part N/L of the 36 N/(30 L). */
static double bt_geometric_error(int opts)
{
  const bt_case *c = &bt_cases[2];
  const double L0 = c->L / (1.0 + c->tension / c->s.EA);
  return bt_reference_vs_textbook(&c->s, c->L, L0, opts);
}

Test(beam, prestressed_reference_has_consistent_geometric_stiffness)
{
  const double e = bt_geometric_error(0);
  cr_log_info("beam prestressed reference vs textbook linear + geometric: %.2e\n", e);
  cr_assert_lt(e, 1e-12, "prestressed reference K: %g", e);
}

/* ---------------------------------------------------------------------- */
/* the taut string                                                         */

/* Lateral stiffness of one element of the benchmark cable (EI given) under
 * its tension, for a transverse offset of node 2 relative to node 1 along
 * the element axis `ax` (1 = y, 2 = z):
 *   free rotations (condensed out): the string value N/l;
 *   clamped rotations: 6N/(5l) + 12 EI/l^3 (cubic shape).
 * Returns the worst relative error of the two; also checks the rotational
 * block N L0/30 [4 -1; -1 4] + EI/L0 [4 2; 2 4]. */
static double bt_string_error(double EI, int opts, double *kfree, double *kclamp)
{
  const bt_case *c = &bt_cases[2];
  beam_section s = c->s;
  s.EIy = s.EIz = EI;
  const double L = c->L, L0 = L / (1.0 + c->tension / s.EA);
  double E0[9];
  bt_tilted_frame(E0);
  bt_elem e;
  bt_reference(&s, L, L0, E0, &e);
  double f[12], K[144], Ke[144];
  beam_corot_local loc;
  bt_eval(&e, opts, f, K, &loc);
  bt_to_frame(E0, K, Ke);
  const double N = loc.N;
  double worst = 0;
  for (int ax = 1; ax < 3; ax++) {
    /* node 1 fixed; node 2 offset along ax; the rotations either free
     * (condensed out by Gaussian elimination; no pivoting needed, K_rr is
     * SPD) or clamped.  The twist of node 1 stays fixed: a rigid rotation
     * about the chord has no stiffness. */
    const int t = 6 + ax;
    const int r[5] = { 4, 5, 9, 10, 11 };
    double A[5][6];
    for (int i = 0; i < 5; i++) {
      for (int j = 0; j < 5; j++) A[i][j] = Ke[12 * r[i] + r[j]];
      A[i][5] = Ke[12 * r[i] + t];
    }
    double piv_min = INFINITY, piv_max = 0;
    for (int k = 0; k < 5; k++) {
      piv_min = fmin(piv_min, fabs(A[k][k]));
      piv_max = fmax(piv_max, fabs(A[k][k]));
      for (int i = k + 1; i < 5; i++) {
        const double m = A[i][k] / A[k][k];
        for (int j = k; j < 6; j++) A[i][j] -= m * A[k][j];
      }
    }
    double x[5];
    for (int i = 4; i >= 0; i--) {
      double acc = A[i][5];
      for (int j = i + 1; j < 5; j++) acc -= A[i][j] * x[j];
      x[i] = acc / A[i][i];
    }
    double kf = Ke[12 * t + t];
    for (int i = 0; i < 5; i++) kf -= Ke[12 * t + r[i]] * x[i];
    if (!(piv_min > 1e-12 * piv_max)) kf = NAN; /* singular rotational block */
    const double kc = Ke[12 * t + t];
    const double ln = loc.length;
    /* 6N/(5l) + 12EI/l^3 when l = L0; the chord terms use l, the local ones L0 */
    const double kf_ref = N / ln, kc_ref = N / ln + (N * L0 / 5.0 + 12.0 * EI / L0) / (ln * ln);
    worst = fmax(worst, fabs(kf - kf_ref) / kf_ref);
    worst = fmax(worst, fabs(kc - kc_ref) / kc_ref);
    if (isnan(kf)) worst = INFINITY;
    if (ax == 1) {
      *kfree = kf;
      *kclamp = kc;
    }
    /* rotational block in the bending plane of ax: rotation about the other
     * transverse axis (3 - ax) + 0: y offset -> tz (index 5, 11), z -> ty */
    const int a1 = (ax == 1) ? 5 : 4, a2 = a1 + 6;
    const double g = N * L0 / 30.0, b = EI / L0;
    const double ref11 = 4 * g + 4 * b, ref12 = -g + 2 * b;
    worst = fmax(worst, fabs(Ke[12 * a1 + a1] - ref11) / ref11);
    worst = fmax(worst, fabs(Ke[12 * a2 + a2] - ref11) / ref11);
    worst = fmax(worst, fabs(Ke[12 * a1 + a2] - ref12) / ref11);
  }
  return worst;
}

Test(beam, taut_string_lateral_stiffness)
{
  double kf, kc;
  /* EI = 0 exactly: the rotations of a string are held only by the bowing
   * term, and the condensed stiffness is the string's N/l */
  const double e0 = bt_string_error(0.0, 0, &kf, &kc);
  cr_log_info("beam string EI=0: free %.6g N/m, clamped %.6g N/m, error %.2e\n", kf, kc, e0);
  cr_assert_lt(e0, 1e-9, "string stiffness with EI = 0: error %g", e0);
  /* the benchmark cable's EI = 740 */
  const double e1 = bt_string_error(740.0, 0, &kf, &kc);
  cr_log_info("beam string EI=740: free %.6g N/m, clamped %.6g N/m, error %.2e\n", kf, kc, e1);
  cr_assert_lt(e1, 1e-9, "string stiffness with EI = 740: error %g", e1);
}

/* The string and geometric-stiffness checks must go red without the bowing
 * term or without the D N term. */
Test(beam, string_checks_reject_mutants)
{
  double kf, kc;
  const int mut[2] = { BEAM_OPT_NO_BOWING, BEAM_OPT_NO_DN };
  for (int k = 0; k < 2; k++) {
    const double e0 = bt_string_error(0.0, mut[k], &kf, &kc);
    const double e1 = bt_string_error(740.0, mut[k], &kf, &kc);
    const double eg = bt_geometric_error(mut[k]);
    cr_log_info("beam mutant %d: string errors %.2e (EI=0), %.2e (EI=740), geometric %.2e\n",
                mut[k], e0, e1, eg);
    cr_assert_gt(e0, 0.1, "mutant %d passes the EI=0 string check", mut[k]);
    cr_assert_gt(e1, 0.1, "mutant %d passes the EI=740 string check", mut[k]);
    cr_assert_gt(eg, 1e-6, "mutant %d passes the geometric stiffness check", mut[k]);
  }
}

/* ---------------------------------------------------------------------- */
/* limits of the formulation                                               */

Test(beam, reports_local_rotation_near_pi)
{
  const beam_section s = { 2.0e6, 30.0, 50.0, 20.0 };
  double E0[9];
  bt_tilted_frame(E0);
  /* node 2 bent about the local y axis (which keeps q along E0 e2, so the
   * frame stays E0): local rotation alpha, flagged beyond 0.95 pi */
  const double alphas[2] = { 0.93 * M_PI, 0.97 * M_PI };
  for (int k = 0; k < 2; k++) {
    bt_elem e;
    bt_reference(&s, 2.0, 2.0, E0, &e);
    double w[3];
    for (int i = 0; i < 3; i++) w[i] = alphas[k] * E0[3 * i + 1];
    so3_exp(w, e.R2);
    double f[12], K[144];
    beam_corot_local loc;
    const int rc = bt_eval(&e, 0, f, K, &loc);
    cr_assert_eq(rc, k, "alpha = %g pi: return %d", alphas[k] / M_PI, rc);
    cr_assert_lt(fabs(loc.theta2[1] - alphas[k]), 1e-12);
    for (int i = 0; i < 12; i++) cr_assert(isfinite(f[i]));
  }
  /* a twist phi between the nodes: the frame takes the mean, local twists
   * +-phi/2; at phi = pi the mean y-axis vanishes and the frame flips, so a
   * twist beyond 0.95 pi is flagged too */
  const double phis[2] = { 0.9 * M_PI, 0.97 * M_PI };
  for (int k = 0; k < 2; k++) {
    bt_elem e;
    bt_reference(&s, 2.0, 2.0, E0, &e);
    double w[3];
    for (int i = 0; i < 3; i++) w[i] = phis[k] * E0[3 * i];
    so3_exp(w, e.R2);
    double f[12], K[144];
    const int rc = bt_eval(&e, 0, f, K, NULL);
    cr_assert_eq(rc, k, "twist %g pi: return %d", phis[k] / M_PI, rc);
    for (int i = 0; i < 12; i++) cr_assert(isfinite(f[i]));
  }
  /* coincident nodes: flagged, no NaN */
  bt_elem e;
  bt_reference(&s, 2.0, 2.0, E0, &e);
  memcpy(e.x2, e.x1, sizeof e.x1);
  double f[12], K[144];
  cr_assert_eq(bt_eval(&e, 0, f, K, NULL), 1);
  for (int i = 0; i < 12; i++) cr_assert_eq(f[i], 0.0);
}

/* ---------------------------------------------------------------------- */
/* the tangent term by term (beam_corot_terms.h)                            */

/* f = E (r_l N + P^T Tb^T m_bar): by the product rule dK is the sum of the
 * variations of one factor each, the others frozen at the base state:
 *   (1) N, m_bar through a(d) (K_l)      (2) Tb^T = Ts^-T(theta(d))
 *   (3) E r_l = [-r1 0 r1 0] under N     (4) E under Q = P^T m
 *   (5) P^T under m.
 * bt_term_factor evaluates that factor at a perturbed state; its central
 * differences must equal the term's function. */
typedef struct {
  const double *T1, *T2, *a0;    /* reference triads, reference local rotations */
  beam_corot_kin k;
  double N, fl[7], Kl[49], Ti1[9], Ti2[9], m[6], Q[12];
} bt_base;

static void bt_local_of(const bt_elem *e, const bt_base *b, const beam_corot_kin *k,
                        double fl[7], double Kl[49], double *N)
{
  const double a[7] = { k->ln - e->L0, k->th1[0], k->th1[1], k->th1[2],
                        k->th2[0], k->th2[1], k->th2[2] };
  *N = beam_local_eval_ref(&e->s, e->L0, a, b->a0, 0, fl, Kl);
}

static void bt_base_eval(const bt_elem *e, const beam_curvature *cv, bt_base *b)
{
  static const double zero[7] = { 0 };
  static double a0[7];
  b->T1 = cv ? cv->T1 : e->E0;
  b->T2 = cv ? cv->T2 : e->E0;
  if (cv) {
    a0[0] = 0.0;
    memcpy(a0 + 1, cv->th01, sizeof cv->th01);
    memcpy(a0 + 4, cv->th02, sizeof cv->th02);
  }
  b->a0 = cv ? a0 : zero;
  cr_assert_geq(beam_corot_kinematics(e->x1, e->x2, e->R1, e->R2, b->T1, b->T2, &b->k), 0);
  bt_local_of(e, b, &b->k, b->fl, b->Kl, &b->N);
  so3_tangent_inv(b->k.th1, b->Ti1);
  so3_tangent_inv(b->k.th2, b->Ti2);
  mat3_tvec(b->Ti1, b->fl + 1, b->m);
  mat3_tvec(b->Ti2, b->fl + 4, b->m + 3);
  double fl12[12];
  beam_corot_force_local(&b->k, b->N, b->m, b->Q, fl12);
}

static void bt_term_factor(int term, const bt_elem *e, const bt_base *b, double g[12])
{
  beam_corot_kin k;
  beam_corot_kinematics(e->x1, e->x2, e->R1, e->R2, b->T1, b->T2, &k);
  const double *Rr = b->k.Rr, zero6[6] = { 0 };
  double v[12], Q[12], m[6], fl[7], N, Ti[9];
  switch (term) {
  case 1:  /* N and m_bar at a(d), Ts^-T, P, E frozen */
    bt_local_of(e, b, &k, fl, NULL, &N);
    mat3_tvec(b->Ti1, fl + 1, m);
    mat3_tvec(b->Ti2, fl + 4, m + 3);
    beam_corot_force_local(&b->k, N, m, Q, v);
    break;
  case 2:  /* Ts^-T(theta(d)) at the base m_bar */
    so3_tangent_inv(k.th1, Ti);
    mat3_tvec(Ti, b->fl + 1, m);
    so3_tangent_inv(k.th2, Ti);
    mat3_tvec(Ti, b->fl + 4, m + 3);
    beam_corot_force_local(&b->k, 0.0, m, Q, v);
    break;
  case 3:  /* the chord r1(d) under the base N */
    beam_corot_force_local(&k, b->N, zero6, Q, v);
    Rr = k.Rr;
    break;
  case 4:  /* the frame E(d) under the base Q = P^T m */
    memcpy(v, b->Q, sizeof v);
    Rr = k.Rr;
    break;
  default: /* 5: P(d)^T at the base m, local components */
    beam_corot_force_local(&k, 0.0, b->m, v, Q);
    break;
  }
  bt_rot12(Rr, v, g);
}

static void bt_term_tangent(int term, const bt_base *b, double K[144])
{
  double Kc[12][12] = { { 0 } };
  switch (term) {
  case 1: beam_corot_k_material(&b->k, b->Kl, b->Ti1, b->Ti2, Kc); break;
  case 2: beam_corot_k_h(&b->k, b->fl + 1, b->Ti1, b->Ti2, Kc); break;
  case 3: beam_corot_k_dn(&b->k, b->N, Kc); break;
  case 4: beam_corot_k_frame(&b->k, b->Q, Kc); break;
  default: beam_corot_k_dg(&b->k, b->m, Kc); break;
  }
  beam_corot_to_global(b->k.Rr, Kc, K);
}

/* A random curved reference for e: nodal tangents up to 0.3 rad off E0 e1. */
static void bt_random_curvature(const bt_elem *e, beam_curvature *cv)
{
  const double X1[3] = { 0, 0, 0 };
  double X2[3], t1[3], t2[3], w[3], C[9];
  const double e1[3] = { e->E0[0], e->E0[3], e->E0[6] };
  for (int i = 0; i < 3; i++) X2[i] = e->L0 * e1[i];
  bt_vec(0.3, w);
  so3_exp(w, C);
  mat3_vec(C, e1, t1);
  bt_vec(0.3, w);
  so3_exp(w, C);
  mat3_vec(C, e1, t2);
  cr_assert_eq(beam_curvature_init(cv, e->E0, X1, X2, t1, t2), 0);
}

/* Worst relative error of term `term` against the central differences of its
 * factor over straight and curved random states (local rotations up to 0.4
 * and 1.2 rad, the three sections). */
static double bt_term_error(int term)
{
  double worst = 0.0;
  for (unsigned ic = 0; ic < sizeof bt_cases / sizeof bt_cases[0]; ic++)
    for (int rep = 0; rep < 8; rep++) {
      bt_elem e;
      bt_random_state(&bt_cases[ic], rep < 4 ? 0.4 : 1.2, 0.05, &e);
      beam_curvature cv;
      bt_random_curvature(&e, &cv);
      for (int curved = 0; curved < 2; curved++) {
        bt_base b;
        bt_base_eval(&e, curved ? &cv : NULL, &b);
        double K[144], Kfd[144], gp[12], gm[12];
        const double hx = 1e-6 * b.k.ln, hw = 1e-6;
        bt_term_tangent(term, &b, K);
        for (int col = 0; col < 12; col++) {
          const int rot = (col % 6) >= 3;
          const bt_elem ep = bt_perturbed(&e, col, 1, hx, hw);
          const bt_elem em = bt_perturbed(&e, col, -1, hx, hw);
          bt_term_factor(term, &ep, &b, gp);
          bt_term_factor(term, &em, &b, gm);
          for (int row = 0; row < 12; row++)
            Kfd[12 * row + col] = (gp[row] - gm[row]) / (2.0 * (rot ? hw : hx));
        }
        const bt_err r = bt_compare(K, Kfd);
        cr_assert(isfinite(r.fro), "term %d: zero tangent", term);
        worst = fmax(worst, fmax(r.fro, r.ent));
      }
    }
  cr_log_info("beam tangent term %d vs FD of its factor (48 states): %.2e\n", term, worst);
  return worst;
}

Test(beam_terms, k1_material_is_the_variation_of_the_local_forces)
{
  cr_assert_lt(bt_term_error(1), 1e-6);
}

Test(beam_terms, k2_kh_is_the_variation_of_ts_inverse_transpose)
{
  cr_assert_lt(bt_term_error(2), 1e-6);
}

Test(beam_terms, k3_dn_is_the_turning_chord_under_n)
{
  cr_assert_lt(bt_term_error(3), 1e-6);
}

Test(beam_terms, k4_frame_is_the_turning_frame_under_q)
{
  cr_assert_lt(bt_term_error(4), 1e-6);
}

Test(beam_terms, k5_dg_is_the_variation_of_p_at_fixed_m)
{
  cr_assert_lt(bt_term_error(5), 1e-6);
}

/* The element is the sum of its terms (the composition in beam_corot.c). */
Test(beam_terms, five_terms_sum_to_the_element_tangent)
{
  double worst = 0.0;
  for (int rep = 0; rep < 6; rep++) {
    bt_elem e;
    bt_random_state(&bt_cases[rep % 3], 1.2, 0.05, &e);
    beam_curvature cv;
    bt_random_curvature(&e, &cv);
    for (int curved = 0; curved < 2; curved++) {
      bt_base b;
      bt_base_eval(&e, curved ? &cv : NULL, &b);
      double K[144], Kt[144], sum[144] = { 0 }, f[12];
      beam_corot_eval_opt(&e.s, e.L0, e.E0, e.x1, e.x2, e.R1, e.R2, curved ? &cv : NULL, 0,
                          f, K, NULL);
      for (int t = 1; t <= 5; t++) {
        bt_term_tangent(t, &b, Kt);
        for (int i = 0; i < 144; i++) sum[i] += Kt[i];
      }
      worst = fmax(worst, bt_maxrel(sum, K));
    }
  }
  cr_log_info("beam tangent = sum of the five terms: %.2e\n", worst);
  cr_assert_lt(worst, 1e-13);
}
