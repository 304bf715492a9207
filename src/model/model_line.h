/*
 * model_line.h -- the `line` group of a model file: a line section of
 * several spans on suspension insulator strings between two dead-ends, with
 * flexible towers and concentrated attachments (internal to src/model; the
 * keys are documented in docs/model-format.md, "line").
 *
 * The reader validates every key before anything is built (FILE:LINE: key
 * messages, model_keys.h), finds the stringing state (the conductor strung
 * at the horizontal tension H with the suspension strings plumb, or with the
 * sag of one named span) and meshes the spans one by one on it
 * (model_line_mesh.c).  The aerodynamic elements and the spans' aero
 * overrides follow once the model's own `aero` group is read
 * (model_line_aero.c).
 */
#ifndef GALLOP_MODEL_LINE_H
#define GALLOP_MODEL_LINE_H

#include <libconfig.h>

#include "model/model.h"
#include "model/model_keys.h"

/* Default axial stiffness of an insulator string, N/m (a long-rod string of
 * a few metres; docs/model-format.md). */
#define LINE_INSULATOR_STIFFNESS 1e7
/* Default own rotary inertia of a pendulum's weight, as a fraction of
 * mass * arm^2 (a weight whose radius of gyration is a tenth of its arm). */
#define LINE_PENDULUM_INERTIA_FRACTION 0.01

/* What the reader keeps of each span, support and attachment until the
 * mesh is built: the settings (for messages) and the values read. */
typedef struct {
  const config_setting_t *g;
  int nelem, naero;             /* naero 0: the default nelem/2 */
  double grading_end, grading_growth;
  double mass;                  /* kg/m, the span's conductor            */
  double ecc;                   /* m                                     */
  double ice_angle;             /* degrees                               */
  int has_mass, has_ecc, has_angle;
  double ice_diameter;          /* m: from the span's ice.thickness, or 0 */
} line_span_spec;

typedef struct {
  const config_setting_t *g, *lg;          /* the line group and its parent */
  const config_setting_t *H_set;           /* what fixed H (for messages)   */
  const config_setting_t **sup_g, **ins_g, **att_g;
  line_span_spec *span;
  double sag_value;             /* m, when line.sag was given            */
} line_spec;

/* line = { .. }: read, validate and mesh.  Needs section, gravity, wind
 * and ice read.  -1 with the message in c. */
int model_read_line(mk_ctx *c, const config_setting_t *root, gallop_model *m);

/* The geometry of model_read_line (model_line_mesh.c): the stringing state
 * and the mesh from the specs.  -1 with the message in c. */
int model_line_mesh(mk_ctx *c, gallop_model *m, const line_spec *sp);

/* The aerodynamic elements of each span and the spans' aero overrides, once
 * the model's aero group g has been read (model_line_aero.c). */
int model_line_aero(mk_ctx *c, const config_setting_t *root, const config_setting_t *g, gallop_model *m);

/* After the frames: the spans' ice angles turn their nodes' ice axes. */
int model_line_finish(mk_ctx *c, const config_setting_t *root, gallop_model *m);

void model_line_free(gallop_line *l);

#endif
