/*
 * orbit_branch.c -- pseudo-arclength continuation of periodic orbits in W
 * (see orbit_branch.h): the starts (at a Hopf point, from an orbit), one
 * step (predictor, corrector, checks), the special points between two
 * points, and the step control with the scales that follow the orbit.
 */
#include "analysis/orbits/orbit_branch.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void branch_options_default(branch_options *o)
{
  o->A = 0.0;
  o->B = 1e9;
  o->eps = 0.01;
  cont_options_default(&o->step);
  o->step.method = CONT_ARCLENGTH;
  o->step.step = 2.0;
  o->step.max_points = 200;
  o->step.target_iters = 3;
  o->step.min_step_fraction = 1.0 / 64.0;
  o->ds_max = 30.0;
  o->bisections = 4;
  o->theta = 0.5;
  o->rescale = 1;
  o->ds_near = 4.0;
  o->mult_near = 5e-3;
  o->target_residual = 1e-2;
  o->curvature = 1;
}

const char *branch_classify(const branch_point *a, const branch_point *b, int w_turned)
{
  if (a->n_neg != b->n_neg) return "period-doubling";
  if (a->n_cpx != b->n_cpx) return "torus";
  if (a->n_pos != b->n_pos) return w_turned ? "fold" : "branch-point";
  return w_turned ? "fold" : NULL;
}

/* Whether a point (W, A) that lost most of the amplitude of the point
 * (Wc, Ac) is the end of the branch at its Hopf point: Ac already within
 * 4 eps of it, and W within a quarter of the distance from Wc to the Hopf
 * speed that A^2 linear in W through (Wp, Ap) and (Wc, Ac) gives (the
 * square-root law near a Hopf point).  Without that estimate (no point
 * before Wc), only an orbit of at least eps / 10 is. */
static int near_hopf_end(double Wp, double Ap, double Wc, double Ac, double W, double eps, double A)
{
  if (Ac > 4.0 * eps) return 0;
  const double d2 = Ap * Ap - Ac * Ac;
  if (!isfinite(Wp) || !isfinite(Ap) || !(d2 > 0.0)) return A >= 0.1 * eps;
  const double Wh = Wc - Ac * Ac * (Wp - Wc) / d2;
  return fabs(W - Wh) <= 0.25 * fabs(Wc - Wh);
}

/* The continuation's state: the last two points, the predictor, the step. */
typedef struct {
  orbit_ctx *c;
  const branch_options *o;
  branch_fn fn;
  branch_row_fn row;
  void *ctx;
  branch_result *res;
  int index;
  double W;                 /* of the point being measured                      */
  int nd, N;
  double *D;                /* N: the arclength scales (branch_scales)          */
  double *Dold, *scale_keep, *yeq, *xeq;
  double *uprev, *ucur, *unew, *tau, *upred, *tcur;
  int have_t;               /* tcur: the tangent at ucur (orbit_solution.tangent) */
  orbit_solution sol, bis;
  floquet_result fl, flc;   /* the multipliers of the last describe, of ucur     */
  branch_point pcur, pnew;
  double ds, ds_min;
  double W_prev, A_prev;    /* the point before ucur (NaN: unknown)             */
  int prev_orbit;           /* uprev is an orbit (not the Hopf point)           */
  double *curv;             /* N: the predictor's second-order term             */
  int have_curv;
} branch_run_ctx;

enum { STEP_ON, STEP_END, STEP_FAIL, STEP_STOPPED };

static int row_wrap(void *ctx, double t, const double h[5], const double *y)
{
  (void)y;
  branch_run_ctx *b = ctx;
  return b->row ? b->row(b->ctx, b->index, b->W, t, h) : 0;
}

static void fail(branch_run_ctx *b, const char *err)
{
  snprintf(b->res->message, sizeof b->res->message, "branch: %s", err);
}

/* A converged orbit as a branch point: multipliers (kept in b->fl until the
 * next describe) and counts. */
static int describe(branch_run_ctx *b, const orbit_solution *sol, branch_point *p, char *err, size_t errlen)
{
  memset(p, 0, sizeof *p);
  p->W = sol->W;
  p->T = sol->T;
  p->newton_iters = sol->newton_iters;
  p->bifurcation = "";
  floquet_free(&b->fl);
  if (orbit_solution_floquet(b->c, sol, &b->fl, err, errlen)) return 1;
  p->stable = b->fl.stable;
  p->n_pos = b->fl.n_pos;
  p->n_neg = b->fl.n_neg;
  p->n_cpx = b->fl.n_cpx;
  p->max_multiplier = b->fl.max_modulus;
  p->trivial_distance = b->fl.trivial_distance;
  return 0;
}

/*
 * The step cap from the multipliers of the point just accepted (fn) and
 * those of the point before (fp), ds_last the step between them, An and
 * Ac their amplitudes: each non-trivial multiplier matched with the nearest
 * one before.
 *  - Moving towards the unit circle: at most half the arclength to where
 *    its modulus, linear in s, reaches 1 (not below ds_near), so that a
 *    crossing is approached in shorter steps and bisected.
 *  - Outside the circle within mult_near of it, just crossed out or moving
 *    back: at most ds_near, so that a narrow interval where it is outside
 *    (S1 between its two branch points near onset, docs/orbits.md section
 *    4) is walked, not stepped over or left along the crossing branch.
 * Left out: the amplitude's own multiplier near a Hopf point (A below
 * 5 eps), whose distance from 1 goes as A^2 (the amplitude guard of
 * step_control cuts the steps into a Hopf point; away from one it needs
 * none).
 */
double branch_multiplier_cap(const floquet_result *fn, const floquet_result *fp, const branch_options *o,
                             double ds_last, double An, double Ac)
{
  double cap = INFINITY;
  for (int i = 0; i < fn->n; i++) {
    if (i == fn->trivial) continue;
    const double dn = hypot(fn->re[i], fn->im[i]) - 1.0;
    int jbest = -1;
    double best = INFINITY;
    for (int j = 0; j < fp->n; j++) {
      const double d = hypot(fn->re[i] - fp->re[j], fn->im[i] - fp->im[j]);
      if (j != fp->trivial && d < best) { best = d; jbest = j; }
    }
    if (jbest < 0) continue;
    const double dp = hypot(fp->re[jbest], fp->im[jbest]) - 1.0;
    if (dp * dn > 0.0 && An > 0.0 && Ac > 0.0 && Ac < 5.0 * o->eps && An < 5.0 * o->eps &&
        fabs(log(fabs(dn / dp)) - 2.0 * log(An / Ac)) < 0.25)
      continue;
    /* near and outside: only just out, or on its way back; one that moves
     * away from the circle (a torus crossing's pair beyond it) leaves the
     * steps free, or they would crawl at ds_near for as long as it stays
     * within mult_near (the three-span section past its torus point) */
    if (dn > 0.0 && dn < o->mult_near && (dp <= 0.0 || dn < dp)) cap = fmin(cap, o->ds_near);
    if (dp * dn <= 0.0 || fabs(dn) >= fabs(dp)) continue;   /* crossed, or moving away */
    const double s_cross = ds_last * fabs(dn) / (fabs(dp) - fabs(dn));
    cap = fmin(cap, fmax(o->ds_near, 0.5 * s_cross));
  }
  return cap;
}

/* The measures of a solution (the equilibrium moved to its W); rescale: the
 * unknowns' scales from the same period (an accepted point). */
static int measure(branch_run_ctx *b, const orbit_solution *sol, branch_point *p, int rescale, char *err,
                   size_t errlen)
{
  if (orbit_move_to(b->c, sol->W, err, errlen)) return 1;
  b->W = sol->W;
  orbit_row_fn rw = b->row ? row_wrap : NULL;
  return rescale ? orbit_measure_rescale(b->c, sol->x, sol->T, sol->W, &p->m, rw, b, err, errlen)
                 : orbit_measure(b->c, sol->x, sol->T, sol->W, &p->m, rw, b, err, errlen);
}

static int emit(branch_run_ctx *b, branch_point *p)
{
  p->index = b->index++;
  b->res->points++;
  b->res->W_end = p->W;
  return b->fn ? b->fn(b->ctx, p) : 0;
}

/* u = (x, T, W) of a solution */
static void pack(const orbit_solution *sol, int nd, double *u)
{
  memcpy(u, sol->x, (size_t)nd * sizeof *u);
  u[nd] = sol->T;
  u[nd + 1] = sol->W;
}

/*
 * The arclength scales D at the orbit u (c->scale: its kinds' sizes, and the
 * equilibrium at its W): 1 unit of arclength is 1 % of the orbit's size in
 * the state (each unknown over its kind's size s_k, the whole over the
 * orbit's own norm R = |(x - x_eq) / s|), 1 % of T, 1 % of W; the state and
 * T weighted by sqrt(2 theta), W by sqrt(2 (1 - theta)) (BifurcationKit's
 * theta; 0.5: equal shares).  Both parts are relative, so W keeps its share
 * of a step however large the orbit grows (docs/orbits.md section 4).
 */
static void branch_scales(branch_run_ctx *b, const double *u)
{
  orbit_ctx *c = b->c;
  const int nd = b->nd;
  dae_state_from_static(c->d, c->sc->q, b->yeq);
  orbit_section(c, b->yeq, b->xeq);
  double R = 0.0;
  for (int k = 0; k < nd; k++) R += pow((u[k] - b->xeq[k]) / c->scale[k], 2);
  R = sqrt(R);
  if (!(R > 0.0)) R = 1.0;
  const double wx = sqrt(2.0 * b->o->theta), wW = sqrt(2.0 * (1.0 - b->o->theta));
  for (int k = 0; k < nd; k++) b->D[k] = wx * 100.0 / (c->scale[k] * R);
  b->D[nd] = wx * 100.0 / u[nd];
  b->D[nd + 1] = wW * 100.0 / fmax(fabs(u[nd + 1]), 1.0);
}

/* New scales at the accepted point ucur (rescale on), and the stored
 * tangent carried into them: t_k D'_k / D_k, normed. */
static void branch_rescale(branch_run_ctx *b)
{
  if (!b->o->rescale) return;
  memcpy(b->Dold, b->D, (size_t)b->N * sizeof *b->D);
  branch_scales(b, b->ucur);
  if (!b->have_t) return;
  double n = 0.0;
  for (int k = 0; k < b->N; k++) {
    b->tcur[k] *= b->D[k] / b->Dold[k];
    n += b->tcur[k] * b->tcur[k];
  }
  n = sqrt(n);
  for (int k = 0; k < b->N; k++) b->tcur[k] /= n;
}

/* The corrector from u0 + s tau / D (arclength s along tau from u0). */
static int corrector(branch_run_ctx *b, const double *u0, const double *tau, double s, orbit_solution *sol)
{
  const int nd = b->nd;
  for (int k = 0; k < b->N; k++) b->upred[k] = u0[k] + (s * tau[k] + (b->have_curv ? s * s * b->curv[k] : 0.0)) / b->D[k];
  const orbit_arclength arc = { tau, b->D, b->upred };
  return orbit_solve_arc(b->c, b->upred[nd + 1], b->upred, b->upred[nd], &arc, sol);
}

static void secant(const branch_run_ctx *b, const double *ua, const double *ub, double *tau)
{
  double n = 0.0;
  for (int k = 0; k < b->N; k++) {
    tau[k] = (ub[k] - ua[k]) * b->D[k];
    n += tau[k] * tau[k];
  }
  n = sqrt(n);
  for (int k = 0; k < b->N; k++) tau[k] /= n;
}

/* A solved orbit (b->sol) as the current point: described, measured (its
 * scales kept), u and the tangent stored, emitted. */
static int take_point(branch_run_ctx *b, double *u)
{
  char err[512];
  if (describe(b, &b->sol, &b->pcur, err, sizeof err) || measure(b, &b->sol, &b->pcur, 1, err, sizeof err)) {
    fail(b, err);
    return STEP_FAIL;
  }
  floquet_free(&b->flc);
  b->flc = b->fl;
  memset(&b->fl, 0, sizeof b->fl);
  pack(&b->sol, b->nd, u);
  b->have_t = b->sol.tangent != NULL;
  if (b->have_t) memcpy(b->tcur, b->sol.tangent, (size_t)b->N * sizeof *b->tcur);
  return emit(b, &b->pcur) ? STEP_STOPPED : STEP_ON;
}

/* The start from a given orbit: the orbit solved at W0 (point 0, uprev),
 * a second one at W0 + dir dW by orbit_solve from the first (point 1,
 * ucur), dW = step / D_W (one first step in W alone); their secant is the
 * first tangent, so the steps go on in the direction dir. */
static int start_from_orbit(branch_run_ctx *b, double W0, const double *x0, double T0, int dir)
{
  orbit_ctx *c = b->c;
  char err[512];
  if (orbit_move_to(c, W0, err, sizeof err)) { fail(b, err); return STEP_FAIL; }
  if (orbit_solve(c, W0, x0, T0, &b->sol)) {
    snprintf(err, sizeof err, "the start orbit at W = %g m/s: %.400s", W0, b->sol.why);
    fail(b, err);
    return STEP_FAIL;
  }
  int rs = take_point(b, b->uprev);
  if (rs != STEP_ON) return rs;
  branch_scales(b, b->uprev);
  const double W1 = W0 + dir * b->o->step.step / b->D[b->nd + 1];
  if (orbit_move_to(c, W1, err, sizeof err)) { fail(b, err); return STEP_FAIL; }
  orbit_solution first = b->sol;
  memset(&b->sol, 0, sizeof b->sol);
  const int bad = orbit_solve(c, W1, first.x, first.T, &b->sol);
  orbit_solution_free(&first);
  if (bad) {
    b->res->failed = 1;
    snprintf(err, sizeof err, "the second orbit, at W = %g m/s (%s from the start): %.400s", W1,
             dir > 0 ? "up" : "down", b->sol.why);
    fail(b, err);
    return STEP_FAIL;
  }
  rs = take_point(b, b->ucur);
  b->have_t = 0;            /* orbit_solve gives none: the secant */
  b->prev_orbit = 1;
  if (rs == STEP_ON) branch_scales(b, b->ucur);
  b->W_prev = b->A_prev = NAN;
  return rs;
}

/* The Hopf end of the branch at W_h (emitted as point 0, amplitude 0) and
 * the first orbit: the corrector along the mode start of amplitude eps. */
static int start_at_hopf(branch_run_ctx *b, double W_h)
{
  orbit_ctx *c = b->c;
  const int nd = b->nd;
  char err[512], name[64];
  double Th;
  if (orbit_start_mode(c, W_h, NULL, b->o->eps, b->unew, &Th, name, sizeof name, err, sizeof err)) {
    snprintf(b->res->message, sizeof b->res->message, "branch: start at the Hopf point W = %g m/s: %s", W_h, err);
    return STEP_FAIL;
  }
  dae_state_from_static(c->d, c->sc->q, b->yeq);
  orbit_section(c, b->yeq, b->uprev);
  b->uprev[nd] = b->unew[nd] = Th;
  b->uprev[nd + 1] = b->unew[nd + 1] = W_h;
  branch_scales(b, b->unew);
  memset(&b->pcur, 0, sizeof b->pcur);
  b->pcur.W = W_h;
  b->pcur.T = Th;
  b->pcur.bifurcation = "hopf";
  b->pcur.max_multiplier = 1.0;
  if (emit(b, &b->pcur)) return STEP_STOPPED;
  secant(b, b->uprev, b->unew, b->tau);
  double s0 = 0.0;
  for (int k = 0; k < b->N; k++) s0 += b->tau[k] * (b->unew[k] - b->uprev[k]) * b->D[k];
  if (corrector(b, b->uprev, b->tau, s0, &b->sol)) {
    snprintf(b->res->message, sizeof b->res->message, "branch: first orbit near the Hopf point: %.600s", b->sol.why);
    return STEP_FAIL;
  }
  const int rs = take_point(b, b->ucur);
  if (rs == STEP_ON) branch_rescale(b);
  b->W_prev = W_h;
  b->A_prev = 0.0;
  return rs;
}

/* Bisection in the arclength between ucur (s = 0) and unew (s = ds) for the
 * special point kind: on the multiplier counts, or, for a fold seen only in
 * W, on the sign of the tangent's W component (of the W change from ucur
 * without tangents).  A fold is kept only where a bisected point lies
 * beyond both ends in W (else it is a branch point, or nothing).  Emits
 * the last bisected point as kind, else marks pnew.  STEP_ON, or
 * STEP_STOPPED. */
static int locate_special(branch_run_ctx *b, const char *kind, int by_tangent, double tw_cur)
{
  const int nd = b->nd;
  const branch_point *pc = &b->pcur, *pn = &b->pnew;
  const int counts = pn->n_pos != pc->n_pos || pn->n_neg != pc->n_neg || pn->n_cpx != pc->n_cpx;
  const double dWprev = b->ucur[nd + 1] - b->uprev[nd + 1];
  double slo = 0.0, shi = b->ds;
  int have = 0;
  branch_point pb;
  char err[512];
  /* a fold must show in W itself: some point between beyond both ends in
   * the direction of travel (a tangent near a branch point, where the
   * bordered matrix is nearly singular, can flip its W sign alone) */
  const double dir = isfinite(tw_cur) ? (tw_cur > 0.0 ? 1.0 : -1.0) : (dWprev > 0.0 ? 1.0 : -1.0);
  const double Wends = dir * fmax(dir * b->ucur[nd + 1], dir * b->unew[nd + 1]);
  double Wext = -INFINITY;  /* dir * the farthest W between */
  /* the counts decide each half: Newton-Picard's multipliers refined as a
   * single orbit's (one SRR step per point does for the steps, not for a
   * crossing's place: S1's torus point came 0.014 m/s off) */
  b->c->np_refine_arc = 1;
  for (int j = 0; j < b->o->bisections; j++) {
    const double sm = 0.5 * (slo + shi);
    orbit_solution_free(&b->bis);
    if (corrector(b, b->ucur, b->tau, sm, &b->bis)) break;
    if (describe(b, &b->bis, &pb, err, sizeof err)) break;
    int same_as_lo;
    if (counts)
      same_as_lo = pb.n_pos == pc->n_pos && pb.n_neg == pc->n_neg && pb.n_cpx == pc->n_cpx;
    else if (by_tangent && b->bis.tangent)
      same_as_lo = b->bis.tangent[nd + 1] * tw_cur > 0.0;
    else  /* W still moving as from uprev to ucur */
      same_as_lo = (b->bis.W - b->ucur[nd + 1]) * dWprev > 0.0 && (b->unew[nd + 1] - b->bis.W) * dWprev < 0.0;
    if (same_as_lo) slo = sm;
    else shi = sm;
    have = 1;
    Wext = fmax(Wext, dir * b->bis.W);
  }
  b->c->np_refine_arc = 0;
  /* beyond by more than the correctors' noise in W (1e-7 of W seen on the
   * Den Hartog test cable near onset, where the branch is nearly flat in W) */
  if (!strcmp(kind, "fold") && have && !(Wext > dir * Wends + 1e-6 * fabs(Wends))) {
    if (!counts) return STEP_ON;   /* not a fold, nothing else either */
    kind = "branch-point";
  }
  if (have && measure(b, &b->bis, &pb, 0, err, sizeof err)) have = 0;
  if (!have) {
    b->pnew.bifurcation = kind;
    return STEP_ON;
  }
  pb.bifurcation = kind;
  return emit(b, &pb) ? STEP_STOPPED : STEP_ON;
}

/* The next step length after an accepted step: aimed at target_iters Newton
 * iterations (dense) or a predictor residual of target_residual
 * (Newton-Picard), within a factor
 * 2, at most ds_max and the multipliers' cap
 * (branch_multiplier_cap); towards a Hopf point at most half of the amplitude,
 * extrapolated along the last step. */
static void step_control(branch_run_ctx *b)
{
  const branch_options *o = b->o;
  const int it = b->sol.newton_iters;
  const double cap = branch_multiplier_cap(&b->fl, &b->flc, o, b->ds, b->pnew.m.amplitude_quarter,
                                           b->pcur.m.amplitude_quarter);
  /* Newton-Picard: its iterations contract at the Picard part's rate
   * whatever the step, and they are plain flows, so the step is keyed on
   * the predictor's residual (about ds^2 for the tangent predictor), aimed
   * at target_residual */
  const double r0 = b->sol.residual0;
  const double f = b->sol.picard ? (r0 > 0.0 ? sqrt(o->target_residual / r0) : 2.0)
                   : it > 0 ? (double)o->step.target_iters / it : 2.0;
  b->ds = fmin(b->ds * fmin(2.0, fmax(0.5, f)), o->ds_max);
  b->ds = fmin(b->ds, fmax(cap, b->ds_min));
  /* the amplitude falling: the end test (below eps / 2) must see it vanish,
   * not a long step pass the Hopf point onto the same orbits with the
   * opposite phase (W turning back: a false fold) */
  const double dA = b->pnew.m.amplitude_quarter - b->pcur.m.amplitude_quarter;
  if (dA < 0.0) {
    double s_last = 0.0;
    for (int i = 0; i < b->N; i++) s_last += pow((b->unew[i] - b->ucur[i]) * b->D[i], 2);
    s_last = sqrt(s_last);
    const double ds_half = 0.5 * b->pnew.m.amplitude_quarter * s_last / -dA;
    if (s_last > 0.0 && b->ds > ds_half) b->ds = fmax(ds_half, b->ds_min);
  }
}

/* A rejected corrector or candidate: half the step, or the end of the
 * branch below the smallest one (msg: why). */
static int step_back(branch_run_ctx *b, const char *msg)
{
  memcpy(b->c->scale, b->scale_keep, (size_t)b->nd * sizeof *b->scale_keep);
  b->ds *= 0.5;
  if (b->ds >= b->ds_min) return STEP_ON;
  b->res->failed = 1;
  snprintf(b->res->message, sizeof b->res->message, "branch: %s", msg);
  return STEP_FAIL;
}

/* The predictor's second-order term (o->curvature): with the tangent t at
 * ucur and the point before it h away (scaled), the curve U(s) = U + s t +
 * s^2 c through both, c = (U_prev - U + h t) / h^2 (current scales); the
 * tangent predictor's error is O(ds^2) along a curved branch (the orbit
 * grows like a power of W), this one's O(ds^3).  Not from the Hopf point
 * (the branch is vertical there) nor without a tangent. */
static void branch_curvature(branch_run_ctx *b)
{
  b->have_curv = 0;
  if (!b->o->curvature || !b->have_t || !b->prev_orbit) return;
  double h = 0.0;
  for (int k = 0; k < b->N; k++) h += pow((b->uprev[k] - b->ucur[k]) * b->D[k], 2);
  h = sqrt(h);
  if (!(h > 0.0)) return;
  for (int k = 0; k < b->N; k++) b->curv[k] = ((b->uprev[k] - b->ucur[k]) * b->D[k] + h * b->tau[k]) / (h * h);
  b->have_curv = 1;
}

/* One step from ucur: STEP_ON (a point, or a shorter step to try), STEP_END,
 * STEP_FAIL or STEP_STOPPED. */
static int branch_step(branch_run_ctx *b)
{
  const int nd = b->nd;
  const branch_options *o = b->o;
  char err[700];
  if (b->have_t) memcpy(b->tau, b->tcur, (size_t)b->N * sizeof *b->tau);
  else secant(b, b->uprev, b->ucur, b->tau);
  branch_curvature(b);
  const double tw_cur = b->have_t ? b->tcur[nd + 1] : NAN;
  memcpy(b->scale_keep, b->c->scale, (size_t)nd * sizeof *b->scale_keep);
  orbit_solution_free(&b->sol);
  if (corrector(b, b->ucur, b->tau, b->ds, &b->sol)) {
    snprintf(err, sizeof err, "the corrector failed at W = %.6g m/s with the smallest step (loss of "
             "convergence): %.500s", b->upred[nd + 1], b->sol.why);
    return step_back(b, err);
  }
  if (describe(b, &b->sol, &b->pnew, err, sizeof err) || measure(b, &b->sol, &b->pnew, 1, err, sizeof err)) {
    fail(b, err);
    return STEP_FAIL;
  }
  pack(&b->sol, nd, b->unew);
  const double Acur = b->pcur.m.amplitude_quarter, Anew = b->pnew.m.amplitude_quarter;
  /* Most of the amplitude lost in one step, away from where the last two
   * points put the Hopf point (A^2 linear in W there): the corrector went
   * past the Hopf point onto the static equilibrium (which solves the
   * shooting equations for any T).  A shorter step instead. */
  if (Anew < 0.25 * Acur && !near_hopf_end(b->W_prev, b->A_prev, b->ucur[nd + 1], Acur, b->sol.W, o->eps, Anew)) {
    snprintf(err, sizeof err, "at W = %.6g m/s the amplitude falls from %.4g to %.4g m even with the smallest step "
             "(the static equilibrium, not an orbit)", b->sol.W, Acur, Anew);
    return step_back(b, err);
  }
  /* W turned back: the tangents' W components differ in sign (both along
   * the travel), or, without a tangent at both, the secants' W changes do */
  const double tw_new = b->sol.tangent ? b->sol.tangent[nd + 1] : NAN;
  const int by_tangent = isfinite(tw_cur) && isfinite(tw_new);
  const int w_turned = by_tangent ? tw_cur * tw_new < 0.0
                                  : (b->unew[nd + 1] - b->ucur[nd + 1]) * (b->ucur[nd + 1] - b->uprev[nd + 1]) < 0.0;
  const char *kind = branch_classify(&b->pcur, &b->pnew, w_turned);
  /* the bisection's describes overwrite b->fl: pnew's multipliers first */
  floquet_result fl_new = b->fl;
  memset(&b->fl, 0, sizeof b->fl);
  if (kind && locate_special(b, kind, by_tangent, tw_cur) == STEP_STOPPED) {
    floquet_free(&fl_new);
    return STEP_STOPPED;
  }
  floquet_free(&b->fl);
  b->fl = fl_new;
  const int out = b->sol.W < o->A || b->sol.W > o->B;
  const int back = Anew < 0.5 * o->eps && Anew < Acur;
  if (out || back || b->res->points + 1 >= o->step.max_points) {
    if (!b->pnew.bifurcation[0]) b->pnew.bifurcation = back ? "hopf" : "end";
    emit(b, &b->pnew);
    return STEP_END;
  }
  if (emit(b, &b->pnew)) return STEP_STOPPED;
  step_control(b);
  floquet_free(&b->flc);
  b->flc = b->fl;           /* ucur's multipliers from here on */
  memset(&b->fl, 0, sizeof b->fl);
  b->have_t = b->sol.tangent != NULL;
  if (b->have_t) memcpy(b->tcur, b->sol.tangent, (size_t)b->N * sizeof *b->tcur);
  b->W_prev = b->ucur[nd + 1];
  b->A_prev = Acur;
  memcpy(b->uprev, b->ucur, (size_t)b->N * sizeof *b->ucur);
  memcpy(b->ucur, b->unew, (size_t)b->N * sizeof *b->ucur);
  b->pcur = b->pnew;
  b->prev_orbit = 1;
  branch_rescale(b);
  return STEP_ON;
}

static void branch_ctx_free(branch_run_ctx *b)
{
  orbit_solution_free(&b->sol);
  orbit_solution_free(&b->bis);
  floquet_free(&b->fl);
  floquet_free(&b->flc);
  free(b->D);
}

static int branch_ctx_init(branch_run_ctx *b, orbit_ctx *c, const branch_options *o, branch_fn fn,
                           branch_row_fn row, void *ctx, branch_result *res)
{
  memset(b, 0, sizeof *b);
  memset(res, 0, sizeof *res);
  b->c = c;
  b->o = o;
  b->fn = fn;
  b->row = row;
  b->ctx = ctx;
  b->res = res;
  b->nd = c->nd;
  b->N = c->nd + 2;
  const size_t N = (size_t)b->N;
  /* one block: D, Dold, uprev, ucur, unew, tau, upred, tcur, curv (N each), the
   * kept scales and x_eq (nd each), y_eq (n) */
  b->D = malloc((9 * N + 2 * (size_t)c->nd + (size_t)c->n) * sizeof *b->D);
  if (!b->D) {
    snprintf(res->message, sizeof res->message, "branch: out of memory");
    return 1;
  }
  double *p = b->D + N;
  b->Dold = p; p += N;
  b->uprev = p; p += N;
  b->ucur = p; p += N;
  b->unew = p; p += N;
  b->tau = p; p += N;
  b->upred = p; p += N;
  b->tcur = p; p += N;
  b->curv = p; p += N;
  b->scale_keep = p; p += c->nd;
  b->xeq = p; p += c->nd;
  b->yeq = p;
  b->ds = o->step.step;
  b->ds_min = o->step.step * o->step.min_step_fraction;
  b->W_prev = b->A_prev = NAN;
  return 0;
}

/* From the Hopf point W_h (x0 NULL), or from the orbit (x0, T0) at W_h in
 * the direction dir (+1 up, -1 down in W). */
static int branch_go(orbit_ctx *c, double W_h, const double *x0, double T0, int dir, const branch_options *o,
                     branch_fn fn, branch_row_fn row, void *ctx, branch_result *res)
{
  branch_run_ctx b;
  if (branch_ctx_init(&b, c, o, fn, row, ctx, res)) return 1;
  int rs = x0 ? start_from_orbit(&b, W_h, x0, T0, dir) : start_at_hopf(&b, W_h);
  while (rs == STEP_ON && res->points < o->step.max_points) rs = branch_step(&b);
  branch_ctx_free(&b);
  return rs == STEP_FAIL ? 1 : 0;
}

int branch_run(orbit_ctx *c, double W_h, const branch_options *o, branch_fn fn, branch_row_fn row,
               void *ctx, branch_result *res)
{
  return branch_go(c, W_h, NULL, NAN, 0, o, fn, row, ctx, res);
}

int branch_run_from_orbit(orbit_ctx *c, double W, const double *x, double T, int direction,
                          const branch_options *o, branch_fn fn, branch_row_fn row, void *ctx, branch_result *res)
{
  return branch_go(c, W, x, T, direction < 0 ? -1 : +1, o, fn, row, ctx, res);
}
