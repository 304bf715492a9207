/*
 * mesh_cable.c -- the catenary span generator (see mesh_cable.h).
 */
#include "model/mesh_cable.h"

#include <math.h>
#include <stdlib.h>

#include "model/cable_theory.h"
#include "model/mesh_grading.h"

int mesh_cable_generate(gallop_model *m, int nelem, double w)
{
  int nn = nelem + 1;
  m->nnodes = nn;
  m->nelem = nelem;
  m->X = calloc(3 * (size_t)nn, sizeof *m->X);
  m->elem = calloc(2 * (size_t)nelem, sizeof *m->elem);
  m->L0 = calloc((size_t)nelem, sizeof *m->L0);
  m->fixed = calloc(GALLOP_DOF_PER_NODE * (size_t)nn, sizeof *m->fixed);
  if (!m->X || !m->elem || !m->L0 || !m->fixed) return -1;

  double *xs = malloc((size_t)nn * sizeof *xs);
  if (!xs) return -1;
  if (mesh_grading_x(m->span, nelem, m->grading_end, m->grading_growth, xs, &m->grading_ratio) < 0) {
    free(xs);
    return -2;
  }
  for (int i = 0; i < nn; i++) {
    double x = xs[i];
    m->X[3 * i + 0] = x;
    m->X[3 * i + 1] = 0.0;
    m->X[3 * i + 2] = (i == 0 || i == nelem) ? 0.0 : catenary_z(x, m->span, w, m->H);
  }
  free(xs);
  for (int e = 0; e < nelem; e++) {
    m->elem[2 * e] = e;
    m->elem[2 * e + 1] = e + 1;
    const double *a = m->X + 3 * e, *b = m->X + 3 * (e + 1);
    double dx = b[0] - a[0], dz = b[2] - a[2];
    double L = sqrt(dx * dx + dz * dz);
    if (m->prestressed) {
      double N = m->H * L / dx;
      m->L0[e] = L / (1.0 + N / m->EA);
    } else {
      m->L0[e] = L;
    }
  }
  int nfix = m->clamped ? 6 : 3;
  for (int k = 0; k < nfix; k++) {
    m->fixed[k] = 1;
    m->fixed[GALLOP_DOF_PER_NODE * (nn - 1) + k] = 1;
  }
  return 0;
}

void mesh_cable_tangents(const gallop_model *m, double w, double *t)
{
  for (int i = 0; i < m->nnodes; i++) {
    double s = catenary_slope(m->X[3 * i], m->span, w, m->H);
    double n = sqrt(1.0 + s * s);
    t[3 * i + 0] = 1.0 / n;
    t[3 * i + 1] = 0.0;
    t[3 * i + 2] = s / n;
  }
}
