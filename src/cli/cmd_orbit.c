/*
 * cmd_orbit.c -- `gallop orbit MODEL --wind W [--perturb MODE:AMP]
 * [--period-guess T] [--out FILE] [--multipliers FILE] [options]`: one
 * periodic galloping orbit by shooting with IDAS sensitivities and Newton
 * (orbit_shoot.h), and its Floquet multipliers (floquet.h).
 *
 *   start  default: the least stable mode integrated with IDA until the
 *          sweep's cycle detector calls the motion periodic; --perturb: the
 *          equilibrium plus the named mode (`least` for the least stable)
 *          with its period 2 pi / omega.
 *   stdout `name = value unit` lines: period, amplitude_quarter(_y, _z),
 *          amplitude_mid, max_tension, min_tension, stable, max_multiplier,
 *          trivial_multiplier (its distance from 1), newton_iterations,
 *          residual, and the time split.
 *   --out FILE          one period, `gallop run`'s columns
 *                       t,y_quarter,z_quarter,y_mid,z_mid,twist_mid_deg.
 *   --multipliers FILE  index,re,im,modulus (largest modulus first).
 *   --envelope FILE     per node over the period: `gallop run --envelope`'s
 *                       ranges and best-fit ellipse (out_run.h, envelope.h).
 *   --vtk DIR           the period as a ParaView series (vtk_write.h).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../analysis/floquet.h"
#include "../analysis/onset.h"
#include "../analysis/orbit_shoot.h"
#include "cli.h"
#include "out_run.h"

static const char orbit_usage[] =
  "usage: gallop orbit MODEL --wind W [--perturb MODE:AMP] [--period-guess T]\n"
  "                    [--out FILE] [--multipliers FILE] [--envelope FILE] [--vtk DIR]\n"
  "                    [--rtol R] [--atol A]\n"
  "                    [--ftol F] [--max-iters N] [--samples N] [--t-max T]\n"
  "                    [--sens-errcon] [--ice-angle DEG]\n";

typedef struct {
  const char *model, *out, *mult, *perturb, *envelope, *vtk;
  double W, period_guess, ice_angle;
  orbit_options o;
} orbit_args;

/* 0, or 2 after a usage message. */
static int orbit_parse(int argc, char **argv, orbit_args *a)
{
  memset(a, 0, sizeof *a);
  a->W = a->period_guess = a->ice_angle = NAN;
  orbit_options_default(&a->o);
  for (int i = 2; i < argc; i++) {
    const char *val = i + 1 < argc ? argv[i + 1] : NULL;
    if (!strcmp(argv[i], "--out") && val) { a->out = val; i++; }
    else if (!strcmp(argv[i], "--multipliers") && val) { a->mult = val; i++; }
    else if (!strcmp(argv[i], "--perturb") && val) { a->perturb = val; i++; }
    else if (!strcmp(argv[i], "--envelope") && val) { a->envelope = val; i++; }
    else if (!strcmp(argv[i], "--vtk") && val) { a->vtk = val; i++; }
    else if (!strcmp(argv[i], "--wind")) { a->W = cli_double("--wind", val); i++; }
    else if (!strcmp(argv[i], "--period-guess")) { a->period_guess = cli_double("--period-guess", val); i++; }
    else if (!strcmp(argv[i], "--rtol")) { a->o.rtol = cli_double("--rtol", val); i++; }
    else if (!strcmp(argv[i], "--atol")) { a->o.atol = cli_double("--atol", val); i++; }
    else if (!strcmp(argv[i], "--ftol")) { a->o.ftol = cli_double("--ftol", val); i++; }
    else if (!strcmp(argv[i], "--max-iters")) { a->o.max_iters = cli_int("--max-iters", val); i++; }
    else if (!strcmp(argv[i], "--samples")) { a->o.samples = cli_int("--samples", val); i++; }
    else if (!strcmp(argv[i], "--t-max")) { a->o.t_max = cli_double("--t-max", val); i++; }
    else if (!strcmp(argv[i], "--sens-errcon")) a->o.sens_errcon = 1;
    else if (!strcmp(argv[i], "--ice-angle")) { a->ice_angle = cli_double("--ice-angle", val); i++; }
    else if (argv[i][0] == '-') { fprintf(stderr, "gallop orbit: unknown option '%s'\n%s", argv[i], orbit_usage); return 2; }
    else if (!a->model) a->model = argv[i];
    else { fprintf(stderr, "gallop orbit: unexpected argument '%s'\n", argv[i]); return 2; }
  }
  if (!a->model || isnan(a->W)) { fputs(orbit_usage, stderr); return 2; }
  if (!(a->W >= 0.0) || !(a->o.rtol > 0) || !(a->o.atol > 0) || !(a->o.ftol > 0) || a->o.max_iters < 1 ||
      a->o.samples < 8 || !(a->o.t_max > 0) || (!isnan(a->period_guess) && !(a->period_guess > 0))) {
    fprintf(stderr, "gallop orbit: --wind must be >= 0; --rtol, --atol, --ftol, --max-iters, --t-max, "
                    "--period-guess > 0; --samples >= 8\n");
    return 2;
  }
  return 0;
}

/* The rows of the measured period: --out's history columns, and the whole
 * cable for --envelope and --vtk (out_run, as `gallop run`). */
typedef struct { FILE *f; out_run *extra; } out_rows;

static int write_row(void *ctx, double t, const double h[5], const double *y)
{
  out_rows *o = ctx;
  if (o->f) fprintf(o->f, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", t, h[0], h[1], h[2], h[3], h[4]);
  if (o->extra) {
    out_run_row(o->extra, t, y);
    if (o->extra->failed) return 1;
  }
  return 0;
}

int cmd_orbit(int argc, char **argv)
{
  orbit_args a;
  int status = orbit_parse(argc, argv, &a);
  if (status) return status;
  char mode[64] = "";
  double amp = 0.0;
  if (a.perturb) {
    if (cli_mode_amplitude("orbit", a.perturb, mode, sizeof mode, &amp)) return 2;
    if (!(amp > 0.0)) { fprintf(stderr, "gallop orbit: --perturb amplitude must be > 0\n"); return 2; }
    if (!strcmp(mode, "least")) mode[0] = '\0';
  }
  gallop_model *m = cli_read_model(a.model);
  if (!m) return 1;
  if (!isnan(a.ice_angle)) onset_set_ice_angle(m, a.ice_angle);
  char err[1024];
  orbit_ctx *c = orbit_create(m, &a.o, err, sizeof err);
  if (!c) { fprintf(stderr, "gallop orbit: %s\n", err); model_free(m); return 1; }
  orbit_solution sol;
  memset(&sol, 0, sizeof sol);
  floquet_result fl;
  memset(&fl, 0, sizeof fl);
  FILE *fo = NULL, *fm = NULL;
  out_run extra;
  int extra_open = 0;
  double *x = malloc((size_t)c->nd * sizeof *x), T = NAN;
  const double t0 = dyn_clock();
  status = 1;
  if (!x) goto done;
  printf("model = %s\n", m->path);
  if (!isnan(a.ice_angle)) printf("ice_angle = %.6g deg\n", a.ice_angle);
  printf("wind_speed = %.6g m/s\n", a.W);
  printf("unknowns = %d (differential state on the section) + period\n", c->nd);
  printf("integrator = IDAS, rtol %.3g, atol %.3g, staggered sensitivities%s\n", a.o.rtol, a.o.atol,
         a.o.sens_errcon ? " in the error test" : " (not in the error test)");
  fflush(stdout);
  if (a.perturb) {
    char name[64];
    if (orbit_start_mode(c, a.W, mode, amp, x, &T, name, sizeof name, err, sizeof err)) {
      fprintf(stderr, "gallop orbit: %s\n", err);
      goto done;
    }
    printf("start = mode %s, %.6g m, period guess %.6g s\n", name, amp, T);
  } else {
    sweep_state st;
    if (orbit_start_settle(c, a.W, x, &T, &st, err, sizeof err)) {
      fprintf(stderr, "gallop orbit: %s\n", err);
      goto done;
    }
    printf("start = IDA from the least stable mode until %s, period %.6g s\n", sweep_state_name(st), T);
  }
  const double t_start = dyn_clock() - t0;
  if (!isnan(a.period_guess)) T = a.period_guess;
  fflush(stdout);
  if (orbit_solve(c, a.W, x, T, &sol)) {
    fprintf(stderr, "gallop orbit: %s\n", sol.why);
    printf("converged = no\n");
    printf("newton_iterations = %d\n", sol.newton_iters);
    printf("residual = %.3e\n", sol.residual);
    goto done;
  }
  const double tl = dyn_clock();
  if (floquet_compute(c->nd, sol.M, &fl, err, sizeof err)) {
    fprintf(stderr, "gallop orbit: %s\n", err);
    goto done;
  }
  c->tm.linalg += dyn_clock() - tl;
  out_rows orow = { NULL, NULL };
  if (a.out) {
    fo = cli_csv_open(a.out, "t,y_quarter,z_quarter,y_mid,z_mid,twist_mid_deg", argc, argv);
    if (!fo) goto done;
    orow.f = fo;
  }
  if (a.envelope || a.vtk) {
    /* the envelope over the whole period (settle 0) */
    const out_run_paths xp = { .envelope = a.envelope, .vtk = a.vtk, .settle = 0.0 };
    extra_open = 1;
    if (out_run_open_as(&extra, "orbit", c->s, a.W, sol.T, &xp, argc, argv)) goto done;
    orow.extra = &extra;
  }
  orbit_measures om;
  if (orbit_measure(c, sol.x, sol.T, a.W, &om, fo || orow.extra ? write_row : NULL, &orow, err, sizeof err)) {
    fprintf(stderr, "gallop orbit: measuring the period: %s\n", err);
    goto done;
  }
  if (a.mult) {
    fm = cli_csv_open(a.mult, "index,re,im,modulus", argc, argv);
    if (!fm) goto done;
    for (int i = 0; i < fl.n; i++)
      fprintf(fm, "%d,%.17g,%.17g,%.17g\n", i, fl.re[i], fl.im[i], hypot(fl.re[i], fl.im[i]));
  }
  printf("converged = yes\n");
  printf("period = %.9g s\n", sol.T);
  printf("amplitude_quarter = %.9g m\n", om.amplitude_quarter);
  printf("amplitude_quarter_y = %.9g m\n", om.amplitude_quarter_y);
  printf("amplitude_quarter_z = %.9g m\n", om.amplitude_quarter_z);
  printf("amplitude_mid = %.9g m\n", om.amplitude_mid);
  printf("max_tension = %.9g N\n", om.max_tension);
  printf("min_tension = %.9g N\n", om.min_tension);
  printf("stable = %s\n", fl.stable ? "yes" : "no");
  printf("max_multiplier = %.9g\n", fl.max_modulus);
  printf("trivial_multiplier = %.3e\n", fl.trivial_distance);
  printf("unstable_multipliers = %d real > 1, %d real < -1, %d complex\n", fl.n_pos, fl.n_neg, fl.n_cpx);
  printf("newton_iterations = %d\n", sol.newton_iters);
  printf("residual = %.3e\n", sol.residual);
  printf("time_start = %.3f s\n", t_start);
  printf("time_integration = %.3f s (%ld flows)\n", c->tm.integrate, c->tm.flows);
  printf("time_sensitivities = %.3f s (%ld flows with %d sensitivities)\n", c->tm.sensitivities, c->tm.sens_flows,
         c->nd);
  printf("time_linear_algebra = %.3f s\n", c->tm.linalg);
  printf("wall_time = %.3f s\n", dyn_clock() - t0);
  status = 0;
done:
  if (extra_open && out_run_close(&extra, NULL)) status = 1;
  if (fo && fclose(fo)) status = 1;
  if (fm && fclose(fm)) status = 1;
  floquet_free(&fl);
  orbit_solution_free(&sol);
  free(x);
  orbit_free(c);
  model_free(m);
  return status;
}
