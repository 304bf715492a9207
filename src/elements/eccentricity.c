/*
 * eccentricity.c -- torque of the eccentric ice weight (see eccentricity.h).
 *
 * The weight per unit length m g acts at the offset ecc * a from the
 * conductor axis, a = R A0 the current ice axis.  Lumped at the node:
 *   M = len m ecc (a x g).
 * With delta R = [dw]x R, delta a = dw x a = -[a]x dw, hence
 *   delta M = len m ecc (delta a x g) = -len m ecc [g]x delta a
 *           = len m ecc [g]x [a]x dw,
 * the (non-symmetric) follower-load tangent K = dM/dw.
 */
#include "eccentricity.h"

#include <stddef.h>

#include "core/so3.h"

void eccentricity_torque(double len, double mass, double ecc, const double g[3],
                         const double R[9], const double A0[3],
                         double M[3], double K[9])
{
  const double c = len * mass * ecc;
  double a[3], axg[3];
  mat3_vec(R, A0, a);
  vec3_cross(a, g, axg);
  for (int i = 0; i < 3; i++) M[i] = c * axg[i];
  if (K != NULL) {
    double G[9], A[9];
    so3_skew(g, G);
    so3_skew(a, A);
    mat3_mul(G, A, K);
    for (int i = 0; i < 9; i++) K[i] *= c;
  }
}
