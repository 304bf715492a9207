/*
 * model_keys.h -- typed, validated access to the settings of a model file
 * (libconfig), with every failure reported as
 *
 *     FILE:LINE: key 'group.name': what is wrong (got VALUE)
 *
 * LINE is the line of the setting, or of its group when the key is missing.
 * The first error wins: once ctx->failed is set, later messages are dropped,
 * so a caller may keep going and test ctx->failed at the end of a block.
 *
 * Getters return 1 when the key was found and valid (the value is stored),
 * 0 when it is absent and optional (the output is left untouched, so the
 * caller presets the default), -1 on error (message written).
 */
#ifndef GALLOP_MODEL_KEYS_H
#define GALLOP_MODEL_KEYS_H

#include <stddef.h>
#include <libconfig.h>

typedef struct {
  const char *path; /* model file, as given */
  char *err;
  size_t errlen;
  int failed;
} mk_ctx;

enum { MK_OPTIONAL = 0, MK_REQUIRED = 1 };

typedef enum {
  MK_ANY,      /* any finite value     */
  MK_POSITIVE, /* > 0                  */
  MK_NONNEG    /* >= 0                 */
} mk_sign;

/* Full dotted name of key `name` inside the group called `gpath` ("" for the
 * top level), written into buf. */
const char *mk_keypath(char *buf, size_t n, const char *gpath, const char *name);

/* Report an error about key `key` at the line of setting s (s may be NULL:
 * line 1).  Always returns -1. */
int mk_error(mk_ctx *c, const config_setting_t *s, const char *key,
             const char *fmt, ...) __attribute__((format(printf, 4, 5)));

/* Error unless every child of group g is named in `allowed` (NULL-terminated). */
int mk_check_keys(mk_ctx *c, const config_setting_t *g, const char *gpath,
                  const char *const *allowed);

/* "a string", "a group", ... for messages. */
const char *mk_type_name(const config_setting_t *s);

/* A scalar number (int, int64 or float) from setting s itself. */
int mk_as_number(mk_ctx *c, const config_setting_t *s, const char *key, double *out);

/* Group lookups.  g is the group (the root for top-level keys). */
int mk_number(mk_ctx *c, const config_setting_t *g, const char *gpath,
              const char *name, int required, mk_sign sign, double *out);
/* When name is present in g and v (its value, already read) lies outside
 * [lo, hi]: an error "must lie within [lo, hi] UNIT (got v; check units)". */
int mk_range(mk_ctx *c, const config_setting_t *g, const char *gpath, const char *name,
             double v, double lo, double hi, const char *unit);
int mk_int(mk_ctx *c, const config_setting_t *g, const char *gpath,
           const char *name, int required, int min, int *out);
int mk_bool(mk_ctx *c, const config_setting_t *g, const char *gpath,
            const char *name, int required, int *out);
/* *out points into the configuration (valid until config_destroy). */
int mk_string(mk_ctx *c, const config_setting_t *g, const char *gpath,
              const char *name, int required, const char **out);

/* A vector of exactly n numbers from setting s (an array [..] or a list (..)). */
int mk_as_vector(mk_ctx *c, const config_setting_t *s, const char *key, int n,
                 double *out);
int mk_vector(mk_ctx *c, const config_setting_t *g, const char *gpath,
              const char *name, int required, int n, double *out);

/* Scan the model file's text for decimal integer literals that do not fit
 * in 32 bits: libconfig 1.5 wraps them around silently (29700000000 reads
 * as -364771072).  Returns 0 when none, -1 with the message otherwise. */
int mk_scan_integer_overflow(mk_ctx *c);
/* The same check on a value given as text (a --set override); `where`
 * names it in the message. */
int mk_scan_integer_overflow_text(mk_ctx *c, const char *text, const char *where);

#endif
