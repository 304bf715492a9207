/*
 * cmplx.h -- CMPLX(re, im) where <complex.h> lacks it.
 *
 * C11 defines CMPLX, but glibc only provides it for compilers it knows
 * (gcc >= 4.7 through __builtin_complex); with clang 14 it is undefined.
 * The fallback builds the value through the layout C11 guarantees
 * (6.2.5p13: a complex is an array of its real and imaginary parts), so a
 * zero or signed-zero imaginary part is kept exactly, unlike re + I * im.
 */
#ifndef GALLOP_CMPLX_H
#define GALLOP_CMPLX_H

#include <complex.h>

#ifndef CMPLX
static inline double complex gallop_cmplx(double re, double im)
{
  union { double complex z; double p[2]; } u = { .p = { re, im } };
  return u.z;
}
#define CMPLX(re, im) gallop_cmplx((re), (im))
#endif

#endif
