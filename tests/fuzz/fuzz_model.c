/*
 * fuzz_model.c -- libFuzzer harness for the model reader (model_read: the
 * libconfig parse, every key's checks, the mesh and the aerodynamic table
 * it names).  The input is the model file; a valid table is beside it as
 * "table.csv", so the seeds (corpus_model/) reach the mesh and the table.
 * Whatever the input, model_read returns a model or NULL with a message:
 * a crash, a sanitizer report, a leak or a timeout is a bug.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_io.h"
#include "model/model.h"

static const char table[] =
    "alpha_deg,cd,cl,cm\n"
    "-180,1.0,0.0,0.0\n"
    "-90,1.3,-0.2,0.05\n"
    "0,1.0,0.0,0.0\n"
    "90,1.3,0.2,-0.05\n"
    "180,1.0,0.0,0.0\n";

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  static int ready = 0;
  if (!ready) {
    fuzz_write("table.csv", (const uint8_t *)table, sizeof table - 1);
    ready = 1;
  }
  if (fuzz_touches_system_files(data, size)) return -1;   /* not kept in the corpus */
  const char *path = fuzz_write("model.cfg", data, size);
  char err[1024];
  gallop_model *m = model_read(path, err, sizeof err);
  if (!m && !err[0]) {
    fprintf(stderr, "model_read failed without a message\n");
    abort();
  }
  model_free(m);
  return 0;
}
