/*
 * orbit_shoot.c -- single shooting for periodic orbits, the flow map and
 * its IDAS forward sensitivities (see orbit_shoot.h).
 *
 * Every flow is a fresh IDAS run (KLU on the DAE pattern, the analytic
 * Jacobian of dae.h) from a consistent start, stopped exactly at T
 * (IDASetStopTime).  The sensitivity residual is analytic,
 *   r_j = A s_j + B s_j'  (+ dR/dW for the parameter sensitivity),
 * with A and B assembled once per call for all the sensitivities.
 */
#include "orbit_shoot.h"

#include <idas/idas.h>
#include <math.h>
#include <nvector/nvector_serial.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>
#include <time.h>

#include "../core/nvector_fast.h"
#include "cable_measures.h"
#include "newton_kinsol.h"
#include "orbit_krylov.h"

void orbit_options_default(orbit_options *o)
{
  o->rtol = 1e-9;
  o->atol = 1e-11;
  o->ftol = 1e-6;
  o->max_iters = 30;
  o->samples = 512;
  o->t_max = 3000.0;
  o->sens_errcon = 0;
  o->newton = ORBIT_NEWTON_DENSE;   /* sol.M for every caller; gallop orbit: auto */
  o->settle_tol = 0.0;
  o->jac_tol = 100.0;
}

orbit_ctx *orbit_create(gallop_model *m, const orbit_options *o, char *err, size_t errlen)
{
  orbit_ctx *c = calloc(1, sizeof *c);
  if (!c) { snprintf(err, errlen, "orbit: out of memory"); return NULL; }
  c->o = *o;
  sweep_options so;
  sweep_options_default(&so);
  so.t_max = o->t_max;
  if (o->settle_tol > 0.0) so.tol = o->settle_tol;
  c->sw = sweep_create(m, &so, err, errlen);
  if (!c->sw) { free(c); return NULL; }
  c->sc = sweep_stability(c->sw);
  c->s = c->sc->s;
  c->d = c->sc->d;
  c->n = c->d->n;
  c->W = c->sc->W;
  c->id = malloc((size_t)c->n * sizeof *c->id);
  c->yalg = calloc((size_t)c->n, sizeof *c->yalg);
  c->didx = malloc((size_t)c->n * sizeof *c->didx);
  c->A = malloc((size_t)c->d->nnz * sizeof *c->A);
  c->B = malloc((size_t)c->d->nnz * sizeof *c->B);
  c->FW = malloc((size_t)c->n * sizeof *c->FW);
  if (!c->id || !c->yalg || !c->didx || !c->A || !c->B || !c->FW) {
    snprintf(err, errlen, "orbit: out of memory");
    orbit_free(c);
    return NULL;
  }
  dae_state_from_static(c->d, c->sc->q, c->yalg);
  dae_variable_ids(c->d, c->yalg, c->W, c->id);
  for (int i = 0; i < c->n; i++)
    if (c->id[i] == 1.0) c->didx[c->nd++] = i;
  c->scale = malloc((size_t)c->nd * sizeof *c->scale);
  if (!c->scale) { snprintf(err, errlen, "orbit: out of memory"); orbit_free(c); return NULL; }
  for (int k = 0; k < c->nd; k++) c->scale[k] = 1.0;
  return c;
}

void orbit_free(orbit_ctx *c)
{
  if (!c) return;
  sweep_free(c->sw);
  free(c->id); free(c->yalg); free(c->didx); free(c->scale);
  free(c->A); free(c->B); free(c->FW);
  free(c);
}

int orbit_move_to(orbit_ctx *c, double W, char *err, size_t errlen)
{
  if (stability_move_to(c->sc, W)) {
    snprintf(err, errlen, "static equilibrium at W = %g m/s: %s", W, c->sc->err);
    return 1;
  }
  c->W = W;
  return 0;
}

void orbit_section(const orbit_ctx *c, const double *y, double *x)
{
  for (int k = 0; k < c->nd; k++) x[k] = y[c->didx[k]];
}

static void full_state(const orbit_ctx *c, const double *x, double *y)
{
  memcpy(y, c->yalg, (size_t)c->n * sizeof *y);
  for (int k = 0; k < c->nd; k++) y[c->didx[k]] = x[k];
}

void orbit_set_scales(orbit_ctx *c, const double *ys, int nsamp)
{
  const gallop_system *s = c->s;
  double kind[3] = { 0.0, 0.0, 0.0 };   /* translation, rotation, velocity */
  for (int j = 0; j < nsamp; j++)
    for (int k = 0; k < c->nd; k++) {
      const int i = c->didx[k];
      const int t = i >= s->nq ? 2 : s->is_trans[i] ? 0 : 1;
      const double eq = i < s->nq ? c->sc->q[i] : 0.0;
      kind[t] = fmax(kind[t], fabs(ys[(size_t)j * c->n + i] - eq));
    }
  const double big = fmax(kind[0], fmax(kind[1], kind[2]));
  for (int t = 0; t < 3; t++) kind[t] = fmax(kind[t], 1e-9 * big + 1e-300);
  for (int k = 0; k < c->nd; k++) {
    const int i = c->didx[k];
    c->scale[k] = kind[i >= s->nq ? 2 : s->is_trans[i] ? 0 : 1];
  }
}

/* ---- the flow map and its sensitivities ------------------------------------- */

typedef struct {
  orbit_ctx *c;
  double W;
  int nsx;                  /* sensitivities with respect to x0 (the rest: W) */
  int rc;                   /* last assembly code                               */
  char msg[256];            /* IDAS's last error message                        */
  int cached;               /* c->A, B (, FW) hold the Jacobians at (yc, ypc)    */
  double *yc, *ypc;         /* n each                                           */
} flow_data;

static int flow_res(realtype t, N_Vector yy, N_Vector yp, N_Vector rr, void *ud)
{
  (void)t;
  flow_data *f = ud;
  const int rc = dae_residual(f->c->d, N_VGetArrayPointer(yy), N_VGetArrayPointer(yp), f->W,
                              N_VGetArrayPointer(rr));
  if (rc) f->rc = rc;
  return rc ? 1 : 0;
}

static int flow_jac(realtype t, realtype cj, N_Vector yy, N_Vector yp, N_Vector rr, SUNMatrix JJ,
                    void *ud, N_Vector t1, N_Vector t2, N_Vector t3)
{
  (void)t; (void)rr; (void)t1; (void)t2; (void)t3;
  flow_data *f = ud;
  gallop_dae *d = f->c->d;
  memcpy(SUNSparseMatrix_IndexPointers(JJ), d->colptr, ((size_t)d->n + 1) * sizeof(sunindextype));
  memcpy(SUNSparseMatrix_IndexValues(JJ), d->rowind, (size_t)d->nnz * sizeof(sunindextype));
  const int rc = dae_jacobian(d, N_VGetArrayPointer(yy), N_VGetArrayPointer(yp), f->W, cj,
                              SUNSparseMatrix_Data(JJ));
  if (rc) f->rc = rc;
  return rc ? 1 : 0;
}

/* r_j = A s_j + B s_j' (+ dR/dW for j >= nsx). */
static int flow_res_sens(int Ns, realtype t, N_Vector yy, N_Vector yp, N_Vector rr, N_Vector *yS,
                         N_Vector *ypS, N_Vector *rS, void *ud, N_Vector t1, N_Vector t2, N_Vector t3)
{
  (void)t; (void)rr; (void)t1; (void)t2; (void)t3;
  flow_data *f = ud;
  orbit_ctx *c = f->c;
  gallop_dae *d = c->d;
  const double *y = N_VGetArrayPointer(yy), *ypd = N_VGetArrayPointer(yp);
  /* the staggered corrector calls this several times per step at the same
   * state: the assembly, not the sparse products, is the cost of a few
   * sensitivities (the Krylov products), so it is done once per state */
  const size_t bytes = (size_t)d->n * sizeof *y;
  if (!(f->cached && !memcmp(y, f->yc, bytes) && !memcmp(ypd, f->ypc, bytes))) {
    f->cached = 0;
    int rc = dae_jacobians(d, y, ypd, f->W, NULL, c->A, c->B);
    if (!rc && Ns > f->nsx) rc = dae_dW(d, y, ypd, f->W, c->FW);
    if (rc) { f->rc = rc; return 1; }
    if (f->yc) {
      memcpy(f->yc, y, bytes);
      memcpy(f->ypc, ypd, bytes);
      f->cached = 1;
    }
  }
  for (int j = 0; j < Ns; j++) {
    const double *s = N_VGetArrayPointer(yS[j]), *sp = N_VGetArrayPointer(ypS[j]);
    double *r = N_VGetArrayPointer(rS[j]);
    if (j >= f->nsx) memcpy(r, c->FW, (size_t)d->n * sizeof *r);
    else memset(r, 0, (size_t)d->n * sizeof *r);
    for (int col = 0; col < d->n; col++) {
      const double a = s[col], b = sp[col];
      if (a == 0.0 && b == 0.0) continue;
      for (sunindextype p = d->colptr[col]; p < d->colptr[col + 1]; p++)
        r[d->rowind[p]] += c->A[p] * a + c->B[p] * b;
    }
  }
  return 0;
}

/* IDAS's messages go into the failure report, not to stderr. */
static void flow_err(int code, const char *module, const char *function, char *msg, void *ud)
{
  (void)code; (void)module;
  flow_data *f = ud;
  snprintf(f->msg, sizeof f->msg, "%s: %s", function, msg);
}

extern void dgesv_(const int *n, const int *nrhs, double *a, const int *lda, int *ipiv, double *b,
                   const int *ldb, int *info);

/* Consistent sensitivity starts at a consistent (y, yp): s_j = e_j on the
 * differential unknowns; the algebraic parts of s_j and the differential
 * parts of s_j' from A s + B s' (+ dR/dW) = 0, i.e. the dense system whose
 * columns are A's for the algebraic variables and B's for the differential
 * ones (index 1: nonsingular), all right-hand sides at once (LAPACK dgesv).
 * IDACalcIC's own sensitivity correction fails on S1 (line search). */
static int sens_start(orbit_ctx *c, flow_data *fd, const double *y, const double *yp, int Ns, const double *V,
                      N_Vector *yS, N_Vector *ypS)
{
  gallop_dae *d = c->d;
  const int n = c->n;
  double *G = calloc((size_t)n * n, sizeof *G), *R = calloc((size_t)n * Ns, sizeof *R);
  int *ipiv = malloc((size_t)n * sizeof *ipiv), info = 0, status = 1;
  if (!G || !R || !ipiv) { snprintf(fd->msg, sizeof fd->msg, "out of memory"); goto done; }
  int rc = dae_jacobians(d, y, yp, fd->W, NULL, c->A, c->B);
  if (!rc && Ns > fd->nsx) rc = dae_dW(d, y, yp, fd->W, c->FW);
  if (rc) { snprintf(fd->msg, sizeof fd->msg, "assembly code %d", rc); goto done; }
  for (int col = 0; col < n; col++) {
    const double *src = c->id[col] == 1.0 ? c->B : c->A;
    for (sunindextype p = d->colptr[col]; p < d->colptr[col + 1]; p++) G[(size_t)col * n + d->rowind[p]] = src[p];
  }
  for (int j = 0; j < Ns; j++) {
    double *r = R + (size_t)j * n;
    if (j < fd->nsx && !V) {
      const int col = c->didx[j];
      for (sunindextype p = d->colptr[col]; p < d->colptr[col + 1]; p++) r[d->rowind[p]] = -c->A[p];
    } else if (j < fd->nsx)   /* s(0) = V e_j on the differential unknowns */
      for (int k = 0; k < c->nd; k++) {
        const int col = c->didx[k];
        const double v = V[(size_t)j * c->nd + k];
        if (v != 0.0)
          for (sunindextype p = d->colptr[col]; p < d->colptr[col + 1]; p++) r[d->rowind[p]] -= c->A[p] * v;
      }
    else
      for (int i = 0; i < n; i++) r[i] = -c->FW[i];
  }
  dgesv_(&n, &Ns, G, &n, ipiv, R, &n, &info);
  if (info) { snprintf(fd->msg, sizeof fd->msg, "LAPACK dgesv INFO = %d", info); goto done; }
  for (int j = 0; j < Ns; j++) {
    double *sy = N_VGetArrayPointer(yS[j]), *sp = N_VGetArrayPointer(ypS[j]);
    const double *z = R + (size_t)j * n;
    for (int i = 0; i < n; i++) {
      if (c->id[i] == 1.0) { sp[i] = z[i]; sy[i] = (j < fd->nsx && !V && i == c->didx[j]) ? 1.0 : 0.0; }
      else { sy[i] = z[i]; sp[i] = 0.0; }
    }
    if (j < fd->nsx && V)
      for (int k = 0; k < c->nd; k++) sy[c->didx[k]] = V[(size_t)j * c->nd + k];
  }
  status = 0;
done:
  free(G); free(R); free(ipiv);
  return status;
}

static void flag_text(int rc, char *buf, size_t len)
{
  char *name = IDAGetReturnFlagName(rc);
  snprintf(buf, len, "%s", name ? name : "?");
  free(name);
}

/* The flow with nv sensitivities s_j(0) = V e_j (V NULL: the unit vectors,
 * nv = nd), their ends into MV (nd x nv), plus d phi / d W into xW; IDAS's
 * tolerances are tolf times c's. */
static int flow_sens(orbit_ctx *c, const double *x0, double T, double W, double *xT, double *fT, double *f0,
                     int nv, const double *V, double *MV, double *xW, double tolf, char *err, size_t errlen)
{
  const double rtol = tolf * c->o.rtol, atol = tolf * c->o.atol;
  const double w0 = dyn_clock(), cpu0 = (double)clock() / CLOCKS_PER_SEC;
  const int n = c->n, nd = c->nd;
  const int Ns = MV ? nv + (xW ? 1 : 0) : 0;
  flow_data fd = { c, W, nv, 0, "", 0, NULL, NULL };
  SUNContext ctx = NULL;
  void *mem = NULL;
  N_Vector y = NULL, yp = NULL, id = NULL, *yS = NULL, *ypS = NULL;
  SUNMatrix J = NULL;
  SUNLinearSolver LS = NULL;
  double *atolS = NULL;
  int rc = -1, status = 1;
  const char *what = "set-up";
  if (!(T > 0.0)) { snprintf(err, errlen, "orbit: period %g s is not positive", T); return 1; }
  if (SUNContext_Create(NULL, &ctx)) goto fail;
  y = nvector_fast_new(n, ctx);
  yp = nvector_fast_new(n, ctx);
  id = nvector_fast_new(n, ctx);
  J = SUNSparseMatrix(n, n, c->d->nnz, CSC_MAT, ctx);
  if (!y || !yp || !id || !J) goto fail;
  full_state(c, x0, N_VGetArrayPointer(y));
  N_VConst(0.0, yp);
  memcpy(N_VGetArrayPointer(id), c->id, (size_t)n * sizeof(double));
  LS = SUNLinSol_KLU(y, J, ctx);
  mem = IDACreate(ctx);
  if (!LS || !mem) goto fail;
#define STEP(call, name) do { what = name; if ((rc = (call)) < 0) goto fail; } while (0)
  STEP(IDAInit(mem, flow_res, 0.0, y, yp), "IDAInit");
  STEP(IDASStolerances(mem, rtol, atol), "IDASStolerances");
  STEP(IDASetUserData(mem, &fd), "IDASetUserData");
  STEP(IDASetErrHandlerFn(mem, flow_err, &fd), "IDASetErrHandlerFn");
  STEP(IDASetId(mem, id), "IDASetId");
  STEP(IDASetMaxNumSteps(mem, 1000000), "IDASetMaxNumSteps");
  STEP(IDASetStopTime(mem, T), "IDASetStopTime");
  STEP(IDASetLinearSolver(mem, LS, J), "IDASetLinearSolver");
  STEP(IDASetJacFn(mem, flow_jac), "IDASetJacFn");
  /* the state's consistent start first, then (below) the sensitivities'
   * from a consistent state: one Newton problem at a time */
  STEP(IDACalcIC(mem, IDA_YA_YDP_INIT, 1e-2 * T), "IDACalcIC");
  STEP(IDAGetConsistentIC(mem, y, yp), "IDAGetConsistentIC");
  if (Ns > 0) {
    yS = N_VCloneVectorArray(Ns, y);
    ypS = N_VCloneVectorArray(Ns, y);
    atolS = malloc((size_t)Ns * sizeof *atolS);
    if (!yS || !ypS || !atolS) goto fail;
    for (int j = 0; j < Ns; j++) {
      N_VConst(0.0, yS[j]);
      N_VConst(0.0, ypS[j]);
      /* s_j is y's change per unit of x_j: its absolute tolerance is the
       * state's over the size of x_j's kind; a direction v's, the state's
       * times its largest scaled entry max_k |v_k| / scale_k */
      atolS[j] = atol;
      if (j < nv && !V) {
        N_VGetArrayPointer(yS[j])[c->didx[j]] = 1.0;
        atolS[j] = atol / c->scale[j];
      } else if (j < nv) {
        double big = 0.0;
        for (int k = 0; k < nd; k++) big = fmax(big, fabs(V[(size_t)j * nd + k]) / c->scale[k]);
        if (big > 0.0) atolS[j] = atol * big;
      }
    }
    STEP(IDASensInit(mem, Ns, IDA_STAGGERED, flow_res_sens, yS, ypS), "IDASensInit");
    STEP(IDASensSStolerances(mem, rtol, atolS), "IDASensSStolerances");
    STEP(IDASetSensErrCon(mem, c->o.sens_errcon ? SUNTRUE : SUNFALSE), "IDASetSensErrCon");
    what = "consistent sensitivity start";
    rc = 0;
    if (sens_start(c, &fd, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), Ns, V, yS, ypS)) goto fail;
    fd.yc = malloc(2 * (size_t)n * sizeof *fd.yc);   /* no cache without memory: assemble every call */
    fd.ypc = fd.yc ? fd.yc + n : NULL;
    STEP(IDAReInit(mem, 0.0, y, yp), "IDAReInit");
    STEP(IDASensReInit(mem, IDA_STAGGERED, yS, ypS), "IDASensReInit");
  }
  memcpy(c->yalg, N_VGetArrayPointer(y), (size_t)n * sizeof(double));
  if (f0)
    for (int k = 0; k < nd; k++) f0[k] = N_VGetArrayPointer(yp)[c->didx[k]];
  realtype tret = 0.0;
  what = "IDASolve";
  rc = IDASolve(mem, T, &tret, y, yp, IDA_NORMAL);
  if (rc < 0) goto fail;
  const double *yT = N_VGetArrayPointer(y), *ypT = N_VGetArrayPointer(yp);
  for (int k = 0; k < nd; k++) xT[k] = yT[c->didx[k]];
  if (fT)
    for (int k = 0; k < nd; k++) fT[k] = ypT[c->didx[k]];
  if (Ns > 0) {
    what = "IDAGetSens";
    if ((rc = IDAGetSens(mem, &tret, yS)) < 0) goto fail;
    for (int j = 0; j < nv; j++) {
      const double *s = N_VGetArrayPointer(yS[j]);
      for (int k = 0; k < nd; k++) MV[(size_t)j * nd + k] = s[c->didx[k]];
    }
    if (xW) {
      const double *s = N_VGetArrayPointer(yS[nv]);
      for (int k = 0; k < nd; k++) xW[k] = s[c->didx[k]];
    }
  }
  status = 0;
#undef STEP
fail:
  if (status) {
    char name[96] = "";
    if (rc < 0) flag_text(rc, name, sizeof name);
    realtype tcur = 0.0;
    if (mem) IDAGetCurrentTime(mem, &tcur);
    snprintf(err, errlen, "IDAS%s: %s failed at t = %.6g s of T = %.6g s (W = %g m/s)%s%s%s%s%s",
             Ns ? " (with sensitivities)" : "", what, (double)tcur, T, W, name[0] ? ": " : "", name,
             fd.msg[0] ? " -- " : "", fd.msg,
             fd.rc == 2 ? "; a nodal rotation reached |theta| > 0.9 pi" : fd.rc == 1 ? "; an element rotation near pi" : "");
  }
  if (mem) IDAFree(&mem);
  if (LS) SUNLinSolFree(LS);
  if (J) SUNMatDestroy(J);
  if (yS) N_VDestroyVectorArray(yS, Ns);
  if (ypS) N_VDestroyVectorArray(ypS, Ns);
  if (y) N_VDestroy(y);
  if (yp) N_VDestroy(yp);
  if (id) N_VDestroy(id);
  if (ctx) SUNContext_Free(&ctx);
  free(atolS);
  free(fd.yc);
  const double dt = dyn_clock() - w0, dcpu = (double)clock() / CLOCKS_PER_SEC - cpu0;
  if (Ns && V) { c->tm.directional += dt; c->tm.cpu_directional += dcpu; c->tm.dir_flows++; }
  else if (Ns) { c->tm.sensitivities += dt; c->tm.cpu_sensitivities += dcpu; c->tm.sens_flows++; }
  else { c->tm.integrate += dt; c->tm.cpu_integrate += dcpu; c->tm.flows++; }
  return status;
}

int orbit_flow(orbit_ctx *c, const double *x0, double T, double W, double *xT, double *fT,
               double *f0, double *M, double *xW, char *err, size_t errlen)
{
  return flow_sens(c, x0, T, W, xT, fT, f0, c->nd, NULL, M, xW, 1.0, err, errlen);
}

int orbit_flow_dirs(orbit_ctx *c, const double *x0, double T, double W, double *xT, double *fT, int nv,
                    const double *V, double *MV, char *err, size_t errlen)
{
  return flow_sens(c, x0, T, W, xT, fT, NULL, nv, V, MV, NULL, 1.0, err, errlen);
}

/* ---- Newton on (x0, T) or (x0, T, W) --------------------------------------- */

typedef struct {
  orbit_ctx *c;
  double W;                 /* fixed W (arc NULL)                               */
  const orbit_arclength *arc;
  const double *xref;
  double *w;                /* nd: phase weights f_ref / scale^2 / |f_ref / scale| */
  double *xT, *fT, *M, *xW;
  char err[512];
} shoot_data;

static double shoot_W(const shoot_data *sd, const double *u) { return sd->arc ? u[sd->c->nd + 1] : sd->W; }

static int shoot_G(const double *u, double *f, void *user)
{
  shoot_data *sd = user;
  orbit_ctx *c = sd->c;
  const int nd = c->nd;
  if (orbit_flow(c, u, u[nd], shoot_W(sd, u), sd->xT, NULL, NULL, NULL, NULL, sd->err, sizeof sd->err)) return 1;
  double g = 0.0;
  for (int k = 0; k < nd; k++) {
    f[k] = sd->xT[k] - u[k];
    g += sd->w[k] * (u[k] - sd->xref[k]);
  }
  f[nd] = g;
  if (sd->arc) {
    double h = 0.0;
    for (int k = 0; k < nd + 2; k++) h += sd->arc->tau[k] * sd->arc->D[k] * (u[k] - sd->arc->upred[k]);
    f[nd + 1] = h;
  }
  return 0;
}

/* The bordered shooting Jacobian J (N x N column-major, N = nd + 1, or
 * nd + 2 with arc): [M - I, x'(T) (, dphi/dW); w^T, 0 (, 0) (; (tau D)^T)].
 * Newton's matrix and, at a solution, the branch's tangent system. */
static void shoot_jacobian(int nd, const double *M, const double *w, const double *fT, const double *xW,
                           const orbit_arclength *arc, double *J)
{
  const int N = nd + (arc ? 2 : 1);
  memset(J, 0, (size_t)N * N * sizeof *J);
  for (int j = 0; j < nd; j++) {
    for (int i = 0; i < nd; i++) J[(size_t)j * N + i] = M[(size_t)j * nd + i] - (i == j);
    J[(size_t)j * N + nd] = w[j];
  }
  for (int i = 0; i < nd; i++) J[(size_t)nd * N + i] = fT[i];
  if (arc) {
    for (int i = 0; i < nd; i++) J[(size_t)(nd + 1) * N + i] = xW[i];
    for (int j = 0; j < N; j++) J[(size_t)j * N + nd + 1] = arc->tau[j] * arc->D[j];
  }
}

static int shoot_J(const double *u, double *J, void *user)
{
  shoot_data *sd = user;
  orbit_ctx *c = sd->c;
  const int nd = c->nd;
  /* at jac_tol times the tolerances: the Jacobian's error only slows Newton
   * (the residual's flows and the monodromy at the solution keep them) */
  if (flow_sens(c, u, u[nd], shoot_W(sd, u), sd->xT, sd->fT, NULL, nd, NULL, sd->M, sd->arc ? sd->xW : NULL,
                c->o.jac_tol, sd->err, sizeof sd->err))
    return 1;
  shoot_jacobian(nd, sd->M, sd->w, sd->fT, sd->xW, sd->arc, J);
  return 0;
}

void orbit_solution_free(orbit_solution *s)
{
  free(s->x);
  free(s->M);
  free(s->tangent);
  s->x = s->M = s->tangent = NULL;
}

int orbit_dense_pattern(int N, sunindextype **colptr, sunindextype **rowind)
{
  *colptr = malloc(((size_t)N + 1) * sizeof **colptr);
  *rowind = malloc((size_t)N * N * sizeof **rowind);
  if (!*colptr || !*rowind) { free(*colptr); free(*rowind); return 1; }
  for (int j = 0; j <= N; j++) (*colptr)[j] = (sunindextype)j * N;
  for (int j = 0; j < N; j++)
    for (int i = 0; i < N; i++) (*rowind)[(size_t)j * N + i] = i;
  return 0;
}

int orbit_phase_weights(orbit_ctx *c, const double *x, double T, double W, double *w, char *why, size_t len)
{
  const int nd = c->nd;
  double *xT = malloc((size_t)nd * sizeof *xT), *f = malloc((size_t)nd * sizeof *f);
  int status = 1;
  if (!xT || !f) { snprintf(why, len, "orbit: out of memory"); goto done; }
  if (orbit_flow(c, x, 1e-6 * T, W, xT, NULL, f, NULL, NULL, why, len)) goto done;
  /* on the translations and velocities only: differential rotations relax
   * at ~1/b, so off the orbit their rates would dominate f_ref and tilt the
   * section until it nearly contains the orbit's own flow direction */
  double nrm = 0.0;
  for (int k = 0; k < nd; k++) {
    const int i = c->didx[k];
    if (i < c->s->nq && !c->s->is_trans[i]) f[k] = 0.0;
    nrm += pow(f[k] / c->scale[k], 2);
  }
  nrm = sqrt(nrm);
  if (!(nrm > 0.0)) { snprintf(why, len, "orbit: the start is an equilibrium (no flow)"); goto done; }
  for (int k = 0; k < nd; k++) w[k] = f[k] / (c->scale[k] * c->scale[k] * nrm);
  status = 0;
done:
  free(xT);
  free(f);
  return status;
}

int orbit_is_equilibrium(const orbit_ctx *c, double W, const double *xs, const double *x0, char *why, size_t len)
{
  double dev = 0.0, dev0 = 0.0;
  for (int k = 0; k < c->nd; k++) {
    const int i = c->didx[k];
    if (i >= c->s->nq || !c->s->is_trans[i]) continue;
    dev = fmax(dev, fabs(xs[k] - c->sc->q[i]));
    dev0 = fmax(dev0, fabs(x0[k] - c->sc->q[i]));
  }
  if (!(dev < 1e-3 * dev0)) return 0;
  snprintf(why, len, "Newton (W = %g m/s) converged to the static equilibrium (largest translation from it %.3g m, "
           "%.3g m at the start): start nearer the orbit", W, dev, dev0);
  return 1;
}

int orbit_newton(orbit_ctx *c, sunindextype N, sunindextype nnz, const sunindextype *colptr,
                 const sunindextype *rowind, nk_residual_fn G, nk_jacobian_fn J, void *user, double *u,
                 const double *us, const double *fs, nk_report *rep)
{
  memset(rep, 0, sizeof *rep);
  newton_kinsol *nk = nk_create(N, nnz, colptr, rowind, G, J, user, c->o.max_iters, c->o.ftol, rep->why,
                                sizeof rep->why);
  if (!nk) return -1;
  /* a Jacobian costs nd sensitivities: reuse it over a few iterations */
  nk_set_max_setup_calls(nk, 4);
  const double t0 = dyn_clock(), f0 = c->tm.integrate + c->tm.sensitivities + c->tm.directional;
  const int rc = nk_solve(nk, u, us, fs, rep);
  c->tm.linalg += dyn_clock() - t0 - (c->tm.integrate + c->tm.sensitivities + c->tm.directional - f0);
  nk_free(nk);
  return rc;
}

/* The branch's tangent at an arclength solution (orbit_solve_arc): the
 * bordered system of orbit_shoot.h (shoot_jacobian at the solution) by
 * LAPACK dgesv (dense, N = nd + 2: a few per point against nd
 * sensitivities).  sol->tangent stays NULL if the matrix is singular. */
static void arc_tangent(const orbit_ctx *c, const orbit_arclength *arc, const double *w, const double *fT,
                        const double *xW, orbit_solution *sol)
{
  const int nd = c->nd, N = nd + 2, one = 1;
  double *A = malloc((size_t)N * N * sizeof *A), *t = calloc((size_t)N, sizeof *t);
  int *ipiv = malloc((size_t)N * sizeof *ipiv), info = 0;
  if (!A || !t || !ipiv) goto done;
  shoot_jacobian(nd, sol->M, w, fT, xW, arc, A);
  t[nd + 1] = 1.0;
  dgesv_(&N, &one, A, &N, ipiv, t, &N, &info);
  double nrm = 0.0;
  for (int k = 0; k < N; k++) {
    t[k] *= arc->D[k];
    nrm += t[k] * t[k];
  }
  nrm = sqrt(nrm);
  if (info != 0 || !(nrm > 0.0) || !isfinite(nrm)) goto done;
  for (int k = 0; k < N; k++) t[k] /= nrm;
  sol->tangent = t;
  t = NULL;
done:
  free(A); free(t); free(ipiv);
}

int orbit_solve(orbit_ctx *c, double W, const double *x, double T, orbit_solution *sol)
{
  return orbit_solve_arc(c, W, x, T, NULL, sol);
}

int orbit_solve_arc(orbit_ctx *c, double W, const double *x, double T, const orbit_arclength *arc,
                    orbit_solution *sol)
{
  const int nd = c->nd, N = nd + (arc ? 2 : 1);
  const int krylov = !arc && orbit_newton_is_krylov(c);
  memset(sol, 0, sizeof *sol);
  sol->W = W;
  sol->krylov = krylov;
  sol->x = malloc((size_t)nd * sizeof *sol->x);
  sol->M = krylov ? NULL : malloc((size_t)nd * nd * sizeof *sol->M);
  shoot_data sd = { c, W, arc, NULL, NULL, NULL, NULL, NULL, NULL, "" };
  double *u = malloc((size_t)N * sizeof *u), *us = malloc((size_t)N * sizeof *us);
  double *fs = malloc((size_t)N * sizeof *fs), *xref = malloc((size_t)nd * sizeof *xref);
  sd.w = malloc((size_t)nd * sizeof *sd.w);
  sd.xT = malloc((size_t)nd * sizeof *sd.xT);
  sd.fT = malloc((size_t)nd * sizeof *sd.fT);
  sd.xW = malloc((size_t)nd * sizeof *sd.xW);
  sd.M = sol->M;
  sunindextype *colptr = NULL, *rowind = NULL;
  int status = 1;
  if (!sol->x || (!krylov && !sol->M) || !u || !us || !fs || !xref || !sd.w || !sd.xT || !sd.fT || !sd.xW ||
      (!krylov && orbit_dense_pattern(N, &colptr, &rowind))) {
    snprintf(sol->why, sizeof sol->why, "orbit: out of memory");
    goto done;
  }
  /* the phase condition: through the start, normal to the flow there */
  memcpy(xref, x, (size_t)nd * sizeof *xref);
  sd.xref = xref;
  if (orbit_phase_weights(c, x, T, W, sd.w, sol->why, sizeof sol->why)) goto done;
  memcpy(u, x, (size_t)nd * sizeof *u);
  u[nd] = T;
  for (int k = 0; k < nd; k++) us[k] = fs[k] = 1.0 / c->scale[k];
  us[nd] = 1.0 / T;
  fs[nd] = 1.0;
  if (arc) {
    u[nd + 1] = W;
    us[nd + 1] = arc->D[nd + 1];
    fs[nd + 1] = 1.0;
  }
  nk_report rep;
  int rc;
  if (krylov) {  /* matrix-free: J v from one directional sensitivity (orbit_krylov.c) */
    const double t0 = dyn_clock(), f0 = c->tm.integrate + c->tm.sensitivities + c->tm.directional;
    rc = orbit_krylov_newton(c, W, sd.w, shoot_G, &sd, u, us, fs, &rep, &sol->krylov_iters,
                             &sol->krylov_products);
    c->tm.linalg += dyn_clock() - t0 - (c->tm.integrate + c->tm.sensitivities + c->tm.directional - f0);
  } else {
    rc = orbit_newton(c, N, (sunindextype)N * N, colptr, rowind, shoot_G, shoot_J, &sd, u, us, fs, &rep);
    if (rc < 0) { snprintf(sol->why, sizeof sol->why, "%s", rep.why); goto done; }
  }
  memcpy(sol->x, u, (size_t)nd * sizeof *u);
  sol->T = u[nd];
  if (arc) sol->W = u[nd + 1];
  sol->newton_iters = (int)rep.iters;
  sol->residual = rep.fnorm;
  if (rc) {
    snprintf(sol->why, sizeof sol->why, "KINSOL (shooting, W = %g m/s): %s%s%s", sol->W, rep.why,
             sd.err[0] ? "; last flow: " : "", sd.err);
    goto done;
  }
  /* the static equilibrium also solves the shooting equations (for any T) */
  if (!arc && orbit_is_equilibrium(c, W, sol->x, x, sol->why, sizeof sol->why)) goto done;
  /* the monodromy at the solution (the Krylov path keeps none: ARPACK) */
  if (!krylov && orbit_flow(c, sol->x, sol->T, sol->W, sd.xT, sd.fT, NULL, sol->M, arc ? sd.xW : NULL, sol->why,
                            sizeof sol->why))
    goto done;
  if (arc) arc_tangent(c, arc, sd.w, sd.fT, sd.xW, sol);
  status = 0;
done:
  free(colptr); free(rowind);
  free(u); free(us); free(fs); free(xref); free(sd.w); free(sd.xT); free(sd.fT); free(sd.xW);
  return status;
}

/* ---- starts ------------------------------------------------------------------ */

typedef struct {
  orbit_ctx *c;
  double *ys;               /* samples of y */
  int ns, cap;
  orbit_measures *m;
  double *yq, *zq, *ym, *zm;
  dyn_stations st;
  orbit_row_fn row;
  void *ctx;
} period_rec;

static int period_row(void *ctx, double t, const double *y)
{
  period_rec *r = ctx;
  if (r->ns == r->cap) return 1;
  const int n = r->c->n;
  memcpy(r->ys + (size_t)r->ns * n, y, (size_t)n * sizeof *y);
  double h[5];
  dyn_stations_eval(&r->st, y, h);
  r->yq[r->ns] = h[0];
  r->zq[r->ns] = h[1];
  r->ym[r->ns] = h[2];
  r->zm[r->ns] = h[3];
  if (r->m) {
    cable_summary cs;
    cable_summarize(r->c->s, y, &cs);
    r->m->max_tension = fmax(r->m->max_tension, cs.max_tension);
    r->m->min_tension = fmin(r->m->min_tension, cs.min_tension);
  }
  r->ns++;
  return r->row ? r->row(r->ctx, t, h, y) : 0;
}

/* One period from x with the IDA driver, nsamp + 1 rows into rec. */
static int integrate_period(orbit_ctx *c, const double *x, double T, double W, int nsamp, period_rec *r,
                            char *err, size_t errlen)
{
  gallop_system *s = c->s;
  const int nq = s->nq, n = c->n;
  r->c = c;
  r->cap = nsamp + 2;
  r->ns = 0;
  r->ys = malloc((size_t)r->cap * n * sizeof *r->ys);
  r->yq = malloc((size_t)4 * r->cap * sizeof *r->yq);
  double *y = malloc((size_t)n * sizeof *y), *qd = calloc((size_t)nq, sizeof *qd);
  if (!r->ys || !r->yq || !y || !qd) {
    free(y); free(qd);
    snprintf(err, errlen, "orbit: out of memory");
    return 1;
  }
  r->zq = r->yq + r->cap;
  r->ym = r->zq + r->cap;
  r->zm = r->ym + r->cap;
  full_state(c, x, y);
  for (int k = 0; k < s->nt; k++) qd[s->tdof[k]] = y[nq + k];
  dyn_stations_init(&r->st, s, c->sc->q);
  dyn_problem p;
  int status = 1;
  if (dyn_problem_init(&p, s, W, 0.0, y, NULL, qd, err, errlen) == 0) {
    dyn_options o;
    dyn_options_default(&o);
    o.rtol = c->o.rtol;
    o.atol = c->o.atol;
    o.duration = T;
    o.output_step = T / nsamp;
    o.max_steps = 1000000;
    dyn_result res;
    if (dyn_run(&dyn_ida, &p, &o, period_row, r, &res))
      snprintf(err, errlen, "%s", res.message);
    else
      status = 0;
    dyn_problem_free(&p);
  }
  free(y);
  free(qd);
  return status;
}

static void period_free(period_rec *r)
{
  free(r->ys);
  free(r->yq);
}

int orbit_measure(orbit_ctx *c, const double *x, double T, double W, orbit_measures *m,
                  orbit_row_fn row, void *ctx, char *err, size_t errlen)
{
  period_rec r;
  memset(&r, 0, sizeof r);
  memset(m, 0, sizeof *m);
  m->max_tension = -INFINITY;
  m->min_tension = INFINITY;
  r.m = m;
  r.row = row;
  r.ctx = ctx;
  const int rc = integrate_period(c, x, T, W, c->o.samples, &r, err, errlen);
  if (!rc) {
    double ay, az;
    sweep_orbit_size(r.yq, r.zq, r.ns, &m->amplitude_quarter, &m->amplitude_quarter_y, &m->amplitude_quarter_z);
    sweep_orbit_size(r.ym, r.zm, r.ns, &m->amplitude_mid, &ay, &az);
  }
  period_free(&r);
  return rc;
}

/* The scales from one period of the guess. */
static int scales_from_guess(orbit_ctx *c, const double *x, double T, double W, char *err, size_t errlen)
{
  period_rec r;
  memset(&r, 0, sizeof r);
  const int rc = integrate_period(c, x, T, W, 64, &r, err, errlen);
  if (!rc) orbit_set_scales(c, r.ys, r.ns);
  period_free(&r);
  return rc;
}

int orbit_start_settle(orbit_ctx *c, double W, double *x, double *T,
                       sweep_state *state, char *err, size_t errlen)
{
  sweep_reset(c->sw);
  sweep_point pt;
  if (sweep_speed(c->sw, W, +1, &pt, err, errlen)) return 1;
  c->W = W;
  *state = pt.state;
  if (pt.state == SWEEP_REST || isnan(pt.period)) {
    snprintf(err, errlen, "the motion from the least stable mode at W = %g m/s ended %s after %.6g s: no cycle "
             "to shoot from (start from a mode with --perturb MODE:AMP)", W, sweep_state_name(pt.state), pt.t_end);
    return 1;
  }
  const double *y = sweep_last_state(c->sw);
  memcpy(c->yalg, y, (size_t)c->n * sizeof *y);
  orbit_section(c, y, x);
  *T = pt.period;
  return scales_from_guess(c, x, *T, W, err, errlen);
}

int orbit_start_mode(orbit_ctx *c, double W, const char *mode, double amp, double *x, double *T,
                     char *mode_name, size_t namelen, char *err, size_t errlen)
{
  if (orbit_move_to(c, W, err, errlen)) return 1;
  const int nq = c->s->nq;
  modes_result mr;
  if (modes_compute(c->d, c->sc->q, W, 0, &mr, err, errlen)) return 1;
  char why[512];
  const int k = modes_start_mode(&mr, mode, why, sizeof why);
  if (k < 0) {
    snprintf(err, errlen, "at W = %g m/s: %s", W, why);
    modes_result_free(&mr);
    return 1;
  }
  double *dq = malloc((size_t)nq * sizeof *dq), *qd = malloc((size_t)nq * sizeof *qd);
  if (!dq || !qd) { free(dq); free(qd); modes_result_free(&mr); snprintf(err, errlen, "orbit: out of memory"); return 1; }
  modes_initial_motion(&mr, k, amp, dq, qd);
  *T = 2.0 * M_PI / mr.modes[k].omega;
  snprintf(mode_name, namelen, "%s", mr.modes[k].name);
  modes_result_free(&mr);
  double *y = c->yalg;
  for (int i = 0; i < nq; i++) y[i] = c->sc->q[i] + dq[i];
  for (int k2 = 0; k2 < c->s->nt; k2++) y[nq + k2] = qd[c->s->tdof[k2]];
  free(dq);
  free(qd);
  orbit_section(c, y, x);
  return scales_from_guess(c, x, *T, W, err, errlen);
}

/* ---- starts from a saved state (state_file.h) ------------------------------- */

void orbit_full_state(const orbit_ctx *c, const double *x, double *y)
{
  full_state(c, x, y);
}

int orbit_start_state(orbit_ctx *c, double W, const double *y, double T, double *x, char *err, size_t errlen)
{
  if (orbit_move_to(c, W, err, errlen)) return 1;
  /* the file's rotations: the guess of the algebraic part (IDACalcIC makes
   * them consistent with x at every flow's start) */
  memcpy(c->yalg, y, (size_t)c->n * sizeof *y);
  orbit_section(c, y, x);
  return scales_from_guess(c, x, T, W, err, errlen);
}
