/*
 * system_damping.c -- installing the Rayleigh damping C = a M + b K0 of
 * system.h.
 *
 * K0 is kept in the CSC pattern for the Jacobian (C += a M + b K0), and C
 * is also stored by rows for the residual: r += C qd as one dot product per
 * row, instead of a scatter of every entry into r.  The scatter was most
 * of system_forces' own time in a residual-only call (perf on the S1
 * benchmark, docs/performance.md): its stores into r depend on each other.
 */
#include "system.h"

#include <stdlib.h>

static void clear(gallop_system *s)
{
  free(s->K0);
  free(s->ray_rowptr);
  free(s->ray_colind);
  free(s->ray_val);
  s->K0 = NULL;
  s->ray_rowptr = s->ray_colind = NULL;
  s->ray_val = NULL;
  s->ray_a = s->ray_b = 0.0;
}

/* C = b K0 + a M by rows (CSR), from the CSC pattern; zero entries dropped. */
static int build_rows(gallop_system *s)
{
  const int n = s->nq;
  s->ray_rowptr = calloc((size_t)n + 1, sizeof *s->ray_rowptr);
  s->ray_colind = malloc((size_t)s->nnz * sizeof *s->ray_colind);
  s->ray_val = malloc((size_t)s->nnz * sizeof *s->ray_val);
  double *c = malloc((size_t)s->nnz * sizeof *c);
  if (!s->ray_rowptr || !s->ray_colind || !s->ray_val || !c) { free(c); return -1; }
  for (sunindextype p = 0; p < s->nnz; p++) c[p] = s->K0 ? s->ray_b * s->K0[p] : 0.0;
  for (int i = 0; i < s->nnodes; i++)
    for (int k = 0; k < 3; k++) {
      const int d = s->eq[6 * i + k];
      if (d >= 0) c[s->diag[d]] += s->ray_a * s->node_mass[i];
    }
  for (sunindextype p = 0; p < s->nnz; p++)
    if (c[p] != 0.0) s->ray_rowptr[s->rowind[p] + 1]++;
  for (int i = 0; i < n; i++) s->ray_rowptr[i + 1] += s->ray_rowptr[i];
  sunindextype *next = malloc((size_t)n * sizeof *next);
  if (!next) { free(c); return -1; }
  for (int i = 0; i < n; i++) next[i] = s->ray_rowptr[i];
  for (int j = 0; j < n; j++)
    for (sunindextype p = s->colptr[j]; p < s->colptr[j + 1]; p++)
      if (c[p] != 0.0) {
        const sunindextype k = next[s->rowind[p]]++;
        s->ray_colind[k] = j;
        s->ray_val[k] = c[p];
      }
  free(next);
  free(c);
  return 0;
}

int system_set_rayleigh(gallop_system *s, const double *q0, double a, double b)
{
  clear(s);
  if (a == 0.0 && b == 0.0) return 0;
  if (b != 0.0) {
    double *r = malloc((size_t)s->nq * sizeof *r);
    double *K0 = malloc((size_t)s->nnz * sizeof *K0);
    if (!r || !K0) { free(r); free(K0); return -1; }
    const gallop_params p = { 0.0, 1.0 };
    const int rc = system_forces(s, q0, NULL, p, r, K0, NULL, NULL);
    free(r);
    if (rc) { free(K0); return rc; }
    s->K0 = K0;
  }
  s->ray_a = a;
  s->ray_b = b;
  if (build_rows(s)) { clear(s); return -1; }
  return 0;
}
