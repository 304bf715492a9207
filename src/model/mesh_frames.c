/*
 * mesh_frames.c -- element triads, nodal tangents and ice axes (see
 * mesh_frames.h).
 */
#include "model/mesh_frames.h"

#include <math.h>
#include <stdlib.h>

#include "core/so3.h"

/* Relative size below which two directions count as parallel. */
static const double PARALLEL_TOL = 1e-8;

int mesh_element_frame(const double Xi[3], const double Xj[3],
                       const double axis[3], double E0[9])
{
  double e1[3] = { Xj[0] - Xi[0], Xj[1] - Xi[1], Xj[2] - Xi[2] }, e2[3], e3[3];
  double L = vec3_norm(e1), na = vec3_norm(axis);
  if (!(L > 0.0) || !(na > 0.0)) return 1;
  for (int k = 0; k < 3; k++) e1[k] /= L;
  vec3_cross(e1, axis, e3);
  double n3 = vec3_norm(e3);
  if (!(n3 > PARALLEL_TOL * na)) return 1;
  for (int k = 0; k < 3; k++) e3[k] /= n3;
  vec3_cross(e3, e1, e2);
  for (int r = 0; r < 3; r++) {
    E0[3 * r + 0] = e1[r];
    E0[3 * r + 1] = e2[r];
    E0[3 * r + 2] = e3[r];
  }
  return 0;
}

int mesh_chord_tangents(int nnodes, int nelem, const double *X, const int *elem,
                        double *t)
{
  int *first = malloc((size_t)nnodes * sizeof *first);
  if (!first) return -1;
  for (int i = 0; i < nnodes; i++) first[i] = -1;
  for (int k = 0; k < 3 * nnodes; k++) t[k] = 0.0;
  for (int e = 0; e < nelem; e++) {
    int a = elem[2 * e], b = elem[2 * e + 1];
    double c[3] = { X[3 * b] - X[3 * a], X[3 * b + 1] - X[3 * a + 1],
                    X[3 * b + 2] - X[3 * a + 2] };
    double L = vec3_norm(c);
    for (int k = 0; k < 3; k++) {
      t[3 * a + k] += c[k] / L;
      t[3 * b + k] += c[k] / L;
    }
    if (first[a] < 0) first[a] = e;
    if (first[b] < 0) first[b] = e;
  }
  for (int i = 0; i < nnodes; i++) {
    if (first[i] < 0) { free(first); return -1; }
    double n = vec3_norm(t + 3 * i);
    if (!(n > 1e-6)) { /* opposite chords cancel: fall back to one chord */
      int e = first[i], a = elem[2 * e], b = elem[2 * e + 1];
      for (int k = 0; k < 3; k++) t[3 * i + k] = X[3 * b + k] - X[3 * a + k];
      n = vec3_norm(t + 3 * i);
    }
    for (int k = 0; k < 3; k++) t[3 * i + k] /= n;
  }
  free(first);
  return 0;
}

int mesh_ice_axis(const double t[3], const double d[3], double angle_deg,
                  double A0[3])
{
  double nd = vec3_norm(d), td = vec3_dot(t, d), p[3], q[3];
  for (int k = 0; k < 3; k++) p[k] = d[k] - td * t[k];
  double np = vec3_norm(p);
  if (!(np > PARALLEL_TOL * nd)) return 1;
  for (int k = 0; k < 3; k++) p[k] /= np;
  /* Rodrigues with p normal to t: R p = cos(a) p + sin(a) t x p. */
  double a = angle_deg * M_PI / 180.0, ca = cos(a), sa = sin(a);
  vec3_cross(t, p, q);
  for (int k = 0; k < 3; k++) A0[k] = ca * p[k] + sa * q[k];
  double n = vec3_norm(A0);
  for (int k = 0; k < 3; k++) A0[k] /= n;
  return 0;
}
