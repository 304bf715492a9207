/*
 * loads_consistent.h -- the work-equivalent end moments of the self-weight
 * on curved-reference beam elements, and the reference arcs they balance.
 *
 * Why (docs/theory.md, "Consistent loads"): a curved-reference element
 * carries the tension round its reference arc, and the virtual work of that
 * tension on the Hermite end slopes is an end moment +-N L0 beta/6, the
 * consistent moment of the transverse load -N v'' that the arc stands for.
 * Lumped nodal forces have no moments: on a uniform mesh the end moments of
 * neighbouring elements cancel at every node, on a graded one they do not,
 * and the reference is out of equilibrium.  The distributed weight p (N per
 * metre of reference length) of an element of reference length h has, with
 * the element's own Hermite kinematics about its current chord d = x2 - x1,
 * the work-equivalent loads
 *   F_1 = F_2 = p h/2,   M_1 = -M_2 = (h/12) d x p,
 * the forces being the lumped ones.  The moments are applied as dead loads,
 * with the reference chord d0 for d: then they are constant (no tangent),
 * they cancel exactly at every node between elements of equal length and
 * x-extent, and they do no work on a turn about the chord.  With the current
 * chord they would follow the swing of the cable, but they are not the
 * gradient of a potential without force terms from the end slopes, and
 * without the matching moments of the aerodynamic loads they leave a torque
 * about the tangent of a swung cable (docs/theory.md).
 */
#ifndef GALLOP_LOADS_CONSISTENT_H
#define GALLOP_LOADS_CONSISTENT_H

#include "system.h"

/* The reference tangents of element e of a prestressed cable that make its
 * reference balance M_1, M_2 exactly: a symmetric arc bowing towards the
 * weight, with end slope beta = h^2 |p_perp| / (2 N L0) from the chord (N
 * the reference tension), whose bowing end moments are N L0 beta/6.  t1, t2
 * point from node 1 to node 2.  Neighbouring arcs then meet at a node with
 * tangents that differ by the second-order mismatch between beta_{e-1} +
 * beta_e and the polygon's kink (1e-5 rad for the benchmark).  Returns 0, or
 * 1 when the element has no reference tension or no transverse weight
 * (t1 = t2 = the chord then). */
int loads_consistent_arc(const gallop_model *m, int e, double t1[3], double t2[3]);

/* r -= lambda (M_1, M_2), with d = d0, at the rotational rows of every beam
 * element's nodes; eq maps node DOFs to rows (s->eq, or the identity for
 * nodal forces), -1 = restrained. */
void loads_consistent_gravity(const gallop_system *s, const int *eq, double lambda, double *r);

#endif
