/*
 * model_ice.c -- ice = { ... } read as ice: the geometry of the three
 * shapes (uniform radial, crescent, D) on a circular conductor, and the
 * reader that derives the added mass, the weight eccentricity and the
 * aerodynamic diameter from a thickness, a shape and a density
 * (model_ice.h; formulas and sources in docs/theory.md, "Ice: thickness,
 * shape and what they imply").
 *
 * Every shape is described by its radial-equivalent thickness t, the
 * thickness of the uniform layer of the same area (the design codes' ice
 * thickness), so that one number gives the same ice mass whatever the
 * shape; ice.max_thickness gives the shape's largest thickness instead.
 */
#include "model/model_ice.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "model/model_ice_read.h"

static const char *const shape_names[] = { "none", "radial", "crescent", "D" };

ice_shape ice_shape_from_name(const char *name)
{
  for (int s = ICE_SHAPE_RADIAL; s <= ICE_SHAPE_D; s++)
    if (strcmp(name, shape_names[s]) == 0) return (ice_shape)s;
  return ICE_SHAPE_NONE;
}

const char *ice_shape_name(ice_shape s)
{
  return s >= ICE_SHAPE_NONE && s <= ICE_SHAPE_D ? shape_names[s] : "?";
}

/* The radial-equivalent thickness of an area A on diameter d: the root of
 * pi t (d + t) = A, written so that it does not cancel for small A. */
static double radial_equivalent(double d, double A)
{
  const double q = 4.0 * A / M_PI;
  return 0.5 * q / (d + sqrt(d * d + q));
}

int ice_geometry(ice_shape shape, double d, double t, int given_max, ice_geom *g, char *why,
                 size_t whylen)
{
  const double r = 0.5 * d;
  memset(g, 0, sizeof *g);
  switch (shape) {
  case ICE_SHAPE_RADIAL:           /* annulus d .. d + 2t */
    g->max_thickness = t;
    g->area = M_PI * t * (d + t);
    g->centroid = 0.0;
    g->width = d + 2.0 * t;
    break;
  case ICE_SHAPE_CRESCENT: {       /* outer circle d + tmax, centre offset tmax/2 */
    const double tmax = given_max ? t : 2.0 * t;
    const double Do = d + tmax, Ao = 0.25 * M_PI * Do * Do;
    g->max_thickness = tmax;
    g->area = 0.25 * M_PI * (Do * Do - d * d);
    g->centroid = Ao * 0.5 * tmax / g->area;   /* the hole is centred on the axis */
    g->width = Do;
    break;
  }
  case ICE_SHAPE_D: {              /* rectangle d x h on the ice side, minus the half disk */
    const double half_disk = 0.5 * M_PI * r * r;
    double h = given_max ? r + t : (M_PI * t * (d + t) + half_disk) / d;
    if (h < r) {
      /* the thinnest D fills only the two corners beside the conductor */
      const double amin = d * r - half_disk;
      snprintf(why, whylen,
               "a D shape on a %g m conductor needs a radial-equivalent thickness of at least %.3g m "
               "(the ice filling the corners beside the conductor, %.3g m^2): got %g m",
               d, radial_equivalent(d, amin), amin, t);
      return -1;
    }
    g->max_thickness = h - r;
    g->area = d * h - half_disk;
    /* first moments about the conductor axis: rectangle d h^2/2, half disk 2 r^3/3 */
    g->centroid = (0.5 * d * h * h - 2.0 * r * r * r / 3.0) / g->area;
    g->width = d;
    break;
  }
  default:
    snprintf(why, whylen, "unknown ice shape");
    return -1;
  }
  g->thickness = given_max ? radial_equivalent(d, g->area) : t;
  return 0;
}

/* ---------------------------------------------------------------------- */
/* The reader. */

/* section.diameter (optional): the bare conductor's diameter. */
static int read_conductor_diameter(mk_ctx *c, const config_setting_t *root, gallop_model *m)
{
  const config_setting_t *sec = config_setting_get_member(root, "section");
  if (!sec) return 0;
  if (mk_number(c, sec, "section", "diameter", MK_OPTIONAL, MK_POSITIVE, &m->ice.conductor_diameter) < 0)
    return -1;
  if (m->ice.conductor_diameter > GALLOP_DIAMETER_MAX)
    return mk_error(c, config_setting_get_member(sec, "diameter"), "section.diameter",
                    "%g m is absurd for a conductor: check units (m)", m->ice.conductor_diameter);
  return 0;
}

/* PATH.thickness or PATH.max_thickness, PATH.shape: the geometry on a
 * conductor of diameter d (0: not given). */
static int read_ice_geometry(mk_ctx *c, const config_setting_t *ice, const char *path, double d, gallop_ice *I)
{
  const config_setting_t *st = config_setting_get_member(ice, "thickness");
  const config_setting_t *sm = config_setting_get_member(ice, "max_thickness");
  const config_setting_t *ss = config_setting_get_member(ice, "shape");
  const config_setting_t *sd = config_setting_get_member(ice, "density");
  char key[128];
  if (st && sm)
    return mk_error(c, sm, mk_keypath(key, sizeof key, path, "max_thickness"),
                    "give either ice.thickness (radial-equivalent) or ice.max_thickness, not both");
  if (!st && !sm) {
    const config_setting_t *s = ss ? ss : sd;
    if (s)
      return mk_error(c, s, mk_keypath(key, sizeof key, path, ss ? "shape" : "density"),
                      "needs ice.thickness (radial-equivalent, m) or ice.max_thickness");
    return 0;
  }
  const char *name = st ? "thickness" : "max_thickness";
  double t = 0.0;
  if (mk_number(c, ice, path, name, MK_REQUIRED, MK_POSITIVE, &t) < 0) return -1;
  mk_keypath(key, sizeof key, path, name);
  if (t > GALLOP_ICE_THICKNESS_MAX)
    return mk_error(c, st ? st : sm, key, "%g m of ice is absurd: check units (m, not mm)", t);
  if (!(d > 0.0))
    return mk_error(c, st ? st : sm, key,
                    "needs section.diameter, the bare conductor's diameter (m), to derive the ice's area");
  const char *shape = "radial";
  if (mk_string(c, ice, path, "shape", MK_OPTIONAL, &shape) < 0) return -1;
  I->shape = ice_shape_from_name(shape);
  if (I->shape == ICE_SHAPE_NONE)
    return mk_error(c, ss, mk_keypath(key, sizeof key, path, "shape"),
                    "must be \"radial\", \"crescent\" or \"D\" (got \"%s\")", shape);
  char why[256];
  if (ice_geometry(I->shape, d, t, sm != NULL, &I->geom, why, sizeof why) < 0)
    return mk_error(c, st ? st : sm, key, "%s", why);
  return 0;
}

/* PATH.density or PATH.mass: the ice's mass per metre on a bare conductor
 * of `bare` kg/m. */
static int read_ice_mass(mk_ctx *c, const config_setting_t *ice, const char *path, double bare, gallop_ice *I)
{
  const config_setting_t *sd = config_setting_get_member(ice, "density");
  const config_setting_t *sm = config_setting_get_member(ice, "mass");
  char key[128];
  if (sd && sm)
    return mk_error(c, sm, mk_keypath(key, sizeof key, path, "mass"),
                    "give either ice.density or ice.mass (kg/m), not both");
  I->density = GALLOP_ICE_DENSITY_DEFAULT;
  if (mk_number(c, ice, path, "density", MK_OPTIONAL, MK_POSITIVE, &I->density) < 0) return -1;
  if (mk_range(c, ice, path, "density", I->density, GALLOP_ICE_DENSITY_MIN, GALLOP_ICE_DENSITY_MAX,
               "kg/m^3") < 0)
    return -1;
  I->mass = I->shape != ICE_SHAPE_NONE ? I->density * I->geom.area : 0.0;
  if (sm) {
    I->mass_given = 1;
    if (mk_number(c, ice, path, "mass", MK_REQUIRED, MK_NONNEG, &I->mass) < 0) return -1;
  }
  if (bare + I->mass > GALLOP_MASS_MAX)
    return mk_error(c, sm ? sm : ice, sm ? mk_keypath(key, sizeof key, path, "mass") : path,
                    "the iced conductor would weigh %g kg per metre: check units (kg/m, m)", bare + I->mass);
  return 0;
}

int model_ice_as_ice(mk_ctx *c, const config_setting_t *ice, const char *path, double d, double bare,
                     gallop_ice *I)
{
  if (read_ice_geometry(c, ice, path, d, I) < 0 || read_ice_mass(c, ice, path, bare, I) < 0) return -1;
  const double total = bare + I->mass;
  I->eccentricity = total > 0.0 ? I->mass * I->geom.centroid / total : 0.0;
  return 0;
}

int model_read_ice(mk_ctx *c, const config_setting_t *root, const config_setting_t *ice, gallop_model *m)
{
  static const char *const keys[] = { "eccentricity", "angle", "thickness", "max_thickness", "shape",
                                      "density", "mass", NULL };
  gallop_ice *I = &m->ice;
  memset(I, 0, sizeof *I);
  I->conductor_mass = m->mass;
  m->ice_e = 0.0;
  m->ice_angle = 0.0;
  if (read_conductor_diameter(c, root, m) < 0) return -1;
  if (!ice) return 0;
  if (mk_check_keys(c, ice, "ice", keys) < 0) return -1;
  const int r = mk_number(c, ice, "ice", "eccentricity", MK_OPTIONAL, MK_NONNEG, &m->ice_e);
  if (r < 0) return -1;
  I->eccentricity_given = r == 1;
  if (m->ice_e > GALLOP_ECCENTRICITY_MAX)
    return mk_error(c, config_setting_get_member(ice, "eccentricity"), "ice.eccentricity",
                    "%g m is absurd for an ice eccentricity: check units (m)", m->ice_e);
  if (mk_number(c, ice, "ice", "angle", MK_OPTIONAL, MK_ANY, &m->ice_angle) < 0) return -1;
  if (fabs(m->ice_angle) > GALLOP_ANGLE_MAX)
    return mk_error(c, config_setting_get_member(ice, "angle"), "ice.angle",
                    "must lie within [-360, 360] (got %g; check units: degrees)", m->ice_angle);
  if (model_ice_as_ice(c, ice, "ice", I->conductor_diameter, I->conductor_mass, I) < 0) return -1;
  if (!I->eccentricity_given) m->ice_e = I->eccentricity;
  m->mass = I->conductor_mass + I->mass;
  return 0;
}

double model_ice_aero_diameter(const gallop_model *m)
{
  if (m->ice.shape != ICE_SHAPE_NONE) return m->ice.geom.width;
  return m->ice.conductor_diameter;
}
