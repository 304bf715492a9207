/*
 * orbit_shoot.h -- periodic orbits of the equations of motion (the DAE of
 * dae.h, massless rotations) by single shooting, with the monodromy matrix
 * from IDAS forward sensitivities (issue 11; docs/orbits.md).
 *
 * Section state.  x (nd) holds the DIFFERENTIAL components of y = [q; v]
 * (dae_variable_ids): the translations, the translational velocities and,
 * when stiffness-proportional Rayleigh damping b K0 reaches them, the
 * rotations (then first-order relaxations with rate ~ 1/b, multipliers
 * ~ e^{-T/b}).  Algebraic rotations follow from x by consistency
 * (IDACalcIC, IDA_YA_YDP_INIT).
 *
 * Flow map.  phi(x0, T; W) = x(T) from x(0) = x0.  Its derivatives:
 *   M = d phi / d x0  (monodromy at a periodic orbit), nd sensitivities
 *       s_j' with residual A s_j + B s_j' = 0 (A = dR/dy, B = dR/dy',
 *       dae_jacobians), s_j(0) = e_j on the differential components, the
 *       algebraic parts and s_j'(0) from that residual at t = 0 (dense
 *       dgesv, after IDACalcIC made the state consistent);
 *   d phi / d T = x'(T);
 *   d phi / d W, one more sensitivity with residual A s + B s' + dR/dW.
 * Staggered corrector; the sensitivities are left out of the error test by
 * default (IDASetSensErrCon off: a unit perturbation of one DOF excites the
 * stiff axial and rotational modes, whose resolution would nearly triple
 * the steps, while they decay within a period and hardly touch M); with
 * sens_errcon their absolute tolerance is atol / scale_j.
 *
 * Shooting.  Unknowns u = (x0, T); equations
 *   phi(x0, T) - x0 = 0,
 *   g = <f_ref, x0 - x_ref>_S / |f_ref|_S = 0   (phase),
 * x_ref the start guess, f_ref = x'(0) there, <,>_S the dot product in the
 * scaled variables x_i / scale_i.  The phase condition keeps x0 on the
 * hyperplane through x_ref normal to the flow (a Poincare section).
 * Newton: KINSOL (newton_kinsol.h) on the dense bordered Jacobian
 *   [ M - I   x'(T) ]
 *   [ f_ref^T   0   ].
 */
#ifndef GALLOP_ORBIT_SHOOT_H
#define GALLOP_ORBIT_SHOOT_H

#include "newton_kinsol.h"
#include "sweep.h"

/* Largest distance of the trivial Floquet multiplier from 1 on a converged
 * orbit (S1 at default tolerances: 3.5e-6; the Den Hartog tests: 1e-10). */
#define ORBIT_TRIVIAL_MAX 1e-4

typedef struct {
  double rtol, atol;        /* IDAS tolerances, state and sensitivities (1e-9, 1e-11) */
  double ftol;              /* Newton: scaled residual (1e-6: relative to the
                               orbit's size in each kind of component)          */
  int max_iters;            /* Newton iterations (30)                            */
  int samples;              /* samples of one period for the measures (512)      */
  double t_max;             /* settling start: time limit, s (3000, as sweep)    */
  int sens_errcon;          /* 1: the sensitivities in IDAS's error test (0: the
                               steps are the state's; see docs/orbits.md)       */
  int newton;               /* ORBIT_NEWTON_*: the shooting Jacobian (dense: the
                               branch needs M; `gallop orbit` defaults to auto) */
  double settle_tol;        /* settling start: the cycle detector's relative
                               amplitude change (0: the sweep's, 2e-3); Newton
                               converges the rest (docs/orbits.md section 8)   */
  double jac_tol;           /* the Newton Jacobian's flows (dense M, single
                               shooting) at jac_tol times rtol and atol (100; 1:
                               the state's); the residual's flows and the
                               monodromy at the solution keep rtol, atol      */
} orbit_options;

/* The Newton linear solver of orbit_solve (orbit_krylov.h; docs/orbits.md):
 * dense: M from nd sensitivities per Jacobian, KLU on the bordered matrix;
 * krylov: GMRES (SUNLinSol_SPGMR) on J v, one directional sensitivity per
 *   product, no M (the multipliers then come from ARPACK, floquet_arpack.h);
 * auto: krylov when nd > ORBIT_KRYLOV_ABOVE.  The arclength corrector
 * (orbit_solve_arc, the branch) is always dense. */
enum { ORBIT_NEWTON_DENSE, ORBIT_NEWTON_KRYLOV, ORBIT_NEWTON_AUTO };
#define ORBIT_KRYLOV_ABOVE 1500   /* dense measured faster at 135 and 423 (docs/orbits.md section 8) */

void orbit_options_default(orbit_options *o);

typedef struct {
  double integrate, sensitivities, linalg;   /* s: plain flows, sensitivity flows,
                                                 dense linear algebra (Newton, dgeev) */
  double directional;       /* s: flows with a few directional sensitivities
                               (Krylov products, ARPACK)                         */
  long flows, sens_flows, dir_flows;
  double cpu_integrate, cpu_sensitivities, cpu_directional;   /* the same flows'
                               process CPU time, s (the bench's split on a
                               loaded machine)                                  */
} orbit_timing;

typedef struct {
  sweep_ctx *sw;            /* the equilibrium (its stability context) and the
                               settling runs                                    */
  stability_ctx *sc;
  gallop_system *s;
  gallop_dae *d;
  orbit_options o;
  int n, nd;                /* DAE size, differential unknowns                  */
  int *didx;                /* nd: index in y of each unknown                   */
  double *id;               /* n: IDASetId                                      */
  double *yalg;             /* n: the last consistent full state (the guess of
                               the algebraic components at the next start)     */
  double *scale;            /* nd: the size of each unknown's kind (m, m/s, rad) */
  double W;                 /* wind speed of the equilibrium in sc              */
  orbit_timing tm;
  /* scratch for the sensitivity residual */
  double *A, *B, *FW;
} orbit_ctx;

/* The still-air equilibrium and damping fit of m (not owned), through
 * sweep_create with its default options.  NULL with the reason in err. */
orbit_ctx *orbit_create(gallop_model *m, const orbit_options *o, char *err, size_t errlen);
void orbit_free(orbit_ctx *c);

/* Continue the static equilibrium to W (needed for the starts and the
 * measures, which are taken from it).  0, or nonzero with err. */
int orbit_move_to(orbit_ctx *c, double W, char *err, size_t errlen);

/* The section state of a full state y (n) into x (nd), and back: y from x
 * with the algebraic components of the last consistent state. */
void orbit_section(const orbit_ctx *c, const double *y, double *x);

/*
 * The flow map from x0 over T at W: xT (nd) = phi, fT (nd, may be NULL) =
 * x'(T), f0 (nd, may be NULL) = x'(0).  M (nd x nd column-major, may be
 * NULL) = d phi / d x0; xW (nd, may be NULL) = d phi / d W (needs M).
 * 0, or nonzero with the solver, the time and the reason in err.
 */
int orbit_flow(orbit_ctx *c, const double *x0, double T, double W, double *xT, double *fT,
               double *f0, double *M, double *xW, char *err, size_t errlen);

/* The same flow with nv directional sensitivities s_j(0) = V e_j (V: nd x nv
 * column-major, on the differential unknowns; the algebraic parts
 * consistent): MV (nd x nv) = M V, the products of the monodromy without
 * forming it.  xT, fT as orbit_flow's (fT may be NULL). */
int orbit_flow_dirs(orbit_ctx *c, const double *x0, double T, double W, double *xT, double *fT, int nv,
                    const double *V, double *MV, char *err, size_t errlen);

/* The kinds' sizes of the unknowns (scale) from a sampled stretch of motion
 * around the equilibrium: the largest deviation of each kind over y
 * (nsamp states of n entries), floored at 1e-9 of the largest. */
void orbit_set_scales(orbit_ctx *c, const double *ys, int nsamp);

/* A full CSC pattern of size N (the dense bordered systems, solved by
 * newton_kinsol's KLU): 0, or 1 out of memory. */
int orbit_dense_pattern(int N, sunindextype **colptr, sunindextype **rowind);

typedef struct {
  double W, T;
  double *x;                /* nd, malloc'd                                     */
  double *M;                /* nd x nd: the monodromy at the solution (NULL after
                               a Krylov solve: no dense M)                      */
  double *tangent;          /* nd + 2, arclength solutions only (else NULL): the
                               branch's unit tangent there in the scaled
                               variables D u, oriented along the arclength tau
                               (tau . tangent > 0); NULL where the bordered
                               matrix is singular (a branch point)             */
  int newton_iters;
  int krylov;               /* 1: solved matrix-free (ORBIT_NEWTON_KRYLOV)       */
  long krylov_iters;        /* GMRES iterations over the solve (krylov)          */
  long krylov_products;     /* J v products = directional sensitivity flows      */
  double residual;          /* max scaled |phi - x0|, phase                     */
  char why[512];            /* on failure                                       */
} orbit_solution;

void orbit_solution_free(orbit_solution *s);

/* Newton from (x, T) at W (equilibrium already at W: orbit_move_to).  sol
 * receives the orbit and its monodromy.  0 on convergence, 1 otherwise (the
 * last iterate kept, why says what failed). */
int orbit_solve(orbit_ctx *c, double W, const double *x, double T, orbit_solution *sol);

/* Pieces of the Newton problems shared by single and multiple shooting
 * (orbit_multishoot.h).  The phase weights w (nd) of the condition
 * <w, x0 - x_ref> = 0 at the start x (period guess T): f_ref = x'(0) there,
 * on the translations and velocities only, w = f_ref / (scale^2 |f_ref|_S).
 * 0, or 1 with the reason in why (no flow: an equilibrium). */
int orbit_phase_weights(orbit_ctx *c, const double *x, double T, double W, double *w, char *why, size_t len);
/* 1 (the reason in why) if the solution xs is the static equilibrium (its
 * largest translation from it below 1e-3 of the start x0's), else 0. */
int orbit_is_equilibrium(const orbit_ctx *c, double W, const double *xs, const double *x0, char *why, size_t len);

/* KINSOL on an orbit's Newton problem of size N (pattern colptr, rowind
 * with nnz entries), c's iteration limit and tolerance, the Jacobian
 * refreshed every 4 iterations (it costs nd sensitivities); the time spent
 * outside the flows is booked as linear algebra.  0 converged, 1 not (rep),
 * -1 KINSOL could not be set up (rep->why). */
int orbit_newton(orbit_ctx *c, sunindextype N, sunindextype nnz, const sunindextype *colptr,
                 const sunindextype *rowind, nk_residual_fn G, nk_jacobian_fn J, void *user, double *u,
                 const double *us, const double *fs, nk_report *rep);

/* The pseudo-arclength variant (the branch's corrector): unknowns
 * u = (x0, T, W) (nd + 2) and the extra equation
 *   sum_k tau_k D_k (u_k - upred_k) = 0,
 * tau a unit tangent in the scaled variables D u.  (x, T, W) is the start;
 * sol->W the W found.  The equilibrium test of orbit_solve is left out (the
 * constraint keeps the corrector off the equilibrium).  At the solution,
 * with M, x'(T) and d phi / d W from one flow, sol->tangent solves
 *   [ M - I  x'(T)  d phi/dW ]       [ 0 ]
 *   [  w^T     0       0     ] t  =  [ 0 ]     (t then scaled by D, normed)
 *   [    (tau D)^T           ]       [ 1 ]
 * (w the phase weights): its W component changes sign at a fold of
 * cycles, not at a branch point (orbit_branch.h). */
typedef struct {
  const double *tau, *D, *upred;   /* nd + 2 each */
} orbit_arclength;

int orbit_solve_arc(orbit_ctx *c, double W, const double *x, double T, const orbit_arclength *arc,
                    orbit_solution *sol);

/* Start guesses at W (after orbit_move_to):
 * settle: integrate from the least stable mode (sweep_speed) until the
 *   sweep's cycle detector calls the motion periodic (or t_max); the last
 *   state and the mean period.  state receives the sweep's verdict.
 * mode: the equilibrium plus the real motion of the named mode (NULL: least
 *   stable) scaled to amp, period 2 pi / omega.
 * x (nd) and *T receive the guess; 0, or nonzero with err. */
int orbit_start_settle(orbit_ctx *c, double W, double *x, double *T,
                       sweep_state *state, char *err, size_t errlen);
int orbit_start_mode(orbit_ctx *c, double W, const char *mode, double amp, double *x, double *T,
                     char *mode_name, size_t namelen, char *err, size_t errlen);

/* Measures of one period from x at W, integrated with the IDA driver
 * (dyn_run) at c->o.samples rows: the amplitudes of `gallop sweep`
 * (sweep_orbit_size) at l/4, the same diameter measure at midspan, and the
 * extreme element tensions over the period.  row (may be NULL) is called at
 * every sample with `gallop run`'s history columns h and the full state y
 * (n: the outputs of `gallop run` that need the whole cable, out_run.h). */
typedef struct {
  double amplitude_quarter, amplitude_quarter_y, amplitude_quarter_z, amplitude_mid;
  double max_tension, min_tension;   /* N */
} orbit_measures;

typedef int (*orbit_row_fn)(void *ctx, double t, const double h[5], const double *y);

int orbit_measure(orbit_ctx *c, const double *x, double T, double W, orbit_measures *m,
                  orbit_row_fn row, void *ctx, char *err, size_t errlen);

/* Starts from a saved state (state_file.h; docs/orbits.md section 6).
 * orbit_full_state: the full state y (n) of the section state x, with the
 * algebraic components of the last consistent state (after orbit_solve:
 * those of the solution).  orbit_start_state: the section state x of the
 * full state y at W (the equilibrium moved there), y's algebraic part kept
 * as the guess, the unknowns' scales from one period T of the guess.
 * 0, or nonzero with err. */
void orbit_full_state(const orbit_ctx *c, const double *x, double *y);
int orbit_start_state(orbit_ctx *c, double W, const double *y, double T, double *x, char *err, size_t errlen);

#endif
