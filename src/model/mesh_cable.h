/*
 * mesh_cable.h -- the span generator: a rigid catenary through level
 * supports at x = 0 and x = span (x-z plane, z up), equally spaced in x.
 */
#ifndef GALLOP_MESH_CABLE_H
#define GALLOP_MESH_CABLE_H

#include "model/model.h"

/* Nodes, elements, stress-free lengths and end supports for nelem elements.
 * Reads m->span, m->H, m->EA, m->prestressed and m->clamped; w is the weight
 * per unit length (N/m).  Prestressed: L0 = L / (1 + N/EA) with L the chord
 * and N = H L / h (h the x-spacing), the element tension whose horizontal
 * component is H; stress-free: L0 = L.  Allocates m->X, elem, L0, fixed and
 * sets nnodes and nelem.  Returns 0, or -1 when out of memory. */
int mesh_cable_generate(gallop_model *m, int nelem, double w);

/* Unit tangent of the analytic catenary at every node (3*nnodes), pointing
 * towards increasing x. */
void mesh_cable_tangents(const gallop_model *m, double w, double *t);

#endif
