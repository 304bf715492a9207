/*
 * modes.h -- the linearization at an equilibrium and its modes.
 *
 * With y = [q; v] and the DAE residual R(y, y') of dae.h, a perturbation
 * y = y0 + x e^{s t} of a static equilibrium y0 satisfies, to first order,
 *     A x + s B x = 0,   A = dR/dy, B = dR/dy'   (both from dae_jacobians),
 * so the growth rates s are the generalized eigenvalues of the pencil
 * (A, -B), computed densely with LAPACK dggev.  The massless rotational
 * rows make B singular: their eigenvalues are infinite (beta = 0) and are
 * filtered (so are eigenvalues with |s| > MODES_S_MAX).  Complex pairs are
 * kept once (Im s > 0); real eigenvalues (and pairs with |Im s| below
 * MODES_OSC_TOL |s|, rounding splits of a multiple real eigenvalue such as
 * the -1/b of Rayleigh-damped massless rotations) are non-oscillatory modes.
 *
 * Each oscillatory mode gets: frequency Im(s)/2pi (Hz), damping ratio
 * -Re(s)/|s|, growth rate Re(s) (1/s) and a family from its shape (the q part
 * of the eigenvector), with the rule (docs/stability.md):
 *   frame   c = chord (first to last node), n = in-plane normal (midspan
 *           offset from the chord, i.e. the current, possibly swung, cable
 *           plane), o = c x n;
 *   measures E_c, E_n, E_o = sum_i m_i |phi_i . (c, n, o)|^2 (translations,
 *           m_i lumped masses), E_t = sum_i J_i |spin_i . c|^2 (rotation
 *           about the cable axis, J_i the rotary inertia or, with massless
 *           rotations, m_i (D/2)^2 / 2);
 *   family  torsional if E_t > E_c + E_n + E_o; else out-of-plane if
 *           E_o > E_c + E_n; else in-plane, symmetric when the in-plane field
 *           is closer to its mirror image about midspan (u_c -> -u_c,
 *           u_n -> u_n) than to minus its mirror image, antisymmetric otherwise.
 * With massless rotations (rotary_inertia = 0) a torsion-dominated
 * oscillatory mode carries no kinetic energy: it is a relaxation of the
 * massless rotations through the Rayleigh term b K0 (exactly -1/b in still
 * air, complex or even unstable away from the still-air state whose K0 is in
 * the damping), named `massless-rotation`, marked spurious and left out of
 * the growth rate of modes_least_stable.
 * The same massless rotations relax, through b K0, in modes that are not
 * torsion-dominated either: s = -1/b (1 +- a small imaginary part), an
 * in-plane-looking shape with zeta ~ 1 (0.99999 on verification/line_400m
 * at 8 m/s, sigma = -423.5 1/s against 1/b = 423.1).  Any oscillatory mode
 * with zeta > MODES_RELAX_ZETA and |sigma b + 1| < MODES_RELAX_WINDOW (b the
 * Rayleigh stiffness coefficient, massless rotations only) is named
 * `relaxation`, and marked spurious like `massless-rotation`: it is left
 * out of the physical numbering and of modes_least_stable.  No mode of
 * a Rayleigh-damped structure meets both tests (modes.c, relaxation_mode).
 * Numbering within each family is by increasing frequency ("out-of-plane-1").
 *
 * Two eigensolvers fill the same modes_result (docs/stability.md, section 1):
 * MODES_DENSE, dggev on the whole pencil (every finite eigenvalue, O(n^3));
 * MODES_ARNOLDI, shift-invert Arnoldi (modes_arpack.h) for the
 * MODES_ARNOLDI_NEV eigenvalues nearest s = 0, i.e. the lowest modes (the
 * ones galloping and the Rayleigh fit need), in about O(n).  The shapes of
 * both are normalized and classified by the same code below.  MODES_AUTO
 * takes Arnoldi when the DAE size n exceeds MODES_ARPACK_MIN_N.
 */
#ifndef GALLOP_MODES_H
#define GALLOP_MODES_H

#include "system/dae.h"

#define MODES_S_MAX 1e7   /* |s| (1/s) beyond which an eigenvalue counts as infinite */
#define MODES_OSC_TOL 1e-8 /* a pair with |Im s| <= this * |s| is two real eigenvalues */
#define MODES_NORM_TIE 1e-6 /* moduli within this relative gap tie in the normalization */
#define MODES_RELAX_ZETA 0.99  /* a relaxation mode is damped more than this ...        */
#define MODES_RELAX_WINDOW 0.5 /* ... with sigma b in (-1 - this, -1 + this)            */

/* Arnoldi set: eigenvalues (a complex pair counts twice) nearest the real
 * shift 0, i.e. about 15 modes: for S1 (267 m) everything up to ~1.8 Hz
 * whatever the mesh, which holds out-of-plane-1 and
 * in-plane-antisymmetric-1 (the Rayleigh fit) and the least stable mode at
 * every wind speed (docs/stability.md, section 1a). */
#define MODES_ARNOLDI_NEV 30

typedef enum {
  MODES_AUTO = 0,      /* MODES_ARNOLDI when n > MODES_ARPACK_MIN_N, else dense */
  MODES_DENSE,         /* LAPACK dggev: every finite eigenvalue                */
  MODES_ARNOLDI        /* ARPACK shift-invert: the lowest MODES_ARNOLDI_NEV    */
} modes_method;

typedef struct {
  double sigma;        /* growth rate Re(s), 1/s                               */
  double omega;        /* Im(s) >= 0, rad/s                                    */
  double freq_hz;      /* omega / 2 pi                                         */
  double zeta;         /* damping ratio -Re(s)/|s|                             */
  int oscillatory;     /* 0 for a real eigenvalue                              */
  int spurious;        /* 1 for a massless-rotation or relaxation mode (below)  */
  char family[32];     /* out-of-plane, in-plane-symmetric, in-plane-antisymmetric,
                          torsional, in-plane (no mirror map), massless-rotation,
                          relaxation, non-oscillatory                          */
  int number;          /* 1-based within the family                            */
  char name[48];       /* family-number                                        */
  double frac_out, frac_in, frac_tor;  /* E_o, E_c + E_n, E_t over their sum    */
  double symmetry;     /* in [-1, 1]: +1 symmetric, -1 antisymmetric in-plane   */
} gallop_mode;

typedef struct {
  int nq;              /* length of each shape                                 */
  int nmodes;          /* oscillatory first (by frequency), then massless-rotation
                          modes (by frequency), then real (by sigma, largest first) */
  int noscillatory;    /* the first group: physical oscillatory modes          */
  gallop_mode *modes;
  double *shape_re, *shape_im;  /* nmodes * nq: q part of the eigenvectors,
                                   largest translation scaled to 1 (real)      */
  int ninfinite;       /* dense: eigenvalues filtered as infinite; Arnoldi:
                          Ritz values beyond MODES_S_MAX (normally 0; the
                          infinite eigenvalues are not computed)               */
  int info;            /* dggev's INFO, or dnaupd's info (1: maximum restarts,
                          the converged Ritz values kept)                      */
  modes_method method; /* the solver used: MODES_DENSE or MODES_ARNOLDI        */
  double radius;       /* every eigenvalue with |s| < radius is in the set:
                          INFINITY for dense, the largest |s| kept for Arnoldi
                          (the nearest ones, when ARPACK converged: info 0)   */
} modes_result;

/* Modes of the equilibrium q (nq, static: v = 0) at wind speed W.  With
 * undamped != 0 every damping term (dF/dqd, aerodynamic and Rayleigh) is left
 * out of the pencil: the modes of K and M alone.  Returns 0, or nonzero with
 * the reason in err (system_forces code, allocation, or dggev INFO). */
int modes_compute(gallop_dae *d, const double *q, double W, int undamped,
                  modes_result *res, char *err, size_t errlen);

/* The same with a choice of eigensolver; modes_compute is MODES_AUTO.  The
 * dense result holds every finite eigenvalue; the Arnoldi one only the
 * MODES_ARNOLDI_NEV nearest 0 (res->radius), so a mode named by a caller
 * may be missing (modes_find_named says so). */
int modes_compute_with(gallop_dae *d, const double *q, double W, int undamped,
                       modes_method method, modes_result *res, char *err, size_t errlen);

/* The solver MODES_AUTO (or an explicit choice) means for a DAE of size n. */
modes_method modes_resolve_method(modes_method method, int n);

/* "dense" / "arnoldi" / "auto", and back (-1 for an unknown name). */
const char *modes_method_name(modes_method method);
int modes_method_parse(const char *name);

/* Zero the damping entries of the Jacobians A = dR/dy, B = dR/dy' (nnz
 * values on d's pattern) in place: dF/dv and the rotational dF/d(theta'),
 * leaving the pencil of K and M alone (the undamped = 1 pencil). */
void modes_remove_damping(const gallop_dae *d, double *Av, double *Bv);

/* The shape rule of this header, prepared for one state q: the frame
 * (c, n, o) at q and the mirror map of the reference geometry (computed once
 * per result, O(nnodes^2)).  Both eigensolvers classify with it. */
typedef struct {
  const gallop_system *s;
  double c[3], n[3], o[3];
  int *mirror;         /* nnodes: the node mirrored about midspan, or -1       */
} modes_classifier;

/* 0, or -1 out of memory.  The shapes classified must be of the state of the
 * last assembly on s that asked for a Jacobian (s->Tnode; a residual-only
 * call leaves it). */
int modes_classifier_init(modes_classifier *k, const gallop_system *s, const double *q);
void modes_classifier_free(modes_classifier *k);

/* family, spurious, frac_out, frac_in, frac_tor and symmetry of md from the
 * shape re + i im (nq entries each; im NULL for a real shape), given
 * md->oscillatory. */
void modes_classify(const modes_classifier *k, const double *re, const double *im, gallop_mode *md);

/* Scale the shape re + i im (nq entries each) so that its largest
 * translation (else its largest component) becomes 1: the normalization of
 * every modes_result shape, of both eigensolvers, and so of the start of a
 * run (modes_initial_motion).  The rule, which CSV writers of shapes rely
 * on: phi is multiplied by 1 / phi_k, k the translational DOF of largest
 * modulus, so that phi_k = 1 (real, positive); moduli within a relative
 * MODES_NORM_TIE of the largest tie and the lowest DOF index among them
 * wins (the node nearest the first support, then x before y before z).
 * Without the tie rule the two mirrored, equal components of a symmetric
 * or antisymmetric mode are chosen by rounding, and the shape's sign with
 * them changes from one LAPACK build to another (docs/reliability.md). */
void modes_normalize_shape(const gallop_system *s, double *re, double *im);

void modes_result_free(modes_result *r);

/* The mode named NAME ("in-plane-antisymmetric-1"), or NULL. */
const gallop_mode *modes_find(const modes_result *r, const char *name);

/* modes_find, or NULL with a message in err naming the lowest modes there
 * are and, for an Arnoldi set, how far it reaches (the mode may exist above
 * it: the dense solver has them all). */
const gallop_mode *modes_find_named(const modes_result *r, const char *name, char *err, size_t errlen);

/* The mode a run starts on: the one named NAME, or with NAME NULL or "" the
 * least stable one.  Its index, or -1 with the reason in err (the named mode
 * is missing: modes_find_named's message; or there is no oscillatory mode). */
int modes_start_mode(const modes_result *r, const char *name, char *err, size_t errlen);

/* The real motion of mode k at t = 0, scaled by amp: dq = amp Re(phi) and
 * qd = amp Re(s phi) (nq entries each), i.e. a start on that mode alone. */
void modes_initial_motion(const modes_result *r, int k, double amp, double *dq, double *qd);

/* The one start of a run on a mode (run and compare): the modes of the
 * equilibrium q (nq, static) at W with damping (modes_compute), the mode
 * NAME or the least stable one (modes_start_mode), and its motion
 * (modes_initial_motion) into dq, qd; *md (may be NULL) receives the mode.
 * Returns 0; 2 if the named mode is missing (a user error: err names the
 * modes there are); 1 if the eigensolve failed or there is no oscillatory
 * mode.  There is no fallback: a run that cannot start on the mode asked
 * for does not start (err says why). */
int modes_start_motion(gallop_dae *d, const double *q, double W, const char *name, double amp,
                       double *dq, double *qd, gallop_mode *md, char *err, size_t errlen);

/* Index of the (physical) oscillatory mode with the largest growth rate,
 * -1 if none. */
int modes_least_stable(const modes_result *r);

/* The largest growth rate among the modes left out of modes_least_stable
 * (real eigenvalues and massless-rotation modes), -INFINITY if none. */
double modes_max_real(const modes_result *r);

#endif
