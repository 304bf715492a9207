/*
 * mesh_frames.h -- the reference frames derived from the geometry: element
 * triads E0, nodal tangents and the reference ice axes A0 (the tributary
 * lengths are model_geometry.c's, declared in model.h).  Pure geometry; the
 * reader reports the errors.
 */
#ifndef GALLOP_MESH_FRAMES_H
#define GALLOP_MESH_FRAMES_H

/* E0 (row-major 3x3, columns = local axes) of the element from Xi to Xj:
 * e1 = unit(Xj - Xi), e3 = unit(e1 x axis), e2 = e3 x e1.
 * Returns 0, or 1 when axis is (nearly) parallel to the chord. */
int mesh_element_frame(const double Xi[3], const double Xj[3],
                       const double axis[3], double E0[9]);

/* Nodal unit tangents (3*nnodes) of explicit geometry: the normalized sum
 * of the unit chords (element direction i -> j) of the elements touching
 * each node.  Where that sum vanishes (two elements pointing at each other),
 * the chord of the first such element is used.  Returns 0, or -1 when out
 * of memory or when a node touches no element (the reader checks that first). */
int mesh_chord_tangents(int nnodes, int nelem, const double *X, const int *elem,
                        double *t);

/* Reference ice axis at a node: the direction d with its component along
 * the unit tangent t removed, normalized, then rotated by angle_deg about
 * +t (right-hand rule).  Returns 0, or 1 when d is (nearly) parallel to t. */
int mesh_ice_axis(const double t[3], const double d[3], double angle_deg,
                  double A0[3]);

#endif
