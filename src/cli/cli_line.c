/*
 * cli_line.c -- the summary lines of a line section (cli_line.h).
 */
#include "cli_line.h"

#include <math.h>
#include <stdlib.h>

#include "analysis/post/cable_measures.h"
#include "core/so3.h"
#include "model/cable_theory.h"

double cli_line_total_mass(const gallop_model *m)
{
  double mass = 0.0;
  for (int e = 0; e < m->nelem; e++) {
    const double *a = m->X + 3 * m->elem[2 * e], *b = m->X + 3 * m->elem[2 * e + 1];
    const double d[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    mass += (m->elem_mass ? m->elem_mass[e] : m->mass) * vec3_norm(d);
  }
  if (!m->line) return mass;
  for (int i = 0; i < m->line->ninsulators; i++) mass += m->line->ins[i].mass;
  for (int a = 0; a < m->line->nattach; a++) mass += m->line->att[a].mass;
  return mass;
}

static const char *support_type(int t)
{
  return t == LINE_DEAD_END ? "dead-end" : t == LINE_SUSPENSION ? "suspension" : "post";
}

static void check_spans(FILE *f, const gallop_model *m)
{
  const gallop_line *L = m->line;
  const double g = vec3_norm(m->gravity);
  double s1 = 0.0, s3 = 0.0;
  for (int k = 0; k < L->nspans; k++) {
    const line_span *sp = L->span + k;
    const double l = sp->chord[0], w = sp->mass * g;
    s1 += sp->length, s3 += sp->length * sp->length * sp->length;
    fprintf(f, "span%d_length = %.6g m\n", k + 1, sp->length);
    fprintf(f, "span%d_elevation = %.6g m\n", k + 1, sp->elevation);
    fprintf(f, "span%d_elements = %d (aerodynamic %d, grading ratio %.6g)\n", k + 1, sp->nelem, sp->naero,
            sp->grading_ratio);
    fprintf(f, "span%d_mass = %.6g kg/m\n", k + 1, sp->mass);
    /* the span's own ice (line.spans[k].ice) or the model's */
    const double e = m->elem_ecc ? m->elem_ecc[sp->first_elem] : m->ice_e;
    const int set = m->aero_set_of && sp->naero > 0 ? m->aero_set_of[sp->first_aero] : -1;
    fprintf(f, "span%d_ice_eccentricity = %.6g m\n", k + 1, e);
    fprintf(f, "span%d_aero_diameter = %.6g m\n", k + 1, set >= 0 ? m->aero_sets[set].D : m->D);
    fprintf(f, "span%d_sag = %.6f m (stringing state, below the chord between the clamps)\n", k + 1, sp->sag);
    fprintf(f, "span%d_sag_ratio = 1/%.4g\n", k + 1, l / sp->sag);
    fprintf(f, "span%d_horizontal_tension = %.6g N\n", k + 1, L->H);
    fprintf(f, "span%d_unstretched_length = %.6f m\n", k + 1, sp->unstretched);
    fprintf(f, "span%d_irvine_lambda2 = %.6g\n", k + 1, irvine_lambda2(l, w, L->H, m->EA));
  }
  fprintf(f, "ruling_span = %.6g m (sqrt(sum l^3 / sum l), level spans)\n", sqrt(s3 / s1));
}

static void check_supports(FILE *f, const gallop_system *s)
{
  const gallop_model *m = s->model;
  const gallop_line *L = m->line;
  for (int j = 0; j < L->nsupports; j++) {
    const line_support *sp = L->sup + j;
    const int n = j + 1;
    fprintf(f, "support%d_type = %s%s\n", n, support_type(sp->type),
            sp->type != LINE_SUSPENSION ? (sp->clamped ? " (clamped)" : " (pinned)") : "");
    fprintf(f, "support%d_attachment = %.6g %.6g %.6g m\n", n, sp->attach[0], sp->attach[1], sp->attach[2]);
    fprintf(f, "support%d_node = %d (clamp node %d)\n", n, sp->tower_node, sp->clamp_node);
    if (sp->insulator >= 0) {
      const line_insulator *ins = L->ins + sp->insulator;
      const double *a = m->X + 3 * ins->top, *b = m->X + 3 * ins->bottom;
      const double tr = atan2(b[1] - a[1], a[2] - b[2]) * 180.0 / M_PI;
      const double lo = atan2(b[0] - a[0], a[2] - b[2]) * 180.0 / M_PI;
      fprintf(f, "support%d_insulator = %.6g m, %.6g kg, %.6g N/m axial, drag %.6g x %.6g m\n", n, ins->length,
              ins->mass, ins->stiffness, ins->cd, ins->diameter);
      fprintf(f, "support%d_insulator_swing_transverse = %.6f deg (stringing state)\n", n, tr);
      fprintf(f, "support%d_insulator_swing_longitudinal = %.6f deg (stringing state)\n", n, lo);
    }
    if (sp->flexible[0] || sp->flexible[1] || sp->flexible[2]) {
      static const char ax[3] = { 'x', 'y', 'z' };
      fprintf(f, "support%d_tower =", n);
      for (int k = 0; k < 3; k++)
        if (sp->flexible[k]) fprintf(f, " k%c %.6g N/m c%c %.6g N s/m;", ax[k], sp->k[k], ax[k], sp->c[k]);
      fprintf(f, " preload %.6g %.6g %.6g N\n", sp->preload[0], sp->preload[1], sp->preload[2]);
    } else fprintf(f, "support%d_tower = rigid\n", n);
  }
  for (int a = 0; a < L->nattach; a++) {
    const line_attachment *at = L->att + a;
    fprintf(f, "attachment%d = %s of %.6g kg on span %d at %.6g m (node %d, x = %.6g m)", a + 1,
            at->type == LINE_ATTACH_PENDULUM ? "pendulum" : "mass", at->mass, at->span + 1, at->at, at->node,
            m->X[3 * at->node]);
    if (at->type == LINE_ATTACH_PENDULUM)
      fprintf(f, ", arm %.6g m at %.6g deg, own inertia %.6g kg m^2", at->arm, at->angle, at->inertia);
    fprintf(f, "\n");
  }
}

void cli_line_check_print(FILE *f, const gallop_system *s)
{
  const gallop_model *m = s->model;
  const gallop_line *L = m->line;
  if (!L) return;
  fprintf(f, "line_spans = %d\n", L->nspans);
  fprintf(f, "line_supports = %d\n", L->nsupports);
  fprintf(f, "line_insulators = %d\n", L->ninsulators);
  fprintf(f, "line_attachments = %d\n", L->nattach);
  fprintf(f, "report_span = %d\n", L->report_span + 1);
  fprintf(f, "horizontal_tension = %.6g N (stringing state: still air, strings plumb%s)\n", L->H,
          L->sag_span >= 0 ? ", from the sag given" : "");
  fprintf(f, "dae_pendulum_states = %d\n", s->nw);
  check_spans(f, m);
  check_supports(f, s);
  if (L->has_ground) {
    double zmin = INFINITY;
    for (int i = 0; i < L->nconductor; i++) zmin = fmin(zmin, m->X[3 * i + 2]);
    fprintf(f, "ground_clearance = %.6g m (lowest conductor point of the stringing state)\n", zmin - L->ground);
  }
}

void cli_line_static_print(FILE *f, gallop_system *s, const double *q, const reactions *rx, const double *R)
{
  const gallop_model *m = s->model;
  const gallop_line *L = m->line;
  if (!L) return;
  double *N = malloc((size_t)m->nelem * sizeof *N);
  if (!N) return;
  system_axial_forces(s, q, N);
  for (int k = 0; k < L->nspans; k++) {
    fprintf(f, "span%d_sag = %.6f m\n", k + 1, cable_span_sag(s, q, k));
    fprintf(f, "span%d_horizontal_tension = %.6f N\n", k + 1, cable_span_horizontal_tension(s, q, N, k));
    const int mid = cable_span_station_node(m, k, 0.5);
    fprintf(f, "span%d_midspan_swing = %.6f deg\n", k + 1, cable_swing_deg(s, q, mid));
  }
  free(N);
  for (int j = 0; j < L->nsupports; j++) {
    double tr, lo, c[3];
    if (!cable_insulator_swing_deg(s, q, j, &tr, &lo)) {
      fprintf(f, "support%d_insulator_swing_transverse = %.6f deg\n", j + 1, tr);
      fprintf(f, "support%d_insulator_swing_longitudinal = %.6f deg\n", j + 1, lo);
    }
    reactions_components(rx, R + 6 * j, c);
    fprintf(f, "support%d_transverse = %.9g N\n", j + 1, c[1]);
    fprintf(f, "support%d_longitudinal = %.9g N\n", j + 1, c[2]);
  }
}
