/*
 * test_arpack.c -- the shift-invert Arnoldi eigenvalues (modes_arpack.h)
 * against the dense pencil (modes.h, dggev) on a mid-size model: S1 on 64
 * elements (models/verification/s1_64.cfg, 567 DAE unknowns) with its
 * Rayleigh damping, at 10 m/s (galloping: the least stable mode grows) and
 * in still air.
 */
#include <criterion/criterion.h>
#include <math.h>
#include <stdio.h>

#include "analysis/modes.h"
#include "analysis/modes_arpack.h"
#include "analysis/stability.h"
#include "test_util.h"

#define S1_64 "models/verification/s1_64.cfg"

static void compare_at(double W)
{
  gallop_model *m = tu_read(S1_64);
  char err[1024];
  stability_ctx *c = stability_create(m, err, sizeof err);
  cr_assert_not_null(c, "%s", err);
  cr_assert_eq(stability_move_to(c, W), 0, "%s", c->err);
  modes_result mr;
  cr_assert_eq(modes_compute(c->d, c->q, W, 0, &mr, err, sizeof err), 0, "%s", err);
  arpack_result ar;
  cr_assert_eq(modes_arpack_compute(c->d, c->q, W, 30, 0, 0.0, 0.0, &ar, err, sizeof err), 0, "%s", err);
  cr_assert_gt(ar.neig, 10, "only %d eigenvalues converged", ar.neig);

  /* every Arnoldi eigenvalue is one of the dense ones, with the same
   * oscillatory / spurious classification */
  int matched_osc = 0;
  for (int k = 0; k < ar.neig; k++) {
    const arpack_eig *e = &ar.eig[k];
    int best = -1;
    double dmin = INFINITY;
    for (int l = 0; l < mr.nmodes; l++) {
      const double dd = hypot(mr.modes[l].sigma - e->sigma, mr.modes[l].omega - e->omega);
      if (dd < dmin) { dmin = dd; best = l; }
    }
    const double mag = hypot(e->sigma, e->omega);
    cr_assert(best >= 0);
    cr_expect(dmin < 1e-6 * mag, "W = %g: Arnoldi s = %.9g + %.9gi has no dense match (nearest at %.3g)", W,
              e->sigma, e->omega, dmin);
    cr_expect_eq(e->oscillatory, mr.modes[best].oscillatory, "W = %g: s = %g + %gi oscillatory %d vs %d", W,
                 e->sigma, e->omega, e->oscillatory, mr.modes[best].oscillatory);
    cr_expect_eq(e->spurious, mr.modes[best].spurious, "W = %g: s = %g + %gi (%s) spurious %d vs %d", W,
                 e->sigma, e->omega, mr.modes[best].name, e->spurious, mr.modes[best].spurious);
    matched_osc += e->oscillatory && !e->spurious;
  }
  /* the lowest physical modes are all found: the dense modes up to the
   * frequency of the highest Arnoldi one (less a margin) */
  double fmax = 0.0;
  for (int k = 0; k < ar.neig; k++) fmax = fmax > ar.eig[k].freq_hz ? fmax : ar.eig[k].freq_hz;
  int dense_low = 0;
  for (int l = 0; l < mr.nmodes; l++)
    dense_low += mr.modes[l].oscillatory && !mr.modes[l].spurious && mr.modes[l].freq_hz < 0.9 * fmax;
  cr_expect_geq(matched_osc, dense_low, "W = %g: %d physical modes below %.3f Hz, Arnoldi found %d", W,
                dense_low, 0.9 * fmax, matched_osc);
  cr_expect_geq(dense_low, 6, "W = %g: too few modes compared (%d)", W, dense_low);

  /* the least stable mode: same growth rate and frequency */
  const int kd = modes_least_stable(&mr), ka = arpack_least_stable(&ar);
  cr_assert(kd >= 0 && ka >= 0);
  const gallop_mode *md = &mr.modes[kd];
  const arpack_eig *ea = &ar.eig[ka];
  cr_expect(fabs(ea->sigma - md->sigma) < 1e-7 * md->omega + 1e-12,
            "W = %g: least stable growth rate %.10g (Arnoldi) vs %.10g (dense, %s)", W, ea->sigma, md->sigma,
            md->name);
  cr_expect(fabs(ea->freq_hz / md->freq_hz - 1.0) < 1e-8, "W = %g: least stable frequency %.10g vs %.10g Hz",
            W, ea->freq_hz, md->freq_hz);
  cr_log_info("W = %g: least stable %s sigma %.6g 1/s, %.6f Hz; Arnoldi %d eigenvalues, %d OP applications",
              W, md->name, md->sigma, md->freq_hz, ar.neig, ar.nops);
  arpack_result_free(&ar);
  modes_result_free(&mr);
  stability_free(c);
  model_free(m);
}

Test(arpack, agrees_with_dense_pencil_s1_64_galloping_10ms, .timeout = 120)
{
  compare_at(10.0);
}

Test(arpack, agrees_with_dense_pencil_s1_64_still_air, .timeout = 120)
{
  compare_at(0.0);
}
