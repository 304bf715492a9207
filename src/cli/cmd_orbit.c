/*
 * cmd_orbit.c -- `gallop orbit MODEL --wind W [--perturb MODE:AMP]
 * [--period-guess T] [--segments K] [--out FILE] [--multipliers FILE]
 * [options]`: one periodic galloping orbit by single shooting (or multiple
 * shooting on K segments, orbit_multishoot.h) with IDAS sensitivities and
 * Newton (orbit_shoot.h), and its Floquet multipliers (floquet.h).
 *
 *   start  default: the least stable mode integrated with IDA until the
 *          sweep's cycle detector calls the motion periodic; --perturb: the
 *          equilibrium plus the named mode (`least` for the least stable)
 *          with its period 2 pi / omega; --from-run FILE: a state file
 *          (io/state_file.h, cli_state.h).
 *   --state-out FILE    the orbit's start state with T and W (a state file).
 *   stdout `name = value unit` lines: period, amplitude_quarter(_y, _z),
 *          amplitude_mid, max_tension, min_tension, stable, max_multiplier,
 *          trivial_multiplier (its distance from 1; also as
 *          trivial_multiplier_distance, the name that says so), newton_iterations,
 *          residual, and the time split.
 *   --out FILE          one period, `gallop run`'s columns
 *                       t,y_quarter,z_quarter,y_mid,z_mid,twist_mid_deg.
 *   --multipliers FILE  index,re,im,modulus (largest modulus first).
 *   --envelope FILE     per node over the period: `gallop run --envelope`'s
 *                       ranges and best-fit ellipse (out_run.h, envelope.h).
 *   --vtk DIR           the period as a ParaView series (vtk_write.h).
 */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/orbits/floquet.h"
#include "analysis/orbits/floquet_arpack.h"
#include "analysis/orbits/orbit_hopf.h"
#include "analysis/stability/onset.h"
#include "analysis/orbits/orbit_krylov.h"
#include "analysis/orbits/orbit_multishoot.h"
#include "analysis/orbits/orbit_shoot.h"
#include "cli.h"
#include "orbit_progress.h"
#include "io/out_orbit.h"
#include "cli_state.h"
#include "io/out_run.h"

typedef struct {
  const char *out, *mult, *perturb, *envelope, *vtk, *from_run, *state_out, *newton, *sens_corrector;
  double W, period_guess;
  int sens_errcon, mult_count, segments;
  orbit_options o;
} orbit_args;

static const cli_option orbit_opts[] = {
  { "--wind", "W", CLI_DOUBLE, offsetof(orbit_args, W), CLI_WIND, "wind speed, m/s (required)" },
  { "--perturb", "MODE:AMP", CLI_STRING, offsetof(orbit_args, perturb), 0,
    "start from the equilibrium plus a mode (least: the least stable), m, with its\n"
    "period, instead of an IDA run settled by the sweep's cycle detector" },
  { "--from-run", "FILE", CLI_STRING, offsetof(orbit_args, from_run), 0,
    "start from a state file (gallop run/orbit --state-out); --wind defaults to\n"
    "its speed, the period to its own, else the least stable mode's" },
  { "--state-out", "FILE", CLI_STRING, offsetof(orbit_args, state_out), CLI_OUTPUT,
    "the orbit's start state, period and W as a state file (docs/cli.md)" },
  { "--period-guess", "T", CLI_DOUBLE, offsetof(orbit_args, period_guess), CLI_POSITIVE,
    "period of the start, s (default: from the start)" },
  { "--out", "FILE", CLI_STRING, offsetof(orbit_args, out), CLI_OUTPUT,
    "one period, run's columns t,y_quarter,z_quarter,y_mid,z_mid,twist_mid_deg" },
  { "--multipliers", "FILE", CLI_STRING, offsetof(orbit_args, mult), CLI_OUTPUT,
    "the Floquet multipliers index,re,im,modulus (largest modulus first)" },
  { "--envelope", "FILE", CLI_STRING, offsetof(orbit_args, envelope), CLI_OUTPUT,
    "per node over the period: run's envelope columns (ranges, best-fit ellipse)" },
  { "--vtk", "DIR", CLI_STRING, offsetof(orbit_args, vtk), CLI_OUTDIR, "ParaView series DIR/orbit.pvd, one frame per sample" },
  { "--rtol", "R", CLI_DOUBLE, offsetof(orbit_args, o.rtol), CLI_POSITIVE, "IDAS relative tolerance" },
  { "--atol", "A", CLI_DOUBLE, offsetof(orbit_args, o.atol), CLI_POSITIVE, "IDAS absolute tolerance" },
  { "--jac-tol", "F", CLI_DOUBLE, offsetof(orbit_args, o.jac_tol), CLI_POSITIVE,
    "the Newton Jacobian's sensitivity flows at F times rtol and atol, and\n"
    "Newton-Picard's block flows far from the solution (default 100; 1: the full\n"
    "tolerances; docs/orbits.md)" },
  { "--ftol", "F", CLI_DOUBLE, offsetof(orbit_args, o.ftol), CLI_POSITIVE, "Newton tolerance on the shooting residual" },
  { "--max-iters", "N", CLI_INT, offsetof(orbit_args, o.max_iters), 0, "Newton iterations allowed (>= 1)" },
  { "--samples", "N", CLI_INT, offsetof(orbit_args, o.samples), 0, "samples of the period for the measures (>= 8)" },
  { "--t-max", "T", CLI_DOUBLE, offsetof(orbit_args, o.t_max), CLI_POSITIVE, "time limit of the settling run, s" },
  { "--segments", "K", CLI_INT, offsetof(orbit_args, segments), 0,
    "multiple shooting on K segments of T/K (default 1: single shooting; at most\n"
    "1000), for orbits single shooting cannot converge (docs/orbits.md)" },
  { "--sens-errcon", NULL, CLI_FLAG, offsetof(orbit_args, sens_errcon), 0,
    "include the sensitivities in IDAS' error test (docs/orbits.md)" },
  { "--sens-corrector", "auto|linear|newton", CLI_STRING, offsetof(orbit_args, sens_corrector), 0,
    "the sensitivities' corrector at each step: linear, one fresh matrix and one\n"
    "solve; newton, IDAS's Newton iteration on an older matrix; auto (default):\n"
    "linear for flows of 4 sensitivities or more (docs/orbits.md)" },
  { "--newton", "dense|krylov|picard|auto", CLI_STRING, offsetof(orbit_args, newton), 0,
    "shooting Jacobian: dense M from nd sensitivities, matrix-free GMRES with one\n"
    "sensitivity per product, or Newton-Picard on the dominant subspace of M (auto:\n"
    "picard from 300 unknowns, dense below; docs/orbits.md)" },
  { "--picard-rho", "R", CLI_DOUBLE, offsetof(orbit_args, o.np_rho), CLI_POSITIVE,
    "Newton-Picard: every multiplier of modulus >= R in the subspace (default 0.5)" },
  { "--settle-tol", "R", CLI_DOUBLE, offsetof(orbit_args, o.settle_tol), CLI_POSITIVE,
    "settling start: stop at this relative change of the cycle amplitude (default\n"
    "the sweep's 2e-3); Newton converges the rest" },
  { "--multipliers-count", "K", CLI_INT, offsetof(orbit_args, mult_count), 0,
    "after a krylov solve: the K largest multipliers by ARPACK (default 6)" },
  CLI_END
};

/* 0, or 2 after a usage message; -1 after --help. */
static int orbit_parse(int argc, char **argv, orbit_args *a, const char **model)
{
  memset(a, 0, sizeof *a);
  a->W = a->period_guess = NAN;
  a->segments = 1;
  orbit_options_default(&a->o);
  a->o.newton = ORBIT_NEWTON_AUTO;   /* the library's default is dense (sol.M) */
  a->mult_count = FLOQUET_ARPACK_NEV;
  const int rc = cli_parse(&cli_cmd_orbit, argc, argv, a, model);
  if (rc) return rc;
  if (a->sens_errcon) a->o.sens_errcon = 1;
  if (a->sens_corrector) {
    if (!strcmp(a->sens_corrector, "auto")) a->o.sens_corrector = ORBIT_SENS_AUTO;
    else if (!strcmp(a->sens_corrector, "linear")) a->o.sens_corrector = ORBIT_SENS_LINEAR;
    else if (!strcmp(a->sens_corrector, "newton")) a->o.sens_corrector = ORBIT_SENS_NEWTON;
    else {
      fprintf(stderr, "gallop orbit: --sens-corrector must be auto, linear or newton (got '%s')\n",
              a->sens_corrector);
      return 2;
    }
  }
  if (a->newton) {
    static const char *const names[] = { "dense", "krylov", "auto", "picard" };
    int k = 0;
    while (k < 4 && strcmp(a->newton, names[k])) k++;
    if (k == 4) {
      fprintf(stderr, "gallop orbit: --newton must be dense, krylov, picard or auto (got '%s')\n", a->newton);
      return 2;
    }
    a->o.newton = k;   /* ORBIT_NEWTON_DENSE, _KRYLOV, _AUTO, _PICARD */
  }
  if (a->mult_count < 1) {
    fprintf(stderr, "gallop orbit: --multipliers-count must be >= 1\n");
    return 2;
  }
  if (!a->from_run && cli_require(&cli_cmd_orbit, "--wind", isnan(a->W) ? NULL : &a->W)) return 2;
  if (a->from_run && a->perturb) {
    fprintf(stderr, "gallop orbit: --from-run and --perturb are two starts: give one\n");
    return 2;
  }
  if (a->o.max_iters < 1 || a->o.samples < 8 || a->segments < 1) {
    fprintf(stderr, "gallop orbit: --max-iters and --segments must be >= 1 and --samples >= 8\n");
    return 2;
  }
  if (a->segments > ORBIT_MSHOOT_MAX_SEGMENTS) {
    fprintf(stderr, "gallop orbit: option --segments must lie within [1, %d] (got %d)\n", ORBIT_MSHOOT_MAX_SEGMENTS,
            a->segments);
    return 2;
  }
  /* multiple shooting assembles its sparse block Jacobian: no matrix-free variant */
  if (a->segments > 1 && (a->o.newton == ORBIT_NEWTON_KRYLOV || a->o.newton == ORBIT_NEWTON_PICARD)) {
    fprintf(stderr, "gallop orbit: --segments %d and --newton %s cannot be combined (multiple shooting is "
            "dense per segment)\n", a->segments, a->newton);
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
  /* checked row by row: a failed write stops the measure (issue 25, D5) */
  if (o->f && (out_history_row(o->f, t, h), csv_file_flush(o->f))) return 1;
  if (o->extra) {
    out_run_row(o->extra, t, y);
    if (o->extra->failed) return 1;
  }
  return 0;
}

/* The set-up lines of the summary. */
static void orbit_print_setup(const orbit_args *a, const orbit_ctx *c)
{
  printf("model = %s\n", c->s->model->path);
  cli_mesh_warning("orbit", c->s->model);
  printf("wind_speed = %.6g m/s\n", a->W);
  if (a->segments > 1) {
    printf("segments = %d\n", a->segments);
    printf("unknowns = %ld (differential state at %d points) + period\n", (long)a->segments * c->nd, a->segments);
  } else
    printf("unknowns = %d (differential state on the section) + period\n", c->nd);
  printf("integrator = IDAS, rtol %.3g, atol %.3g, staggered sensitivities%s, %s\n", a->o.rtol, a->o.atol,
         a->o.sens_errcon ? " in the error test" : " (not in the error test)",
         a->o.sens_corrector == ORBIT_SENS_NEWTON   ? "IDAS's Newton corrector"
         : a->o.sens_corrector == ORBIT_SENS_LINEAR ? "one-solve linear corrector"
                                                    : "one-solve linear corrector from 4 sensitivities");
  if (a->segments <= 1 && !orbit_newton_is_krylov(c))
    printf("jac_tol = %g (the Newton Jacobian's flow at %g rtol, %g atol; Newton-Picard: its block flows far from "
           "the solution)\n", a->o.jac_tol, a->o.jac_tol * a->o.rtol,
           a->o.jac_tol * a->o.atol);
  fflush(stdout);
}

/* The default start (orbit_start_default: near a Hopf point, with
 * try_hopf, the normal form; else a settled IDA run) and its summary line;
 * *hopf: 1 for the normal form.  0, or 1 with err. */
static int default_start(orbit_ctx *c, double W, int try_hopf, double *x, double *T, int *hopf, char *err,
                         size_t errlen)
{
  orbit_hopf_info h;
  sweep_state st;
  char why[768];
  if (orbit_start_default(c, W, try_hopf, x, T, hopf, &h, &st, why, sizeof why, err, errlen)) return 1;
  if (*hopf)
    printf("start = Hopf normal form of %s (sigma %.4g 1/s, l1 %.4g, |z| %.4g), largest translation %.4g m, "
           "period %.6g s\n", h.mode, h.sigma, h.l1, h.r, h.amp, *T);
  else
    printf("start = IDA from the least stable mode until %s, period %.6g s%s%s\n", sweep_state_name(st), *T,
           try_hopf ? "; not the Hopf normal form: " : "", try_hopf ? why : "");
  return 0;
}

/* The start (x, T) at W when it is not a state file: a mode (--perturb)
 * or the default start; its summary line.  0, or 1 after a message. */
static int orbit_start(orbit_ctx *c, const orbit_args *a, const char *mode, double amp, double *x, double *T,
                       int *hopf)
{
  char err[1024];
  if (a->perturb) {
    char name[64];
    if (orbit_start_mode(c, a->W, mode, amp, x, T, name, sizeof name, err, sizeof err)) {
      fprintf(stderr, "gallop orbit: %s\n", err);
      return 1;
    }
    printf("start = mode %s, %.6g m, period guess %.6g s\n", name, amp, *T);
    return 0;
  }
  if (default_start(c, a->W, 1, x, T, hopf, err, sizeof err)) {
    fprintf(stderr, "gallop orbit: %s\n", err);
    return 1;
  }
  return 0;
}

/* Newton from (x, T), single or multiple shooting: 0 converged, else 1;
 * from the normal form's start (hopf), a failure settles and tries again. */
static int orbit_solve_any(orbit_ctx *c, const orbit_args *a, double *x, double T, int hopf, orbit_solution *sol)
{
  if (a->segments <= 1) {
    const int failed = orbit_solve(c, a->W, x, T, sol);
    if (!failed || !hopf || !isnan(a->period_guess)) return failed;
    char err[1024];
    fprintf(stderr, "gallop orbit: from the Hopf normal form: %s; settling instead\n", sol->why);
    orbit_solution_free(sol);
    if (default_start(c, a->W, 0, x, &T, &hopf, err, sizeof err)) {
      snprintf(sol->why, sizeof sol->why, "%.500s", err);
      return 1;
    }
    return orbit_solve(c, a->W, x, T, sol);
  }
  double *X = malloc((size_t)a->segments * c->nd * sizeof *X);
  if (!X) {
    snprintf(sol->why, sizeof sol->why, "out of memory for the %d segments' start points", a->segments);
    return 1;
  }
  const int failed = orbit_mshoot_start(c, a->W, a->segments, x, T, X, sol->why, sizeof sol->why) ||
                     orbit_msolve(c, a->W, a->segments, X, T, sol, NULL);
  free(X);
  return failed;
}

/* A solve that is no orbit: the lines of the summary, the state kept. */
static void orbit_report_failure(orbit_ctx *c, const orbit_args *a, const orbit_solution *sol,
                                 const floquet_result *fl)
{
  if (a->state_out && sol->x) cli_state_write_orbit(c, "orbit", a->state_out, a->W, sol->x, sol->T, 0);
  printf("converged = no\n");
  if (fl) {
    printf("trivial_multiplier = %.3e\n", fl->trivial_distance);   /* kept: the distance, despite the name */
    printf("trivial_multiplier_distance = %.3e (|mu - 1| of the trivial Floquet multiplier)\n", fl->trivial_distance);
  }
  printf("newton_iterations = %d\n", sol->newton_iters);
  printf("residual = %.3e\n", sol->residual);
}

/* The multipliers of the solution (dense M, or ARPACK after a Krylov
 * solve), and the test that it is a cycle.  0, or 1 after a message. */
static int orbit_multipliers(orbit_ctx *c, const orbit_args *a, const orbit_solution *sol, floquet_result *fl,
                             long *arpack_products)
{
  char err[1024];
  const double tl = dyn_clock(), t_dir = c->tm.directional;
  const int nev = a->mult_count < c->nd - 2 ? a->mult_count : c->nd - 2;
  if (sol->krylov ? floquet_arpack(c, sol->x, sol->T, a->W, nev, fl, arpack_products, err, sizeof err)
                  : orbit_solution_floquet(c, sol, fl, err, sizeof err)) {
    fprintf(stderr, "gallop orbit: %s\n", err);
    return 1;
  }
  c->tm.linalg += dyn_clock() - tl - (sol->krylov ? c->tm.directional - t_dir : 0.0);
  /* The time shift along the orbit is a multiplier at exactly 1: far from
   * it, Newton stopped on something else (a state near the equilibrium,
   * where any T nearly solves the equations), not on a cycle. */
  if (!(fl->trivial_distance <= ORBIT_TRIVIAL_MAX)) {
    fprintf(stderr, "gallop orbit: Newton (W = %g m/s) stopped where the trivial Floquet multiplier is %.3g from 1 "
            "(at most %g on a periodic orbit): not a cycle; start nearer the orbit or tighten --ftol/--rtol\n",
            a->W, fl->trivial_distance, ORBIT_TRIVIAL_MAX);
    orbit_report_failure(c, a, sol, fl);
    return 1;
  }
  return 0;
}

/* The measured period and the files (--out, --envelope, --vtk,
 * --multipliers).  0, or 1 after a message. */
static int orbit_write(orbit_ctx *c, const orbit_args *a, const orbit_solution *sol, const floquet_result *fl,
                       orbit_measures *om, int argc, char **argv)
{
  char err[1024];
  const io_provenance *prov = cli_provenance(argc, argv);
  int status = 1;
  FILE *fm = NULL;
  out_run extra;
  int extra_open = 0;
  out_rows orow = { NULL, NULL };
  if (a->out && !(orow.f = csv_table_open(a->out, &csv_run_history, prov))) goto done;
  if (a->envelope || a->vtk) {
    /* the envelope over the whole period (settle 0) */
    const out_run_paths xp = { .envelope = a->envelope, .vtk = a->vtk, .settle = 0.0 };
    extra_open = 1;
    if (out_run_open_as(&extra, "orbit", c->s, a->W, sol->T, &xp, prov)) goto done;
    orow.extra = &extra;
  }
  if (orbit_measure(c, sol->x, sol->T, a->W, om, orow.f || orow.extra ? write_row : NULL, &orow, err, sizeof err)) {
    /* a failed write was named by csv_file / out_run already */
    if (!(orow.f && ferror(orow.f)) && !(orow.extra && orow.extra->failed))
      fprintf(stderr, "gallop orbit: measuring the period: %s\n", err);
    goto done;
  }
  if (a->mult) {
    if (!(fm = csv_table_open(a->mult, &csv_multipliers, prov))) goto done;
    if (out_multipliers_rows(fm, fl)) goto done;
  }
  status = 0;
done:
  if (extra_open && out_run_close(&extra, NULL)) status = 1;
  if (csv_file_close(orow.f)) status = 1;
  if (csv_file_close(fm)) status = 1;
  return status;
}

/* The result lines of the summary. */
static void orbit_print_result(const orbit_ctx *c, const orbit_solution *sol, const floquet_result *fl,
                               const orbit_measures *om, long arpack_products, double t_start, double t0)
{
  printf("converged = yes\n");
  printf("period = %.9g s\n", sol->T);
  printf("amplitude_quarter = %.9g m\n", om->amplitude_quarter);
  printf("amplitude_quarter_y = %.9g m\n", om->amplitude_quarter_y);
  printf("amplitude_quarter_z = %.9g m\n", om->amplitude_quarter_z);
  printf("amplitude_mid = %.9g m\n", om->amplitude_mid);
  printf("max_tension = %.9g N\n", om->max_tension);
  printf("min_tension = %.9g N\n", om->min_tension);
  printf("stable = %s\n", fl->stable ? "yes" : "no");
  printf("max_multiplier = %.9g\n", fl->max_modulus);
  printf("trivial_multiplier = %.3e\n", fl->trivial_distance);   /* kept: the distance, despite the name */
  printf("trivial_multiplier_distance = %.3e (|mu - 1| of the trivial Floquet multiplier)\n", fl->trivial_distance);
  printf("unstable_multipliers = %d real > 1, %d real < -1, %d complex\n", fl->n_pos, fl->n_neg, fl->n_cpx);
  printf("newton_iterations = %d\n", sol->newton_iters);
  printf("residual = %.3e\n", sol->residual);
  printf("newton = %s\n", sol->krylov ? "krylov" : sol->picard ? "picard" : "dense");
  if (sol->picard)
    printf("multipliers = %d of the Newton-Picard subspace (%d of modulus >= %g; %ld block flows, %ld "
           "sensitivities)\n", sol->nmult, sol->subspace_big, c->o.np_rho, sol->block_flows, c->tm.block_dirs);
  if (sol->krylov) {
    printf("krylov_iterations = %ld (GMRES, %ld products)\n", sol->krylov_iters, sol->krylov_products);
    printf("multipliers = %d largest by ARPACK (%ld products)\n", fl->n, arpack_products);
  }
  printf("time_start = %.3f s\n", t_start);
  printf("time_integration = %.3f s (%ld flows)\n", c->tm.integrate, c->tm.flows);
  printf("time_sensitivities = %.3f s (%ld flows with %d sensitivities)\n", c->tm.sensitivities, c->tm.sens_flows,
         c->nd);
  if (c->tm.block_flows)
    printf("time_block = %.3f s (%ld block flows of the Newton-Picard subspace)\n", c->tm.block, c->tm.block_flows);
  if (c->tm.dir_flows)
    printf("time_directional = %.3f s (%ld flows with one directional sensitivity)\n", c->tm.directional,
           c->tm.dir_flows);
  printf("time_linear_algebra = %.3f s\n", c->tm.linalg);
  printf("wall_time = %.3f s\n", dyn_clock() - t0);
}

static int cmd_orbit(int argc, char **argv)
{
  orbit_args a;
  const char *model_path;
  int status = orbit_parse(argc, argv, &a, &model_path);
  if (status) return status < 0 ? 0 : status;
  char mode[64] = "";
  double amp = 0.0;
  if (a.perturb) {
    if (cli_mode_amplitude("orbit", a.perturb, mode, sizeof mode, &amp)) return 2;
    if (!(amp > 0.0)) { fprintf(stderr, "gallop orbit: --perturb amplitude must be > 0\n"); return 2; }
    if (!strcmp(mode, "least")) mode[0] = '\0';
  }
  gallop_model *m = cli_read_model(model_path);
  if (!m) return 1;
  char err[1024];
  orbit_watch ow;   /* progress: the settling run and the Newton flows (orbit_progress.c) */
  orbit_watch_attach(&ow, &a.o, "gallop orbit", 1);
  orbit_ctx *c = orbit_create(m, &a.o, err, sizeof err);
  if (!c) { orbit_watch_end(&ow); fprintf(stderr, "gallop orbit: %s\n", err); model_free(m); return 1; }
  orbit_solution sol;
  memset(&sol, 0, sizeof sol);
  floquet_result fl;
  memset(&fl, 0, sizeof fl);
  double *x = malloc((size_t)c->nd * sizeof *x), T = NAN;
  int hopf = 0;
  const double t0 = dyn_clock();
  status = 1;
  if (!x) goto done;
  char from[1400] = "";
  if (a.from_run && cli_state_start(c, "orbit", a.from_run, 0, &a.W, a.period_guess, x, &T, from, sizeof from))
    goto done;
  orbit_print_setup(&a, c);
  if (a.from_run) printf("start = %s\n", from);
  else if (orbit_start(c, &a, mode, amp, x, &T, &hopf)) goto done;
  const double t_start = dyn_clock() - t0;
  if (!isnan(a.period_guess)) T = a.period_guess;
  fflush(stdout);
  const int failed = orbit_solve_any(c, &a, x, T, hopf, &sol);
  orbit_watch_end(&ow);
  if (failed) {
    fprintf(stderr, "gallop orbit: %s\n", sol.why);
    orbit_report_failure(c, &a, &sol, NULL);
    goto done;
  }
  long arpack_products = 0;
  if (orbit_multipliers(c, &a, &sol, &fl, &arpack_products)) goto done;
  if (a.state_out && cli_state_write_orbit(c, "orbit", a.state_out, a.W, sol.x, sol.T, 1)) goto done;
  orbit_measures om;
  if (orbit_write(c, &a, &sol, &fl, &om, argc, argv)) goto done;
  orbit_print_result(c, &sol, &fl, &om, arpack_products, t_start, t0);
  status = 0;
done:
  orbit_watch_end(&ow);
  floquet_free(&fl);
  orbit_solution_free(&sol);
  free(x);
  orbit_free(c);
  model_free(m);
  return status;
}

const cli_command cli_cmd_orbit = {
  "orbit", "MODEL --wind W [options]",
  "one periodic galloping orbit by shooting, and its Floquet multipliers",
  "Single shooting on the DAE: the differential state on a section and the period\n"
  "(--segments K: multiple shooting, the states at K points and the period),\n"
  "Newton with KINSOL, the monodromy from IDAS forward sensitivities, the Floquet\n"
  "multipliers by LAPACK dgeev; or matrix-free Newton-Krylov (--newton krylov)\n"
  "with the largest multipliers by ARPACK (docs/orbits.md). Summary: period, amplitude_quarter\n"
  "(_y, _z), amplitude_mid, max_tension, min_tension, stable, max_multiplier,\n"
  "trivial_multiplier (the distance |mu - 1|, also trivial_multiplier_distance), newton_iterations,\n"
  "residual and the time split.\n",
  orbit_opts, cmd_orbit
};
