/*
 * orbit_picard.c -- Newton-Picard shooting (see orbit_picard.h): the
 * subspace's start from the equilibrium's modes, its block flows, the
 * reduced Newton system, and the chord iterations.
 */
#include "analysis/orbits/orbit_picard.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/lapack.h"
#include "analysis/orbits/orbit_subspace.h"

/* -DGALLOP_TRACE_NP: one line per flow of the iterations on stderr */
#ifdef GALLOP_TRACE_NP
#define NP_TRACE(...) fprintf(stderr, __VA_ARGS__)
#else
#define NP_TRACE(...) ((void)0)
#endif

typedef struct {
  orbit_ctx *c;
  orbit_subspace *sub;
  const orbit_arclength *arc;
  int nd, N;                /* N = nd + 1 (+ 1 with arc)                        */
  double W;                 /* W without arc                                    */
  const double *w, *xref;   /* phase condition (physical)                       */
  double *u, *du, *uold;    /* N                                                */
  double *xT, *fT, *xW;     /* nd: of the last flow (xW: of the last block flow) */
  double *F, *ft, *wq, *aq, *tmp;   /* nd, scaled                              */
  double *Vp, *MV;          /* nd x cap: physical directions and their products  */
  double *A;                /* (cap + 2)^2: the reduced system                  */
  double *b;                /* cap + 2                                          */
  int *ipiv;
  double *old;              /* 4 cap: Ritz values before a refinement step       */
  double *Vk, *Zk;          /* nd x cap each: a refinement step's pairs, kept    */
  double *kwr, *kwi;        /* 2 cap each: the Krylov Ritz values (np_refine)    */
  int nk;                   /* how many (0: none yet)                            */
  double g, h, norm;        /* phase and arclength residuals, max norm           */
  long blocks;
  double residual0;         /* the first flow's residual (the predictor's)        */
  char err[512];
} np_data;

static double np_W(const np_data *d, const double *u) { return d->arc ? u[d->nd + 1] : d->W; }

static double dotv(int n, const double *a, const double *b)
{
  double s = 0.0;
  for (int i = 0; i < n; i++) s += a[i] * b[i];
  return s;
}

/* ---- the subspace's start ------------------------------------------------------ */

/* The mode k's real (part 0) or imaginary (1) vector on the section, scaled. */
static void mode_vector(const orbit_ctx *c, const modes_result *mr, int k, int part, double *v)
{
  const gallop_system *s = c->s;
  const gallop_mode *md = &mr->modes[k];
  const double *re = mr->shape_re + (size_t)k * mr->nq, *im = mr->shape_im + (size_t)k * mr->nq;
  for (int j = 0; j < c->nd; j++) {
    const int i = c->didx[j];
    double val;
    if (i < s->nq) val = part ? im[i] : re[i];
    else {  /* the velocity of translation tdof[i - nq]: Re or Im of s phi */
      const int q = s->tdof[i - s->nq];
      val = part ? md->sigma * im[q] + md->omega * re[q] : md->sigma * re[q] - md->omega * im[q];
    }
    v[j] = val / c->scale[j];
  }
}

int orbit_picard_from_modes(orbit_ctx *c, double W, double T, const double *f0, char *err, size_t errlen)
{
  const int nd = c->nd;
  int cap = c->o.np_pmax > 0 && c->o.np_pmax < nd ? c->o.np_pmax : nd;
  orbit_subspace_free(c->sub);
  c->sub = orbit_subspace_new(nd, cap, c->scale);
  if (!c->sub) { snprintf(err, errlen, "Newton-Picard: out of memory"); return 1; }
  orbit_subspace *sub = c->sub;
  cap = sub->cap;
  if (f0) {
    for (int k = 0; k < nd; k++) sub->V[k] = f0[k] / c->scale[k];
    sub->p = 1;
  }
  modes_result mr;
  char why[512];
  if (modes_compute(c->d, c->sc->q, W, 0, &mr, why, sizeof why)) {
    snprintf(err, errlen, "Newton-Picard: the modes at W = %g m/s: %s", W, why);
    return 1;
  }
  /* largest multiplier e^{sigma T} first */
  int *order = malloc((size_t)(mr.nmodes > 0 ? mr.nmodes : 1) * sizeof *order), n = 0;
  if (!order) { modes_result_free(&mr); snprintf(err, errlen, "Newton-Picard: out of memory"); return 1; }
  for (int k = 0; k < mr.nmodes; k++)
    if (exp(mr.modes[k].sigma * T) >= 0.5 * c->o.np_rho) order[n++] = k;
  for (int a = 1; a < n; a++)
    for (int j = a; j > 0 && mr.modes[order[j]].sigma > mr.modes[order[j - 1]].sigma; j--) {
      const int t = order[j]; order[j] = order[j - 1]; order[j - 1] = t;
    }
  for (int a = 0; a < n && sub->p < cap; a++) {
    const int k = order[a];
    for (int part = 0; part <= (mr.modes[k].oscillatory ? 1 : 0) && sub->p < cap; part++)
      mode_vector(c, &mr, k, part, sub->V + (size_t)sub->p++ * nd);
  }
  free(order);
  modes_result_free(&mr);
  orbit_subspace_orth(sub, 0);
  sub->grow = c->o.np_guard;   /* a few random columns beside the modes */
  return 0;
}

/* ---- flows ---------------------------------------------------------------------- */

/* The residual at d->u from the last flow (xT): F, g, h and the max norm. */
static void np_residual(np_data *d)
{
  const int nd = d->nd;
  const double *sg = d->c->scale;
  double nrm = 0.0, g = 0.0;
  for (int k = 0; k < nd; k++) {
    d->F[k] = (d->xT[k] - d->u[k]) / sg[k];
    nrm = fmax(nrm, fabs(d->F[k]));
    g += d->w[k] * (d->u[k] - d->xref[k]);
  }
  d->g = g;
  d->h = 0.0;
  if (d->arc)
    for (int k = 0; k < d->N; k++) d->h += d->arc->tau[k] * d->arc->D[k] * (d->u[k] - d->arc->upred[k]);
  d->norm = fmax(nrm, fmax(fabs(g), fabs(d->h)));
}

static int np_plain(np_data *d)
{
  const int nd = d->nd;
  return orbit_flow(d->c, d->u, d->u[nd], np_W(d, d->u), d->xT, d->fT, NULL, NULL, NULL, d->err, sizeof d->err);
}

/* A block flow at u: the subspace advanced one power step (or grown), its p
 * directions integrated with the state (and d phi / d W with arc), Z, the
 * Rayleigh-Ritz step and the adaptation. */
static int np_block(np_data *d, double tolf)
{
  orbit_ctx *c = d->c;
  orbit_subspace *sub = d->sub;
  const int nd = d->nd;
  if (memcmp(sub->sigma, c->scale, (size_t)nd * sizeof *c->scale) &&
      orbit_subspace_rescale(sub, c->scale, d->err, sizeof d->err))
    return 1;
  const int p = orbit_subspace_power(sub);
  if (p < 1) { snprintf(d->err, sizeof d->err, "Newton-Picard: empty subspace"); return 1; }
  for (int j = 0; j < p; j++)
    for (int k = 0; k < nd; k++) d->Vp[(size_t)j * nd + k] = sub->V[(size_t)j * nd + k] * c->scale[k];
  if (orbit_flow_sens(c, d->u, d->u[nd], np_W(d, d->u), d->xT, d->fT, d->F, p, d->Vp, d->MV, d->arc ? d->xW : NULL,
                      tolf, d->err, sizeof d->err))
    return 1;
  /* x'(0) (d->F until np_residual) for the next power step, scaled, unit */
  double fn = 0.0;
  for (int k = 0; k < nd; k++) {
    sub->f0[k] = d->F[k] / c->scale[k];
    fn += sub->f0[k] * sub->f0[k];
  }
  fn = sqrt(fn);
  sub->have_f0 = fn > 0.0;
  for (int k = 0; k < nd && sub->have_f0; k++) sub->f0[k] /= fn;
  for (int j = 0; j < p; j++)
    for (int k = 0; k < nd; k++) sub->Z[(size_t)j * nd + k] = d->MV[(size_t)j * nd + k] / c->scale[k];
  for (int k = 0; k < nd; k++) {
    sub->fT[k] = d->fT[k] / c->scale[k];
    sub->fW[k] = d->arc ? d->xW[k] / c->scale[k] : 0.0;
  }
  sub->have_fw = d->arc != NULL;
  sub->have_z = 1;
  d->blocks++;
  if (orbit_subspace_ritz(sub, d->err, sizeof d->err)) return 1;
  const int pmax = c->o.np_pmax > 0 ? c->o.np_pmax : nd;
  orbit_subspace_adapt(sub, c->o.np_rho, c->o.np_guard, pmax);
  return 0;
}

/* ---- the reduced Newton system ----------------------------------------------- */

/* y_Q = y - V (V^T y) */
static void complement(const orbit_subspace *sub, const double *y, double *yq)
{
  const int nd = sub->nd;
  memcpy(yq, y, (size_t)nd * sizeof *yq);
  for (int j = 0; j < sub->p; j++) {
    const double *v = sub->V + (size_t)j * nd;
    const double r = dotv(nd, v, y);
    for (int i = 0; i < nd; i++) yq[i] -= r * v[i];
  }
}

/* The correction du of the module comment at d->u: the reduced system from
 * the subspace (V, Z, R, f_W) and the last flow's x'(T); rhs_tangent: the
 * tangent's right-hand side (F, g = 0, h = -1) instead of the residual's. */
static int np_correction(np_data *d, int rhs_tangent)
{
  const orbit_subspace *sub = d->sub;
  const double *sg = d->c->scale;
  const int nd = d->nd, p = sub->p, n = p + (d->arc ? 2 : 1), one = 1;
  const double *fW = sub->fW;
  if (rhs_tangent) memset(d->F, 0, (size_t)nd * sizeof *d->F);
  for (int k = 0; k < nd; k++) {
    d->ft[k] = d->fT[k] / sg[k];
    d->tmp[k] = d->w[k] * sg[k];
  }
  complement(sub, d->tmp, d->wq);
  if (d->arc) {
    for (int k = 0; k < nd; k++) d->tmp[k] = d->arc->tau[k] * d->arc->D[k] * sg[k];
    complement(sub, d->tmp, d->aq);
  }
  double *A = d->A;
  for (int j = 0; j < p; j++) {
    const double *z = sub->Z + (size_t)j * nd, *v = sub->V + (size_t)j * nd;
    for (int i = 0; i < p; i++) A[(size_t)j * n + i] = sub->R[(size_t)j * sub->ldr + i] - (i == j);
    A[(size_t)j * n + p] = dotv(nd, d->wq, z);
    A[(size_t)p * n + j] = dotv(nd, v, d->ft);
    d->b[j] = -dotv(nd, v, d->F);
    if (d->arc) {
      A[(size_t)j * n + p + 1] = dotv(nd, d->aq, z);
      A[(size_t)(p + 1) * n + j] = dotv(nd, v, fW);
    }
  }
  /* the phase and arclength rows' V parts: w~ . V e_j (w~ = w sigma) */
  for (int j = 0; j < p; j++) {
    const double *v = sub->V + (size_t)j * nd;
    double wv = 0.0, av = 0.0;
    for (int k = 0; k < nd; k++) {
      wv += d->w[k] * sg[k] * v[k];
      if (d->arc) av += d->arc->tau[k] * d->arc->D[k] * sg[k] * v[k];
    }
    A[(size_t)j * n + p] += wv;
    if (d->arc) A[(size_t)j * n + p + 1] += av;
  }
  A[(size_t)p * n + p] = dotv(nd, d->wq, d->ft);
  d->b[p] = -d->g - dotv(nd, d->wq, d->F);
  if (d->arc) {
    const double *tau = d->arc->tau, *D = d->arc->D;
    A[(size_t)(p + 1) * n + p] = dotv(nd, d->wq, fW);
    A[(size_t)p * n + p + 1] = dotv(nd, d->aq, d->ft) + tau[nd] * D[nd];
    A[(size_t)(p + 1) * n + p + 1] = dotv(nd, d->aq, fW) + tau[nd + 1] * D[nd + 1];
    d->b[p + 1] = rhs_tangent ? 1.0 : -d->h - dotv(nd, d->aq, d->F);
  }
  if (rhs_tangent) d->b[p] = 0.0;
  int info = 0;
  dgesv_(&n, &one, A, &n, d->ipiv, d->b, &n, &info);
  if (info) { snprintf(d->err, sizeof d->err, "the reduced Newton system is singular (dgesv INFO = %d)", info); return 1; }
  const double *a = d->b, dT = d->b[p], dW = d->arc ? d->b[p + 1] : 0.0;
  /* dxi = V a + Q (F + f_T dT + f_W dW + Z a) */
  for (int k = 0; k < nd; k++) d->tmp[k] = d->F[k] + d->ft[k] * dT + (d->arc ? fW[k] * dW : 0.0);
  for (int j = 0; j < p; j++)
    for (int k = 0; k < nd; k++) d->tmp[k] += sub->Z[(size_t)j * nd + k] * a[j];
  complement(sub, d->tmp, d->du);
  for (int j = 0; j < p; j++)
    for (int k = 0; k < nd; k++) d->du[k] += sub->V[(size_t)j * nd + k] * a[j];
  for (int k = 0; k < nd; k++) d->du[k] *= sg[k];
  d->du[nd] = dT;
  if (d->arc) d->du[nd + 1] = dW;
  return 0;
}

/* ---- the iterations ------------------------------------------------------------ */

/* The cost of one direction of a block flow in plain flows: the bench's
 * S1_graded24 at 10 m/s, 0.046 s a direction against 0.17 s a plain flow.
 * A constant and not this run's measured CPU times: the choice between
 * chord and fresh products moves the iterates (within ftol), and with
 * measured times the same input gave different branches on a loaded
 * machine (a spurious fold from 1e-6 m/s of corrector noise). */
#define NP_DIR_COST 0.27

/* Whether a chord iteration that contracted the residual by rate should
 * give way to new products: rate above np_contract, or the iterations
 * left at that rate costing more than a block flow (one plain flow plus
 * NP_DIR_COST a direction) and the iterations at the rate measured after
 * the last one (sub->fresh_rate).  Where the chord is as fast as fresh
 * products (the rate is the Picard part's, not the chord's staleness), it
 * goes on. */
static int np_refresh(const np_data *d, double rate)
{
  const orbit_subspace *sub = d->sub;
  if (!(rate < d->c->o.np_contract)) return 1;
  const double cb = 1.0 + NP_DIR_COST * sub->p;
  const double left = log(d->c->o.ftol / d->norm);   /* < 0 */
  const double n_chord = left / log(rate), n_fresh = left / log(fmin(sub->fresh_rate, 0.9));
  return cb + n_fresh < n_chord;
}

/* New products for a residual this many times ftol are taken at jac_tol:
 * the iterate moves by more than their error. */
#define NP_LOOSE_ABOVE 1e3

/*
 * Chord Newton-Picard from d->u: a block flow where the subspace has no
 * products yet, where an iteration contracted by less than np_contract,
 * and where the next iterate is expected to be the solution; plain flows
 * otherwise.  Converged when the max norm of the scaled residual is below
 * ftol at a block flow (its products are the solution's).  0, or 1 with
 * rep->why.
 */
static int np_iterate(np_data *d, nk_report *rep)
{
  const orbit_options *o = &d->c->o;
  /* the subspace (perhaps of the last point) in the current scales */
  if (memcmp(d->sub->sigma, d->c->scale, (size_t)d->nd * sizeof *d->c->scale) &&
      orbit_subspace_rescale(d->sub, d->c->scale, d->err, sizeof d->err)) {
    snprintf(rep->why, sizeof rep->why, "%.380s", d->err);
    return 1;
  }
  orbit_subspace *sub = d->sub;
  int want_block = !sub->have_z, at_u = 0, prev_at_u = 0, it = 0, halvings = 0;
  /* a block flow far from the solution only steers the iterations (as the
   * dense path's Jacobian): at jac_tol times the tolerances; the solution's
   * is at the tolerances, and only there is convergence accepted */
  int loose = want_block, at_full = 0;
  double prev = INFINITY;
  for (;;) {
    if (want_block ? np_block(d, loose ? o->jac_tol : 1.0) : np_plain(d)) {
      if (it == 0 || halvings >= 4) { snprintf(rep->why, sizeof rep->why, "%.380s", d->err); return 1; }
      /* the flow failed off the orbit: half the last correction */
      halvings++;
      for (int k = 0; k < d->N; k++) d->u[k] = d->uold[k] + 0.5 * (d->u[k] - d->uold[k]);
      continue;
    }
    at_u = want_block;
    at_full = want_block && !loose;
    loose = 0;
    np_residual(d);
    rep->fnorm = d->norm;
    NP_TRACE("np: it %d %s p %d norm %.3e |mu_p| %.3f resid %.2e W %.6g\n", it, at_u ? "block" : "plain",
              d->sub->p, d->norm, d->sub->p ? hypot(d->sub->wr[d->sub->p - 1], d->sub->wi[d->sub->p - 1]) : 0.0,
              d->sub->resid, np_W(d, d->u));
    if (it > 0 && d->norm > 2.0 * prev && halvings < 4) {
      halvings++;           /* growing: half the last correction */
      for (int k = 0; k < d->N; k++) d->u[k] = d->uold[k] + 0.5 * (d->u[k] - d->uold[k]);
      want_block = 0;
      continue;
    }
    if (d->norm <= o->ftol) {
      if (at_full) return 0;
      want_block = 1;       /* the solution's products */
      continue;
    }
    const double rate = d->norm / prev;   /* 0 at the first flow */
    if (prev_at_u && it > 0) sub->fresh_rate = 0.5 * (sub->fresh_rate + rate);
    if (it == 0 && d->residual0 == 0.0) d->residual0 = d->norm;
    if (!at_u && it > 0 && np_refresh(d, rate)) {
      want_block = 1;       /* the chord has gone stale: new products here */
      loose = d->norm > NP_LOOSE_ABOVE * o->ftol;
      continue;
    }
    if (it >= o->max_iters || !isfinite(d->norm)) {
      snprintf(rep->why, sizeof rep->why, "no convergence in %d iterations (scaled residual %.3g, ftol %.3g)", it,
               d->norm, o->ftol);
      return 1;
    }
    if (np_correction(d, 0)) { snprintf(rep->why, sizeof rep->why, "%.380s", d->err); return 1; }
    memcpy(d->uold, d->u, (size_t)d->N * sizeof *d->u);
    for (int k = 0; k < d->N; k++) d->u[k] += d->du[k];
    it++;
    halvings = 0;
    rep->iters = it;
    /* linear convergence at the chord's last rate (after new products, at
     * the rate measured after the last ones): the solution next? */
    const double expect = at_u || it == 1 ? sub->fresh_rate : rate;
    want_block = expect * d->norm <= 0.3 * o->ftol;
    prev = d->norm;
    prev_at_u = at_u;
  }
}

/* Further SRR steps at the solution (orbit_solve), until the Ritz values
 * within np_band of the unit circle move less than np_ritz_tol and those
 * out to ORBIT_PICARD_BAND less than 100 np_ritz_tol, or the leading Schur
 * vectors within np_band span an invariant subspace to np_ritz_res.  The
 * values compared (and reported, np_finish) are those of the block Krylov
 * space of two steps (orbit_subspace_krylov_ritz): the pairs of the step
 * before, kept, and the new ones, all at the solution (np_iterate ends on
 * a block flow there).  The basis's own values are the reference of the
 * first step only. */
static int np_refine(np_data *d)
{
  const orbit_options *o = &d->c->o;
  orbit_subspace *sub = d->sub;
  const int nd = d->nd;
  double *old = d->old;     /* the values before: 2 cap (re, im) pairs */
  d->nk = 0;
  for (int k = 0; k < o->np_srr_max; k++) {
    const int p0 = sub->p;
    const int nold = d->nk > 0 ? d->nk : p0;
    const double *owr = d->nk > 0 ? d->kwr : sub->wr, *owi = d->nk > 0 ? d->kwi : sub->wi;
    for (int i = 0; i < nold; i++) { old[2 * i] = owr[i]; old[2 * i + 1] = owi[i]; }
    /* the step's pairs, in the scales the block flow keeps (the solution's) */
    const int keep = !memcmp(sub->sigma, d->c->scale, (size_t)nd * sizeof *d->c->scale);
    memcpy(d->Vk, sub->V, (size_t)nd * p0 * sizeof *d->Vk);
    memcpy(d->Zk, sub->Z, (size_t)nd * p0 * sizeof *d->Zk);
    if (np_block(d, 1.0)) return 1;
    d->nk = keep ? orbit_subspace_krylov_ritz(sub, d->Vk, d->Zk, p0, d->kwr, d->kwi, d->err, sizeof d->err) : 0;
    if (d->nk < 0) return 1;
    const double *wr = d->nk > 0 ? d->kwr : sub->wr, *wi = d->nk > 0 ? d->kwi : sub->wi;
    const int nnew = d->nk > 0 ? d->nk : sub->p;
    /* the change of each against its tolerance: np_ritz_tol within
     * np_band of the circle, 100 times it out to ORBIT_PICARD_BAND */
    double worst = 0.0;
    for (int i = 0; i < nnew && i < nold; i++) {
      const double mod = hypot(wr[i], wi[i]);
      if (mod < 1.0 - fmax(ORBIT_PICARD_BAND, o->np_band)) continue;
      const double f = fabs(1.0 - mod) <= o->np_band ? 1.0 : 0.01;
      worst = fmax(worst, f * hypot(wr[i] - old[2 * i], fabs(wi[i]) - fabs(old[2 * i + 1])));
    }
    NP_TRACE("np: refine %d p %d krylov %d worst %.3e resid %.2e mu1 %.10f lead %.2e %.2e %.2e %.2e\n", k, sub->p,
              d->nk, worst, sub->resid, hypot(wr[1], wi[1]), sub->lead_resid[0], sub->lead_resid[2],
              sub->lead_resid[4], sub->lead_resid[8]);
    /* or the leading Schur vectors within np_band invariant to np_ritz_res:
     * the Ritz values' errors go about as its square (S1 at 10 m/s: 7.5e-4
     * for 4.7e-7 on 0.99596), while their changes between steps carry the
     * flows' noise of the whole band */
    int lead = 0;
    while (lead < sub->p && fabs(1.0 - hypot(sub->wr[lead], sub->wi[lead])) <= o->np_band) lead++;
    const int invariant = lead > 0 && sub->lead_resid[lead - 1] < o->np_ritz_res;
    if ((worst < o->np_ritz_tol || invariant) && sub->p == p0) break;
  }
  return 0;
}

/* The solution's multipliers, subspace and (arc) tangent into sol. */
static int np_finish(np_data *d, orbit_solution *sol)
{
  const orbit_subspace *sub = d->sub;
  const int p = sub->p;
  sol->picard = 1;
  sol->subspace = p;
  sol->block_flows = d->blocks;
  sol->residual0 = d->residual0;
  sol->subspace_big = 0;
  sol->mult_re = malloc((size_t)2 * (p > 0 ? p : 1) * sizeof *sol->mult_re);
  if (!sol->mult_re) return 1;
  sol->mult_im = sol->mult_re + p;
  sol->nmult = p;
  /* the refinement's Krylov values where it ran (p of them: the basis's
   * size, the rest of the union's are below its accuracy) */
  const int krylov = d->nk >= p;
  for (int i = 0; i < p; i++) {
    sol->mult_re[i] = krylov ? d->kwr[i] : sub->wr[i];
    sol->mult_im[i] = krylov ? d->kwi[i] : sub->wi[i];
    if (hypot(sol->mult_re[i], sol->mult_im[i]) >= d->c->o.np_rho) sol->subspace_big++;
  }
  if (!d->arc) return 0;
  /* the tangent: the reduced system with the tangent's right-hand side,
   * scaled by D and normed as orbit_shoot.c's arc_tangent */
  if (np_correction(d, 1)) return 0;   /* singular: no tangent (a branch point) */
  double *t = malloc((size_t)d->N * sizeof *t), nrm = 0.0;
  if (!t) return 1;
  for (int k = 0; k < d->N; k++) {
    t[k] = d->du[k] * d->arc->D[k];
    nrm += t[k] * t[k];
  }
  nrm = sqrt(nrm);
  if (!(nrm > 0.0) || !isfinite(nrm)) { free(t); return 0; }
  for (int k = 0; k < d->N; k++) t[k] /= nrm;
  sol->tangent = t;
  return 0;
}

static void np_free(np_data *d)
{
  free(d->du);
  free(d->Vp);
  free(d->A);
  free(d->ipiv);
  free(d->old);
  free(d->Vk);
  free(d->kwr);
}

static int np_alloc(np_data *d)
{
  const int nd = d->nd, cap = d->sub->cap;
  /* du, uold (N each), xT, fT, xW, F, ft, wq, aq, tmp (nd each) */
  d->du = malloc(((size_t)2 * d->N + 8 * (size_t)nd) * sizeof *d->du);
  d->Vp = malloc((size_t)2 * nd * cap * sizeof *d->Vp);
  d->A = malloc(((size_t)(cap + 2) * (cap + 2) + cap + 2) * sizeof *d->A);
  d->ipiv = malloc((size_t)(cap + 2) * sizeof *d->ipiv);
  d->old = malloc((size_t)4 * cap * sizeof *d->old);
  d->Vk = malloc((size_t)2 * nd * cap * sizeof *d->Vk);
  d->kwr = malloc((size_t)4 * cap * sizeof *d->kwr);
  if (!d->du || !d->Vp || !d->A || !d->ipiv || !d->old || !d->Vk || !d->kwr) return 1;
  d->Zk = d->Vk + (size_t)nd * cap;
  d->kwi = d->kwr + 2 * (size_t)cap;
  double *q = d->du + d->N;
  d->uold = q; q += d->N;
  d->xT = q; q += nd;
  d->fT = q; q += nd;
  d->xW = q; q += nd;
  d->F = q; q += nd;
  d->ft = q; q += nd;
  d->wq = q; q += nd;
  d->aq = q; q += nd;
  d->tmp = q;
  d->MV = d->Vp + (size_t)nd * cap;
  d->b = d->A + (size_t)(cap + 2) * (cap + 2);
  return 0;
}

int orbit_picard_newton(orbit_ctx *c, double W, const double *w, const double *xref, const orbit_arclength *arc,
                        double *u, orbit_solution *sol, nk_report *rep)
{
  memset(rep, 0, sizeof *rep);
  np_data d;
  memset(&d, 0, sizeof d);
  d.c = c;
  d.arc = arc;
  d.nd = c->nd;
  d.N = c->nd + (arc ? 2 : 1);
  d.W = W;
  d.w = w;
  d.xref = xref;
  d.u = u;
  if (!c->sub || c->sub->nd != c->nd) {
    double *f0 = malloc(2 * (size_t)c->nd * sizeof *f0);
    int bad = !f0 || orbit_flow(c, u, 1e-6 * u[c->nd], W, f0 + c->nd, NULL, f0, NULL, NULL, rep->why,
                                 sizeof rep->why);
    if (!bad) bad = orbit_picard_from_modes(c, W, u[c->nd], f0, rep->why, sizeof rep->why);
    free(f0);
    if (bad) return 1;
  }
  d.sub = c->sub;
  int status = 1;
  if (np_alloc(&d)) { snprintf(rep->why, sizeof rep->why, "Newton-Picard: out of memory"); goto done; }
  if (np_iterate(&d, rep)) goto done;
  if ((!arc || c->np_refine_arc) && np_refine(&d)) { snprintf(rep->why, sizeof rep->why, "%.380s", d.err); goto done; }
  if (np_finish(&d, sol)) { snprintf(rep->why, sizeof rep->why, "Newton-Picard: out of memory"); goto done; }
  status = 0;
done:
  np_free(&d);
  return status;
}
