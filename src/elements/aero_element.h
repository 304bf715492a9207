/*
 * aero_element.h -- the three-node isoparametric quasi-steady aerodynamic
 * element, superimposed on two beam elements (nodes a, m, b).
 *
 * At each Gauss point the position, velocity and ice axis are interpolated
 * with the quadratic shape functions N_a, N_m, N_b of the reference coordinate
 * s in [-1, 1] (nodes at s = -1, 0, 1).  With the deformed unit tangent t:
 *   U    = W e - v                       relative wind (e: unit wind direction)
 *   U_n  = U - (U.t) t                   its part normal to the cable
 *   a    = ice axis, interpolated from the nodal axes R_i A0_i, made normal to t
 *   alpha = angle from a to U_n, positive about +t
 *   drag  0.5 rho D |U_n|^2 C_D(alpha) along U_n / |U_n|
 *   lift  0.5 rho D |U_n|^2 C_L(alpha) along t x U_n / |U_n|
 *   moment 0.5 rho D^2 |U_n|^2 C_M(alpha) about t            (if with_moment)
 * per unit reference length.  Generalized nodal forces and moments follow by
 * virtual work with the same shape functions.
 *
 * Outputs are applied (external) loads in global axes, 18 entries:
 *   [F_a (3), M_a (3), F_m, M_m, F_b, M_b]
 * Tangents are in spin form (see beam_corot.h): Kq = d f / d[dx_a dw_a dx_m dw_m dx_b dw_b]
 * (18x18 row-major), Kv = d f / d[v_a v_m v_b] (18x9 row-major),
 * fW = d f / dW (18).
 */
#ifndef GALLOP_AERO_ELEMENT_H
#define GALLOP_AERO_ELEMENT_H

#include "aero_table.h"

typedef struct {
  double rho;             /* air density, kg/m^3                     */
  double D;               /* reference diameter, m                   */
  int with_moment;        /* 0: C_M ignored                          */
  const aero_table *table;
} aero_params;

/*
 *   X0  reference positions of a, m, b (9)
 *   A0  reference unit ice axes at a, m, b (9), normal to the reference tangent
 *   x   current positions (9);   v current velocities (9)
 *   R   current nodal rotations (27: three 3x3 row-major)
 *   W   wind speed (m/s);  e unit wind direction (3)
 *   f   applied loads (18); Kq, Kv, fW may each be NULL
 * Returns 0, or 1 on degenerate geometry at a Gauss point (zero tangent, or
 * an ice axis along the tangent): f and the tangents are then zero.  A Gauss
 * point with |U_n| below AERO_UN_MIN (1e-10 m/s, aero_element.c: no relative wind) contributes nothing
 * and is not an error.
 */
int aero_element_eval(const aero_params *p, const double X0[9], const double A0[9],
                      const double x[9], const double v[9], const double R[27],
                      double W, const double e[3],
                      double f[18], double *Kq, double *Kv, double *fW);

/* The angle of attack (radians) and |U_n| at element node NODE (0, 1, 2 for
 * a, m, b), for output and tests; both NaN for any other NODE. */
void aero_element_state_at_node(const double x[9], const double v[9], const double R[27],
                                const double A0[9], int node, double W, const double e[3],
                                double *alpha, double *Un);

#endif
