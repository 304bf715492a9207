/*
 * test_mesh_grading.c -- graded cable meshes (cable.grading):
 *   - the spacing: symmetric, end elements of the given x-extent, a common
 *     ratio, nodes on the analytic catenary; bad gradings are refused;
 *   - with cable.loads = "consistent" the prestressed reference is an
 *     equilibrium under self-weight on a graded mesh: the sag is the
 *     catenary's within 1 mm and the nodes turn only with the chords of the
 *     lumped-load polygon, as with the straight element (independent: its
 *     reference has no end moments at all); with lumped loads it is not.
 */
#include <criterion/criterion.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "analysis/cable_measures.h"
#include "core/so3.h"
#include "model/irvine.h"
#include "test_util.h"

Test(mesh_grading, nodes_are_graded_and_on_the_catenary)
{
  static const char *const kv[] = { "cable.grading.end_length", "2.0" };
  gallop_model *m = tu_read_variant("models/benchmark/benchmark.cfg", 1, kv);
  const int n = m->nelem;
  const double w = m->mass * 9.81;
  cr_expect_float_eq(m->X[3], 2.0, 1e-12, "end element spans %.15g m in x", m->X[3]);
  cr_expect_gt(m->grading_ratio, 1.0);
  for (int e = 0; e < n; e++) {
    const double dx = m->X[3 * (e + 1)] - m->X[3 * e], dxm = m->X[3 * (n - e)] - m->X[3 * (n - e - 1)];
    cr_expect_float_eq(dx, dxm, 1e-9, "element %d: %.12g m, its mirror %.12g m", e, dx, dxm);
    if (e > 0 && e < n / 2) {
      const double prev = m->X[3 * e] - m->X[3 * (e - 1)];
      cr_expect_float_eq(dx / prev, m->grading_ratio, 1e-9, "ratio at element %d", e);
    }
  }
  for (int i = 0; i <= n; i++)
    cr_expect_float_eq(m->X[3 * i + 2], catenary_z(m->X[3 * i], m->span, w, m->H), 1e-12, "node %d off the catenary", i);
  model_free(m);
}

Test(mesh_grading, bad_gradings_are_refused)
{
  static const char *const bad[2][2] = { { "cable.grading.end_length", "20.0" },   /* > span/16 */
                                         { "cable.grading.end_length", "0.01" } }; /* ratio > 2 */
  for (int k = 0; k < 2; k++) {
    char err[1024];
    gallop_model *m = tu_try_variant("models/benchmark/benchmark.cfg", 1, bad[k], err, sizeof err);
    cr_expect_null(m, "end_length %s accepted", bad[k][1]);
    model_free(m);
    cr_expect(strstr(err, "cable.grading.end_length") != NULL, "message does not name the key: %s", err);
    printf("end_length %s: %s\n", bad[k][1], err);
  }
}

/* Max |rotation| over the nodes and the sag, solved under self-weight. */
static void self_weight(const char *const *kv, int nkv, double *rot, double *sag)
{
  solved_model sm;
  tu_solve_model(tu_read_variant("models/benchmark/benchmark.cfg", nkv, kv), 0.0, &sm);
  cable_summary cs;
  cable_summarize(sm.s, sm.q, &cs);
  *sag = cs.sag;
  *rot = 0.0;
  /* the solver folds converged rotations into the base rotations Rb */
  for (int i = 0; i < sm.s->nnodes; i++) {
    double th[3] = { 0.0, 0.0, 0.0 }, E[9], R[9], w[3];
    for (int k = 0; k < 3; k++) {
      const int d = sm.s->eq[6 * i + 3 + k];
      if (d >= 0) th[k] = sm.q[d];
    }
    so3_exp(th, E);
    mat3_mul(E, sm.s->Rb + 9 * i, R);
    so3_log(R, w);
    *rot = fmax(*rot, vec3_norm(w));
  }
  tu_free(&sm);
}

Test(mesh_grading, graded_catenary_is_in_equilibrium_under_self_weight)
{
  static const char *const curved[] = { "cable.grading.end_length", "2.0", "cable.loads", "\"consistent\"" };
  static const char *const lumped[] = { "cable.grading.end_length", "2.0" };
  static const char *const straight[] = { "cable.grading.end_length", "2.0", "cable.element", "\"straight\"" };
  gallop_model *m = tu_read("models/benchmark/benchmark.cfg");
  const double cat = catenary_sag(m->span, m->mass * 9.81, m->H);
  model_free(m);
  double rc, sc, rs, ss, rl, sl;
  self_weight(curved, 2, &rc, &sc);
  self_weight(lumped, 1, &rl, &sl);
  self_weight(straight, 2, &rs, &ss);
  printf("graded 16 (end 2 m): curved sag %.6f m, max rotation %.3e rad; straight sag %.6f m, "
         "max rotation %.3e rad; catenary %.6f m; curved with lumped loads: sag %.6f m, max rotation %.3e rad\n",
         sc, rc, ss, rs, cat, sl, rl);
  /* the failure the consistent loads cure (and that makes this test able to fail) */
  cr_expect_gt(fabs(sl - cat), 0.01, "lumped loads: sag %.6f m, catenary %.6f m", sl, cat);
  cr_expect_lt(fabs(sc - cat), 1e-3, "curved: sag %.6f m, catenary %.6f m", sc, cat);
  cr_expect_lt(fabs(ss - cat), 1e-3, "straight: sag %.6f m, catenary %.6f m", ss, cat);
  /* what is left is the lumped-load polygon's own adjustment (tens of
   * micrometres), which turns the chords by about 1e-6 rad: the curved
   * element adds nothing to it */
  cr_expect_lt(rc, 2e-6, "curved: max rotation %.3e rad", rc);
  cr_expect_lt(fabs(rc - rs), 1e-7, "curved %.3e rad vs straight %.3e rad", rc, rs);
}
