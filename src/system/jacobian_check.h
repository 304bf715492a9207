/*
 * jacobian_check.h -- the assembled analytic Jacobians against central
 * finite differences of the same assembly.  Used by the tests and by
 * `gallop ... --check-jacobian` on a user's own model.
 */
#ifndef GALLOP_JACOBIAN_CHECK_H
#define GALLOP_JACOBIAN_CHECK_H

#include "system.h"

typedef struct {
  double err_K;     /* max over columns of |K_an - K_fd|_inf / |K_an|_inf (column) */
  double err_C;     /* the same for dF/dqd                                        */
  double err_W;     /* |F_W,an - F_W,fd|_inf / |F_W,an|_inf                       */
  int worst_K_col, worst_K_row;
  int worst_C_col, worst_C_row;
} jacobian_check_result;

/* Central differences with step h times the DOF's scale (the mean element
 * length for translations, 1 for rotations, 1000 U for rates, with a
 * fourth-order stencil there, and U for the wind speed, where
 * U = max(1, |W| + max |qd|) m/s bounds the relative wind).
 * Returns 0, or the assembly's error code. */
int system_check_jacobian(gallop_system *s, const double *q, const double *qd,
                          gallop_params p, double h, jacobian_check_result *res);

/* Name of DOF i of q, e.g. "node 8 uy", into buf. */
void system_dof_name(const gallop_system *s, int i, char *buf, size_t len);

/* Mean reference element length, the length scale of the model. */
double system_length_scale(const gallop_system *s);

#endif
