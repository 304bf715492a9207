/*
 * test_orbit.c -- periodic orbits by shooting (issue 11): the monodromy
 * matrix from IDAS sensitivities against central differences of the flow
 * map, the trivial Floquet multiplier of a converged orbit, and the orbit
 * integrated again by the IDA driver of `gallop run` for 20 periods.
 *
 * Model: den_hartog_taut.cfg on 8 elements (so that a sensitivity flow
 * takes about a second) with the fast variant of test_sweep.c (5 % damping
 * ratio, D = 0.3 m: onset unchanged, growth and decay 10 times faster, so
 * the orbit is strongly attracting and the shooting Jacobian well
 * conditioned a few per cent above onset).
 */
#include <criterion/criterion.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "analysis/orbits/floquet.h"
#include "analysis/stability/onset.h"
#include "analysis/orbits/orbit_shoot.h"
#include "test_orbit_util.h"
#include "test_util.h"

/* M from the sensitivities against (phi(x + h e_j) - phi(x - h e_j)) / 2h,
 * and d phi / dW against the same in W, at a point that is not on an orbit
 * (the flow map's derivative is checked, not a property of orbits). */
/* The point where the flow's derivatives are checked: the Den Hartog test
 * cable at W = FLOW_CHECK_W and tight tolerances, the least stable mode of
 * 0.1 m and its period (*x malloc'ed; the model in *m, freed by the caller
 * after the context). */
#define FLOW_CHECK_W 11.5
static orbit_ctx *flow_check_point(gallop_model **m, double **x, double *T)
{
  *m = orbit_test_den_hartog("den_hartog.csv");
  orbit_options o;
  orbit_options_default(&o);
  o.rtol = 1e-10;
  o.atol = 1e-12;
  orbit_ctx *c = orbit_test_ctx(*m, &o);
  char err[1024], name[64];
  *x = malloc(c->nd * sizeof **x);
  cr_assert_eq(orbit_start_mode(c, FLOW_CHECK_W, NULL, 0.1, *x, T, name, sizeof name, err, sizeof err), 0, "%s",
               err);
  return c;
}

Test(orbit, monodromy_against_central_differences, .timeout = 120)
{
  gallop_model *m;
  double *x, T;
  orbit_ctx *c = flow_check_point(&m, &x, &T);
  char err[1024];
  const double W = FLOW_CHECK_W;
  const int nd = c->nd;
  double *xp = malloc(nd * sizeof *xp), *xm = malloc(nd * sizeof *xm);
  double *fa = malloc(nd * sizeof *fa), *fb = malloc(nd * sizeof *fb), *M = malloc((size_t)nd * nd * sizeof *M);
  double *xW = malloc(nd * sizeof *xW), *xT = malloc(nd * sizeof *xT);
  cr_assert_eq(orbit_flow(c, x, T, W, xT, NULL, NULL, M, xW, err, sizeof err), 0, "%s", err);
  /* The scaled matrix (entry (i, j) times scale_j / scale_i: the kinds made
   * comparable) is compared entry by entry, relative to its largest entry:
   * the rotations relax within a period (multipliers ~ e^{-T/b}), so their
   * columns are small and a column-relative test would measure the noise of
   * the differences.  h = 1e-2 of each kind's size keeps that noise (rtol /
   * h) and the truncation error (h^2) well below 1e-5. */
  double Mmax = 0.0;
  for (int j = 0; j < nd; j++)
    for (int i = 0; i < nd; i++) Mmax = fmax(Mmax, fabs(M[(size_t)j * nd + i] * c->scale[j] / c->scale[i]));
  double worst = 0.0;
  int checked = 0;
  for (int j = 0; j < nd; j += 3) {   /* translations, rotations, velocities */
    const double h = 1e-2 * c->scale[j];
    memcpy(xp, x, nd * sizeof *x);
    memcpy(xm, x, nd * sizeof *x);
    xp[j] += h;
    xm[j] -= h;
    cr_assert_eq(orbit_flow(c, xp, T, W, fa, NULL, NULL, NULL, NULL, err, sizeof err), 0, "%s", err);
    cr_assert_eq(orbit_flow(c, xm, T, W, fb, NULL, NULL, NULL, NULL, err, sizeof err), 0, "%s", err);
    for (int i = 0; i < nd; i++) {
      const double fd = (fa[i] - fb[i]) / (2 * h) * c->scale[j] / c->scale[i];
      const double an = M[(size_t)j * nd + i] * c->scale[j] / c->scale[i];
      worst = fmax(worst, fabs(fd - an) / Mmax);
    }
    checked++;
  }
  cr_log_info("monodromy: %d of %d columns, largest scaled entry %.4g, worst difference %.3g of it", checked, nd,
              Mmax, worst);
  cr_assert(worst < 1e-5, "monodromy against central differences: %.3g", worst);
  /* the parameter sensitivity */
  const double hW = 1e-3;
  cr_assert_eq(orbit_flow(c, x, T, W + hW, fa, NULL, NULL, NULL, NULL, err, sizeof err), 0, "%s", err);
  cr_assert_eq(orbit_flow(c, x, T, W - hW, fb, NULL, NULL, NULL, NULL, err, sizeof err), 0, "%s", err);
  double big = 0.0, diff = 0.0;
  for (int i = 0; i < nd; i++) {
    const double fd = (fa[i] - fb[i]) / (2 * hW) / c->scale[i];
    big = fmax(big, fabs(fd));
    diff = fmax(diff, fabs(fd - xW[i] / c->scale[i]));
  }
  cr_log_info("d phi / dW: relative difference %.3g", diff / big);
  cr_assert(diff / big < 1e-5, "d phi / dW against central differences: %.3g", diff / big);
  free(x); free(xp); free(xm); free(fa); free(fb); free(M); free(xW); free(xT);
  orbit_free(c);
  model_free(m);
}

/* The one-solve linear corrector (the default, sens_linear_nls.h) and IDAS's
 * Newton iteration solve the same variational equations to their
 * tolerances: the same M to within what the tolerances allow.  (A corrector
 * that kept an old matrix would be off by O(1): the central-difference test
 * above catches it, this one says the two correctors agree.) */
Test(orbit, one_solve_corrector_equals_idas_newton, .timeout = 120)
{
  gallop_model *m;
  double *x, T;
  orbit_ctx *c = flow_check_point(&m, &x, &T);
  char err[1024];
  const double W = FLOW_CHECK_W;
  const int nd = c->nd;
  double *xT = malloc(nd * sizeof *xT);
  double *M[2], *xWs[2];
  for (int k = 0; k < 2; k++) {
    c->o.sens_corrector = k ? ORBIT_SENS_NEWTON : ORBIT_SENS_LINEAR;
    M[k] = malloc((size_t)nd * nd * sizeof *M[k]);
    xWs[k] = malloc(nd * sizeof *xWs[k]);
    cr_assert_eq(orbit_flow(c, x, T, W, xT, NULL, NULL, M[k], xWs[k], err, sizeof err), 0, "%s", err);
  }
  double Mmax = 0.0, diff = 0.0, wmax = 0.0, wdiff = 0.0;
  for (int j = 0; j < nd; j++)
    for (int i = 0; i < nd; i++) {
      const double f = c->scale[j] / c->scale[i];
      Mmax = fmax(Mmax, fabs(M[0][(size_t)j * nd + i] * f));
      diff = fmax(diff, fabs((M[0][(size_t)j * nd + i] - M[1][(size_t)j * nd + i]) * f));
    }
  for (int i = 0; i < nd; i++) {
    wmax = fmax(wmax, fabs(xWs[0][i] / c->scale[i]));
    wdiff = fmax(wdiff, fabs((xWs[0][i] - xWs[1][i]) / c->scale[i]));
  }
  cr_log_info("one-solve against IDAS's Newton: M %.3g, d phi / dW %.3g of the largest entry", diff / Mmax,
              wdiff / wmax);
  cr_assert(diff / Mmax < 1e-7, "M of the two correctors: %.3g", diff / Mmax);
  cr_assert(wdiff / wmax < 1e-7, "d phi / dW of the two correctors: %.3g", wdiff / wmax);
  for (int k = 0; k < 2; k++) { free(M[k]); free(xWs[k]); }
  free(x); free(xT);
  orbit_free(c);
  model_free(m);
}

typedef struct {
  const orbit_ctx *c;
  double *y;
} last_state;

static int keep_last(void *ctx, double t, const double *y)
{
  (void)t;
  last_state *ls = ctx;
  memcpy(ls->y, y, ls->c->n * sizeof *y);
  return 0;
}

/* A stable orbit 10 % above onset, started from a settled IDA run: converged, the trivial multiplier within
 * 1e-6 of 1, every other one inside the unit circle, and 20 periods of
 * `gallop run`'s integrator (dyn_run, IDA) from its state come back to it. */
Test(orbit, converged_orbit_trivial_multiplier_and_twenty_periods, .timeout = 180)
{
  gallop_model *m = orbit_test_den_hartog("den_hartog.csv");
  double f;
  const double Wcr = orbit_test_onset(m, &f);
  orbit_options o;
  orbit_options_default(&o);
  o.rtol = 1e-10;
  o.atol = 1e-12;
  o.ftol = 1e-7;
  char err[1024];
  orbit_ctx *c = orbit_test_ctx(m, &o);
  const double W = 1.1 * Wcr;
  const int nd = c->nd;
  orbit_solution sol;
  orbit_measures om;
  orbit_test_settled(c, W, &sol, &om);
  floquet_result fl;
  cr_assert_eq(floquet_compute(nd, sol.M, &fl, err, sizeof err), 0, "%s", err);
  cr_log_info("W = %.4f: T = %.6f s (mode %.6f s), A = %.5f m, %d iterations, residual %.2e, trivial %.2e, "
              "max other %.6f", W, sol.T, 1.0 / f, om.amplitude_quarter, sol.newton_iters, sol.residual,
              fl.trivial_distance, fl.max_modulus);
  cr_assert(om.amplitude_quarter > 0.02, "the orbit is the equilibrium (A = %g m)", om.amplitude_quarter);
  cr_assert(fl.trivial_distance < 1e-6, "trivial multiplier %g from 1", fl.trivial_distance);
  cr_assert(fl.stable, "supercritical orbit found unstable (max multiplier %g)", fl.max_modulus);

  /* 20 periods with the driver of `gallop run` */
  double *y = malloc(c->n * sizeof *y), *qd = calloc(c->s->nq, sizeof *qd), *yend = malloc(c->n * sizeof *y);
  memcpy(y, c->yalg, c->n * sizeof *y);
  for (int k = 0; k < nd; k++) y[c->didx[k]] = sol.x[k];
  for (int k = 0; k < c->s->nt; k++) qd[c->s->tdof[k]] = y[c->s->nq + k];
  dyn_problem p;
  cr_assert_eq(dyn_problem_init(&p, c->s, W, 0.0, y, NULL, qd, err, sizeof err), 0, "%s", err);
  dyn_options dopt;
  dyn_options_default(&dopt);
  dopt.rtol = 1e-10;
  dopt.atol = 1e-12;
  dopt.duration = 20.0 * sol.T;
  dopt.output_step = sol.T;
  last_state ls = { c, yend };
  dyn_result res;
  cr_assert_eq(dyn_run(&dyn_ida, &p, &dopt, keep_last, &ls, &res), 0, "%s", res.message);
  double dev = 0.0;
  for (int k = 0; k < c->s->nt; k++) {
    const int i = c->s->tdof[k];
    dev = fmax(dev, fabs(yend[i] - y[i]));
  }
  cr_log_info("after 20 periods: largest translation change %.3g m (amplitude %.4f m)", dev, om.amplitude_quarter);
  cr_assert(dev < 1e-6 * om.amplitude_quarter, "20 periods moved the state by %g m", dev);
  dyn_problem_free(&p);
  free(y); free(qd); free(yend);
  floquet_free(&fl);
  orbit_solution_free(&sol);
  orbit_free(c);
  model_free(m);
}

/* ---- the branch from the Hopf point ---------------------------------------- */

#include "analysis/orbits/orbit_branch.h"

typedef struct {
  int n;
  double W[64], A[64], T[64];
  int stable[64];
  const char *bif[64];
} branch_log;

static int log_point(void *ctx, const branch_point *p)
{
  branch_log *l = ctx;
  if (l->n < 64) {
    l->W[l->n] = p->W;
    l->A[l->n] = p->m.amplitude_quarter;
    l->T[l->n] = p->T;
    l->stable[l->n] = p->stable;
    l->bif[l->n] = p->bifurcation;
    l->n++;
  }
  return 0;
}

/* Den Hartog, supercritical: the branch leaves the onset of `gallop onset`
 * (the linear analysis) with A^2 linear in W - W_cr, the square-root law
 * (fitted exponent 0.5 +- 0.02), and the period of the critical mode. */
Test(orbit, den_hartog_branch_from_the_hopf_point, .timeout = 240)
{
  gallop_model *m;
  double Wcr, f;
  orbit_ctx *c = orbit_test_den_hartog_ctx("den_hartog.csv", &m, &Wcr, &f);
  branch_options bo;
  branch_options_default(&bo);
  bo.A = 8.0;
  bo.B = 14.0;
  bo.step.max_points = 6;     /* the Hopf point and 5 orbits, A up to ~0.05 m */
  branch_log l;
  memset(&l, 0, sizeof l);
  branch_result res;
  cr_assert_eq(branch_run(c, Wcr, &bo, log_point, NULL, &l, &res), 0, "%s", res.message);
  cr_assert(l.n >= 6, "%d points", l.n);
  cr_assert_str_eq(l.bif[0], "hopf");
  /* A^2 = k (W - W0) through the orbits: W0 is the onset, A -> 0 there */
  double sx = 0, sy = 0, sxx = 0, sxy = 0, lx = 0, ly = 0, lxx = 0, lxy = 0;
  const int np = l.n - 1;
  for (int k = 1; k < l.n; k++) {
    cr_log_info("W = %.6f: A = %.6f m, T = %.7f s, %s", l.W[k], l.A[k], l.T[k], l.stable[k] ? "stable" : "unstable");
    cr_assert(l.stable[k], "supercritical branch point %d unstable", k);
    const double a2 = l.A[k] * l.A[k];
    sx += a2; sy += l.W[k]; sxx += a2 * a2; sxy += a2 * l.W[k];
    const double X = log(l.W[k] - Wcr), Y = log(l.A[k]);
    lx += X; ly += Y; lxx += X * X; lxy += X * Y;
  }
  const double slope = (np * sxy - sx * sy) / (np * sxx - sx * sx), W0 = (sy - slope * sx) / np;
  const double beta = (np * lxy - lx * ly) / (np * lxx - lx * lx);
  /* the period at amplitude 0: T linear in A^2 through the first two orbits */
  const double a1 = l.A[1] * l.A[1], a2 = l.A[2] * l.A[2];
  const double T0 = l.T[1] - (l.T[2] - l.T[1]) / (a2 - a1) * a1;
  cr_log_info("W_cr = %.6f (onset), W0 = %.6f (branch, A^2 -> 0), exponent %.4f, T0 = %.7f s, 1/f = %.7f s",
              Wcr, W0, beta, T0, 1.0 / f);
  cr_assert(fabs(W0 - Wcr) < 1e-3, "branch starts at %.6f m/s, onset %.6f m/s", W0, Wcr);
  cr_assert(fabs(beta - 0.5) < 0.02, "amplitude exponent %.4f", beta);
  cr_assert(fabs(T0 * f - 1.0) < 1e-3, "period at A -> 0: %.7f s, critical mode %.7f s", T0, 1.0 / f);
  orbit_free(c);
  model_free(m);
}

/* Subcritical: C_L = -2 sin a - 3 sin^3 a + 6 sin^5 a (models/aero/
 * subcritical.csv).  The branch leaves the Hopf point unstable towards lower
 * W (one real multiplier above 1), turns at a fold where that multiplier
 * passes +1, and is stable beyond it. */
Test(orbit, subcritical_branch_turns_at_a_fold, .timeout = 300)
{
  gallop_model *m;
  double Wh, f;
  orbit_ctx *c = orbit_test_den_hartog_ctx("subcritical.csv", &m, &Wh, &f);
  branch_options bo;
  branch_options_default(&bo);
  bo.A = 2.0;
  bo.B = 5.6;                 /* the Hopf point is at 5.56 */
  bo.step.max_points = 14;    /* past the fold, a few stable points */
  bo.step.step = 4.0;
  bo.ds_max = 64.0;
  branch_log l;
  memset(&l, 0, sizeof l);
  branch_result res;
  cr_assert_eq(branch_run(c, Wh, &bo, log_point, NULL, &l, &res), 0, "%s", res.message);
  int fold = -1;
  for (int k = 1; k < l.n; k++) {
    cr_log_info("W = %.5f: A = %.4f m, %s %s", l.W[k], l.A[k], l.stable[k] ? "stable" : "unstable", l.bif[k]);
    if (!strcmp(l.bif[k], "fold") && fold < 0) fold = k;
    /* the multiplier through +1 is the fold's: W turns there */
    cr_assert(strcmp(l.bif[k], "branch-point"), "the fold's multiplier crossing read as a branch point at W = %g",
              l.W[k]);
  }
  cr_assert(fold > 1, "no fold found");
  cr_assert(l.W[1] < Wh, "subcritical: the branch must leave the Hopf point towards lower W");
  for (int k = 1; k < fold; k++) cr_assert(!l.stable[k], "point %d before the fold is stable", k);
  for (int k = fold + 1; k < l.n; k++) cr_assert(l.stable[k], "point %d after the fold is unstable", k);
  /* the fold is the smallest W of the branch */
  for (int k = 1; k < l.n; k++) cr_assert(l.W[k] >= l.W[fold] - 1e-3, "W %g below the fold %g", l.W[k], l.W[fold]);
  cr_log_info("Hopf %.5f m/s, fold %.5f m/s at A = %.4f m", Wh, l.W[fold], l.A[fold]);
  orbit_free(c);
  model_free(m);
}

/* The branch's tangent (orbit_solution.tangent: the bordered system at the
 * solution, orbit_shoot.h) against central differences of the branch
 * itself: the arclength correctors at +-h along the tangent from a
 * converged point u1 give D (u(+h) - u(-h)) / 2h, the derivative of the
 * branch in its pseudo-arclength, which is the unit tangent up to O(h)
 * (the two correctors' phase sections differ by O(h)).  Scaled, relative
 * to the unit tangent. */
Test(orbit, branch_tangent_against_central_differences, .timeout = 240)
{
  gallop_model *m;
  double Wcr, f;
  orbit_ctx *c = orbit_test_den_hartog_ctx("den_hartog.csv", &m, &Wcr, &f);
  orbit_solution s0, s1, sp, sm;
  orbit_measures om;
  orbit_test_settled(c, 1.1 * Wcr, &s0, &om);
  const int nd = c->nd, N = nd + 2;
  double *D = malloc((size_t)N * sizeof *D), *tau = calloc((size_t)N, sizeof *tau);
  double *u0 = malloc((size_t)N * sizeof *u0), *up = malloc((size_t)N * sizeof *up);
  double *um = malloc((size_t)N * sizeof *um);
  cr_assert(D && tau && u0 && up && um);
  for (int k = 0; k < nd; k++) {
    D[k] = 1.0 / c->scale[k];
    u0[k] = s0.x[k];
  }
  D[nd] = 1.0 / (0.01 * s0.T);
  D[nd + 1] = 1.0 / (0.01 * s0.W);
  u0[nd] = s0.T;
  u0[nd + 1] = s0.W;
  /* the point u1: the orbit at 1.1 W_cr again, W held by the constraint */
  tau[nd + 1] = 1.0;
  const orbit_arclength a1 = { tau, D, u0 };
  cr_assert_eq(orbit_solve_arc(c, s0.W, s0.x, s0.T, &a1, &s1), 0, "%s", s1.why);
  cr_assert_not_null(s1.tangent, "no tangent at the converged point");
  const double *t = s1.tangent;
  const double h = 0.02;
  double err = 0.0;
  for (int side = 0; side < 2; side++) {
    const double sg = side ? -1.0 : 1.0;
    double *u = side ? um : up;
    for (int k = 0; k < nd; k++) u[k] = s1.x[k] + sg * h * t[k] / D[k];
    u[nd] = s1.T + sg * h * t[nd] / D[nd];
    u[nd + 1] = s1.W + sg * h * t[nd + 1] / D[nd + 1];
    const orbit_arclength a = { t, D, u };
    orbit_solution *so = side ? &sm : &sp;
    cr_assert_eq(orbit_solve_arc(c, u[nd + 1], u, u[nd], &a, so), 0, "%s", so->why);
    for (int k = 0; k < nd; k++) u[k] = so->x[k];
    u[nd] = so->T;
    u[nd + 1] = so->W;
  }
  int kmax = 0;
  for (int k = 0; k < N; k++) {
    const double d = fabs(D[k] * (up[k] - um[k]) / (2.0 * h) - t[k]);
    if (d > err) { err = d; kmax = k; }
  }
  cr_log_info("tangent at W = %.6f: t_W = %.6f, t_T = %.6f; central difference h = %g: largest error %.3g "
              "(component %d of %d)", s1.W, t[nd + 1], t[nd], h, err, kmax, N);
  cr_assert(err < 1e-5, "tangent against central differences of the branch: %g at component %d", err, kmax);
  orbit_solution_free(&s0); orbit_solution_free(&s1); orbit_solution_free(&sp); orbit_solution_free(&sm);
  free(D); free(tau); free(u0); free(up); free(um);
  orbit_free(c);
  model_free(m);
}

/* The classification of the special points (orbit_branch.h): a real
 * multiplier through +1 is a fold only where W turns back, else a branch
 * point; W turning back alone is a fold; n_neg and n_cpx changes win. */
Test(orbit, special_point_classification)
{
  branch_point a, b;
  memset(&a, 0, sizeof a);
  b = a;
  cr_assert_null(branch_classify(&a, &b, 0));
  cr_assert_str_eq(branch_classify(&a, &b, 1), "fold");
  b.n_pos = 1;
  cr_assert_str_eq(branch_classify(&a, &b, 1), "fold");
  cr_assert_str_eq(branch_classify(&a, &b, 0), "branch-point");
  cr_assert_str_eq(branch_classify(&b, &a, 0), "branch-point");
  b = a;
  b.n_neg = 1;
  cr_assert_str_eq(branch_classify(&a, &b, 1), "period-doubling");
  b = a;
  b.n_cpx = 2;
  cr_assert_str_eq(branch_classify(&a, &b, 0), "torus");
}

/* Den Hartog, supercritical, from the orbit at 1.1 W_cr down in W with the
 * long steps of scripts/fig4_branches.sh: the branch must end at the Hopf
 * point (a `hopf` row, amplitude below eps / 2, at W_cr within 0.01 m/s),
 * not step past it onto the same orbits with the opposite phase (W turning
 * back there: a false `fold`), and see no other special point. */
Test(orbit, branch_down_ends_at_the_hopf_point, .timeout = 300)
{
  gallop_model *m;
  double Wcr, f;
  orbit_ctx *c = orbit_test_den_hartog_ctx("den_hartog.csv", &m, &Wcr, &f);
  const double W0 = 1.1 * Wcr;
  orbit_solution sol;
  orbit_measures om;
  orbit_test_settled(c, W0, &sol, &om);
  branch_options bo;
  branch_options_default(&bo);
  bo.A = 0.5 * Wcr;
  bo.B = 2.0 * Wcr;
  bo.step.step = 4.0;
  bo.ds_max = 32.0;
  bo.step.max_points = 40;
  branch_log l;
  memset(&l, 0, sizeof l);
  branch_result res;
  cr_assert_eq(branch_run_from_orbit(c, W0, sol.x, sol.T, -1, &bo, log_point, NULL, &l, &res), 0, "%s",
               res.message);
  for (int k = 0; k < l.n; k++) {
    cr_log_info("W = %.6f: A = %.5f m %s", l.W[k], l.A[k], l.bif[k]);
    if (k < l.n - 1) cr_assert_str_empty(l.bif[k], "point %d (W = %.5f, A = %.4f m) is a %s", k, l.W[k], l.A[k], l.bif[k]);
    if (k > 0) cr_assert(l.W[k] < l.W[k - 1], "W rose at point %d (%.6f after %.6f)", k, l.W[k], l.W[k - 1]);
  }
  cr_assert_str_eq(l.bif[l.n - 1], "hopf", "the branch ended with '%s' at W = %.5f", l.bif[l.n - 1], l.W[l.n - 1]);
  cr_assert(l.A[l.n - 1] < 0.5 * bo.eps, "end amplitude %g m", l.A[l.n - 1]);
  cr_assert(fabs(l.W[l.n - 1] - Wcr) < 0.01, "the branch ended at %.5f m/s, onset %.5f m/s", l.W[l.n - 1], Wcr);
  orbit_solution_free(&sol);
  orbit_free(c);
  model_free(m);
}

/* ---- the settling start and the outputs of `gallop orbit` ------------------ */

/* --t-max bounds the settling run of the default start: 2 s (three periods)
 * at 1.1 W_cr from the 0.01 m seed cannot settle (with the default 3000 s
 * the same start settles, `periodic`, in the test above). */
Test(orbit, settling_start_stops_at_t_max, .timeout = 60)
{
  gallop_model *m = orbit_test_den_hartog("den_hartog.csv");
  orbit_options o;
  orbit_options_default(&o);
  o.t_max = 2.0;
  char err[1024] = "";
  orbit_ctx *c = orbit_test_ctx(m, &o);
  double *x = malloc(c->nd * sizeof *x), T = NAN;
  sweep_state st = SWEEP_PERIODIC;
  const int rc = orbit_start_settle(c, 12.24, x, &T, &st, err, sizeof err);
  cr_log_info("t_max 2 s: rc %d, state %s, T %g s (%s)", rc, sweep_state_name(st), T, err);
  cr_assert_eq(st, SWEEP_NOT_SETTLED, "state %s after a 2 s limit", sweep_state_name(st));
  free(x);
  orbit_free(c);
  model_free(m);
}

/* `gallop orbit --envelope --vtk`: the envelope of the measured period at
 * the l/4 node has the summary's amplitudes (pp_y / 2, pp_z / 2 are
 * amplitude_quarter_y, _z of the same samples; the best-fit ellipse's
 * semi-major axis is close to the orbit's half diameter, amplitude_quarter,
 * for this thin orbit), and the VTK series has one frame per sample. */
Test(orbit, cli_envelope_and_vtk_of_one_period, .timeout = 120)
{
  char dir[256], cfg[300], cmd[2048], sum[300], env[300];
  snprintf(dir, sizeof dir, "/tmp/gallop_test_orbit_cli_%ld", (long)getpid());
  snprintf(cfg, sizeof cfg, "%s.cfg", dir);
  snprintf(sum, sizeof sum, "%s.txt", dir);
  snprintf(env, sizeof env, "%s_env.csv", dir);
  orbit_test_model_file(cfg, 8, 0.05, 0.3, "den_hartog.csv");   /* orbit_test_den_hartog's model */
  snprintf(cmd, sizeof cmd, "build/gallop orbit %s --wind 12.24 --samples 64 --envelope %s --vtk %s > %s", cfg, env,
           dir, sum);
  cr_assert_eq(system(cmd), 0, "failed: %s", cmd);
  const double A = orbit_test_summary(sum, "amplitude_quarter"), Ay = orbit_test_summary(sum, "amplitude_quarter_y");
  const double Az = orbit_test_summary(sum, "amplitude_quarter_z");
  FILE *f = fopen(env, "r");
  cr_assert_not_null(f, "no envelope %s", env);
  char line[1024];
  cr_assert_not_null(fgets(line, sizeof line, f));
  cr_assert(!strncmp(line, "node,x0,pp_y,pp_z,mean_y,mean_z,semi_major,semi_minor,tilt_deg", 62), "header %s", line);
  double x0[64], ppy[64], ppz[64], major[64], xmax = 0.0;
  int n = 0;
  while (n < 64 && fgets(line, sizeof line, f)) {
    int node;
    double my, mz, minor, tilt;
    if (line[0] == '#') continue;
    cr_assert_eq(sscanf(line, "%d,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &node, &x0[n], &ppy[n], &ppz[n], &my, &mz,
                        &major[n], &minor, &tilt), 9, "row %s", line);
    xmax = fmax(xmax, x0[n]);
    n++;
  }
  fclose(f);
  int q = -1;
  for (int i = 0; i < n; i++)
    if (fabs(x0[i] - 0.25 * xmax) < 1e-9 * xmax) q = i;
  cr_assert(q >= 0, "no node at l/4 in %s", env);
  cr_log_info("l/4: pp_y/2 %.9g (amplitude_quarter_y %.9g), pp_z/2 %.9g (%.9g), semi-major %.9g (amplitude_quarter "
              "%.9g)", 0.5 * ppy[q], Ay, 0.5 * ppz[q], Az, major[q], A);
  cr_assert(fabs(0.5 * ppz[q] - Az) < 1e-6 * Az, "pp_z / 2 %g against amplitude_quarter_z %g", 0.5 * ppz[q], Az);
  cr_assert(fabs(0.5 * ppy[q] - Ay) < 1e-6 * Az, "pp_y / 2 %g against amplitude_quarter_y %g", 0.5 * ppy[q], Ay);
  cr_assert(fabs(major[q] - A) < 0.01 * A, "semi-major %g against amplitude_quarter %g", major[q], A);
  int frames = 0;
  for (int k = 0; k < 1000; k++) {
    char p[400];
    snprintf(p, sizeof p, "%s/orbit_%06d.vtu", dir, k);
    if (access(p, R_OK)) break;
    frames++;
  }
  char pvd[400];
  snprintf(pvd, sizeof pvd, "%s/orbit.pvd", dir);
  cr_assert_eq(access(pvd, R_OK), 0, "no %s", pvd);
  cr_assert_eq(frames, 65, "%d VTK frames for 64 samples of the period (65 with both ends)", frames);
  snprintf(cmd, sizeof cmd, "rm -rf %s %s %s %s", dir, cfg, sum, env);
  if (system(cmd)) {}
}
