/*
 * continuation.h -- following the static equilibrium F(q; mu) = 0 as a
 * parameter mu changes: the wind speed W (the default) or the load factor
 * lambda (gravity, eccentricity, dead loads).
 *
 * natural    mu on the grid start, start + step, ..., stop; secant predictor
 *            from the last two points; a failed corrector halves the step
 *            (substeps between grid points are not reported), down to
 *            step * min_step_fraction; success doubles it back.
 * arclength  pseudo-arclength: unknowns (q, mu), the extra equation
 *            t . D (z - z_pred) = 0 with the scaled secant tangent t; the
 *            bordered Jacobian [dF/dq dF/dmu; t^T] (dF/dW analytic, dF/dlambda
 *            exact because F is affine in lambda) solved by KINSOL + KLU, so
 *            that folds (dmu/ds changing sign) are passed and reported.
 */
#ifndef GALLOP_CONTINUATION_H
#define GALLOP_CONTINUATION_H

#include "../system/system.h"

typedef enum { CONT_NATURAL, CONT_ARCLENGTH } cont_method;
typedef enum { CONT_WIND, CONT_LOAD } cont_parameter;

typedef struct {
  cont_method method;
  cont_parameter parameter;
  double start, stop, step;   /* step > 0; for arclength: the first step in mu */
  double fixed_W;             /* W when the parameter is the load factor       */
  double fixed_lambda;        /* lambda when the parameter is W (normally 1)   */
  double min_step_fraction;   /* natural: smallest substep / step              */
  int max_points;             /* arclength: at most this many points           */
  int target_iters;           /* arclength: Newton iterations aimed at per step */
} cont_options;

typedef struct {
  double mu;                  /* parameter value of the converged point */
  int newton_iters;           /* of its corrector                       */
  int fold;                   /* 1: a fold lies between this point and the previous */
  int index;
} cont_point;

/* Called at every reported point with its state q; non-zero stops the run. */
typedef int (*cont_callback)(gallop_system *s, const double *q, const cont_point *pt, void *user);

typedef struct {
  int points;                 /* reported points               */
  int folds;
  int failed;                 /* 1 if a corrector failed for good */
  double mu_failed;           /* where                           */
  int kin_flag;               /* KINSOL's code at the failure    */
  long newton_iters;
  char message[768];
} cont_result;

void cont_options_default(cont_options *o);

/* Every grid A, A + S, ... <= B of this code (continuation, stability,
 * onset, sweep) has at most this many points: the count is an int. */
#define CONT_MAX_GRID 1000000

/* The points of the grid A, A + S, ..., B (a 1e-9 slack lets a decimal step
 * reach B), or -1 when A, B or S is not finite, S <= 0, B < A, or there
 * would be more than CONT_MAX_GRID points. */
int cont_grid_points(double A, double B, double S);

/* q: on entry an equilibrium at mu = start (see cont_initial_state, which
 * also zeroes res; otherwise zero res first); on exit the last converged
 * state.  Returns 0, or 1 if a corrector failed for good (see res). */
int continuation_run(gallop_system *s, double *q, const cont_options *o, cont_callback cb,
                     void *user, cont_result *res);

/* Solve the first point: statics with load stepping at mu = start. */
int cont_initial_state(gallop_system *s, double *q, const cont_options *o, cont_result *res);

#endif
