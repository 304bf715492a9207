/*
 * dyn_cvode.c -- the CVODE back-end of dynamics.h.
 *
 * Problem: the rotary-inertia ODE z' = f(z) of ode_rotary.h (CVODE cannot
 * integrate the DAE of massless rotations).  Method: variable-order BDF
 * (orders 1-5) with stability limit detection (BDF orders 3-5 are not
 * A-stable near the imaginary axis, where the cable's modes sit), Newton
 * iteration, SUNLinSol_KLU on the fixed CSC pattern with the analytic
 * Jacobian df/dz = ode_rotary_jacobian; CVODE forms I - gamma J itself.
 */
#include "dynamics.h"
#include "../core/nvector_fast.h"

#include <cvode/cvode.h>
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
} cv_state;

static int cv_rhs(realtype t, N_Vector yy, N_Vector ff, void *user_data)
{
  (void)t;
  return dyn_ode_rhs(((cv_state *)user_data)->p, yy, ff);
}

static int cv_jac(realtype t, N_Vector yy, N_Vector fy, SUNMatrix JJ, void *user_data,
                  N_Vector t1, N_Vector t2, N_Vector t3)
{
  (void)t; (void)fy; (void)t1; (void)t2; (void)t3;
  return dyn_ode_jacobian(((cv_state *)user_data)->p, yy, JJ);
}

static void cv_destroy(void *state)
{
  cv_state *st = state;
  if (!st) return;
  if (st->mem) CVodeFree(&st->mem);
  if (st->LS) SUNLinSolFree(st->LS);
  if (st->A) SUNMatDestroy(st->A);
  if (st->y) N_VDestroy(st->y);
  if (st->ctx) SUNContext_Free(&st->ctx);
  free(st);
}

#define CHECK(call, what) do { rc = (call); if (rc < 0) { \
    snprintf(err, errlen, "CVODE: %s returned %d", what, rc); return rc; } } while (0)

static int cv_create(void **state, dyn_problem *p, const dyn_options *o, char *err, size_t errlen)
{
  cv_state *st = calloc(1, sizeof *st);
  int rc;
  *state = st;
  if (!st) { snprintf(err, errlen, "CVODE: out of memory"); return -1; }
  st->p = p;
  CHECK(SUNContext_Create(NULL, &st->ctx), "SUNContext_Create");
  st->y = nvector_fast_new(p->n, st->ctx);
  if (!st->y) { snprintf(err, errlen, "CVODE: N_VNew_Serial failed"); return -1; }
  memcpy(N_VGetArrayPointer(st->y), p->y0, (size_t)p->n * sizeof(double));
  st->mem = CVodeCreate(CV_BDF, st->ctx);
  if (!st->mem) { snprintf(err, errlen, "CVODE: CVodeCreate failed"); return -1; }
  CHECK(CVodeInit(st->mem, cv_rhs, 0.0, st->y), "CVodeInit");
  CHECK(CVodeSStolerances(st->mem, o->rtol, o->atol), "CVodeSStolerances");
  CHECK(CVodeSetUserData(st->mem, st), "CVodeSetUserData");
  CHECK(CVodeSetMaxNumSteps(st->mem, o->max_steps), "CVodeSetMaxNumSteps");
  CHECK(CVodeSetStabLimDet(st->mem, SUNTRUE), "CVodeSetStabLimDet");
  if (o->max_step > 0.0) CHECK(CVodeSetMaxStep(st->mem, o->max_step), "CVodeSetMaxStep");
  if (o->max_order > 0) CHECK(CVodeSetMaxOrd(st->mem, o->max_order), "CVodeSetMaxOrd");
  st->A = SUNSparseMatrix(p->n, p->n, p->ode->nnz, CSC_MAT, st->ctx);
  if (!st->A) { snprintf(err, errlen, "CVODE: SUNSparseMatrix failed"); return -1; }
  st->LS = SUNLinSol_KLU(st->y, st->A, st->ctx);
  if (!st->LS) { snprintf(err, errlen, "CVODE: SUNLinSol_KLU failed"); return -1; }
  CHECK(CVodeSetLinearSolver(st->mem, st->LS, st->A), "CVodeSetLinearSolver");
  CHECK(CVodeSetJacFn(st->mem, cv_jac), "CVodeSetJacFn");
  return 0;
}

static int cv_advance(void *state, double tout, double *t, double *y)
{
  cv_state *st = state;
  realtype tret = 0.0;
  const int rc = CVode(st->mem, tout, st->y, &tret, CV_NORMAL);
  *t = tret;
  memcpy(y, N_VGetArrayPointer(st->y), (size_t)st->p->n * sizeof(double));
  return rc;
}

static void cv_stats(void *state, dyn_stats *s)
{
  cv_state *st = state;
  long v;
  realtype h = 0.0;
  memset(s, 0, sizeof *s);
  if (CVodeGetNumSteps(st->mem, &v) == 0) s->steps = v;
  if (CVodeGetNumRhsEvals(st->mem, &v) == 0) s->rhs_evals = v;
  if (CVodeGetNumJacEvals(st->mem, &v) == 0) s->jac_evals = v;
  if (CVodeGetNumNonlinSolvIters(st->mem, &v) == 0) s->newton_iters = v;
  if (CVodeGetNumNonlinSolvConvFails(st->mem, &v) == 0) s->nonlin_conv_fails = v;
  if (CVodeGetNumErrTestFails(st->mem, &v) == 0) s->err_test_fails = v;
  if (CVodeGetLastStep(st->mem, &h) == 0) s->last_step = h;
}

static void cv_flag_name(int rc, char *buf, size_t len)
{
  char *name = CVodeGetReturnFlagName(rc);
  snprintf(buf, len, "%s", name ? name : "?");
  free(name);
}

const dyn_integrator_type dyn_cvode = {
  "cvode",
  "CVODE: variable-order BDF (1-5) with stability limit detection, Newton, SUNLinSol_KLU; "
  "rotary-inertia ODE",
  1, cv_create, cv_advance, cv_stats, cv_flag_name, cv_destroy
};
