/*
 * orbit_subspace.h -- the dominant subspace of a monodromy matrix for the
 * Newton-Picard shooting (orbit_picard.h; Lust, Roose, Spence & Champneys,
 * SIAM J. Sci. Comput. 19 (1998) 1188): an orthonormal basis V of the
 * invariant subspace of the p multipliers of largest modulus, kept by
 * subspace iteration with Schur-Rayleigh-Ritz (SRR) from products Z = M V,
 * and the basis's adaptation to the spectrum.  Linear algebra only: the
 * products come from the caller (block flows of p sensitivities).
 *
 * Variables.  V and Z are in the scaled variables xi = x / sigma (sigma:
 * the unknowns' kind sizes, orbit_ctx.scale), so that an orthonormal basis
 * weighs metres, radians and m/s alike; M~ = diag(sigma)^-1 M diag(sigma)
 * has M's eigenvalues.
 *
 * One SRR step: Z = M~ V (the caller), S = V^T Z, the real Schur form
 * S = Y R Y^T ordered by modulus (largest first: LAPACK dgees, dtrexc),
 * V <- V Y, Z <- Z Y (still Z = M~ V), the Ritz values from R's diagonal
 * blocks.  The next basis is orth(Z) (one power step: orbit_subspace_power),
 * so that the leading columns converge to the dominant Schur vectors as
 * (|mu_{p+1}| / |mu_i|)^k.  Along a branch the basis of one point is the
 * start of the next (warm start).
 *
 * Adaptation (orbit_subspace_adapt): p_want = (number of Ritz values of
 * modulus >= rho) + guard, at most pmax; a larger basis is cut (never
 * through a complex pair), a smaller one grows by that many columns at
 * the next power step (pseudo-random vectors, orthogonalized).  So every
 * multiplier that could cross the unit circle (|mu| >= rho) stays inside.
 */
#ifndef GALLOP_ORBIT_SUBSPACE_H
#define GALLOP_ORBIT_SUBSPACE_H

#include <stddef.h>

typedef struct orbit_subspace {
  int nd, cap;              /* rows, largest number of columns                  */
  int p;                    /* columns of V (and of Z when have_z)              */
  int have_z;               /* Z = M~ V holds for the p columns                 */
  int grow;                 /* columns to add at the next power step            */
  double *V, *Z;            /* nd x cap each, column-major                      */
  double *R;                /* the Schur form V^T Z after orbit_subspace_ritz
                               (p x p, leading dimension ldr)                  */
  int ldr;
  double *wr, *wi;          /* cap: the Ritz values, modulus descending         */
  double resid;             /* |Z - V R|_F / |Z|_F after orbit_subspace_ritz:
                               how far span V is from invariant               */
  double *lead_resid;       /* cap: the same over the leading j + 1 columns (the
                               invariance of the leading Schur vectors)       */
  double *sigma;            /* nd: the scales V and Z are expressed in          */
  double *fT, *fW;          /* nd: x'(T) and d phi / d W (scaled) of the block
                               flow that gave Z; fW valid when have_fw        */
  int have_fw;
  double *f0;               /* nd: x'(0) (scaled, unit) at the last block flow's x0:
                               put first by the power step (have_f0)          */
  int have_f0;
  unsigned long seed;       /* of the pseudo-random columns                     */
  long srr_steps;           /* Rayleigh-Ritz steps so far                       */
  double fresh_rate;        /* orbit_picard.c: the residual's contraction in the
                               iteration after new products (running mean)     */
} orbit_subspace;

/* A subspace of nd rows and at most cap columns, empty (p = 0), expressed in
 * the scales sigma (nd, copied).  NULL out of memory. */
orbit_subspace *orbit_subspace_new(int nd, int cap, const double *sigma);
void orbit_subspace_free(orbit_subspace *s);

/* Columns 0..p-1 of V orthonormalized (modified Gram-Schmidt, twice),
 * the same column operations applied to Z when with_z (Z = M~ V stays
 * true); columns that vanish (below 1e-10 of their norm) are dropped.
 * Returns the new p. */
int orbit_subspace_orth(orbit_subspace *s, int with_z);

/* The Rayleigh-Ritz step on (V, Z): R, the Schur rotation of V and Z, the
 * Ritz values, resid.  0, or 1 (LAPACK failed: err). */
int orbit_subspace_ritz(orbit_subspace *s, char *err, size_t errlen);

/* The Ritz values of M~ on span[Vp, V], from the images [Zp, Z]: Vp (nd x
 * pp) and Zp = M~ Vp are a step's pairs kept by the caller, V and Z s's
 * current ones, all at the same orbit and in s's scales.  When V spans
 * M~ Vp (the next power step), the union is the block Krylov space
 * span{Vp, M~ Vp}, twice the basis for no flow: its Ritz values near the
 * unit circle converge in fewer steps than the basis's own (docs/orbits.md,
 * Newton-Picard: S1 at 10 m/s, the leading pair's modulus within 8e-8 of
 * the dense monodromy's after three steps, where the basis's took six for
 * 1.2e-7).
 * Columns within ORBIT_SUBSPACE_DROP of the span of those before them are
 * dropped (their images would carry the flows' noise amplified).  wr, wi
 * (pp + p each at least): modulus descending, a complex pair's positive
 * imaginary part first.  Returns how many (0 .. pp + p), or -1 (out of
 * memory, or LAPACK failed: err). */
int orbit_subspace_krylov_ritz(const orbit_subspace *s, const double *Vp, const double *Zp, int pp, double *wr,
                               double *wi, char *err, size_t errlen);

/* The p wanted from the Ritz values (module comment): cut now, or grow at
 * the next power step.  Returns the number of Ritz values >= rho. */
int orbit_subspace_adapt(orbit_subspace *s, double rho, int guard, int pmax);

/* The next basis: V <- orth(Z) (have_z) or orth(V), plus the columns to
 * grow, with the flow direction f0 first when known (have_f0: the trivial
 * multiplier's eigenvector, exact on an orbit); have_z off.  Returns p. */
int orbit_subspace_power(orbit_subspace *s);

/* New scales sigma_new: V, Z, fT, fW carried into them (rows times
 * sigma / sigma_new), V orthonormalized again with Z following, and, with
 * Z, the Rayleigh-Ritz step again.  0, or 1 (err). */
int orbit_subspace_rescale(orbit_subspace *s, const double *sigma_new, char *err, size_t errlen);

/* Append k columns (nd x k, scaled) to V, at most cap; have_z off (Z
 * does not hold for them).  Returns p. */
int orbit_subspace_append(orbit_subspace *s, const double *cols, int k);

#endif
