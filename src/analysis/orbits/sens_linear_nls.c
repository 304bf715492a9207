/* sens_linear_nls.c -- one fresh set-up and one solve per step for IDAS's
 * staggered sensitivities (sens_linear_nls.h). */
#include "analysis/orbits/sens_linear_nls.h"

#include <stdlib.h>

typedef struct {
  SUNNonlinSolSysFn sys;
  SUNNonlinSolLSetupFn lsetup;
  sens_solve_all_fn solve_all;  /* in place of IDAS's solve of one vector at a time */
  void *solve_data;
  N_Vector delta;               /* the correction's work vector (IDAS's sensitivity wrapper) */
  long iters, fails;
} linear_nls;

#define LNLS(S) ((linear_nls *)(S)->content)

static SUNNonlinearSolver_Type lnls_type(SUNNonlinearSolver S)
{
  (void)S;
  return SUNNONLINEARSOLVER_ROOTFIND;
}

static int lnls_initialize(SUNNonlinearSolver S)
{
  return LNLS(S)->sys ? SUN_NLS_SUCCESS : SUN_NLS_MEM_NULL;
}

/* A callback's code as a solver's: negative stays (unrecoverable), positive
 * becomes a recoverable failure, after which IDAS shrinks the step. */
static int lnls_code(linear_nls *c, int rc)
{
  if (rc > 0) {
    c->fails++;
    return SUN_NLS_CONV_RECVR;
  }
  return rc;
}

static int lnls_solve(SUNNonlinearSolver S, N_Vector y0, N_Vector ycor, N_Vector w, realtype tol,
                      booleantype callLSetup, void *mem)
{
  (void)y0; (void)w; (void)tol; (void)callLSetup;
  linear_nls *c = LNLS(S);
  if (!c->delta && !(c->delta = N_VClone(ycor))) return SUN_NLS_MEM_NULL;
  c->iters = 0;  /* IDAS reads the counts of each solve and adds them up */
  c->fails = 0;
  int rc;
  if (c->lsetup) {
    booleantype jcur = SUNFALSE;
    if ((rc = c->lsetup(SUNFALSE, &jcur, mem))) return lnls_code(c, rc);
  }
  if ((rc = c->sys(ycor, c->delta, mem))) return lnls_code(c, rc);
  if (c->solve_all(c->solve_data)) return lnls_code(c, 1);
  N_VLinearSum(1.0, ycor, 1.0, c->delta, ycor);
  c->iters++;
  return SUN_NLS_SUCCESS;
}

static int lnls_free(SUNNonlinearSolver S)
{
  if (!S) return SUN_NLS_SUCCESS;
  if (S->content) {
    if (LNLS(S)->delta) N_VDestroy(LNLS(S)->delta);
    free(S->content);
    S->content = NULL;
  }
  SUNNonlinSolFreeEmpty(S);
  return SUN_NLS_SUCCESS;
}

static int lnls_set_sys(SUNNonlinearSolver S, SUNNonlinSolSysFn f)
{
  LNLS(S)->sys = f;
  return SUN_NLS_SUCCESS;
}

static int lnls_set_lsetup(SUNNonlinearSolver S, SUNNonlinSolLSetupFn f)
{
  LNLS(S)->lsetup = f;
  return SUN_NLS_SUCCESS;
}

/* IDAS's solve of one sensitivity at a time is not called: solve_all makes
 * them all on the same factors. */
static int lnls_set_lsolve(SUNNonlinearSolver S, SUNNonlinSolLSolveFn f)
{
  (void)S; (void)f;
  return SUN_NLS_SUCCESS;
}

/* IDAS's convergence test is not called: with the matrix exact, one solve
 * is the solution of the linear equations. */
static int lnls_set_ctest(SUNNonlinearSolver S, SUNNonlinSolConvTestFn f, void *data)
{
  (void)S; (void)f; (void)data;
  return SUN_NLS_SUCCESS;
}

static int lnls_set_max_iters(SUNNonlinearSolver S, int n)
{
  (void)S;
  return n >= 1 ? SUN_NLS_SUCCESS : SUN_NLS_ILL_INPUT;
}

static int lnls_num_iters(SUNNonlinearSolver S, long *n)
{
  *n = LNLS(S)->iters;
  return SUN_NLS_SUCCESS;
}

static int lnls_cur_iter(SUNNonlinearSolver S, int *m)
{
  (void)S;
  *m = 0;
  return SUN_NLS_SUCCESS;
}

static int lnls_num_fails(SUNNonlinearSolver S, long *n)
{
  *n = LNLS(S)->fails;
  return SUN_NLS_SUCCESS;
}

SUNNonlinearSolver sens_linear_nls_new(SUNContext ctx, sens_solve_all_fn solve_all, void *solve_data)
{
  if (!solve_all) return NULL;
  SUNNonlinearSolver S = SUNNonlinSolNewEmpty(ctx);
  if (!S) return NULL;
  S->content = calloc(1, sizeof(linear_nls));
  if (!S->content) {
    SUNNonlinSolFreeEmpty(S);
    return NULL;
  }
  LNLS(S)->solve_all = solve_all;
  LNLS(S)->solve_data = solve_data;
  S->ops->gettype = lnls_type;
  S->ops->initialize = lnls_initialize;
  S->ops->solve = lnls_solve;
  S->ops->free = lnls_free;
  S->ops->setsysfn = lnls_set_sys;
  S->ops->setlsetupfn = lnls_set_lsetup;
  S->ops->setlsolvefn = lnls_set_lsolve;
  S->ops->setctestfn = lnls_set_ctest;
  S->ops->setmaxiters = lnls_set_max_iters;
  S->ops->getnumiters = lnls_num_iters;
  S->ops->getcuriter = lnls_cur_iter;
  S->ops->getnumconvfails = lnls_num_fails;
  return S;
}
