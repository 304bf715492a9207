/*
 * mesh_cable.h -- the span generator: a rigid catenary through level
 * supports at x = 0 and x = span (x-z plane, z up), equally spaced in x or
 * graded towards the supports (mesh_grading.h).
 */
#ifndef GALLOP_MESH_CABLE_H
#define GALLOP_MESH_CABLE_H

#include "model/model.h"

/* Nodes, elements, stress-free lengths and end supports for nelem elements.
 * Reads m->span, m->H, m->EA, m->prestressed and m->clamped; w is the weight
 * per unit length (N/m).  Prestressed: L0 = L / (1 + N/EA) with L the chord
 * and N = H L / h (h the x-spacing), the element tension whose horizontal
 * component is H; stress-free: L0 = L.  Allocates m->X, elem, L0, fixed and
 * sets nnodes and nelem.  Spacing: uniform in x, or graded when
 * m->grading_end > 0 (sets m->grading_ratio).  Returns 0, -1 when out of
 * memory, -2 when the grading needs a ratio above MESH_GRADING_MAX_RATIO. */
int mesh_cable_generate(gallop_model *m, int nelem, double w);

/* Unit tangent of the analytic catenary at every node (3*nnodes), pointing
 * towards increasing x. */
void mesh_cable_tangents(const gallop_model *m, double w, double *t);

#endif
