/*
 * vtk_write.h -- a ParaView series of cable states in the VTK XML formats:
 * DIR/BASE.pvd (a Collection of DataSets, one per time) referencing
 * DIR/BASE_NNNNNN.vtu (UnstructuredGrid, ASCII).  Debian's VTK (libvtk9-dev)
 * is a C++ library of some hundred megabytes; the two XML formats are small
 * and documented, so they are written here directly (docs/cli.md).
 *
 * Each .vtu holds the nodes at their CURRENT positions (the motion shows
 * without a filter), one VTK_LINE cell per beam element, and:
 *   point data  displacement (m), velocity (m/s), rotation (total rotation
 *               vector log R, rad), ice_axis (R A0, unit: where the ice sits)
 *   cell data   axial_force (N, tension positive)
 */
#ifndef GALLOP_VTK_WRITE_H
#define GALLOP_VTK_WRITE_H

#include <stdio.h>

#include "system/system.h"

typedef struct {
  const gallop_system *s;
  char *dir, *base;
  FILE *pvd;
  int count;
  double *x, *u, *v, *rv, *ice, *N;   /* 3 nnodes each, N: nelem */
} vtk_series;

/* Create DIR (one level) if needed and start DIR/BASE.pvd.  0, or 1 with
 * the reason in err. */
int vtk_series_open(vtk_series *w, const char *dir, const char *base, const gallop_system *s, char *err,
                    size_t errlen);

/* One frame at `time` (a time in s, or a phase for a mode) of the state q
 * with translational velocities vt (nt, in the order of s->tdof; NULL: at
 * rest).  0, or 1 with the reason in err. */
int vtk_series_frame(vtk_series *w, double time, const double *q, const double *vt, char *err,
                     size_t errlen);

/* Finish the .pvd.  0, or 1 if it could not be written. */
int vtk_series_close(vtk_series *w);

/* A series of one frame: the state q at rest (a static equilibrium). */
int vtk_write_state(const char *dir, const char *base, const gallop_system *s, const double *q, char *err,
                    size_t errlen);

#endif
