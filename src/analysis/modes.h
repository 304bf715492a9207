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
 * Numbering within each family is by increasing frequency ("out-of-plane-1").
 */
#ifndef GALLOP_MODES_H
#define GALLOP_MODES_H

#include "../system/dae.h"

#define MODES_S_MAX 1e7   /* |s| (1/s) beyond which an eigenvalue counts as infinite */
#define MODES_OSC_TOL 1e-8 /* a pair with |Im s| <= this * |s| is two real eigenvalues */

typedef struct {
  double sigma;        /* growth rate Re(s), 1/s                               */
  double omega;        /* Im(s) >= 0, rad/s                                    */
  double freq_hz;      /* omega / 2 pi                                         */
  double zeta;         /* damping ratio -Re(s)/|s|                             */
  int oscillatory;     /* 0 for a real eigenvalue                              */
  int spurious;        /* 1 for a massless-rotation mode (see below)           */
  char family[32];     /* out-of-plane, in-plane-symmetric, in-plane-antisymmetric,
                          torsional, in-plane (no mirror map), massless-rotation,
                          non-oscillatory                                      */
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
  int ninfinite;       /* eigenvalues filtered as infinite                     */
  int info;            /* dggev's INFO                                         */
} modes_result;

/* Modes of the equilibrium q (nq, static: v = 0) at wind speed W.  With
 * undamped != 0 every damping term (dF/dqd, aerodynamic and Rayleigh) is left
 * out of the pencil: the modes of K and M alone.  Returns 0, or nonzero with
 * the reason in err (system_forces code, allocation, or dggev INFO). */
int modes_compute(gallop_dae *d, const double *q, double W, int undamped,
                  modes_result *res, char *err, size_t errlen);

void modes_result_free(modes_result *r);

/* The mode named NAME ("in-plane-antisymmetric-1"), or NULL. */
const gallop_mode *modes_find(const modes_result *r, const char *name);

/* The real motion of mode k at t = 0, scaled by amp: dq = amp Re(phi) and
 * qd = amp Re(s phi) (nq entries each), i.e. a start on that mode alone. */
void modes_initial_motion(const modes_result *r, int k, double amp, double *dq, double *qd);

/* Index of the (physical) oscillatory mode with the largest growth rate,
 * -1 if none. */
int modes_least_stable(const modes_result *r);

/* The largest growth rate among the modes left out of modes_least_stable
 * (real eigenvalues and massless-rotation modes), -INFINITY if none. */
double modes_max_real(const modes_result *r);

#endif
