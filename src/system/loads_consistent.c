/*
 * loads_consistent.c -- consistent end moments of the self-weight and the
 * reference arcs that balance them (see loads_consistent.h).
 */
#include "loads_consistent.h"

#include <math.h>

#include "core/so3.h"

int loads_consistent_arc(const gallop_model *m, int e, double t1[3], double t2[3])
{
  const double *X1 = m->X + 3 * m->elem[2 * e], *X2 = m->X + 3 * m->elem[2 * e + 1];
  double r[3], p[3], pp[3];
  for (int i = 0; i < 3; i++) r[i] = X2[i] - X1[i];
  const double h = vec3_norm(r);
  for (int i = 0; i < 3; i++) {
    r[i] /= h;
    p[i] = m->mass * m->gravity[i];
  }
  const double pr = vec3_dot(p, r);
  for (int i = 0; i < 3; i++) pp[i] = p[i] - pr * r[i];
  const double np = vec3_norm(pp), L0 = m->L0[e], N = m->EA * (h - L0) / L0;
  for (int i = 0; i < 3; i++) t1[i] = t2[i] = r[i];
  if (!(N > 0.0) || !(np > 1e-14 * vec3_norm(p))) return 1;
  /* end moments N L0 beta/6 of the symmetric arc = (h/12) |d0 x p| */
  const double beta = h * h * np / (2.0 * N * L0), cb = cos(beta), sb = sin(beta);
  for (int i = 0; i < 3; i++) {
    t1[i] = cb * r[i] + sb * pp[i] / np;
    t2[i] = cb * r[i] - sb * pp[i] / np;
  }
  return 0;
}

void loads_consistent_gravity(const gallop_system *s, const int *eq, double lambda, double *r)
{
  const gallop_model *m = s->model;
  if (m->mass == 0.0) return;
  const double p[3] = { m->mass * m->gravity[0], m->mass * m->gravity[1], m->mass * m->gravity[2] };
  for (int e = 0; e < m->nelem; e++) {
    const int *nd = m->elem + 2 * e;
    const double *X1 = m->X + 3 * nd[0], *X2 = m->X + 3 * nd[1];
    double d0[3], M[3];
    for (int i = 0; i < 3; i++) d0[i] = X2[i] - X1[i];
    const double c = lambda * vec3_norm(d0) / 12.0;
    vec3_cross(d0, p, M);
    for (int a = 0; a < 2; a++) {
      const double sg = a == 0 ? 1.0 : -1.0;   /* M_2 = -M_1 */
      for (int k = 0; k < 3; k++) {
        const int row = eq[6 * nd[a] + 3 + k];
        if (row >= 0) r[row] -= sg * c * M[k];
      }
    }
  }
}
