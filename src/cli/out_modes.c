/*
 * out_modes.c -- mode shapes to CSV and to ParaView (out_modes.h).
 */
#include "out_modes.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/mode_shapes.h"
#include "io/vtk_write.h"
#include "cli.h"

int out_modes_select(const modes_result *r, const char *names, int count, int *which)
{
  int n = 0;
  if (!names) {
    for (int j = 0; j < r->noscillatory && j < count; j++) which[n++] = j;
    return n;
  }
  const char *p = names;
  while (*p && n < r->nmodes) {
    const char *e = strchr(p, ',');
    const size_t len = e ? (size_t)(e - p) : strlen(p);
    char name[64];
    snprintf(name, sizeof name, "%.*s", (int)(len < sizeof name ? len : sizeof name - 1), p);
    char err[512];
    const gallop_mode *md = modes_find_named(r, name, err, sizeof err);
    if (!md) { fprintf(stderr, "gallop modes: --modes: %s\n", err); return -1; }
    which[n++] = (int)(md - r->modes);
    p = e ? e + 1 : p + len;
  }
  return n;
}

int out_modes_shapes(const char *path, const gallop_system *s, const modes_result *r, const int *which,
                     int n, int argc, char **argv)
{
  FILE *f = cli_csv_open(path, MODE_SHAPES_HEADER, argc, argv);
  if (!f) return 1;
  for (int j = 0; j < n; j++) mode_shapes_write(f, s, r, which[j]);
  return cli_close(f) != 0;
}

int out_modes_vtk(const char *dir, const gallop_system *s, const double *q0, const modes_result *r,
                  const int *which, int n, double amp)
{
  const int nq = s->nq;
  double *q = malloc((size_t)nq * sizeof *q);
  if (!q) return 1;
  int rc = 0;
  for (int j = 0; j < n && !rc; j++) {
    const int k = which[j];
    const double *re = r->shape_re + (size_t)k * nq, *im = r->shape_im + (size_t)k * nq;
    char base[96], err[512];
    snprintf(base, sizeof base, "mode_%s", r->modes[k].name);
    vtk_series w;
    if (vtk_series_open(&w, dir, base, s, err, sizeof err)) {
      fprintf(stderr, "gallop modes: %s\n", err);
      rc = 1;
      break;
    }
    for (int p = 0; p < MODES_VTK_PHASES && !rc; p++) {
      const double ph = 2.0 * M_PI * p / MODES_VTK_PHASES;
      for (int i = 0; i < nq; i++) q[i] = q0[i] + amp * (re[i] * cos(ph) - im[i] * sin(ph));
      if (vtk_series_frame(&w, (double)p / MODES_VTK_PHASES, q, NULL, err, sizeof err)) {
        fprintf(stderr, "gallop modes: %s\n", err);
        rc = 1;
      }
    }
    if (vtk_series_close(&w)) rc = 1;
  }
  free(q);
  return rc;
}
