/*
 * model_ice_read.h -- the reader of ice = { ... } and section.diameter
 * (internal to src/model; model_ice.h has the geometry and the record).
 */
#ifndef GALLOP_MODEL_ICE_READ_H
#define GALLOP_MODEL_ICE_READ_H

#include <libconfig.h>

#include "model/model.h"
#include "model/model_keys.h"

/* ice = { eccentricity; angle; thickness | max_thickness; shape; density;
 * mass; } and section.diameter, after the section (section.mass) and
 * before the geometry: with a thickness it adds the ice's mass to m->mass
 * (the catenary then carries it) and sets m->ice_e unless ice.eccentricity
 * is given.  `ice` is the group or NULL.  0, or -1 with the message. */
int model_read_ice(mk_ctx *c, const config_setting_t *root, const config_setting_t *ice, gallop_model *m);

/* The ice as ice of the group `ice` at `path` ("ice", or a span's
 * "line.spans[k].ice"): thickness or max_thickness, shape, density or
 * mass on a bare conductor of diameter d (m, 0: not given) and `bare` kg/m,
 * into I's shape, geom, density, mass, mass_given and the derived
 * eccentricity, the weight's offset e = m_ice c / (bare + m_ice) (the bare
 * conductor's own centroid is on its axis).  Without a thickness I's shape
 * stays ICE_SHAPE_NONE (and the mass that of ice.mass, or 0).  0, or -1
 * with the message. */
int model_ice_as_ice(mk_ctx *c, const config_setting_t *ice, const char *path, double d, double bare,
                     gallop_ice *I);

/* The aerodynamic diameter when aero.diameter is absent: the iced width of
 * the shape, else section.diameter; 0 when neither says. */
double model_ice_aero_diameter(const gallop_model *m);

#endif
