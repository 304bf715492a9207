/*
 * orbit_branch.h -- the branch of periodic orbits in the wind speed W from a
 * Hopf point, by pseudo-arclength continuation of the shooting equations
 * (orbit_shoot.h), with the Floquet multipliers at every point (issue 11;
 * docs/orbits.md).
 *
 * Start.  At the Hopf point W_h (gallop onset), the least stable mode phi
 * (frequency omega) gives the zero-amplitude end of the branch:
 *   u_h = (x_eq(W_h), 2 pi / omega, W_h).
 * The first orbit solves the shooting equations with the arclength
 * condition along tau_0 = (Re phi, 0, 0) (scaled) through
 * u_h + eps (Re phi, 0, 0): its l/4 amplitude is about eps, and the
 * corrector finds its W (above W_h for a supercritical, below for a
 * subcritical Hopf point) -- no Lyapunov coefficient needed.
 * Steps.  Predictor u_k + ds tau_k + ds^2 c_k, tau_k the tangent at u_k and
 * c_k the curvature of the curve through u_{k-1} (curvature; not from the
 * Hopf point)
 * (orbit_solution.tangent; the secant (u_k - u_{k-1}) / |.|_D where a point
 * has none: the starts from an orbit, a singular bordered matrix);
 * ds scaled by target_iters / iterations (dense), or by the square root of
 * target_residual over the predictor's scaled residual (Newton-Picard,
 * whose iterations contract at the Picard rate whatever the step and are
 * plain flows), within [1/2, 2],
 * at most ds_max,
 * at most half the predicted arclength to a multiplier's crossing of the
 * unit circle while one moves towards it (not below ds_near), at most
 * ds_near while one is outside within mult_near of it, just crossed out
 * or moving back (the amplitude's
 * multiplier near a Hopf point, |mu| - 1 ~ A^2, left out), halved on a failed corrector down to step *
 * min_step_fraction.
 * Scales D, set again at every accepted point from its measured period
 * (rescale; the stored tangent carried into the new scales): 1 unit of
 * arclength is 1 % of the orbit's size in the state (each unknown over its
 * kind's size, the whole over the orbit's norm), 1 % of T and 1 % of W,
 * the state and T weighted by sqrt(2 theta), W by sqrt(2 (1 - theta)).
 * Special points between two points, from the multipliers (floquet.h) and
 * the branch's tangent at each point (orbit_solution.tangent):
 *   fold              W turns back (the tangent's W component changes sign;
 *                     the secant's without tangents), with or without a
 *                     change of n_pos;
 *   branch-point      n_pos changes while W goes on: a real multiplier
 *                     through +1 that is not a fold (a pitchfork or
 *                     transcritical bifurcation of cycles, e.g. breaking the
 *                     span's symmetry); the branch is followed on, the
 *                     crossing branch is not;
 *   period-doubling   n_neg changes;
 *   torus             n_cpx changes;
 * (branch_classify), located by bisection in the arclength (bisections
 * corrector solves), reported at the last bisected point.
 * Towards a Hopf point (the amplitude falling) a step is cut to lose at
 * most half of the amplitude, extrapolated along the last step.
 * End: W outside [A, B], the amplitude back below eps / 2 (another Hopf
 * point), max_points, or a corrector failing at the smallest step.
 */
#ifndef GALLOP_ORBIT_BRANCH_H
#define GALLOP_ORBIT_BRANCH_H

#include "analysis/statics/continuation.h"
#include "analysis/orbits/floquet.h"
#include "analysis/orbits/orbit_shoot.h"

typedef struct {
  double A, B;              /* wind range, m/s                                  */
  double eps;               /* m, l/4 size of the first orbit (0.01)             */
  cont_options step;        /* step (first ds, scaled: 2), min_step_fraction,
                               max_points, target_iters (3)                      */
  double ds_max;            /* largest scaled step (30: 30 % of the orbit / W)   */
  int bisections;           /* per special point (4)                             */
  double theta;             /* the state's share of the arclength norm (0.5)     */
  int rescale;              /* 1: D from every accepted orbit (0: from the first,
                               the behaviour before issue 23, for the tests)   */
  double ds_near;           /* the shortest step towards a multiplier's crossing
                               of the unit circle, and the longest while one is
                               outside it within mult_near (4)                */
  double mult_near;         /* (5e-3)                                           */
  double target_residual;   /* Newton-Picard: the predictor's scaled residual
                               aimed at (1e-2; dense: target_iters)          */
  int curvature;            /* 1: the predictor's second-order term from the
                               point before (0: the tangent alone)           */
} branch_options;

void branch_options_default(branch_options *o);

typedef struct {
  int index;
  double W, T;
  orbit_measures m;
  int stable, n_pos, n_neg, n_cpx;
  double max_multiplier, trivial_distance;
  int newton_iters;
  const char *bifurcation; /* "", "hopf", "fold", "branch-point", "period-doubling", "torus", "end" */
} branch_point;

/* The kind of special point between the consecutive points a and b (NULL:
 * none), from their multiplier counts and whether W turned back between
 * them (the rules above; a period doubling or torus change wins over a
 * fold seen at the same step). */
const char *branch_classify(const branch_point *a, const branch_point *b, int w_turned);

/* Called at every point (the Hopf point first, amplitude 0); non-zero stops. */
typedef int (*branch_fn)(void *ctx, const branch_point *p);
/* Every sample of the period measured at point index (orbit_measure's rows),
 * before that point's branch_fn call. */
typedef int (*branch_row_fn)(void *ctx, int index, double W, double t, const double h[5]);

typedef struct {
  int points;
  int failed;
  char message[768];
  double W_end;
} branch_result;

/* From the Hopf point W_h (the equilibrium is moved there).  0 on a
 * regular end, 1 on failure (res->message; the points reported stay). */
int branch_run(orbit_ctx *c, double W_h, const branch_options *o, branch_fn fn, branch_row_fn row,
               void *ctx, branch_result *res);

/* From a given orbit (x, T) at W (orbit_start_state: the scales set): the
 * orbit solved at W (point 0), a second orbit at W + direction dW by
 * orbit_solve (point 1; dW = 1 % of max(W, 1 m/s) times the first step),
 * then the steps from their secant, so in W going up (direction +1) or
 * down (-1).  The end tests are those of branch_run (the amplitude below
 * eps / 2 ends at the Hopf point).  0 or 1 as branch_run. */
int branch_run_from_orbit(orbit_ctx *c, double W, const double *x, double T, int direction,
                          const branch_options *o, branch_fn fn, branch_row_fn row, void *ctx, branch_result *res);

/* The multipliers' cap on the next step (the step control above): fn those
 * of the point just accepted, fp those of the point before, ds_last the
 * step between them, An and Ac their amplitudes.  INFINITY when no
 * multiplier asks for a shorter step.  Exposed for the tests. */
double branch_multiplier_cap(const floquet_result *fn, const floquet_result *fp, const branch_options *o,
                             double ds_last, double An, double Ac);

#endif
