/*
 * cmd_onset.c -- `gallop onset MODEL [--wind-range A:B] [--step S] [--out FILE]
 * [--sweep-out FILE] [--worst-ice-angle [--angle-range A:B] [--global-evals N]
 * [--local-evals N]]`: every zero crossing of the largest growth rate in the
 * range, bracketed on a sweep and located with NLopt to 1e-3 m/s (onset.h).
 *   stdout: `onset = X m/s (...)` / `restabilization = Y m/s (...)` lines
 *   CSV:    kind,wind_speed,mode,frequency_hz,growth_rate,bracket_lo,
 *           bracket_hi,nlopt_rc,evaluations
 * With --worst-ice-angle: the ice angle minimizing the onset speed (NLopt
 * GN_DIRECT_L, then LN_BOBYQA), then the crossings at that angle.
 */
#include <math.h>
#include <nlopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/continuation.h"
#include "analysis/onset.h"
#include "cli.h"

/* A:B with A < B: wind speeds (within the model file's bounds) or ice
 * angles (finite, within [-360, 360] degrees). */
static int parse_pair(const char *opt, const char *val, int wind, double *a, double *b)
{
  char tail;
  if (wind) {
    if (cli_wind_grid("onset", opt, val, 0, a, b, NULL)) return 1;
  } else if (!val || sscanf(val, "%lf:%lf%c", a, b, &tail) != 2 || !isfinite(*a) || !isfinite(*b) ||
             fabs(*a) > GALLOP_ANGLE_MAX || fabs(*b) > GALLOP_ANGLE_MAX) {
    fprintf(stderr, "gallop onset: %s '%s' must be A:B, finite angles within [-360, 360] degrees\n", opt,
            val ? val : "");
    return 1;
  }
  if (!(*b > *a)) {
    fprintf(stderr, "gallop onset: %s '%s' must be A:B with A < B\n", opt, val ? val : "");
    return 1;
  }
  return 0;
}

static void default_out(const char *model_path, char *buf, size_t len)
{
  const char *base = strrchr(model_path, '/');
  base = base ? base + 1 : model_path;
  const char *dot = strrchr(base, '.');
  const int n = dot ? (int)(dot - base) : (int)strlen(base);
  snprintf(buf, len, "results/onset_%.*s.csv", n, base);
}

int cmd_onset(int argc, char **argv)
{
  const char *model_path = NULL, *out = NULL, *sweep_out = NULL;
  onset_options o;
  onset_options_default(&o);
  int worst = 0, gevals = 24, levals = 12;
  modes_method method = MODES_AUTO;
  double amin = -90.0, amax = 90.0;
  for (int i = 2; i < argc; i++) {
    if (!strcmp(argv[i], "--out") && i + 1 < argc) out = argv[++i];
    else if (!strcmp(argv[i], "--sweep-out") && i + 1 < argc) sweep_out = argv[++i];
    else if (!strcmp(argv[i], "--wind-range")) {
      if (parse_pair("--wind-range", i + 1 < argc ? argv[i + 1] : NULL, 1, &o.A, &o.B)) return 2;
      i++;
    } else if (!strcmp(argv[i], "--angle-range")) {
      if (parse_pair("--angle-range", i + 1 < argc ? argv[i + 1] : NULL, 0, &amin, &amax)) return 2;
      i++;
    } else if (!strcmp(argv[i], "--step")) { o.step = cli_double("--step", i + 1 < argc ? argv[i + 1] : NULL); i++; }
    else if (!strcmp(argv[i], "--tol")) { o.tol = cli_double("--tol", i + 1 < argc ? argv[i + 1] : NULL); i++; }
    else if (!strcmp(argv[i], "--global-evals")) { gevals = cli_int("--global-evals", i + 1 < argc ? argv[i + 1] : NULL); i++; }
    else if (!strcmp(argv[i], "--local-evals")) { levals = cli_int("--local-evals", i + 1 < argc ? argv[i + 1] : NULL); i++; }
    else if (!strcmp(argv[i], "--worst-ice-angle")) worst = 1;
    else if (!strcmp(argv[i], "--eigensolver")) { method = cli_eigensolver(i + 1 < argc ? argv[i + 1] : NULL); i++; }
    else if (argv[i][0] == '-') { fprintf(stderr, "gallop onset: unknown option '%s'\n", argv[i]); return 2; }
    else if (!model_path) model_path = argv[i];
    else { fprintf(stderr, "gallop onset: unexpected argument '%s'\n", argv[i]); return 2; }
  }
  if (!model_path) {
    fprintf(stderr, "usage: gallop onset MODEL [--wind-range A:B] [--step S] [--out FILE] [--sweep-out FILE]\n"
                    "                         [--eigensolver auto|dense|arnoldi]\n"
                    "                         [--worst-ice-angle [--angle-range A:B] [--global-evals N] [--local-evals N]]\n");
    return 2;
  }
  if (!(o.step > 0) || o.A < 0 || !(o.tol > 0)) {
    fprintf(stderr, "gallop onset: need --step > 0, --tol > 0 and a wind range with A >= 0\n");
    return 2;
  }
  if (cont_grid_points(o.A, o.B, o.step) < 0) {
    fprintf(stderr, "gallop onset: --step %g gives more than %d points in %g:%g m/s\n", o.step, CONT_MAX_GRID, o.A,
            o.B);
    return 2;
  }
  char outbuf[1024];
  if (!out) { default_out(model_path, outbuf, sizeof outbuf); out = outbuf; }
  gallop_model *m = cli_read_model(model_path);
  if (!m) return 1;
  printf("model = %s\n", m->path);
  char err[1024];
  int status = 0;
  if (worst) {
    if (!m->has_aero) { fprintf(stderr, "gallop onset: --worst-ice-angle needs an aero block\n"); model_free(m); return 1; }
    worst_angle_result wr;
    if (onset_worst_ice_angle(m, &o, amin, amax, gevals, levals, &wr, err, sizeof err)) {
      fprintf(stderr, "gallop onset: %s\n", err);
      model_free(m);
      return 1;
    }
    printf("worst_ice_angle_search = NLopt GN_DIRECT_L (%d evaluations max, return code %d %s), then LN_BOBYQA (return code %d %s)\n",
           gevals, wr.rc_global, nlopt_result_to_string(wr.rc_global), wr.rc_local,
           wr.found ? nlopt_result_to_string(wr.rc_local) : "not run");
    printf("ice_angle_evaluations = %d\n", wr.evals);
    if (!wr.found) {
      printf("worst_ice_angle = none (no onset in %g:%g m/s at any angle tried in %g:%g deg)\n", o.A, o.B, amin, amax);
      model_free(m);
      return 0;
    }
    printf("worst_ice_angle = %.4f deg\n", wr.angle_deg);
    printf("worst_onset = %.4f m/s\n", wr.W);
    if (err[0]) fprintf(stderr, "gallop onset: warning: %s\n", err);
  }
  stability_ctx *c = stability_create_with(m, method, err, sizeof err);
  if (!c) { fprintf(stderr, "gallop onset: %s\n", err); model_free(m); return 1; }
  damping_print(stdout, &c->fit);
  printf("wind_range = %g:%g m/s (sweep step %g m/s, tolerance %g m/s)\n", o.A, o.B, o.step, o.tol);
  onset_result res;
  const int rc = onset_find(c, &o, &res);
  if (rc) {
    fprintf(stderr, "gallop onset: %s\n", c->err);
    status = 1;
  }
  FILE *f = cli_csv_open(out, "kind,wind_speed,mode,frequency_hz,growth_rate,bracket_lo,bracket_hi,nlopt_rc,evaluations",
                         argc, argv);
  if (!f) status = 1;
  for (int k = 0; k < res.ncross; k++) {
    const onset_crossing *cr = &res.cross[k];
    const char *kind = cr->onset ? "onset" : "restabilization";
    printf("%s = %.4f m/s (mode %s, %.6f Hz; sigma changes sign in [%.5f, %.5f]; NLopt LN_BOBYQA return code %d %s, %d evaluations, %d bisections)\n",
           kind, cr->W, cr->mode, cr->freq_hz, cr->lo, cr->hi, cr->nlopt_rc,
           nlopt_result_to_string(cr->nlopt_rc), cr->evals, cr->refined);
    if (cr->discontinuous)
      printf("%s_note = sigma jumps at %.4f m/s (from %.4g to %.4g 1/s across the bracket): the static branch "
             "or the least stable mode jumps here, not a smooth Hopf crossing\n", kind, cr->W, cr->sigma_lo, cr->sigma_hi);
    if (cr->nlopt_rc < 0)
      fprintf(stderr, "gallop onset: warning: NLopt returned %d (%s) in the bracket at W = %.4f m/s; "
              "bisection closed the bracket\n", cr->nlopt_rc, nlopt_result_to_string(cr->nlopt_rc), cr->W);
    if (f)
      fprintf(f, "%s,%.17g,%s,%.17g,%.17g,%.17g,%.17g,%d,%d\n", kind, cr->W, cr->mode, cr->freq_hz, cr->sigma,
              cr->lo, cr->hi, cr->nlopt_rc, cr->evals);
  }
  if (res.ncross == 0) printf("onset = none in %g:%g m/s\n", o.A, o.B);
  if (cli_close(f)) status = 1;
  if (sweep_out) {
    FILE *g = cli_csv_open(sweep_out, "wind_speed,max_growth_rate,frequency_hz,type", argc, argv);
    if (!g) status = 1;
    for (int k = 0; g && k < res.nsweep; k++)
      fprintf(g, "%.17g,%.17g,%.17g,%s\n", res.sweep[k].W, res.sweep[k].sigma, res.sweep[k].freq_hz, res.sweep[k].type);
    if (cli_close(g)) status = 1;
  }
  printf("crossings = %d\n", res.ncross);
  printf("static_solves = %ld\n", c->static_solves);
  if (c->jumps)
    printf("static_branch_jumps = %d (the last at W = %.4f m/s: the natural-parameter continuation passed a fold "
           "and continued on another branch)\n", c->jumps, c->jump_W);
  printf("eigen_solves = %ld\n", c->eigen_solves);
  onset_result_free(&res);
  stability_free(c);
  model_free(m);
  return status;
}
