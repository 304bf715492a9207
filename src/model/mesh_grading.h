/*
 * mesh_grading.h -- node spacing of a cable graded towards its supports.
 *
 * A clamped cable bends over a boundary layer of length sqrt(EI/H) at each
 * support (docs/theory.md, "Clamped ends and the first element"), which a
 * uniform mesh of the paper's size cannot resolve.  A graded mesh makes the
 * end elements short and lets the lengths grow geometrically, by a common
 * ratio, towards midspan, symmetrically about it.
 */
#ifndef GALLOP_MESH_GRADING_H
#define GALLOP_MESH_GRADING_H

#include "model/model.h"

/* The largest ratio of neighbouring element lengths: the three-node
 * aerodynamic element maps its centre node inside the middle half of its
 * span only while the ratio of its two halves stays below 3; 2 keeps its
 * Jacobian well away from that limit. */
#define MESH_GRADING_MAX_RATIO 2.0

/* x-coordinates x[0..nelem] (x[0] = 0, x[nelem] = span) of nelem elements
 * whose end elements span end_length in x and whose lengths grow by a common
 * ratio towards midspan (symmetric: element k and nelem-1-k have the same
 * length).  growth <= 0: the ratio is found so that the lengths grow all the
 * way to midspan; growth > 0: the lengths grow by that ratio until they reach
 * a common interior length, found so that they fill the span (ends resolved,
 * interior uniform).  end_length <= 0 or >= span/nelem gives the uniform
 * mesh.  Writes the ratio to *ratio (1 when uniform).  Returns 0, or -1 when
 * no grading fits (the ratio needed exceeds MESH_GRADING_MAX_RATIO, or the
 * given growth cannot fill the span). */
int mesh_grading_x(double span, int nelem, double end_length, double growth, double *x,
                   double *ratio);

/* The first three-node aerodynamic element (m->aero_elem) whose halves
 * differ in reference length by a factor 3 or more, or -1 when none does. */
int mesh_aero_halves_check(const gallop_model *m);

#endif
