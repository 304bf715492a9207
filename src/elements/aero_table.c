/*
 * aero_table.c -- aerodynamic coefficient tables (see aero_table.h).
 *
 * File format (CSV, C locale):
 *   - blank lines and lines whose first non-blank character is '#' are
 *     ignored anywhere in the file;
 *   - the first other line is the header, exactly "alpha_deg,cd,cl,cm"
 *     (trailing blanks and a CR are tolerated);
 *   - every further line holds four finite numbers: alpha in degrees, C_D,
 *     C_L, C_M;
 *   - at least 5 rows, alpha strictly increasing, last alpha = first + 360
 *     (within 1e-9 degrees) and the last row's coefficients equal to the
 *     first's (within 1e-9 times the largest |value| of that column): the
 *     periodic spline needs y(alpha_0) = y(alpha_0 + 360).
 *
 * Each coefficient is interpolated by a GSL periodic cubic spline on alpha in
 * radians, with the last knot set exactly to alpha_0 + 2 pi.  Evaluation uses
 * a gsl_interp_accel local to the call (one binary search shared by the three
 * coefficients, which have the same knots), so the table is read-only after
 * construction and aero_table_eval is re-entrant.
 */
#include "aero_table.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_spline.h>

#define AERO_TABLE_MIN_ROWS 5
#define AERO_TABLE_TOL 1e-9
/* Bounds of a table (docs/model-format.md): what any measured or fitted
 * coefficient set fits in, and what keeps a bad file from filling memory. */
#define AERO_TABLE_MAX_ROWS 100000
#define AERO_TABLE_MAX_LINE 4096      /* characters of a line               */
#define AERO_TABLE_MAX_BYTES (16L << 20)
#define AERO_TABLE_COEF_MAX 100.0     /* |C_D|, |C_L|, |C_M|                 */
#define AERO_TABLE_ALPHA_MAX 3600.0   /* |alpha_deg|                         */

/* GSL's default handler aborts the process on a failed spline
 * initialisation; every GSL return code here is checked instead.  Set once,
 * before the first GSL call of a table. */
static void gsl_quiet(void)
{
  static int done;
  if (!done) {
    gsl_set_error_handler_off();
    done = 1;
  }
}

struct aero_table {
  size_t n;            /* knots, the last one = first + 2 pi          */
  double alpha0;       /* first knot, rad                              */
  double period;       /* 2 pi                                         */
  gsl_spline *sp[3];   /* C_D, C_L, C_M against alpha (rad)            */
};

static void set_err(char *err, size_t errlen, const char *fmt, ...)
{
  if (err == NULL || errlen == 0) return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(err, errlen, fmt, ap);
  va_end(ap);
}

void aero_table_free(aero_table *t)
{
  if (t == NULL) return;
  for (int k = 0; k < 3; k++)
    if (t->sp[k] != NULL) gsl_spline_free(t->sp[k]);
  free(t);
}

/*
 * Validate the rows and build the splines.  src names the source in messages
 * and line[i] is the line of row i (NULL: rows are numbered from 1).
 */
static aero_table *build(size_t n, const double *al, const double *cd,
                         const double *cl, const double *cm, const char *src,
                         const size_t *line, char *err, size_t errlen)
{
#define LINE(i) (line != NULL ? line[i] : (i) + 1)
  const double *col[3] = { cd, cl, cm };
  static const char *name[3] = { "cd", "cl", "cm" };

  gsl_quiet();
  if (n > AERO_TABLE_MAX_ROWS) {
    set_err(err, errlen, "%s: %zu data rows, more than the %d allowed", src, n, AERO_TABLE_MAX_ROWS);
    return NULL;
  }
  if (n < AERO_TABLE_MIN_ROWS) {
    if (n == 0)
      set_err(err, errlen, "%s:%zu: no data rows (at least %d needed)", src,
              line != NULL ? line[0] : (size_t)1, AERO_TABLE_MIN_ROWS);
    else
      set_err(err, errlen, "%s:%zu: only %zu data rows, at least %d needed", src,
              LINE(n - 1), n, AERO_TABLE_MIN_ROWS);
    return NULL;
  }
  for (size_t i = 0; i < n; i++) {
    if (!isfinite(al[i]) || !isfinite(cd[i]) || !isfinite(cl[i]) || !isfinite(cm[i])) {
      set_err(err, errlen, "%s:%zu: every field must be a finite number", src, LINE(i));
      return NULL;
    }
    if (!(fabs(al[i]) <= AERO_TABLE_ALPHA_MAX)) {
      set_err(err, errlen, "%s:%zu: alpha_deg must lie within [-%g, %g] (got %g)", src, LINE(i),
              AERO_TABLE_ALPHA_MAX, AERO_TABLE_ALPHA_MAX, al[i]);
      return NULL;
    }
    for (int k = 0; k < 3; k++)
      if (!(fabs(col[k][i]) <= AERO_TABLE_COEF_MAX)) {
        set_err(err, errlen, "%s:%zu: %s must lie within [-%g, %g] (got %g): a coefficient, not a force",
                src, LINE(i), name[k], AERO_TABLE_COEF_MAX, AERO_TABLE_COEF_MAX, col[k][i]);
        return NULL;
      }
    if (i > 0 && !(al[i] > al[i - 1])) {
      set_err(err, errlen,
              "%s:%zu: alpha_deg must be strictly increasing (%.10g after %.10g)",
              src, LINE(i), al[i], al[i - 1]);
      return NULL;
    }
  }
  const double span = al[n - 1] - al[0];
  if (fabs(span - 360.0) > AERO_TABLE_TOL) {
    set_err(err, errlen,
            "%s:%zu: the table must span exactly 360 degrees (last alpha = first + 360), "
            "it spans %.10g", src, LINE(n - 1), span);
    return NULL;
  }
  for (int k = 0; k < 3; k++) {
    double big = 0.0;
    for (size_t i = 0; i < n; i++) big = fmax(big, fabs(col[k][i]));
    if (fabs(col[k][n - 1] - col[k][0]) > AERO_TABLE_TOL * big) {
      set_err(err, errlen,
              "%s:%zu: %s must repeat its first value (%.10g) in the last row (found %.10g): "
              "the table is periodic", src, LINE(n - 1), name[k], col[k][0], col[k][n - 1]);
      return NULL;
    }
  }

  const double d2r = M_PI / 180.0;
  double *xr = malloc(n * sizeof *xr);
  double *yr = malloc(n * sizeof *yr);
  aero_table *t = calloc(1, sizeof *t);
  if (xr == NULL || yr == NULL || t == NULL) {
    set_err(err, errlen, "%s: out of memory", src);
    goto fail;
  }
  for (size_t i = 0; i < n; i++) xr[i] = al[i] * d2r;
  xr[n - 1] = xr[0] + 2.0 * M_PI;
  /* values strictly increasing in degrees can round to one value in
   * radians (58.205460858109824, 58.20546085810983), and the spline needs
   * distinct knots */
  for (size_t i = 1; i < n; i++)
    if (!(xr[i] > xr[i - 1])) {
      set_err(err, errlen, "%s:%zu: alpha_deg %.17g is too close to the previous row's %.17g "
              "(the same angle in radians)", src, LINE(i), al[i], al[i - 1]);
      goto fail;
    }
  t->n = n;
  t->alpha0 = xr[0];
  t->period = xr[n - 1] - xr[0];
  for (int k = 0; k < 3; k++) {
    for (size_t i = 0; i < n; i++) yr[i] = col[k][i];
    yr[n - 1] = yr[0];          /* exact periodicity, within tolerance above */
    t->sp[k] = gsl_spline_alloc(gsl_interp_cspline_periodic, n);
    const int gs = t->sp[k] == NULL ? GSL_ENOMEM : gsl_spline_init(t->sp[k], xr, yr, n);
    if (gs != GSL_SUCCESS) {
      set_err(err, errlen, "%s: cannot build the periodic spline of %s (GSL: %s)", src, name[k],
              gsl_strerror(gs));
      goto fail;
    }
  }
  free(xr);
  free(yr);
  return t;

fail:
  free(xr);
  free(yr);
  aero_table_free(t);
  return NULL;
#undef LINE
}

aero_table *aero_table_from_arrays(size_t n, const double *alpha_deg,
                                   const double *cd, const double *cl,
                                   const double *cm, char *err, size_t errlen)
{
  if (n > 0 && (alpha_deg == NULL || cd == NULL || cl == NULL || cm == NULL)) {
    set_err(err, errlen, "<arrays>: NULL array");
    return NULL;
  }
  return build(n, alpha_deg, cd, cl, cm, "<arrays>", NULL, err, errlen);
}

/* Strip trailing blanks (and CR); return the first non-blank character. */
static char *trim(char *s)
{
  size_t k = strlen(s);
  while (k > 0 && isspace((unsigned char)s[k - 1])) s[--k] = '\0';
  while (isspace((unsigned char)*s)) s++;
  return s;
}

/* Parse one field of a data line as a finite number. */
static int parse_num(const char *s, double *out)
{
  char *end;
  while (isspace((unsigned char)*s)) s++;
  if (*s == '\0') return -1;
  const double x = strtod(s, &end);
  if (end == s) return -1;
  while (isspace((unsigned char)*end)) end++;
  if (*end != '\0' || !isfinite(x)) return -1;
  *out = x;
  return 0;
}

/* One line of at most AERO_TABLE_MAX_LINE characters into buf (without
 * the newline): 1, 0 at the end of the file, -1 (too long), -2 (a NUL
 * byte, which would silently end the line for the parser), -3 (the file
 * passes AERO_TABLE_MAX_BYTES: /dev/zero, a binary file). */
static int read_line(FILE *fp, char *buf, long *bytes)
{
  size_t k = 0;
  int ch;
  while ((ch = getc(fp)) != EOF) {
    if (++*bytes > AERO_TABLE_MAX_BYTES) return -3;
    if (ch == '\n') break;
    if (ch == '\0') return -2;
    if (k == AERO_TABLE_MAX_LINE) return -1;
    buf[k++] = (char)ch;
  }
  buf[k] = '\0';
  return ch == EOF && k == 0 ? 0 : 1;
}

aero_table *aero_table_read(const char *path, char *err, size_t errlen)
{
  FILE *fp = fopen(path, "r");
  if (fp == NULL) {
    set_err(err, errlen, "%s: cannot open: %s", path, strerror(errno));
    return NULL;
  }
  static const char *fname[4] = { "alpha_deg", "cd", "cl", "cm" };
  char buf[AERO_TABLE_MAX_LINE + 1];
  size_t n = 0, rowcap = 0, lineno = 0;
  long bytes = 0;
  double *v[4] = { NULL, NULL, NULL, NULL };
  size_t *ln = NULL;
  int have_header = 0, got;
  aero_table *t = NULL;

  while ((got = read_line(fp, buf, &bytes)) != 0) {
    lineno++;
    if (got < 0) {
      if (got == -1)
        set_err(err, errlen, "%s:%zu: line longer than %d characters", path, lineno, AERO_TABLE_MAX_LINE);
      else if (got == -2)
        set_err(err, errlen, "%s:%zu: NUL byte in the line (not a text file?)", path, lineno);
      else
        set_err(err, errlen, "%s:%zu: the table passes %ld bytes (not a table?)", path, lineno,
                AERO_TABLE_MAX_BYTES);
      goto done;
    }

    char *s = trim(buf);
    if (*s == '\0' || *s == '#') continue;
    if (!have_header) {
      if (strcmp(s, "alpha_deg,cd,cl,cm") != 0) {
        set_err(err, errlen, "%s:%zu: the header must be exactly \"alpha_deg,cd,cl,cm\"",
                path, lineno);
        goto done;
      }
      have_header = 1;
      continue;
    }
    if (n >= AERO_TABLE_MAX_ROWS) {
      set_err(err, errlen, "%s:%zu: more than %d data rows", path, lineno, AERO_TABLE_MAX_ROWS);
      goto done;
    }
    if (n == rowcap) {
      rowcap = rowcap ? 2 * rowcap : 512;
      for (int k = 0; k < 4; k++) {
        double *p = realloc(v[k], rowcap * sizeof *p);
        if (p == NULL) { set_err(err, errlen, "%s: out of memory", path); goto done; }
        v[k] = p;
      }
      size_t *q = realloc(ln, rowcap * sizeof *q);
      if (q == NULL) { set_err(err, errlen, "%s: out of memory", path); goto done; }
      ln = q;
    }
    char *field = s;
    for (int k = 0; k < 4; k++) {
      char *comma = strchr(field, ',');
      if (k < 3 && comma == NULL) {
        set_err(err, errlen, "%s:%zu: expected 4 comma-separated fields, found %d",
                path, lineno, k + 1);
        goto done;
      }
      if (k == 3 && comma != NULL) {
        set_err(err, errlen, "%s:%zu: expected 4 comma-separated fields, found more",
                path, lineno);
        goto done;
      }
      if (comma != NULL) *comma = '\0';
      if (parse_num(field, &v[k][n]) != 0) {
        set_err(err, errlen, "%s:%zu: field %s is not a finite number: \"%s\"",
                path, lineno, fname[k], trim(field));
        goto done;
      }
      field = comma != NULL ? comma + 1 : NULL;
    }
    ln[n++] = lineno;
  }
  if (ferror(fp)) {
    set_err(err, errlen, "%s:%zu: read error", path, lineno + 1);
    goto done;
  }
  if (!have_header) {
    set_err(err, errlen, "%s:%zu: missing header \"alpha_deg,cd,cl,cm\"", path,
            lineno + 1);
    goto done;
  }
  if (n == 0) {
    set_err(err, errlen, "%s:%zu: no data rows (at least %d needed)", path,
            lineno + 1, AERO_TABLE_MIN_ROWS);
    goto done;
  }
  t = build(n, v[0], v[1], v[2], v[3], path, ln, err, errlen);

done:
  fclose(fp);
  for (int k = 0; k < 4; k++) free(v[k]);
  free(ln);
  return t;
}

void aero_table_eval(const aero_table *t, double alpha, double c[3], double dc[3])
{
  /* wrap into [alpha0, alpha0 + period) */
  double r = fmod(alpha - t->alpha0, t->period);
  if (r < 0.0) r += t->period;
  if (r >= t->period) r -= t->period;
  const double x = t->alpha0 + r;
  /* The three splines share their knots: one interval search (the first
   * call misses the cache of this local accelerator), then cache hits. */
  gsl_interp_accel acc = { 0, 0, 0 };
  for (int k = 0; k < 3; k++) {
    double y = 0.0;
    gsl_spline_eval_e(t->sp[k], x, &acc, &y);
    c[k] = y;
    if (dc != NULL) {
      double d = 0.0;
      gsl_spline_eval_deriv_e(t->sp[k], x, &acc, &d);
      dc[k] = d;
    }
  }
}
