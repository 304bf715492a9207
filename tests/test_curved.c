/*
 * test_curved.c -- the beam element about a curved reference (nodal tangent
 * triads, beam_curvature): its tangent against central finite differences,
 * objectivity, and the property it exists for: turning both sections of a
 * tensioned curved element about their own tangents does no work against
 * the tension (the straight element fails this, which is the spurious
 * torsional foundation of docs/theory.md).
 */
#include <criterion/criterion.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/so3.h"
#include "elements/beam_corot.h"
#include "test_util.h"

typedef struct {
  beam_section s;
  double L0, E0[9], X1[3], X2[3];
  beam_curvature cv;
} curved_case;

/* An element of a circular arc of radius rho subtending 2*half (radians),
 * chord from X1 to X2, with the bisector-like end tangents of an arc, under
 * tension from a shortened stress-free length. */
static void make_case(curved_case *c, double len, double half, double strain)
{
  c->s = (beam_section){ 29.7e6, 740.0, 740.0, 180.0 };
  double X1[3] = { 0, 0, 0 }, X2[3] = { len, 0, 0 };
  memcpy(c->X1, X1, sizeof X1);
  memcpy(c->X2, X2, sizeof X2);
  c->L0 = len / (1.0 + strain);
  mat3_identity(c->E0);
  /* tangents tilted in the x-z plane by +-half about local y */
  const double t1[3] = { cos(half), 0.0, sin(half) }, t2[3] = { cos(half), 0.0, -sin(half) };
  cr_assert_eq(beam_curvature_init(&c->cv, c->E0, c->X1, c->X2, t1, t2), 0);
}

static void rotate_case(curved_case *c, const double Q[9], const double shift[3])
{
  double x[3], E[9];
  mat3_vec(Q, c->X1, x);
  for (int i = 0; i < 3; i++) c->X1[i] = x[i] + shift[i];
  mat3_vec(Q, c->X2, x);
  for (int i = 0; i < 3; i++) c->X2[i] = x[i] + shift[i];
  mat3_mul(Q, c->E0, E);
  memcpy(c->E0, E, sizeof E);
  mat3_mul(Q, c->cv.T1, E);
  memcpy(c->cv.T1, E, sizeof E);
  mat3_mul(Q, c->cv.T2, E);
  memcpy(c->cv.T2, E, sizeof E);
}

Test(curved, reference_local_rotations_are_the_arc_slopes)
{
  curved_case c;
  make_case(&c, 16.7, 0.00575, 8.6e-4);
  /* theta0 about local y: +-half (the tangents tilt toward +z at node 1) */
  cr_assert_float_eq(fabs(c.cv.th01[1]), 0.00575, 1e-12);
  cr_assert_float_eq(c.cv.th01[1], -c.cv.th02[1], 1e-12);
  cr_assert_float_eq(c.cv.th01[0], 0.0, 1e-15);
}

Test(curved, reference_state_carries_only_the_prestress)
{
  curved_case c;
  make_case(&c, 16.7, 0.00575, 8.6e-4);
  double I[9], f[12];
  beam_corot_local loc;
  mat3_identity(I);
  beam_corot_eval_curved(&c.s, c.L0, c.E0, &c.cv, c.X1, c.X2, I, I, f, NULL, &loc);
  cr_assert_float_eq(loc.N, c.s.EA * (16.7 - c.L0) / c.L0, 1e-9 * loc.N);
  /* end forces along the chord, equal and opposite */
  cr_assert_float_eq(f[0], -loc.N, 1e-9 * loc.N);
  cr_assert_float_eq(f[6], loc.N, 1e-9 * loc.N);
}

Test(curved, common_twist_about_the_tangents_does_no_work_against_tension)
{
  const double phis[3] = { 0.3, 1.0, 2.0 };
  for (int straight = 0; straight < 2; straight++) {
    curved_case c;
    make_case(&c, 16.7, 0.00575, 8.6e-4);
    double I[9], f[12];
    beam_corot_local loc0, loc;
    mat3_identity(I);
    const beam_curvature *cv = straight ? NULL : &c.cv;
    beam_corot_eval_curved(&c.s, c.L0, c.E0, cv, c.X1, c.X2, I, I, f, NULL, &loc0);
    double worst = 0.0;
    for (int k = 0; k < 3; k++) {
      /* each node turns by phi about its own reference tangent */
      double w1[3], w2[3], R1[9], R2[9];
      for (int i = 0; i < 3; i++) {
        w1[i] = phis[k] * c.cv.T1[3 * i];
        w2[i] = phis[k] * c.cv.T2[3 * i];
      }
      so3_exp(w1, R1);
      so3_exp(w2, R2);
      beam_corot_eval_curved(&c.s, c.L0, c.E0, cv, c.X1, c.X2, R1, R2, f, NULL, &loc);
      worst = fmax(worst, fabs(loc.N - loc0.N) / loc0.N);
    }
    if (straight)
      cr_expect_gt(worst, 1e-3, "the straight element should feel the twist in its tension (%.3e)", worst);
    else
      cr_expect_lt(worst, 1e-12, "tension changed by %.3e under a common twist", worst);
  }
}

/* Central-difference tangent in spin form. */
static double fd_error(const curved_case *c, const double x1[3], const double x2[3],
                       const double R1[9], const double R2[9])
{
  double f[12], K[144], fp[12], fm[12];
  beam_corot_eval_curved(&c->s, c->L0, c->E0, &c->cv, x1, x2, R1, R2, f, K, NULL);
  double num = 0.0, den = 0.0;
  for (int j = 0; j < 12; j++) {
    const int node = j / 6, rot = (j % 6) >= 3, k = j % 3;
    const double h = rot ? 1e-6 : 1e-6 * c->L0;
    double xp[2][3], xm[2][3], Rp[2][9], Rm[2][9];
    memcpy(xp[0], x1, 24); memcpy(xp[1], x2, 24); memcpy(xm[0], x1, 24); memcpy(xm[1], x2, 24);
    memcpy(Rp[0], R1, 72); memcpy(Rp[1], R2, 72); memcpy(Rm[0], R1, 72); memcpy(Rm[1], R2, 72);
    if (rot) {
      double w[3] = { 0, 0, 0 }, E[9], T[9];
      w[k] = h;
      so3_exp(w, E);
      mat3_mul(E, node ? R2 : R1, T);
      memcpy(Rp[node], T, 72);
      w[k] = -h;
      so3_exp(w, E);
      mat3_mul(E, node ? R2 : R1, T);
      memcpy(Rm[node], T, 72);
    } else {
      xp[node][k] += h;
      xm[node][k] -= h;
    }
    beam_corot_eval_curved(&c->s, c->L0, c->E0, &c->cv, xp[0], xp[1], Rp[0], Rp[1], fp, NULL, NULL);
    beam_corot_eval_curved(&c->s, c->L0, c->E0, &c->cv, xm[0], xm[1], Rm[0], Rm[1], fm, NULL, NULL);
    for (int i = 0; i < 12; i++) {
      const double d = (fp[i] - fm[i]) / (2.0 * h) - K[12 * i + j];
      num += d * d;
      den += K[12 * i + j] * K[12 * i + j];
    }
  }
  return sqrt(num / den);
}

Test(curved, tangent_matches_finite_differences_with_large_rotations)
{
  unsigned long seed = 99;
  double worst = 0.0;
  for (int t = 0; t < 20; t++) {
    curved_case c;
    make_case(&c, 10.0 + 10.0 * (tu_rand(&seed) + 0.5), 0.3 * tu_rand(&seed), 1e-3 * (tu_rand(&seed) + 0.5));
    c.s.EIy = 740.0 * (1.0 + tu_rand(&seed));
    /* a random rigid placement of the reference */
    double w[3] = { 3 * tu_rand(&seed), 3 * tu_rand(&seed), 3 * tu_rand(&seed) }, Q[9];
    const double shift[3] = { 5 * tu_rand(&seed), 5 * tu_rand(&seed), 5 * tu_rand(&seed) };
    so3_exp(w, Q);
    rotate_case(&c, Q, shift);
    /* a deformed state: large common rotation, moderate relative ones */
    double g[3] = { 2 * tu_rand(&seed), 2 * tu_rand(&seed), 2 * tu_rand(&seed) }, G[9], R1[9], R2[9], E[9];
    so3_exp(g, G);
    double d1[3] = { 0.4 * tu_rand(&seed), 0.4 * tu_rand(&seed), 0.4 * tu_rand(&seed) };
    double d2[3] = { 0.4 * tu_rand(&seed), 0.4 * tu_rand(&seed), 0.4 * tu_rand(&seed) };
    so3_exp(d1, E);
    mat3_mul(E, G, R1);
    so3_exp(d2, E);
    mat3_mul(E, G, R2);
    double x1[3], x2[3];
    mat3_vec(G, c.X1, x1);
    mat3_vec(G, c.X2, x2);
    for (int i = 0; i < 3; i++) {
      x1[i] += 0.05 * tu_rand(&seed);
      x2[i] += 0.05 * tu_rand(&seed);
    }
    worst = fmax(worst, fd_error(&c, x1, x2, R1, R2));
  }
  cr_expect_lt(worst, 1e-6, "worst relative FD error %.3e", worst);
  printf("curved element: worst relative FD tangent error %.3e\n", worst);
}

Test(curved, rigid_motion_of_the_reference_gives_no_force)
{
  curved_case c;
  make_case(&c, 12.0, 0.2, 0.0);
  double w[3] = { 1.1, -2.0, 0.7 }, Q[9], f[12], x1[3], x2[3];
  const double shift[3] = { 3.0, -1.0, 2.0 };
  so3_exp(w, Q);
  mat3_vec(Q, c.X1, x1);
  mat3_vec(Q, c.X2, x2);
  for (int i = 0; i < 3; i++) { x1[i] += shift[i]; x2[i] += shift[i]; }
  beam_corot_eval_curved(&c.s, c.L0, c.E0, &c.cv, x1, x2, Q, Q, f, NULL, NULL);
  for (int i = 0; i < 12; i++) cr_expect_lt(fabs(f[i]), 1e-9 * c.s.EA * 1e-3, "f[%d] = %g", i, f[i]);
}
