/*
 * nvector_fast.c -- compiled replacements for the hot operations of
 * SUNDIALS' serial N_Vector (see nvector_fast.h for why).
 *
 * Each function has the semantics of its N_V*_Serial namesake in SUNDIALS
 * 6.4.1 (docs: "Description of the NVECTOR operations"), including the
 * aliasing the integrators rely on (the output may be one of the inputs:
 * every loop reads element j of all inputs before it writes element j of
 * the output).  tests/test_nvector_fast.c checks each against the library's
 * own serial implementation.
 */
#include "nvector_fast.h"

#include <math.h>

#define LEN(v) NV_LENGTH_S(v)
#define DAT(v) NV_DATA_S(v)

static void linear_sum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z)
{
  const sunindextype n = LEN(x);
  const realtype *xd = DAT(x), *yd = DAT(y);
  realtype *zd = DAT(z);
  for (sunindextype i = 0; i < n; i++) zd[i] = a * xd[i] + b * yd[i];
}

static void const_fill(realtype c, N_Vector z)
{
  const sunindextype n = LEN(z);
  realtype *zd = DAT(z);
  for (sunindextype i = 0; i < n; i++) zd[i] = c;
}

static void prod(N_Vector x, N_Vector y, N_Vector z)
{
  const sunindextype n = LEN(x);
  const realtype *xd = DAT(x), *yd = DAT(y);
  realtype *zd = DAT(z);
  for (sunindextype i = 0; i < n; i++) zd[i] = xd[i] * yd[i];
}

static void divide(N_Vector x, N_Vector y, N_Vector z)
{
  const sunindextype n = LEN(x);
  const realtype *xd = DAT(x), *yd = DAT(y);
  realtype *zd = DAT(z);
  for (sunindextype i = 0; i < n; i++) zd[i] = xd[i] / yd[i];
}

static void scale(realtype c, N_Vector x, N_Vector z)
{
  const sunindextype n = LEN(x);
  const realtype *xd = DAT(x);
  realtype *zd = DAT(z);
  for (sunindextype i = 0; i < n; i++) zd[i] = c * xd[i];
}

static void absolute(N_Vector x, N_Vector z)
{
  const sunindextype n = LEN(x);
  const realtype *xd = DAT(x);
  realtype *zd = DAT(z);
  for (sunindextype i = 0; i < n; i++) zd[i] = fabs(xd[i]);
}

static void inverse(N_Vector x, N_Vector z)
{
  const sunindextype n = LEN(x);
  const realtype *xd = DAT(x);
  realtype *zd = DAT(z);
  for (sunindextype i = 0; i < n; i++) zd[i] = 1.0 / xd[i];
}

static void add_const(N_Vector x, realtype b, N_Vector z)
{
  const sunindextype n = LEN(x);
  const realtype *xd = DAT(x);
  realtype *zd = DAT(z);
  for (sunindextype i = 0; i < n; i++) zd[i] = xd[i] + b;
}

static realtype dot(N_Vector x, N_Vector y)
{
  const sunindextype n = LEN(x);
  const realtype *xd = DAT(x), *yd = DAT(y);
  realtype s = 0.0;
  for (sunindextype i = 0; i < n; i++) s += xd[i] * yd[i];
  return s;
}

static realtype max_norm(N_Vector x)
{
  const sunindextype n = LEN(x);
  const realtype *xd = DAT(x);
  realtype m = 0.0;
  for (sunindextype i = 0; i < n; i++) m = fmax(m, fabs(xd[i]));
  return m;
}

static realtype wsqr_sum(N_Vector x, N_Vector w)
{
  const sunindextype n = LEN(x);
  const realtype *xd = DAT(x), *wd = DAT(w);
  realtype s = 0.0;
  for (sunindextype i = 0; i < n; i++) {
    const realtype p = xd[i] * wd[i];
    s += p * p;
  }
  return s;
}

static realtype wsqr_sum_mask(N_Vector x, N_Vector w, N_Vector id)
{
  const sunindextype n = LEN(x);
  const realtype *xd = DAT(x), *wd = DAT(w), *idd = DAT(id);
  realtype s = 0.0;
  for (sunindextype i = 0; i < n; i++)
    if (idd[i] > 0.0) {
      const realtype p = xd[i] * wd[i];
      s += p * p;
    }
  return s;
}

static realtype wrms_norm(N_Vector x, N_Vector w)
{
  return sqrt(wsqr_sum(x, w) / (realtype)LEN(x));
}

static realtype wrms_norm_mask(N_Vector x, N_Vector w, N_Vector id)
{
  return sqrt(wsqr_sum_mask(x, w, id) / (realtype)LEN(x));
}

static realtype min_entry(N_Vector x)
{
  const sunindextype n = LEN(x);
  const realtype *xd = DAT(x);
  realtype m = xd[0];
  for (sunindextype i = 1; i < n; i++) m = fmin(m, xd[i]);
  return m;
}

static void compare(realtype c, N_Vector x, N_Vector z)
{
  const sunindextype n = LEN(x);
  const realtype *xd = DAT(x);
  realtype *zd = DAT(z);
  for (sunindextype i = 0; i < n; i++) zd[i] = fabs(xd[i]) >= c ? 1.0 : 0.0;
}

/* z = sum_k c_k X_k; z may be X[0]. */
static int linear_combination(int nv, realtype *c, N_Vector *X, N_Vector z)
{
  /* One pass per vector, so that each pass is a plain vector loop (the
   * integrators' predictors sum up to six).  Every z_i is still summed over
   * k = 0, 1, ... in that order, as the library does; only X[0] may be z,
   * and it is read in the first pass only. */
  const sunindextype n = LEN(z);
  realtype *zd = DAT(z);
  const realtype *x0 = DAT(X[0]);
  for (sunindextype i = 0; i < n; i++) zd[i] = c[0] * x0[i];
  for (int k = 1; k < nv; k++) {
    const realtype ck = c[k], *xk = DAT(X[k]);
    for (sunindextype i = 0; i < n; i++) zd[i] += ck * xk[i];
  }
  return 0;
}

/* Z_k = a_k x + Y_k */
static int scale_add_multi(int nv, realtype *a, N_Vector x, N_Vector *Y, N_Vector *Z)
{
  const sunindextype n = LEN(x);
  const realtype *xd = DAT(x);
  for (int k = 0; k < nv; k++) {
    const realtype *yd = DAT(Y[k]);
    realtype *zd = DAT(Z[k]);
    for (sunindextype i = 0; i < n; i++) zd[i] = a[k] * xd[i] + yd[i];
  }
  return 0;
}

/* Z_k = a X_k + b Y_k */
static int linear_sum_array(int nv, realtype a, N_Vector *X, realtype b, N_Vector *Y, N_Vector *Z)
{
  for (int k = 0; k < nv; k++) linear_sum(a, X[k], b, Y[k], Z[k]);
  return 0;
}

/* Z_k = c_k X_k */
static int scale_array(int nv, realtype *c, N_Vector *X, N_Vector *Z)
{
  for (int k = 0; k < nv; k++) scale(c[k], X[k], Z[k]);
  return 0;
}

static int wrms_norm_array(int nv, N_Vector *X, N_Vector *W, realtype *nrm)
{
  for (int k = 0; k < nv; k++) nrm[k] = wrms_norm(X[k], W[k]);
  return 0;
}

static int wrms_norm_mask_array(int nv, N_Vector *X, N_Vector *W, N_Vector id, realtype *nrm)
{
  for (int k = 0; k < nv; k++) nrm[k] = wrms_norm_mask(X[k], W[k], id);
  return 0;
}

void nvector_fast_ops(N_Vector v)
{
  N_Vector_Ops o = v->ops;
  o->nvlinearsum = linear_sum;
  o->nvconst = const_fill;
  o->nvprod = prod;
  o->nvdiv = divide;
  o->nvscale = scale;
  o->nvabs = absolute;
  o->nvinv = inverse;
  o->nvaddconst = add_const;
  o->nvdotprod = dot;
  o->nvmaxnorm = max_norm;
  o->nvwrmsnorm = wrms_norm;
  o->nvwrmsnormmask = wrms_norm_mask;
  o->nvmin = min_entry;
  o->nvcompare = compare;
  o->nvlinearcombination = linear_combination;
  o->nvscaleaddmulti = scale_add_multi;
  o->nvlinearsumvectorarray = linear_sum_array;
  o->nvscalevectorarray = scale_array;
  o->nvwrmsnormvectorarray = wrms_norm_array;
  o->nvwrmsnormmaskvectorarray = wrms_norm_mask_array;
  o->nvdotprodlocal = dot;
  o->nvmaxnormlocal = max_norm;
  o->nvminlocal = min_entry;
  o->nvwsqrsumlocal = wsqr_sum;
  o->nvwsqrsummasklocal = wsqr_sum_mask;
}

N_Vector nvector_fast_new(sunindextype n, SUNContext ctx)
{
  N_Vector v = N_VNew_Serial(n, ctx);
  if (v) nvector_fast_ops(v);
  return v;
}
