/*
 * modes_arpack.c -- shift-invert Arnoldi (ARPACK) with a KLU factorization
 * of A - sigma M for the eigenvalues of the linearization nearest a real
 * shift (see modes_arpack.h).
 */
#include "modes_arpack.h"

#include <klu.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "modes.h"

/* ARPACK (Fortran 77): character arguments of fixed length, hidden lengths
 * passed last; LOGICAL as int. */
extern void dnaupd_(int *ido, const char *bmat, const int *n, const char *which, const int *nev,
                    const double *tol, double *resid, const int *ncv, double *v, const int *ldv,
                    int *iparam, int *ipntr, double *workd, double *workl, const int *lworkl,
                    int *info, size_t lbmat, size_t lwhich);
extern void dneupd_(const int *rvec, const char *howmny, int *select, double *dr, double *di,
                    double *z, const int *ldz, const double *sigmar, const double *sigmai,
                    double *workev, const char *bmat, const int *n, const char *which,
                    const int *nev, const double *tol, double *resid, const int *ncv, double *v,
                    const int *ldv, int *iparam, int *ipntr, double *workd, double *workl,
                    const int *lworkl, int *info, size_t lhowmny, size_t lbmat, size_t lwhich);

static double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/* E_t > E_c + E_n + E_o for the shape with real and imaginary parts
 * (xr, xi) of the q part (modes.h rule; c, n, o orthonormal, so the sum of
 * the three translational measures is sum_i m_i |u_i|^2). */
static int torsion_dominated(const gallop_system *s, const double *q, const double *xr,
                             const double *xi)
{
  const gallop_model *m = s->model;
  const int N = m->nnodes;
  double x0[3], xN[3], R[9], c[3];
  system_node_state(s, q, 0, x0, R);
  system_node_state(s, q, N - 1, xN, R);
  for (int k = 0; k < 3; k++) c[k] = xN[k] - x0[k];
  const double L = sqrt(dot3(c, c));
  if (L > 0) for (int k = 0; k < 3; k++) c[k] /= L;
  double Etr = 0.0, Et = 0.0;
  for (int i = 0; i < N; i++) {
    const double mi = s->node_mass[i];
    const double Ji = m->rotary_inertia > 0 ? m->rotary_inertia * s->trib[i]
                                            : (m->has_aero ? mi * 0.125 * m->D * m->D : 0.0);
    double wr[3] = { 0, 0, 0 }, wi[3] = { 0, 0, 0 };
    for (int k = 0; k < 3; k++) {
      const int e = s->eq[6 * i + k], r = s->eq[6 * i + 3 + k];
      if (e >= 0) Etr += mi * (xr[e] * xr[e] + (xi ? xi[e] * xi[e] : 0.0));
      if (r >= 0) { wr[k] = xr[r]; wi[k] = xi ? xi[r] : 0.0; }
    }
    const double *T = s->Tnode + 9 * i;
    double tr = 0.0, ti = 0.0;
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) {
        tr += c[a] * T[3 * a + b] * wr[b];
        ti += c[a] * T[3 * a + b] * wi[b];
      }
    Et += Ji * (tr * tr + ti * ti);
  }
  return Et > Etr;
}


/* Sort by increasing distance from the shift (insertion sort: a few tens). */
static void sort_by_distance(arpack_eig *e, int n, double shift)
{
  for (int i = 1; i < n; i++) {
    const arpack_eig key = e[i];
    const double dk = hypot(key.sigma - shift, key.omega);
    int j = i - 1;
    while (j >= 0 && hypot(e[j].sigma - shift, e[j].omega) > dk) {
      e[j + 1] = e[j];
      j--;
    }
    e[j + 1] = key;
  }
}

int modes_arpack_compute(gallop_dae *d, const double *q, double W, int nev, int ncv,
                         double sigma0, double tol, arpack_result *res, char *err, size_t errlen)
{
  gallop_system *s = d->sys;
  const int n = d->n;
  const sunindextype nnz = d->nnz;
  memset(res, 0, sizeof *res);
  res->n = n;
  if (nev < 1 || nev > n - 2) {
    snprintf(err, errlen, "modes_arpack: nev = %d out of range (1..%d)", nev, n - 2);
    return -1;
  }
  if (ncv <= 0) ncv = 2 * nev + 1 > 40 ? 2 * nev + 1 : 40;
  if (ncv < nev + 2) ncv = nev + 2;
  if (ncv > n) ncv = n;
  const int lworkl = 3 * ncv * ncv + 6 * ncv;
  double *y = calloc((size_t)n, sizeof *y);
  double *Av = malloc((size_t)nnz * sizeof *Av), *Bv = malloc((size_t)nnz * sizeof *Bv);
  double *Sv = malloc((size_t)nnz * sizeof *Sv);
  int *Ap = malloc(((size_t)n + 1) * sizeof *Ap), *Ai = malloc((size_t)nnz * sizeof *Ai);
  double *resid = malloc((size_t)n * sizeof *resid);
  double *V = malloc((size_t)n * ncv * sizeof *V);
  double *workd = malloc(3 * (size_t)n * sizeof *workd);
  double *workl = malloc((size_t)lworkl * sizeof *workl);
  double *dr = malloc(((size_t)nev + 1) * sizeof *dr), *di = malloc(((size_t)nev + 1) * sizeof *di);
  double *Z = malloc((size_t)n * ((size_t)nev + 1) * sizeof *Z);
  double *workev = malloc(3 * (size_t)ncv * sizeof *workev);
  int *select = calloc((size_t)ncv, sizeof *select);
  klu_symbolic *Sym = NULL;
  klu_numeric *Num = NULL;
  klu_common Common;
  int rc = 0;
  if (!y || !Av || !Bv || !Sv || !Ap || !Ai || !resid || !V || !workd || !workl || !dr || !di || !Z ||
      !workev || !select) {
    snprintf(err, errlen, "modes_arpack: out of memory (n = %d)", n);
    rc = -1;
    goto done;
  }
  dae_state_from_static(d, q, y);
  rc = dae_jacobians(d, y, NULL, W, NULL, Av, Bv);
  if (rc) {
    snprintf(err, errlen, "modes_arpack: the assembly failed at W = %g m/s (system_forces code %d)", W, rc);
    goto done;
  }
  /* A - sigma M = A + sigma B, on the CSC pattern (int copies for klu_) */
  for (int j = 0; j <= n; j++) Ap[j] = (int)d->colptr[j];
  for (sunindextype p = 0; p < nnz; p++) {
    Ai[p] = (int)d->rowind[p];
    Sv[p] = Av[p] + sigma0 * Bv[p];
  }
  klu_defaults(&Common);
  Sym = klu_analyze(n, Ap, Ai, &Common);
  if (Sym) Num = klu_factor(Ap, Ai, Sv, Sym, &Common);
  if (!Sym || !Num) {
    snprintf(err, errlen, "modes_arpack: KLU failed on A - sigma M (sigma = %g, status %d)", sigma0,
             Common.status);
    rc = -3;
    goto done;
  }

  int ido = 0, info = 0, iparam[11] = { 0 }, ipntr[14] = { 0 };
  iparam[0] = 1;               /* exact shifts */
  iparam[2] = 1000;            /* maximum restarts */
  iparam[6] = 1;               /* mode 1 on OP = (A - sigma M)^-1 M */
  for (;;) {
    dnaupd_(&ido, "I", &n, "LM", &nev, &tol, resid, &ncv, V, &n, iparam, ipntr, workd, workl, &lworkl,
            &info, 1, 2);
    if (ido != -1 && ido != 1) break;
    const double *x = workd + ipntr[0] - 1;
    double *out = workd + ipntr[1] - 1;
    /* out = M x = -B x */
    memset(out, 0, (size_t)n * sizeof *out);
    for (int j = 0; j < n; j++) {
      const double xj = x[j];
      if (xj == 0.0) continue;
      for (int p = Ap[j]; p < Ap[j + 1]; p++) out[Ai[p]] -= Bv[p] * xj;
    }
    if (!klu_solve(Sym, Num, n, 1, out, &Common)) {
      snprintf(err, errlen, "modes_arpack: klu_solve failed (status %d)", Common.status);
      rc = -3;
      goto done;
    }
  }
  res->iterations = iparam[2];
  res->nops = iparam[8];
  if (info != 0 && info != 1) {   /* 1: maximum restarts, the converged ones kept */
    snprintf(err, errlen, "modes_arpack: dnaupd failed at W = %g m/s (info = %d)", W, info);
    rc = -4;
    goto done;
  }
  const int rvec = 1;
  const double zero = 0.0;
  int ierr = 0;
  dneupd_(&rvec, "A", select, dr, di, Z, &n, &zero, &zero, workev, "I", &n, "LM", &nev, &tol, resid,
          &ncv, V, &n, iparam, ipntr, workd, workl, &lworkl, &ierr, 1, 1, 2);
  if (ierr != 0) {
    snprintf(err, errlen, "modes_arpack: dneupd failed at W = %g m/s (info = %d)", W, ierr);
    rc = -4;
    goto done;
  }
  const int nconv = iparam[4];
  res->nconv = nconv;
  res->eig = calloc((size_t)(nconv > 0 ? nconv : 1), sizeof *res->eig);
  if (!res->eig) { snprintf(err, errlen, "modes_arpack: out of memory"); rc = -1; goto done; }
  int ne = 0;
  for (int j = 0; j < nconv && j <= nev; j++) {
    const double nr = dr[j], ni = di[j], m2 = nr * nr + ni * ni;
    if (!(m2 > 0)) continue;
    /* s = sigma0 + 1/nu */
    const double sr = sigma0 + nr / m2, si = -ni / m2;
    const int pair = ni != 0.0 && j + 1 <= nev;
    if (hypot(sr, si) > MODES_S_MAX) { j += pair; continue; }
    arpack_eig *e = &res->eig[ne];
    const double *xr = Z + (size_t)n * j, *xi = pair ? Z + (size_t)n * (j + 1) : NULL;
    e->sigma = sr;
    e->omega = fabs(si);
    e->oscillatory = pair && fabs(si) > MODES_OSC_TOL * hypot(sr, si);
    if (!e->oscillatory) e->omega = 0.0;
    e->freq_hz = e->omega / (2.0 * M_PI);
    e->spurious = e->oscillatory && !(s->model->rotary_inertia > 0) && torsion_dominated(s, q, xr, xi);
    ne++;
    if (pair && e->oscillatory) j++;   /* the conjugate */
    else if (pair) {                   /* a rounding-split real pair: keep both */
      arpack_eig *e2 = &res->eig[ne++];
      *e2 = *e;
      j++;
    }
  }
  res->neig = ne;
  sort_by_distance(res->eig, ne, sigma0);
done:
  if (Num) klu_free_numeric(&Num, &Common);
  if (Sym) klu_free_symbolic(&Sym, &Common);
  free(y); free(Av); free(Bv); free(Sv); free(Ap); free(Ai); free(resid); free(V); free(workd);
  free(workl); free(dr); free(di); free(Z); free(workev); free(select);
  if (rc) arpack_result_free(res);
  return rc;
}

void arpack_result_free(arpack_result *r)
{
  if (!r) return;
  free(r->eig);
  r->eig = NULL;
  r->neig = 0;
}

int arpack_least_stable(const arpack_result *r)
{
  int best = -1;
  for (int k = 0; k < r->neig; k++)
    if (r->eig[k].oscillatory && !r->eig[k].spurious && (best < 0 || r->eig[k].sigma > r->eig[best].sigma))
      best = k;
  return best;
}
