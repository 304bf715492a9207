/*
 * cmd_stability.c -- `gallop stability MODEL --wind-range A:B:STEP --out FILE`:
 * the largest growth rate along the static continuation in W.
 *   CSV: wind_speed,max_growth_rate,frequency_hz,type  (the least stable mode)
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/continuation.h"
#include "analysis/stability.h"
#include "cli.h"

int cmd_stability(int argc, char **argv)
{
  const char *model_path = NULL, *out = NULL, *range = NULL;
  modes_method method = MODES_AUTO;
  for (int i = 2; i < argc; i++) {
    if (!strcmp(argv[i], "--out") && i + 1 < argc) out = argv[++i];
    else if (!strcmp(argv[i], "--eigensolver")) { method = cli_eigensolver(i + 1 < argc ? argv[i + 1] : NULL); i++; }
    else if (!strcmp(argv[i], "--wind-range") && i + 1 < argc) range = argv[++i];
    else if (argv[i][0] == '-') { fprintf(stderr, "gallop stability: unknown option '%s'\n", argv[i]); return 2; }
    else if (!model_path) model_path = argv[i];
    else { fprintf(stderr, "gallop stability: unexpected argument '%s'\n", argv[i]); return 2; }
  }
  double A, B, S;
  if (!model_path || !out || !range) {
    fprintf(stderr, "usage: gallop stability MODEL --wind-range A:B:STEP [--eigensolver auto|dense|arnoldi] --out FILE\n");
    return 2;
  }
  if (cli_wind_grid("stability", "--wind-range", range, 1, &A, &B, &S)) return 2;
  if (B < A) {
    fprintf(stderr, "gallop stability: --wind-range '%s' must be A:B:STEP with 0 <= A <= B, STEP > 0\n", range);
    return 2;
  }
  gallop_model *m = cli_read_model(model_path);
  if (!m) return 1;
  char err[1024];
  stability_ctx *c = stability_create_with(m, method, err, sizeof err);
  if (!c) { fprintf(stderr, "gallop stability: %s\n", err); model_free(m); return 1; }
  printf("model = %s\n", m->path);
  damping_print(stdout, &c->fit);
  FILE *f = cli_csv_open(out, "wind_speed,max_growth_rate,frequency_hz,type", argc, argv);
  if (!f) { stability_free(c); model_free(m); return 1; }
  int status = 0;
  const int n = cont_grid_points(A, B, S);
  double smax = -INFINITY, Wmax = A;
  int unstable = 0, warned = 0, done = 0;
  cli_signals_install();
  for (int k = 0; k < n && !cli_interrupted(); k++) {
    stability_point pt;
    const double W = A + k * S;
    if (stability_at(c, W, &pt, NULL)) {
      fprintf(stderr, "gallop stability: %s\n", c->err);
      status = 1;
      break;
    }
    fprintf(f, "%.17g,%.17g,%.17g,%s\n", pt.W, pt.sigma, pt.freq_hz, pt.type);
    if (cli_flush(f)) { status = 1; break; }
    done = k + 1;
    if (pt.sigma > smax) { smax = pt.sigma; Wmax = W; }
    unstable += pt.sigma > 0;
    if (pt.sigma_real > 0 && !warned++)
      fprintf(stderr, "gallop stability: warning: a real eigenvalue or massless-rotation mode has growth rate "
              "%.4g 1/s > 0 at W = %g m/s (static divergence, or Rayleigh damping b K0 on massless rotations "
              "away from the still-air state); it is not in max_growth_rate\n", pt.sigma_real, W);
  }
  if (cli_close(f)) status = 1;
  if (status) printf("completed = no (%d of %d wind speeds written)\n", done, n);
  else if (done < n) {
    printf("completed = no (interrupted at W = %.6g m/s by %s)\n", A + (done - 1) * S, cli_signal_name());
    status = cli_interrupt_status();
  } else printf("completed = yes\n");
  printf("wind_points = %d\n", n);
  printf("unstable_points = %d\n", unstable);
  printf("max_growth_rate = %.9g 1/s\n", smax);
  printf("max_growth_rate_wind_speed = %.6g m/s\n", Wmax);
  printf("static_solves = %ld\n", c->static_solves);
  if (c->jumps)
    printf("static_branch_jumps = %d (the last at W = %.4f m/s: the natural-parameter continuation passed a fold "
           "and continued on another branch)\n", c->jumps, c->jump_W);
  printf("eigen_solves = %ld\n", c->eigen_solves);
  stability_free(c);
  model_free(m);
  return status;
}
