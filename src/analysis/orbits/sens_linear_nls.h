/* sens_linear_nls.h -- a SUNNonlinearSolver for IDAS's staggered
 * sensitivities, which are linear.
 *
 * The sensitivity equations of a step, A s + cj B s = r, are linear in the
 * correction, and IDAS's linear solver holds the exact matrix A + cj B once
 * it is set up at the step's corrected state.  So this solver sets the
 * matrix up at every step (one Jacobian and one KLU refactorization: about
 * a tenth of the solves of 200 sensitivities) and makes one solve per
 * sensitivity, where IDAS's Newton iteration keeps an old matrix, needs two
 * to six iterations to reach its tolerance, and fails now and then (docs/performance.md 11b).
 * The result is the exact solution of the BDF-discretized variational
 * equations on the state's own steps: the derivative of the discrete flow,
 * to the state's corrector tolerance.
 */
#ifndef GALLOP_SENS_LINEAR_NLS_H
#define GALLOP_SENS_LINEAR_NLS_H

#include <sundials/sundials_context.h>
#include <sundials/sundials_nonlinearsolver.h>

/* The solver, for IDASetNonlinearSolverSensStg; NULL without memory.  The
 * caller frees it with SUNNonlinSolFree after IDAFree. */
SUNNonlinearSolver sens_linear_nls_new(SUNContext ctx);

#endif
