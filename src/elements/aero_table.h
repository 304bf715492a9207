/*
 * aero_table.h -- quasi-steady aerodynamic coefficients C_D, C_L, C_M against
 * the angle of attack, read from CSV (header alpha_deg,cd,cl,cm) and
 * interpolated by a periodic cubic spline (GSL cspline_periodic), so that the
 * coefficients and their first derivatives are continuous for every alpha.
 *
 * The table must be strictly increasing in alpha and span exactly 360
 * degrees (its last row repeats the first one 360 degrees on).
 */
#ifndef GALLOP_AERO_TABLE_H
#define GALLOP_AERO_TABLE_H

#include <stddef.h>

typedef struct aero_table aero_table;

/* Read and validate a CSV table.  On error returns NULL and writes into err
 * (errlen bytes) a message naming the file and the line at fault. */
aero_table *aero_table_read(const char *path, char *err, size_t errlen);

/* Build a table from arrays (alpha in degrees), with the same validation. */
aero_table *aero_table_from_arrays(size_t n, const double *alpha_deg,
                                   const double *cd, const double *cl,
                                   const double *cm, char *err, size_t errlen);

/* Coefficients c = [C_D, C_L, C_M] at alpha (radians, any value: the table
 * is periodic) and, if dc != NULL, their derivatives d/dalpha per radian. */
void aero_table_eval(const aero_table *t, double alpha, double c[3], double dc[3]);

void aero_table_free(aero_table *t);

#endif
