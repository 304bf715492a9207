/*
 * eccentricity.h -- the torque of the ice weight acting off the conductor
 * axis: weight per unit length m g applied at offset e along the ice axis
 * a = R A0, which turns with the section (a follower load).  Lumped at the
 * node with the same tributary length as the mass:
 *   M = len * m * e * (a x g)
 * and its spin tangent dM/dw = len * m * e * [g]x [a]x (not symmetric).
 */
#ifndef GALLOP_ECCENTRICITY_H
#define GALLOP_ECCENTRICITY_H

/* M (3) applied moment; K (9, may be NULL) = dM/dw.
 *   len  tributary length (m); mass kg/m; ecc offset (m); g gravity (3)
 *   R    nodal rotation (9);   A0 reference unit ice axis (3) */
void eccentricity_torque(double len, double mass, double ecc, const double g[3],
                         const double R[9], const double A0[3],
                         double M[3], double K[9]);

#endif
