/*
 * cli_common.c -- helpers shared by the subcommands.
 */
#define _POSIX_C_SOURCE 200809L
#include "cli.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "analysis/continuation.h"

/* The --set overrides of this invocation (argv strings, in order). */
static const char **set_list;
static int set_count;

int cli_take_sets(int *argc, char **argv)
{
  int out = 0;
  set_list = malloc(sizeof *set_list * (size_t)(*argc > 0 ? *argc : 1));
  if (!set_list) { fprintf(stderr, "gallop: out of memory\n"); return 1; }
  set_count = 0;
  for (int i = 0; i < *argc; i++) {
    if (!strcmp(argv[i], "--set")) {
      if (i + 1 >= *argc) {
        fprintf(stderr, "gallop: option --set needs a value KEY=VALUE (e.g. --set ice.angle=30)\n");
        return 2;
      }
      set_list[set_count++] = argv[++i];
    } else if (!strncmp(argv[i], "--set=", 6)) {
      set_list[set_count++] = argv[i] + 6;
    } else {
      argv[out++] = argv[i];
    }
  }
  argv[out] = NULL;
  *argc = out;
  return 0;
}

int cli_has_sets(void)
{
  return set_count > 0;
}

gallop_model *cli_read_model(const char *path)
{
  char err[1024];
  gallop_model *m = model_read_set(path, set_list, set_count, err, sizeof err);
  if (!m) fprintf(stderr, "gallop: %s\n", err);
  return m;
}

/* The overrides line of a FILE.meta (cli_output.c), when there are any. */
void cli_write_overrides(FILE *g)
{
  if (!set_count) return;
  fprintf(g, "overrides =");
  for (int i = 0; i < set_count; i++) fprintf(g, " --set %s", set_list[i]);
  fprintf(g, "\n");
}

modes_method cli_eigensolver(const char *val)
{
  const int m = val ? modes_method_parse(val) : -1;
  if (m < 0) {
    fprintf(stderr, "gallop: option --eigensolver needs auto, dense or arnoldi%s%s%s\n", val ? " (got '" : "",
            val ? val : "", val ? "')" : "");
    exit(2);
  }
  return (modes_method)m;
}

/* strtod of the whole of val into a finite number: 0, or -1 (errno
 * ERANGE underflow is accepted: 1e-400 is a number, just 0). */
static int parse_finite(const char *val, double *out)
{
  char *end;
  errno = 0;
  const double v = strtod(val, &end);
  if (end == val || *end || (errno == ERANGE && fabs(v) > 1.0) || !isfinite(v)) return -1;
  *out = v;
  return 0;
}

double cli_double(const char *opt, const char *val)
{
  double v;
  if (!val) { fprintf(stderr, "gallop: option %s needs a value\n", opt); exit(2); }
  if (parse_finite(val, &v)) {
    fprintf(stderr, "gallop: option %s: '%s' is not a finite number\n", opt, val);
    exit(2);
  }
  return v;
}

double cli_double_in(const char *opt, const char *val, double lo, double hi, const char *unit)
{
  const double v = cli_double(opt, val);
  if (!(v >= lo && v <= hi)) {
    fprintf(stderr, "gallop: option %s must lie within [%g, %g]%s%s (got %s)\n", opt, lo, hi,
            unit && unit[0] ? " " : "", unit ? unit : "", val);
    exit(2);
  }
  return v;
}

double cli_positive(const char *opt, const char *val)
{
  const double v = cli_double(opt, val);
  if (!(v > 0.0)) {
    fprintf(stderr, "gallop: option %s must be > 0 (got %s)\n", opt, val);
    exit(2);
  }
  return v;
}

double cli_wind(const char *opt, const char *val)
{
  return cli_double_in(opt, val, 0.0, GALLOP_WIND_MAX, "m/s");
}

int cli_int(const char *opt, const char *val)
{
  char *end;
  if (!val) { fprintf(stderr, "gallop: option %s needs a value\n", opt); exit(2); }
  errno = 0;
  const long v = strtol(val, &end, 10);
  if (errno || end == val || *end || v < -1000000000L || v > 1000000000L) {
    fprintf(stderr, "gallop: option %s: '%s' is not an integer\n", opt, val);
    exit(2);
  }
  return (int)v;
}

int cli_int_in(const char *opt, const char *val, int lo, int hi)
{
  const int v = cli_int(opt, val);
  if (v < lo || v > hi) {
    fprintf(stderr, "gallop: option %s must lie within [%d, %d] (got %s)\n", opt, lo, hi, val);
    exit(2);
  }
  return v;
}

int cli_wind_grid(const char *cmd, const char *opt, const char *val, int with_step, double *A, double *B,
                  double *S)
{
  char buf[256];
  double x[3] = { 0.0, 0.0, 0.0 };
  int k = 0;
  if (!val || strlen(val) >= sizeof buf) goto bad;
  snprintf(buf, sizeof buf, "%s", val);
  for (char *p = buf;; p++) {       /* fields split at ':' */
    char *colon = strchr(p, ':');
    if (colon) *colon = '\0';
    if (k == 3 || parse_finite(p, &x[k++])) goto bad;
    if (!colon) break;
    p = colon;
  }
  if (k != (with_step ? 3 : 2)) goto bad;
  *A = x[0];
  *B = x[1];
  if (S) *S = with_step ? x[2] : 0.0;
  if (!(x[0] >= 0.0 && x[0] <= GALLOP_WIND_MAX && x[1] >= 0.0 && x[1] <= GALLOP_WIND_MAX)) {
    fprintf(stderr, "gallop %s: %s: wind speeds must lie within [0, %g] m/s (got '%s')\n", cmd, opt,
            GALLOP_WIND_MAX, val);
    return 2;
  }
  if (with_step && cont_grid_points(fmin(x[0], x[1]), fmax(x[0], x[1]), x[2]) < 0) {
    fprintf(stderr, "gallop %s: %s: STEP must be > 0 and give at most %d points (got '%s')\n", cmd, opt,
            CONT_MAX_GRID, val);
    return 2;
  }
  return 0;
bad:
  fprintf(stderr, "gallop %s: %s wants %s of finite numbers (got '%s')\n", cmd, opt,
          with_step ? "A:B:STEP" : "A:B", val ? val : "nothing");
  return 2;
}

int cli_mode_amplitude(const char *cmd, const char *arg, char *name, size_t len, double *amp)
{
  const char *colon = strrchr(arg, ':');
  if (!colon || colon == arg || (size_t)(colon - arg) >= len) {
    fprintf(stderr, "gallop %s: --perturb wants MODE:AMPLITUDE (e.g. out-of-plane-1:0.01)\n", cmd);
    return 2;
  }
  memcpy(name, arg, (size_t)(colon - arg));
  name[colon - arg] = '\0';
  *amp = cli_double("--perturb", colon + 1);
  return 0;
}

int cli_progress_enabled(void)
{
  return isatty(STDERR_FILENO);
}

int cli_start_run(const char *cmd, gallop_model *m, double W, char *mode_name, size_t len, double amp,
                  cli_start *st)
{
  char err[1024];
  memset(st, 0, sizeof *st);
  st->c = stability_create(m, err, sizeof err);
  if (!st->c) { fprintf(stderr, "gallop %s: %s\n", cmd, err); return 1; }
  stability_ctx *c = st->c;
  if (stability_move_to(c, W)) {
    fprintf(stderr, "gallop %s: static equilibrium at W = %g m/s: %s\n", cmd, W, c->err);
    return 1;
  }
  st->dq = calloc((size_t)c->s->nq, sizeof *st->dq);
  st->qd = calloc((size_t)c->s->nq, sizeof *st->qd);
  if (!st->dq || !st->qd) { fprintf(stderr, "gallop %s: out of memory\n", cmd); return 1; }
  if (amp == 0.0) return 0;
  const int rc = modes_start_motion(c->d, c->q, W, mode_name, amp, st->dq, st->qd, &st->md, err, sizeof err);
  if (rc) {
    fprintf(stderr, "gallop %s: %s%s\n", cmd, err, rc == 2 ? " (gallop modes lists the modes)" : "");
    return rc;
  }
  snprintf(mode_name, len, "%s", st->md.name);
  return 0;
}

void cli_start_free(cli_start *st)
{
  free(st->dq);
  free(st->qd);
  stability_free(st->c);
  memset(st, 0, sizeof *st);
}
