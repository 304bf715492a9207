/*
 * ode_rotary.h -- the equations of motion with rotary inertia as an explicit
 * first-order ODE z' = f(z), built on the one assembly of system.h, for
 * CVODE, ARKODE and (in implicit form z' - f(z) = 0) IDA.
 *
 * State z = [q (nq); v (nt); omega (nr)], nr = nq - nt: q the free DOFs of
 * system.h, v the translational velocities, omega the spatial angular
 * velocities of the nodes with free rotations (omega = T(theta) theta', so
 * that R' R^T = [omega]x for R = exp([theta]x) Rb).  With
 * qd = [v on translations, theta' on rotations] and F = F(q, qd; W, 1):
 *
 *   rows of q_t      q_t'   = v
 *   rows of theta    theta' = T(theta)^-1 omega          (per node)
 *   rows of v        v'     = -F_t / m                   (m: lumped nodal mass)
 *   rows of omega    omega' = -F_r / J                   (J: lumped nodal inertia)
 *
 * The rotational rows of F are moments conjugate to the spin, so J omega' =
 * m_ext - f_int,rot is the rigid-body balance of the node.  J is isotropic
 * and lumped: J_node = rotary_inertia (kg m^2/m) * tributary length of the
 * node, on all three axes; with an isotropic inertia the gyroscopic term
 * omega x J omega vanishes, so the balance is exact for that inertia.  The
 * physical inertia of a conductor is about the cable axis only; giving the
 * bending axes the same value is a modelling simplification (it adds a small
 * rotary inertia to the bending rotations, which the massless model has not).
 *
 * A line section's insulator strings on flexible towers add consistent
 * masses between the string's two ends (system.h: mpair, m/6 per
 * direction): v' = -M^-1 F_t with the pair's 2 x 2 block of M inverted in
 * closed form, so such a pair's force rows feed both of its v' rows.
 *
 * Restrictions: every node must have either all three rotations free or
 * none (true of the cable models, clamped or pinned); a translation may be
 * in one pair at most; no pendulums (their eccentric mass couples the
 * node's translations and rotations through the configuration:
 * integrate their DAE with ida).  ode_rotary_create reports any other
 * model.
 *
 * The Jacobian df/dz is exact and analytic: it uses K = dF/dq and
 * C = dF/dqd of the assembly, T^-1(theta) and the derivative of
 * T^-1(theta) omega with respect to theta (both in the theta rows and, via
 * C, in the force rows).  Its CSC pattern is fixed, rows sorted, every
 * diagonal entry stored (also where it is a structural zero), so that
 * I - gamma J and c_j I - J keep the pattern.
 */
#ifndef GALLOP_ODE_ROTARY_H
#define GALLOP_ODE_ROTARY_H

#include "system.h"

typedef struct {
  gallop_system *sys;
  int nq, nt, nr, n;        /* n = nq + nt + nr                                */
  double rotary_inertia;    /* kg m^2/m                                        */
  double *mass;             /* nt: mass of each translational DOF, kg          */
  double *inertia;          /* nr: lumped rotary inertia of each omega, kg m^2  */
  int *qrot;                /* nr: q index of each omega component (theta of the same axis) */
  int *zrow;                /* nq: row of z' that system row i feeds (v or omega row) */
  double *zscale;           /* nq: -1/m or -1/J for that row (a string's pair:
                               minus the diagonal entry of its inverse mass)  */
  int *zrow2;               /* nq: the second v row a pair's force row feeds, or -1 */
  double *zscale2;          /* nq: minus the off-diagonal entry of the pair's inverse */
  int *rot_node;            /* nnodes: first q index of the node's theta, or -1 */
  int *qnode;               /* nq: node of each q DOF                           */
  int *rk;                  /* nq: index in omega of a rotational DOF, or -1    */
  sunindextype nnz;
  sunindextype *colptr;     /* n + 1 */
  sunindextype *rowind;     /* nnz   */
  /* scratch */
  double *qd, *F, *K, *C, *w, *Tinv, *D;  /* w: n; Tinv, D: 9 per node */
} gallop_ode;

/* NULL on failure (allocation, rotary_inertia <= 0, partly restrained node
 * rotations), with the reason in err. */
gallop_ode *ode_rotary_create(gallop_system *s, double rotary_inertia, char *err, size_t errlen);
void ode_rotary_free(gallop_ode *o);

/* f(z) into f (n).  Returns system_forces' code. */
int ode_rotary_rhs(gallop_ode *o, const double *z, double W, double *f);

/* df/dz (nnz values in o's pattern), and f if not NULL. */
int ode_rotary_jacobian(gallop_ode *o, const double *z, double W, double *f, double *J);

/* z = [q; 0; 0] from a static state q. */
void ode_rotary_state_from_static(const gallop_ode *o, const double *q, double *z);

/* Kinetic energy 1/2 v^T M v + 1/2 omega^T J omega of a state, J. */
double ode_rotary_kinetic_energy(const gallop_ode *o, const double *z);

/* D = d(T^-1(theta) w)/dtheta (3x3 row-major), exact (series near 0). */
void ode_rotary_dtinv(const double theta[3], const double w[3], double D[9]);

#endif
