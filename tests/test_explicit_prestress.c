/*
 * test_explicit_prestress.c -- prestressed explicit geometry
 * (stress_free_lengths, element_tensions; docs/model-format.md):
 *   - an explicit copy of the benchmark catenary (nodes on the closed form
 *     z(x), written by this test, 16 elements uniform in x, clamped ends)
 *     whose stress-free lengths are L / (1 + N/EA), N = H L / h the tension
 *     whose horizontal part is H, stays on the catenary under self-weight:
 *     midspan sag within 1 mm of (H/w)(cosh(w l / 2H) - 1), given either as
 *     lengths or as tensions; with L0 = chord (no prestress) it is not;
 *   - bad values are refused with file, line and key.
 */
#include <criterion/criterion.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "test_util.h"

#define SPAN 267.0
#define HT 25536.0
#define MASS 1.80
#define G 9.81
#define EA 29.7e6
#define NEL 16

typedef enum { PRE_NONE, PRE_LENGTHS, PRE_TENSIONS } prestress_form;

/* The explicit model text: the catenary's nodes, and the prestress in
 * `form`; entry `bad` (>= 0) of the list replaced by `badval`, on a line of
 * its own (the line number is returned in *badline). */
static char *catenary_text(prestress_form form, int bad, const char *badval, int *badline)
{
  const double w = MASS * G, a = HT / w;
  double X[NEL + 1], Z[NEL + 1];
  for (int i = 0; i <= NEL; i++) {
    X[i] = SPAN * i / NEL;
    Z[i] = (i == 0 || i == NEL) ? 0.0 : a * (cosh((X[i] - 0.5 * SPAN) / a) - cosh(0.5 * SPAN / a));
  }
  size_t cap = 16384, n = 0;
  char *t = malloc(cap);
  cr_assert_not_null(t);
  int line = 1;
#define PUT(...) do { n += (size_t)snprintf(t + n, cap - n, __VA_ARGS__); cr_assert_lt(n, cap); } while (0)
  PUT("gravity = [0.0, 0.0, -%.17e];\n", G); line++;
  PUT("section = { EA = %.17e; EI = 740.0; GJ = 180.0; mass = %.17e; };\n", EA, MASS); line++;
  PUT("section_axis = [0.0, 1.0, 0.0];\n"); line++;
  PUT("supports = ( { node = 0; fix = \"all\"; }, { node = %d; fix = \"all\"; } );\n", NEL); line++;
  PUT("nodes = (\n"); line++;
  for (int i = 0; i <= NEL; i++) { PUT("  [%.17e, 0.0, %.17e]%s\n", X[i], Z[i], i < NEL ? "," : ""); line++; }
  PUT(");\nelements = (\n"); line += 2;
  for (int e = 0; e < NEL; e++) { PUT("  [%d, %d]%s\n", e, e + 1, e < NEL - 1 ? "," : ""); line++; }
  PUT(");\n"); line++;
  if (form != PRE_NONE) {
    PUT("%s = (\n", form == PRE_LENGTHS ? "stress_free_lengths" : "element_tensions"); line++;
    for (int e = 0; e < NEL; e++) {
      const double dx = X[e + 1] - X[e], dz = Z[e + 1] - Z[e], L = sqrt(dx * dx + dz * dz);
      const double N = HT * L / dx;
      const char *sep = e < NEL - 1 ? "," : "";
      if (e == bad) { PUT("  %s%s\n", badval, sep); *badline = line; }
      else if (form == PRE_LENGTHS) PUT("  %.17e%s\n", L / (1.0 + N / EA), sep);
      else PUT("  %.17e%s\n", N, sep);
      line++;
    }
    PUT(");\n");
  }
#undef PUT
  return t;
}

static char dir[64];

static const char *write_model(const char *text)
{
  static char path[128];
  if (!dir[0]) {
    strcpy(dir, "/tmp/gallop_test_prestress_XXXXXX");
    cr_assert_not_null(mkdtemp(dir));
  }
  snprintf(path, sizeof path, "%s/catenary.cfg", dir);
  FILE *f = fopen(path, "w");
  cr_assert_not_null(f);
  fputs(text, f);
  fclose(f);
  return path;
}

static void remove_model(void)
{
  char path[128];
  snprintf(path, sizeof path, "%s/catenary.cfg", dir);
  unlink(path);
  rmdir(dir);
  dir[0] = 0;
}

/* Midspan sag under self-weight of the explicit catenary with `form`. */
static double solved_sag(prestress_form form)
{
  char *text = catenary_text(form, -1, NULL, NULL);
  char err[1024];
  gallop_model *m = model_read(write_model(text), err, sizeof err);
  free(text);
  remove_model();
  cr_assert_not_null(m, "%s", err);
  solved_model sm;
  tu_solve_model(m, 0.0, &sm);
  const int mid = NEL / 2, d = sm.s->eq[6 * mid + 2];
  cr_assert_geq(d, 0);
  const double sag = -(m->X[3 * mid + 2] + sm.q[d]);
  tu_free(&sm);
  return sag;
}

Test(explicit_prestress, catenary_copy_is_in_equilibrium_under_self_weight)
{
  const double w = MASS * G, cat = HT / w * (cosh(0.5 * SPAN * w / HT) - 1.0);
  const double sl = solved_sag(PRE_LENGTHS), st = solved_sag(PRE_TENSIONS), s0 = solved_sag(PRE_NONE);
  printf("explicit catenary, %d elements: sag %.6f m (stress_free_lengths), %.6f m "
         "(element_tensions), %.6f m (L0 = chord); catenary %.6f m\n", NEL, sl, st, s0, cat);
  cr_expect_lt(fabs(sl - cat), 1e-3, "stress_free_lengths: sag %.6f m, catenary %.6f m", sl, cat);
  cr_expect_lt(fabs(st - cat), 1e-3, "element_tensions: sag %.6f m, catenary %.6f m", st, cat);
  cr_expect_gt(fabs(s0 - cat), 1e-2, "without prestress the sag %.6f m should differ from %.6f m", s0, cat);
}

/* The text with entry `bad` of `form` set to badval must be refused at its
 * line with key NAME[bad] and `what`. */
static void expect_refused(prestress_form form, int bad, const char *badval, const char *what)
{
  int line = 0;
  char *text = catenary_text(form, bad, badval, &line);
  char err[1024] = "", want[256];
  const char *path = write_model(text);
  gallop_model *m = model_read(path, err, sizeof err);
  free(text);
  cr_expect_null(m, "accepted %s", badval);
  model_free(m);
  snprintf(want, sizeof want, "%s:%d: key '%s[%d]'", path, line,
           form == PRE_LENGTHS ? "stress_free_lengths" : "element_tensions", bad);
  remove_model();
  cr_expect_not_null(strstr(err, want), "message '%s' lacks '%s'", err, want);
  cr_expect_not_null(strstr(err, what), "message '%s' lacks '%s'", err, what);
  printf("%s: %s\n", badval, err);
}

Test(explicit_prestress, bad_values_are_refused_with_file_line_and_key)
{
  expect_refused(PRE_LENGTHS, 3, "-16.7", "must be positive");
  expect_refused(PRE_LENGTHS, 5, "16700.0", "check units (m)");   /* mm for m */
  expect_refused(PRE_LENGTHS, 7, "\"16.7\"", "must be a number");
  expect_refused(PRE_TENSIONS, 2, "25536000.0", "check units (N");  /* N/EA = 0.86 */
}

Test(explicit_prestress, wrong_count_and_both_forms_are_refused)
{
  static const char *const cases[][2] = {
    { "stress_free_lengths = ( 16.7, 16.7 );\n", "one number per element: 16 (got 2)" },
    { "stress_free_lengths = ( 16.7 );\nelement_tensions = ( 25536.0 );\n", "not both" },
  };
  for (int k = 0; k < 2; k++) {
    char *base = catenary_text(PRE_NONE, -1, NULL, NULL);
    size_t len = strlen(base) + strlen(cases[k][0]) + 1;
    char *text = malloc(len);
    cr_assert_not_null(text);
    snprintf(text, len, "%s%s", base, cases[k][0]);
    free(base);
    char err[1024] = "";
    gallop_model *m = model_read(write_model(text), err, sizeof err);
    free(text);
    remove_model();
    cr_expect_null(m, "accepted %s", cases[k][0]);
    model_free(m);
    cr_expect_not_null(strstr(err, cases[k][1]), "message '%s' lacks '%s'", err, cases[k][1]);
    printf("%s", err);
    printf("\n");
  }
}

Test(explicit_prestress, cable_generator_refuses_the_keys)
{
  const char *text = "section = { EA = 29.7e6; EI = 740.0; GJ = 180.0; mass = 1.8; };\n"
                     "cable = { span = 267.0; horizontal_tension = 25536.0; elements = 2; };\n"
                     "element_tensions = ( 25536.0, 25536.0 );\n";
  char err[1024] = "", want[160];
  const char *path = write_model(text);
  gallop_model *m = model_read(path, err, sizeof err);
  snprintf(want, sizeof want, "%s:3: key 'element_tensions'", path);
  remove_model();
  cr_expect_null(m, "the cable generator accepted element_tensions");
  model_free(m);
  cr_expect_not_null(strstr(err, want), "message '%s' lacks '%s'", err, want);
  cr_expect_not_null(strstr(err, "explicit geometry"), "message '%s'", err);
}
