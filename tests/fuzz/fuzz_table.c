/*
 * fuzz_table.c -- libFuzzer harness for the aerodynamic table reader
 * (aero_table_read: the CSV parse, the checks of the angles and the
 * periodic closure, the splines).  A table that is accepted is evaluated
 * at a few angles, inside and far outside [-pi, pi] (the periodic wrap),
 * under the sanitizers.  The input must be read or refused with a message:
 * a crash, an abort (GSL's error handler), a sanitizer report, a leak or a
 * timeout is a bug.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "elements/aero_table.h"
#include "fuzz_io.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  const char *path = fuzz_write("input.csv", data, size);
  char err[1024] = "";
  aero_table *t = aero_table_read(path, err, sizeof err);
  if (!t) {
    if (!err[0]) { fprintf(stderr, "aero_table_read failed without a message\n"); abort(); }
    return 0;
  }
  static const double alpha[] = { 0.0, 1.0, -1.0, 3.0, -3.5, 1e3, -1e3, 1e-300 };
  for (size_t k = 0; k < sizeof alpha / sizeof *alpha; k++) {
    double c[3], dc[3];
    aero_table_eval(t, alpha[k], c, dc);
  }
  aero_table_free(t);
  return 0;
}
