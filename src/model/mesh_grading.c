/*
 * mesh_grading.c -- geometric grading of the cable's node spacing (see
 * mesh_grading.h).
 */
#include "model/mesh_grading.h"

#include <math.h>

/* Length of element k of n for end length h, ratio r and cap hmax:
 * h r^min(k, n-1-k), at most hmax. */
static double graded_length(int n, int k, double h, double r, double hmax)
{
  const int j = k < n - 1 - k ? k : n - 1 - k;
  return fmin(h * pow(r, j), hmax);
}

static double graded_sum(int n, double h, double r, double hmax)
{
  double sum = 0.0;
  for (int k = 0; k < n; k++) sum += graded_length(n, k, h, r, hmax);
  return sum;
}

int mesh_grading_x(double span, int nelem, double end_length, double growth, double *x,
                   double *ratio)
{
  double r = 1.0, h = span / nelem, hmax = INFINITY;
  if (end_length > 0.0 && end_length < h) {
    h = end_length;
    double lo, hi;
    if (growth > 0.0) {
      /* given ratio: bisect the cap of the interior lengths for the span */
      r = growth;
      lo = h;
      hi = span;
      if (graded_sum(nelem, h, r, hi) < span) return -1;
      for (int it = 0; it < 200 && hi - lo > 1e-13 * span; it++) {
        const double mid = 0.5 * (lo + hi);
        if (graded_sum(nelem, h, r, mid) < span) lo = mid; else hi = mid;
      }
      hmax = 0.5 * (lo + hi);
    } else {
      /* graded_sum grows monotonically with r: bisect for the span */
      lo = 1.0;
      hi = MESH_GRADING_MAX_RATIO;
      if (graded_sum(nelem, h, hi, hmax) < span) return -1;
      for (int it = 0; it < 200 && hi - lo > 1e-15; it++) {
        const double mid = 0.5 * (lo + hi);
        if (graded_sum(nelem, h, mid, hmax) < span) lo = mid; else hi = mid;
      }
      r = 0.5 * (lo + hi);
    }
  }
  x[0] = 0.0;
  for (int k = 0; k < nelem; k++) x[k + 1] = x[k] + graded_length(nelem, k, h, r, hmax);
  /* the bisection leaves a round-off gap: spread it so the last node is the support */
  const double scale = span / x[nelem];
  for (int k = 1; k < nelem; k++) x[k] *= scale;
  x[nelem] = span;
  *ratio = r;
  return 0;
}

static double node_distance(const gallop_model *m, int a, int b)
{
  double d2 = 0.0;
  for (int k = 0; k < 3; k++) {
    const double d = m->X[3 * b + k] - m->X[3 * a + k];
    d2 += d * d;
  }
  return sqrt(d2);
}

int mesh_aero_halves_check(const gallop_model *m)
{
  for (int e = 0; e < m->naero; e++) {
    const int *n = m->aero_elem + 3 * e;
    const double a = node_distance(m, n[0], n[1]), b = node_distance(m, n[1], n[2]);
    if (!(a < 3.0 * b) || !(b < 3.0 * a)) return e;
  }
  return -1;
}
