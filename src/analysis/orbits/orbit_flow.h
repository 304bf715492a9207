/*
 * orbit_flow.h -- the flow map of the equations of motion (the DAE of dae.h,
 * massless rotations) over a period, and its IDAS forward sensitivities:
 * what every shooting method of this folder stands on (issue 11;
 * docs/orbits.md).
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
 */
#ifndef GALLOP_ORBIT_FLOW_H
#define GALLOP_ORBIT_FLOW_H

#include "analysis/dynamics/sweep.h"

typedef struct {
  double rtol, atol;        /* IDAS tolerances, state and sensitivities (1e-9, 1e-11) */
  double ftol;              /* Newton: scaled residual (1e-6: relative to the
                               orbit's size in each kind of component)          */
  int max_iters;            /* Newton iterations (30)                            */
  int samples;              /* samples of one period for the measures (512)      */
  double t_max;             /* settling start: time limit, s (3000, as sweep)    */
  int sens_errcon;          /* 1: the sensitivities in IDAS's error test (0: the
                               steps are the state's; see docs/orbits.md)       */
  int sens_corrector;       /* ORBIT_SENS_AUTO (default): LINEAR for flows of
                               ORBIT_SENS_LINEAR_FROM sensitivities or more,
                               NEWTON below; ORBIT_SENS_LINEAR: one fresh
                               set-up and one solve per step
                               (sens_linear_nls.h); ORBIT_SENS_NEWTON:
                               IDAS's Newton iteration                       */
  int newton;               /* ORBIT_NEWTON_*: the shooting Jacobian (dense: the
                               branch needs M; `gallop orbit` defaults to auto) */
  double settle_tol;        /* settling start: the cycle detector's relative
                               amplitude change (0: the sweep's, 2e-3); Newton
                               converges the rest (docs/orbits.md section 8)   */
  double jac_tol;           /* the Newton Jacobian's flows (dense M, single
                               shooting) at jac_tol times rtol and atol (100; 1:
                               the state's); the residual's flows and the
                               monodromy at the solution keep rtol, atol      */
  /* Newton-Picard (ORBIT_NEWTON_PICARD, orbit_picard.h) */
  double np_rho;            /* multipliers of modulus >= rho in the subspace (0.5) */
  int np_guard;             /* columns beyond them (4)                           */
  int np_pmax;              /* largest subspace (0: nd)                          */
  double np_contract;       /* new products whenever a chord iteration reduces
                               the residual by less than this factor (0.9; below
                               it a cost model decides, orbit_picard.h)        */
  double np_ritz_tol;       /* orbit_solve: SRR steps at the solution until the
                               Ritz values near the unit circle move less than
                               this (1e-6; the arclength corrector: one step)  */
  int np_srr_max;           /* at most this many such steps (12)                */
  double np_band;           /* ... np_ritz_tol within this of the unit circle,
                               100 times it out to 0.9 (0.02) ...             */
  double np_ritz_res;       /* ... or until the leading Schur vectors within
                               np_band are invariant to this (1e-4: their Ritz
                               values' errors go about as its square)        */
  /* Optional observers, for a progress line (NULL: none, the default):
   * on_flow after every flow (its period, the sensitivities it carried, its
   * wall time), on_settle at every sample of the settling run (it is the
   * sweep's `interrupted` poll there, so it returns 0 to go on). */
  void (*on_flow)(void *ctx, double T, int nsens, double wall_s);
  int (*on_settle)(void);
  void *observer_ctx;
} orbit_options;

/* The sensitivities' corrector (orbit_options.sens_corrector). */
enum { ORBIT_SENS_AUTO = 0, ORBIT_SENS_LINEAR = 1, ORBIT_SENS_NEWTON = 2 };
/* auto's threshold: the set-up at every step costs more than it saves for a
 * direction or two (one directional sensitivity: 10 % slower on S1_graded24,
 * 49.4 s against 44.5 s for the 220 flows of --newton krylov), and saves
 * 2.4 times for 207 (docs/performance.md 11b) */
#define ORBIT_SENS_LINEAR_FROM 4

/* The Newton linear solver of orbit_solve (orbit_krylov.h; docs/orbits.md):
 * dense: M from nd sensitivities per Jacobian, KLU on the bordered matrix;
 * krylov: GMRES (SUNLinSol_SPGMR) on J v, one directional sensitivity per
 *   product, no M (the multipliers then come from ARPACK, floquet_arpack.h);
 * picard: Newton-Picard, Newton on the dominant subspace of M (block flows
 *   of p sensitivities), Picard on the rest (orbit_picard.h): the orbit and
 *   the arclength corrector alike;
 * auto: picard from ORBIT_PICARD_FROM unknowns, dense below (issue 23; the
 *   Krylov path, slower than both on every model measured, only on request). */
enum { ORBIT_NEWTON_DENSE, ORBIT_NEWTON_KRYLOV, ORBIT_NEWTON_AUTO, ORBIT_NEWTON_PICARD };
/* dense cheaper at 207 unknowns, 2.2 times dearer at 423 (performance.md 11c-d) */
#define ORBIT_PICARD_FROM 300


void orbit_options_default(orbit_options *o);

typedef struct {
  double integrate, sensitivities, linalg;   /* s: plain flows, sensitivity flows,
                                                 dense linear algebra (Newton, dgeev) */
  double directional;       /* s: flows with a few directional sensitivities
                               (Krylov products, ARPACK)                         */
  double block;             /* s: block flows of the Newton-Picard subspace      */
  long flows, sens_flows, dir_flows, block_flows, block_dirs;
  double cpu_integrate, cpu_sensitivities, cpu_directional, cpu_block;   /* the
                               same flows' process CPU time, s (the bench's
                               split on a loaded machine)                      */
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
  struct orbit_subspace *sub;   /* Newton-Picard: the dominant subspace, kept
                               from one solve to the next (warm start)       */
  int np_refine_arc;        /* 1: the arclength corrector refines the Ritz values
                               as orbit_solve does (the branch's bisections)  */
  /* scratch for the sensitivity residual */
  double *A, *B, *FW;
} orbit_ctx;

/* The still-air equilibrium and damping fit of m (not owned), through
 * sweep_create with its default options.  NULL with the reason in err. */
orbit_ctx *orbit_create(gallop_model *m, const orbit_options *o, char *err, size_t errlen);
void orbit_free(orbit_ctx *c);
/* The method c->o.newton means for c (auto resolved): ORBIT_NEWTON_DENSE,
 * _KRYLOV or _PICARD. */
int orbit_newton_method(const orbit_ctx *c);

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

/* The general flow behind both: nv sensitivities s_j(0) = V e_j (V NULL:
 * the unit vectors, nv = nd), their ends into MV (nd x nv), plus
 * d phi / d W into xW (may be NULL); IDAS's tolerances are tolf times c's
 * (the Newton Jacobian's flows run at jac_tol). */
int orbit_flow_sens(orbit_ctx *c, const double *x0, double T, double W, double *xT, double *fT, double *f0,
                    int nv, const double *V, double *MV, double *xW, double tolf, char *err, size_t errlen);

/* The kinds' sizes of the unknowns (scale) from a sampled stretch of motion
 * around the equilibrium: the largest deviation of each kind over y
 * (nsamp states of n entries), floored at 1e-9 of the largest. */
void orbit_set_scales(orbit_ctx *c, const double *ys, int nsamp);

/* The full state y (n) of the section state x, with the algebraic
 * components of the last consistent state (after orbit_solve: those of the
 * solution). */
void orbit_full_state(const orbit_ctx *c, const double *x, double *y);

#endif
