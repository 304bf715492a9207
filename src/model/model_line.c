/*
 * model_line.c -- reading and validating the `line` group (model_line.h;
 * every key in docs/model-format.md, "line").
 *
 * Order of work: the line's own keys (the tension or the sag, the default
 * mesh and insulator), the spans, the supports, the attachments; then the
 * mesh (model_line_mesh.c).  Every bad value stops the reader with
 * FILE:LINE: key, before anything is built.
 */
#include "model/model_line.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/mesh_grading.h"
#include "model/model_ice_read.h"

/* Above these a value is taken for a unit mistake. */
#define INSULATOR_LENGTH_MAX 100.0   /* m    */
#define POINT_MASS_MAX 1e4           /* kg   */
#define TOWER_K_MAX 1e12             /* N/m  */
#define TOWER_C_MAX 1e9              /* N s/m */
#define ARM_MAX 10.0                 /* m    */
#define DRAG_AREA_MAX 100.0          /* m^2  */
#define CD_MAX 10.0

static const config_setting_t *subgroup(mk_ctx *c, const config_setting_t *g, const char *gpath,
                                        const char *name)
{
  const config_setting_t *s = config_setting_get_member(g, name);
  if (s && config_setting_type(s) != CONFIG_TYPE_GROUP) {
    char key[128];
    mk_error(c, s, mk_keypath(key, sizeof key, gpath, name), "must be a group { .. } (got %s)",
             mk_type_name(s));
    return NULL;
  }
  return s;
}

/* A list ( {..}, {..} ) of groups called name in g: its length, or -1. */
static int group_list(mk_ctx *c, const config_setting_t *g, const char *name, const char *example,
                      const config_setting_t **out)
{
  char key[64];
  snprintf(key, sizeof key, "line.%s", name);
  const config_setting_t *s = config_setting_get_member(g, name);
  *out = s;
  if (!s) return mk_error(c, g, key, "missing (%s)", example);
  if (config_setting_type(s) != CONFIG_TYPE_LIST)
    return mk_error(c, s, key, "must be a list ( { .. }, ... ) (got %s)", mk_type_name(s));
  const int n = config_setting_length(s);
  for (int i = 0; i < n; i++) {
    const config_setting_t *e = config_setting_get_elem(s, (unsigned)i);
    if (config_setting_type(e) != CONFIG_TYPE_GROUP) {
      snprintf(key, sizeof key, "line.%s[%d]", name, i);
      return mk_error(c, e, key, "must be a group { .. } (got %s)", mk_type_name(e));
    }
  }
  return n;
}

/* grading = { end_length; ratio; } of a span or of the line (the cable's rule). */
static int read_grading(mk_ctx *c, const config_setting_t *g, const char *gpath, double *end, double *growth)
{
  static const char *const keys[] = { "end_length", "ratio", NULL };
  char path[96];
  mk_keypath(path, sizeof path, gpath, "grading");
  const config_setting_t *gr = subgroup(c, g, gpath, "grading");
  if (!gr) return c->failed ? -1 : 0;
  if (mk_check_keys(c, gr, path, keys) < 0) return -1;
  *growth = 0.0;
  if (mk_number(c, gr, path, "end_length", MK_REQUIRED, MK_POSITIVE, end) < 0) return -1;
  const config_setting_t *sr = config_setting_get_member(gr, "ratio");
  if (sr) {
    if (mk_number(c, gr, path, "ratio", MK_REQUIRED, MK_POSITIVE, growth) < 0) return -1;
    if (!(*growth > 1.0) || !(*growth <= MESH_GRADING_MAX_RATIO)) {
      char key[128];
      return mk_error(c, sr, mk_keypath(key, sizeof key, path, "ratio"), "must lie in (1, %g] (got %g)",
                      MESH_GRADING_MAX_RATIO, *growth);
    }
  }
  return 1;
}

/* The line's own keys: tension or sag, default mesh, report span, ground. */
static int read_line_top(mk_ctx *c, const config_setting_t *g, gallop_model *m, line_spec *sp,
                         line_span_spec *def)
{
  gallop_line *L = m->line;
  const config_setting_t *sH = config_setting_get_member(g, "horizontal_tension");
  const config_setting_t *ssag = config_setting_get_member(g, "sag");
  if (sH && ssag)
    return mk_error(c, ssag, "line.sag", "give either line.sag or line.horizontal_tension, not both");
  if (!sH && !ssag)
    return mk_error(c, g, "line.horizontal_tension",
                    "missing (the still-air horizontal tension with the insulators plumb, N; or "
                    "sag = { span = N; value = .. })");
  L->sag_span = -1;
  if (sH) {
    if (mk_number(c, g, "line", "horizontal_tension", MK_REQUIRED, MK_POSITIVE, &L->H) < 0) return -1;
    if (mk_range(c, g, "line", "horizontal_tension", L->H, 0.0, GALLOP_H_MAX, "N") < 0) return -1;
    if (!(L->H <= GALLOP_STRAIN_MAX * m->EA))
      return mk_error(c, sH, "line.horizontal_tension",
                      "strains the conductor by H/EA = %g, more than %g: check units (EA = %g N)",
                      L->H / m->EA, GALLOP_STRAIN_MAX, m->EA);
    sp->H_set = sH;
  } else {
    static const char *const keys[] = { "span", "value", NULL };
    if (config_setting_type(ssag) != CONFIG_TYPE_GROUP)
      return mk_error(c, ssag, "line.sag", "must be a group { span = N; value = .. } (got %s)",
                      mk_type_name(ssag));
    if (mk_check_keys(c, ssag, "line.sag", keys) < 0) return -1;
    int k = 0;
    if (mk_int(c, ssag, "line.sag", "span", MK_REQUIRED, 1, &k) < 0) return -1;
    if (mk_number(c, ssag, "line.sag", "value", MK_REQUIRED, MK_POSITIVE, &sp->sag_value) < 0) return -1;
    L->sag_span = k - 1;   /* checked against the span count by the caller */
    sp->H_set = config_setting_get_member(ssag, "value");
  }
  def->nelem = 0;
  if (mk_int(c, g, "line", "elements", MK_OPTIONAL, 2, &def->nelem) < 0) return -1;
  if (mk_int(c, g, "line", "aero_elements", MK_OPTIONAL, 1, &def->naero) < 0) return -1;
  if (read_grading(c, g, "line", &def->grading_end, &def->grading_growth) < 0) return -1;
  L->report_span = -1;
  if (mk_int(c, g, "line", "report_span", MK_OPTIONAL, 1, &L->report_span) < 0) return -1;
  if (L->report_span > 0) L->report_span--;
  L->has_ground = mk_number(c, g, "line", "ground", MK_OPTIONAL, MK_ANY, &L->ground);
  if (L->has_ground < 0) return -1;
  return mk_range(c, g, "line", "ground", L->ground, -GALLOP_COORD_MAX, GALLOP_COORD_MAX, "m") < 0 ? -1 : 0;
}

/* A span's ice as ice (model_ice_as_ice on the model's bare conductor, as
 * the model's own ice group): the span's mass, its eccentricity (unless its
 * ice.eccentricity is given) and its iced width (its aero diameter unless
 * its aero.diameter is given).  Nothing without thickness, max_thickness or
 * mass. */
static int read_span_ice_as_ice(mk_ctx *c, const config_setting_t *ice, const char *path,
                                const gallop_model *m, line_span_spec *s)
{
  gallop_ice I;
  memset(&I, 0, sizeof I);
  if (model_ice_as_ice(c, ice, path, m->ice.conductor_diameter, m->ice.conductor_mass, &I) < 0) return -1;
  if (I.shape == ICE_SHAPE_NONE && !I.mass_given) return 0;
  if (s->has_mass) {
    const char *name = I.shape == ICE_SHAPE_NONE ? "mass"
                       : config_setting_get_member(ice, "thickness") ? "thickness" : "max_thickness";
    char key[128];
    return mk_error(c, config_setting_get_member(ice, name), mk_keypath(key, sizeof key, path, name),
                    "the span's ice would add to its section.mass, which is already the iced mass: give one");
  }
  s->mass = m->ice.conductor_mass + I.mass;
  s->has_mass = 1;
  if (!s->has_ecc) {
    s->ecc = I.eccentricity;
    s->has_ecc = 1;
  }
  s->ice_diameter = I.shape != ICE_SHAPE_NONE ? I.geom.width : 0.0;
  return 0;
}

/* section = { mass; }, ice = { eccentricity; angle; and the ice as ice } of
 * one span. */
static int read_span_overrides(mk_ctx *c, const config_setting_t *g, const char *gpath, const gallop_model *m,
                               line_span_spec *s)
{
  static const char *const skeys[] = { "mass", NULL };
  static const char *const ikeys[] = { "eccentricity", "angle", "thickness", "max_thickness", "shape",
                                       "density", "mass", NULL };
  char path[96];
  const config_setting_t *sec = subgroup(c, g, gpath, "section");
  if (c->failed) return -1;
  if (sec) {
    mk_keypath(path, sizeof path, gpath, "section");
    static const char *const stiff[] = { "EA", "EI", "EIy", "EIz", "GJ", "rotary_inertia", NULL };
    for (int i = 0; stiff[i]; i++) {
      const config_setting_t *e = config_setting_get_member(sec, stiff[i]);
      char key[128];
      if (e)
        return mk_error(c, e, mk_keypath(key, sizeof key, path, stiff[i]),
                        "a span overrides only the conductor's mass (its ice): the stiffness and "
                        "inertia are the conductor's, the same in every span of a section");
    }
    if (mk_check_keys(c, sec, path, skeys) < 0) return -1;
    s->has_mass = mk_number(c, sec, path, "mass", MK_OPTIONAL, MK_NONNEG, &s->mass);
    if (s->has_mass < 0) return -1;
    if (mk_range(c, sec, path, "mass", s->mass, 0.0, GALLOP_MASS_MAX, "kg/m") < 0) return -1;
  }
  const config_setting_t *ice = subgroup(c, g, gpath, "ice");
  if (c->failed) return -1;
  if (ice) {
    mk_keypath(path, sizeof path, gpath, "ice");
    if (mk_check_keys(c, ice, path, ikeys) < 0) return -1;
    s->has_ecc = mk_number(c, ice, path, "eccentricity", MK_OPTIONAL, MK_NONNEG, &s->ecc);
    if (s->has_ecc < 0) return -1;
    if (mk_range(c, ice, path, "eccentricity", s->ecc, 0.0, GALLOP_ECCENTRICITY_MAX, "m") < 0) return -1;
    s->has_angle = mk_number(c, ice, path, "angle", MK_OPTIONAL, MK_ANY, &s->ice_angle);
    if (s->has_angle < 0) return -1;
    if (mk_range(c, ice, path, "angle", s->ice_angle, -GALLOP_ANGLE_MAX, GALLOP_ANGLE_MAX, "deg") < 0)
      return -1;
    if (read_span_ice_as_ice(c, ice, path, m, s) < 0) return -1;
  }
  return 0;
}

static int read_spans(mk_ctx *c, const config_setting_t *g, gallop_model *m, line_spec *sp,
                      const line_span_spec *def)
{
  static const char *const keys[] = { "length", "elevation", "elements", "aero_elements", "grading",
                                      "section", "ice", "aero", NULL };
  gallop_line *L = m->line;
  const config_setting_t *ss;
  const int n = group_list(c, g, "spans", "spans = ( { length = ..; }, ... ), one group per span", &ss);
  if (n < 0) return -1;
  if (n == 0) return mk_error(c, ss, "line.spans", "needs at least one span");
  if (n > GALLOP_ELEMENTS_MAX / 2) return mk_error(c, ss, "line.spans", "too many spans (%d)", n);
  L->nspans = n;
  L->span = calloc((size_t)n, sizeof *L->span);
  sp->span = calloc((size_t)n, sizeof *sp->span);
  if (!L->span || !sp->span) return mk_error(c, ss, "line.spans", "out of memory");
  long total = 0;
  for (int k = 0; k < n; k++) {
    const config_setting_t *sg = config_setting_get_elem(ss, (unsigned)k);
    char path[64];
    snprintf(path, sizeof path, "line.spans[%d]", k);
    line_span_spec *s = sp->span + k;
    *s = *def;
    s->ice_diameter = 0.0;
    s->g = sg;
    s->mass = m->mass;
    s->ecc = m->ice_e;
    s->ice_angle = m->ice_angle;
    if (mk_check_keys(c, sg, path, keys) < 0) return -1;
    line_span *spn = L->span + k;
    if (mk_number(c, sg, path, "length", MK_REQUIRED, MK_ANY, &spn->length) < 0) return -1;
    if (!(spn->length > 0.0)) {
      char key[96];
      return mk_error(c, config_setting_get_member(sg, "length"), mk_keypath(key, sizeof key, path, "length"),
                      "must be positive: a span's horizontal length (got %g m)", spn->length);
    }
    if (mk_range(c, sg, path, "length", spn->length, GALLOP_SPAN_MIN, GALLOP_SPAN_MAX, "m") < 0) return -1;
    if (mk_number(c, sg, path, "elevation", MK_OPTIONAL, MK_ANY, &spn->elevation) < 0) return -1;
    if (mk_range(c, sg, path, "elevation", spn->elevation, -spn->length, spn->length, "m (steeper than 45 deg)") < 0)
      return -1;
    if (mk_int(c, sg, path, "elements", s->nelem ? MK_OPTIONAL : MK_REQUIRED, 2, &s->nelem) < 0) return -1;
    if (mk_int(c, sg, path, "aero_elements", MK_OPTIONAL, 1, &s->naero) < 0) return -1;
    if (read_grading(c, sg, path, &s->grading_end, &s->grading_growth) < 0) return -1;
    if (s->grading_end > 0.0 && !(s->grading_end < spn->length / s->nelem)) {
      char key[96];
      const config_setting_t *gr = config_setting_get_member(sg, "grading");
      return mk_error(c, gr ? gr : config_setting_get_member(g, "grading"),
                      mk_keypath(key, sizeof key, gr ? path : "line", "grading.end_length"),
                      "must be shorter than the uniform spacing length/elements = %g m of span %d (got %g m)",
                      spn->length / s->nelem, k + 1, s->grading_end);
    }
    if (read_span_overrides(c, sg, path, m, s) < 0) return -1;
    spn->nelem = s->nelem;
    spn->mass = s->mass;
    spn->ice_diameter = s->ice_diameter;
    total += s->nelem;
  }
  if (total > GALLOP_ELEMENTS_MAX)
    return mk_error(c, ss, "line.spans", "%ld elements in all, more than %d", total, GALLOP_ELEMENTS_MAX);
  return 0;
}

/* insulator = { length; mass; diameter; drag; stiffness; } into ins, over
 * the defaults already in it (line.insulator for a suspension string). */
static int read_insulator(mk_ctx *c, const config_setting_t *ig, const char *path, line_insulator *ins,
                          int length_required)
{
  static const char *const keys[] = { "length", "mass", "diameter", "drag", "stiffness", NULL };
  char key[128];
  if (mk_check_keys(c, ig, path, keys) < 0) return -1;
  const config_setting_t *sl = config_setting_get_member(ig, "length");
  if (!sl && length_required)
    return mk_error(c, ig, mk_keypath(key, sizeof key, path, "length"), "missing (the string's length, m)");
  if (sl) {
    if (mk_number(c, ig, path, "length", MK_REQUIRED, MK_ANY, &ins->length) < 0) return -1;
    if (!(ins->length > 0.0))
      return mk_error(c, sl, mk_keypath(key, sizeof key, path, "length"),
                      "must be positive (got %g m); a conductor held at the tower itself is a "
                      "support of type \"post\"", ins->length);
  }
  if (mk_range(c, ig, path, "length", ins->length, 0.0, INSULATOR_LENGTH_MAX, "m") < 0) return -1;
  const char *names[4] = { "mass", "diameter", "drag", "stiffness" };
  double *vals[4] = { &ins->mass, &ins->diameter, &ins->cd, &ins->stiffness };
  const double hi[4] = { POINT_MASS_MAX, GALLOP_DIAMETER_MAX, CD_MAX, GALLOP_EA_MAX };
  const char *units[4] = { "kg", "m", "", "N/m" };
  for (int i = 0; i < 4; i++) {
    const config_setting_t *s = config_setting_get_member(ig, names[i]);
    if (!s) continue;
    if (mk_number(c, ig, path, names[i], MK_REQUIRED, MK_ANY, vals[i]) < 0) return -1;
    if (i == 3 ? !(*vals[i] > 0.0) : !(*vals[i] >= 0.0))
      return mk_error(c, s, mk_keypath(key, sizeof key, path, names[i]), "must be %s (got %g)",
                      i == 3 ? "positive" : "non-negative", *vals[i]);
    if (mk_range(c, ig, path, names[i], *vals[i], 0.0, hi[i], units[i]) < 0) return -1;
  }
  return 0;
}

/* kx, ky, kz (N/m) and cx, cy, cz (N s/m) of a support's tower. */
static int read_tower(mk_ctx *c, const config_setting_t *g, const char *path, line_support *s)
{
  static const char *const kn[3] = { "kx", "ky", "kz" }, *const cn[3] = { "cx", "cy", "cz" };
  char key[128];
  for (int a = 0; a < 3; a++) {
    const config_setting_t *sk = config_setting_get_member(g, kn[a]);
    const config_setting_t *sc = config_setting_get_member(g, cn[a]);
    s->flexible[a] = sk != NULL;
    if (sk) {
      if (mk_number(c, g, path, kn[a], MK_REQUIRED, MK_ANY, &s->k[a]) < 0) return -1;
      if (!(s->k[a] > 0.0))
        return mk_error(c, sk, mk_keypath(key, sizeof key, path, kn[a]),
                        "must be positive (got %g N/m); omit it for a rigid tower", s->k[a]);
      if (mk_range(c, g, path, kn[a], s->k[a], 0.0, TOWER_K_MAX, "N/m") < 0) return -1;
    }
    if (sc) {
      if (!sk)
        return mk_error(c, sc, mk_keypath(key, sizeof key, path, cn[a]),
                        "a damper needs the tower's stiffness %s along the same axis", kn[a]);
      if (mk_number(c, g, path, cn[a], MK_REQUIRED, MK_ANY, &s->c[a]) < 0) return -1;
      if (!(s->c[a] >= 0.0))
        return mk_error(c, sc, mk_keypath(key, sizeof key, path, cn[a]), "must be non-negative (got %g N s/m)",
                        s->c[a]);
      if (mk_range(c, g, path, cn[a], s->c[a], 0.0, TOWER_C_MAX, "N s/m") < 0) return -1;
    }
  }
  return 0;
}

/* One support's type and ends; dead-ends only at the ends of the section. */
static int read_support_type(mk_ctx *c, const config_setting_t *g, const char *path, int j, int nsup,
                             line_support *s)
{
  char key[128];
  const char *type = NULL;
  if (mk_string(c, g, path, "type", MK_REQUIRED, &type) < 0) return -1;
  const config_setting_t *st = config_setting_get_member(g, "type");
  if (!strcmp(type, "dead-end")) s->type = LINE_DEAD_END;
  else if (!strcmp(type, "suspension")) s->type = LINE_SUSPENSION;
  else if (!strcmp(type, "post")) s->type = LINE_POST;
  else
    return mk_error(c, st, mk_keypath(key, sizeof key, path, "type"),
                    "must be \"dead-end\", \"suspension\" or \"post\" (got \"%s\")", type);
  const int end = j == 0 || j == nsup - 1;
  if (s->type == LINE_DEAD_END && !end)
    return mk_error(c, st, mk_keypath(key, sizeof key, path, "type"),
                    "a dead-end can only be the first or the last support: a section runs between two "
                    "dead-ends (split the line into two sections at a strain tower)");
  if (s->type != LINE_DEAD_END && end)
    return mk_error(c, st, mk_keypath(key, sizeof key, path, "type"),
                    "the %s support must be a dead-end: a %s cannot hold a span's tension, only its "
                    "neighbours do", j == 0 ? "first" : "last", type);
  const config_setting_t *se = config_setting_get_member(g, "ends");
  if (se && s->type == LINE_SUSPENSION)
    return mk_error(c, se, mk_keypath(key, sizeof key, path, "ends"),
                    "belongs to a dead-end or a post: a suspension string is a pinned link, the conductor's "
                    "rotations are free at its clamp");
  const char *ends = NULL;
  if (mk_string(c, g, path, "ends", MK_OPTIONAL, &ends) < 0) return -1;
  s->clamped = 0;
  if (ends && strcmp(ends, "clamped") && strcmp(ends, "pinned"))
    return mk_error(c, se, mk_keypath(key, sizeof key, path, "ends"),
                    "must be \"clamped\" or \"pinned\" (got \"%s\")", ends);
  return ends && !strcmp(ends, "clamped") ? 1 : ends ? 0 : 2;   /* 2: not given */
}

static int read_supports(mk_ctx *c, const config_setting_t *g, gallop_model *m, line_spec *sp)
{
  static const char *const keys[] = { "type", "insulator", "ends", "kx", "ky", "kz", "cx", "cy", "cz", NULL };
  gallop_line *L = m->line;
  const config_setting_t *ss;
  const int n = group_list(c, g, "supports", "supports = ( { type = \"dead-end\"; }, ... ), one more than spans", &ss);
  if (n < 0) return -1;
  if (n != L->nspans + 1)
    return mk_error(c, ss, "line.supports", "a section of %d span%s needs %d supports, one at each end of "
                    "every span (got %d)", L->nspans, L->nspans == 1 ? "" : "s", L->nspans + 1, n);
  L->nsupports = n;
  L->sup = calloc((size_t)n, sizeof *L->sup);
  L->ins = calloc((size_t)n, sizeof *L->ins);
  sp->sup_g = calloc((size_t)n, sizeof *sp->sup_g);
  sp->ins_g = calloc((size_t)n, sizeof *sp->ins_g);
  if (!L->sup || !L->ins || !sp->sup_g || !sp->ins_g) return mk_error(c, ss, "line.supports", "out of memory");
  line_insulator def = { .stiffness = LINE_INSULATOR_STIFFNESS, .cd = 1.2 };
  const config_setting_t *dg = subgroup(c, g, "line", "insulator");
  if (c->failed || (dg && read_insulator(c, dg, "line.insulator", &def, 0) < 0)) return -1;
  for (int j = 0; j < n; j++) {
    const config_setting_t *sg = config_setting_get_elem(ss, (unsigned)j);
    char path[64], ipath[80];
    snprintf(path, sizeof path, "line.supports[%d]", j);
    snprintf(ipath, sizeof ipath, "%s.insulator", path);
    line_support *s = L->sup + j;
    sp->sup_g[j] = sg;
    s->insulator = -1;
    if (mk_check_keys(c, sg, path, keys) < 0) return -1;
    const int ends = read_support_type(c, sg, path, j, n, s);
    if (ends < 0) return -1;
    if (read_tower(c, sg, path, s) < 0) return -1;
    const config_setting_t *ig = subgroup(c, sg, path, "insulator");
    if (c->failed) return -1;
    if (ig && s->type == LINE_POST)
      return mk_error(c, ig, ipath, "a post support holds the conductor at the tower: it has no string");
    if (s->type == LINE_SUSPENSION && !ig && !dg)
      return mk_error(c, sg, ipath, "missing: a suspension support needs its string (here, or a default "
                      "line.insulator = { length = ..; mass = ..; })");
    if (s->type == LINE_SUSPENSION || ig) {
      line_insulator *ins = L->ins + L->ninsulators;
      if (s->type == LINE_SUSPENSION) *ins = def;
      else *ins = (line_insulator){ .stiffness = LINE_INSULATOR_STIFFNESS, .cd = 1.2 };
      if (ig && read_insulator(c, ig, ipath, ins, s->type != LINE_SUSPENSION || !dg) < 0) return -1;
      if (s->type == LINE_SUSPENSION && !(ins->length > 0.0))
        return mk_error(c, ig ? ig : dg, ipath, "missing length (m)");
      ins->support = j;
      sp->ins_g[j] = ig ? ig : dg;
      s->insulator = L->ninsulators++;
    }
    /* a dead-end clamps the conductor unless it hangs from a strain string;
     * a post leaves the conductor's rotations free unless told otherwise */
    s->clamped = ends == 2 ? (s->type == LINE_DEAD_END && s->insulator < 0) : ends;
    int flex = s->flexible[0] || s->flexible[1] || s->flexible[2];
    if (flex && s->insulator >= 0 && !(L->ins[s->insulator].mass > 0.0))
      return mk_error(c, sp->ins_g[j], ipath, "a flexible tower needs mass at its attachment point: give the "
                      "string a mass > 0 (a third of it moves with the tower)");
  }
  return 0;
}

/* One attachment: type, place, mass and, for a pendulum, its arm. */
static int read_attachment(mk_ctx *c, const config_setting_t *g, const char *path, const gallop_line *L,
                           line_attachment *a)
{
  static const char *const keys[] = { "type", "span", "at", "mass", "arm", "angle", "rotary_inertia",
                                      "drag_area", NULL };
  char key[128];
  if (mk_check_keys(c, g, path, keys) < 0) return -1;
  const char *type = NULL;
  if (mk_string(c, g, path, "type", MK_REQUIRED, &type) < 0) return -1;
  if (!strcmp(type, "mass")) a->type = LINE_ATTACH_MASS;
  else if (!strcmp(type, "pendulum")) a->type = LINE_ATTACH_PENDULUM;
  else
    return mk_error(c, config_setting_get_member(g, "type"), mk_keypath(key, sizeof key, path, "type"),
                    "must be \"mass\" (a spacer or marker) or \"pendulum\" (a mass on an arm) (got \"%s\")", type);
  int span = 0;
  if (mk_int(c, g, path, "span", MK_REQUIRED, 1, &span) < 0) return -1;
  if (span > L->nspans)
    return mk_error(c, config_setting_get_member(g, "span"), mk_keypath(key, sizeof key, path, "span"),
                    "the section has spans 1..%d (got %d)", L->nspans, span);
  a->span = span - 1;
  if (mk_number(c, g, path, "at", MK_REQUIRED, MK_ANY, &a->at) < 0) return -1;
  const double len = L->span[a->span].length;
  if (!(a->at > 0.0 && a->at < len))
    return mk_error(c, config_setting_get_member(g, "at"), mk_keypath(key, sizeof key, path, "at"),
                    "outside its span: the horizontal distance from the span's near support must lie "
                    "strictly between 0 and its length %g m (got %g m)", len, a->at);
  if (mk_number(c, g, path, "mass", MK_REQUIRED, MK_ANY, &a->mass) < 0) return -1;
  if (!(a->mass > 0.0))
    return mk_error(c, config_setting_get_member(g, "mass"), mk_keypath(key, sizeof key, path, "mass"),
                    "must be positive (got %g kg)", a->mass);
  if (mk_range(c, g, path, "mass", a->mass, 0.0, POINT_MASS_MAX, "kg") < 0) return -1;
  if (mk_number(c, g, path, "drag_area", MK_OPTIONAL, MK_NONNEG, &a->drag_area) < 0) return -1;
  if (mk_range(c, g, path, "drag_area", a->drag_area, 0.0, DRAG_AREA_MAX, "m^2") < 0) return -1;
  const char *pend[] = { "arm", "angle", "rotary_inertia" };
  if (a->type == LINE_ATTACH_MASS) {
    for (int i = 0; i < 3; i++) {
      const config_setting_t *s = config_setting_get_member(g, pend[i]);
      if (s)
        return mk_error(c, s, mk_keypath(key, sizeof key, path, pend[i]),
                        "belongs to a pendulum (type = \"pendulum\"): a plain mass sits on the conductor's axis");
    }
    return 0;
  }
  if (mk_number(c, g, path, "arm", MK_REQUIRED, MK_POSITIVE, &a->arm) < 0) return -1;
  if (mk_range(c, g, path, "arm", a->arm, 0.0, ARM_MAX, "m") < 0) return -1;
  if (mk_number(c, g, path, "angle", MK_OPTIONAL, MK_ANY, &a->angle) < 0) return -1;
  if (mk_range(c, g, path, "angle", a->angle, -GALLOP_ANGLE_MAX, GALLOP_ANGLE_MAX, "deg") < 0) return -1;
  a->inertia = LINE_PENDULUM_INERTIA_FRACTION * a->mass * a->arm * a->arm;
  if (mk_number(c, g, path, "rotary_inertia", MK_OPTIONAL, MK_POSITIVE, &a->inertia) < 0) return -1;
  return mk_range(c, g, path, "rotary_inertia", a->inertia, 0.0, GALLOP_ROTARY_MAX * 100.0, "kg m^2") < 0 ? -1 : 0;
}

static int read_attachments(mk_ctx *c, const config_setting_t *g, gallop_model *m, line_spec *sp)
{
  gallop_line *L = m->line;
  const config_setting_t *as = config_setting_get_member(g, "attachments");
  if (!as) return 0;
  const int n = group_list(c, g, "attachments", "", &as);
  if (n < 0) return -1;
  L->att = calloc((size_t)(n > 0 ? n : 1), sizeof *L->att);
  sp->att_g = calloc((size_t)(n > 0 ? n : 1), sizeof *sp->att_g);
  if (!L->att || !sp->att_g) return mk_error(c, as, "line.attachments", "out of memory");
  for (int i = 0; i < n; i++) {
    char path[64];
    snprintf(path, sizeof path, "line.attachments[%d]", i);
    sp->att_g[i] = config_setting_get_elem(as, (unsigned)i);
    if (read_attachment(c, sp->att_g[i], path, L, L->att + i) < 0) return -1;
    L->nattach = i + 1;
  }
  return 0;
}

static void spec_free(line_spec *sp)
{
  free(sp->span);
  free(sp->sup_g);
  free(sp->ins_g);
  free(sp->att_g);
}

int model_read_line(mk_ctx *c, const config_setting_t *root, gallop_model *m)
{
  static const char *const keys[] = { "horizontal_tension", "sag", "elements", "aero_elements", "grading",
                                      "report_span", "ground", "insulator", "spans", "supports",
                                      "attachments", NULL };
  const config_setting_t *g = config_setting_get_member(root, "line");
  if (config_setting_type(g) != CONFIG_TYPE_GROUP)
    return mk_error(c, g, "line", "must be a group { spans = (..); supports = (..); ... } (got %s)",
                    mk_type_name(g));
  if (mk_check_keys(c, g, "line", keys) < 0) return -1;
  const double *gv = m->gravity;
  if (gv[0] != 0.0 || gv[1] != 0.0 || !(gv[2] < 0.0))
    return mk_error(c, config_setting_get_member(root, "gravity"), "gravity",
                    "a line section hangs under gravity along -z (got [%g, %g, %g])", gv[0], gv[1], gv[2]);
  if (!(m->mass > 0.0))
    return mk_error(c, g, "section.mass", "a line section needs the conductor's weight: section.mass must be > 0");
  m->line = calloc(1, sizeof *m->line);
  if (!m->line) return mk_error(c, g, "line", "out of memory");
  line_spec sp = { .g = g, .lg = root };
  line_span_spec def = { 0 };
  int rc = read_line_top(c, g, m, &sp, &def);
  if (!rc) rc = read_spans(c, g, m, &sp, &def);
  if (!rc && m->line->sag_span >= m->line->nspans)
    rc = mk_error(c, config_setting_get_member(config_setting_get_member(g, "sag"), "span"), "line.sag.span",
                  "the section has spans 1..%d (got %d)", m->line->nspans, m->line->sag_span + 1);
  if (!rc && m->line->report_span >= m->line->nspans)
    rc = mk_error(c, config_setting_get_member(g, "report_span"), "line.report_span",
                  "the section has spans 1..%d (got %d)", m->line->nspans, m->line->report_span + 1);
  if (!rc && m->line->report_span < 0) m->line->report_span = (m->line->nspans - 1) / 2;
  if (!rc) rc = read_supports(c, g, m, &sp);
  if (!rc) rc = read_attachments(c, g, m, &sp);
  if (!rc) rc = model_line_mesh(c, m, &sp);
  spec_free(&sp);
  return rc < 0 || c->failed ? -1 : 0;
}

void model_line_free(gallop_line *l)
{
  if (!l) return;
  free(l->span);
  free(l->sup);
  free(l->ins);
  free(l->att);
  free(l);
}

/* ---- the spans of any model (model.h) ----------------------------------- */

int model_span_count(const gallop_model *m)
{
  return m->line ? m->line->nspans : m->is_cable ? 1 : 0;
}

int model_span_nodes(const gallop_model *m, int k, int *first, int *last)
{
  if (k < 0 || k >= model_span_count(m)) return -1;
  if (m->line) {
    *first = m->line->span[k].first_node;
    *last = *first + m->line->span[k].nelem;
  } else {
    *first = 0;
    *last = m->nnodes - 1;
  }
  return 0;
}

int model_report_span(const gallop_model *m)
{
  return m->line ? m->line->report_span : 0;
}

int model_conductor_nodes(const gallop_model *m)
{
  return m->line ? m->line->nconductor : m->nnodes;
}
