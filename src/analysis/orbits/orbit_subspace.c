/*
 * orbit_subspace.c -- the dominant subspace of the monodromy by subspace
 * iteration with Schur-Rayleigh-Ritz (see orbit_subspace.h).  Dense
 * LAPACK on the small p x p problems (dgees, dtrexc); the nd x p column
 * operations are plain loops (p is tens, nd thousands at most: a few
 * 1e7 flops, far below one flow).
 */
#include "analysis/orbits/orbit_subspace.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/lapack.h"

orbit_subspace *orbit_subspace_new(int nd, int cap, const double *sigma)
{
  orbit_subspace *s = calloc(1, sizeof *s);
  if (!s) return NULL;
  if (cap > nd) cap = nd;
  s->nd = nd;
  s->cap = cap;
  s->seed = 12345u;
  s->fresh_rate = 0.5;
  s->V = malloc((size_t)nd * cap * sizeof *s->V);
  s->Z = malloc((size_t)nd * cap * sizeof *s->Z);
  s->R = malloc((size_t)cap * cap * sizeof *s->R);
  s->wr = malloc((size_t)3 * cap * sizeof *s->wr);
  s->sigma = malloc((size_t)3 * nd * sizeof *s->sigma);
  if (!s->V || !s->Z || !s->R || !s->wr || !s->sigma) {
    orbit_subspace_free(s);
    return NULL;
  }
  s->wi = s->wr + cap;
  s->lead_resid = s->wi + cap;
  s->f0 = malloc((size_t)nd * sizeof *s->f0);
  if (!s->f0) { orbit_subspace_free(s); return NULL; }
  s->fT = s->sigma + nd;
  s->fW = s->fT + nd;
  memcpy(s->sigma, sigma, (size_t)nd * sizeof *sigma);
  return s;
}

void orbit_subspace_free(orbit_subspace *s)
{
  if (!s) return;
  free(s->V); free(s->Z); free(s->R); free(s->wr); free(s->sigma); free(s->f0);
  free(s);
}

static double dot(int n, const double *a, const double *b)
{
  double d = 0.0;
  for (int i = 0; i < n; i++) d += a[i] * b[i];
  return d;
}

static void axpy(int n, double a, const double *x, double *y)
{
  for (int i = 0; i < n; i++) y[i] += a * x[i];
}

/* Columns 0..p-1 of V orthonormalized by modified Gram-Schmidt, twice, the
 * same column operations on Z (NULL: none), so that Z = M~ V stays true;
 * a column left with less than drop of its norm is dropped.  Returns the
 * columns kept, now the first ones. */
static int orth_pairs(int nd, int p, double *V, double *Z, double drop)
{
  int q = 0;                /* columns kept so far */
  for (int j = 0; j < p; j++) {
    double *v = V + (size_t)j * nd, *z = Z ? Z + (size_t)j * nd : NULL;
    const double n0 = sqrt(dot(nd, v, v));
    for (int pass = 0; pass < 2; pass++)
      for (int i = 0; i < q; i++) {
        const double *vi = V + (size_t)i * nd;
        const double r = dot(nd, vi, v);
        axpy(nd, -r, vi, v);
        if (z) axpy(nd, -r, Z + (size_t)i * nd, z);
      }
    const double n1 = sqrt(dot(nd, v, v));
    if (!(n1 > drop * n0) || !isfinite(n1)) continue;   /* dependent: dropped */
    double *vq = V + (size_t)q * nd;
    for (int i = 0; i < nd; i++) vq[i] = v[i] / n1;
    if (z) {
      double *zq = Z + (size_t)q * nd;
      for (int i = 0; i < nd; i++) zq[i] = z[i] / n1;
    }
    q++;
  }
  return q;
}

int orbit_subspace_orth(orbit_subspace *s, int with_z)
{
  s->p = orth_pairs(s->nd, s->p, s->V, with_z ? s->Z : NULL, 1e-10);
  return s->p;
}

/* The modulus of the eigenvalue(s) of the block of R at k (1 or 2 rows). */
static int block_size(const double *R, int ld, int p, int k)
{
  return k + 1 < p && R[(size_t)k * ld + k + 1] != 0.0 ? 2 : 1;
}

static double block_modulus(const double *R, int ld, int k, int size)
{
  const double a = R[(size_t)k * ld + k];
  if (size == 1) return fabs(a);
  const double b = R[(size_t)(k + 1) * ld + k], c = R[(size_t)k * ld + k + 1], d = R[(size_t)(k + 1) * ld + k + 1];
  return sqrt(fabs(a * d - b * c));   /* a complex pair: |mu|^2 = det */
}

/* R (p x p, leading dimension ld) in real Schur form and Y its vectors:
 * blocks reordered by modulus, largest first (selection sort, dtrexc). */
static int schur_sort(double *R, double *Y, int p, int ld, double *work)
{
  int k = 0, info = 0;
  while (k < p) {
    int best = k;
    double mbest = -1.0;
    for (int j = k; j < p;) {
      const int sz = block_size(R, ld, p, j);
      const double m = block_modulus(R, ld, j, sz);
      if (m > mbest) { mbest = m; best = j; }
      j += sz;
    }
    if (best != k) {
      int ifst = best + 1, ilst = k + 1;
      dtrexc_("V", &p, R, &ld, Y, &ld, &ifst, &ilst, work, &info);
      if (info) return info;
    }
    k += block_size(R, ld, p, k);
  }
  return 0;
}

/* The Ritz values from R's blocks. */
static void ritz_values(orbit_subspace *s, int ld)
{
  const double *R = s->R;
  for (int k = 0; k < s->p;) {
    const int sz = block_size(R, ld, s->p, k);
    const double a = R[(size_t)k * ld + k];
    if (sz == 1) {
      s->wr[k] = a;
      s->wi[k] = 0.0;
    } else {
      const double b = R[(size_t)(k + 1) * ld + k], c = R[(size_t)k * ld + k + 1], d = R[(size_t)(k + 1) * ld + k + 1];
      const double m = 0.5 * (a + d), disc = 0.25 * (a - d) * (a - d) + b * c;
      s->wr[k] = s->wr[k + 1] = m;
      s->wi[k] = sqrt(fmax(-disc, 0.0));
      s->wi[k + 1] = -s->wi[k];
    }
    k += sz;
  }
}

/* X (nd x p) <- X Y (Y p x p, leading dimension ld), work nd x p. */
static void rotate(int nd, int p, double *X, const double *Y, int ld, double *work)
{
  memset(work, 0, (size_t)nd * p * sizeof *work);
  for (int j = 0; j < p; j++)
    for (int i = 0; i < p; i++) {
      const double y = Y[(size_t)j * ld + i];
      if (y != 0.0) axpy(nd, y, X + (size_t)i * nd, work + (size_t)j * nd);
    }
  memcpy(X, work, (size_t)nd * p * sizeof *X);
}

int orbit_subspace_ritz(orbit_subspace *s, char *err, size_t errlen)
{
  const int nd = s->nd, p = s->p, ld = p > 0 ? p : 1;
  if (p == 0) return 0;
  int sdim = 0, info = 0, lwork = 8 * p + 64;
  double *Y = malloc((size_t)p * p * sizeof *Y), *work = malloc((size_t)lwork * sizeof *work);
  double *tmp = malloc((size_t)nd * p * sizeof *tmp);
  int status = 1;
  if (!Y || !work || !tmp) { snprintf(err, errlen, "subspace: out of memory"); goto done; }
  for (int j = 0; j < p; j++)
    for (int i = 0; i < p; i++) s->R[(size_t)j * ld + i] = dot(nd, s->V + (size_t)i * nd, s->Z + (size_t)j * nd);
  dgees_("V", "N", NULL, &p, s->R, &ld, &sdim, s->wr, s->wi, Y, &ld, work, &lwork, NULL, &info);
  if (info) { snprintf(err, errlen, "subspace: LAPACK dgees INFO = %d", info); goto done; }
  if ((info = schur_sort(s->R, Y, p, ld, work))) {
    snprintf(err, errlen, "subspace: LAPACK dtrexc INFO = %d", info);
    goto done;
  }
  rotate(nd, p, s->V, Y, ld, tmp);
  rotate(nd, p, s->Z, Y, ld, tmp);
  ritz_values(s, ld);
  s->ldr = ld;
  /* resid: the part of Z outside span V */
  double e2 = 0.0, z2 = 0.0;
  for (int j = 0; j < p; j++) {
    const double *z = s->Z + (size_t)j * nd;
    memcpy(tmp, z, (size_t)nd * sizeof *tmp);
    for (int i = 0; i <= j && i < p; i++) axpy(nd, -s->R[(size_t)j * ld + i], s->V + (size_t)i * nd, tmp);
    if (j + 1 < p) axpy(nd, -s->R[(size_t)j * ld + j + 1], s->V + (size_t)(j + 1) * nd, tmp);
    e2 += dot(nd, tmp, tmp);
    z2 += dot(nd, z, z);
    s->lead_resid[j] = z2 > 0.0 ? sqrt(e2 / z2) : 0.0;   /* columns 0..j */
  }
  s->resid = z2 > 0.0 ? sqrt(e2 / z2) : 0.0;
  s->srr_steps++;
  status = 0;
done:
  free(Y); free(work); free(tmp);
  return status;
}

/* A column that keeps less of its norm than this after the columns before
 * it are taken out is dropped: its image's error (the flow's, ~1e-9 of
 * |M~|) would come back divided by what is left.  On S1 at 10 m/s the
 * Ritz values within 0.1 of the unit circle were the same to 1e-9 with
 * 1e-5 and 1e-7, and up to 2e-6 apart with 1e-3 (fewer columns kept). */
#define ORBIT_SUBSPACE_DROP 1e-5

/* modulus descending; within a complex pair, +im first */
static int ritz_before(double ra, double ia, double rb, double ib)
{
  const double ma = hypot(ra, ia), mb = hypot(rb, ib);
  if (ma != mb) return ma > mb;
  return ra == rb && ia > ib;
}

int orbit_subspace_krylov_ritz(const orbit_subspace *s, const double *Vp, const double *Zp, int pp, double *wr,
                               double *wi, char *err, size_t errlen)
{
  const int nd = s->nd, m0 = pp + s->p;
  int m = 0, info = 0, lwork = 8 * m0 + 64;
  double *X = malloc((size_t)nd * (m0 > 0 ? m0 : 1) * sizeof *X), *Y = malloc((size_t)nd * (m0 > 0 ? m0 : 1) * sizeof *Y);
  double *H = malloc((size_t)(m0 > 0 ? m0 * m0 : 1) * sizeof *H), *work = malloc((size_t)lwork * sizeof *work);
  if (!X || !Y || !H || !work) { snprintf(err, errlen, "subspace: out of memory"); m = -1; goto done; }
  memcpy(X, Vp, (size_t)nd * pp * sizeof *X);
  memcpy(X + (size_t)nd * pp, s->V, (size_t)nd * s->p * sizeof *X);
  memcpy(Y, Zp, (size_t)nd * pp * sizeof *Y);
  memcpy(Y + (size_t)nd * pp, s->Z, (size_t)nd * s->p * sizeof *Y);
  /* an orthonormal basis Q of the union, Y kept as M~ Q */
  m = orth_pairs(nd, m0, X, Y, ORBIT_SUBSPACE_DROP);
  if (m == 0) goto done;
  for (int j = 0; j < m; j++)
    for (int i = 0; i < m; i++) H[(size_t)j * m + i] = dot(nd, X + (size_t)i * nd, Y + (size_t)j * nd);
  dgeev_("N", "N", &m, H, &m, wr, wi, NULL, &m, NULL, &m, work, &lwork, &info);
  if (info) { snprintf(err, errlen, "subspace: LAPACK dgeev INFO = %d", info); m = -1; goto done; }
  for (int a = 1; a < m; a++)
    for (int j = a; j > 0 && ritz_before(wr[j], wi[j], wr[j - 1], wi[j - 1]); j--) {
      double t = wr[j]; wr[j] = wr[j - 1]; wr[j - 1] = t;
      t = wi[j]; wi[j] = wi[j - 1]; wi[j - 1] = t;
    }
done:
  free(X); free(Y); free(H); free(work);
  return m;
}

int orbit_subspace_adapt(orbit_subspace *s, double rho, int guard, int pmax)
{
  int nbig = 0;
  for (int k = 0; k < s->p; k++)
    if (hypot(s->wr[k], s->wi[k]) >= rho) nbig++;
  int want = nbig + guard;
  if (want > pmax) want = pmax;
  if (want > s->cap) want = s->cap;
  if (s->p > want) {
    /* never through a complex pair (its Schur block) */
    if (want > 0 && s->wi[want - 1] > 0.0 && want < s->p) want++;
    s->p = want;
    s->grow = 0;
  } else
    s->grow = want - s->p;
  return nbig;
}

static double next_random(orbit_subspace *s)
{
  s->seed = s->seed * 6364136223846793005ul + 1442695040888963407ul;
  return (double)((s->seed >> 11) & 0xFFFFFFFFul) / 4294967296.0 - 0.5;
}

int orbit_subspace_power(orbit_subspace *s)
{
  const int nd = s->nd;
  int off = 0;
  if (s->have_z && s->have_f0 && s->p < s->cap) {
    /* the flow direction first: an exact invariant direction of the
     * orbit's M (multiplier 1), so the basis holds it exactly */
    memcpy(s->V, s->f0, (size_t)nd * sizeof *s->V);
    off = 1;
  }
  if (s->have_z) memcpy(s->V + (size_t)off * nd, s->Z, (size_t)nd * s->p * sizeof *s->V);
  const int p0 = s->p;
  s->p += off;
  int add = s->grow;
  if (s->p + add > s->cap) add = s->cap - s->p;
  for (int j = s->p; j < s->p + add; j++)
    for (int i = 0; i < nd; i++) s->V[(size_t)j * nd + i] = next_random(s);
  s->p += add;
  s->grow = 0;
  s->have_z = 0;
  orbit_subspace_orth(s, 0);
  if (off && s->p > p0 + add) s->p = p0 + add;   /* as many columns as before */
  return s->p;
}

int orbit_subspace_rescale(orbit_subspace *s, const double *sigma_new, char *err, size_t errlen)
{
  const int nd = s->nd;
  for (int i = 0; i < nd; i++) {
    const double f = s->sigma[i] / sigma_new[i];
    if (f == 1.0) continue;
    for (int j = 0; j < s->p; j++) {
      s->V[(size_t)j * nd + i] *= f;
      s->Z[(size_t)j * nd + i] *= f;
    }
    s->fT[i] *= f;
    s->fW[i] *= f;
    s->f0[i] *= f;
  }
  memcpy(s->sigma, sigma_new, (size_t)nd * sizeof *sigma_new);
  orbit_subspace_orth(s, s->have_z);
  return s->have_z ? orbit_subspace_ritz(s, err, errlen) : 0;
}

int orbit_subspace_append(orbit_subspace *s, const double *cols, int k)
{
  if (s->p + k > s->cap) k = s->cap - s->p;
  if (k > 0) memcpy(s->V + (size_t)s->p * s->nd, cols, (size_t)k * s->nd * sizeof *cols);
  s->p += k;
  s->have_z = 0;
  return s->p;
}
