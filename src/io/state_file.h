/*
 * state_file.h -- the whole state y = [q; v] of the DAE (dae.h: every free
 * DOF of q, the translational velocities v) at one instant, as a small
 * self-describing text file: written by `gallop run --state-out` (the end of
 * the run) and `gallop orbit --state-out` (the converged orbit's start), read
 * by `gallop orbit --from-run` and `gallop branch --from-orbit`
 * (docs/cli.md, docs/orbits.md section 6).
 *
 *   # any comment line
 *   format = gallop-state
 *   version = 1
 *   source = run | orbit
 *   model = PATH                       (informative)
 *   nodes = N
 *   elements = E
 *   unknowns = n                       (nq + nt)
 *   dofs = nq
 *   translational_velocities = nt
 *   reference_checksum = C             (of the reference node positions)
 *   wind_speed = W                     m/s
 *   time = t                           s
 *   period = T | none                  s (an orbit's period)
 *   converged = yes | no | none        (an orbit's Newton verdict)
 *   index,kind,value                   (the CSV header)
 *   0,uy1,0.0123...                    n rows, in the order of y
 *
 * kind names the component: u/r (displacement, rotation vector) or v
 * (translational velocity), x/y/z (global axes) and the node number
 * (0-based), so that a row maps to the same DOF in every reading.  The
 * rotations are the nodes' absolute rotation vectors log(R), not gallop's
 * internal increments on the base rotations (these depend on the history
 * of the static solves, so differ between processes).  Values
 * are written with 17 significant digits: a round trip is exact for the
 * displacements and velocities, to round-off (1e-15) for the rotations.
 *
 * The reader refuses (with the file, the line and what is wrong) a file
 * whose mesh differs from the system's: nodes, elements, unknowns, the
 * kind of every row (the restraints) and the reference checksum must all
 * agree.  Other model keys (damping, aerodynamics) may differ: the state
 * is then merely a start guess.
 */
#ifndef GALLOP_STATE_FILE_H
#define GALLOP_STATE_FILE_H

#include <stddef.h>

#include "system/system.h"

typedef struct {
  char source[16];          /* "run" or "orbit"                               */
  char model[512];
  double W, t;
  double T;                 /* NAN: no period in the file                     */
  int converged;            /* 1 yes, 0 no, -1 none                           */
  int n;
  double *y;                /* n, malloc'd                                    */
} state_file;

/* The reference checksum of s's mesh: a weighted sum of the reference node
 * positions (a different mesh, grading or geometry changes it). */
double state_file_checksum(const gallop_system *s);

/* Write y (nq + nt) of s at W, t; T NAN and converged -1 when not an orbit.
 * 0, or 1 with the reason in err. */
int state_file_write(const char *path, const gallop_system *s, const char *source, double W, double t,
                     double T, int converged, const double *y, char *err, size_t errlen);

/* Read path against s.  0, or 1 with "PATH:LINE: what" in err. */
int state_file_read(const char *path, const gallop_system *s, state_file *sf, char *err, size_t errlen);
void state_file_free(state_file *sf);

#endif
