/*
 * test_dynamics.c -- time integration (src/analysis/dynamics/dynamics.h):
 *   - the IDA Jacobian dR/dy + c_j dR/dy' of the DAE and the analytic df/dz
 *     of the rotary-inertia ODE against central finite differences, on
 *     perturbed states of the benchmark with Rayleigh damping installed
 *     (so that every term, rotational damping included, is exercised; see
 *     the note on aerodynamic states at the first test);
 *   - d(T^-1 w)/dtheta against finite differences on both branches;
 *   - still air, no damping: the period of the free oscillation measured
 *     from the zero crossings of the quarter-span history against Irvine;
 *   - still air, no damping: the total energy (kinetic + strain + gravity)
 *     over 100 periods, the potential from a path integral of the assembled
 *     (conservative) forces;
 *   - with rotary inertia: IDA, CVODE and ARKODE histories agree.
 */
#include <criterion/criterion.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/dynamics/dynamics.h"
#include "analysis/stability/modes.h"
#include "analysis/stability/stability.h"
#include "core/so3.h"
#include "model/cable_theory.h"
#include "system/jacobian_check.h"
#include "test_util.h"

/* ---- finite-difference checks -------------------------------------------- */

/* Install a Rayleigh damping (a, b, K0 = the tangent at q) by hand. */
static void install_damping(gallop_system *s, const double *q, double a, double b)
{
  cr_assert_eq(system_set_rayleigh(s, q, a, b), 0);
}

/* Worst per-column relative error of an analytic CSC matrix against a dense
 * FD matrix (column-major n x n), entries outside the pattern included. */
static double column_error(int n, const sunindextype *colptr, const sunindextype *rowind,
                           const double *an, const double *fd, int *worst_col)
{
  double *col = malloc((size_t)n * sizeof *col), worst = 0.0;
  *worst_col = -1;
  for (int j = 0; j < n; j++) {
    memset(col, 0, (size_t)n * sizeof *col);
    for (sunindextype p = colptr[j]; p < colptr[j + 1]; p++) col[rowind[p]] = an[p];
    double scale = 0.0, diff = 0.0;
    for (int i = 0; i < n; i++) {
      scale = fmax(scale, fmax(fabs(col[i]), fabs(fd[(size_t)j * n + i])));
      diff = fmax(diff, fabs(col[i] - fd[(size_t)j * n + i]));
    }
    if (scale > 0.0 && diff / scale > worst) { worst = diff / scale; *worst_col = j; }
  }
  free(col);
  return worst;
}

/* The DAE Jacobians at a random state near the equilibrium of `path` at
 * wind speed W, with a Rayleigh damping installed.  The velocity columns
 * take a larger step in wind: the aerodynamic forces vary on the scale of
 * W, and a tiny step would drown in the round-off of the axial forces. */
static void dae_fd_check(const char *path, double W, double tpert)
{
  solved_model sm;
  tu_solve(path, W, &sm);
  gallop_system *s = sm.s;
  install_damping(s, sm.q, 0.02, 3e-3);
  gallop_dae *d = dae_create(s);
  const int n = d->n, nq = s->nq;
  const double L = system_length_scale(s);
  double *y = malloc((size_t)n * sizeof *y), *yp = malloc((size_t)n * sizeof *yp);
  unsigned long seed = 99;
  for (int i = 0; i < n; i++) {
    const int trans = i >= nq || s->is_trans[i];
    y[i] = (i < nq ? sm.q[i] : 0.0) + (i < nq ? (trans ? tpert * L : 0.2) : 1.0) * tu_rand(&seed);
    yp[i] = (trans ? 1.0 : 0.2) * tu_rand(&seed);
  }
  double *A = malloc((size_t)d->nnz * sizeof *A), *B = malloc((size_t)d->nnz * sizeof *B);
  double *J = malloc((size_t)d->nnz * sizeof *J);
  double *fdA = malloc((size_t)n * n * sizeof *fdA), *fdB = malloc((size_t)n * n * sizeof *fdB);
  double *fdJ = malloc((size_t)n * n * sizeof *fdJ);
  double *rp = malloc((size_t)n * sizeof *rp), *rm = malloc((size_t)n * sizeof *rm);
  const double cj = 37.0;
  cr_assert_eq(dae_jacobians(d, y, yp, W, NULL, A, B), 0);
  cr_assert_eq(dae_jacobian(d, y, yp, W, cj, J), 0);
  for (int j = 0; j < n; j++) {
    const double h = j >= nq ? 1e-4 * fmax(1.0, W) : 1e-6 * ((s->is_trans[j]) ? L : 1.0);
    const double y0 = y[j], yp0 = yp[j];
    y[j] = y0 + h; dae_residual(d, y, yp, W, rp);
    y[j] = y0 - h; dae_residual(d, y, yp, W, rm);
    y[j] = y0;
    for (int i = 0; i < n; i++) fdA[(size_t)j * n + i] = (rp[i] - rm[i]) / (2 * h);
    /* R is linear in yp (mass, damping, kinematics): a large step is exact
     * and keeps the round-off of the axial forces out of the quotient */
    const double hp = 1e3 * h;
    yp[j] = yp0 + hp; dae_residual(d, y, yp, W, rp);
    yp[j] = yp0 - hp; dae_residual(d, y, yp, W, rm);
    yp[j] = yp0;
    for (int i = 0; i < n; i++) fdB[(size_t)j * n + i] = (rp[i] - rm[i]) / (2 * hp);
    /* J: y and yp moved together, yp by c_j times the step */
    y[j] = y0 + h; yp[j] = yp0 + cj * h; dae_residual(d, y, yp, W, rp);
    y[j] = y0 - h; yp[j] = yp0 - cj * h; dae_residual(d, y, yp, W, rm);
    y[j] = y0; yp[j] = yp0;
    for (int i = 0; i < n; i++) fdJ[(size_t)j * n + i] = (rp[i] - rm[i]) / (2 * h);
  }
  int wc;
  cr_log_info("%s at W = %g: DAE Jacobian FD errors: dR/dy %.2e, dR/dy' %.2e, J %.2e", path, W,
              column_error(n, d->colptr, d->rowind, A, fdA, &wc), column_error(n, d->colptr, d->rowind, B, fdB, &wc),
              column_error(n, d->colptr, d->rowind, J, fdJ, &wc));
  const double eA = column_error(n, d->colptr, d->rowind, A, fdA, &wc);
  cr_expect_lt(eA, 1e-6, "dR/dy: relative error %.3e in column %d", eA, wc);
  const double eB = column_error(n, d->colptr, d->rowind, B, fdB, &wc);
  cr_expect_lt(eB, 1e-6, "dR/dy': relative error %.3e in column %d", eB, wc);
  const double eJ = column_error(n, d->colptr, d->rowind, J, fdJ, &wc);
  cr_expect_lt(eJ, 1e-6, "dR/dy + cj dR/dy': relative error %.3e in column %d", eJ, wc);
  /* the damping made every rotation differential */
  double *id = malloc((size_t)n * sizeof *id);
  dae_variable_ids(d, y, W, id);
  for (int i = 0; i < n; i++) cr_expect_eq(id[i], 1.0);
  free(id);
  free(y); free(yp); free(A); free(B); free(J); free(fdA); free(fdB); free(fdJ); free(rp); free(rm);
  dae_free(d);
  tu_free(&sm);
}

Test(dynamics, dae_jacobian_matches_finite_differences)
{
  dae_fd_check("models/benchmark/benchmark.cfg", 0.0, 0.01);
}

Test(dynamics, dae_jacobian_matches_finite_differences_in_wind)
{
  dae_fd_check("models/benchmark/S2_paper16.cfg", 10.0, 0.002);
}

Test(dynamics, tinv_derivative_matches_finite_differences)
{
  const double thetas[3][3] = { { 0.01, -0.03, 0.02 }, { 0.4, -0.9, 0.7 }, { 2.0, 1.0, -1.5 } };
  const double w[3] = { 0.3, -1.2, 0.8 };
  for (int c = 0; c < 3; c++) {
    double D[9], th[3];
    ode_rotary_dtinv(thetas[c], w, D);
    for (int j = 0; j < 3; j++) {
      double Tp[9], Tm[9], fp[3], fm[3];
      const double h = 1e-6;
      memcpy(th, thetas[c], sizeof th); th[j] += h; so3_tangent_inv(th, Tp); mat3_vec(Tp, w, fp);
      memcpy(th, thetas[c], sizeof th); th[j] -= h; so3_tangent_inv(th, Tm); mat3_vec(Tm, w, fm);
      for (int i = 0; i < 3; i++)
        cr_expect_float_eq(D[3 * i + j], (fp[i] - fm[i]) / (2 * h), 1e-8,
                           "theta #%d: D[%d][%d] = %.12g, FD %.12g", c, i, j, D[3 * i + j],
                           (fp[i] - fm[i]) / (2 * h));
    }
  }
}

/* df/dz of the rotary-inertia ODE against central differences at a random
 * state near the equilibrium sm->q at W, Rayleigh damping a M + b K0. */
static void check_ode_jacobian(solved_model *sm, double W, int nr_expected)
{
  gallop_system *s = sm->s;
  install_damping(s, sm->q, 0.02, 3e-3);
  char err[256];
  gallop_ode *o = ode_rotary_create(s, 2e-3, err, sizeof err);
  cr_assert_not_null(o, "%s", err);
  cr_assert_eq(o->nr, nr_expected);
  const int n = o->n, nq = s->nq;
  const double L = system_length_scale(s);
  double *z = malloc((size_t)n * sizeof *z);
  unsigned long seed = 5;
  for (int i = 0; i < n; i++) {
    const int trans = i < nq ? s->is_trans[i] : i < nq + o->nt;
    z[i] = (i < nq ? sm->q[i] : 0.0) + (i < nq ? (trans ? 0.01 * L : 0.6) : (trans ? 1.0 : 0.5)) * tu_rand(&seed);
  }
  double *J = malloc((size_t)o->nnz * sizeof *J), *fd = malloc((size_t)n * n * sizeof *fd);
  double *fp = malloc((size_t)n * sizeof *fp), *fm = malloc((size_t)n * sizeof *fm);
  cr_assert_eq(ode_rotary_jacobian(o, z, W, NULL, J), 0);
  for (int j = 0; j < n; j++) {
    /* velocity columns: a larger step, the forces are ~EA * strain, and v
     * enters through damping terms much smaller than that (roundoff) */
    const double h = (j < nq && s->is_trans[j]) ? 1e-6 * L : j < nq ? 1e-6 : 1e-4, z0 = z[j];
    z[j] = z0 + h; cr_assert_eq(ode_rotary_rhs(o, z, W, fp), 0);
    z[j] = z0 - h; cr_assert_eq(ode_rotary_rhs(o, z, W, fm), 0);
    z[j] = z0;
    for (int i = 0; i < n; i++) fd[(size_t)j * n + i] = (fp[i] - fm[i]) / (2 * h);
  }
  int wc;
  const double e = column_error(n, o->colptr, o->rowind, J, fd, &wc);
  cr_log_info("rotary ODE Jacobian FD error %.2e (column %d)", e, wc);
  cr_expect_lt(e, 1e-6, "df/dz: relative error %.3e in column %d", e, wc);
  for (int j = 0; j < n; j++) {     /* rows sorted, diagonal stored */
    int diag = 0;
    for (sunindextype p = o->colptr[j]; p < o->colptr[j + 1]; p++) {
      if (p > o->colptr[j]) cr_assert_lt(o->rowind[p - 1], o->rowind[p]);
      diag |= o->rowind[p] == j;
    }
    cr_assert(diag, "column %d lacks its diagonal", j);
  }
  free(z); free(J); free(fd); free(fp); free(fm);
  ode_rotary_free(o);
}

Test(dynamics, rotary_ode_jacobian_matches_finite_differences)
{
  solved_model sm;
  tu_solve("models/benchmark/benchmark.cfg", 0.0, &sm);
  check_ode_jacobian(&sm, 0.0, 45);
  tu_free(&sm);
}

/* The three-span section on 6 elements a span with its two suspension
 * towers flexible: the strings' consistent masses couple the tower nodes'
 * translations to the conductor's (the pairs of ode_rotary.h), in wind. */
static const char *const flexible_three[] = {
  "line.elements", "6", "line.grading.end_length", "20",
  "line.supports[1].kx", "1e6", "line.supports[1].ky", "1.5e6", "line.supports[1].kz", "2e7",
  "line.supports[2].kx", "1e6", "line.supports[2].ky", "1.5e6", "line.supports[2].kz", "2e7" };

Test(dynamics, rotary_ode_jacobian_with_string_masses_matches_finite_differences)
{
  solved_model sm;
  tu_solve_model(tu_read_variant("models/sections/three_span.cfg", 8, flexible_three), 10.0, &sm);
  cr_assert_gt(sm.s->nmpair, 0, "the variant should couple string ends");
  check_ode_jacobian(&sm, 10.0, (sm.s->nq - sm.s->nt));
  tu_free(&sm);
}

/* ---- histories ------------------------------------------------------------- */

typedef struct {
  dyn_stations st;
  int n, cap;
  double *t, *h;            /* h: 5 per row */
  int ny;
  double *y;                /* full states, if keep_states */
  int keep_states;
} history;

static int record(void *ctx, double t, const double *y)
{
  history *hs = ctx;
  if (hs->n == hs->cap) {
    hs->cap = hs->cap ? 2 * hs->cap : 1024;
    hs->t = realloc(hs->t, (size_t)hs->cap * sizeof *hs->t);
    hs->h = realloc(hs->h, (size_t)hs->cap * 5 * sizeof *hs->h);
    if (hs->keep_states) hs->y = realloc(hs->y, (size_t)hs->cap * hs->ny * sizeof *hs->y);
  }
  hs->t[hs->n] = t;
  dyn_stations_eval(&hs->st, y, hs->h + 5 * hs->n);
  if (hs->keep_states) memcpy(hs->y + (size_t)hs->n * hs->ny, y, (size_t)hs->ny * sizeof *y);
  hs->n++;
  return 0;
}

static void history_free(history *hs)
{
  free(hs->t); free(hs->h); free(hs->y);
}

/* Mean period from the upward zero crossings of column c (linear
 * interpolation between rows); the number of periods in *np. */
static double measured_period(const history *hs, int c, int *np)
{
  double first = NAN, last = NAN;
  int count = 0;
  for (int k = 1; k < hs->n; k++) {
    const double a = hs->h[5 * (k - 1) + c], b = hs->h[5 * k + c];
    if (a < 0.0 && b >= 0.0) {
      const double tc = hs->t[k - 1] + (hs->t[k] - hs->t[k - 1]) * (-a) / (b - a);
      if (count == 0) first = tc;
      last = tc;
      count++;
    }
  }
  *np = count - 1;
  return count > 1 ? (last - first) / (count - 1) : NAN;
}

/* Integrate the still-air benchmark from a mode-shaped displacement. */
static void free_vibration(const char *path, const char *mode, double amp, double duration,
                           double rtol, int keep, solved_model *sm, dyn_problem *p, history *hs,
                           dyn_result *res)
{
  tu_solve(path, 0.0, sm);
  char err[256];
  double *dq = malloc((size_t)sm->s->nq * sizeof *dq);
  cr_assert_eq(dyn_sine_shape(sm->s, sm->q, mode, amp, dq, err, sizeof err), 0, "%s", err);
  cr_assert_eq(dyn_problem_init(p, sm->s, 0.0, 0.0, sm->q, dq, NULL, err, sizeof err), 0, "%s", err);
  free(dq);
  memset(hs, 0, sizeof *hs);
  dyn_stations_init(&hs->st, sm->s, sm->q);
  hs->keep_states = keep;
  hs->ny = p->n;
  dyn_options o;
  dyn_options_default(&o);
  o.rtol = rtol;
  o.atol = 1e-10;
  o.output_step = 0.01;
  o.duration = duration;
  const int rc = dyn_run(&dyn_ida, p, &o, record, hs, res);
  cr_assert_eq(rc, 0, "%s", res->message);
}

/* The frequency of mode NAME of the undamped still-air linearization. */
static double modes_hz(gallop_system *s, const double *q, const char *name)
{
  gallop_dae *d = dae_create(s);
  modes_result mr;
  char err[512];
  cr_assert_eq(modes_compute(d, q, 0.0, 1, &mr, err, sizeof err), 0, "%s", err);
  const gallop_mode *md = modes_find(&mr, name);
  cr_assert_not_null(md, "no mode %s", name);
  const double f = md->freq_hz;
  modes_result_free(&mr);
  dae_free(d);
  return f;
}

/* The measured period against the model's own eigenfrequency (gallop modes:
 * within 0.5 %, issue 5) and against Irvine's closed form.  The 16-element
 * model itself sits 1.43 % (out-of-plane-1) and 1.07 % (in-plane-
 * antisymmetric-1) above Irvine (gallop modes prints the same; the clamped
 * cubic end element, docs/theory.md), so Irvine is checked within 2 %, not
 * 1 %: that gap is the discrete model's, not the integrator's. */
static void check_period(const char *mode, int col, double duration, double f_irvine_fn(const gallop_model *))
{
  solved_model sm;
  dyn_problem p;
  history hs;
  dyn_result res;
  free_vibration("models/benchmark/benchmark.cfg", mode, 0.01, duration, 1e-8, 0, &sm, &p, &hs, &res);
  int np;
  const double T = measured_period(&hs, col, &np);
  const double f_irvine = f_irvine_fn(sm.m), f_modes = modes_hz(sm.s, sm.q, mode);
  const double err_modes = fabs(1.0 / T - f_modes) / f_modes, err_irvine = fabs(1.0 / T - f_irvine) / f_irvine;
  cr_log_info("%s: measured %.6f Hz over %d periods; gallop modes %.6f Hz (%.3f %%); Irvine %.6f Hz (%.3f %%)",
              mode, 1.0 / T, np, f_modes, 100 * err_modes, f_irvine, 100 * err_irvine);
  cr_expect_geq(np, 8);
  cr_expect_lt(err_modes, 0.005, "%s: measured %.6f Hz, modes %.6f Hz", mode, 1.0 / T, f_modes);
  cr_expect_lt(err_irvine, 0.02, "%s: measured %.6f Hz, Irvine %.6f Hz", mode, 1.0 / T, f_irvine);
  history_free(&hs);
  dyn_problem_free(&p);
  tu_free(&sm);
}

static double irvine_oop1(const gallop_model *m) { return irvine_out_of_plane_hz(1, m->span, m->H, m->mass); }
static double irvine_anti1(const gallop_model *m) { return irvine_antisymmetric_hz(1, m->span, m->H, m->mass); }

/* Geometric start (dyn_sine_shape, at rest): y at the quarter span. */
Test(dynamics, out_of_plane_period_matches_modes_and_irvine, .timeout = 120)
{
  check_period("out-of-plane-1", 0, 45.0, irvine_oop1);
}

/* z at the quarter span. */
Test(dynamics, in_plane_antisymmetric_period_matches_modes_and_irvine, .timeout = 120)
{
  check_period("in-plane-antisymmetric-1", 1, 25.0, irvine_anti1);
}

/* ---- energy ------------------------------------------------------------------- */

/* V(q) - V(q_s) = integral of the generalized force along the straight path
 * from q_s to q (the still-air forces are conservative: elastic beams and
 * nodal gravity).  The rotational rows of F are conjugate to the spin
 * T(theta) dtheta.  8-point Gauss-Legendre. */
static double potential(gallop_system *s, const double *qs, const double *q)
{
  static const double gx[8] = { -0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                                -0.1834346424956498, 0.1834346424956498, 0.5255324099163290,
                                0.7966664774136267, 0.9602898564975363 };
  static const double gw[8] = { 0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                0.2223810344533745, 0.1012285362903763 };
  const int nq = s->nq;
  double *qq = malloc((size_t)nq * sizeof *qq), *F = malloc((size_t)nq * sizeof *F);
  double V = 0.0;
  gallop_params p = { 0.0, 1.0 };
  for (int g = 0; g < 8; g++) {
    const double xi = 0.5 * (gx[g] + 1.0);
    for (int i = 0; i < nq; i++) qq[i] = qs[i] + xi * (q[i] - qs[i]);
    cr_assert_eq(system_forces(s, qq, NULL, p, F, NULL, NULL, NULL), 0);
    double dV = 0.0;
    for (int a = 0; a < s->nnodes; a++) {
      for (int k = 0; k < 3; k++) {
        const int i = s->eq[6 * a + k];
        if (i >= 0) dV += F[i] * (q[i] - qs[i]);
      }
      const int b = s->eq[6 * a + 3];
      if (b < 0) continue;
      double T[9], dth[3], spin[3];
      so3_tangent(qq + b, T);
      for (int k = 0; k < 3; k++) dth[k] = q[b + k] - qs[b + k];
      mat3_vec(T, dth, spin);
      for (int k = 0; k < 3; k++) dV += F[b + k] * spin[k];
    }
    V += 0.5 * gw[g] * dV;
  }
  free(qq);
  free(F);
  return V;
}

static double kinetic(const dyn_problem *p, const double *y)
{
  if (p->form == DYN_FORM_ODE) return ode_rotary_kinetic_energy(p->ode, y);
  double e = 0.0;
  for (int k = 0; k < p->sys->nt; k++) e += 0.5 * p->dae->tmass[k] * y[p->sys->nq + k] * y[p->sys->nq + k];
  return e;
}

/* The real motion at t = 0 of mode NAME of the linearization at W (modes.h):
 * dq = amp Re(phi), qd = amp Re(s phi), added to dq, qd. */
static void add_mode_start(gallop_dae *d, const double *q, double W, int undamped, const char *name,
                           double amp, double *dq, double *qd, gallop_mode *mode)
{
  modes_result mr;
  char err[512];
  const int nq = d->sys->nq;
  cr_assert_eq(modes_compute(d, q, W, undamped, &mr, err, sizeof err), 0, "%s", err);
  const gallop_mode *md = modes_find(&mr, name);
  cr_assert_not_null(md, "no mode %s at W = %g", name, W);
  double *x = malloc(2 * (size_t)nq * sizeof *x);
  modes_initial_motion(&mr, (int)(md - mr.modes), amp, x, x + nq);
  for (int i = 0; i < nq; i++) {
    dq[i] += x[i];
    qd[i] += x[nq + i];
  }
  free(x);
  if (mode) *mode = *md;
  modes_result_free(&mr);
}

/* Energy drift bound over 100 periods of out-of-plane-1 (IDA, rtol 1e-7,
 * atol 1e-9; measured 3e-6);
 * see docs/integrators.md. */
#define ENERGY_DRIFT_BOUND 1e-4

Test(dynamics, still_air_energy_is_conserved_over_100_periods, .timeout = 300)
{
  solved_model sm;
  dyn_problem p;
  history hs;
  dyn_result res;
  /* out-of-plane and in-plane motion: the undamped modes out-of-plane-1 and
   * in-plane-antisymmetric-1, 5 cm each */
  tu_solve("models/benchmark/benchmark.cfg", 0.0, &sm);
  char err[256];
  const int nq = sm.s->nq;
  double *dq = calloc((size_t)nq, sizeof *dq), *qd = calloc((size_t)nq, sizeof *qd);
  gallop_dae *d = dae_create(sm.s);
  add_mode_start(d, sm.q, 0.0, 1, "out-of-plane-1", 0.01, dq, qd, NULL);
  add_mode_start(d, sm.q, 0.0, 1, "in-plane-antisymmetric-1", 0.01, dq, qd, NULL);
  dae_free(d);
  cr_assert_eq(dyn_problem_init(&p, sm.s, 0.0, 0.0, sm.q, dq, qd, err, sizeof err), 0, "%s", err);
  free(dq); free(qd);
  memset(&hs, 0, sizeof hs);
  dyn_stations_init(&hs.st, sm.s, sm.q);
  hs.keep_states = 1;
  hs.ny = p.n;
  dyn_options o;
  dyn_options_default(&o);
  o.rtol = 1e-7;
  o.atol = 1e-9;
  o.output_step = 0.5;
  o.duration = 100.0 / 0.2262;
  cr_assert_eq(dyn_run(&dyn_ida, &p, &o, record, &hs, &res), 0, "%s", res.message);
  double E0 = NAN, emax = 0.0, drift = 0.0;
  for (int k = 0; k < hs.n; k++) {
    const double *y = hs.y + (size_t)k * hs.ny;
    const double E = kinetic(&p, y) + potential(sm.s, sm.q, y);
    if (k == 0) E0 = E;
    emax = fmax(emax, fabs(E - E0));
    if (k == hs.n - 1) drift = (E - E0) / E0;
  }
  cr_log_info("energy: E0 = %.6e J, max |E - E0| / E0 = %.3e, final drift %.3e over %.0f s (%ld steps, %.2f s)",
              E0, emax / E0, drift, o.duration, res.stats.steps, res.stats.wall_time);
  cr_expect_gt(E0, 0.0);
  cr_expect_lt(emax / E0, ENERGY_DRIFT_BOUND, "energy drift %.3e over 100 periods", emax / E0);
  history_free(&hs);
  dyn_problem_free(&p);
  tu_free(&sm);
}

/* The same with rotary inertia: the ODE form (kinetic energy with the
 * angular velocities) under CVODE limited to BDF2, 20 periods. */
Test(dynamics, still_air_energy_with_rotary_inertia_cvode, .timeout = 300)
{
  solved_model sm;
  dyn_problem p;
  history hs;
  dyn_result res;
  tu_solve("models/benchmark/benchmark.cfg", 0.0, &sm);
  char err[256];
  const int nq = sm.s->nq;
  double *dq = calloc((size_t)nq, sizeof *dq), *qd = calloc((size_t)nq, sizeof *qd);
  gallop_dae *d = dae_create(sm.s);
  add_mode_start(d, sm.q, 0.0, 1, "out-of-plane-1", 0.01, dq, qd, NULL);
  add_mode_start(d, sm.q, 0.0, 1, "in-plane-antisymmetric-1", 0.01, dq, qd, NULL);
  dae_free(d);
  cr_assert_eq(dyn_problem_init(&p, sm.s, 0.0, 2e-3, sm.q, dq, qd, err, sizeof err), 0, "%s", err);
  free(dq); free(qd);
  memset(&hs, 0, sizeof hs);
  dyn_stations_init(&hs.st, sm.s, sm.q);
  hs.keep_states = 1;
  hs.ny = p.n;
  dyn_options o;
  dyn_options_default(&o);
  o.rtol = 1e-7;
  o.atol = 1e-9;
  o.output_step = 0.5;
  o.duration = 20.0 / 0.2262;
  o.max_order = 2;          /* undamped fast rotational modes: BDF 3-5 crawl (docs) */
  cr_assert_eq(dyn_run(&dyn_cvode, &p, &o, record, &hs, &res), 0, "%s", res.message);
  double E0 = NAN, emax = 0.0;
  for (int k = 0; k < hs.n; k++) {
    const double *y = hs.y + (size_t)k * hs.ny;
    const double E = kinetic(&p, y) + potential(sm.s, sm.q, y);
    if (k == 0) E0 = E;
    emax = fmax(emax, fabs(E - E0));
  }
  cr_log_info("energy, rotary inertia, CVODE: E0 = %.6e J, max |E - E0| / E0 = %.3e over %.0f s (%ld steps, %.2f s)",
              E0, emax / E0, o.duration, res.stats.steps, res.stats.wall_time);
  cr_expect_lt(emax / E0, ENERGY_DRIFT_BOUND, "energy drift %.3e over 20 periods", emax / E0);
  history_free(&hs);
  dyn_problem_free(&p);
  tu_free(&sm);
}

/* The ODE's accelerations against the DAE's mass matrix on the three-span
 * section with flexible towers (the pairs of ode_rotary.h: the strings'
 * consistent masses between tower and conductor): at a random state z =
 * [q, v, omega] in wind, v' = f_v(z) and theta' = f_theta(z) put into the
 * DAE residual (y = [q, v], y' = [theta', v']) must zero its translational
 * force rows, F_t(q, qd) + M v' = 0, with M the DAE's (lumped masses plus
 * the pairs' couplings).  A pair's inverse mass wrong, or left out, leaves
 * rows of the size of the forces.  The ODE's kinetic energy against
 * 1/2 v.(M v) with the DAE's M likewise. */
Test(dynamics, rotary_ode_accelerations_match_the_dae_mass_with_string_masses)
{
  solved_model sm;
  tu_solve_model(tu_read_variant("models/sections/three_span.cfg", 8, flexible_three), 10.0, &sm);
  gallop_system *s = sm.s;
  cr_assert_gt(s->nmpair, 0);
  char err[256];
  gallop_ode *o = ode_rotary_create(s, 2e-3, err, sizeof err);
  cr_assert_not_null(o, "%s", err);
  gallop_dae *d = dae_create(s);
  cr_assert_not_null(d);
  const int nq = s->nq, nt = s->nt, n = o->n;
  const double L = system_length_scale(s);
  double *z = malloc((size_t)n * sizeof *z), *f = malloc((size_t)n * sizeof *f);
  double *y = malloc((size_t)d->n * sizeof *y), *yp = malloc((size_t)d->n * sizeof *yp);
  double *r = malloc((size_t)d->n * sizeof *r);
  unsigned long seed = 11;
  for (int i = 0; i < n; i++) {
    const int trans = i < nq ? s->is_trans[i] : i < nq + nt;
    z[i] = (i < nq ? sm.q[i] : 0.0) + (i < nq ? (trans ? 0.01 * L : 0.3) : (trans ? 1.0 : 0.5)) * tu_rand(&seed);
  }
  cr_assert_eq(ode_rotary_rhs(o, z, 10.0, f), 0);
  memcpy(y, z, (size_t)(nq + nt) * sizeof *y);
  for (int i = 0; i < nq; i++) yp[i] = s->is_trans[i] ? z[nq + (o->zrow[i] - nq)] : f[i];
  for (int k = 0; k < nt; k++) yp[nq + k] = f[nq + k];
  cr_assert_eq(dae_residual(d, y, yp, 10.0, r), 0);
  double worst = 0.0, fscale = 0.0;
  int wi = -1;
  for (int i = 0; i < nq; i++) {
    if (!s->is_trans[i]) continue;
    fscale = fmax(fscale, fabs(o->mass[o->zrow[i] - nq] * f[o->zrow[i]]));
    if (fabs(r[i]) > worst) { worst = fabs(r[i]); wi = i; }
  }
  cr_log_info("ODE accelerations in the DAE: largest translational residual %.3e N (row %d) of "
              "inertia forces up to %.3e N", worst, wi, fscale);
  cr_expect_gt(fscale, 1.0, "the state should carry inertia forces");
  cr_expect_lt(worst, 1e-9 * fscale, "translational residual %.3e N in row %d", worst, wi);
  /* the kinetic energy with the pairs' coupling terms: 1/2 v.(M v) with M v
   * the DAE's inertia rows at y' = [0, v] (its residual there less that at
   * y' = 0), plus 1/2 J omega^2 */
  double *r0 = malloc((size_t)d->n * sizeof *r0);
  memset(yp, 0, (size_t)d->n * sizeof *yp);
  cr_assert_eq(dae_residual(d, y, yp, 10.0, r0), 0);
  for (int k = 0; k < nt; k++) yp[nq + k] = z[nq + k];
  cr_assert_eq(dae_residual(d, y, yp, 10.0, r), 0);
  double Eref = 0.0;
  for (int i = 0; i < nq; i++)
    if (s->is_trans[i]) Eref += 0.5 * z[o->zrow[i]] * (r[i] - r0[i]);
  for (int k = 0; k < o->nr; k++) Eref += 0.5 * o->inertia[k] * z[nq + nt + k] * z[nq + nt + k];
  const double E = ode_rotary_kinetic_energy(o, z);
  cr_log_info("kinetic energy %.9e J, from the DAE's mass %.9e J", E, Eref);
  cr_expect_lt(fabs(E - Eref), 1e-9 * Eref, "kinetic energy %.9e J against %.9e J", E, Eref);
  free(r0);
  free(z); free(f); free(y); free(yp); free(r);
  dae_free(d);
  ode_rotary_free(o);
  tu_free(&sm);
}

/* ---- the three integrators agree with rotary inertia -------------------------- */

/* Max over the quarter-span y and z histories of |a - b|, relative to the
 * largest |displacement| of the reference (IDA) history, at rtol 1e-8. */
#define AGREEMENT_TOL 1e-4

Test(dynamics, ida_cvode_arkode_agree_with_rotary_inertia, .timeout = 300)
{
  char err[1024];
  gallop_model *m = tu_read("models/benchmark/S1_paper16.cfg");
  stability_ctx *c = stability_create(m, err, sizeof err);   /* Rayleigh damping fitted */
  cr_assert_not_null(c, "%s", err);
  cr_assert_eq(stability_move_to(c, 10.0), 0, "%s", c->err);
  const int nq = c->s->nq;
  double *dq = calloc((size_t)nq, sizeof *dq), *qd = calloc((size_t)nq, sizeof *qd);
  add_mode_start(c->d, c->q, 10.0, 0, "in-plane-antisymmetric-1", 0.05, dq, qd, NULL);
  history hs[3];
  dyn_result res[3];
  for (int k = 0; k < 3; k++) {
    dyn_problem p;
    cr_assert_eq(dyn_problem_init(&p, c->s, 10.0, 2e-3, c->q, dq, qd, err, sizeof err), 0, "%s", err);
    memset(&hs[k], 0, sizeof hs[k]);
    dyn_stations_init(&hs[k].st, c->s, c->q);
    dyn_options o;
    dyn_options_default(&o);
    o.rtol = 1e-8;
    o.atol = 1e-10;
    o.output_step = 0.05;
    o.duration = 20.0;
    const int rc = dyn_run(dyn_integrators[k], &p, &o, record, &hs[k], &res[k]);
    cr_assert_eq(rc, 0, "%s: %s", dyn_integrators[k]->name, res[k].message);
    cr_log_info("%s: %ld steps, %ld evaluations, %ld Jacobians, %ld Newton, %.3f s",
                dyn_integrators[k]->name, res[k].stats.steps, res[k].stats.rhs_evals,
                res[k].stats.jac_evals, res[k].stats.newton_iters, res[k].stats.wall_time);
    dyn_problem_free(&p);
  }
  for (int k = 1; k < 3; k++) {
    cr_assert_eq(hs[k].n, hs[0].n);
    double amp = 0.0, diff = 0.0;
    for (int r = 0; r < hs[0].n; r++)
      for (int col = 0; col < 2; col++) {
        amp = fmax(amp, fabs(hs[0].h[5 * r + col]));
        diff = fmax(diff, fabs(hs[k].h[5 * r + col] - hs[0].h[5 * r + col]));
      }
    cr_log_info("%s vs ida: max quarter-span difference %.3e m (amplitude %.3e m, relative %.3e)",
                dyn_integrators[k]->name, diff, amp, diff / amp);
    cr_expect_lt(diff / amp, AGREEMENT_TOL, "%s vs ida: relative difference %.3e", dyn_integrators[k]->name,
                 diff / amp);
  }
  for (int k = 0; k < 3; k++) history_free(&hs[k]);
  free(dq); free(qd);
  stability_free(c);
  model_free(m);
}

/* ---- growth and decay of the least stable mode near the onset ------------------ */

/* Growth rate of the envelope of column col: least-squares slope of
 * log|peak| against the time of the peak (parabolic interpolation of each
 * local maximum of |h|). */
static double envelope_rate(const history *hs, int col, int *npeaks)
{
  double st = 0, sl = 0, stt = 0, stl = 0;
  int n = 0;
  for (int k = 1; k + 1 < hs->n; k++) {
    const double a = fabs(hs->h[5 * (k - 1) + col]), b = fabs(hs->h[5 * k + col]),
                 c = fabs(hs->h[5 * (k + 1) + col]);
    if (!(b > a && b >= c)) continue;
    const double den = a - 2 * b + c, dt = hs->t[k + 1] - hs->t[k];
    const double x = den != 0.0 ? 0.5 * (a - c) / den : 0.0;
    const double peak = b - 0.25 * (a - c) * x, tp = hs->t[k] + x * dt;
    const double l = log(peak);
    st += tp; sl += l; stt += tp * tp; stl += tp * l;
    n++;
  }
  *npeaks = n;
  return (n * stl - st * sl) / (n * stt - st * st);
}

static void check_growth(double W, double duration)
{
  char err[1024];
  gallop_model *m = tu_read("models/benchmark/S1_paper16.cfg");
  stability_ctx *c = stability_create(m, err, sizeof err);
  cr_assert_not_null(c, "%s", err);
  stability_point pt;
  cr_assert_eq(stability_at(c, W, &pt, NULL), 0, "%s", c->err);
  const int nq = c->s->nq;
  double *dq = calloc((size_t)nq, sizeof *dq), *qd = calloc((size_t)nq, sizeof *qd);
  gallop_mode md;
  add_mode_start(c->d, c->q, W, 0, pt.type, 0.01, dq, qd, &md);
  dyn_problem p;
  cr_assert_eq(dyn_problem_init(&p, c->s, W, 0.0, c->q, dq, qd, err, sizeof err), 0, "%s", err);
  history hs;
  memset(&hs, 0, sizeof hs);
  dyn_stations_init(&hs.st, c->s, c->q);
  dyn_options o;
  dyn_options_default(&o);
  o.rtol = 1e-8;
  o.atol = 1e-10;
  o.output_step = 0.02;
  o.duration = duration;
  dyn_result res;
  cr_assert_eq(dyn_run(&dyn_ida, &p, &o, record, &hs, &res), 0, "%s", res.message);
  /* the station where the mode moves most in z */
  double zq = 0, zm = 0;
  for (int k = 0; k < hs.n; k++) { zq = fmax(zq, fabs(hs.h[5 * k + 1])); zm = fmax(zm, fabs(hs.h[5 * k + 3])); }
  int np;
  const double rate = envelope_rate(&hs, zm > zq ? 3 : 1, &np);
  cr_log_info("W = %g m/s, %s (%.4f Hz): eigenvalue growth rate %.6e 1/s, measured %.6e 1/s over %d peaks "
              "(%.2f %%)", W, md.name, md.freq_hz, md.sigma, rate, np, 100 * (rate / md.sigma - 1));
  cr_expect_geq(np, 20);
  cr_expect_lt(fabs(rate - md.sigma), 0.05 * fabs(md.sigma), "W = %g: measured %.6e, eigenvalue %.6e", W, rate,
               md.sigma);
  history_free(&hs);
  dyn_problem_free(&p);
  free(dq); free(qd);
  stability_free(c);
  model_free(m);
}

/* S1's onset is 4.848 m/s (gallop onset: in-plane-symmetric-1). */
Test(dynamics, growth_rate_below_onset_matches_eigenvalue, .timeout = 300)
{
  check_growth(4.0, 120.0);
}

Test(dynamics, growth_rate_above_onset_matches_eigenvalue, .timeout = 300)
{
  check_growth(6.0, 120.0);
}

Test(dynamics, cvode_refuses_massless_rotations)
{
  solved_model sm;
  tu_solve("models/benchmark/benchmark.cfg", 0.0, &sm);
  char err[256];
  dyn_problem p;
  cr_assert_eq(dyn_problem_init(&p, sm.s, 0.0, 0.0, sm.q, NULL, NULL, err, sizeof err), 0);
  dyn_options o;
  dyn_options_default(&o);
  dyn_result res;
  cr_expect_neq(dyn_run(&dyn_cvode, &p, &o, NULL, NULL, &res), 0);
  cr_expect(strstr(res.message, "rotary") != NULL, "%s", res.message);
  dyn_problem_free(&p);
  tu_free(&sm);
}

/* A failing integrator (too few steps allowed) reports the time and code of
 * the failure and keeps the rows it wrote. */
Test(dynamics, failure_reports_time_and_keeps_rows)
{
  solved_model sm;
  dyn_problem p;
  history hs;
  dyn_result res;
  tu_solve("models/benchmark/benchmark.cfg", 0.0, &sm);
  char err[256];
  double *dq = malloc((size_t)sm.s->nq * sizeof *dq);
  cr_assert_eq(dyn_sine_shape(sm.s, sm.q, "out-of-plane-1", 0.01, dq, err, sizeof err), 0, "%s", err);
  cr_assert_eq(dyn_problem_init(&p, sm.s, 0.0, 0.0, sm.q, dq, NULL, err, sizeof err), 0, "%s", err);
  free(dq);
  memset(&hs, 0, sizeof hs);
  dyn_stations_init(&hs.st, sm.s, sm.q);
  dyn_options o;
  dyn_options_default(&o);
  o.output_step = 1.0;
  o.duration = 10.0;
  o.max_steps = 40;
  cr_assert_neq(dyn_run(&dyn_ida, &p, &o, record, &hs, &res), 0);
  cr_expect(res.failed);
  cr_expect_lt(res.rc, 0);
  cr_expect_gt(res.t, 0.0);
  cr_expect_lt(res.t, 10.0);
  cr_expect(strstr(res.message, "failed at t =") != NULL, "%s", res.message);
  cr_expect(strstr(res.message, "IDA_TOO_MUCH_WORK") != NULL, "%s", res.message);
  cr_expect_geq(hs.n, 1);
  cr_expect_eq(hs.n, res.rows);
  cr_log_info("failure: %s, %ld rows kept", res.message, res.rows);
  history_free(&hs);
  dyn_problem_free(&p);
  tu_free(&sm);
}
