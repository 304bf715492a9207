/*
 * static_solve.c -- the KINSOL driver for static equilibrium.
 *
 * Scaling: residual rows are divided by a reference force (translations) or
 * that force times the mean element length (rotations); the state by the
 * element length (translations) or 1 (rotations), so that KINSOL's scaled
 * norms compare like with like.  Convergence is judged on the scaled
 * residual in the max norm.
 */
#include "static_solve.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "../core/so3.h"
#include "../system/jacobian_check.h"

struct static_solver {
  gallop_system *sys;
  static_options opt;
  gallop_params p;
  SUNContext ctx;
  void *kmem;
  N_Vector u, fscale, uscale;
  SUNMatrix J;
  SUNLinearSolver LS;
  double *Kval;
  double *r;
  long jac_evals;
  char last_error[256];
};

void static_options_default(static_options *o)
{
  o->steps = 1;
  o->max_iters = 60;
  o->ftol = 1e-9;
  o->max_bisections = 10;
  o->rebase = 1;
}

void static_scales(const gallop_system *s, double W, double *fscale, double *uscale)
{
  const gallop_model *m = s->model;
  const double L = system_length_scale(s);
  double f = 0.0;
  for (int i = 0; i < s->nnodes; i++) {
    const double g = s->node_mass[i] * vec3_norm(m->gravity);
    if (g > f) f = g;
  }
  for (int l = 0; l < m->nloads; l++) {
    const double *F = m->loads[l].force, *M = m->loads[l].moment;
    const double a = sqrt(F[0] * F[0] + F[1] * F[1] + F[2] * F[2]);
    const double b = sqrt(M[0] * M[0] + M[1] * M[1] + M[2] * M[2]) / L;
    if (a > f) f = a;
    if (b > f) f = b;
  }
  if (m->has_aero) {
    const double fa = 0.5 * m->rho * m->D * W * W * L;
    if (fa > f) f = fa;
  }
  if (f < 1e-6 * m->EA) f = 1e-6 * m->EA;   /* unloaded: the stiffness sets the scale */
  for (int i = 0; i < s->nq; i++) {
    const int t = system_is_translation(s, i);
    fscale[i] = t ? 1.0 / f : 1.0 / (f * L);
    uscale[i] = t ? 1.0 / L : 1.0;
  }
}

static int kin_residual(N_Vector u, N_Vector f, void *data)
{
  static_solver *ss = data;
  const int rc = system_forces(ss->sys, N_VGetArrayPointer(u), NULL, ss->p,
                               N_VGetArrayPointer(f), NULL, NULL, NULL);
  return rc ? 1 : 0;   /* > 0: recoverable, KINSOL backtracks */
}

static int kin_jacobian(N_Vector u, N_Vector fu, SUNMatrix J, void *data, N_Vector t1, N_Vector t2)
{
  (void)fu; (void)t1; (void)t2;
  static_solver *ss = data;
  gallop_system *s = ss->sys;
  const int rc = system_forces(s, N_VGetArrayPointer(u), NULL, ss->p, ss->r, ss->Kval, NULL, NULL);
  if (rc) return 1;
  memcpy(SUNSparseMatrix_IndexPointers(J), s->colptr, ((size_t)s->nq + 1) * sizeof(sunindextype));
  memcpy(SUNSparseMatrix_IndexValues(J), s->rowind, (size_t)s->nnz * sizeof(sunindextype));
  memcpy(SUNSparseMatrix_Data(J), ss->Kval, (size_t)s->nnz * sizeof(double));
  ss->jac_evals++;
  return 0;
}

/* KINSOL's own error messages are kept for the failure report, not printed. */
static void kin_error_handler(int code, const char *module, const char *function, char *msg, void *data)
{
  (void)code; (void)module;
  static_solver *ss = data;
  snprintf(ss->last_error, sizeof ss->last_error, "%s: %s", function, msg);
}

static_solver *static_solver_create(gallop_system *s, const static_options *o, char *err, size_t errlen)
{
  static_solver *ss = calloc(1, sizeof *ss);
  if (!ss) { snprintf(err, errlen, "out of memory"); return NULL; }
  ss->sys = s;
  ss->opt = *o;
  const sunindextype n = s->nq;
  ss->Kval = malloc((size_t)s->nnz * sizeof *ss->Kval);
  ss->r = malloc((size_t)n * sizeof *ss->r);
  if (!ss->Kval || !ss->r || SUNContext_Create(NULL, &ss->ctx)) goto fail;
  ss->u = N_VNew_Serial(n, ss->ctx);
  ss->fscale = N_VNew_Serial(n, ss->ctx);
  ss->uscale = N_VNew_Serial(n, ss->ctx);
  ss->J = SUNSparseMatrix(n, n, s->nnz, CSC_MAT, ss->ctx);
  if (!ss->u || !ss->fscale || !ss->uscale || !ss->J) goto fail;
  ss->LS = SUNLinSol_KLU(ss->u, ss->J, ss->ctx);
  ss->kmem = KINCreate(ss->ctx);
  if (!ss->LS || !ss->kmem) goto fail;
  N_VConst(0.0, ss->u);
  if (KINInit(ss->kmem, kin_residual, ss->u) != KIN_SUCCESS) goto fail;
  if (KINSetUserData(ss->kmem, ss) != KIN_SUCCESS) goto fail;
  if (KINSetErrHandlerFn(ss->kmem, kin_error_handler, ss) != KIN_SUCCESS) goto fail;
  if (KINSetLinearSolver(ss->kmem, ss->LS, ss->J) != KINLS_SUCCESS) goto fail;
  if (KINSetJacFn(ss->kmem, kin_jacobian) != KINLS_SUCCESS) goto fail;
  if (KINSetMaxSetupCalls(ss->kmem, 1) != KIN_SUCCESS) goto fail;      /* full Newton */
  if (KINSetNumMaxIters(ss->kmem, o->max_iters) != KIN_SUCCESS) goto fail;
  if (KINSetFuncNormTol(ss->kmem, o->ftol) != KIN_SUCCESS) goto fail;
  if (KINSetScaledStepTol(ss->kmem, 1e-15) != KIN_SUCCESS) goto fail;
  if (KINSetPrintLevel(ss->kmem, 0) != KIN_SUCCESS) goto fail;
  return ss;
fail:
  snprintf(err, errlen, "KINSOL: could not set up the static solver (SUNDIALS or KLU initialisation failed)");
  static_solver_free(ss);
  return NULL;
}

void static_solver_free(static_solver *ss)
{
  if (!ss) return;
  if (ss->kmem) KINFree(&ss->kmem);
  if (ss->LS) SUNLinSolFree(ss->LS);
  if (ss->J) SUNMatDestroy(ss->J);
  if (ss->u) N_VDestroy(ss->u);
  if (ss->fscale) N_VDestroy(ss->fscale);
  if (ss->uscale) N_VDestroy(ss->uscale);
  if (ss->ctx) SUNContext_Free(&ss->ctx);
  free(ss->Kval);
  free(ss->r);
  free(ss);
}

/* Scaled max-norm of the residual at q, or +inf if it cannot be evaluated. */
static double scaled_residual(static_solver *ss, const double *q)
{
  gallop_system *s = ss->sys;
  if (system_forces(s, q, NULL, ss->p, ss->r, NULL, NULL, NULL)) return INFINITY;
  const double *fs = N_VGetArrayPointer(ss->fscale);
  double m = 0.0;
  for (int i = 0; i < s->nq; i++) m = fmax(m, fabs(ss->r[i] * fs[i]));
  return m;
}

int static_solver_solve(static_solver *ss, double *q, gallop_params p, static_result *res)
{
  gallop_system *s = ss->sys;
  const size_t bytes = (size_t)s->nq * sizeof *q;
  ss->p = p;
  ss->last_error[0] = '\0';
  static_scales(s, p.W, N_VGetArrayPointer(ss->fscale), N_VGetArrayPointer(ss->uscale));
  memcpy(N_VGetArrayPointer(ss->u), q, bytes);
  const long jac0 = ss->jac_evals;
  const int flag = KINSol(ss->kmem, ss->u, KIN_LINESEARCH, ss->uscale, ss->fscale);
  long nni = 0;
  KINGetNumNonlinSolvIters(ss->kmem, &nni);
  res->newton_iters += nni;
  res->jac_evals += ss->jac_evals - jac0;
  res->solves++;
  res->kin_flag = flag;
  res->W = p.W;
  const double fn = scaled_residual(ss, N_VGetArrayPointer(ss->u));
  res->fnorm = fn;
  /* KINSOL may stop on a tiny step at a point that does satisfy the
   * tolerance (round-off floor); the residual decides. */
  if (flag >= 0 && fn <= 10.0 * ss->opt.ftol) {
    memcpy(q, N_VGetArrayPointer(ss->u), bytes);
    return 0;
  }
  char *name = KINGetReturnFlagName(flag);
  snprintf(res->message, sizeof res->message,
           "KINSOL failed at W = %g m/s, load factor %g: %s (%d) after %ld Newton iterations, "
           "scaled residual %.3g%s%s",
           p.W, p.lambda, name, flag, nni, fn, ss->last_error[0] ? "; " : "", ss->last_error);
  free(name);
  return 1;
}

int static_solve(gallop_system *s, double *q, double W, const static_options *o, static_result *res)
{
  char err[256];
  memset(res, 0, sizeof *res);
  res->W = W;
  static_solver *ss = static_solver_create(s, o, err, sizeof err);
  if (!ss) { snprintf(res->message, sizeof res->message, "%s", err); return 1; }
  double *q0 = malloc((size_t)s->nq * sizeof *q0);
  if (!q0) { static_solver_free(ss); snprintf(res->message, sizeof res->message, "out of memory"); return 1; }

  const int steps = o->steps > 0 ? o->steps : 1;
  double lambda = 0.0, dl = 1.0 / steps;
  int halvings = 0, rc = 0;
  while (lambda < 1.0 - 1e-12) {
    const double target = fmin(1.0, lambda + dl);
    memcpy(q0, q, (size_t)s->nq * sizeof *q0);
    gallop_params p = { W, target };
    if (static_solver_solve(ss, q, p, res) == 0) {
      lambda = target;
      res->lambda = lambda;
      if (o->rebase) system_rebase(s, q);
      continue;
    }
    memcpy(q, q0, (size_t)s->nq * sizeof *q0);
    if (++halvings > o->max_bisections) { rc = 1; break; }
    dl *= 0.5;
  }
  res->converged = rc == 0;
  if (rc == 0) res->message[0] = '\0';
  free(q0);
  static_solver_free(ss);
  return rc;
}
