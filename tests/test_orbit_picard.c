/*
 * test_orbit_picard.c -- Newton-Picard shooting (orbit_picard.h) and its
 * subspace iteration (orbit_subspace.h), issue 23:
 *   - the subspace iteration with Schur-Rayleigh-Ritz on a known
 *     non-normal matrix finds its dominant eigenvalues, keeps every one of
 *     modulus >= rho (and a guard), and survives a change of scales;
 *   - the Ritz values of the block Krylov space of two steps
 *     (orbit_subspace_krylov_ritz) converge faster than the basis's, and
 *     fail with the wrong step's images;
 *   - the Newton-Picard orbit equals the dense one (period, state,
 *     amplitude) and its multipliers the dense dgeev ones, none of modulus
 *     >= rho missing;
 *   - a subspace carried from another orbit (the warm start of a branch)
 *     is brought up to date: the multipliers are the new orbit's, while
 *     the old subspace's are not (a stale subspace would fail);
 *   - the subcritical branch with Newton-Picard finds the dense branch's
 *     fold and stability.
 * Model: the fast Den Hartog cable of test_orbit.c (8 elements, 5 %
 * damping, D = 0.3 m).
 */
#include <criterion/criterion.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/orbits/floquet.h"
#include "analysis/orbits/orbit_branch.h"
#include "analysis/orbits/orbit_picard.h"
#include "analysis/orbits/orbit_subspace.h"
#include "test_orbit_util.h"
#include "test_util.h"

static double urand(unsigned long *s)
{
  *s = *s * 6364136223846793005ul + 1442695040888963407ul;
  return (double)((*s >> 11) & 0xFFFFFFFFul) / 4294967296.0 - 0.5;
}

/* M = X B X^-1, B block diagonal with the wanted eigenvalues, X = I + 0.3 R
 * (non-normal); X^-1 by Gauss-Jordan (small, well conditioned). */
static void known_matrix(int n, const double *mod, const double *arg, int nev, double *M)
{
  double *X = calloc((size_t)n * n, sizeof *X), *Xi = calloc((size_t)n * n, sizeof *Xi);
  double *B = calloc((size_t)n * n, sizeof *B), *T = calloc((size_t)n * n, sizeof *T);
  cr_assert(X && Xi && B && T);
  unsigned long s = 7;
  for (int i = 0; i < n; i++) {
    for (int j = 0; j < n; j++) X[(size_t)j * n + i] = (i == j) + 0.3 * urand(&s);
    Xi[(size_t)i * n + i] = 1.0;
  }
  int k = 0;
  for (int e = 0; e < nev; e++) {
    if (arg[e] == 0.0) { B[(size_t)k * n + k] = mod[e]; k++; continue; }
    const double re = mod[e] * cos(arg[e]), im = mod[e] * sin(arg[e]);
    B[(size_t)k * n + k] = re; B[(size_t)(k + 1) * n + k + 1] = re;
    B[(size_t)(k + 1) * n + k] = im; B[(size_t)k * n + k + 1] = -im;
    k += 2;
  }
  cr_assert_eq(k, n);
  /* Xi = X^-1 (Gauss-Jordan with partial pivoting on a copy) */
  double *A = malloc((size_t)n * n * sizeof *A);
  memcpy(A, X, (size_t)n * n * sizeof *A);
  for (int c = 0; c < n; c++) {
    int piv = c;
    for (int r = c + 1; r < n; r++) if (fabs(A[(size_t)c * n + r]) > fabs(A[(size_t)c * n + piv])) piv = r;
    for (int j = 0; j < n; j++) {
      double t = A[(size_t)j * n + c]; A[(size_t)j * n + c] = A[(size_t)j * n + piv]; A[(size_t)j * n + piv] = t;
      t = Xi[(size_t)j * n + c]; Xi[(size_t)j * n + c] = Xi[(size_t)j * n + piv]; Xi[(size_t)j * n + piv] = t;
    }
    const double d = A[(size_t)c * n + c];
    for (int j = 0; j < n; j++) { A[(size_t)j * n + c] /= d; Xi[(size_t)j * n + c] /= d; }
    for (int r = 0; r < n; r++) {
      if (r == c) continue;
      const double f = A[(size_t)c * n + r];
      for (int j = 0; j < n; j++) { A[(size_t)j * n + r] -= f * A[(size_t)j * n + c]; Xi[(size_t)j * n + r] -= f * Xi[(size_t)j * n + c]; }
    }
  }
  /* M = X B Xi */
  for (int j = 0; j < n; j++)
    for (int i = 0; i < n; i++) {
      double t = 0.0;
      for (int l = 0; l < n; l++) t += X[(size_t)l * n + i] * B[(size_t)j * n + l];
      T[(size_t)j * n + i] = t;
    }
  for (int j = 0; j < n; j++)
    for (int i = 0; i < n; i++) {
      double t = 0.0;
      for (int l = 0; l < n; l++) t += T[(size_t)l * n + i] * Xi[(size_t)j * n + l];
      M[(size_t)j * n + i] = t;
    }
  free(X); free(Xi); free(B); free(T); free(A);
}

static void apply(int n, const double *M, const orbit_subspace *s, double *Z)
{
  for (int j = 0; j < s->p; j++)
    for (int i = 0; i < n; i++) {
      double t = 0.0;
      for (int l = 0; l < n; l++) t += M[(size_t)l * n + i] * s->V[(size_t)j * n + l];
      Z[(size_t)j * n + i] = t;
    }
}

/* The 40 x 40 test matrix of known_matrix: 8 eigenvalues of modulus >= 0.5
 * (1, 0.97 e^{+-0.3i}, 0.9, -0.85, 0.7 e^{+-i}, 0.55), 32 below 0.4. */
enum { KNOWN_N = 40 };
static double *known_test_matrix(void)
{
  double mod[KNOWN_N], arg[KNOWN_N];
  int nev = 0;
  const double big_mod[] = { 1.0, 0.97, 0.9, -0.85, 0.7, 0.55 }, big_arg[] = { 0.0, 0.3, 0.0, 0.0, 1.0, 0.0 };
  for (int e = 0; e < 6; e++) { mod[nev] = big_mod[e]; arg[nev] = big_arg[e]; nev++; }
  for (int e = 0; e < 16; e++) { mod[nev] = 0.4 * pow(0.7, e); arg[nev] = (e % 3) * 0.7; nev++; }
  int dim = 0;
  for (int e = 0; e < nev; e++) dim += arg[e] == 0.0 ? 1 : 2;
  while (dim < KNOWN_N) { mod[nev] = 1e-3 * (dim + 1); arg[nev] = 0.0; nev++; dim++; }
  double *M = malloc((size_t)KNOWN_N * KNOWN_N * sizeof *M);
  cr_assert_not_null(M);
  known_matrix(KNOWN_N, mod, arg, nev, M);
  return M;
}

/* Its 8 dominant eigenvalues, modulus descending, +im first in a pair. */
static void known_dominant(double *re, double *im)
{
  const double r[8] = { 1.0, 0.97 * cos(0.3), 0.97 * cos(0.3), 0.9, -0.85, 0.7 * cos(1.0), 0.7 * cos(1.0), 0.55 };
  const double i8[8] = { 0.0, 0.97 * sin(0.3), -0.97 * sin(0.3), 0.0, 0.0, 0.7 * sin(1.0), -0.7 * sin(1.0), 0.0 };
  memcpy(re, r, sizeof r);
  memcpy(im, i8, sizeof i8);
}

Test(orbit_picard, subspace_iteration_on_a_known_matrix)
{
  enum { N = KNOWN_N };
  double *M = known_test_matrix(), ones[N];
  for (int i = 0; i < N; i++) ones[i] = 1.0;
  orbit_subspace *s = orbit_subspace_new(N, N, ones);
  cr_assert_not_null(s);
  s->grow = 6;              /* start: random columns only */
  char err[256];
  for (int k = 0; k < 80; k++) {
    orbit_subspace_power(s);
    apply(N, M, s, s->Z);
    s->have_z = 1;
    cr_assert_eq(orbit_subspace_ritz(s, err, sizeof err), 0, "%s", err);
    orbit_subspace_adapt(s, 0.5, 3, N);
  }
  double want_re[8], want_im[8];
  known_dominant(want_re, want_im);
  double worst = 0.0;
  for (int i = 0; i < 8; i++) worst = fmax(worst, hypot(s->wr[i] - want_re[i], s->wi[i] - want_im[i]));
  cr_log_info("p = %d, the 8 dominant Ritz values within %.2e, resid %.2e, |mu_p| %.3f", s->p, worst, s->resid,
              hypot(s->wr[s->p - 1], s->wi[s->p - 1]));
  cr_assert(worst < 1e-10, "dominant Ritz values off by %g", worst);
  cr_assert(s->p >= 8 + 3 && s->p <= 8 + 4, "p = %d (8 of modulus >= 0.5, guard 3)", s->p);
  cr_assert(hypot(s->wr[8], s->wi[8]) < 0.5, "the 9th Ritz value %g is not below rho", hypot(s->wr[8], s->wi[8]));
  /* new scales: the same invariant subspace, so the same Ritz values */
  double sig[N];
  unsigned long sd = 3;
  for (int i = 0; i < N; i++) sig[i] = exp(2.0 * urand(&sd));
  cr_assert_eq(orbit_subspace_rescale(s, sig, err, sizeof err), 0, "%s", err);
  double w2 = 0.0;
  for (int i = 0; i < 8; i++) w2 = fmax(w2, hypot(s->wr[i] - want_re[i], s->wi[i] - want_im[i]));
  cr_log_info("after the change of scales: within %.2e", w2);
  cr_assert(w2 < 1e-8, "rescaled Ritz values off by %g", w2);
  orbit_subspace_free(s);
  free(M);
}

/* The block Krylov values of two steps against the basis's own, on the
 * known matrix of the test above with a basis of 12 (8 eigenvalues of
 * modulus >= 0.55, the next 0.4): the basis's values converge as powers
 * of 0.4 / 0.55 per step, the union of two steps' (24 columns, the next
 * eigenvalues of the union's reach 0.4 * 0.7^5 = 0.067) much faster.
 * Images from the wrong step (Zp of the pairs after, not before) must
 * fail: the union's Rayleigh quotient is then no projection of M. */
Test(orbit_picard, krylov_values_of_two_steps_beat_the_basis)
{
  enum { N = KNOWN_N, P = 12, STEPS = 8 };
  double *M = known_test_matrix(), ones[N];
  double *Vk = malloc((size_t)2 * N * P * sizeof *Vk), *Zk = Vk + (size_t)N * P, kr[2 * P], ki[2 * P];
  cr_assert_not_null(Vk);
  for (int i = 0; i < N; i++) ones[i] = 1.0;
  orbit_subspace *s = orbit_subspace_new(N, P, ones);
  cr_assert_not_null(s);
  s->grow = P;
  double want_re[8], want_im[8];
  known_dominant(want_re, want_im);
  char err[256];
  double eb = 0.0, ek = 0.0;
  int pp = 0;
  for (int k = 0; k < STEPS; k++) {
    pp = s->p;
    memcpy(Vk, s->V, (size_t)N * pp * sizeof *Vk);
    memcpy(Zk, s->Z, (size_t)N * pp * sizeof *Zk);
    orbit_subspace_power(s);
    apply(N, M, s, s->Z);
    s->have_z = 1;
    cr_assert_eq(orbit_subspace_ritz(s, err, sizeof err), 0, "%s", err);
    if (k == 0) continue;   /* no pairs of a step before yet */
    const int m = orbit_subspace_krylov_ritz(s, Vk, Zk, pp, kr, ki, err, sizeof err);
    cr_assert(m >= 8, "%d Krylov values: %s", m, err);
    eb = ek = 0.0;
    for (int i = 0; i < 8; i++) {
      eb = fmax(eb, hypot(s->wr[i] - want_re[i], s->wi[i] - want_im[i]));
      ek = fmax(ek, hypot(kr[i] - want_re[i], ki[i] - want_im[i]));
    }
    cr_log_info("step %d: the 8 dominant values within %.2e (basis of %d) and %.2e (Krylov, %d)", k, eb, s->p, ek, m);
  }
  /* seen: 1.1e-8 against the basis's 1.4e-5 after 8 steps */
  cr_assert(ek < 1e-7, "Krylov values off by %g after %d steps", ek, STEPS);
  cr_assert(ek < 1e-2 * eb, "Krylov values %g, the basis's %g: no gain", ek, eb);
  /* the images of the wrong pairs: the current Z in place of the kept one */
  const int mbad = orbit_subspace_krylov_ritz(s, Vk, s->Z, pp, kr, ki, err, sizeof err);
  double eb2 = 0.0;
  for (int i = 0; i < 8 && i < mbad; i++) eb2 = fmax(eb2, hypot(kr[i] - want_re[i], ki[i] - want_im[i]));
  cr_log_info("with the wrong images: %.2e", eb2);
  cr_assert(eb2 > 1e-3, "wrong images gave values within %g", eb2);
  orbit_subspace_free(s);
  free(M); free(Vk);
}

/* ---- against the dense monodromy on the Den Hartog test cable ---------------- */

static orbit_ctx *ctx_with(gallop_model *m, int newton)
{
  orbit_options o;
  orbit_options_default(&o);
  o.rtol = 1e-10;
  o.atol = 1e-12;
  o.ftol = 1e-9;
  o.newton = newton;
  o.np_band = 0.5;          /* every multiplier >= 0.5 to np_ritz_tol (the comparison below), */
  o.np_ritz_res = 1e-7;     /* by their changes (to 1e-8), not the residual's shortcut */
  o.np_ritz_tol = 1e-8;
  o.np_srr_max = 30;
  return orbit_test_ctx(m, &o);
}

/* Every dense multiplier of modulus >= rho has a Ritz value within tol of
 * it, and as many Ritz values as dense ones are >= rho; the worst distance. */
static double compare_multipliers(const floquet_result *dense, const orbit_solution *np, double rho, double tol)
{
  double worst = 0.0;
  int nbig = 0, npbig = 0;
  for (int i = 0; i < np->nmult; i++) npbig += hypot(np->mult_re[i], np->mult_im[i]) >= rho;
  for (int i = 0; i < dense->n; i++) {
    if (hypot(dense->re[i], dense->im[i]) < rho) continue;
    nbig++;
    double best = INFINITY;
    for (int j = 0; j < np->nmult; j++)
      best = fmin(best, hypot(dense->re[i] - np->mult_re[j], dense->im[i] - np->mult_im[j]));
    worst = fmax(worst, best);
    cr_expect(best < tol, "dense multiplier %.8f%+.8fi: nearest Ritz value %.3g away", dense->re[i], dense->im[i], best);
  }
  cr_expect_eq(npbig, nbig, "%d Ritz values >= %g, %d dense multipliers", npbig, rho, nbig);
  return worst;
}

static void settled_start(orbit_ctx *c, double W, double *x, double *T)
{
  char err[1024];
  sweep_state st;
  cr_assert_eq(orbit_start_settle(c, W, x, T, &st, err, sizeof err), 0, "%s", err);
}

Test(orbit_picard, picard_orbit_and_multipliers_equal_the_dense_ones, .timeout = 240)
{
  gallop_model *m = orbit_test_den_hartog("den_hartog.csv");
  double f;
  const double W = 1.1 * orbit_test_onset(m, &f);
  orbit_ctx *cd = ctx_with(m, ORBIT_NEWTON_DENSE), *cp = ctx_with(m, ORBIT_NEWTON_PICARD);
  const int nd = cd->nd;
  double *x = malloc(nd * sizeof *x), T;
  settled_start(cd, W, x, &T);
  memcpy(cp->scale, cd->scale, nd * sizeof *cd->scale);
  memcpy(cp->yalg, cd->yalg, cd->n * sizeof *cd->yalg);
  char err[1024];
  cr_assert_eq(orbit_move_to(cp, W, err, sizeof err), 0, "%s", err);
  orbit_solution sd, sp;
  cr_assert_eq(orbit_solve(cd, W, x, T, &sd), 0, "dense: %s", sd.why);
  cr_assert_eq(orbit_solve(cp, W, x, T, &sp), 0, "Newton-Picard: %s", sp.why);
  cr_assert(sp.picard && !sp.M && sp.nmult > 0);
  double dx = 0.0;
  for (int k = 0; k < nd; k++) dx = fmax(dx, fabs(sd.x[k] - sp.x[k]) / cd->scale[k]);
  orbit_measures md, mp;
  cr_assert_eq(orbit_measure(cd, sd.x, sd.T, W, &md, NULL, NULL, err, sizeof err), 0, "%s", err);
  cr_assert_eq(orbit_measure(cp, sp.x, sp.T, W, &mp, NULL, NULL, err, sizeof err), 0, "%s", err);
  floquet_result fd, fp;
  cr_assert_eq(floquet_compute(nd, sd.M, &fd, err, sizeof err), 0, "%s", err);
  cr_assert_eq(orbit_solution_floquet(cp, &sp, &fp, err, sizeof err), 0, "%s", err);
  const double wm = compare_multipliers(&fd, &sp, cp->o.np_rho, 1e-6);
  cr_log_info("W = %.4f: T %.10f / %.10f s, A %.9f / %.9f m, state %.2e (scaled), multipliers >= %.1f within %.2e; "
              "subspace %d (%d >= rho), %ld block flows, %d iterations (dense %d), trivial %.1e / %.1e",
              W, sd.T, sp.T, md.amplitude_quarter, mp.amplitude_quarter, dx, cp->o.np_rho, wm, sp.subspace,
              sp.subspace_big, sp.block_flows, sp.newton_iters, sd.newton_iters, fd.trivial_distance,
              fp.trivial_distance);
  /* accepted at a flow at the full tolerances, not at a block flow of
   * jac_tol's (the first one's, 100 times looser): a plain flow from the
   * solution closes within a few ftol (a jac_tol residual would be ~1e-8) */
  double *xT = malloc(nd * sizeof *xT), res = 0.0;
  cr_assert_eq(orbit_flow(cp, sp.x, sp.T, W, xT, NULL, NULL, NULL, NULL, err, sizeof err), 0, "%s", err);
  for (int k = 0; k < nd; k++) res = fmax(res, fabs(xT[k] - sp.x[k]) / cp->scale[k]);
  free(xT);
  cr_log_info("the solution's residual from a plain flow: %.2e (ftol %.0e)", res, cp->o.ftol);
  cr_assert(res < 3.0 * cp->o.ftol, "residual %g from a plain flow, ftol %g", res, cp->o.ftol);
  cr_assert(fabs(sd.T - sp.T) < 1e-8 * sd.T, "period %.12f against %.12f", sp.T, sd.T);
  cr_assert(dx < 1e-6, "state %g apart (scaled)", dx);
  cr_assert(fabs(md.amplitude_quarter - mp.amplitude_quarter) < 1e-7 * md.amplitude_quarter);
  cr_assert(fp.trivial_distance < 1e-6 && fp.stable == fd.stable && fp.n_pos == fd.n_pos && fp.n_neg == fd.n_neg &&
            fp.n_cpx == fd.n_cpx);
  cr_assert(fabs(fp.max_modulus - fd.max_modulus) < 1e-6, "largest other modulus %.9f / %.9f", fp.max_modulus,
            fd.max_modulus);
  floquet_free(&fd); floquet_free(&fp);
  orbit_solution_free(&sd); orbit_solution_free(&sp);
  free(x);
  orbit_free(cd); orbit_free(cp);
  model_free(m);
}

/* The subspace of the orbit at 1.03 W_cr carried to the orbit at 1.4 W_cr
 * (a branch's warm start): the solve there must bring it up to date.  The
 * old subspace's Ritz values are far from the new orbit's multipliers, so
 * a code that kept them (a stale subspace) fails the comparison. */
Test(orbit_picard, a_subspace_carried_to_another_orbit_is_updated, .timeout = 240)
{
  gallop_model *m = orbit_test_den_hartog("den_hartog.csv");
  double f;
  const double Wcr = orbit_test_onset(m, &f), W1 = 1.03 * Wcr, W2 = 1.4 * Wcr;
  orbit_ctx *cd = ctx_with(m, ORBIT_NEWTON_DENSE), *cp = ctx_with(m, ORBIT_NEWTON_PICARD);
  const int nd = cd->nd;
  double *x = malloc(nd * sizeof *x), T;
  orbit_solution s1, sd, sp;
  settled_start(cp, W1, x, &T);
  cr_assert_eq(orbit_solve(cp, W1, x, T, &s1), 0, "W1: %s", s1.why);
  settled_start(cd, W2, x, &T);
  memcpy(cp->scale, cd->scale, nd * sizeof *cd->scale);
  memcpy(cp->yalg, cd->yalg, cd->n * sizeof *cd->yalg);
  char err[1024];
  cr_assert_eq(orbit_move_to(cp, W2, err, sizeof err), 0, "%s", err);
  cr_assert_eq(orbit_solve(cd, W2, x, T, &sd), 0, "dense: %s", sd.why);
  cr_assert_eq(orbit_solve(cp, W2, x, T, &sp), 0, "Newton-Picard: %s", sp.why);
  floquet_result fd;
  cr_assert_eq(floquet_compute(nd, sd.M, &fd, err, sizeof err), 0, "%s", err);
  /* the stale one: W1's Ritz values against W2's dense multipliers */
  double stale = 0.0;
  for (int i = 0; i < fd.n; i++) {
    if (hypot(fd.re[i], fd.im[i]) < cp->o.np_rho) continue;
    double best = INFINITY;
    for (int j = 0; j < s1.nmult; j++) best = fmin(best, hypot(fd.re[i] - s1.mult_re[j], fd.im[i] - s1.mult_im[j]));
    stale = fmax(stale, best);
  }
  const double wm = compare_multipliers(&fd, &sp, cp->o.np_rho, 1e-6);
  cr_log_info("W1 = %.4f -> W2 = %.4f: updated Ritz values within %.2e of W2's dense multipliers, W1's %.2e; "
              "%ld block flows at W2", W1, W2, wm, stale, sp.block_flows);
  cr_assert(stale > 1e-3, "the test cannot tell a stale subspace: W1's Ritz values within %g", stale);
  cr_assert(fabs(sd.T - sp.T) < 1e-8 * sd.T);
  floquet_free(&fd);
  orbit_solution_free(&s1); orbit_solution_free(&sd); orbit_solution_free(&sp);
  free(x);
  orbit_free(cd); orbit_free(cp);
  model_free(m);
}

/* ---- a branch ------------------------------------------------------------------ */

typedef struct {
  int n;
  double W[64], A[64];
  int stable[64], npos[64];
  const char *bif[64];
} np_log;

static int log_point(void *ctx, const branch_point *p)
{
  np_log *l = ctx;
  if (l->n < 64) {
    l->W[l->n] = p->W;
    l->A[l->n] = p->m.amplitude_quarter;
    l->stable[l->n] = p->stable;
    l->npos[l->n] = p->n_pos;
    l->bif[l->n] = p->bifurcation;
    l->n++;
  }
  return 0;
}

static double subcritical_fold(int newton, np_log *l)
{
  gallop_model *m;
  double Wh, f;
  orbit_ctx *c = orbit_test_den_hartog_ctx("subcritical.csv", &m, &Wh, &f);
  c->o.newton = newton;
  branch_options bo;
  branch_options_default(&bo);
  bo.A = 2.0;
  bo.B = 5.6;
  bo.step.max_points = 20;
  bo.step.step = 8.0;
  memset(l, 0, sizeof *l);
  branch_result res;
  cr_assert_eq(branch_run(c, Wh, &bo, log_point, NULL, l, &res), 0, "%s", res.message);
  double Wf = NAN;
  for (int k = 0; k < l->n; k++) {
    cr_log_info("%s: W = %.5f A = %.4f %s %s", newton == ORBIT_NEWTON_PICARD ? "picard" : "dense", l->W[k], l->A[k],
                l->stable[k] ? "stable" : "unstable", l->bif[k]);
    if (!strcmp(l->bif[k], "fold") && isnan(Wf)) Wf = l->W[k];
  }
  orbit_free(c);
  model_free(m);
  return Wf;
}

Test(orbit_picard, picard_branch_finds_the_dense_fold, .timeout = 300)
{
  np_log ld, lp;
  const double Wd = subcritical_fold(ORBIT_NEWTON_DENSE, &ld), Wp = subcritical_fold(ORBIT_NEWTON_PICARD, &lp);
  cr_log_info("fold: dense %.5f m/s, Newton-Picard %.5f m/s", Wd, Wp);
  cr_assert(!isnan(Wd) && !isnan(Wp), "a fold missing (dense %g, Newton-Picard %g)", Wd, Wp);
  cr_assert(fabs(Wd - Wp) < 2e-3, "folds %.5f / %.5f m/s", Wd, Wp);
  /* unstable before the fold, stable after, in both */
  int seen = 0;
  for (int k = 1; k < lp.n; k++) {
    if (!strcmp(lp.bif[k], "fold")) { seen = 1; continue; }
    cr_assert_eq(lp.stable[k], seen, "Newton-Picard point %d (W = %.5f): %s", k, lp.W[k], lp.stable[k] ? "stable" : "unstable");
  }
}
