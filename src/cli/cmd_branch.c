/*
 * cmd_branch.c -- `gallop branch MODEL --out FILE [--wind-range A:B]
 * [--from-hopf onset|restabilization|W] [--orbits FILE] [options]`: the
 * branch of periodic galloping orbits in W from a Hopf point, by
 * pseudo-arclength continuation of the shooting equations, with Floquet
 * multipliers and the special points they show (orbit_branch.h).
 *
 *   --from-orbit FILE [--direction up|down]: from a converged orbit of a
 *          state file (cli_state.h) instead of a Hopf point
 *          (branch_run_from_orbit), its first row that orbit.
 *   CSV    wind_speed,period,amplitude_quarter,amplitude_quarter_y,
 *          amplitude_quarter_z,amplitude_mid,max_tension,min_tension,stable,
 *          max_multiplier,bifurcation,newton_iterations -- one row per
 *          point, the Hopf point first (amplitude 0), flushed as written.
 *   --orbits FILE  point,wind_speed,t,y_quarter,z_quarter: the l/4 orbit of
 *          every point.
 *   stdout `name = value unit` lines: each special point (hopf, fold,
 *          branch-point, period-doubling, torus, end) with W and amplitude,
 *          `points`.
 *   stderr one log line per point (a terminal or a log; --quiet: none),
 *          the flows of each point's Newton as progress between them.
 */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/stability/onset.h"
#include "analysis/orbits/orbit_branch.h"
#include "cli.h"
#include "orbit_progress.h"
#include "io/out_orbit.h"
#include "cli_state.h"

typedef struct {
  const char *out, *orbits, *from, *from_orbit, *direction, *newton;
  cli_range range;
  branch_options b;
  orbit_options o;
  double A, B;
  double from_W;            /* --from-hopf W (NAN: onset, restabilization) */
} branch_args;

static const cli_option branch_opts[] = {
  { "--out", "FILE", CLI_STRING, offsetof(branch_args, out), CLI_OUTPUT,
    "the branch, one row per point (required): wind_speed,period,amplitude_quarter,\n"
    "amplitude_quarter_y,amplitude_quarter_z,amplitude_mid,max_tension,min_tension,\n"
    "stable,max_multiplier,bifurcation,newton_iterations" },
  { "--wind-range", "A:B", CLI_RANGE, offsetof(branch_args, range), CLI_WIND,
    "stop when W leaves [A, B], m/s (default 0:30)" },
  { "--from-hopf", "onset|restabilization|W", CLI_STRING, offsetof(branch_args, from), 0,
    "the Hopf point to start from (default onset; W: the crossing nearest W within\n"
    "1 % of it, or 0.01 m/s, refused without one)" },
  { "--from-orbit", "FILE", CLI_STRING, offsetof(branch_args, from_orbit), 0,
    "start from a converged orbit (gallop orbit --state-out) at its W instead of\n"
    "a Hopf point" },
  { "--direction", "up|down", CLI_STRING, offsetof(branch_args, direction), 0,
    "with --from-orbit: continue up or down in W (default up); from a Hopf\n"
    "point the side is the corrector's (docs/orbits.md), not a choice" },
  { "--orbits", "FILE", CLI_STRING, offsetof(branch_args, orbits), CLI_OUTPUT,
    "point,wind_speed,t,y_quarter,z_quarter: the l/4 orbit at every point" },
  { "--eps", "A", CLI_DOUBLE, offsetof(branch_args, b.eps), CLI_POSITIVE, "amplitude of the first orbit, m" },
  { "--step", "DS", CLI_DOUBLE, offsetof(branch_args, b.step.step), CLI_POSITIVE, "first arclength step" },
  { "--max-step", "DS", CLI_DOUBLE, offsetof(branch_args, b.ds_max), CLI_POSITIVE, "largest arclength step" },
  { "--max-points", "N", CLI_INT, offsetof(branch_args, b.step.max_points), 0, "points at most (>= 2)" },
  { "--bisections", "N", CLI_INT, offsetof(branch_args, b.bisections), 0,
    "bisections locating each special point (>= 0)" },
  { "--rtol", "R", CLI_DOUBLE, offsetof(branch_args, o.rtol), CLI_POSITIVE, "IDAS relative tolerance" },
  { "--atol", "A", CLI_DOUBLE, offsetof(branch_args, o.atol), CLI_POSITIVE, "IDAS absolute tolerance" },
  { "--jac-tol", "F", CLI_DOUBLE, offsetof(branch_args, o.jac_tol), CLI_POSITIVE,
    "the Newton Jacobian's sensitivity flows at F times rtol and atol, and\n"
    "Newton-Picard's block flows far from the solution (default 100; 1: the full\n"
    "tolerances; docs/orbits.md)" },
  { "--ftol", "F", CLI_DOUBLE, offsetof(branch_args, o.ftol), CLI_POSITIVE, "Newton tolerance" },
  { "--newton", "picard|dense", CLI_STRING, offsetof(branch_args, newton), 0,
    "the corrector: Newton-Picard on the dominant subspace of the monodromy\n"
    "(default), or the dense monodromy from nd sensitivities (the reference)" },
  { "--picard-rho", "R", CLI_DOUBLE, offsetof(branch_args, o.np_rho), CLI_POSITIVE,
    "Newton-Picard: every multiplier of modulus >= R in the subspace (default 0.5)" },
  { "--theta", "T", CLI_DOUBLE, offsetof(branch_args, b.theta), CLI_POSITIVE,
    "the state's share of the arclength norm, W's 1 - T (default 0.5; docs/orbits.md)" },
  CLI_END
};

/* 0, or 2 after a usage message; -1 after --help. */
static int branch_parse(int argc, char **argv, branch_args *a, const char **model)
{
  memset(a, 0, sizeof *a);
  a->range = (cli_range)CLI_RANGE_UNSET;
  branch_options_default(&a->b);
  orbit_options_default(&a->o);
  const int rc = cli_parse(&cli_cmd_branch, argc, argv, a, model);
  if (rc) return rc;
  if (cli_require(&cli_cmd_branch, "--out", a->out)) return 2;
  const int from_given = a->from != NULL;
  if (!a->from) a->from = "onset";
  if (a->direction && strcmp(a->direction, "up") && strcmp(a->direction, "down")) {
    fprintf(stderr, "gallop branch: --direction wants up or down (got '%s')\n", a->direction);
    return 2;
  }
  if (a->direction && !a->from_orbit) {
    fprintf(stderr, "gallop branch: --direction goes with --from-orbit: from a Hopf point the orbits exist on "
            "one side only, which the first corrector finds (docs/orbits.md)\n");
    return 2;
  }
  if (a->from_orbit && from_given) {
    fprintf(stderr, "gallop branch: --from-orbit and --from-hopf are two starts: give one\n");
    return 2;
  }
  a->A = a->range.given ? a->range.a : 0.0;
  a->B = a->range.given ? a->range.b : 30.0;
  if (!(a->B > a->A)) {
    fprintf(stderr, "gallop branch: --wind-range must be A:B with A < B\n");
    return 2;
  }
  if (a->b.step.max_points < 2 || a->b.bisections < 0) {
    fprintf(stderr, "gallop branch: --max-points must be >= 2 and --bisections >= 0\n");
    return 2;
  }
  if (!(a->b.theta < 1.0) || !(a->o.np_rho < 1.0)) {
    fprintf(stderr, "gallop branch: --theta and --picard-rho must be in (0, 1)\n");
    return 2;
  }
  a->o.newton = ORBIT_NEWTON_PICARD;
  if (a->newton && !strcmp(a->newton, "dense")) a->o.newton = ORBIT_NEWTON_DENSE;
  else if (a->newton && strcmp(a->newton, "picard")) {
    fprintf(stderr, "gallop branch: --newton wants picard or dense (got '%s')\n", a->newton);
    return 2;
  }
  a->b.A = a->A;
  a->b.B = a->B;
  /* a given Hopf speed: a wind speed as --wind, inside the range */
  a->from_W = NAN;
  if (!a->from_orbit && strcmp(a->from, "onset") && strcmp(a->from, "restabilization")) {
    char *end;
    (void)strtod(a->from, &end);
    if (end == a->from || *end) {
      fprintf(stderr, "gallop branch: --from-hopf wants onset, restabilization or a wind speed (got '%s')\n", a->from);
      return 2;
    }
    a->from_W = cli_wind("--from-hopf", a->from);
    if (!(a->from_W >= a->A && a->from_W <= a->B)) {
      fprintf(stderr, "gallop branch: --from-hopf %s lies outside --wind-range %g:%g m/s\n", a->from, a->A, a->B);
      return 2;
    }
  }
  return 0;
}

/* The Hopf point to start from: the first continuous onset (or
 * restabilization) crossing in [A, B], or, for a given speed, the crossing
 * nearest it within HOPF_NEAR of it (refused without one: a branch from a
 * point where no mode crosses starts on nothing).  0, or 1 after a
 * message. */
#define HOPF_NEAR(W) fmax(0.01 * (W), 0.01)

static int branch_hopf_point(orbit_ctx *c, const branch_args *a, double *Wh)
{
  const int given = !isnan(a->from_W), want_onset = !strcmp(a->from, "onset");
  onset_options oo;
  onset_options_default(&oo);
  oo.A = given ? fmax(a->A, a->from_W - HOPF_NEAR(a->from_W)) : a->A;
  oo.B = given ? fmin(a->B, a->from_W + HOPF_NEAR(a->from_W)) : a->B;
  if (given) oo.step = (oo.B - oo.A) / 4.0;
  oo.tol = 1e-5;
  onset_result orr;
  *Wh = NAN;
  if (onset_find(c->sc, &oo, &orr)) {
    fprintf(stderr, "gallop branch: onset: %s\n", c->sc->err);
    onset_result_free(&orr);
    return 1;
  }
  for (int k = 0; k < orr.ncross; k++) {
    const onset_crossing *x = &orr.cross[k];
    if (x->discontinuous || (!given && x->onset != want_onset) || (!given && !isnan(*Wh))) continue;
    if (!given || isnan(*Wh) || fabs(x->W - a->from_W) < fabs(*Wh - a->from_W)) *Wh = x->W;
  }
  onset_result_free(&orr);
  if (isnan(*Wh) && given)
    fprintf(stderr, "gallop branch: --from-hopf %s: no Hopf point (continuous crossing of the growth rate) within "
            "[%g, %g] m/s (gallop onset lists them)\n", a->from, oo.A, oo.B);
  else if (isnan(*Wh))
    fprintf(stderr, "gallop branch: no continuous %s crossing in %g:%g m/s (gallop onset lists them)\n", a->from,
            a->A, a->B);
  return isnan(*Wh);
}

/* The corrector and the time split of the summary. */
static void branch_print_times(const orbit_ctx *c)
{
  const orbit_timing *t = &c->tm;
  printf("newton = %s\n", orbit_newton_method(c) == ORBIT_NEWTON_PICARD ? "picard" : "dense");
  printf("time_integration = %.3f s (%ld flows)\n", t->integrate, t->flows);
  printf("time_sensitivities = %.3f s (%ld flows)\n", t->sensitivities, t->sens_flows);
  if (t->block_flows)
    printf("time_block = %.3f s (%ld block flows of the Newton-Picard subspace, %.1f directions on average)\n",
           t->block, t->block_flows, (double)t->block_dirs / t->block_flows);
  printf("time_linear_algebra = %.3f s\n", t->linalg);
}

typedef struct {
  FILE *f, *fo;
  int failed;               /* a write failed (csv_file reported it): stopped */
  int rows;                 /* points written                                   */
  orbit_watch *watch;   /* progress: a log line per point, updates between (orbit_progress.c) */
  int nspecial;
  char special[64][160];
  double max_amp, max_amp_W; /* the largest l/4 amplitude on the branch */
} branch_out;

static int orbit_row(void *ctx, int index, double W, double t, const double h[5])
{
  branch_out *bo = ctx;
  if (bo->fo) out_branch_orbit_row(bo->fo, index, W, t, h);
  return 0;
}

static int point_row(void *ctx, const branch_point *p)
{
  branch_out *bo = ctx;
  /* the point's sampled orbit first, then its row: a row only for a point
   * whose orbit is on disk; a failed write stops the branch (issue 25, D3) */
  if ((bo->fo && csv_file_flush(bo->fo)) || (out_branch_row(bo->f, p), csv_file_flush(bo->f))) {
    bo->failed = 1;
    return 1;
  }
  bo->rows++;
  if (!(p->m.amplitude_quarter <= bo->max_amp)) bo->max_amp = p->m.amplitude_quarter, bo->max_amp_W = p->W;
  if (p->bifurcation[0] && bo->nspecial < 64)
    snprintf(bo->special[bo->nspecial++], sizeof bo->special[0], "%s = %.6f m/s, amplitude %.6g m, period %.6g s",
             p->bifurcation, p->W, p->m.amplitude_quarter, p->T);
  progress_log(&bo->watch->pr, "point %3d  W = %8.4f m/s  A = %.4g m  T = %.5g s  %s  |mu| %.4f  %s", p->index, p->W,
               p->m.amplitude_quarter, p->T, p->stable ? "stable  " : "unstable", p->max_multiplier, p->bifurcation);
  return 0;
}

static int cmd_branch(int argc, char **argv)
{
  branch_args a;
  const char *model_path;
  int status = branch_parse(argc, argv, &a, &model_path);
  if (status) return status < 0 ? 0 : status;
  gallop_model *m = cli_read_model(model_path);
  if (!m) return 1;
  cli_mesh_warning("branch", m);   /* before the start, which may fail */
  char err[1024];
  orbit_watch ow;
  orbit_watch_attach(&ow, &a.o, "gallop branch", 0);
  orbit_ctx *c = orbit_create(m, &a.o, err, sizeof err);
  if (!c) { orbit_watch_end(&ow); fprintf(stderr, "gallop branch: %s\n", err); model_free(m); return 1; }
  branch_out bo;
  memset(&bo, 0, sizeof bo);
  bo.watch = &ow;
  status = 1;
  const double t0 = dyn_clock();
  /* the Hopf point */
  double Wh = NAN, T0 = NAN, *x0 = NULL;
  char from[1400] = "";
  if (a.from_orbit) {
    /* a converged orbit: its W, T and state */
    if (!(x0 = malloc((size_t)c->nd * sizeof *x0))) goto done;
    if (cli_state_start(c, "branch", a.from_orbit, 1, &Wh, NAN, x0, &T0, from, sizeof from)) goto done;
    if (!(Wh >= a.A && Wh <= a.B)) {
      fprintf(stderr, "gallop branch: the orbit of %s is at W = %g m/s, outside --wind-range %g:%g m/s\n",
              a.from_orbit, Wh, a.A, a.B);
      status = 2;
      goto done;
    }
  } else if (branch_hopf_point(c, &a, &Wh))
    goto done;
  bo.f = csv_table_open(a.out, &csv_branch, cli_provenance(argc, argv));
  if (!bo.f) goto done;
  if (a.orbits) {
    bo.fo = csv_table_open(a.orbits, &csv_branch_orbits, cli_provenance(argc, argv));
    if (!bo.fo) goto done;
  }
  printf("model = %s\n", m->path);
  printf("wind_range = %g:%g m/s\n", a.A, a.B);
  if (x0) printf("orbit_start = %.6f m/s, %s, direction %s\n", Wh, from, a.direction ? a.direction : "up");
  else if (!isnan(a.from_W)) printf("hopf_start = %.6f m/s (the crossing nearest --from-hopf %s)\n", Wh, a.from);
  else printf("hopf_start = %.6f m/s (%s)\n", Wh, a.from);
  printf("unknowns = %d (section state) + period + wind speed\n", c->nd);
  printf("integrator = IDAS, rtol %.3g, atol %.3g; Newton ftol %.3g\n", a.o.rtol, a.o.atol, a.o.ftol);
  printf("jac_tol = %g (the Newton Jacobian's flow at %g rtol, %g atol; Newton-Picard: its block flows far from "
           "the solution)\n", a.o.jac_tol, a.o.jac_tol * a.o.rtol,
         a.o.jac_tol * a.o.atol);
  fflush(stdout);
  branch_result res;
  const int rc = x0 ? branch_run_from_orbit(c, Wh, x0, T0, a.direction && !strcmp(a.direction, "down") ? -1 : +1, &a.b,
                                            point_row, a.orbits ? orbit_row : NULL, &bo, &res)
                    : branch_run(c, Wh, &a.b, point_row, a.orbits ? orbit_row : NULL, &bo, &res);
  orbit_watch_end(&ow);
  for (int k = 0; k < bo.nspecial; k++) printf("%s\n", bo.special[k]);
  printf("points = %d\n", bo.rows);
  if (bo.rows > 0) printf("max_amplitude_quarter = %.9g m (at W = %.6f m/s)\n", bo.max_amp, bo.max_amp_W);
  if (bo.failed) printf("stopped = write error (the points before it are in the files)\n");
  else if (rc) {
    fprintf(stderr, "gallop branch: %s\n", res.message);
    printf("stopped = %s\n", res.failed ? "loss of convergence" : "error");
  }
  branch_print_times(c);
  printf("wall_time = %.3f s\n", dyn_clock() - t0);
  status = rc || bo.failed ? 1 : 0;
done:
  orbit_watch_end(&ow);
  if (csv_file_close(bo.f)) status = 1;
  if (csv_file_close(bo.fo)) status = 1;
  free(x0);
  orbit_free(c);
  model_free(m);
  return status;
}

const cli_command cli_cmd_branch = {
  "branch", "MODEL --out FILE [options]",
  "the branch of periodic orbits in W from a Hopf point, with its special points",
  "Pseudo-arclength continuation of the shooting equations in (x0, T, W) from a Hopf\n"
  "point of `gallop onset`, with the Floquet multipliers at every point; folds,\n"
  "branch points, period doublings and torus points are located by bisection\n"
  "(docs/orbits.md).\n"
  "Summary: each special point (hopf, fold, branch-point, period-doubling, torus, end) with W and\n"
  "amplitude, points, max_amplitude_quarter.\n",
  branch_opts, cmd_branch
};
