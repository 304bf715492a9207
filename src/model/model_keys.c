/*
 * model_keys.c -- typed, validated access to libconfig settings with
 * FILE:LINE: key '...' messages (see model_keys.h).
 */
#include "model/model_keys.h"

#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *mk_keypath(char *buf, size_t n, const char *gpath, const char *name)
{
  if (gpath && gpath[0]) snprintf(buf, n, "%s.%s", gpath, name);
  else snprintf(buf, n, "%s", name);
  return buf;
}

static int setting_line(const config_setting_t *s)
{
  int line = s ? (int)config_setting_source_line(s) : 0;
  return line > 0 ? line : 1;
}

/* The file a setting came from.  libconfig names an @include'd file as
 * written in the directive, relative to the model's directory (the include
 * directory set by model_read), so that directory is put back in front. */
static void setting_file(const mk_ctx *c, const config_setting_t *s, char *buf,
                         size_t n)
{
  const char *f = s ? config_setting_source_file(s) : NULL;
  if (!f || strcmp(f, c->path) == 0 || f[0] == '/') {
    snprintf(buf, n, "%s", f ? f : c->path);
    return;
  }
  const char *slash = strrchr(c->path, '/');
  int dirlen = slash ? (int)(slash - c->path) + 1 : 0;
  snprintf(buf, n, "%.*s%s", dirlen, c->path, f);
}

int mk_error(mk_ctx *c, const config_setting_t *s, const char *key,
             const char *fmt, ...)
{
  if (c->failed) return -1;
  c->failed = 1;
  if (!c->err || c->errlen == 0) return -1;
  char file[4096];
  setting_file(c, s, file, sizeof file);
  /* A setting that --set created has no line in the file. */
  const int from_set = s && !config_setting_is_root(s) && config_setting_source_line(s) == 0;
  int n = from_set ? snprintf(c->err, c->errlen, "%s: --set: key '%s': ", c->path, key)
                   : snprintf(c->err, c->errlen, "%s:%d: key '%s': ", file, setting_line(s), key);
  if (n >= 0 && (size_t)n < c->errlen) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(c->err + n, c->errlen - (size_t)n, fmt, ap);
    va_end(ap);
  }
  return -1;
}

const char *mk_type_name(const config_setting_t *s)
{
  switch (config_setting_type(s)) {
  case CONFIG_TYPE_GROUP: return "a group { }";
  case CONFIG_TYPE_INT:
  case CONFIG_TYPE_INT64: return "an integer";
  case CONFIG_TYPE_FLOAT: return "a number";
  case CONFIG_TYPE_STRING: return "a string";
  case CONFIG_TYPE_BOOL: return "a boolean";
  case CONFIG_TYPE_ARRAY: return "an array [ ]";
  case CONFIG_TYPE_LIST: return "a list ( )";
  default: return "nothing";
  }
}

int mk_check_keys(mk_ctx *c, const config_setting_t *g, const char *gpath,
                  const char *const *allowed)
{
  char key[256];
  int n = config_setting_length(g);
  for (int i = 0; i < n; i++) {
    const config_setting_t *s = config_setting_get_elem(g, (unsigned)i);
    const char *name = config_setting_name(s);
    if (!name) continue;
    int ok = 0;
    for (const char *const *a = allowed; *a; a++)
      if (strcmp(*a, name) == 0) { ok = 1; break; }
    if (!ok) {
      char list[512] = "";
      size_t used = 0;
      for (const char *const *a = allowed; *a; a++) {
        int k = snprintf(list + used, sizeof list - used, "%s%s",
                         a == allowed ? "" : ", ", *a);
        if (k < 0 || (size_t)k >= sizeof list - used) break;
        used += (size_t)k;
      }
      return mk_error(c, s, mk_keypath(key, sizeof key, gpath, name),
                      "unknown key (allowed here: %s)", list);
    }
  }
  return 0;
}

int mk_as_number(mk_ctx *c, const config_setting_t *s, const char *key, double *out)
{
  double v;
  switch (config_setting_type(s)) {
  case CONFIG_TYPE_INT: v = config_setting_get_int(s); break;
  case CONFIG_TYPE_INT64: v = (double)config_setting_get_int64(s); break;
  case CONFIG_TYPE_FLOAT: v = config_setting_get_float(s); break;
  case CONFIG_TYPE_STRING:
    return mk_error(c, s, key, "must be a number (got a string, \"%s\")",
                    config_setting_get_string(s));
  default:
    return mk_error(c, s, key, "must be a number (got %s)", mk_type_name(s));
  }
  if (!isfinite(v)) return mk_error(c, s, key, "must be finite (got %g)", v);
  *out = v;
  return 1;
}

int mk_number(mk_ctx *c, const config_setting_t *g, const char *gpath,
              const char *name, int required, mk_sign sign, double *out)
{
  char key[256];
  mk_keypath(key, sizeof key, gpath, name);
  const config_setting_t *s = config_setting_get_member(g, name);
  if (!s) return required ? mk_error(c, g, key, "missing (a number is required)") : 0;
  double v = 0.0;   /* set unless mk_as_number fails; -O3 cannot see that */
  if (mk_as_number(c, s, key, &v) < 0) return -1;
  if (sign == MK_POSITIVE && !(v > 0.0))
    return mk_error(c, s, key, "must be positive (got %g)", v);
  if (sign == MK_NONNEG && !(v >= 0.0))
    return mk_error(c, s, key, "must not be negative (got %g)", v);
  *out = v;
  return 1;
}

int mk_range(mk_ctx *c, const config_setting_t *g, const char *gpath, const char *name,
             double v, double lo, double hi, const char *unit)
{
  const config_setting_t *s = config_setting_get_member(g, name);
  if (!s || (v >= lo && v <= hi)) return 0;
  char key[256];
  return mk_error(c, s, mk_keypath(key, sizeof key, gpath, name),
                  "must lie within [%g, %g] %s (got %g; check units)", lo, hi, unit, v);
}

int mk_int(mk_ctx *c, const config_setting_t *g, const char *gpath,
           const char *name, int required, int min, int *out)
{
  char key[256];
  mk_keypath(key, sizeof key, gpath, name);
  const config_setting_t *s = config_setting_get_member(g, name);
  if (!s) return required ? mk_error(c, g, key, "missing (an integer is required)") : 0;
  long long v;
  switch (config_setting_type(s)) {
  case CONFIG_TYPE_INT: v = config_setting_get_int(s); break;
  case CONFIG_TYPE_INT64: v = config_setting_get_int64(s); break;
  case CONFIG_TYPE_FLOAT:
    return mk_error(c, s, key, "must be an integer (got %g, written as a float)",
                    config_setting_get_float(s));
  case CONFIG_TYPE_STRING:
    return mk_error(c, s, key, "must be an integer (got a string, \"%s\")",
                    config_setting_get_string(s));
  default:
    return mk_error(c, s, key, "must be an integer (got %s)", mk_type_name(s));
  }
  if (v < min) return mk_error(c, s, key, "must be at least %d (got %lld)", min, v);
  if (v > INT_MAX) return mk_error(c, s, key, "too large (got %lld)", v);
  *out = (int)v;
  return 1;
}

int mk_bool(mk_ctx *c, const config_setting_t *g, const char *gpath,
            const char *name, int required, int *out)
{
  char key[256];
  mk_keypath(key, sizeof key, gpath, name);
  const config_setting_t *s = config_setting_get_member(g, name);
  if (!s) return required ? mk_error(c, g, key, "missing (true or false is required)") : 0;
  if (config_setting_type(s) != CONFIG_TYPE_BOOL)
    return mk_error(c, s, key, "must be true or false (got %s)", mk_type_name(s));
  *out = config_setting_get_bool(s);
  return 1;
}

int mk_string(mk_ctx *c, const config_setting_t *g, const char *gpath,
              const char *name, int required, const char **out)
{
  char key[256];
  mk_keypath(key, sizeof key, gpath, name);
  const config_setting_t *s = config_setting_get_member(g, name);
  if (!s) return required ? mk_error(c, g, key, "missing (a string is required)") : 0;
  if (config_setting_type(s) != CONFIG_TYPE_STRING)
    return mk_error(c, s, key, "must be a string in double quotes (got %s)",
                    mk_type_name(s));
  *out = config_setting_get_string(s);
  return 1;
}

int mk_as_vector(mk_ctx *c, const config_setting_t *s, const char *key, int n,
                 double *out)
{
  int t = config_setting_type(s);
  if (t != CONFIG_TYPE_ARRAY && t != CONFIG_TYPE_LIST)
    return mk_error(c, s, key, "must be a vector of %d numbers [..] (got %s)", n,
                    mk_type_name(s));
  int len = config_setting_length(s);
  if (len != n)
    return mk_error(c, s, key, "must have %d elements (got %d)", n, len);
  for (int i = 0; i < n; i++) {
    const config_setting_t *e = config_setting_get_elem(s, (unsigned)i);
    char ekey[300];
    snprintf(ekey, sizeof ekey, "%s[%d]", key, i);
    if (mk_as_number(c, e, ekey, &out[i]) < 0) return -1;
  }
  return 1;
}

int mk_vector(mk_ctx *c, const config_setting_t *g, const char *gpath,
              const char *name, int required, int n, double *out)
{
  char key[256];
  mk_keypath(key, sizeof key, gpath, name);
  const config_setting_t *s = config_setting_get_member(g, name);
  if (!s) return required ? mk_error(c, g, key, "missing (a vector of %d numbers is required)", n) : 0;
  double tmp[16];
  if (n > 16) return mk_error(c, s, key, "internal: vector too long");
  if (mk_as_vector(c, s, key, n, tmp) < 0) return -1;
  memcpy(out, tmp, (size_t)n * sizeof *out);
  return 1;
}

/* ---------------------------------------------------------------------- */
/* A small scanner of libconfig's lexical structure: comments (#, //,
 * C-style), strings with escapes, names, numbers.  Only decimal and hex
 * integer literals without an L suffix are checked. */
/* The scan of mk_scan_integer_overflow over any stream; `where` names it
 * in the message ("FILE:LINE" for the model file, "--set KEY" for an
 * override, where line numbers mean nothing). */
static int scan_integer_overflow(mk_ctx *c, FILE *f, const char *where, int with_line)
{
  int line = 1, ch = fgetc(f);
  while (ch != EOF) {
    if (ch == '\n') { line++; ch = fgetc(f); continue; }
    if (ch == '#') {
      while (ch != EOF && ch != '\n') ch = fgetc(f);
      continue;
    }
    if (ch == '/') {
      int nx = fgetc(f);
      if (nx == '/') {
        while (ch != EOF && ch != '\n') ch = fgetc(f);
        continue;
      }
      if (nx == '*') {
        int prev = 0;
        while ((ch = fgetc(f)) != EOF && !(prev == '*' && ch == '/')) {
          if (ch == '\n') line++;
          prev = ch;
        }
        if (ch != EOF) ch = fgetc(f);
        continue;
      }
      ch = nx;
      continue;
    }
    if (ch == '"') {
      while ((ch = fgetc(f)) != EOF && ch != '"') {
        if (ch == '\n') line++;
        if (ch == '\\') {
          ch = fgetc(f);
          if (ch == '\n') line++;
          if (ch == EOF) break;
        }
      }
      if (ch != EOF) ch = fgetc(f);
      continue;
    }
    if (isalpha(ch) || ch == '_' || ch == '*' || ch == '@') {
      while (ch != EOF && (isalnum(ch) || ch == '_' || ch == '*' || ch == '-' || ch == '@'))
        ch = fgetc(f);
      continue;
    }
    if (isdigit(ch) || ch == '.') {
      char tok[128];
      size_t n = 0;
      while (ch != EOF && (isalnum(ch) || ch == '.' ||
                           ((ch == '+' || ch == '-') && n > 0 &&
                            (tok[n - 1] == 'e' || tok[n - 1] == 'E') &&
                            !(n > 1 && (tok[1] == 'x' || tok[1] == 'X'))))) {
        if (n + 1 < sizeof tok) tok[n++] = (char)ch;
        ch = fgetc(f);
      }
      tok[n] = '\0';
      int is_hex = n > 1 && tok[0] == '0' && (tok[1] == 'x' || tok[1] == 'X');
      if (!is_hex && strpbrk(tok, ".eE")) continue; /* a float */
      if (n > 0 && (tok[n - 1] == 'L' || tok[n - 1] == 'l')) continue; /* int64 */
      errno = 0;
      unsigned long long v = strtoull(tok, NULL, is_hex ? 16 : 10);
      if (errno == ERANGE || v > (is_hex ? 0xffffffffULL : (unsigned long long)INT_MAX)) {
        fclose(f);
        if (!c->failed) {
          c->failed = 1;
          char loc[4200];
          if (with_line) snprintf(loc, sizeof loc, "%s:%d", where, line);
          else snprintf(loc, sizeof loc, "%s", where);
          snprintf(c->err, c->errlen,
                   "%s: integer %s does not fit in 32 bits and libconfig would "
                   "silently wrap it around: write it as a float (%s.0 or in e-notation)",
                   loc, tok, tok);
        }
        return -1;
      }
      continue;
    }
    ch = fgetc(f);
  }
  fclose(f);
  return 0;
}

int mk_scan_integer_overflow(mk_ctx *c)
{
  FILE *f = fopen(c->path, "rb");
  if (!f) return 0; /* libconfig has already read it; nothing to add */
  return scan_integer_overflow(c, f, c->path, 1);
}

int mk_scan_integer_overflow_text(mk_ctx *c, const char *text, const char *where)
{
  if (!text[0]) return 0;
  FILE *f = fmemopen((void *)text, strlen(text), "r");
  if (!f) return 0;
  return scan_integer_overflow(c, f, where, 0);
}
