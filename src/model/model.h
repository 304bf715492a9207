/*
 * model.h -- a gallop model as read from a model file (libconfig syntax),
 * with the mesh generated and every derived geometric quantity filled in, so
 * that the rest of the code never looks at the file again.
 *
 * The reader validates everything before it returns: on any error it returns
 * NULL with a message that names the file, the line and the key, and no
 * partly-filled model ever escapes.  Key names are documented in
 * docs/model-format.md and are a contract with other tools.
 */
#ifndef GALLOP_MODEL_H
#define GALLOP_MODEL_H

#include <stddef.h>
#include "elements/aero_table.h"
#include "model/model_ice.h"

enum { GALLOP_DOF_PER_NODE = 6 };

/* Bounds of the physical inputs (docs/model-format.md, docs/reliability.md).
 * Every value is finite; outside these a value is taken for a unit mistake,
 * or it would overflow the residual scale or the mesh. */
#define GALLOP_AIR_DENSITY 1.225     /* kg/m^3: aero.density's default, and the
                                        air of a line's strings and attachments
                                        in a model without aero              */
#define GALLOP_EA_MIN 1.0            /* N                                    */
#define GALLOP_EA_MAX 1e12           /* N                                    */
#define GALLOP_STIFF_MIN 1e-6        /* N m^2: EI, EIy, EIz, GJ              */
#define GALLOP_STIFF_MAX 1e12        /* N m^2                                */
#define GALLOP_MASS_MAX 1000.0       /* kg/m                                 */
#define GALLOP_ROTARY_MAX 100.0      /* kg m^2/m                             */
#define GALLOP_SPAN_MIN 1e-3         /* m                                    */
#define GALLOP_SPAN_MAX 1e5          /* m                                    */
#define GALLOP_H_MAX 1e9             /* N, horizontal_tension                */
#define GALLOP_STRAIN_MAX 0.1        /* H / EA of a prestressed cable        */
#define GALLOP_COORD_MAX 1e6         /* m, |node coordinate|                 */
#define GALLOP_LOAD_MAX 1e9          /* N and N m, |load component|          */
#define GALLOP_GRAVITY_MAX 100.0     /* m/s^2                                */
#define GALLOP_WIND_MAX 150.0        /* m/s                                  */
#define GALLOP_DENSITY_MAX 100.0     /* kg/m^3                               */
#define GALLOP_DIAMETER_MAX 1.0      /* m                                    */
#define GALLOP_ECCENTRICITY_MAX 1.0  /* m                                    */
#define GALLOP_ANGLE_MAX 360.0       /* degrees                              */
#define GALLOP_ELEMENTS_MAX 1000000  /* cable.elements, nodes, elements      */
#define GALLOP_STEPS_MAX 10000       /* static.steps                         */
#define GALLOP_MODEL_FILE_MAX (64L << 20)  /* bytes of a model file          */

typedef struct {
  int node;
  double force[3];   /* N, global axes, dead    */
  double moment[3];  /* N m, global axes, dead  */
} gallop_load;

/* ---- line sections (the `line` group; docs/model-format.md) ------------- */

typedef enum { LINE_DEAD_END = 0, LINE_SUSPENSION = 1, LINE_POST = 2 } line_support_type;
typedef enum { LINE_ATTACH_MASS = 0, LINE_ATTACH_PENDULUM = 1 } line_attach_type;

/* One span of a section, as meshed.  Its conductor nodes are first_node ..
 * first_node + nelem (consecutive; the end nodes are the clamps it shares
 * with its neighbours), its beam elements first_elem .. first_elem + nelem - 1,
 * its aerodynamic elements first_aero .. first_aero + naero - 1. */
typedef struct {
  double length, elevation; /* m: horizontal distance and rise between the supports'
                               attachment points (the file's keys)            */
  int nelem, naero, first_node, first_elem, first_aero;
  double chord[3];          /* m: clamp to clamp in the stringing state          */
  double sag;               /* m: stringing state, largest vertical offset below
                               the clamp-to-clamp chord                         */
  double x0;                /* m: abscissa of the catenary's vertex from the near clamp */
  double mass;              /* kg/m of the span's conductor (its section.mass)   */
  double ice_diameter;      /* m: the iced width of the span's own ice.thickness,
                               its aerodynamic diameter unless its aero.diameter
                               says; 0 without                                  */
  double unstretched;       /* m: sum of its stress-free element lengths         */
  double grading_ratio;     /* 1 = uniform                                       */
} line_span;

/* One support: a tower's attachment point and what hangs from it. */
typedef struct {
  int type;                 /* line_support_type                                 */
  double attach[3];         /* m: the attachment point on the tower              */
  int clamp_node;           /* the conductor node it holds                       */
  int tower_node;           /* node at the attachment point: the insulator's top,
                               or clamp_node when there is no insulator          */
  int insulator;            /* index in line->ins, or -1                         */
  int clamped;              /* dead-end: the conductor's rotations held          */
  int flexible[3];          /* per global axis: 1 = tower spring, 0 = rigid      */
  double k[3], c[3];        /* N/m and N s/m of the tower spring and damper      */
  double preload[3];        /* N: the spring's force in the stringing state      */
} line_support;

/* A suspension or strain insulator string: a pinned-pinned link (docs/theory.md). */
typedef struct {
  int top, bottom;          /* nodes: attachment point, conductor clamp          */
  int support;
  double length;            /* m, in the stringing state                         */
  double L0;                /* m, stress-free (length less its stringing stretch) */
  double mass;              /* kg                                                */
  double stiffness;         /* N/m, axial                                        */
  double diameter, cd;      /* m and drag coefficient of its own wind load       */
} line_insulator;

/* A concentrated attachment on a conductor node. */
typedef struct {
  int type;                 /* line_attach_type                                  */
  int span, node;           /* 0-based span; the node it sits on                 */
  double at;                /* m: horizontal distance from the span's near clamp */
  double mass;              /* kg                                                */
  double arm, angle;        /* pendulum: m, and degrees about the tangent from
                               straight down                                     */
  double inertia;           /* pendulum: kg m^2 about its own centre (isotropic)  */
  double drag_area;         /* m^2: C_D times frontal area (0: no wind load)      */
  double D0[3];             /* m: the arm in the reference configuration (global) */
} line_attachment;

typedef struct {
  int nspans, nsupports, ninsulators, nattach;
  line_span *span;
  line_support *sup;        /* nspans + 1                                        */
  line_insulator *ins;
  line_attachment *att;
  double H;                 /* N: horizontal tension of the stringing state      */
  int sag_span;             /* 0-based span whose sag was given, or -1           */
  int has_ground;
  double ground;            /* m: z of the ground                                */
  int report_span;          /* 0-based: the span whose stations analyses report  */
  int nconductor;           /* conductor nodes 0 .. nconductor - 1               */
} gallop_line;

/* The aerodynamic properties of a group of aerodynamic elements (a span that
 * overrides the model's `aero`). */
typedef struct {
  double rho, D;
  int moment;
  char *table_path;
  aero_table *table;
} gallop_aero_set;

typedef struct {
  char *path;               /* the model file, as given               */
  char *title;
  double gravity[3];        /* m/s^2, default [0, 0, -9.81]            */

  /* section = { EA; EI | EIy, EIz; GJ; mass; rotary_inertia; } */
  double EA, EIy, EIz, GJ;  /* N, N m^2, N m^2, N m^2                  */
  double mass;              /* kg per metre of reference length       */
  double rotary_inertia;    /* kg m^2/m about the cable axis, 0 = massless rotations */

  /* Mesh (generated for `cable`, copied for explicit geometry). */
  int nnodes, nelem;
  double *X;                /* 3*nnodes reference positions            */
  int *elem;                /* 2*nelem node indices (0-based)          */
  double *L0;               /* nelem stress-free lengths               */
  double *E0;               /* 9*nelem element frames in the reference configuration,
                               row-major 3x3 whose columns are the local axes:
                               x along the chord, y from section_axis, z = x cross y */
  double section_axis[3];   /* fixes each element's local y axis       */
  unsigned char *fixed;     /* 6*nnodes, 1 = restrained DOF [ux uy uz rx ry rz] */
  int nloads;
  gallop_load *loads;

  /* cable = { span; sag | horizontal_tension; elements; reference; ends; } */
  int is_cable;             /* 1 when generated by the cable generator */
  double span, sag, H;      /* m, m, N (both sag and H filled in)      */
  int prestressed;          /* 1: reference = self-weight equilibrium  */
  int clamped;              /* 1: ends clamped, 0: pinned              */
  double grading_end;       /* cable.grading.end_length (m in x), 0 = uniform */
  double grading_growth;    /* cable.grading.ratio, 0 = not given (grow to midspan) */
  double grading_ratio;     /* the common ratio of neighbouring element lengths, 1 = uniform */
  int straight_elements;    /* cable.element = "straight": the paper's straight-chord
                               element (no curved reference, lumped loads only) */
  int consistent_loads;     /* cable.loads = "consistent": the weight's work-equivalent
                               end moments and reference arcs that balance them
                               (curved elements of a prestressed cable; docs/theory.md) */

  int static_steps;         /* static = { steps; }, default 1          */

  /* aero = { density; diameter; table; moment; elements; } */
  int has_aero;
  double rho, D;            /* kg/m^3, m                               */
  int aero_moment;          /* 1: C_M applied                          */
  char *table_path;         /* resolved relative to the model file     */
  aero_table *table;
  int naero;
  int *aero_elem;           /* 3*naero node indices (a, m, b)          */

  /* ice = { eccentricity; angle; } */
  double ice_e;             /* m                                       */
  double ice_angle;         /* degrees, from the downwind direction, about +tangent */
  double *A0;               /* 3*nnodes reference unit ice axes, normal to the
                               nodal tangent (defined even without ice) */
  /* ice = { thickness; shape; density; mass; } and section.diameter: the ice
   * as ice and what was derived from it (model_ice.h).  With a thickness,
   * mass = section.mass + ice.mass and ice_e, D are derived unless given. */
  gallop_ice ice;

  /* wind = { speed; direction; } */
  double wind_speed;        /* m/s                                     */
  double wind_dir[3];       /* unit vector, default [0, 1, 0]          */

  /* damping = { ratio; modes = [name, name]; } */
  int has_damping;
  double damping_ratio;
  char damping_modes[2][64];

  /* line = { .. } (model_line.h): NULL for `cable` and explicit geometry */
  gallop_line *line;
  double *T0;               /* 3*nnodes reference unit tangents of the conductor
                               (line models; NULL otherwise: the cable's are analytic) */
  double *elem_mass;        /* nelem kg/m per beam element, NULL = mass everywhere */
  double *elem_ecc;         /* nelem m per beam element, NULL = ice_e everywhere  */
  unsigned char *node_break;  /* nnodes: 1 where the conductor's reference curve has a
                               corner (a support between spans), NULL = none     */
  int naero_sets;
  gallop_aero_set *aero_sets;  /* per-span aero overrides                        */
  int *aero_set_of;         /* naero: index in aero_sets, or -1 for the model's   */
} gallop_model;

/* Read, validate and mesh.  NULL on error, with the message in err. */
gallop_model *model_read(const char *path, char *err, size_t errlen);

/* The same, with the nsets overrides "key=value" (model_set.h) applied to
 * the file's settings before anything is validated. */
gallop_model *model_read_set(const char *path, const char *const *sets, int nsets,
                             char *err, size_t errlen);

/* The memory an analysis of a model of nnodes nodes and nelem elements
 * needs at most, in bytes (the system, its sparse factorization and the
 * integrator's work; measured in docs/reliability.md). */
double model_memory_estimate(int nnodes, int nelem);

/* The largest estimate model_read accepts (bytes; default
 * GALLOP_MEMORY_DEFAULT); 0 or less restores the default.  The CLI sets it
 * from --max-memory. */
#define GALLOP_MEMORY_DEFAULT (4.0 * 1024 * 1024 * 1024)
void model_set_memory_limit(double bytes);
double model_memory_limit(void);

void model_free(gallop_model *m);

/* Spans of the model: line->nspans for a section, 1 for a `cable`, 0 for
 * explicit geometry; the conductor nodes first..last of span k (0-based;
 * for a cable 0 .. nnodes-1).  Returns 0, or -1 when k is out of range. */
int model_span_count(const gallop_model *m);
int model_span_nodes(const gallop_model *m, int k, int *first, int *last);

/* The span whose stations (l/4, l/2) and swing the analyses report: the
 * line's report_span, 0 otherwise. */
int model_report_span(const gallop_model *m);

/* Conductor nodes: line->nconductor for a section, nnodes otherwise. */
int model_conductor_nodes(const gallop_model *m);

/* Reference length attributed to each node (half of every element touching
 * it), the basis of the lumped mass, gravity and eccentricity torque.
 * len has nnodes entries. */
void model_tributary_lengths(const gallop_model *m, double *len);

#endif
