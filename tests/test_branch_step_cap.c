/*
 * test_branch_step_cap.c -- the multipliers' cap on a branch's steps
 * (branch_multiplier_cap, orbit_branch.h), on hand-made multiplier sets:
 * a trivial multiplier at 1 and one other that moves between two points.
 *
 * What the cap must do, with the defaults (ds_near 4, mult_near 5e-3):
 *  - moving towards the unit circle from inside: half the predicted
 *    arclength to the crossing, not below ds_near;
 *  - just crossed out, or outside within mult_near and moving back: at
 *    most ds_near (S1's narrow unstable stretch is walked);
 *  - outside within mult_near and moving away: no cap (past a torus point
 *    the three-span section's branch crawled at ds_near, issue 22);
 *  - inside and moving away: no cap; far outside and moving back: the
 *    distance rule alone.
 */
#include <criterion/criterion.h>
#include <math.h>

#include "analysis/orbits/orbit_branch.h"

/* A trivial multiplier at 1 and a complex pair of modulus r. */
static floquet_result pair(double r, double re[3], double im[3])
{
  const double a = 0.7;   /* argument of the pair, rad */
  re[0] = 1.0; im[0] = 0.0;
  re[1] = r * cos(a); im[1] = r * sin(a);
  re[2] = r * cos(a); im[2] = -r * sin(a);
  floquet_result f = { 0 };
  f.n = 3;
  f.re = re;
  f.im = im;
  f.trivial = 0;
  return f;
}

static double cap(double r_prev, double r_new, double ds_last)
{
  branch_options o;
  branch_options_default(&o);
  double re_p[3], im_p[3], re_n[3], im_n[3];
  const floquet_result fp = pair(r_prev, re_p, im_p), fn = pair(r_new, re_n, im_n);
  return branch_multiplier_cap(&fn, &fp, &o, ds_last, 0.1, 0.09);
}

Test(branch_step_cap, moving_towards_the_circle_halves_the_distance_to_it)
{
  branch_options o;
  branch_options_default(&o);
  /* 0.90 -> 0.95 over ds 100: linear in s, the crossing 100 further on */
  cr_assert_float_eq(cap(0.90, 0.95, 100.0), 50.0, 1e-9);
  /* close to it: not below ds_near */
  cr_assert_float_eq(cap(0.990, 0.9999, 10.0), o.ds_near, 1e-12);
}

Test(branch_step_cap, just_crossed_out_or_moving_back_caps_at_ds_near)
{
  branch_options o;
  branch_options_default(&o);
  cr_assert_float_eq(cap(0.999, 1.001, 50.0), o.ds_near, 1e-12, "just crossed out");
  cr_assert_float_eq(cap(1.004, 1.002, 50.0), o.ds_near, 1e-12, "outside, moving back");
}

Test(branch_step_cap, moving_away_outside_or_inside_leaves_the_step_free)
{
  cr_assert(isinf(cap(1.0002, 1.0004, 50.0)), "outside within mult_near, moving away: %g", cap(1.0002, 1.0004, 50.0));
  cr_assert(isinf(cap(0.95, 0.90, 50.0)), "inside, moving away");
}

Test(branch_step_cap, far_outside_moving_back_follows_the_distance_rule_only)
{
  /* 1.02 -> 1.01 over ds 50: the crossing predicted 50 further on, half of
   * it; beyond mult_near, so not ds_near */
  cr_assert_float_eq(cap(1.02, 1.01, 50.0), 25.0, 1e-9);
}
