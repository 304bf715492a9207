/*
 * test_section_model.c -- the `line` group of the model format
 * (docs/model-format.md, "line"):
 *   - a one-span line with rigid dead-ends is the cable generator's model
 *     to the last bit (nodes, stress-free lengths, frames, aerodynamic
 *     elements) and gives the same equilibrium;
 *   - the stringing state: every span is the catenary of the given H between
 *     its clamps, 3 m below the attachment points where a suspension string
 *     hangs (closed form, cable_theory.h), and a named span's sag gives the H
 *     of cable_theory.h's Brent solver; in still air the strings stay where
 *     the convention puts them (plumb, the strain string along its force);
 *   - every bad input the issue lists is refused with FILE:LINE: key, and no
 *     model escapes;
 *   - --set reaches list elements (line.spans[1].elevation).
 */
#include <criterion/criterion.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "analysis/post/cable_measures.h"
#include "core/so3.h"
#include "io/vtk_write.h"
#include "model/cable_theory.h"
#include "model/model_ice.h"
#include "test_util.h"

#define MASS 1.80
#define H_B 25536.0
#define G 9.81

static gallop_model *read_text(const char *text, char *err, size_t errlen)
{
  return tu_try_text(text, err, errlen);
}

#define HEAD "gravity = [0.0, 0.0, -9.81];\n" \
             "section = { EA = 29.7e6; EI = 740.0; GJ = 180.0; mass = 1.80; };\n"   /* lines 1-2 */
#define AERO "aero = { diameter = 0.0281; table = \"@MODELS@/aero/u_ice_representative.csv\"; moment = false; };\n"

/* ---- one span ------------------------------------------------------------ */

Test(section_model, one_span_line_is_the_cable_to_the_last_bit)
{
  char err[1024];
  gallop_model *c = read_text(HEAD "cable = { span = 267.0; horizontal_tension = 25536.0; elements = 24;\n"
                              "  grading = { end_length = 2.0; ratio = 2.0; }; };\n"
                              "aero = { diameter = 0.0281; table = \"@MODELS@/aero/u_ice_representative.csv\"; moment = false;\n"
                              "  elements = 12; };\n",
                              err, sizeof err);
  cr_assert_not_null(c, "%s", err);
  gallop_model *l = read_text(HEAD "line = { horizontal_tension = 25536.0; elements = 24; aero_elements = 12;\n"
                              "  grading = { end_length = 2.0; ratio = 2.0; };\n"
                              "  spans = ( { length = 267.0; } );\n"
                              "  supports = ( { type = \"dead-end\"; }, { type = \"dead-end\"; } ); };\n" AERO,
                              err, sizeof err);
  cr_assert_not_null(l, "%s", err);
  cr_assert_eq(l->nnodes, c->nnodes);
  cr_assert_eq(l->nelem, c->nelem);
  cr_assert_eq(l->naero, c->naero);
  cr_expect_eq(memcmp(l->X, c->X, 3 * (size_t)c->nnodes * sizeof *c->X), 0, "nodes differ");
  cr_expect_eq(memcmp(l->L0, c->L0, (size_t)c->nelem * sizeof *c->L0), 0, "stress-free lengths differ");
  cr_expect_eq(memcmp(l->E0, c->E0, 9 * (size_t)c->nelem * sizeof *c->E0), 0, "element frames differ");
  cr_expect_eq(memcmp(l->A0, c->A0, 3 * (size_t)c->nnodes * sizeof *c->A0), 0, "ice axes differ");
  cr_expect_eq(memcmp(l->fixed, c->fixed, 6 * (size_t)c->nnodes), 0, "restraints differ");
  cr_expect_eq(memcmp(l->aero_elem, c->aero_elem, 3 * (size_t)c->naero * sizeof *c->aero_elem), 0);
  solved_model a, b;
  tu_solve_model(c, 12.0, &a);
  tu_solve_model(l, 12.0, &b);
  cr_assert_eq(a.s->nq, b.s->nq);
  cr_assert_eq(a.s->nnz, b.s->nnz);
  double dmax = 0.0, qmax = 0.0;
  for (int i = 0; i < a.s->nq; i++) dmax = fmax(dmax, fabs(a.q[i] - b.q[i])), qmax = fmax(qmax, fabs(a.q[i]));
  cr_log_info("one span: |q_line - q_cable| = %.3g of %.3g", dmax, qmax);
  cr_expect_eq(dmax, 0.0, "the one-span line's equilibrium differs from the cable's by %.3g", dmax);
  tu_free(&a);
  tu_free(&b);
}

/* ---- the stringing state ---------------------------------------------------- */

#define THREE HEAD "line = { horizontal_tension = 25536.0; elements = 24;\n" \
  "  insulator = { length = 3.0; mass = 60.0; };\n"                                   \
  "  spans = ( { length = 267.0; }, { length = 300.0; elevation = 10.0; }, { length = 250.0; } );\n" \
  "  supports = ( { type = \"dead-end\"; insulator = { length = 2.5; mass = 40.0; }; },\n"          \
  "    { type = \"suspension\"; }, { type = \"suspension\"; }, { type = \"dead-end\"; } ); };\n"

Test(section_model, stringing_state_is_the_catenary_of_H_between_the_clamps)
{
  char err[1024];
  gallop_model *m = read_text(THREE AERO, err, sizeof err);
  cr_assert_not_null(m, "%s", err);
  const gallop_line *L = m->line;
  cr_assert_eq(L->nspans, 3);
  const double w = MASS * G;
  /* span 3: level, from the clamp 3 m below the third support to the dead-end */
  const line_span *s3 = L->span + 2;
  const double *a = m->X + 3 * s3->first_node;
  cr_expect_float_eq(a[2], 10.0 - 3.0, 1e-12, "clamp of support 3 at z = %g", a[2]);
  cr_expect_float_eq(m->X[3 * L->sup[2].tower_node + 2], 10.0, 1e-12);
  double worst = 0.0;
  for (int i = 1; i < s3->nelem; i++) {
    const double *x = m->X + 3 * (s3->first_node + i);
    /* the end clamp is 3 m higher than the near one: the vertex abscissa of
     * the inclined catenary, then z against cosh (not line_catenary.c) */
    const double l = s3->chord[0], h = s3->chord[2], aa = H_B / w;
    const double x0 = 0.5 * l - aa * asinh(h / (2.0 * aa * sinh(0.5 * l / aa)));
    const double z = aa * (cosh((x[0] - a[0] - x0) / aa) - cosh(x0 / aa));
    worst = fmax(worst, fabs(x[2] - a[2] - z));
  }
  cr_expect_lt(worst, 1e-9, "span 3 off its catenary by %g m", worst);
  cr_expect_float_eq(s3->chord[2], 3.0, 1e-12, "span 3 rises %g m to the dead-end", s3->chord[2]);
  /* element stress-free lengths: the chord tension N = H L / dx */
  const int e = s3->first_elem + 5;
  const double *xa = m->X + 3 * m->elem[2 * e], *xb = m->X + 3 * m->elem[2 * e + 1];
  const double dx = xb[0] - xa[0], Le = hypot(dx, xb[2] - xa[2]);
  cr_expect_float_eq(m->L0[e], Le / (1.0 + H_B * Le / dx / 29.7e6), 1e-14);
  model_free(m);
  /* the sag of a named span gives H: the level middle span of a copy */
  gallop_model *q = read_text(HEAD "line = { sag = { span = 2; value = 7.0; }; elements = 24;\n"
                              "  insulator = { length = 3.0; mass = 60.0; };\n"
                              "  spans = ( { length = 267.0; }, { length = 300.0; }, { length = 250.0; } );\n"
                              "  supports = ( { type = \"dead-end\"; }, { type = \"suspension\"; },\n"
                              "    { type = \"suspension\"; }, { type = \"dead-end\"; } ); };\n" AERO, err, sizeof err);
  cr_assert_not_null(q, "%s", err);
  const double Href = catenary_H_from_sag(300.0, w, 7.0);
  cr_expect_lt(fabs(q->line->H - Href) / Href, 1e-12, "H %.10g from the sag, Brent %.10g", q->line->H, Href);
  model_free(q);
}

Test(section_model, still_air_equilibrium_keeps_the_stringing_convention)
{
  char err[1024];
  gallop_model *m = read_text(THREE AERO, err, sizeof err);
  cr_assert_not_null(m, "%s", err);
  solved_model sm;
  tu_solve_model(m, 0.0, &sm);
  double N[200];
  cr_assert_lt(m->nelem, 200);
  system_axial_forces(sm.s, sm.q, N);
  for (int k = 0; k < 3; k++) {
    const double H = cable_span_horizontal_tension(sm.s, sm.q, N, k);
    cr_expect_lt(fabs(H - H_B) / H_B, 2e-3, "span %d: H = %.2f N, strung at %.0f N", k + 1, H, H_B);
  }
  /* the strings where the convention put them: plumb, and the strain string
   * along the force it carries (its angle as read) */
  for (int j = 0; j < 4; j++) {
    if (m->line->sup[j].insulator < 0) continue;
    const line_insulator *ins = m->line->ins + m->line->sup[j].insulator;
    const double *A = m->X + 3 * ins->top, *B = m->X + 3 * ins->bottom;
    const double ref = atan2(B[0] - A[0], A[2] - B[2]) * 180.0 / M_PI;
    double tr, lo;
    cr_assert_eq(cable_insulator_swing_deg(sm.s, sm.q, j, &tr, &lo), 0);
    cr_log_info("support %d: string at %.4f deg along the line (stringing state %.4f), %.2e across", j + 1, lo,
                ref, tr);
    cr_expect_lt(fabs(lo - ref), 0.02, "support %d: the string turned from %.4f to %.4f deg", j + 1, ref, lo);
    cr_expect_lt(fabs(tr), 1e-9);
  }
  tu_free(&sm);
}

/* ---- bad input -------------------------------------------------------------- */

static void expect_refused(const char *text, int line, const char *key, const char *what)
{
  char err[1024] = "", want[256];
  gallop_model *m = tu_try_text(text, err, sizeof err);
  cr_assert_null(m, "accepted:\n%s", text);
  snprintf(want, sizeof want, "/model.cfg:%d: key '%s'", line, key);
  cr_expect_not_null(strstr(err, want), "message '%s' lacks '%s'", err, want);
  cr_expect_not_null(strstr(err, what), "message '%s' lacks '%s'", err, what);
}

#define LINE3(SPANS, SUPS, EXTRA) HEAD "line = { horizontal_tension = 25536.0; elements = 24;\n" \
  "  insulator = { length = 3.0; mass = 60.0; };\n" EXTRA "  spans = (\n" SPANS "  );\n  supports = (\n" SUPS "  );\n};\n" AERO
#define SPANS3 "    { length = 267.0; },\n    { length = 267.0; },\n    { length = 267.0; }\n"   /* lines 6-8 */
#define SUPS4 "    { type = \"dead-end\"; },\n    { type = \"suspension\"; },\n" \
              "    { type = \"suspension\"; },\n    { type = \"dead-end\"; }\n"             /* lines 11-14 */

Test(section_errors, every_bad_input_of_the_issue_names_file_line_and_key)
{
  /* counts of spans and supports that do not match */
  expect_refused(LINE3(SPANS3, "    { type = \"dead-end\"; },\n    { type = \"suspension\"; },\n"
                       "    { type = \"dead-end\"; }\n", ""), 10, "line.supports", "needs 4 supports");
  /* a dead-end between two suspension supports */
  expect_refused(LINE3(SPANS3, "    { type = \"dead-end\"; },\n    { type = \"suspension\"; },\n"
                       "    { type = \"dead-end\"; },\n    { type = \"dead-end\"; }\n", ""),
                 13, "line.supports[2].type", "first or the last support");
  /* a non-positive span or insulator length */
  expect_refused(LINE3("    { length = 267.0; },\n    { length = 0.0; },\n    { length = 267.0; }\n", SUPS4, ""), 7,
                 "line.spans[1].length", "must be positive");
  expect_refused(LINE3(SPANS3, "    { type = \"dead-end\"; },\n    { type = \"suspension\"; insulator = { length = -3.0; }; },\n"
                       "    { type = \"suspension\"; },\n    { type = \"dead-end\"; }\n", ""),
                 12, "line.supports[1].insulator.length", "must be positive");
  /* a negative mass or stiffness */
  expect_refused(LINE3(SPANS3, "    { type = \"dead-end\"; },\n    { type = \"suspension\"; insulator = { mass = -60.0; }; },\n"
                       "    { type = \"suspension\"; },\n    { type = \"dead-end\"; }\n", ""),
                 12, "line.supports[1].insulator.mass", "non-negative");
  expect_refused(LINE3(SPANS3, "    { type = \"dead-end\"; },\n    { type = \"suspension\"; kx = -2e6; },\n"
                       "    { type = \"suspension\"; },\n    { type = \"dead-end\"; }\n", ""),
                 12, "line.supports[1].kx", "must be positive");
  expect_refused(LINE3(SPANS3, SUPS4, "  attachments = ( { type = \"mass\"; span = 2; at = 100.0;\n"
                       "    mass = -5.0; } );\n"), 6, "line.attachments[0].mass", "must be positive");
  /* an insulator that would hang below the ground given */
  expect_refused(LINE3(SPANS3, SUPS4, "  ground = -2.0;\n"), 4, "line.supports[1].insulator.length",
                 "below the ground");
  /* an attachment placed outside its span */
  expect_refused(LINE3(SPANS3, SUPS4, "  attachments = ( { type = \"pendulum\"; span = 2;\n"
                       "    at = 280.0; mass = 20.0; arm = 0.4; } );\n"), 6, "line.attachments[0].at", "outside its span");
  /* a sag that cannot be reached */
  expect_refused(HEAD "line = { sag = { span = 2;\n  value = 150.0; }; elements = 24;\n"
                 "  insulator = { length = 3.0; mass = 60.0; };\n  spans = (\n" SPANS3 "  );\n  supports = (\n" SUPS4
                 "  );\n};\n" AERO, 4, "line.sag.value", "cannot be reached");
  expect_refused(HEAD "line = { sag = { span = 2;\n  value = 0.001; }; elements = 24;\n"
                 "  insulator = { length = 3.0; mass = 60.0; };\n  spans = (\n" SPANS3 "  );\n  supports = (\n" SUPS4
                 "  );\n};\n" AERO, 4, "line.sag.value", "cannot be reached");
}

Test(section_errors, more_refusals_name_their_key)
{
  /* a suspension support at an end, a post with a string, a sag span out of range */
  expect_refused(LINE3(SPANS3, "    { type = \"suspension\"; },\n    { type = \"suspension\"; },\n"
                       "    { type = \"suspension\"; },\n    { type = \"dead-end\"; }\n", ""),
                 11, "line.supports[0].type", "must be a dead-end");
  expect_refused(LINE3(SPANS3, "    { type = \"dead-end\"; },\n    { type = \"post\"; insulator = { length = 1.0; }; },\n"
                       "    { type = \"suspension\"; },\n    { type = \"dead-end\"; }\n", ""),
                 12, "line.supports[1].insulator", "no string");
  expect_refused(LINE3(SPANS3, SUPS4, "  attachments = ( { type = \"mass\"; span = 4; at = 100.0; mass = 5.0; } );\n"),
                 5, "line.attachments[0].span", "spans 1..3");
  /* a span's section overrides only its mass */
  expect_refused(LINE3("    { length = 267.0; },\n    { length = 267.0; section = { EA = 3e7; }; },\n"
                       "    { length = 267.0; }\n", SUPS4, ""), 7, "line.spans[1].section.EA", "only the conductor's mass");
}

Test(section_model, set_reaches_list_elements)
{
  const char *kv[] = { "line.spans[1].elevation", "5.0", "line.supports[2].insulator.mass", "80.0" };
  gallop_model *m = tu_read_variant("models/sections/three_span.cfg", 2, kv);
  cr_expect_float_eq(m->line->span[1].elevation, 5.0, 0);
  cr_expect_float_eq(m->line->ins[1].mass, 80.0, 0);
  cr_expect_float_eq(m->line->ins[0].mass, 60.0, 0);
  model_free(m);
  char err[512];
  const char *bad[] = { "line.spans[3].length", "100.0" };
  cr_expect_null(tu_try_variant("models/sections/three_span.cfg", 1, bad, err, sizeof err));
  cr_expect_not_null(strstr(err, "element 3"), "%s", err);
}

Test(section_model, vtk_draws_the_strings_as_cells)
{
  solved_model sm;
  tu_solve("models/sections/three_span.cfg", 10.0, &sm);
  char dir[] = "/tmp/gallop_test_secvtk_XXXXXX", err[512], path[128];
  cr_assert_not_null(mkdtemp(dir));
  cr_assert_eq(vtk_write_state(dir, "static", sm.s, sm.q, err, sizeof err), 0, "%s", err);
  snprintf(path, sizeof path, "%s/static_000000.vtu", dir);
  FILE *f = fopen(path, "r");
  cr_assert_not_null(f);
  static char text[1 << 20];
  const size_t n = fread(text, 1, sizeof text - 1, f);
  text[n] = '\0';
  fclose(f);
  char want[96];
  snprintf(want, sizeof want, "NumberOfPoints=\"%d\" NumberOfCells=\"%d\"", sm.m->nnodes, sm.m->nelem + 2);
  cr_expect_not_null(strstr(text, want), "lacks %s", want);
  cr_expect_not_null(strstr(text, "Name=\"insulator\""));
  /* the strings' cells join their top and clamp nodes */
  snprintf(want, sizeof want, "%d %d\n", sm.m->line->ins[0].top, sm.m->line->ins[0].bottom);
  cr_expect_not_null(strstr(text, want), "no cell %s", want);
  unlink(path);
  snprintf(path, sizeof path, "%s/static.pvd", dir);
  unlink(path);
  rmdir(dir);
  tu_free(&sm);
}

/* ---- a span's ice as ice (issue 26's keys on one span) --------------------- */

/* Radial ice of t = 10 mm on the middle span of d = 28.1 mm, 1.5 kg/m bare:
 * the closed forms of a uniform layer, independent of model_ice.c: area
 * pi t (d + t), mass 900 kg/m^3 times it, centroid on the axis (e = 0),
 * width d + 2 t; the other spans keep the bare conductor and the model's
 * aerodynamic diameter.  A crescent of the same t moves the weight off the
 * axis, e = m_ice c / (m_bare + m_ice) > 0 (c of ice_geometry), and the
 * span's explicit ice.eccentricity wins over it. */
Test(section_model, a_span_takes_its_ice_as_thickness_and_shape)
{
  const double d = 0.0281, t = 0.01, bare = 1.5;
  const char *kv[] = { "section.mass", "1.5", "section.diameter", "0.0281", "line.spans[1].ice.thickness", "0.01" };
  gallop_model *m = tu_read_variant("models/sections/three_span.cfg", 3, kv);
  const gallop_line *L = m->line;
  const double area = M_PI * t * (d + t);
  cr_expect_float_eq(L->span[1].mass, bare + 900.0 * area, 1e-12, "iced span: %.9g kg/m", L->span[1].mass);
  cr_expect_float_eq(L->span[0].mass, bare, 0);
  cr_expect_float_eq(L->span[2].mass, bare, 0);
  const int set = m->aero_set_of[L->span[1].first_aero];
  cr_assert_geq(set, 0, "the iced span has its own aerodynamic set");
  cr_expect_float_eq(m->aero_sets[set].D, d + 2.0 * t, 1e-15, "iced width %.9g m", m->aero_sets[set].D);
  cr_expect_eq(m->aero_set_of[L->span[0].first_aero], -1);
  cr_expect_eq(m->aero_set_of[L->span[2].first_aero], -1);
  if (m->elem_ecc) cr_expect_float_eq(m->elem_ecc[L->span[1].first_elem], 0.0, 1e-15);
  model_free(m);

  const char *kc[] = { "section.mass", "1.5", "section.diameter", "0.0281", "line.spans[1].ice.thickness", "0.01",
                       "line.spans[1].ice.shape", "\"crescent\"" };
  m = tu_read_variant("models/sections/three_span.cfg", 4, kc);
  ice_geom g;
  char why[128];
  cr_assert_eq(ice_geometry(ICE_SHAPE_CRESCENT, d, t, 0, &g, why, sizeof why), 0, "%s", why);
  const double mi = 900.0 * g.area;
  cr_assert_not_null(m->elem_ecc);
  cr_expect_float_eq(m->elem_ecc[m->line->span[1].first_elem], mi * g.centroid / (bare + mi), 1e-15);
  cr_expect_gt(m->elem_ecc[m->line->span[1].first_elem], 1e-3);
  cr_expect_float_eq(m->elem_ecc[m->line->span[0].first_elem], 0.0, 0);
  model_free(m);

  const char *ke[] = { "section.mass", "1.5", "section.diameter", "0.0281", "line.spans[1].ice.thickness", "0.01",
                       "line.spans[1].ice.shape", "\"crescent\"", "line.spans[1].ice.eccentricity", "0.002" };
  m = tu_read_variant("models/sections/three_span.cfg", 5, ke);
  cr_expect_float_eq(m->elem_ecc[m->line->span[1].first_elem], 0.002, 0);
  model_free(m);
}

Test(section_errors, a_span_ice_as_ice_refusals_name_their_key)
{
  char err[1024];
  const char *nod[] = { "line.spans[1].ice.thickness", "0.01" };
  cr_expect_null(tu_try_variant("models/sections/three_span.cfg", 1, nod, err, sizeof err));
  cr_expect_not_null(strstr(err, "key 'line.spans[1].ice.thickness': needs section.diameter"), "%s", err);
  const char *two[] = { "section.diameter", "0.0281", "line.spans[1].section.mass", "3.0",
                        "line.spans[1].ice.thickness", "0.01" };
  cr_expect_null(tu_try_variant("models/sections/three_span.cfg", 3, two, err, sizeof err));
  cr_expect_not_null(strstr(err, "key 'line.spans[1].ice.thickness'"), "%s", err);
  cr_expect_not_null(strstr(err, "give one"), "%s", err);
  const char *shp[] = { "section.diameter", "0.0281", "line.spans[1].ice.shape", "\"D\"" };
  cr_expect_null(tu_try_variant("models/sections/three_span.cfg", 2, shp, err, sizeof err));
  cr_expect_not_null(strstr(err, "key 'line.spans[1].ice.shape': needs ice.thickness"), "%s", err);
  const char *mm[] = { "section.diameter", "0.0281", "line.spans[1].ice.thickness", "10" };
  cr_expect_null(tu_try_variant("models/sections/three_span.cfg", 2, mm, err, sizeof err));
  cr_expect_not_null(strstr(err, "check units"), "%s", err);
}
