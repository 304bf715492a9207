/*
 * nvector_fast.h -- SUNDIALS' serial N_Vector with its hot operations
 * replaced by compiled ones.
 *
 * Why hand-written: Debian's libsundials 6.4.1+dfsg1-3 is built without
 * optimization (its N_VWSqrSumLocal_Serial keeps the loop index and the sum
 * on the stack: `objdump -d libsundials_nvecserial.so`, docs/performance.md).
 * The integrators spend most of their own time in these vector operations
 * (n = 135 for the benchmark), so at -O0 they cost as much as the physics.
 * SUNDIALS lets a user override any vector operation through the ops table
 * (the documented way to supply a vector implementation); clones inherit
 * the table, so it is enough to call this on the vectors passed to
 * IDAInit, CVodeInit, ARKStepCreate and KINInit.  The data layout stays the
 * serial one (N_VGetArrayPointer, NV_DATA_S work unchanged).
 *
 * The fused and vector-array operations are also installed (they are NULL,
 * i.e. emulated by loops of single operations, in a plain serial vector):
 * with them IDA's predictor and CVODE's history update are one pass each.
 */
#ifndef GALLOP_NVECTOR_FAST_H
#define GALLOP_NVECTOR_FAST_H

#include <nvector/nvector_serial.h>

/* Replace the operations of the serial vector v (and of every later clone
 * of it) by the compiled ones of nvector_fast.c. */
void nvector_fast_ops(N_Vector v);

/* N_VNew_Serial(n, ctx) with the compiled operations; NULL on failure. */
N_Vector nvector_fast_new(sunindextype n, SUNContext ctx);

#endif
