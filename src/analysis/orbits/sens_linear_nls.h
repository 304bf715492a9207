/* sens_linear_nls.h -- a SUNNonlinearSolver for IDAS's staggered
 * sensitivities, which are linear.
 *
 * The sensitivity equations of a step, A s + cj B s = r, are linear in the
 * correction, and IDAS's linear solver holds the exact matrix A + cj B once
 * it is set up at the step's corrected state.  So this solver sets the
 * matrix up at every step (one Jacobian and one KLU refactorization; the
 * refactorization was 1.7 % of the 10 m/s orbit of S1_graded24) and makes
 * one solve per sensitivity, where IDAS's Newton iteration keeps an old
 * matrix, needed 2.3 iterations a step there and failed now and then
 * (docs/performance.md 11b).
 * The result is the exact solution of the BDF-discretized variational
 * equations on the state's own steps: the derivative of the discrete flow,
 * to the state's corrector tolerance.
 */
#ifndef GALLOP_SENS_LINEAR_NLS_H
#define GALLOP_SENS_LINEAR_NLS_H

#include <sundials/sundials_context.h>
#include <sundials/sundials_nonlinearsolver.h>

/* A solve of every sensitivity at once, in place of IDAS's one vector at a
 * time: it overwrites each residual r_j that the sensitivity residual
 * function last wrote with the solution x_j of (A + cj B) x_j = -r_j, on
 * the matrix IDAS's linear solver has just set up.  0, or nonzero on a
 * failure (recoverable). */
typedef int (*sens_solve_all_fn)(void *data);

/* The solver, for IDASetNonlinearSolverSensStg; NULL without memory or
 * without solve_all.  The caller frees it with SUNNonlinSolFree after
 * IDAFree. */
SUNNonlinearSolver sens_linear_nls_new(SUNContext ctx, sens_solve_all_fn solve_all, void *solve_data);

#endif
