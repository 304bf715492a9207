/*
 * test_util.c -- shared by the test files (no tests of its own).
 */
#include "test_util.h"

#include <criterion/criterion.h>
#include <math.h>
#include <stdlib.h>

gallop_model *tu_read(const char *path)
{
  char err[1024];
  gallop_model *m = model_read(path, err, sizeof err);
  cr_assert_not_null(m, "model_read(%s): %s", path, err);
  return m;
}

void tu_solve(const char *path, double W, solved_model *out)
{
  char err[512];
  out->m = tu_read(path);
  out->s = system_create(out->m, err, sizeof err);
  cr_assert_not_null(out->s, "system_create: %s", err);
  out->q = calloc((size_t)out->s->nq, sizeof *out->q);
  static_options o;
  static_options_default(&o);
  o.steps = out->m->static_steps;
  const int rc = static_solve(out->s, out->q, W, &o, &out->res);
  cr_assert_eq(rc, 0, "%s at W = %g: %s", path, W, out->res.message);
}

void tu_free(solved_model *sm)
{
  free(sm->q);
  system_free(sm->s);
  model_free(sm->m);
}

void tu_expect_rayleigh_ratios(const stability_ctx *c, const modes_result *mr)
{
  const gallop_model *m = c->m;
  for (int k = 0; k < 2; k++) {
    const gallop_mode *md = modes_find(mr, m->damping_modes[k]);
    cr_assert_not_null(md, "no mode %s", m->damping_modes[k]);
    cr_log_info("e = %g m, %s: zeta %.8f, target %.8f", m->ice_e, md->name, md->zeta, m->damping_ratio);
    cr_expect(fabs(md->zeta - m->damping_ratio) < 1e-3 * m->damping_ratio, "%s: zeta %.8f, target %.8f",
              md->name, md->zeta, m->damping_ratio);
  }
  for (int k = 0; k < 10 && k < mr->noscillatory; k++) {
    const gallop_mode *md = &mr->modes[k];
    const double w0 = hypot(md->sigma, md->omega);
    const double ref = rayleigh_ratio(&c->fit, w0);
    cr_expect(fabs(md->zeta - ref) < 1e-3 * ref, "%s: zeta %.8f, Rayleigh %.8f", md->name, md->zeta, ref);
    cr_expect(md->sigma < 0, "%s: growth rate %g in still air", md->name, md->sigma);
  }
}

double tu_rand(unsigned long *state)
{
  *state = *state * 6364136223846793005UL + 1442695040888963407UL;
  return (double)(*state >> 11) * (1.0 / 9007199254740992.0) - 0.5;
}
