/*
 * orbit_flow.c -- the flow map of the DAE over a period and its IDAS forward
 * sensitivities (see orbit_flow.h), on which every shooting method stands.
 *
 * Every flow is a fresh IDAS run (KLU on the DAE pattern, the analytic
 * Jacobian of dae.h) from a consistent start, stopped exactly at T
 * (IDASetStopTime).  The sensitivity residual is analytic,
 *   r_j = A s_j + B s_j'  (+ dR/dW for the parameter sensitivity),
 * with A and B assembled once per state for all the sensitivities, and
 * solved at each step by the one-solve corrector of sens_linear_nls.h (4
 * sensitivities or more, by default) or by IDAS's Newton iteration.
 */
#include "analysis/orbits/orbit_flow.h"
#include "analysis/orbits/sens_linear_nls.h"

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

#include "core/lapack.h"
#include "core/nvector_fast.h"
#include "analysis/orbits/orbit_subspace.h"

void orbit_options_default(orbit_options *o)
{
  o->rtol = 1e-9;
  o->atol = 1e-11;
  o->ftol = 1e-6;
  o->max_iters = 30;
  o->samples = 512;
  o->t_max = 3000.0;
  o->sens_errcon = 0;
  o->sens_corrector = ORBIT_SENS_AUTO;
  o->newton = ORBIT_NEWTON_DENSE;   /* sol.M for every caller; gallop orbit: auto */
  o->settle_tol = 0.0;
  o->jac_tol = 100.0;
  o->np_rho = 0.5;
  o->np_guard = 4;
  o->np_pmax = 0;
  o->np_contract = 0.9;
  o->np_ritz_tol = 1e-6;
  o->np_srr_max = 12;
  o->np_band = 0.02;
  o->np_ritz_res = 1e-4;
  o->on_flow = NULL;
  o->on_settle = NULL;
  o->observer_ctx = NULL;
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
  so.interrupted = o->on_settle;   /* a progress observer; it never stops the run */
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

int orbit_newton_method(const orbit_ctx *c)
{
  if (c->o.newton != ORBIT_NEWTON_AUTO) return c->o.newton;
  return c->nd >= ORBIT_PICARD_FROM ? ORBIT_NEWTON_PICARD : ORBIT_NEWTON_DENSE;
}

void orbit_free(orbit_ctx *c)
{
  if (!c) return;
  sweep_free(c->sw);
  orbit_subspace_free(c->sub);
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
  int ns;                   /* all sensitivities (0: a plain flow)              */
  int rc;                   /* last assembly code                               */
  char msg[256];            /* IDAS's last error message                        */
  int cached;               /* c->A, B (, FW) hold the Jacobians at (yc, ypc)    */
  double *yc, *ypc;         /* n each                                           */
  /* A and B by rows for the products (flow_products): A's pattern and
   * values, B's nonzero entries (the identity of q' = v and the lumped
   * masses: a few of the shared pattern), copied at each assembly */
  sunindextype *rowptr;     /* n + 1: A's rows                                   */
  sunindextype *colind;     /* nnz                                               */
  sunindextype *csc_of;     /* nnz: the CSC position of each of A's CSR entries  */
  double *acsr;             /* nnz                                               */
  sunindextype *browptr;    /* n + 1: B's nonzero entries by row ...             */
  sunindextype *bcolind;    /* nnz (at most)                                     */
  double *bcsr;             /* nnz (at most)                                     */
  double *sbuf;             /* 2 n x FLOW_PRODUCT_BLOCK: a block of s, then s'   */
  /* the one-solve corrector's solve of all sensitivities (flow_solve_all) */
  N_Vector *rS;             /* the residuals the sensitivity residual last wrote */
  int nrs;                  /* ... how many                                      */
  SUNLinearSolver LS;       /* IDAS's KLU solver, set up at the step             */
  double *kbuf;             /* n x FLOW_SOLVE_BLOCK right-hand sides              */
} flow_data;

/* Right-hand sides per KLU solve: KLU makes four at a time, the block keeps
 * them in cache. */
#define FLOW_SOLVE_BLOCK 16
/* Sensitivities per pass over A's rows in flow_products. */
#define FLOW_PRODUCT_BLOCK 8

static int flow_res(realtype t, N_Vector yy, N_Vector yp, N_Vector rr, void *ud)
{
  (void)t;
  flow_data *f = ud;
  const int rc = dae_residual(f->c->d, N_VGetArrayPointer(yy), N_VGetArrayPointer(yp), f->W,
                              N_VGetArrayPointer(rr));
  if (rc) f->rc = rc;
  return rc ? 1 : 0;
}

static int flow_tangents(flow_data *f, const double *y, const double *yp);

static int flow_jac(realtype t, realtype cj, N_Vector yy, N_Vector yp, N_Vector rr, SUNMatrix JJ,
                    void *ud, N_Vector t1, N_Vector t2, N_Vector t3)
{
  (void)t; (void)rr; (void)t1; (void)t2; (void)t3;
  flow_data *f = ud;
  gallop_dae *d = f->c->d;
  memcpy(SUNSparseMatrix_IndexPointers(JJ), d->colptr, ((size_t)d->n + 1) * sizeof(sunindextype));
  memcpy(SUNSparseMatrix_IndexValues(JJ), d->rowind, (size_t)d->nnz * sizeof(sunindextype));
  double *J = SUNSparseMatrix_Data(JJ);
  if (f->yc) {
    /* a sensitivity flow (its buffers are set up): the one-solve corrector sets up at the state its
     * sensitivity residual then takes, so the tangents are assembled once
     * for both (J = A + cj B, as dae_jacobian adds them) */
    if (flow_tangents(f, N_VGetArrayPointer(yy), N_VGetArrayPointer(yp))) return 1;
    const double *A = f->c->A, *B = f->c->B;
    for (sunindextype p = 0; p < d->nnz; p++) J[p] = A[p] + cj * B[p];
    return 0;
  }
  const int rc = dae_jacobian(d, N_VGetArrayPointer(yy), N_VGetArrayPointer(yp), f->W, cj, J);
  if (rc) f->rc = rc;
  return rc ? 1 : 0;
}

/* A sensitivity flow's buffers (once per flow): the tangents' cache, A by
 * rows (the pattern's CSR structure and where each entry sits in the CSC
 * arrays), room for B's rows, the products' and the solves' blocks.  0, or
 * 1 without memory. */
static int flow_sens_buffers(flow_data *f)
{
  const gallop_dae *d = f->c->d;
  const int n = d->n;
  const sunindextype nnz = d->nnz;
  f->yc = malloc(2 * (size_t)n * sizeof *f->yc);
  f->ypc = f->yc ? f->yc + n : NULL;
  f->kbuf = malloc((size_t)n * FLOW_SOLVE_BLOCK * sizeof *f->kbuf);
  f->rowptr = calloc((size_t)n + 1, sizeof *f->rowptr);
  f->colind = malloc((size_t)nnz * sizeof *f->colind);
  f->csc_of = malloc((size_t)nnz * sizeof *f->csc_of);
  f->acsr = malloc((size_t)nnz * sizeof *f->acsr);
  f->browptr = calloc((size_t)n + 1, sizeof *f->browptr);
  f->bcolind = malloc((size_t)nnz * sizeof *f->bcolind);
  f->bcsr = malloc((size_t)nnz * sizeof *f->bcsr);
  f->sbuf = calloc(2 * (size_t)n * FLOW_PRODUCT_BLOCK, sizeof *f->sbuf);
  sunindextype *next = malloc((size_t)n * sizeof *next);
  if (!f->yc || !f->kbuf || !f->rowptr || !f->colind || !f->csc_of || !f->acsr || !f->browptr || !f->bcolind ||
      !f->bcsr || !f->sbuf || !next) {
    free(next);
    return 1;
  }
  for (sunindextype p = 0; p < nnz; p++) f->rowptr[d->rowind[p] + 1]++;
  for (int i = 0; i < n; i++) f->rowptr[i + 1] += f->rowptr[i];
  memcpy(next, f->rowptr, (size_t)n * sizeof *next);
  for (int col = 0; col < n; col++)
    for (sunindextype p = d->colptr[col]; p < d->colptr[col + 1]; p++) {
      const sunindextype q = next[d->rowind[p]]++;
      f->colind[q] = col;
      f->csc_of[q] = p;
    }
  free(next);
  return 0;
}

/* A's values in row order, and B's nonzero entries by row (their columns
 * offset by n: they multiply s', the second half of the block buffer),
 * after an assembly. */
static void flow_rows_fill(flow_data *f)
{
  const gallop_dae *d = f->c->d;
  const double *A = f->c->A, *Bv = f->c->B;
  const int n = d->n;
  for (sunindextype q = 0; q < d->nnz; q++) f->acsr[q] = A[f->csc_of[q]];
  f->browptr[0] = 0;
  for (int i = 0; i < n; i++) {
    sunindextype k = f->browptr[i];
    for (sunindextype q = f->rowptr[i]; q < f->rowptr[i + 1]; q++) {
      const double b = Bv[f->csc_of[q]];
      if (b != 0.0) { f->bcolind[k] = n + f->colind[q]; f->bcsr[k++] = b; }
    }
    f->browptr[i + 1] = k;
  }
}

/* r = base + A s + B s' for one sensitivity (base may be NULL: 0). */
static void flow_product_one(const flow_data *f, const double *s, const double *sp, const double *base, double *r)
{
  const int n = f->c->d->n;
  for (int i = 0; i < n; i++) {
    double acc = 0.0;
    for (sunindextype q = f->rowptr[i]; q < f->rowptr[i + 1]; q++) acc += f->acsr[q] * s[f->colind[q]];
    for (sunindextype q = f->browptr[i]; q < f->browptr[i + 1]; q++) acc += f->bcsr[q] * sp[f->bcolind[q] - n];
    r[i] = (base ? base[i] : 0.0) + acc;
  }
}

/* r_j = base_j + A s_j + B s_j' for all j, FLOW_PRODUCT_BLOCK at a time: the
 * block's s_j and s_j' interleaved (entry col of each side by side), then
 * one pass over the rows, each entry of A and B read once for the block and
 * its products summed in registers; base_j is 0, or dR/dW for j >= nsx.
 * Within a row A's terms are added in the order of the columns, then B's. */
static void flow_products(flow_data *f, int Ns, N_Vector *yS, N_Vector *ypS, N_Vector *rS)
{
  const gallop_dae *d = f->c->d;
  const int n = d->n, B = FLOW_PRODUCT_BLOCK;
  const double *FW = f->c->FW;
  double *sb = f->sbuf;
  for (int j0 = 0; j0 < Ns; j0 += B) {
    const int m = Ns - j0 < B ? Ns - j0 : B;
    if (m < 3) {   /* a block pass makes 8 products per entry however few are left */
      for (int j = j0; j < Ns; j++)
        flow_product_one(f, N_VGetArrayPointer(yS[j]), N_VGetArrayPointer(ypS[j]), j >= f->nsx ? FW : NULL,
                         N_VGetArrayPointer(rS[j]));
      break;
    }
    for (int k = 0; k < B; k++) {
      const double *s = k < m ? N_VGetArrayPointer(yS[j0 + k]) : NULL;
      const double *sp = k < m ? N_VGetArrayPointer(ypS[j0 + k]) : NULL;
      for (int col = 0; col < n; col++) {
        sb[(size_t)col * B + k] = s ? s[col] : 0.0;
        sb[(size_t)(n + col) * B + k] = sp ? sp[col] : 0.0;
      }
    }
    double *r[FLOW_PRODUCT_BLOCK];
    for (int k = 0; k < m; k++) r[k] = N_VGetArrayPointer(rS[j0 + k]);
    for (int i = 0; i < n; i++) {
      double acc[FLOW_PRODUCT_BLOCK] = { 0.0 };
      for (sunindextype q = f->rowptr[i]; q < f->rowptr[i + 1]; q++) {
        const double v = f->acsr[q], *x = sb + (size_t)f->colind[q] * B;
        for (int k = 0; k < B; k++) acc[k] += v * x[k];
      }
      for (sunindextype q = f->browptr[i]; q < f->browptr[i + 1]; q++) {
        const double v = f->bcsr[q], *x = sb + (size_t)f->bcolind[q] * B;
        for (int k = 0; k < B; k++) acc[k] += v * x[k];
      }
      for (int k = 0; k < m; k++) r[k][i] = (j0 + k >= f->nsx ? FW[i] : 0.0) + acc[k];
    }
  }
}

/* c->A, B (and FW with a W sensitivity) at (y, yp), and A and B by rows:
 * assembled once per state (IDAS's Newton corrector calls the sensitivity
 * residual several times per step at one state, the one-solve corrector's
 * set-up and residual come at one state; the assembly, not the sparse
 * products, is the cost of a few sensitivities).  0, or 1 (f->rc). */
static int flow_tangents(flow_data *f, const double *y, const double *yp)
{
  orbit_ctx *c = f->c;
  gallop_dae *d = c->d;
  const size_t bytes = (size_t)d->n * sizeof *y;
  if (f->cached && !memcmp(y, f->yc, bytes) && !memcmp(yp, f->ypc, bytes)) return 0;
  f->cached = 0;
  int rc = dae_jacobians(d, y, yp, f->W, NULL, c->A, c->B);
  if (!rc && f->ns > f->nsx) rc = dae_dW(d, y, yp, f->W, c->FW);
  if (rc) { f->rc = rc; return 1; }
  memcpy(f->yc, y, bytes);
  memcpy(f->ypc, yp, bytes);
  f->cached = 1;
  flow_rows_fill(f);
  return 0;
}

/* r_j = A s_j + B s_j' (+ dR/dW for j >= nsx). */
static int flow_res_sens(int Ns, realtype t, N_Vector yy, N_Vector yp, N_Vector rr, N_Vector *yS,
                         N_Vector *ypS, N_Vector *rS, void *ud, N_Vector t1, N_Vector t2, N_Vector t3)
{
  (void)t; (void)rr; (void)t1; (void)t2; (void)t3;
  flow_data *f = ud;
  if (flow_tangents(f, N_VGetArrayPointer(yy), N_VGetArrayPointer(yp))) return 1;
  f->rS = rS;
  f->nrs = Ns;
  flow_products(f, Ns, yS, ypS, rS);
  return 0;
}

/* sens_solve_all_fn: x_j = -(A + cj B)^-1 r_j in place for the residuals
 * flow_res_sens last wrote, FLOW_SOLVE_BLOCK right-hand sides per KLU solve
 * on the factors IDAS's KLU solver holds.  The same arithmetic as IDAS's
 * solve of one vector (its cj scaling is 1 after a set-up at the step),
 * with a pass over the factors per block instead of per vector. */
static int flow_solve_all(void *data)
{
  flow_data *f = data;
  const int n = f->c->n;
  sun_klu_symbolic *sym = SUNLinSol_KLUGetSymbolic(f->LS);
  sun_klu_numeric *num = SUNLinSol_KLUGetNumeric(f->LS);
  sun_klu_common *com = SUNLinSol_KLUGetCommon(f->LS);
  if (!sym || !num || !com) return 1;
  for (int j0 = 0; j0 < f->nrs; j0 += FLOW_SOLVE_BLOCK) {
    const int m = f->nrs - j0 < FLOW_SOLVE_BLOCK ? f->nrs - j0 : FLOW_SOLVE_BLOCK;
    for (int j = 0; j < m; j++) {
      const double *r = N_VGetArrayPointer(f->rS[j0 + j]);
      double *b = f->kbuf + (size_t)j * n;
      for (int i = 0; i < n; i++) b[i] = -r[i];
    }
    if (!klu_l_solve(sym, num, n, m, f->kbuf, com)) return 1;
    for (int j = 0; j < m; j++) memcpy(N_VGetArrayPointer(f->rS[j0 + j]), f->kbuf + (size_t)j * n, (size_t)n * sizeof(double));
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

/* One flow's IDAS objects, and where it stands (for the failure report). */
typedef struct {
  SUNContext ctx;
  void *mem;
  N_Vector y, yp, id, *yS, *ypS;
  SUNMatrix J;
  SUNLinearSolver LS;
  SUNNonlinearSolver NLSS;  /* the sensitivities' one-solve corrector, or NULL: IDAS's Newton */
  double *atolS;
  int Ns, rc;
  const char *what;
} flow_run;

#define STEP(call, name) do { fr->what = name; if ((fr->rc = (call)) < 0) return 1; } while (0)

/* The state's IDAS set-up from x0 at W over T, and its consistent start
 * (IDACalcIC): 0, or 1 (fr->what, fr->rc). */
static int flow_setup(flow_run *fr, orbit_ctx *c, flow_data *fd, const double *x0, double T, double rtol,
                      double atol)
{
  const int n = c->n;
  fr->what = "set-up";
  if (SUNContext_Create(NULL, &fr->ctx)) return 1;
  fr->y = nvector_fast_new(n, fr->ctx);
  fr->yp = nvector_fast_new(n, fr->ctx);
  fr->id = nvector_fast_new(n, fr->ctx);
  fr->J = SUNSparseMatrix(n, n, c->d->nnz, CSC_MAT, fr->ctx);
  if (!fr->y || !fr->yp || !fr->id || !fr->J) return 1;
  full_state(c, x0, N_VGetArrayPointer(fr->y));
  N_VConst(0.0, fr->yp);
  memcpy(N_VGetArrayPointer(fr->id), c->id, (size_t)n * sizeof(double));
  fr->LS = SUNLinSol_KLU(fr->y, fr->J, fr->ctx);
  fr->mem = IDACreate(fr->ctx);
  if (!fr->LS || !fr->mem) return 1;
  void *mem = fr->mem;
  STEP(IDAInit(mem, flow_res, 0.0, fr->y, fr->yp), "IDAInit");
  STEP(IDASStolerances(mem, rtol, atol), "IDASStolerances");
  STEP(IDASetUserData(mem, fd), "IDASetUserData");
  STEP(IDASetErrHandlerFn(mem, flow_err, fd), "IDASetErrHandlerFn");
  STEP(IDASetId(mem, fr->id), "IDASetId");
  STEP(IDASetMaxNumSteps(mem, 1000000), "IDASetMaxNumSteps");
  STEP(IDASetStopTime(mem, T), "IDASetStopTime");
  STEP(IDASetLinearSolver(mem, fr->LS, fr->J), "IDASetLinearSolver");
  STEP(IDASetJacFn(mem, flow_jac), "IDASetJacFn");
  /* the state's consistent start first, then (flow_sens_setup) the
   * sensitivities' from a consistent state: one Newton problem at a time */
  STEP(IDACalcIC(mem, IDA_YA_YDP_INIT, 1e-2 * T), "IDACalcIC");
  STEP(IDAGetConsistentIC(mem, fr->y, fr->yp), "IDAGetConsistentIC");
  return 0;
}

/* The fr->Ns sensitivities (nv directions V, or the unit vectors, then
 * d/dW), their tolerances and consistent starts, IDAS restarted with them.
 * 0, or 1. */
static int flow_sens_setup(flow_run *fr, orbit_ctx *c, flow_data *fd, int nv, const double *V, double rtol,
                           double atol)
{
  const int nd = c->nd, Ns = fr->Ns;
  fr->yS = N_VCloneVectorArray(Ns, fr->y);
  fr->ypS = N_VCloneVectorArray(Ns, fr->y);
  fr->atolS = malloc((size_t)Ns * sizeof *fr->atolS);
  if (!fr->yS || !fr->ypS || !fr->atolS) return 1;
  for (int j = 0; j < Ns; j++) {
    N_VConst(0.0, fr->yS[j]);
    N_VConst(0.0, fr->ypS[j]);
    /* s_j is y's change per unit of x_j: its absolute tolerance is the
     * state's over the size of x_j's kind; a direction v's, the state's
     * times its largest scaled entry max_k |v_k| / scale_k */
    fr->atolS[j] = atol;
    if (j < nv && !V) {
      N_VGetArrayPointer(fr->yS[j])[c->didx[j]] = 1.0;
      fr->atolS[j] = atol / c->scale[j];
    } else if (j < nv) {
      double big = 0.0;
      for (int k = 0; k < nd; k++) big = fmax(big, fabs(V[(size_t)j * nd + k]) / c->scale[k]);
      if (big > 0.0) fr->atolS[j] = atol * big;
    }
  }
  void *mem = fr->mem;
  STEP(IDASensInit(mem, Ns, IDA_STAGGERED, flow_res_sens, fr->yS, fr->ypS), "IDASensInit");
  STEP(IDASensSStolerances(mem, rtol, fr->atolS), "IDASensSStolerances");
  STEP(IDASetSensErrCon(mem, c->o.sens_errcon ? SUNTRUE : SUNFALSE), "IDASetSensErrCon");
  fr->what = "sensitivity buffers (out of memory)";
  if (flow_sens_buffers(fd)) return 1;
  if (c->o.sens_corrector == ORBIT_SENS_LINEAR ||
      (c->o.sens_corrector == ORBIT_SENS_AUTO && Ns >= ORBIT_SENS_LINEAR_FROM)) {
    fd->LS = fr->LS;
    fr->NLSS = sens_linear_nls_new(fr->ctx, flow_solve_all, fd);
    if (!fr->NLSS) return 1;
    STEP(IDASetNonlinearSolverSensStg(mem, fr->NLSS), "IDASetNonlinearSolverSensStg");
  }
  fr->what = "consistent sensitivity start";
  fr->rc = 0;
  if (sens_start(c, fd, N_VGetArrayPointer(fr->y), N_VGetArrayPointer(fr->yp), Ns, V, fr->yS, fr->ypS)) return 1;
  STEP(IDAReInit(mem, 0.0, fr->y, fr->yp), "IDAReInit");
  STEP(IDASensReInit(mem, IDA_STAGGERED, fr->yS, fr->ypS), "IDASensReInit");
  return 0;
}
#undef STEP

/* The flow's results on the section: xT, fT (may be NULL), the products MV
 * (nd x nv) and xW (may be NULL) from the sensitivities.  0, or 1. */
static int flow_results(flow_run *fr, const orbit_ctx *c, int nv, double *xT, double *fT, double *MV, double *xW)
{
  const int nd = c->nd;
  const double *yT = N_VGetArrayPointer(fr->y), *ypT = N_VGetArrayPointer(fr->yp);
  for (int k = 0; k < nd; k++) xT[k] = yT[c->didx[k]];
  if (fT)
    for (int k = 0; k < nd; k++) fT[k] = ypT[c->didx[k]];
  if (fr->Ns == 0) return 0;
  realtype tret;
  fr->what = "IDAGetSens";
  if ((fr->rc = IDAGetSens(fr->mem, &tret, fr->yS)) < 0) return 1;
  for (int j = 0; j < nv; j++) {
    const double *s = N_VGetArrayPointer(fr->yS[j]);
    for (int k = 0; k < nd; k++) MV[(size_t)j * nd + k] = s[c->didx[k]];
  }
  if (xW) {
    const double *s = N_VGetArrayPointer(fr->yS[nv]);
    for (int k = 0; k < nd; k++) xW[k] = s[c->didx[k]];
  }
  return 0;
}

static void flow_failure(const flow_run *fr, const flow_data *fd, double T, double W, char *err, size_t errlen)
{
  char name[96] = "";
  if (fr->rc < 0) flag_text(fr->rc, name, sizeof name);
  realtype tcur = 0.0;
  if (fr->mem) IDAGetCurrentTime(fr->mem, &tcur);
  snprintf(err, errlen, "IDAS%s: %s failed at t = %.6g s of T = %.6g s (W = %g m/s)%s%s%s%s%s",
           fr->Ns ? " (with sensitivities)" : "", fr->what, (double)tcur, T, W, name[0] ? ": " : "", name,
           fd->msg[0] ? " -- " : "", fd->msg,
           fd->rc == 2 ? "; a nodal rotation reached |theta| > 0.9 pi" : fd->rc == 1 ? "; an element rotation near pi" : "");
}

static void flow_release(flow_run *fr, flow_data *fd)
{
  if (fr->mem) IDAFree(&fr->mem);
  if (fr->LS) SUNLinSolFree(fr->LS);
  if (fr->NLSS) SUNNonlinSolFree(fr->NLSS);
  if (fr->J) SUNMatDestroy(fr->J);
  if (fr->yS) N_VDestroyVectorArray(fr->yS, fr->Ns);
  if (fr->ypS) N_VDestroyVectorArray(fr->ypS, fr->Ns);
  if (fr->y) N_VDestroy(fr->y);
  if (fr->yp) N_VDestroy(fr->yp);
  if (fr->id) N_VDestroy(fr->id);
  if (fr->ctx) SUNContext_Free(&fr->ctx);
  free(fr->atolS);
  free(fd->yc);
  free(fd->kbuf);
  free(fd->rowptr);
  free(fd->colind);
  free(fd->csc_of);
  free(fd->acsr);
  free(fd->browptr);
  free(fd->bcolind);
  free(fd->bcsr);
  free(fd->sbuf);
}

/* The flow's wall and CPU seconds into the kind it is of, and the progress
 * observer after a success. */
static void flow_book(orbit_ctx *c, int Ns, int nv, const double *V, double T, int status, double dt, double dcpu)
{
  orbit_timing *t = &c->tm;
  if (!status && c->o.on_flow) c->o.on_flow(c->o.observer_ctx, T, Ns, dt);
  if (Ns && V && nv > 1) {
    t->block += dt;
    t->cpu_block += dcpu;
    t->block_flows++;
    t->block_dirs += nv;
  } else if (Ns && V) { t->directional += dt; t->cpu_directional += dcpu; t->dir_flows++; }
  else if (Ns) { t->sensitivities += dt; t->cpu_sensitivities += dcpu; t->sens_flows++; }
  else { t->integrate += dt; t->cpu_integrate += dcpu; t->flows++; }
}

int orbit_flow_sens(orbit_ctx *c, const double *x0, double T, double W, double *xT, double *fT, double *f0,
                    int nv, const double *V, double *MV, double *xW, double tolf, char *err, size_t errlen)
{
  const double rtol = tolf * c->o.rtol, atol = tolf * c->o.atol;
  const double w0 = dyn_clock(), cpu0 = (double)clock() / CLOCKS_PER_SEC;
  flow_data fd = { .c = c, .W = W, .nsx = nv };
  flow_run fr;
  memset(&fr, 0, sizeof fr);
  fr.Ns = MV ? nv + (xW ? 1 : 0) : 0;
  fd.ns = fr.Ns;
  fr.rc = -1;
  if (!(T > 0.0)) { snprintf(err, errlen, "orbit: period %g s is not positive", T); return 1; }
  int status = 1;
  if (flow_setup(&fr, c, &fd, x0, T, rtol, atol) || (fr.Ns > 0 && flow_sens_setup(&fr, c, &fd, nv, V, rtol, atol)))
    goto done;
  memcpy(c->yalg, N_VGetArrayPointer(fr.y), (size_t)c->n * sizeof(double));
  if (f0)
    for (int k = 0; k < c->nd; k++) f0[k] = N_VGetArrayPointer(fr.yp)[c->didx[k]];
  realtype tret = 0.0;
  fr.what = "IDASolve";
  fr.rc = IDASolve(fr.mem, T, &tret, fr.y, fr.yp, IDA_NORMAL);
  if (fr.rc < 0 || flow_results(&fr, c, nv, xT, fT, MV, xW)) goto done;
  status = 0;
done:
  if (status) flow_failure(&fr, &fd, T, W, err, errlen);
  flow_release(&fr, &fd);
  flow_book(c, fr.Ns, nv, V, T, status, dyn_clock() - w0, (double)clock() / CLOCKS_PER_SEC - cpu0);
  return status;
}

int orbit_flow(orbit_ctx *c, const double *x0, double T, double W, double *xT, double *fT,
               double *f0, double *M, double *xW, char *err, size_t errlen)
{
  return orbit_flow_sens(c, x0, T, W, xT, fT, f0, c->nd, NULL, M, xW, 1.0, err, errlen);
}

int orbit_flow_dirs(orbit_ctx *c, const double *x0, double T, double W, double *xT, double *fT, int nv,
                    const double *V, double *MV, char *err, size_t errlen)
{
  return orbit_flow_sens(c, x0, T, W, xT, fT, NULL, nv, V, MV, NULL, 1.0, err, errlen);
}

void orbit_full_state(const orbit_ctx *c, const double *x, double *y)
{
  full_state(c, x, y);
}
