/*
 * test_aero.c -- coefficient tables, the three-node aerodynamic element and
 * the eccentricity torque.
 *
 * Tangents are checked against central differences: positions and
 * velocities perturbed additively, rotations by R_i <- exp(h e_k) R_i (spin
 * form), W additively.  The errors are measured block by block (force rows
 * and moment rows separately, one block per nodal DOF group), relative to the
 * largest entry of the block, so that a wrong small block cannot hide behind
 * a large one.  Run with --verbose to see the measured errors.
 *
 * The tests run from the repository root (tables under models/aero/).
 */
#include <criterion/criterion.h>
#include <criterion/logging.h>

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "core/so3.h"
#include "elements/aero_element.h"
#include "elements/aero_table.h"
#include "elements/eccentricity.h"

#define REP_TABLE "models/aero/u_ice_representative.csv"
#define CD_TABLE "models/aero/constant_cd.csv"
#define DH_TABLE "models/aero/den_hartog.csv"
#define DHS_TABLE "models/aero/den_hartog_stable.csv"

static const double RHO = 1.225, DIAM = 0.0281;

/* ------------------------------------------------------------------ helpers */

static uint64_t rng_state = 0x9E3779B97F4A7C15ULL;
static double urand(void) /* uniform in [0, 1) (splitmix64) */
{
  uint64_t z = (rng_state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return (double)(z >> 11) * 0x1.0p-53;
}
static double srand_(double a, double b) { return a + (b - a) * urand(); }

static aero_table *load(const char *path)
{
  char err[512] = "";
  aero_table *t = aero_table_read(path, err, sizeof err);
  cr_assert_not_null(t, "cannot load %s: %s", path, err);
  return t;
}

typedef struct {
  double X0[9], A0[9], x[9], v[9], R[27], W, e[3];
} elem_state;

static void normalize(double a[3])
{
  const double n = vec3_norm(a);
  for (int k = 0; k < 3; k++) a[k] /= n;
}

/* Reference tangent of the quadratic element at s. */
static void tangent_at(const double X[9], double s, double t[3])
{
  const double dN[3] = { s - 0.5, -2.0 * s, s + 0.5 };
  for (int k = 0; k < 3; k++) t[k] = dN[0] * X[k] + dN[1] * X[3 + k] + dN[2] * X[6 + k];
  normalize(t);
}

/* Is the interpolated ice axis well away from the tangent everywhere? */
static int axis_ok(const elem_state *S)
{
  double b[9];
  for (int i = 0; i < 3; i++) mat3_vec(S->R + 9 * i, S->A0 + 3 * i, b + 3 * i);
  for (int g = 0; g <= 20; g++) {
    const double s = -1.0 + 0.1 * g;
    const double N[3] = { 0.5 * s * (s - 1), 1 - s * s, 0.5 * s * (s + 1) };
    double t[3], a[3] = { 0 };
    tangent_at(S->x, s, t);
    for (int i = 0; i < 3; i++)
      for (int k = 0; k < 3; k++) a[k] += N[i] * b[3 * i + k];
    const double an = vec3_norm(a), at = vec3_dot(a, t);
    if (an < 0.3 || sqrt(fmax(an * an - at * at, 0.0)) < 0.3 * an) return 0;
  }
  return 1;
}

/* A random state: curved (sagging, slightly out-of-plane) reference, large
 * displacements and nodal rotations, nonzero velocities, W in [2, 25]. */
static void random_state(elem_state *S)
{
  do {
    const double L = srand_(5.0, 35.0);
    const double sag = L * srand_(0.02, 0.12);
    const double P0[9] = { 0, 0, 0,
                           L / 2 + srand_(-0.05, 0.05) * L, srand_(-0.05, 0.05) * L, -sag,
                           L, srand_(-0.05, 0.05) * L, srand_(-0.1, 0.1) * L };
    memcpy(S->X0, P0, sizeof P0);
    for (int i = 0; i < 3; i++) {
      double t0[3], a[3];
      tangent_at(S->X0, (double)(i - 1), t0);
      const double beta = srand_(-0.4, 0.4);
      const double c[3] = { 0, cos(beta), sin(beta) };
      const double ct = vec3_dot(c, t0);
      for (int k = 0; k < 3; k++) a[k] = c[k] - ct * t0[k];
      normalize(a);
      memcpy(S->A0 + 3 * i, a, sizeof a);
    }
    const int twist_mode = urand() < 0.5;
    const double psi = srand_(-2.5, 2.5);
    for (int i = 0; i < 3; i++) {
      for (int k = 0; k < 3; k++) {
        S->x[3 * i + k] = S->X0[3 * i + k] + srand_(-0.1, 0.1) * L;
        S->v[3 * i + k] = srand_(-3.0, 3.0);
      }
      double th[3];
      if (twist_mode) { /* large twist about the tangent plus moderate bending */
        double t0[3];
        tangent_at(S->X0, (double)(i - 1), t0);
        const double pi_ = psi + srand_(-0.5, 0.5);
        for (int k = 0; k < 3; k++) th[k] = pi_ * t0[k] + srand_(-0.5, 0.5);
      } else { /* a fully random large rotation */
        const double ang = srand_(0.5, 2.8);
        double ax[3] = { srand_(-1, 1), srand_(-1, 1), srand_(-1, 1) };
        normalize(ax);
        for (int k = 0; k < 3; k++) th[k] = ang * ax[k];
      }
      so3_exp(th, S->R + 9 * i);
    }
    S->W = srand_(2.0, 25.0);
    const double phi = srand_(-1.0, 1.0); /* wind in the horizontal plane */
    S->e[0] = sin(phi);
    S->e[1] = cos(phi);
    S->e[2] = 0.0;
  } while (!axis_ok(S));
}

static int eval(const aero_params *p, const elem_state *S, double f[18], double *Kq,
                double *Kv, double *fW)
{
  return aero_element_eval(p, S->X0, S->A0, S->x, S->v, S->R, S->W, S->e, f, Kq, Kv, fW);
}

/* Block-wise relative error of an analytic matrix A (rows x cols) against the
 * FD matrix B: blocks of 3 rows by 3 columns. */
static double block_err(const double *A, const double *B, int rows, int cols)
{
  double gmax = 0.0;
  for (int i = 0; i < rows * cols; i++) gmax = fmax(gmax, fabs(B[i]));
  double worst = 0.0;
  for (int bi = 0; bi < rows; bi += 3)
    for (int bj = 0; bj < cols; bj += 3) {
      double bm = 0.0, dm = 0.0;
      for (int i = bi; i < bi + 3; i++)
        for (int j = bj; j < bj + 3 && j < cols; j++) {
          bm = fmax(bm, fabs(B[cols * i + j]));
          dm = fmax(dm, fabs(A[cols * i + j] - B[cols * i + j]));
        }
      const double den = fmax(bm, 1e-12 * gmax);
      if (den > 0.0) worst = fmax(worst, dm / den);
      else if (dm > 0.0) worst = INFINITY;
    }
  return worst;
}

/* Central-difference tangents of the element. */
static void fd_tangents(const aero_params *p, const elem_state *S0, double *Kq, double *Kv,
                        double *fW)
{
  double L = 0.0;
  for (int k = 0; k < 3; k++) L += pow(S0->X0[6 + k] - S0->X0[k], 2);
  L = sqrt(L);
  const double hx = 1e-5 * L, hw = 1e-5, hv = 1e-5 * S0->W, hW = 1e-5 * S0->W;
  double fp[18], fm[18];
  for (int j = 0; j < 3; j++)
    for (int k = 0; k < 3; k++) {
      elem_state Sp = *S0, Sm = *S0;
      Sp.x[3 * j + k] += hx;
      Sm.x[3 * j + k] -= hx;
      eval(p, &Sp, fp, NULL, NULL, NULL);
      eval(p, &Sm, fm, NULL, NULL, NULL);
      for (int r = 0; r < 18; r++) Kq[18 * r + 6 * j + k] = (fp[r] - fm[r]) / (2 * hx);

      Sp = *S0;
      Sm = *S0;
      double th[3] = { 0, 0, 0 }, E[9];
      th[k] = hw;
      so3_exp(th, E);
      mat3_mul(E, S0->R + 9 * j, Sp.R + 9 * j);
      th[k] = -hw;
      so3_exp(th, E);
      mat3_mul(E, S0->R + 9 * j, Sm.R + 9 * j);
      eval(p, &Sp, fp, NULL, NULL, NULL);
      eval(p, &Sm, fm, NULL, NULL, NULL);
      for (int r = 0; r < 18; r++) Kq[18 * r + 6 * j + 3 + k] = (fp[r] - fm[r]) / (2 * hw);

      Sp = *S0;
      Sm = *S0;
      Sp.v[3 * j + k] += hv;
      Sm.v[3 * j + k] -= hv;
      eval(p, &Sp, fp, NULL, NULL, NULL);
      eval(p, &Sm, fm, NULL, NULL, NULL);
      for (int r = 0; r < 18; r++) Kv[9 * r + 3 * j + k] = (fp[r] - fm[r]) / (2 * hv);
    }
  elem_state Sp = *S0, Sm = *S0;
  Sp.W += hW;
  Sm.W -= hW;
  eval(p, &Sp, fp, NULL, NULL, NULL);
  eval(p, &Sm, fm, NULL, NULL, NULL);
  for (int r = 0; r < 18; r++) fW[r] = (fp[r] - fm[r]) / (2 * hW);
}

static double max_abs(const double *a, int n)
{
  double m = 0.0;
  for (int i = 0; i < n; i++) m = fmax(m, fabs(a[i]));
  return m;
}

static double max_diff(const double *a, const double *b, int n)
{
  double m = 0.0;
  for (int i = 0; i < n; i++) m = fmax(m, fabs(a[i] - b[i]));
  return m;
}

/* Block-diagonal rotation of 18-vectors: [Q F, Q M] per node. */
static void rot18(const double Q[9], const double f[18], double g[18])
{
  for (int i = 0; i < 6; i++) mat3_vec(Q, f + 3 * i, g + 3 * i);
}

/* The representative coefficients (models/aero/README.md) at alpha in degrees. */
static void rep_coeffs(double deg, double *cd, double *cl, double *cm)
{
  const double a = deg * M_PI / 180.0, u = deg / 20.0;
  *cd = 1.0 + 0.3 * sin(a) * sin(a);
  *cl = -0.34 * u * exp((1.0 - u * u) / 2.0);
  *cm = 0.05 * sin(2.0 * a);
}

/* The representative table as arrays starting at alpha0 (degrees, a
 * multiple of 1), values periodic in alpha (the -180 row repeated at 180). */
static aero_table *rep_from_arrays(int alpha0)
{
  double al[361], cd[361], cl[361], cm[361];
  for (int i = 0; i <= 360; i++) {
    int deg = alpha0 + i;
    int w = ((deg + 180) % 360 + 360) % 360 - 180; /* wrap into [-180, 180) */
    al[i] = deg;
    rep_coeffs(w, &cd[i], &cl[i], &cm[i]);
  }
  char err[256] = "";
  aero_table *t = aero_table_from_arrays(361, al, cd, cl, cm, err, sizeof err);
  cr_assert_not_null(t, "from_arrays failed: %s", err);
  return t;
}

/* ------------------------------------------------------------------ tables */

Test(aero_table, file_matches_formula_and_is_periodic)
{
  aero_table *t = load(REP_TABLE);
  double worst = 0.0;
  for (int deg = -180; deg < 180; deg++) {
    double c[3], cd, cl, cm;
    aero_table_eval(t, deg * M_PI / 180.0, c, NULL);
    rep_coeffs(deg, &cd, &cl, &cm);
    worst = fmax(worst, fmax(fabs(c[0] - cd), fmax(fabs(c[1] - cl), fabs(c[2] - cm))));
  }
  cr_log_info("table vs formula at the knots: max |diff| = %.3g", worst);
  cr_assert_lt(worst, 1e-9, "knot values differ from the formula by %g", worst);

  /* periodic: any multiple of 2 pi gives the same values and slopes */
  for (int i = 0; i < 50; i++) {
    const double a = srand_(-M_PI, M_PI);
    double c0[3], d0[3];
    aero_table_eval(t, a, c0, d0);
    for (int k = -3; k <= 3; k++) {
      double c[3], d[3];
      aero_table_eval(t, a + 2.0 * M_PI * k, c, d);
      for (int m = 0; m < 3; m++) {
        cr_assert_lt(fabs(c[m] - c0[m]), 1e-12);
        cr_assert_lt(fabs(d[m] - d0[m]), 1e-9);
      }
    }
  }
  /* continuous across the seam at +-180 degrees */
  double cl_[3], cr_[3], dl[3], dr[3];
  aero_table_eval(t, M_PI - 1e-9, cl_, dl);
  aero_table_eval(t, -M_PI + 1e-9, cr_, dr);
  for (int m = 0; m < 3; m++) {
    cr_assert_lt(fabs(cl_[m] - cr_[m]), 1e-8);
    cr_assert_lt(fabs(dl[m] - dr[m]), 1e-6);
  }
  aero_table_free(t);
}

Test(aero_table, spline_slope_at_zero)
{
  aero_table *t = load(REP_TABLE);
  double c[3], dc[3];
  aero_table_eval(t, 0.0, c, dc);
  const double exact = -0.34 * exp(0.5) / (20.0 * M_PI / 180.0);
  const double rel = fabs(dc[1] - exact) / fabs(exact);
  cr_log_info("dC_L/dalpha(0): spline %.8f, analytic %.8f, rel err %.2e; "
              "Den Hartog C_D + C_L' = %.6f", dc[1], exact, rel, c[0] + dc[1]);
  cr_assert_lt(rel, 0.01, "spline slope %g vs analytic %g", dc[1], exact);
  cr_assert_lt(fabs(c[0] + dc[1] - (-0.6059)), 0.01);
  cr_assert_lt(c[0] + dc[1], 0.0, "the representative table must gallop at alpha = 0");
  /* C_M slope: 0.1 per radian */
  cr_assert_lt(fabs(dc[2] - 0.1) / 0.1, 0.01);
  aero_table_free(t);
}

Test(aero_table, shifted_tables_give_the_same_forces)
{
  aero_table *base = rep_from_arrays(-180);
  aero_table *shift = rep_from_arrays(180);  /* 180 .. 540 */
  aero_table *cyc = rep_from_arrays(0);      /* 0 .. 360, the same knots re-indexed */
  aero_table *file = load(REP_TABLE);
  aero_params p = { RHO, DIAM, 1, base };
  double worst = 0.0, worst_file = 0.0;
  for (int it = 0; it < 20; it++) {
    elem_state S;
    random_state(&S);
    double f0[18], K0[324], f1[18], K1[324];
    p.table = base;
    eval(&p, &S, f0, K0, NULL, NULL);
    const double sf = max_abs(f0, 18), sK = max_abs(K0, 324);
    aero_table *others[2] = { shift, cyc };
    for (int o = 0; o < 2; o++) {
      p.table = others[o];
      eval(&p, &S, f1, K1, NULL, NULL);
      worst = fmax(worst, max_diff(f0, f1, 18) / sf);
      worst = fmax(worst, max_diff(K0, K1, 324) / sK);
    }
    p.table = file;
    eval(&p, &S, f1, NULL, NULL, NULL);
    worst_file = fmax(worst_file, max_diff(f0, f1, 18) / sf);
  }
  cr_log_info("shifted/cyclic tables: max rel diff %.2e; file vs arrays %.2e", worst,
              worst_file);
  cr_assert_lt(worst, 1e-10);
  cr_assert_lt(worst_file, 1e-8);
  /* raw evaluation: the same function */
  for (int i = 0; i < 100; i++) {
    const double a = srand_(-10.0, 10.0);
    double c0[3], c1[3], d0[3], d1[3];
    aero_table_eval(base, a, c0, d0);
    aero_table_eval(shift, a, c1, d1);
    for (int m = 0; m < 3; m++) {
      cr_assert_lt(fabs(c0[m] - c1[m]), 1e-12);
      cr_assert_lt(fabs(d0[m] - d1[m]), 1e-10);
    }
  }
  aero_table_free(base);
  aero_table_free(shift);
  aero_table_free(cyc);
  aero_table_free(file);
}

/* Write text to a fresh temporary file; returns its path (static buffer). */
static const char *write_tmp(const char *text, char *path, size_t len)
{
  snprintf(path, len, "/tmp/test_aero_XXXXXX");
  const int fd = mkstemp(path);
  cr_assert_geq(fd, 0);
  FILE *fp = fdopen(fd, "w");
  fputs(text, fp);
  fclose(fp);
  return path;
}

/* A valid table body: 1 + rows lines, 10 degree steps from -180 to 180. */
static void good_rows(char *buf, size_t len, int skip_last)
{
  size_t k = 0;
  for (int deg = -180; deg <= 180 - (skip_last ? 10 : 0); deg += 10) {
    const int w = deg == 180 ? -180 : deg;
    k += snprintf(buf + k, len - k, "%d,%.10g,%.10g,0\n", deg,
                  1.0 + 0.3 * pow(sin(w * M_PI / 180), 2), -0.5 * sin(w * M_PI / 180));
  }
}

/* Expect aero_table_read(text) to fail with "PATH:LINE:" and a hint. */
static void expect_bad(const char *text, int line, const char *hint)
{
  char path[64], err[512] = "", prefix[128];
  write_tmp(text, path, sizeof path);
  aero_table *t = aero_table_read(path, err, sizeof err);
  unlink(path);
  cr_assert_null(t, "a bad table was accepted (expected line %d, %s)", line, hint);
  snprintf(prefix, sizeof prefix, "%s:%d:", path, line);
  cr_log_info("rejected as expected: %s", err);
  cr_assert(strncmp(err, prefix, strlen(prefix)) == 0, "error \"%s\" should start with \"%s\"",
            err, prefix);
  cr_assert(strstr(err, hint) != NULL, "error \"%s\" should mention \"%s\"", err, hint);
}

Test(aero_table, accepts_comments_blank_lines_and_crlf)
{
  char body[8192], text[9000], path[64], err[256] = "";
  good_rows(body, sizeof body, 0);
  snprintf(text, sizeof text, "# a comment\n\n  # indented comment\nalpha_deg,cd,cl,cm\r\n\n%s\n", body);
  write_tmp(text, path, sizeof path);
  aero_table *t = aero_table_read(path, err, sizeof err);
  unlink(path);
  cr_assert_not_null(t, "valid table rejected: %s", err);
  double c[3];
  aero_table_eval(t, 0.0, c, NULL);
  cr_assert_float_eq(c[0], 1.0, 1e-12);
  aero_table_free(t);
}

Test(aero_table, rejects_bad_tables_with_the_right_line)
{
  char body[8192], text[9000];
  good_rows(body, sizeof body, 0);

  /* wrong header (after two comment lines: line 3) */
  snprintf(text, sizeof text, "# c\n# c\nalpha,cd,cl,cm\n%s", body);
  expect_bad(text, 3, "header");
  snprintf(text, sizeof text, "alpha_deg,cd,cl\n%s", body);
  expect_bad(text, 1, "header");

  /* non-increasing alpha: line 6 (header on 1, rows from 2) repeats line 5 */
  snprintf(text, sizeof text, "alpha_deg,cd,cl,cm\n-180,1,0,0\n-170,1,0,0\n-160,1,0,0\n"
                              "-150,1,0,0\n-150,1,0,0\n180,1,0,0\n");
  expect_bad(text, 6, "increasing");
  snprintf(text, sizeof text, "alpha_deg,cd,cl,cm\n-180,1,0,0\n-170,1,0,0\n-175,1,0,0\n"
                              "-150,1,0,0\n180,1,0,0\n");
  expect_bad(text, 4, "increasing");

  /* not spanning 360 degrees: the last row (line 37) is at 170 */
  good_rows(body, sizeof body, 1);
  snprintf(text, sizeof text, "alpha_deg,cd,cl,cm\n%s", body);
  expect_bad(text, 37, "360");
  good_rows(body, sizeof body, 0);

  /* a non-number in cl on line 4; a NaN on line 5; an empty field on line 3 */
  snprintf(text, sizeof text, "alpha_deg,cd,cl,cm\n-180,1,0,0\n-90,1,0,0\n0,1,abc,0\n"
                              "90,1,0,0\n180,1,0,0\n");
  expect_bad(text, 4, "cl");
  snprintf(text, sizeof text, "alpha_deg,cd,cl,cm\n-180,1,0,0\n-90,1,0,0\n0,1,0,0\n"
                              "90,nan,0,0\n180,1,0,0\n");
  expect_bad(text, 5, "finite");
  snprintf(text, sizeof text, "alpha_deg,cd,cl,cm\n-180,1,0,0\n-90,1,,0\n0,1,0,0\n"
                              "90,1,0,0\n180,1,0,0\n");
  expect_bad(text, 3, "number");
  snprintf(text, sizeof text, "alpha_deg,cd,cl,cm\n-180,1,0,0\n-90,1,0\n0,1,0,0\n"
                              "90,1,0,0\n180,1,0,0\n");
  expect_bad(text, 3, "4 comma-separated");
  snprintf(text, sizeof text, "alpha_deg,cd,cl,cm\n-180,1,0,0\n-90,1,0,0,7\n0,1,0,0\n"
                              "90,1,0,0\n180,1,0,0\n");
  expect_bad(text, 3, "4 comma-separated");

  /* last row does not repeat the first one (line 6) */
  snprintf(text, sizeof text, "alpha_deg,cd,cl,cm\n-180,1,0.1,0\n-90,1,0,0\n0,1,0,0\n"
                              "90,1,0,0\n180,1,0.2,0\n");
  expect_bad(text, 6, "periodic");

  /* too few rows (4 rows, the last on line 5) */
  snprintf(text, sizeof text, "alpha_deg,cd,cl,cm\n-180,1,0,0\n0,1,0,0\n90,1,0,0\n180,1,0,0\n");
  expect_bad(text, 5, "at least 5");

  /* missing file */
  char err[256] = "";
  cr_assert_null(aero_table_read("/nonexistent/table.csv", err, sizeof err));
  cr_assert(strstr(err, "/nonexistent/table.csv") != NULL);

  /* from_arrays validates too */
  const double al[5] = { 0, 90, 90, 270, 360 }, one[5] = { 1, 1, 1, 1, 1 }, z[5] = { 0 };
  cr_assert_null(aero_table_from_arrays(5, al, one, z, z, err, sizeof err));
  cr_assert(strstr(err, "<arrays>:3:") != NULL, "%s", err);
}

/* ------------------------------------------------------------------ element */

static void run_fd(int with_moment)
{
  aero_table *t = load(REP_TABLE);
  aero_params p = { RHO, DIAM, with_moment, t };
  double worst_q = 0.0, worst_v = 0.0, worst_W = 0.0;
  for (int it = 0; it < 25; it++) {
    elem_state S;
    random_state(&S);
    double f[18], Kq[324], Kv[162], fW[18], Fq[324], Fv[162], FW[18];
    cr_assert_eq(eval(&p, &S, f, Kq, Kv, fW), 0);
    fd_tangents(&p, &S, Fq, Fv, FW);
    const double eq = block_err(Kq, Fq, 18, 18);
    const double ev = block_err(Kv, Fv, 18, 9);
    double fe = 0.0, fm = 0.0;
    for (int r = 0; r < 18; r++) {
      fe = fmax(fe, fabs(fW[r] - FW[r]));
      fm = fmax(fm, fabs(FW[r]));
    }
    const double eW = fe / fm;
    worst_q = fmax(worst_q, eq);
    worst_v = fmax(worst_v, ev);
    worst_W = fmax(worst_W, eW);
    cr_assert_lt(eq, 1e-6, "state %d: Kq rel err %g", it, eq);
    cr_assert_lt(ev, 1e-6, "state %d: Kv rel err %g", it, ev);
    cr_assert_lt(eW, 1e-6, "state %d: fW rel err %g", it, eW);
    if (!with_moment)
      for (int i = 0; i < 3; i++)
        for (int k = 0; k < 3; k++) cr_assert_eq(f[6 * i + 3 + k], 0.0);
    else
      cr_assert_gt(fabs(f[3]) + fabs(f[9]) + fabs(f[15]), 0.0);

    /* NULL outputs skip work but do not change the others */
    double g[18], Kq2[324], Kv2[162], fW2[18];
    eval(&p, &S, g, NULL, NULL, NULL);
    cr_assert_eq(memcmp(f, g, sizeof g), 0);
    eval(&p, &S, g, NULL, Kv2, NULL);
    cr_assert_eq(memcmp(Kv, Kv2, sizeof Kv2), 0);
    eval(&p, &S, g, Kq2, NULL, fW2);
    cr_assert_eq(memcmp(Kq, Kq2, sizeof Kq2), 0);
    cr_assert_eq(memcmp(fW, fW2, sizeof fW2), 0);
  }
  cr_log_info("with_moment=%d, 25 random states: max block rel err Kq %.2e, Kv %.2e, fW %.2e",
              with_moment, worst_q, worst_v, worst_W);
  aero_table_free(t);
}

Test(aero_element, tangents_vs_fd_with_moment) { run_fd(1); }
Test(aero_element, tangents_vs_fd_without_moment) { run_fd(0); }

Test(aero_element, still_air_at_rest_gives_exactly_zero)
{
  aero_table *t = load(REP_TABLE);
  aero_params p = { RHO, DIAM, 1, t };
  for (int it = 0; it < 10; it++) {
    elem_state S;
    random_state(&S);
    S.W = 0.0;
    memset(S.v, 0, sizeof S.v);
    double f[18], Kq[324], Kv[162], fW[18];
    cr_assert_eq(eval(&p, &S, f, Kq, Kv, fW), 0);
    for (int r = 0; r < 18; r++) cr_assert_eq(f[r], 0.0);
    for (int r = 0; r < 324; r++) cr_assert_eq(Kq[r], 0.0);
    for (int r = 0; r < 162; r++) cr_assert_eq(Kv[r], 0.0);
    for (int r = 0; r < 18; r++) cr_assert_eq(fW[r], 0.0);
  }
  aero_table_free(t);
}

/* Q = rotation by phi about the unit axis n */
static void rot_about(const double n[3], double phi, double Q[9])
{
  const double th[3] = { phi * n[0], phi * n[1], phi * n[2] };
  so3_exp(th, Q);
}

Test(aero_element, rigid_rotation_about_the_wind_rotates_the_loads)
{
  aero_table *t = load(REP_TABLE);
  aero_params p = { RHO, DIAM, 1, t };
  double worst_a = 0.0, worst_b = 0.0, min_naive = INFINITY;
  for (int it = 0; it < 20; it++) {
    elem_state S;
    random_state(&S);
    double Q[9];
    rot_about(S.e, srand_(-2.0, 2.0), Q);
    double f[18], Kq[324], Kv[162], fW[18];
    eval(&p, &S, f, Kq, Kv, fW);

    /* expected: f -> Qb f, Kq -> Qb Kq Qb^T, Kv -> Qb Kv Qv^T, fW -> Qb fW */
    double fe[18], fWe[18], Kqe[324], Kve[162];
    rot18(Q, f, fe);
    rot18(Q, fW, fWe);
    for (int bi = 0; bi < 6; bi++)
      for (int bj = 0; bj < 6; bj++) {
        double B[9], QB[9], QBQ[9];
        for (int r = 0; r < 3; r++)
          for (int c = 0; c < 3; c++) B[3 * r + c] = Kq[18 * (3 * bi + r) + 3 * bj + c];
        mat3_mul(Q, B, QB);
        mat3_mult(QB, Q, QBQ);
        for (int r = 0; r < 3; r++)
          for (int c = 0; c < 3; c++) Kqe[18 * (3 * bi + r) + 3 * bj + c] = QBQ[3 * r + c];
      }
    for (int bi = 0; bi < 6; bi++)
      for (int bj = 0; bj < 3; bj++) {
        double B[9], QB[9], QBQ[9];
        for (int r = 0; r < 3; r++)
          for (int c = 0; c < 3; c++) B[3 * r + c] = Kv[9 * (3 * bi + r) + 3 * bj + c];
        mat3_mul(Q, B, QB);
        mat3_mult(QB, Q, QBQ);
        for (int r = 0; r < 3; r++)
          for (int c = 0; c < 3; c++) Kve[9 * (3 * bi + r) + 3 * bj + c] = QBQ[3 * r + c];
      }
    const double sf = max_abs(f, 18), sq = max_abs(Kq, 324), sv = max_abs(Kv, 162),
                 sw = max_abs(fW, 18);

    /* (a) the current state rotated, the reference kept:
     *     x -> Q x (about an arbitrary point), v -> Q v, R_i -> Q R_i */
    elem_state A = S;
    const double c0[3] = { 3.0, -2.0, 1.0 };
    for (int i = 0; i < 3; i++) {
      double d[3], Qd[3];
      for (int k = 0; k < 3; k++) d[k] = S.x[3 * i + k] - c0[k];
      mat3_vec(Q, d, Qd);
      for (int k = 0; k < 3; k++) A.x[3 * i + k] = c0[k] + Qd[k];
      mat3_vec(Q, S.v + 3 * i, A.v + 3 * i);
      mat3_mul(Q, S.R + 9 * i, A.R + 9 * i);
    }
    double g[18], Gq[324], Gv[162], gW[18];
    eval(&p, &A, g, Gq, Gv, gW);
    double ea = max_diff(g, fe, 18) / sf;
    ea = fmax(ea, max_diff(Gq, Kqe, 324) / sq);
    ea = fmax(ea, max_diff(Gv, Kve, 162) / sv);
    ea = fmax(ea, max_diff(gW, fWe, 18) / sw);
    worst_a = fmax(worst_a, ea);

    /* (b) everything rotated, reference included: X0 -> Q X0, A0 -> Q A0,
     *     x -> Q x, v -> Q v, and R_i -> Q R_i Q^T (R_i maps the rotated
     *     reference to the rotated current state) */
    elem_state B = A;
    for (int i = 0; i < 3; i++) {
      mat3_vec(Q, S.X0 + 3 * i, B.X0 + 3 * i);
      mat3_vec(Q, S.A0 + 3 * i, B.A0 + 3 * i);
      double QR[9];
      mat3_mul(Q, S.R + 9 * i, QR);
      mat3_mult(QR, Q, B.R + 9 * i);
    }
    eval(&p, &B, g, Gq, Gv, gW);
    double eb = max_diff(g, fe, 18) / sf;
    eb = fmax(eb, max_diff(Gq, Kqe, 324) / sq);
    eb = fmax(eb, max_diff(Gv, Kve, 162) / sv);
    eb = fmax(eb, max_diff(gW, fWe, 18) / sw);
    worst_b = fmax(worst_b, eb);

    /* (c) the naive full rotation, R_i -> Q R_i with A0 -> Q A0, turns the
     *     ice axis twice: the loads do NOT simply rotate */
    elem_state C = B;
    for (int i = 0; i < 3; i++) mat3_mul(Q, S.R + 9 * i, C.R + 9 * i);
    eval(&p, &C, g, NULL, NULL, NULL);
    min_naive = fmin(min_naive, max_diff(g, fe, 18) / sf);
  }
  cr_log_info("rigid rotation about the wind: current-only %.2e, with reference %.2e, "
              "naive R->QR (must differ) min %.2e", worst_a, worst_b, min_naive);
  cr_assert_lt(worst_a, 1e-12);
  cr_assert_lt(worst_b, 1e-12);
  cr_assert_gt(min_naive, 1e-6);
  aero_table_free(t);
}

/* The straight element along x, nodes at 0, L/2, L, ice axis +y, untwisted. */
static void straight_state(elem_state *S, double L, double W)
{
  memset(S, 0, sizeof *S);
  for (int i = 0; i < 3; i++) {
    S->X0[3 * i] = S->x[3 * i] = 0.5 * L * i;
    S->A0[3 * i + 1] = 1.0;
    mat3_identity(S->R + 9 * i);
  }
  S->W = W;
  S->e[1] = 1.0;
}

static double total(const double f[18], int k) { return f[k] + f[6 + k] + f[12 + k]; }

Test(aero_element, sign_conventions)
{
  /* a table with C_L > 0 and C_M > 0 at alpha = 0 */
  double al[37], cd[37], cl[37], cm[37];
  for (int i = 0; i <= 36; i++) {
    al[i] = -180 + 10 * i;
    cd[i] = 1.0;
    cl[i] = 0.5;
    cm[i] = 0.1;
  }
  char err[128];
  aero_table *t = aero_table_from_arrays(37, al, cd, cl, cm, err, sizeof err);
  cr_assert_not_null(t, "%s", err);
  aero_params p = { RHO, DIAM, 1, t };
  const double L = 8.0, W = 10.0, q = 0.5 * RHO * DIAM;
  elem_state S;
  straight_state(&S, L, W);

  /* t = +x, e = +y, a = +y: alpha = 0; drag +y, lift +z, moment +x */
  double alpha, Un, f[18];
  aero_element_state_at_node(S.x, S.v, S.R, S.A0, 1, W, S.e, &alpha, &Un);
  cr_assert_eq(alpha, 0.0);
  cr_assert_float_eq(Un, W, 1e-12);
  eval(&p, &S, f, NULL, NULL, NULL);
  cr_assert_float_eq(total(f, 0), 0.0, 1e-12);
  cr_assert_float_eq(total(f, 1), q * W * W * 1.0 * L, 1e-10);
  cr_assert_float_eq(total(f, 2), q * W * W * 0.5 * L, 1e-10);
  cr_assert_float_eq(total(f, 3), q * DIAM * W * W * 0.1 * L, 1e-12);
  cr_assert_float_eq(total(f, 4), 0.0, 1e-14);
  cr_assert_float_eq(total(f, 5), 0.0, 1e-14);

  /* moving up (v_z > 0): wind from above, alpha < 0 */
  for (int i = 0; i < 3; i++) S.v[3 * i + 2] = 0.7;
  aero_element_state_at_node(S.x, S.v, S.R, S.A0, 1, W, S.e, &alpha, &Un);
  cr_assert_lt(alpha, 0.0);
  cr_assert_float_eq(alpha, -atan(0.7 / W), 1e-14);
  cr_assert_float_eq(Un, hypot(W, 0.7), 1e-12);
  memset(S.v, 0, sizeof S.v);

  /* twisted by +psi about +x (ice axis from +y toward +z): alpha = -psi */
  const double psi = 0.3, th[3] = { psi, 0, 0 };
  for (int i = 0; i < 3; i++) so3_exp(th, S.R + 9 * i);
  for (int node = 0; node < 3; node++) {
    aero_element_state_at_node(S.x, S.v, S.R, S.A0, node, W, S.e, &alpha, &Un);
    cr_assert_float_eq(alpha, -psi, 1e-14);
  }
  aero_table_free(t);
}

static void den_hartog_check(const char *path, double expected_sign)
{
  aero_table *t = load(path);
  aero_params p = { RHO, DIAM, 1, t };
  const double L = 12.0, W = 10.0, h = 1e-4;
  elem_state S;
  straight_state(&S, L, W);
  double c[3], dc[3];
  aero_table_eval(t, 0.0, c, dc);
  const double dh = dc[1] + c[0];
  const double expected = -0.5 * RHO * DIAM * W * dh * L;

  double fp[18], fm[18], f0[18], Kv[162];
  for (int i = 0; i < 3; i++) S.v[3 * i + 2] = h;
  eval(&p, &S, fp, NULL, NULL, NULL);
  for (int i = 0; i < 3; i++) S.v[3 * i + 2] = -h;
  eval(&p, &S, fm, NULL, NULL, NULL);
  for (int i = 0; i < 3; i++) S.v[3 * i + 2] = 0.0;
  eval(&p, &S, f0, NULL, Kv, NULL);
  const double fd = (total(fp, 2) - total(fm, 2)) / (2 * h);
  double an = 0.0; /* sum over nodes of dF_z,i / dv_z,j */
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) an += Kv[9 * (6 * i + 2) + 3 * j + 2];
  const double rel = fabs(fd - expected) / fabs(expected);
  cr_log_info("%s: C_D + C_L' = %.6f, dFz/dvz FD %.8g, Kv %.8g, Den Hartog %.8g (rel %.1e)",
              path, dh, fd, an, expected, rel);
  cr_assert_lt(rel, 1e-4);
  cr_assert_lt(fabs(an - expected) / fabs(expected), 1e-12);
  cr_assert_gt(expected_sign * fd, 0.0, "dFz/dvz has the wrong sign");
  aero_table_free(t);
}

/* dC_L/dalpha + C_D < 0: the vertical force follows the velocity (negative
 * aerodynamic damping, galloping); > 0: it opposes it. */
Test(aero_element, den_hartog_representative) { den_hartog_check(REP_TABLE, +1.0); }
Test(aero_element, den_hartog_unstable_table) { den_hartog_check(DH_TABLE, +1.0); }
Test(aero_element, den_hartog_stable_table) { den_hartog_check(DHS_TABLE, -1.0); }

Test(aero_element, pure_drag_is_integrated_exactly)
{
  aero_table *t = load(CD_TABLE);
  aero_params p = { RHO, DIAM, 1, t };
  const double L = 16.6875, W = 13.0, CD = 1.2;
  const double F = 0.5 * RHO * DIAM * W * W * CD * L;
  elem_state S;
  straight_state(&S, L, W);
  double f[18];
  eval(&p, &S, f, NULL, NULL, NULL);
  cr_log_info("pure drag: total %.15g, exact %.15g", total(f, 1), F);
  cr_assert_float_eq(total(f, 1), F, 1e-13 * F);
  cr_assert_float_eq(total(f, 0), 0.0, 1e-13 * F);
  cr_assert_float_eq(total(f, 2), 0.0, 1e-13 * F);
  for (int k = 3; k < 6; k++) cr_assert_float_eq(total(f, k), 0.0, 1e-15);
  /* consistent nodal loads of the quadratic element: L/6, 2L/3, L/6 */
  cr_assert_float_eq(f[1], F / 6, 1e-13 * F);
  cr_assert_float_eq(f[7], 2 * F / 3, 1e-13 * F);
  cr_assert_float_eq(f[13], F / 6, 1e-13 * F);

  /* the middle node off centre: the total is still exact (ds_ref is linear in s) */
  S.X0[3] = S.x[3] = 0.4 * L;
  eval(&p, &S, f, NULL, NULL, NULL);
  cr_assert_float_eq(total(f, 1), F, 1e-13 * F);
  aero_table_free(t);
}

Test(aero_element, degenerate_geometry_is_reported)
{
  aero_table *t = load(REP_TABLE);
  aero_params p = { RHO, DIAM, 1, t };
  elem_state S;
  straight_state(&S, 10.0, 10.0);
  for (int i = 0; i < 3; i++) { /* ice axis along the tangent */
    S.A0[3 * i] = 1.0;
    S.A0[3 * i + 1] = 0.0;
  }
  double f[18];
  cr_assert_eq(eval(&p, &S, f, NULL, NULL, NULL), 1);
  for (int r = 0; r < 18; r++) cr_assert_eq(f[r], 0.0);
  aero_table_free(t);
}

/* ------------------------------------------------------------- eccentricity */

Test(eccentricity, sign_opposite_to_the_swing)
{
  const double g[3] = { 0, 0, -9.81 }, A0[3] = { 0, 1, 0 };
  double R[9], M[3];
  mat3_identity(R);
  eccentricity_torque(16.6875, 1.8, 1.68e-3, g, R, A0, M, NULL);
  cr_assert_float_eq(M[0], -16.6875 * 1.8 * 1.68e-3 * 9.81, 1e-14);
  cr_assert_eq(M[1], 0.0);
  cr_assert_eq(M[2], 0.0);
}

Test(eccentricity, tangent_vs_fd)
{
  const double g[3] = { 0, 0, -9.81 };
  double worst = 0.0;
  for (int it = 0; it < 20; it++) {
    double th[3] = { srand_(-2, 2), srand_(-2, 2), srand_(-2, 2) }, R[9], A0[3];
    so3_exp(th, R);
    for (int k = 0; k < 3; k++) A0[k] = srand_(-1, 1);
    normalize(A0);
    const double len = srand_(5, 30), m = 1.8, ecc = 1.68e-3, h = 1e-5;
    double M[3], K[9], Kfd[9];
    eccentricity_torque(len, m, ecc, g, R, A0, M, K);
    for (int k = 0; k < 3; k++) {
      double d[3] = { 0 }, E[9], Rp[9], Rm[9], Mp[3], Mm[3];
      d[k] = h;
      so3_exp(d, E);
      mat3_mul(E, R, Rp);
      d[k] = -h;
      so3_exp(d, E);
      mat3_mul(E, R, Rm);
      eccentricity_torque(len, m, ecc, g, Rp, A0, Mp, NULL);
      eccentricity_torque(len, m, ecc, g, Rm, A0, Mm, NULL);
      for (int r = 0; r < 3; r++) Kfd[3 * r + k] = (Mp[r] - Mm[r]) / (2 * h);
    }
    const double err = max_diff(K, Kfd, 9) / max_abs(Kfd, 9);
    worst = fmax(worst, err);
    cr_assert_lt(err, 1e-6, "eccentricity K rel err %g", err);
  }
  cr_log_info("eccentricity K vs FD: max rel err %.2e", worst);
}

/* ---------------------------------------------------------------------- */
/* Issue 14: tables that crashed the reader or passed absurd values. */

Test(aero_table, rejects_what_crashed_or_overflowed)
{
  char text[9000];
  /* strictly increasing in degrees, one value in radians: gsl_spline_init
   * aborted the process through GSL's default error handler */
  snprintf(text, sizeof text, "alpha_deg,cd,cl,cm\n0,1,0,0\n58.205460858109824,1,0,0\n"
                              "58.20546085810983,1,0,0\n180,1,0,0\n270,1,0,0\n360,1,0,0\n");
  expect_bad(text, 4, "too close");
  snprintf(text, sizeof text, "alpha_deg,cd,cl,cm\n0,1,0,0\n4.9e-324,1,0,0\n90,1,0,0\n"
                              "180,1,0,0\n270,1,0,0\n360,1,0,0\n");
  expect_bad(text, 3, "too close");
  /* C_D = 1e308: infinite drag, once "converged" with a swing of 0 */
  snprintf(text, sizeof text, "alpha_deg,cd,cl,cm\n-180,1,0,0\n-90,1e308,0,0\n0,1,0,0\n"
                              "90,1,0,0\n180,1,0,0\n");
  expect_bad(text, 3, "cd must lie within [-100, 100]");
  /* a NUL byte silently ended the line (the row read as "0,1"...) */
  {
    char path[64], err[512] = "";
    static const char nul[] = "alpha_deg,cd,cl,cm\n-180,1,0,0\n-90,1,0,0\n0,1\0,0,0\n90,1,0,0\n180,1,0,0\n";
    snprintf(path, sizeof path, "/tmp/test_aero_XXXXXX");
    const int fd = mkstemp(path);
    cr_assert_geq(fd, 0);
    FILE *fp = fdopen(fd, "w");
    fwrite(nul, 1, sizeof nul - 1, fp);
    fclose(fp);
    cr_assert_null(aero_table_read(path, err, sizeof err));
    unlink(path);
    cr_expect_not_null(strstr(err, ":4: NUL byte"), "%s", err);
  }
  /* /dev/zero: 14 GB of one line before; now the first byte */
  char err[512] = "";
  cr_assert_null(aero_table_read("/dev/zero", err, sizeof err));
  cr_expect_not_null(strstr(err, "/dev/zero:1:"), "%s", err);
  /* a line longer than 4096 characters */
  char *big = malloc(10000);
  cr_assert_not_null(big);
  memset(big, ' ', 9000);
  memcpy(big, "alpha_deg,cd,cl,cm", 18);
  snprintf(big + 9000, 1000, "\n");
  expect_bad(big, 1, "longer than 4096");
  free(big);
}
