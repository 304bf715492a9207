/*
 * model_line_aero.c -- the aerodynamic elements of a line section, span by
 * span, the spans' aero overrides (an iced span beside bare ones), and the
 * spans' ice angles (model_line.h).
 *
 * A three-node aerodynamic element never crosses a support: each span has
 * its own (line.spans[k].aero_elements, default half its beam elements),
 * laid along its beam elements as the cable generator lays them.
 */
#include "model/model_line.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/mesh_frames.h"
#include "model/mesh_grading.h"
#include "model/model_geometry.h"

static const config_setting_t *span_setting(const config_setting_t *root, int k, const char *name)
{
  const config_setting_t *line = config_setting_get_member(root, "line");
  const config_setting_t *spans = line ? config_setting_get_member(line, "spans") : NULL;
  const config_setting_t *g = spans ? config_setting_get_elem(spans, (unsigned)k) : NULL;
  return g && name ? config_setting_get_member(g, name) : g;
}

/* spans[k].aero = { density; diameter; table; moment; } over the model's. */
/* The span's aero group ag (or NULL: the model's aero with the span's iced
 * width D). */
static int read_span_aero(mk_ctx *c, const config_setting_t *ag, int k, gallop_model *m, double D,
                          gallop_aero_set *set)
{
  static const char *const keys[] = { "density", "diameter", "table", "moment", NULL };
  char path[64];
  snprintf(path, sizeof path, "line.spans[%d].aero", k);
  *set = (gallop_aero_set){ m->rho, D, m->aero_moment, NULL, NULL };
  if (!ag) return 0;
  if (config_setting_type(ag) != CONFIG_TYPE_GROUP)
    return mk_error(c, ag, path, "must be a group { diameter = ..; table = \"..\"; } (got %s)", mk_type_name(ag));
  if (mk_check_keys(c, ag, path, keys) < 0) return -1;
  if (mk_number(c, ag, path, "density", MK_OPTIONAL, MK_POSITIVE, &set->rho) < 0) return -1;
  if (mk_range(c, ag, path, "density", set->rho, 0.0, GALLOP_DENSITY_MAX, "kg/m^3") < 0) return -1;
  if (mk_number(c, ag, path, "diameter", MK_OPTIONAL, MK_POSITIVE, &set->D) < 0) return -1;
  if (mk_range(c, ag, path, "diameter", set->D, 0.0, GALLOP_DIAMETER_MAX, "m") < 0) return -1;
  if (mk_bool(c, ag, path, "moment", MK_OPTIONAL, &set->moment) < 0) return -1;
  const char *table = NULL;
  if (mk_string(c, ag, path, "table", MK_OPTIONAL, &table) < 0) return -1;
  char key[96];
  snprintf(key, sizeof key, "%s.table", path);
  if (table && model_aero_table_load(c, config_setting_get_member(ag, "table"), key, m->path, table,
                                     &set->table_path, &set->table) < 0)
    return -1;
  return 0;
}

int model_line_aero(mk_ctx *c, const config_setting_t *root, const config_setting_t *g, gallop_model *m)
{
  gallop_line *L = m->line;
  int na_total = 0;
  for (int k = 0; k < L->nspans; k++) {
    line_span *spn = L->span + k;
    const int na = spn->naero > 0 ? spn->naero : spn->nelem / 2;
    if (na < 1 || na > spn->nelem / 2 || spn->nelem % (2 * na) != 0) {
      const config_setting_t *se = span_setting(root, k, "aero_elements");
      char key[64];
      snprintf(key, sizeof key, se ? "line.spans[%d].aero_elements" : "line.spans[%d].elements", k);
      return mk_error(c, se ? se : span_setting(root, k, NULL), key,
                      "the mesh of span %d does not fit: %d three-node aerodynamic elements%s need a "
                      "multiple of %d beam elements, but the span has %d", k + 1, na,
                      spn->naero > 0 ? "" : " (the default, elements/2)", 2 * na, spn->nelem);
    }
    spn->naero = na;
    spn->first_aero = na_total;
    na_total += na;
  }
  m->naero = na_total;
  const size_t nal = (size_t)(na_total > 0 ? na_total : 1);
  m->aero_elem = malloc(3 * nal * sizeof *m->aero_elem);
  m->aero_set_of = malloc(nal * sizeof *m->aero_set_of);
  m->aero_sets = calloc((size_t)(L->nspans > 0 ? L->nspans : 1), sizeof *m->aero_sets);
  if (!m->aero_elem || !m->aero_set_of || !m->aero_sets) return mk_error(c, g, "aero", "out of memory");
  for (int k = 0; k < L->nspans; k++) {
    const line_span *spn = L->span + k;
    const int s = spn->nelem / (2 * spn->naero), f = spn->first_node;
    const config_setting_t *ag = span_setting(root, k, "aero");
    int set = -1;
    if (ag || spn->ice_diameter > 0.0) {   /* its own aero, or its own ice's width */
      set = m->naero_sets++;
      const double D = spn->ice_diameter > 0.0 ? spn->ice_diameter : m->D;
      if (read_span_aero(c, ag, k, m, D, m->aero_sets + set) < 0) return -1;
    }
    for (int j = 0; j < spn->naero; j++) {
      const int e = spn->first_aero + j;
      m->aero_elem[3 * e] = f + 2 * s * j;
      m->aero_elem[3 * e + 1] = f + 2 * s * j + s;
      m->aero_elem[3 * e + 2] = f + 2 * s * (j + 1);
      m->aero_set_of[e] = set;
    }
  }
  const int bad = mesh_aero_halves_check(m);
  if (bad >= 0)
    return mk_error(c, g, "aero", "aerodynamic element %d has halves that differ by more than a factor 3 "
                    "(graded mesh, or a node moved onto an attachment): use more aerodynamic elements or a "
                    "milder grading", bad);
  return 0;
}

int model_line_finish(mk_ctx *c, const config_setting_t *root, gallop_model *m)
{
  const gallop_line *L = m->line;
  for (int k = 0; k < L->nspans; k++) {
    const config_setting_t *ice = span_setting(root, k, "ice");
    const config_setting_t *sa = ice ? config_setting_get_member(ice, "angle") : NULL;
    double angle = m->ice_angle;
    if (!sa || mk_as_number(c, sa, "angle", &angle) < 0 || angle == m->ice_angle) continue;
    /* the span's own nodes (not the clamps it shares) turn by the difference,
     * as onset_set_ice_angle turns them all */
    const line_span *spn = L->span + k;
    const int i0 = spn->first_node + (k > 0), i1 = spn->first_node + spn->nelem - (k < L->nspans - 1);
    for (int i = i0; i <= i1; i++) {
      double r[3];
      if (!mesh_ice_axis(m->T0 + 3 * i, m->A0 + 3 * i, angle - m->ice_angle, r))
        memcpy(m->A0 + 3 * i, r, sizeof r);
    }
  }
  return c->failed ? -1 : 0;
}
