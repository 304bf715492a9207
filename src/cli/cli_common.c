/*
 * cli_common.c -- helpers shared by the subcommands.
 */
#define _POSIX_C_SOURCE 200809L
#include "cli.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <sundials/sundials_version.h>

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

gallop_model *cli_read_model(const char *path)
{
  char err[1024];
  gallop_model *m = model_read_set(path, set_list, set_count, err, sizeof err);
  if (!m) fprintf(stderr, "gallop: %s\n", err);
  return m;
}

FILE *cli_csv_open(const char *path, const char *header, int argc, char **argv)
{
  FILE *f = fopen(path, "w");
  if (!f) {
    fprintf(stderr, "gallop: cannot write %s: %s\n", path, strerror(errno));
    return NULL;
  }
  fprintf(f, "%s\n", header);
  char meta[4096];
  snprintf(meta, sizeof meta, "%s.meta", path);
  FILE *g = fopen(meta, "w");
  if (g) {
    char ver[64] = "?";
    SUNDIALSGetVersion(ver, sizeof ver);
    time_t now = time(NULL);
    char when[64];
    strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", gmtime(&now));
    fprintf(g, "file = %s\ncommand =", path);
    for (int i = 0; i < argc; i++) fprintf(g, " %s", argv[i]);
    fprintf(g, "\n");
    if (set_count) {
      fprintf(g, "overrides =");
      for (int i = 0; i < set_count; i++) fprintf(g, " --set %s", set_list[i]);
      fprintf(g, "\n");
    }
    fprintf(g, "written = %s\nsundials = %s\n", when, ver);
    fclose(g);
  }
  return f;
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

double cli_double(const char *opt, const char *val)
{
  char *end;
  if (!val) { fprintf(stderr, "gallop: option %s needs a value\n", opt); exit(2); }
  errno = 0;
  const double v = strtod(val, &end);
  if (errno || end == val || *end) {
    fprintf(stderr, "gallop: option %s: '%s' is not a number\n", opt, val);
    exit(2);
  }
  return v;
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
