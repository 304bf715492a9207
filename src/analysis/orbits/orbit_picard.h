/*
 * orbit_picard.h -- Newton-Picard shooting (issue 23; Lust, Roose, Spence &
 * Champneys, SIAM J. Sci. Comput. 19 (1998) 1188; docs/orbits.md section
 * 3a): Newton on the p-dimensional dominant subspace of the monodromy M,
 * Picard (the flow's own contraction) on its complement, for the shooting
 * equations of orbit_shoot.h with or without the arclength condition.
 *
 * In the scaled variables xi = x / sigma (orbit_subspace.h), with the
 * orthonormal basis V of the subspace, Z = M~ V (one block flow of p
 * directional sensitivities), R = V^T Z, Q = I - V V^T and the residual
 * F = (phi - x) / sigma, the Newton correction dxi = V a + q of
 *   (M~ - I) dxi + f_T dT + f_W dW = -F,  phase, arclength
 * is taken with
 *   q = Q (F + f_T dT + f_W dW + Z a)          (Picard: Q M~ Q q left out)
 *   (R - I) a + V^T f_T dT + V^T f_W dW = -V^T F  (V^T M~ q left out)
 * and the phase and arclength rows written with that q: a dense system of
 * p + 1 (p + 2) unknowns.  Exact on span V; the error in the complement
 * contracts like the largest multiplier left out (< rho), so the
 * iterations are Newton's where M is large and the flow's where it is
 * small.
 *
 * Chord.  A block flow costs p sensitivities, a residual one plain flow:
 * the iterations keep the last (V, Z, R, f_W) -- of the previous branch
 * point too -- and take a new block flow when the iterations left at the
 * chord's measured contraction would cost more than a block flow and the
 * iterations after it (the flows' CPU costs measured as they run), when
 * the contraction is above np_contract, or when the next iterate is
 * expected to be the solution (the block flow there is the one the
 * multipliers need anyway).  The block flows that only steer the
 * iterations (the first, and new products while the residual is above
 * 1e3 ftol) are at jac_tol times the tolerances, as the dense path's
 * Jacobian; every other flow is at the full tolerances, and convergence is
 * accepted only at a block flow at them.
 *
 * At the solution: the multipliers are the Ritz values of the subspace
 * (sol->mult_re, mult_im: p of them, modulus descending; the others are
 * below rho in modulus); orbit_solve takes further SRR steps there until
 * those within np_band of the unit circle move less than np_ritz_tol
 * (the others out to ORBIT_PICARD_BAND less than 100 times it), the
 * values then being those of the block Krylov space of the last two
 * steps (orbit_subspace_krylov_ritz: the same flows, twice the basis); the
 * arclength
 * corrector's tangent solves the same reduced system with the right-hand
 * side of orbit_shoot.h's bordered tangent system.
 */
#ifndef GALLOP_ORBIT_PICARD_H
#define GALLOP_ORBIT_PICARD_H

#include "analysis/statics/newton_kinsol.h"
#include "analysis/orbits/orbit_solution.h"

/* orbit_solve converges the Ritz values within np_band of the unit circle
 * to np_ritz_tol and those out to 1 - this band to 100 np_ritz_tol; the
 * others, down to np_rho, only need to be inside the unit circle (they
 * cannot cross it) and carry the subspace iteration's slower error (S1 at
 * 10 m/s: ~1e-3 for those near rho = 0.5). */
#define ORBIT_PICARD_BAND 0.1

/* Newton-Picard on u = (x0, T) (arc NULL; W fixed) or (x0, T, W), from u
 * (overwritten by the last iterate), the phase condition w . (x0 - xref)
 * = 0 (w: orbit_phase_weights).  The subspace is c->sub (made from the
 * equilibrium's least damped modes at the first call, warm after).  rep:
 * iters, fnorm (the scaled residual's max norm), why; sol: the
 * multipliers, the subspace's size, block_flows, and with arc the tangent.
 * 0 converged, 1 not (rep->why). */
int orbit_picard_newton(orbit_ctx *c, double W, const double *w, const double *xref, const orbit_arclength *arc,
                        double *u, orbit_solution *sol, nk_report *rep);

/* A subspace for c from the equilibrium's modes at W (c->sc at W): the
 * real and imaginary parts of the modes whose multiplier over T,
 * |e^{s T}|, is at least rho / 2, largest first, and f0 (x'(0) at the
 * start: the trivial multiplier's direction; may be NULL), at most the
 * cap of c->o.np_pmax.  0, or 1 with err. */
int orbit_picard_from_modes(orbit_ctx *c, double W, double T, const double *f0, char *err, size_t errlen);

#endif
