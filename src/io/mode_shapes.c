/*
 * mode_shapes.c -- mode shapes node by node (mode_shapes.h).
 */
#include "mode_shapes.h"

void mode_shapes_node(const gallop_system *s, const modes_result *r, int k, int node, double c[12])
{
  const double *re = r->shape_re + (size_t)k * r->nq, *im = r->shape_im + (size_t)k * r->nq;
  for (int d = 0; d < 6; d++) {
    const int i = s->eq[6 * node + d];
    c[2 * d] = i >= 0 ? re[i] : 0.0;
    c[2 * d + 1] = i >= 0 ? im[i] : 0.0;
  }
}

void mode_shapes_write(FILE *f, const gallop_system *s, const modes_result *r, int k)
{
  const gallop_mode *md = &r->modes[k];
  for (int n = 0; n < s->nnodes; n++) {
    double c[12];
    mode_shapes_node(s, r, k, n, c);
    fprintf(f, "%d,%s,%.17g,%d,%.17g", k + 1, md->name, md->freq_hz, n, s->model->X[3 * n]);
    for (int j = 0; j < 12; j++) fprintf(f, ",%.17g", c[j]);
    fputc('\n', f);
  }
}
