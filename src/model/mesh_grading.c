/*
 * mesh_grading.c -- geometric grading of the cable's node spacing (see
 * mesh_grading.h).
 */
#include "model/mesh_grading.h"

#include <math.h>

/* Sum of the element lengths for end length h and ratio r: element k has
 * length h r^min(k, n-1-k). */
static double graded_sum(int n, double h, double r)
{
  double sum = 0.0;
  for (int k = 0; k < n; k++) {
    const int j = k < n - 1 - k ? k : n - 1 - k;
    sum += h * pow(r, j);
  }
  return sum;
}

int mesh_grading_x(double span, int nelem, double end_length, double *x, double *ratio)
{
  double r = 1.0, h = span / nelem;
  if (end_length > 0.0 && end_length < h) {
    h = end_length;
    /* graded_sum grows monotonically with r: bisect for the span */
    double lo = 1.0, hi = MESH_GRADING_MAX_RATIO;
    if (graded_sum(nelem, h, hi) < span) return -1;
    for (int it = 0; it < 200 && hi - lo > 1e-15; it++) {
      const double mid = 0.5 * (lo + hi);
      if (graded_sum(nelem, h, mid) < span) lo = mid; else hi = mid;
    }
    r = 0.5 * (lo + hi);
  }
  x[0] = 0.0;
  for (int k = 0; k < nelem; k++) {
    const int j = k < nelem - 1 - k ? k : nelem - 1 - k;
    x[k + 1] = x[k] + h * pow(r, j);
  }
  /* the bisection leaves a round-off gap: spread it so the last node is the support */
  const double scale = span / x[nelem];
  for (int k = 1; k < nelem; k++) x[k] *= scale;
  x[nelem] = span;
  *ratio = r;
  return 0;
}
