/*
 * dyn_arkode.c -- the ARKODE back-end of dynamics.h.
 *
 * Problem: the rotary-inertia ODE z' = f(z) of ode_rotary.h, all of it
 * treated implicitly (ARKStep with fe = NULL, fi = f, identity mass).
 * Method: ARKStep's default implicit table of order 4 (an L-stable SDIRK),
 * adaptive steps, Newton iteration, SUNLinSol_KLU on the fixed CSC pattern
 * with the analytic Jacobian df/dz = ode_rotary_jacobian.
 */
#include "dynamics.h"
#include "../core/nvector_fast.h"

#include <arkode/arkode_arkstep.h>
#include <nvector/nvector_serial.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

typedef struct {
  dyn_problem *p;
  SUNContext ctx;
  void *mem;
  N_Vector y;
  SUNMatrix A;
  SUNLinearSolver LS;
} ark_state;

static int ark_rhs(realtype t, N_Vector yy, N_Vector ff, void *user_data)
{
  (void)t;
  return dyn_ode_rhs(((ark_state *)user_data)->p, yy, ff);
}

static int ark_jac(realtype t, N_Vector yy, N_Vector fy, SUNMatrix JJ, void *user_data,
                   N_Vector t1, N_Vector t2, N_Vector t3)
{
  (void)t; (void)fy; (void)t1; (void)t2; (void)t3;
  return dyn_ode_jacobian(((ark_state *)user_data)->p, yy, JJ);
}

static void ark_destroy(void *state)
{
  ark_state *st = state;
  if (!st) return;
  if (st->mem) ARKStepFree(&st->mem);
  if (st->LS) SUNLinSolFree(st->LS);
  if (st->A) SUNMatDestroy(st->A);
  if (st->y) N_VDestroy(st->y);
  if (st->ctx) SUNContext_Free(&st->ctx);
  free(st);
}

#define CHECK(call, what) do { rc = (call); if (rc < 0) { \
    snprintf(err, errlen, "ARKODE: %s returned %d", what, rc); return rc; } } while (0)

static int ark_create(void **state, dyn_problem *p, const dyn_options *o, char *err, size_t errlen)
{
  ark_state *st = calloc(1, sizeof *st);
  int rc;
  *state = st;
  if (!st) { snprintf(err, errlen, "ARKODE: out of memory"); return -1; }
  st->p = p;
  CHECK(SUNContext_Create(NULL, &st->ctx), "SUNContext_Create");
  st->y = nvector_fast_new(p->n, st->ctx);
  if (!st->y) { snprintf(err, errlen, "ARKODE: N_VNew_Serial failed"); return -1; }
  memcpy(N_VGetArrayPointer(st->y), p->y0, (size_t)p->n * sizeof(double));
  st->mem = ARKStepCreate(NULL, ark_rhs, 0.0, st->y, st->ctx);
  if (!st->mem) { snprintf(err, errlen, "ARKODE: ARKStepCreate failed"); return -1; }
  CHECK(ARKStepSStolerances(st->mem, o->rtol, o->atol), "ARKStepSStolerances");
  CHECK(ARKStepSetUserData(st->mem, st), "ARKStepSetUserData");
  CHECK(ARKStepSetMaxNumSteps(st->mem, o->max_steps), "ARKStepSetMaxNumSteps");
  if (o->max_step > 0.0) CHECK(ARKStepSetMaxStep(st->mem, o->max_step), "ARKStepSetMaxStep");
  st->A = SUNSparseMatrix(p->n, p->n, p->ode->nnz, CSC_MAT, st->ctx);
  if (!st->A) { snprintf(err, errlen, "ARKODE: SUNSparseMatrix failed"); return -1; }
  st->LS = SUNLinSol_KLU(st->y, st->A, st->ctx);
  if (!st->LS) { snprintf(err, errlen, "ARKODE: SUNLinSol_KLU failed"); return -1; }
  CHECK(ARKStepSetLinearSolver(st->mem, st->LS, st->A), "ARKStepSetLinearSolver");
  CHECK(ARKStepSetJacFn(st->mem, ark_jac), "ARKStepSetJacFn");
  return 0;
}

static int ark_advance(void *state, double tout, double *t, double *y)
{
  ark_state *st = state;
  realtype tret = 0.0;
  const int rc = ARKStepEvolve(st->mem, tout, st->y, &tret, ARK_NORMAL);
  *t = tret;
  memcpy(y, N_VGetArrayPointer(st->y), (size_t)st->p->n * sizeof(double));
  return rc;
}

static void ark_stats(void *state, dyn_stats *s)
{
  ark_state *st = state;
  long v, fe = 0, fi = 0;
  realtype h = 0.0;
  memset(s, 0, sizeof *s);
  if (ARKStepGetNumSteps(st->mem, &v) == 0) s->steps = v;
  if (ARKStepGetNumRhsEvals(st->mem, &fe, &fi) == 0) s->rhs_evals = fe + fi;
  if (ARKStepGetNumJacEvals(st->mem, &v) == 0) s->jac_evals = v;
  if (ARKStepGetNumNonlinSolvIters(st->mem, &v) == 0) s->newton_iters = v;
  if (ARKStepGetNumNonlinSolvConvFails(st->mem, &v) == 0) s->nonlin_conv_fails = v;
  if (ARKStepGetNumErrTestFails(st->mem, &v) == 0) s->err_test_fails = v;
  if (ARKStepGetLastStep(st->mem, &h) == 0) s->last_step = h;
}

static void ark_flag_name(int rc, char *buf, size_t len)
{
  char *name = ARKStepGetReturnFlagName(rc);
  snprintf(buf, len, "%s", name ? name : "?");
  free(name);
}

const dyn_integrator_type dyn_arkode = {
  "arkode",
  "ARKODE ARKStep: implicit SDIRK (default order 4), adaptive steps, Newton, SUNLinSol_KLU; "
  "rotary-inertia ODE",
  1, ark_create, ark_advance, ark_stats, ark_flag_name, ark_destroy
};
