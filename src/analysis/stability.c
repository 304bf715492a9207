/*
 * stability.c -- growth rates along the static branch (see stability.h).
 */
#include "stability.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

stability_ctx *stability_create(gallop_model *m, char *err, size_t errlen)
{
  return stability_create_with(m, MODES_AUTO, err, errlen);
}

stability_ctx *stability_create_with(gallop_model *m, modes_method eigensolver, char *err, size_t errlen)
{
  stability_ctx *c = calloc(1, sizeof *c);
  if (!c) { snprintf(err, errlen, "stability: out of memory"); return NULL; }
  c->m = m;
  c->max_step = 0.5;
  c->eigensolver = eigensolver;
  c->s = system_create(m, err, errlen);
  if (!c->s) { free(c); return NULL; }
  c->d = dae_create(c->s);
  c->q = calloc((size_t)c->s->nq, sizeof *c->q);
  c->qprev = calloc((size_t)c->s->nq, sizeof *c->qprev);
  if (!c->d || !c->q || !c->qprev) {
    snprintf(err, errlen, "stability: out of memory");
    stability_free(c);
    return NULL;
  }
  static_options_default(&c->opt);
  c->opt.steps = m->static_steps > 0 ? m->static_steps : 1;
  static_result res;
  if (static_solve(c->s, c->q, 0.0, &c->opt, &res)) {
    snprintf(err, errlen, "stability: the still-air static solve failed (KINSOL, W = 0 m/s, flag %d): %s",
             res.kin_flag, res.message);
    stability_free(c);
    return NULL;
  }
  c->static_solves++;
  c->W = 0.0;
  if (damping_setup_with(c->d, c->q, c->eigensolver, &c->fit, err, errlen)) {
    stability_free(c);
    return NULL;
  }
  c->ss = static_solver_create(c->s, &c->opt, err, errlen);
  if (!c->ss) { stability_free(c); return NULL; }
  return c;
}

void stability_free(stability_ctx *c)
{
  if (!c) return;
  if (c->ss) static_solver_free(c->ss);
  dae_free(c->d);
  system_free(c->s);
  free(c->q);
  free(c->qprev);
  free(c);
}

int stability_move_to(stability_ctx *c, double W)
{
  const int nq = c->s->nq;
  double *qt = malloc((size_t)nq * sizeof *qt);
  if (!qt) { snprintf(c->err, sizeof c->err, "stability: out of memory"); return -1; }
  double h = W - c->W;
  if (fabs(h) > c->max_step) h = copysign(c->max_step, h);
  const double hmin = 1e-6;
  int rc = 0;
  while (c->W != W) {
    double Wt = c->W + h;
    if ((h > 0 && Wt > W) || (h < 0 && Wt < W) || fabs(W - Wt) < 1e-12) Wt = W;
    /* secant predictor from the last two states, else the current state */
    const double dWp = c->W - c->Wprev;
    for (int i = 0; i < nq; i++)
      qt[i] = c->have_prev && fabs(dWp) > 1e-12 && fabs((Wt - c->W) / dWp) <= 4.0
                  ? c->q[i] + (Wt - c->W) / dWp * (c->q[i] - c->qprev[i])
                  : c->q[i];
    static_result res;
    const gallop_params p = { Wt, 1.0 };
    int src = static_solver_solve(c->ss, qt, p, &res);
    c->static_solves++;
    if (src && c->have_prev) {          /* retry without the predictor */
      memcpy(qt, c->q, (size_t)nq * sizeof *qt);
      src = static_solver_solve(c->ss, qt, p, &res);
      c->static_solves++;
    }
    if (src == 0) {
      /* a jump to another branch: retry with a smaller step to pin it down */
      double drot = 0.0;
      for (int i = 0; i < nq; i++)
        if (!c->s->is_trans[i] && fabs(qt[i] - c->q[i]) > drot) drot = fabs(qt[i] - c->q[i]);
      if (drot > STABILITY_JUMP_ROT) {
        if (fabs(Wt - c->W) > STABILITY_JUMP_MINSTEP) { h *= 0.5; continue; }
        c->jumps++;
        c->jump_W = Wt;
      }
      memcpy(c->qprev, c->q, (size_t)nq * sizeof *qt);
      c->Wprev = c->W;
      c->have_prev = 1;
      memcpy(c->q, qt, (size_t)nq * sizeof *qt);
      c->W = Wt;
      h = W - c->W;
      if (fabs(h) > c->max_step) h = copysign(c->max_step, h);
      continue;
    }
    h *= 0.5;
    if (fabs(h) < hmin) {
      snprintf(c->err, sizeof c->err,
               "stability: the static continuation failed (KINSOL, W = %.6g m/s, flag %d, from the "
               "equilibrium at W = %.6g m/s): %s", Wt, res.kin_flag, c->W, res.message);
      rc = 1;
      break;
    }
  }
  free(qt);
  return rc;
}

int stability_at(stability_ctx *c, double W, stability_point *pt, modes_result *modes)
{
  if (stability_move_to(c, W)) return 1;
  modes_result mr;
  char e2[512];
  if (modes_compute_with(c->d, c->q, W, 0, c->eigensolver, &mr, e2, sizeof e2)) {
    snprintf(c->err, sizeof c->err, "stability: %s", e2);
    return 2;
  }
  c->eigen_solves++;
  const int k = modes_least_stable(&mr);
  memset(pt, 0, sizeof *pt);
  pt->W = W;
  pt->sigma_real = modes_max_real(&mr);
  if (k < 0) {
    pt->sigma = -INFINITY;
    strcpy(pt->type, "none");
  } else {
    pt->sigma = mr.modes[k].sigma;
    pt->freq_hz = mr.modes[k].freq_hz;
    pt->zeta = mr.modes[k].zeta;
    snprintf(pt->type, sizeof pt->type, "%s", mr.modes[k].name);
  }
  if (modes) *modes = mr;
  else modes_result_free(&mr);
  return 0;
}

int stability_sweep(stability_ctx *c, double A, double B, double step,
                    stability_point **pts, int *npts)
{
  *pts = NULL;
  *npts = 0;
  if (!(step > 0) || B < A) {
    snprintf(c->err, sizeof c->err, "stability: bad wind range %g:%g:%g", A, B, step);
    return -1;
  }
  const int n = (int)floor((B - A) / step + 1e-9) + 1;
  *pts = calloc((size_t)n, sizeof **pts);
  if (!*pts) { snprintf(c->err, sizeof c->err, "stability: out of memory"); return -1; }
  for (int k = 0; k < n; k++) {
    const double W = A + k * step;
    if (stability_at(c, W, &(*pts)[k], NULL)) return 1;
    *npts = k + 1;
  }
  return 0;
}
