/*
 * test_nvector_fast.c -- every operation that nvector_fast.h replaces,
 * against SUNDIALS' own serial implementation (the reference: a plain
 * N_VNew_Serial vector), on random data, including the aliasing the
 * integrators use (output = an input).
 */
#include <criterion/criterion.h>
#include <math.h>
#include <stdlib.h>

#include "core/nvector_fast.h"

#define N 37
#define TOL 1e-14

static SUNContext ctx;

static void setup(void) { cr_assert_eq(SUNContext_Create(NULL, &ctx), 0); }
static void teardown(void) { SUNContext_Free(&ctx); }

/* A pair (plain, fast) holding the same pseudo-random data in [lo, lo + 2). */
typedef struct { N_Vector ref, fast; } pair;

static pair make(unsigned seed, double lo)
{
  pair p = { N_VNew_Serial(N, ctx), nvector_fast_new(N, ctx) };
  cr_assert(p.ref && p.fast);
  srand(seed);
  for (int i = 0; i < N; i++) {
    const double v = lo + 2.0 * rand() / (double)RAND_MAX;
    NV_Ith_S(p.ref, i) = v;
    NV_Ith_S(p.fast, i) = v;
  }
  return p;
}

static void drop(pair p) { N_VDestroy(p.ref); N_VDestroy(p.fast); }

static void same(pair p, const char *what)
{
  for (int i = 0; i < N; i++) {
    const double a = NV_Ith_S(p.ref, i), b = NV_Ith_S(p.fast, i);
    cr_assert(fabs(a - b) <= TOL * fmax(1.0, fabs(a)), "%s: entry %d: %.17g against %.17g", what, i, b, a);
  }
}

static void same_scalar(double ref, double fast, const char *what)
{
  cr_assert(fabs(ref - fast) <= TOL * fmax(1.0, fabs(ref)), "%s: %.17g against %.17g", what, fast, ref);
}

TestSuite(nvector_fast, .init = setup, .fini = teardown);

Test(nvector_fast, the_fast_vector_really_has_other_operations)
{
  pair x = make(1, -1.0);
  cr_assert_neq((void *)x.ref->ops->nvwrmsnorm, (void *)x.fast->ops->nvwrmsnorm);
  N_Vector c = N_VClone(x.fast);
  cr_assert_eq((void *)c->ops->nvlinearsum, (void *)x.fast->ops->nvlinearsum, "a clone keeps the operations");
  N_VDestroy(c);
  drop(x);
}

Test(nvector_fast, element_wise_operations)
{
  pair x = make(2, -1.0), y = make(3, 0.5), z = make(4, 0.0), w = make(5, 0.1);
  N_VLinearSum(0.3, x.ref, -1.7, y.ref, z.ref);
  N_VLinearSum(0.3, x.fast, -1.7, y.fast, z.fast);
  same(z, "linear sum");
  N_VLinearSum(2.0, x.ref, 0.5, y.ref, x.ref);        /* z = x */
  N_VLinearSum(2.0, x.fast, 0.5, y.fast, x.fast);
  same(x, "linear sum into x");
  N_VConst(0.25, z.ref); N_VConst(0.25, z.fast); same(z, "const");
  N_VProd(x.ref, y.ref, z.ref); N_VProd(x.fast, y.fast, z.fast); same(z, "prod");
  N_VDiv(x.ref, y.ref, z.ref); N_VDiv(x.fast, y.fast, z.fast); same(z, "div");
  N_VScale(-3.0, x.ref, z.ref); N_VScale(-3.0, x.fast, z.fast); same(z, "scale");
  N_VScale(0.5, z.ref, z.ref); N_VScale(0.5, z.fast, z.fast); same(z, "scale in place");
  N_VAbs(x.ref, z.ref); N_VAbs(x.fast, z.fast); same(z, "abs");
  N_VInv(y.ref, z.ref); N_VInv(y.fast, z.fast); same(z, "inv");
  N_VAddConst(x.ref, 1.5, z.ref); N_VAddConst(x.fast, 1.5, z.fast); same(z, "add const");
  N_VCompare(0.5, x.ref, z.ref); N_VCompare(0.5, x.fast, z.fast); same(z, "compare");
  same(w, "untouched");
  drop(x); drop(y); drop(z); drop(w);
}

Test(nvector_fast, reductions)
{
  pair x = make(6, -1.0), w = make(7, 0.1), id = make(8, -1.0);
  same_scalar(N_VDotProd(x.ref, w.ref), N_VDotProd(x.fast, w.fast), "dot");
  same_scalar(N_VMaxNorm(x.ref), N_VMaxNorm(x.fast), "max norm");
  same_scalar(N_VWrmsNorm(x.ref, w.ref), N_VWrmsNorm(x.fast, w.fast), "wrms norm");
  same_scalar(N_VWrmsNormMask(x.ref, w.ref, id.ref), N_VWrmsNormMask(x.fast, w.fast, id.fast), "wrms norm mask");
  same_scalar(N_VMin(x.ref), N_VMin(x.fast), "min");
  same_scalar(N_VWSqrSumLocal(x.ref, w.ref), N_VWSqrSumLocal(x.fast, w.fast), "wsqrsum local");
  same_scalar(N_VWSqrSumMaskLocal(x.ref, w.ref, id.ref), N_VWSqrSumMaskLocal(x.fast, w.fast, id.fast),
              "wsqrsum mask local");
  same_scalar(N_VDotProdLocal(x.ref, w.ref), N_VDotProdLocal(x.fast, w.fast), "dot local");
  same_scalar(N_VMaxNormLocal(x.ref), N_VMaxNormLocal(x.fast), "max norm local");
  same_scalar(N_VMinLocal(x.ref), N_VMinLocal(x.fast), "min local");
  drop(x); drop(w); drop(id);
}

/* The fused and array operations: the reference is a plain vector, whose
 * N_VLinearCombination etc. fall back to loops of single operations. */
Test(nvector_fast, fused_and_array_operations)
{
  pair a = make(9, -1.0), b = make(10, -1.0), c = make(11, -1.0), z = make(12, 0.0);
  pair d = make(13, -1.0), e = make(14, -1.0);
  realtype coef[3] = { 0.7, -1.1, 2.3 };
  N_Vector Xr[3] = { a.ref, b.ref, c.ref }, Xf[3] = { a.fast, b.fast, c.fast };
  cr_assert_eq(N_VLinearCombination(3, coef, Xr, z.ref), 0);
  cr_assert_eq(N_VLinearCombination(3, coef, Xf, z.fast), 0);
  same(z, "linear combination");
  cr_assert_eq(N_VLinearCombination(3, coef, Xr, a.ref), 0);       /* z = X[0] */
  cr_assert_eq(N_VLinearCombination(3, coef, Xf, a.fast), 0);
  same(a, "linear combination into X[0]");

  N_Vector Yr[2] = { b.ref, c.ref }, Yf[2] = { b.fast, c.fast };
  N_Vector Zr[2] = { d.ref, e.ref }, Zf[2] = { d.fast, e.fast };
  cr_assert_eq(N_VScaleAddMulti(2, coef, z.ref, Yr, Zr), 0);
  cr_assert_eq(N_VScaleAddMulti(2, coef, z.fast, Yf, Zf), 0);
  same(d, "scale add multi 0"); same(e, "scale add multi 1");

  cr_assert_eq(N_VLinearSumVectorArray(2, 0.4, Yr, -2.0, Zr, Zr), 0);
  cr_assert_eq(N_VLinearSumVectorArray(2, 0.4, Yf, -2.0, Zf, Zf), 0);
  same(d, "linear sum array 0"); same(e, "linear sum array 1");

  cr_assert_eq(N_VScaleVectorArray(2, coef, Yr, Zr), 0);
  cr_assert_eq(N_VScaleVectorArray(2, coef, Yf, Zf), 0);
  same(d, "scale array 0"); same(e, "scale array 1");

  pair w = make(15, 0.1), id = make(16, -1.0);
  N_Vector Wr[2] = { w.ref, w.ref }, Wf[2] = { w.fast, w.fast };
  realtype nr[2], nf[2];
  cr_assert_eq(N_VWrmsNormVectorArray(2, Yr, Wr, nr), 0);
  cr_assert_eq(N_VWrmsNormVectorArray(2, Yf, Wf, nf), 0);
  same_scalar(nr[0], nf[0], "wrms array 0"); same_scalar(nr[1], nf[1], "wrms array 1");
  cr_assert_eq(N_VWrmsNormMaskVectorArray(2, Yr, Wr, id.ref, nr), 0);
  cr_assert_eq(N_VWrmsNormMaskVectorArray(2, Yf, Wf, id.fast, nf), 0);
  same_scalar(nr[0], nf[0], "wrms mask array 0"); same_scalar(nr[1], nf[1], "wrms mask array 1");
  drop(a); drop(b); drop(c); drop(z); drop(d); drop(e); drop(w); drop(id);
}
