/*
 * dae.c -- the first-order form of the equations of motion (see dae.h).
 *
 * Pattern: column j < nq holds the rows of column j of the system pattern
 * and, for a translation j = tdof[k], the kinematic row nq + k; column
 * nq + k holds the rows of column tdof[k] of the system pattern (damping and
 * the mass on the diagonal) and the kinematic row nq + k.  Force rows come
 * before kinematic rows, so rows stay sorted.
 */
#include "dae.h"

#include <klu.h>
#include <stdlib.h>
#include <string.h>

gallop_dae *dae_create(gallop_system *s)
{
  gallop_dae *d = calloc(1, sizeof *d);
  if (!d) return NULL;
  d->sys = s;
  d->n = s->nq + s->nt;
  int *kin = malloc((size_t)s->nq * sizeof *kin);      /* q index -> k, or -1 */
  d->colptr = malloc(((size_t)d->n + 1) * sizeof *d->colptr);
  d->tmass = malloc(((size_t)s->nt + 1) * sizeof *d->tmass);
  d->qd = malloc((size_t)s->nq * sizeof *d->qd);
  d->r = malloc((size_t)s->nq * sizeof *d->r);
  d->K = malloc((size_t)s->nnz * sizeof *d->K);
  d->C = malloc((size_t)s->nnz * sizeof *d->C);
  if (!kin || !d->colptr || !d->tmass || !d->qd || !d->r || !d->K || !d->C) {
    free(kin);
    dae_free(d);
    return NULL;
  }
  for (int i = 0; i < s->nq; i++) kin[i] = -1;
  for (int k = 0; k < s->nt; k++) kin[s->tdof[k]] = k;
  for (int g = 0; g < 6 * s->nnodes; g++)
    if (s->eq[g] >= 0 && g % 6 < 3) d->tmass[kin[s->eq[g]]] = s->node_mass[g / 6];

  d->colptr[0] = 0;
  for (int j = 0; j < d->n; j++) {
    const int sj = j < s->nq ? j : s->tdof[j - s->nq];
    const sunindextype len = s->colptr[sj + 1] - s->colptr[sj] + (j >= s->nq || kin[j] >= 0);
    d->colptr[j + 1] = d->colptr[j] + len;
  }
  d->nnz = d->colptr[d->n];
  d->rowind = malloc((size_t)d->nnz * sizeof *d->rowind);
  if (!d->rowind) { free(kin); dae_free(d); return NULL; }
  for (int j = 0; j < d->n; j++) {
    const int sj = j < s->nq ? j : s->tdof[j - s->nq];
    sunindextype p = d->colptr[j];
    for (sunindextype t = s->colptr[sj]; t < s->colptr[sj + 1]; t++) d->rowind[p++] = s->rowind[t];
    if (j >= s->nq) d->rowind[p++] = j;
    else if (kin[j] >= 0) d->rowind[p++] = s->nq + kin[j];
  }
  free(kin);
  return d;
}

void dae_free(gallop_dae *d)
{
  if (!d) return;
  free(d->colptr); free(d->rowind); free(d->tmass); free(d->qd); free(d->r); free(d->K); free(d->C);
  free(d->B);
  if (d->klu_sym) {
    klu_common c;
    klu_defaults(&c);
    klu_symbolic *sym = d->klu_sym;
    klu_free_symbolic(&sym, &c);
  }
  free(d);
}

/* qd of the system from the DAE state: v on the translations, theta' on
 * the rotations. */
static void fill_qd(gallop_dae *d, const double *y, const double *yp)
{
  const gallop_system *s = d->sys;
  const int nq = s->nq;
  for (int i = 0; i < nq; i++) d->qd[i] = s->is_trans[i] ? 0.0 : (yp ? yp[i] : 0.0);
  for (int k = 0; k < s->nt; k++) d->qd[s->tdof[k]] = y[nq + k];
}

int dae_jacobians(gallop_dae *d, const double *y, const double *yp, double W,
                  double *r, double *A, double *B)
{
  gallop_system *s = d->sys;
  const int nq = s->nq;
  fill_qd(d, y, yp);
  const gallop_params p = { W, 1.0 };
  const int rc = system_forces(s, y, d->qd, p, d->r, (A || B) ? d->K : NULL, (A || B) ? d->C : NULL, NULL);
  if (rc) return rc;
  if (r) {
    memcpy(r, d->r, (size_t)nq * sizeof *r);
    for (int k = 0; k < s->nt; k++) {
      const int i = s->tdof[k];
      const double vdot = yp ? yp[nq + k] : 0.0;
      r[i] += d->tmass[k] * vdot;
      r[nq + k] = (yp ? yp[i] : 0.0) - y[nq + k];
    }
  }
  if (!A && !B) return 0;
  for (int j = 0; j < d->n; j++) {
    const int vcol = j >= nq;
    const int sj = vcol ? s->tdof[j - nq] : j;
    sunindextype p = d->colptr[j];
    for (sunindextype t = s->colptr[sj]; t < s->colptr[sj + 1]; t++, p++) {
      double a, b;
      if (vcol) {               /* d/dv: damping; d/dv': mass on the diagonal */
        a = d->C[t];
        b = s->rowind[t] == sj ? d->tmass[j - nq] : 0.0;
      } else if (s->is_trans[j]) {
        a = d->K[t];
        b = 0.0;
      } else {                  /* rotation: stiffness and rotational damping */
        a = d->K[t];
        b = d->C[t];
      }
      if (A) A[p] = a;
      if (B) B[p] = b;
    }
    if (p < d->colptr[j + 1]) {  /* the kinematic row */
      if (A) A[p] = vcol ? -1.0 : 0.0;
      if (B) B[p] = vcol ? 0.0 : 1.0;
    }
  }
  return 0;
}

int dae_dW(gallop_dae *d, const double *y, const double *yp, double W, double *rW)
{
  gallop_system *s = d->sys;
  const int nq = s->nq;
  fill_qd(d, y, yp);
  const gallop_params p = { W, 1.0 };
  const int rc = system_forces(s, y, d->qd, p, d->r, NULL, NULL, rW);
  if (!rc) memset(rW + nq, 0, (size_t)s->nt * sizeof *rW);
  return rc;
}

int dae_residual(gallop_dae *d, const double *y, const double *yp, double W, double *r)
{
  return dae_jacobians(d, y, yp, W, r, NULL, NULL);
}

int dae_jacobian(gallop_dae *d, const double *y, const double *yp, double W, double cj, double *J)
{
  if (!d->B && !(d->B = malloc((size_t)d->nnz * sizeof *d->B))) return -1;
  double *B = d->B;
  const int rc = dae_jacobians(d, y, yp, W, NULL, J, B);
  if (rc == 0)
    for (sunindextype p = 0; p < d->nnz; p++) J[p] += cj * B[p];
  return rc;
}

void dae_variable_ids(gallop_dae *d, const double *y, double W, double *id)
{
  gallop_system *s = d->sys;
  double *B = malloc((size_t)d->nnz * sizeof *B);
  for (int j = 0; j < d->n; j++) id[j] = 1.0;
  if (!B || dae_jacobians(d, y, NULL, W, NULL, NULL, B)) { free(B); return; }
  for (int j = 0; j < s->nq; j++) {
    if (s->is_trans[j]) continue;
    int any = 0;
    for (sunindextype p = d->colptr[j]; p < d->colptr[j + 1]; p++) any |= B[p] != 0.0;
    id[j] = any ? 1.0 : 0.0;
  }
  free(B);
}

void dae_state_from_static(const gallop_dae *d, const double *q, double *y)
{
  memcpy(y, q, (size_t)d->sys->nq * sizeof *y);
  memset(y + d->sys->nq, 0, (size_t)d->sys->nt * sizeof *y);
}
