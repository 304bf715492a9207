/*
 * modes.c -- the pencil eigenproblem of the linearized DAE, dense (LAPACK
 * dggev) or sparse (shift-invert Arnoldi, modes_arpack.c), the filtering of
 * infinite eigenvalues and the classification of the mode shapes (see
 * modes.h for the rule).  Both solvers only fill the eigenvalues and the
 * normalized shapes; the classification, the order and the names are
 * finish_modes' for both, so that a mode has the same name whichever solver
 * found it.
 */
#include "modes.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../core/cmplx.h"
#include "core/so3.h"
#include "modes_arpack.h"

extern void dggev_(const char *jobvl, const char *jobvr, const int *n, double *a, const int *lda,
                   double *b, const int *ldb, double *alphar, double *alphai, double *beta,
                   double *vl, const int *ldvl, double *vr, const int *ldvr, double *work,
                   const int *lwork, int *info);

/* The classification frame at state q: chord c, in-plane normal n, o = c x n. */
static void mode_frame(const gallop_system *s, const double *q, double c[3], double nrm[3], double o[3])
{
  const gallop_model *m = s->model;
  const int N = m->nnodes;
  double x0[3], xN[3], R[9];
  system_node_state(s, q, 0, x0, R);
  system_node_state(s, q, N - 1, xN, R);
  for (int k = 0; k < 3; k++) c[k] = xN[k] - x0[k];
  double L = vec3_norm(c);
  if (!(L > 0)) { c[0] = 1; c[1] = c[2] = 0; L = 1; }
  for (int k = 0; k < 3; k++) c[k] /= L;
  /* largest offset from the chord over the nodes (the midspan for a cable) */
  double best = 0.0, off[3] = { 0, 0, 0 };
  for (int i = 0; i < N; i++) {
    double x[3], d[3];
    system_node_state(s, q, i, x, R);
    for (int k = 0; k < 3; k++) d[k] = x[k] - x0[k];
    const double t = vec3_dot(d, c);
    for (int k = 0; k < 3; k++) d[k] -= t * c[k];
    const double nd = vec3_norm(d);
    if (nd > best) { best = nd; memcpy(off, d, sizeof off); }
  }
  if (!(best > 1e-9 * L)) {               /* straight: use gravity, else z */
    const double g = vec3_norm(m->gravity);
    for (int k = 0; k < 3; k++) off[k] = g > 0 ? m->gravity[k] : (k == 2 ? -1.0 : 0.0);
    const double t = vec3_dot(off, c);
    for (int k = 0; k < 3; k++) off[k] -= t * c[k];
    best = vec3_norm(off);
    if (!(best > 0)) { off[0] = -c[1]; off[1] = c[0]; off[2] = 0; best = vec3_norm(off); }
    if (!(best > 0)) { off[0] = 0; off[1] = 0; off[2] = 1; best = 1; }
  }
  for (int k = 0; k < 3; k++) nrm[k] = off[k] / best;
  vec3_cross(c, nrm, o);
}

/* mirror[i]: the node at the mirror position of node i about the midspan
 * plane of the reference chord, or -1. */
static void mirror_map(const gallop_model *m, int *mirror)
{
  const int N = m->nnodes;
  double c[3];
  for (int k = 0; k < 3; k++) c[k] = m->X[3 * (N - 1) + k] - m->X[k];
  const double L = vec3_norm(c);
  for (int k = 0; k < 3; k++) c[k] /= L;
  for (int i = 0; i < N; i++) {
    double di[3];
    for (int k = 0; k < 3; k++) di[k] = m->X[3 * i + k] - m->X[k];
    const double xi = vec3_dot(di, c);
    mirror[i] = -1;
    double best = 1e-6 * L;
    for (int j = 0; j < N; j++) {
      double dj[3], e[3];
      for (int k = 0; k < 3; k++) dj[k] = m->X[3 * j + k] - m->X[k];
      /* the mirror of i: along-chord coordinate L - xi, same offset */
      for (int k = 0; k < 3; k++) e[k] = dj[k] - di[k] - (L - 2.0 * xi) * c[k];
      const double d = vec3_norm(e);
      if (d < best) { best = d; mirror[i] = j; }
    }
  }
}

static int cmp_modes(const void *pa, const void *pb)
{
  const gallop_mode *a = pa, *b = pb;
  const int ga = !a->oscillatory ? 2 : a->spurious, gb = !b->oscillatory ? 2 : b->spurious;
  if (ga != gb) return ga - gb;
  if (a->oscillatory) return (a->omega > b->omega) - (a->omega < b->omega);
  return (a->sigma < b->sigma) - (a->sigma > b->sigma);
}

/* Classify one shape (complex, nq) into the family fields of md. */
static void classify(const gallop_system *s, const double complex *phi,
                     const double c[3], const double nv[3], const double o[3], const int *mirror,
                     gallop_mode *md)
{
  const gallop_model *m = s->model;
  const int N = m->nnodes;
  double jrot = m->rotary_inertia;
  double complex *ac = malloc(3 * (size_t)N * sizeof *ac);
  if (!ac) {
    strcpy(md->family, "unclassified");
    return;
  }
  double complex *an = ac + N, *ao = ac + 2 * N;
  double Ec = 0, En = 0, Eo = 0, Et = 0;
  for (int i = 0; i < N; i++) {
    double complex u[3] = { 0, 0, 0 }, w[3] = { 0, 0, 0 }, sp[3] = { 0, 0, 0 };
    for (int k = 0; k < 3; k++) {
      const int e = s->eq[6 * i + k], r = s->eq[6 * i + 3 + k];
      if (e >= 0) u[k] = phi[e];
      if (r >= 0) w[k] = phi[r];
    }
    const double *T = s->Tnode + 9 * i;   /* spin = T(theta) dtheta at this state */
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) sp[a] += T[3 * a + b] * w[b];
    ac[i] = u[0] * c[0] + u[1] * c[1] + u[2] * c[2];
    an[i] = u[0] * nv[0] + u[1] * nv[1] + u[2] * nv[2];
    ao[i] = u[0] * o[0] + u[1] * o[1] + u[2] * o[2];
    const double complex tw = sp[0] * c[0] + sp[1] * c[1] + sp[2] * c[2];
    const double mi = s->node_mass[i];
    double Ji = jrot > 0 ? jrot * s->trib[i] : (m->has_aero ? mi * 0.125 * m->D * m->D : 0.0);
    Ec += mi * creal(ac[i] * conj(ac[i]));
    En += mi * creal(an[i] * conj(an[i]));
    Eo += mi * creal(ao[i] * conj(ao[i]));
    Et += Ji * creal(tw * conj(tw));
  }
  const double tot = Ec + En + Eo + Et;
  md->frac_out = tot > 0 ? Eo / tot : 0;
  md->frac_in = tot > 0 ? (Ec + En) / tot : 0;
  md->frac_tor = tot > 0 ? Et / tot : 0;
  double Sp = 0, Sm = 0;   /* distance from minus / plus the mirror image */
  int have_mirror = 1;
  for (int i = 0; i < N; i++) {
    const int j = mirror[i];
    if (j < 0) { have_mirror = 0; break; }
    const double mi = s->node_mass[i];
    const double complex dc_sym = ac[i] + ac[j], dn_sym = an[i] - an[j];
    const double complex dc_anti = ac[i] - ac[j], dn_anti = an[i] + an[j];
    Sm += mi * creal(dc_sym * conj(dc_sym) + dn_sym * conj(dn_sym));
    Sp += mi * creal(dc_anti * conj(dc_anti) + dn_anti * conj(dn_anti));
  }
  md->symmetry = have_mirror && Sp + Sm > 0 ? (Sp - Sm) / (Sp + Sm) : 0;
  if (!md->oscillatory) strcpy(md->family, "non-oscillatory");
  else if (Et > Ec + En + Eo) {
    md->spurious = !(jrot > 0);
    strcpy(md->family, md->spurious ? "massless-rotation" : "torsional");
  }
  else if (Eo > Ec + En) strcpy(md->family, "out-of-plane");
  else if (!have_mirror) strcpy(md->family, "in-plane");
  else strcpy(md->family, md->symmetry >= 0 ? "in-plane-symmetric" : "in-plane-antisymmetric");
  free(ac);
}

/* Scale a shape so that its largest translation (else its largest
 * component) becomes 1 (modes.h, "Normalization").  Components within a
 * relative MODES_NORM_TIE of the largest modulus count as equal and the
 * first of them (lowest DOF index) is taken: a symmetric or antisymmetric
 * mode has two mirrored components of equal modulus, and which of them
 * rounding makes the larger depends on the LAPACK build; picking by index
 * makes the sign of the shape the same with any of them. */
static void normalize_shape(const gallop_system *s, double complex *phi)
{
  int imax = -1;
  for (int pass = 0; pass < 2 && imax < 0; pass++) {
    double vmax = 0.0;
    for (int i = 0; i < s->nq; i++)
      if (pass == 1 || s->is_trans[i]) vmax = fmax(vmax, cabs(phi[i]));
    if (!(vmax > 0)) continue;
    for (int i = 0; i < s->nq && imax < 0; i++)
      if ((pass == 1 || s->is_trans[i]) && cabs(phi[i]) >= (1.0 - MODES_NORM_TIE) * vmax) imax = i;
  }
  if (imax < 0) return;                    /* a zero (or non-finite) shape */
  const double complex scale = 1.0 / phi[imax];
  for (int i = 0; i < s->nq; i++) phi[i] *= scale;
  phi[imax] = 1.0;                         /* exactly, not 1 + rounding */
}

/* Keep shape k; `number` holds its slot until the modes are sorted. */
static void store_shape(modes_result *res, int k, const double complex *phi)
{
  const int nq = res->nq;
  res->modes[k].number = k;
  for (int i = 0; i < nq; i++) {
    res->shape_re[(size_t)k * nq + i] = creal(phi[i]);
    res->shape_im[(size_t)k * nq + i] = cimag(phi[i]);
  }
}

int modes_classifier_init(modes_classifier *k, const gallop_system *s, const double *q)
{
  k->s = s;
  k->mirror = malloc((size_t)s->model->nnodes * sizeof *k->mirror);
  if (!k->mirror) return -1;
  mode_frame(s, q, k->c, k->n, k->o);
  mirror_map(s->model, k->mirror);
  return 0;
}

void modes_classifier_free(modes_classifier *k)
{
  free(k->mirror);
  k->mirror = NULL;
}

/* A Rayleigh relaxation of the massless rotations (modes.h): oscillatory
 * only by a small imaginary part, with zeta > MODES_RELAX_ZETA and sigma
 * within MODES_RELAX_WINDOW of -1/b.  A physical mode under C = a M + b K0
 * has sigma = -(a + b w0^2)/2 and zeta = a/(2 w0) + b w0/2, so zeta > 0.99
 * needs w0 > 1.98/b and then sigma < -1.96/b: no physical mode passes
 * both tests (aerodynamic damping is negligible at w0 ~ 1/b). */
static int relaxation_mode(const gallop_system *s, const gallop_mode *md)
{
  const double b = s->ray_b;
  return md->oscillatory && !(s->model->rotary_inertia > 0) && b > 0 && md->zeta > MODES_RELAX_ZETA &&
         fabs(md->sigma * b + 1.0) < MODES_RELAX_WINDOW;
}

void modes_classify(const modes_classifier *k, const double *re, const double *im, gallop_mode *md)
{
  const int nq = k->s->nq;
  double complex *phi = malloc((size_t)nq * sizeof *phi);
  if (!phi) {
    strcpy(md->family, "unclassified");
    return;
  }
  /* CMPLX rebuilds the stored shape exactly (no I * im rounding of zeros) */
  for (int i = 0; i < nq; i++) phi[i] = CMPLX(re[i], im ? im[i] : 0.0);
  classify(k->s, phi, k->c, k->n, k->o, k->mirror, md);
  free(phi);
  if (!md->spurious && relaxation_mode(k->s, md)) {
    strcpy(md->family, "relaxation");
    md->spurious = 1;
  }
}

void modes_normalize_shape(const gallop_system *s, double *re, double *im)
{
  const int nq = s->nq;
  double complex *phi = malloc((size_t)nq * sizeof *phi);
  if (!phi) return;   /* left unscaled: the classification is scale-free */
  for (int i = 0; i < nq; i++) phi[i] = CMPLX(re[i], im[i]);
  normalize_shape(s, phi);
  for (int i = 0; i < nq; i++) {
    re[i] = creal(phi[i]);
    im[i] = cimag(phi[i]);
  }
  free(phi);
}

void modes_remove_damping(const gallop_dae *d, double *Av, double *Bv)
{
  const gallop_system *s = d->sys;
  const int n = d->n, nq = s->nq;
  for (int j = 0; j < n; j++)
    for (sunindextype p = d->colptr[j]; p < d->colptr[j + 1]; p++) {
      if ((int)d->rowind[p] >= nq) continue;     /* kinematic rows: no damping */
      if (j >= nq) Av[p] = 0.0;                  /* dF/dv: damping */
      else if (!s->is_trans[j]) Bv[p] = 0.0;     /* dF/d(theta'): rotational damping */
    }
}

modes_method modes_resolve_method(modes_method method, int n)
{
  if (method == MODES_AUTO) return n > MODES_ARPACK_MIN_N ? MODES_ARNOLDI : MODES_DENSE;
  return method;
}

const char *modes_method_name(modes_method method)
{
  switch (method) {
  case MODES_DENSE: return "dense";
  case MODES_ARNOLDI: return "arnoldi";
  default: return "auto";
  }
}

int modes_method_parse(const char *name)
{
  if (!strcmp(name, "auto")) return MODES_AUTO;
  if (!strcmp(name, "dense")) return MODES_DENSE;
  if (!strcmp(name, "arnoldi")) return MODES_ARNOLDI;
  return -1;
}

/* Allocate room for nmax modes and their shapes. */
static int alloc_modes(modes_result *res, int nmax, char *err, size_t errlen)
{
  const size_t nm = (size_t)(nmax > 0 ? nmax : 1);
  res->modes = calloc(nm, sizeof *res->modes);
  res->shape_re = malloc(nm * res->nq * sizeof *res->shape_re);
  res->shape_im = malloc(nm * res->nq * sizeof *res->shape_im);
  if (!res->modes || !res->shape_re || !res->shape_im) {
    snprintf(err, errlen, "modes: out of memory");
    return -1;
  }
  return 0;
}

/* The Jacobians at the static state q, without damping if undamped. */
static int assemble_pencil(gallop_dae *d, const double *q, double W, int undamped, double *Av,
                           double *Bv, char *err, size_t errlen)
{
  double *y = calloc((size_t)d->n, sizeof *y);
  if (!y) { snprintf(err, errlen, "modes: out of memory (n = %d)", d->n); return -1; }
  dae_state_from_static(d, q, y);
  const int rc = dae_jacobians(d, y, NULL, W, NULL, Av, Bv);
  free(y);
  if (rc) {
    snprintf(err, errlen, "modes: the assembly failed at W = %g m/s (system_forces code %d)", W, rc);
    return rc;
  }
  if (undamped) modes_remove_damping(d, Av, Bv);
  return 0;
}

/* Every finite eigenvalue of the pencil with dggev: the modes and their
 * normalized shapes in slot order (finish_modes classifies and sorts). */
static int dense_modes(gallop_dae *d, const double *q, double W, int undamped, modes_result *res,
                       char *err, size_t errlen)
{
  gallop_system *s = d->sys;
  const int n = d->n, nq = s->nq;
  double *Av = malloc((size_t)d->nnz * sizeof *Av), *Bv = malloc((size_t)d->nnz * sizeof *Bv);
  double *A = calloc((size_t)n * n, sizeof *A), *B = calloc((size_t)n * n, sizeof *B);
  double *VR = malloc((size_t)n * n * sizeof *VR);
  double *ar = malloc(3 * (size_t)n * sizeof *ar), *ai = ar + n, *be = ar + 2 * n;
  double complex *phi = malloc((size_t)nq * sizeof *phi);
  double *work = NULL;
  int rc = 0;
  res->method = MODES_DENSE;
  res->radius = INFINITY;
  if (!Av || !Bv || !A || !B || !VR || !ar || !phi) {
    snprintf(err, errlen, "modes: out of memory (n = %d)", n);
    rc = -1;
    goto done;
  }
  rc = assemble_pencil(d, q, W, undamped, Av, Bv, err, errlen);
  if (rc) goto done;
  /* dense, column-major: A and -B */
  for (int j = 0; j < n; j++)
    for (sunindextype p = d->colptr[j]; p < d->colptr[j + 1]; p++) {
      const int i = (int)d->rowind[p];
      A[i + (size_t)n * j] = Av[p];
      B[i + (size_t)n * j] = -Bv[p];
    }
  int lwork = -1, info = 0, one = 1;
  double wq;
  dggev_("N", "V", &n, A, &n, B, &n, ar, ai, be, NULL, &one, VR, &n, &wq, &lwork, &info);
  lwork = info == 0 ? (int)wq : 16 * n;
  if (lwork < 8 * n) lwork = 8 * n;
  work = malloc((size_t)lwork * sizeof *work);
  if (!work) { snprintf(err, errlen, "modes: out of memory"); rc = -1; goto done; }
  dggev_("N", "V", &n, A, &n, B, &n, ar, ai, be, NULL, &one, VR, &n, work, &lwork, &info);
  res->info = info;
  if (info != 0) {
    snprintf(err, errlen, "modes: LAPACK dggev failed at W = %g m/s (INFO = %d)", W, info);
    rc = -2;
    goto done;
  }
  rc = alloc_modes(res, n, err, errlen);
  if (rc) goto done;
  /* keep the shapes in a temporary order; finish_modes sorts them */
  int nm = 0;
  for (int j = 0; j < n; j++) {
    const double absa = hypot(ar[j], ai[j]);
    if (!(fabs(be[j]) > 0) || absa > MODES_S_MAX * fabs(be[j])) {
      res->ninfinite++;
      if (ai[j] > 0 && j + 1 < n) { res->ninfinite++; j++; }
      continue;
    }
    const double sr = ar[j] / be[j], si = ai[j] / be[j];
    gallop_mode *md = &res->modes[nm];
    if (ai[j] != 0.0 && j + 1 < n && fabs(si) <= MODES_OSC_TOL * hypot(sr, si)) {
      /* a real eigenvalue that rounding split into a pair (the multiple
       * eigenvalue -1/b of the Rayleigh-damped massless rotations): keep
       * both as real eigenvalues */
      for (int t = 0; t < 2; t++) {
        gallop_mode *mt = &res->modes[nm];
        for (int i = 0; i < nq; i++) phi[i] = VR[i + (size_t)n * (j + t)];
        mt->sigma = sr;
        mt->zeta = 1.0;
        strcpy(mt->family, "non-oscillatory");
        normalize_shape(s, phi);
        store_shape(res, nm, phi);
        nm++;
      }
      j++;
      continue;
    }
    if (ai[j] != 0.0 && j + 1 < n) {
      /* a complex pair: columns j (real) and j + 1 (imaginary part) */
      for (int i = 0; i < nq; i++) phi[i] = VR[i + (size_t)n * j] + I * VR[i + (size_t)n * (j + 1)];
      md->sigma = sr;
      md->omega = fabs(si);
      if (si < 0) for (int i = 0; i < nq; i++) phi[i] = conj(phi[i]);
      md->oscillatory = 1;
      j++;
    } else {
      for (int i = 0; i < nq; i++) phi[i] = VR[i + (size_t)n * j];
      md->sigma = sr;
      md->omega = 0.0;
      md->oscillatory = 0;
    }
    md->freq_hz = md->omega / (2.0 * M_PI);
    const double mag = hypot(md->sigma, md->omega);
    md->zeta = mag > 0 ? -md->sigma / mag : 0.0;
    normalize_shape(s, phi);
    store_shape(res, nm, phi);
    nm++;
  }
  res->nmodes = nm;
done:
  free(Av); free(Bv); free(A); free(B); free(VR); free(ar); free(phi); free(work);
  return rc;
}

/* The MODES_ARNOLDI_NEV eigenvalues nearest 0 (modes_arpack.h), with their
 * shapes (already normalized there), in slot order. */
static int arnoldi_modes(gallop_dae *d, const double *q, double W, int undamped, modes_result *res,
                         char *err, size_t errlen)
{
  const int nq = res->nq;
  /* ARPACK needs nev + 2 <= ncv <= n: a small model gets fewer */
  const int nev = MODES_ARNOLDI_NEV < d->n - 2 ? MODES_ARNOLDI_NEV : d->n - 2;
  arpack_result ar;
  res->method = MODES_ARNOLDI;
  int rc = modes_arpack_solve(d, q, W, undamped, nev, 0, 0.0, 0.0, &ar, err, errlen);
  if (rc) return rc;
  res->info = ar.info;
  res->ninfinite = ar.ninfinite;
  rc = alloc_modes(res, ar.neig, err, errlen);
  for (int k = 0; rc == 0 && k < ar.neig; k++) {
    const arpack_eig *e = &ar.eig[k];
    gallop_mode *md = &res->modes[k];
    md->sigma = e->sigma;
    md->omega = e->omega;
    md->freq_hz = e->freq_hz;
    md->oscillatory = e->oscillatory;
    const double mag = hypot(md->sigma, md->omega);
    md->zeta = mag > 0 ? -md->sigma / mag : 0.0;
    md->number = k;
    memcpy(res->shape_re + (size_t)k * nq, ar.shape_re + (size_t)k * nq, (size_t)nq * sizeof *res->shape_re);
    memcpy(res->shape_im + (size_t)k * nq, ar.shape_im + (size_t)k * nq, (size_t)nq * sizeof *res->shape_im);
    /* sorted by distance from the shift 0: the last is the farthest */
    res->radius = hypot(e->sigma, e->omega);
  }
  if (rc == 0) res->nmodes = ar.neig;
  arpack_result_free(&ar);
  return rc;
}

/* Classify the modes in slot order, sort them (modes.h order) with their
 * shapes, and number them within their families: the same for both
 * solvers. */
static int finish_modes(const gallop_system *s, const double *q, modes_result *res, char *err,
                        size_t errlen)
{
  const int nq = res->nq, nm = res->nmodes;
  modes_classifier k;
  if (modes_classifier_init(&k, s, q)) { snprintf(err, errlen, "modes: out of memory"); return -1; }
  for (int j = 0; j < nm; j++)
    modes_classify(&k, res->shape_re + (size_t)j * nq, res->shape_im + (size_t)j * nq, &res->modes[j]);
  modes_classifier_free(&k);
  qsort(res->modes, (size_t)nm, sizeof *res->modes, cmp_modes);
  /* reorder the shapes to the sorted order */
  double *sr2 = malloc((size_t)(nm ? nm : 1) * nq * sizeof *sr2);
  double *si2 = malloc((size_t)(nm ? nm : 1) * nq * sizeof *si2);
  if (!sr2 || !si2) { free(sr2); free(si2); snprintf(err, errlen, "modes: out of memory"); return -1; }
  for (int j = 0; j < nm; j++) {
    const int src = res->modes[j].number;
    memcpy(sr2 + (size_t)j * nq, res->shape_re + (size_t)src * nq, (size_t)nq * sizeof *sr2);
    memcpy(si2 + (size_t)j * nq, res->shape_im + (size_t)src * nq, (size_t)nq * sizeof *si2);
  }
  free(res->shape_re); free(res->shape_im);
  res->shape_re = sr2; res->shape_im = si2;
  /* number within each family by frequency (the sorted order) */
  for (int j = 0; j < nm; j++) {
    gallop_mode *md = &res->modes[j];
    int cnt = 1;
    for (int l = 0; l < j; l++) cnt += !strcmp(res->modes[l].family, md->family);
    md->number = cnt;
    snprintf(md->name, sizeof md->name, "%s-%d", md->family, cnt);
    res->noscillatory += md->oscillatory && !md->spurious;
  }
  return 0;
}

int modes_compute_with(gallop_dae *d, const double *q, double W, int undamped,
                       modes_method method, modes_result *res, char *err, size_t errlen)
{
  memset(res, 0, sizeof *res);
  res->nq = d->sys->nq;
  int rc = modes_resolve_method(method, d->n) == MODES_ARNOLDI
               ? arnoldi_modes(d, q, W, undamped, res, err, errlen)
               : dense_modes(d, q, W, undamped, res, err, errlen);
  if (rc == 0) rc = finish_modes(d->sys, q, res, err, errlen);
  if (rc) modes_result_free(res);
  return rc;
}

int modes_compute(gallop_dae *d, const double *q, double W, int undamped,
                  modes_result *res, char *err, size_t errlen)
{
  return modes_compute_with(d, q, W, undamped, MODES_AUTO, res, err, errlen);
}

void modes_result_free(modes_result *r)
{
  if (!r) return;
  free(r->modes); free(r->shape_re); free(r->shape_im);
  r->modes = NULL; r->shape_re = r->shape_im = NULL;
  r->nmodes = r->noscillatory = 0;
}

const gallop_mode *modes_find(const modes_result *r, const char *name)
{
  for (int k = 0; k < r->nmodes; k++)
    if (!strcmp(r->modes[k].name, name)) return &r->modes[k];
  return NULL;
}

const gallop_mode *modes_find_named(const modes_result *r, const char *name, char *err, size_t errlen)
{
  const gallop_mode *md = modes_find(r, name);
  if (md || !errlen) return md;
  size_t used = (size_t)snprintf(err, errlen, "no mode '%s' (lowest:", name);
  for (int j = 0; j < r->nmodes && j < 8 && used < errlen; j++)
    used += (size_t)snprintf(err + used, errlen - used, " %s", r->modes[j].name);
  double fmax = 0.0;
  for (int j = 0; j < r->noscillatory; j++) fmax = fmax > r->modes[j].freq_hz ? fmax : r->modes[j].freq_hz;
  if (used < errlen && r->method == MODES_ARNOLDI)
    used += (size_t)snprintf(err + used, errlen - used,
                             "; the Arnoldi eigensolver keeps only the %d eigenvalues nearest 0, here up to "
                             "%.4g Hz and |s| = %.4g 1/s; the dense eigensolver has them all",
                             MODES_ARNOLDI_NEV, fmax, r->radius);
  if (used < errlen) snprintf(err + used, errlen - used, ")");
  return NULL;
}

int modes_start_mode(const modes_result *r, const char *name, char *err, size_t errlen)
{
  if (name && name[0]) {
    const gallop_mode *md = modes_find_named(r, name, err, errlen);
    return md ? (int)(md - r->modes) : -1;
  }
  const int k = modes_least_stable(r);
  if (k < 0 && errlen) snprintf(err, errlen, "no oscillatory mode");
  return k;
}

int modes_least_stable(const modes_result *r)
{
  int best = -1;
  for (int k = 0; k < r->nmodes; k++)
    if (r->modes[k].oscillatory && !r->modes[k].spurious &&
        (best < 0 || r->modes[k].sigma > r->modes[best].sigma)) best = k;
  return best;
}

double modes_max_real(const modes_result *r)
{
  double s = -INFINITY;
  for (int k = 0; k < r->nmodes; k++)
    if ((!r->modes[k].oscillatory || r->modes[k].spurious) && r->modes[k].sigma > s) s = r->modes[k].sigma;
  return s;
}

void modes_initial_motion(const modes_result *r, int k, double amp, double *dq, double *qd)
{
  const gallop_mode *md = &r->modes[k];
  const double *re = r->shape_re + (size_t)k * r->nq, *im = r->shape_im + (size_t)k * r->nq;
  for (int i = 0; i < r->nq; i++) {
    dq[i] = amp * re[i];
    qd[i] = amp * (md->sigma * re[i] - md->omega * im[i]);
  }
}

int modes_start_motion(gallop_dae *d, const double *q, double W, const char *name, double amp,
                       double *dq, double *qd, gallop_mode *md, char *err, size_t errlen)
{
  modes_result mr;
  char why[512];
  if (modes_compute(d, q, W, 0, &mr, why, sizeof why)) {
    snprintf(err, errlen, "the modes at W = %g m/s failed: %s", W, why);
    return 1;
  }
  const int k = modes_start_mode(&mr, name, why, sizeof why);
  if (k < 0) {
    snprintf(err, errlen, "at W = %g m/s: %s", W, why);
    modes_result_free(&mr);
    return name && name[0] ? 2 : 1;
  }
  if (md) *md = mr.modes[k];
  modes_initial_motion(&mr, k, amp, dq, qd);
  modes_result_free(&mr);
  return 0;
}
