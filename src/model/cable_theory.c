/*
 * cable_theory.c -- the rigid catenary and Irvine's small-sag cable theory
 * (H. M. Irvine, Cable Structures, MIT Press 1981, ch. 2-3).
 *
 * Every root is found with GSL's Brent solver on a bracket that is proved
 * to hold a single sign change before the solver starts, so GSL's error
 * handler is never reached by a bad bracket.
 */
#include "model/cable_theory.h"

#include <float.h>
#include <math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

/* ---------------------------------------------------------------------- */
/* Brent on [lo, hi]; f(lo) and f(hi) must have opposite signs (or one is
 * zero).  Returns 0 and the root in *x, nonzero on failure. */
static int brent_root(double (*f)(double, void *), void *params, double lo,
                      double hi, double *x)
{
  double flo = f(lo, params), fhi = f(hi, params);
  if (!isfinite(flo) || !isfinite(fhi)) return -1;
  if (flo == 0.0) { *x = lo; return 0; }
  if (fhi == 0.0) { *x = hi; return 0; }
  if ((flo < 0.0) == (fhi < 0.0)) return -1;

  gsl_function F = { f, params };
  gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (!s) return -1;
  gsl_error_handler_t *old = gsl_set_error_handler_off();
  int status = gsl_root_fsolver_set(s, &F, lo, hi);
  if (status == GSL_SUCCESS) {
    status = GSL_CONTINUE;
    for (int iter = 0; status == GSL_CONTINUE && iter < 200; iter++) {
      if (gsl_root_fsolver_iterate(s) != GSL_SUCCESS) { status = GSL_EFAILED; break; }
      status = gsl_root_test_interval(gsl_root_fsolver_x_lower(s),
                                      gsl_root_fsolver_x_upper(s), 0.0,
                                      4.0 * DBL_EPSILON);
    }
  }
  *x = gsl_root_fsolver_root(s);
  gsl_set_error_handler(old);
  gsl_root_fsolver_free(s);
  return status == GSL_SUCCESS ? 0 : -1;
}

/* ---------------------------------------------------------------------- */
/* Rigid catenary.  With a = H/w, u = (x - l/2)/a, v = l/(2a):
 *   z = a (cosh u - cosh v) = -2 a sinh((v + u)/2) sinh((v - u)/2),
 * the product form keeping full precision when the sag is small. */

double catenary_z(double x, double span, double w, double H)
{
  if (w == 0.0) return 0.0;
  double a = H / w, u = (x - 0.5 * span) / a, v = 0.5 * span / a;
  return -2.0 * a * sinh(0.5 * (v + u)) * sinh(0.5 * (v - u));
}

double catenary_slope(double x, double span, double w, double H)
{
  if (w == 0.0) return 0.0;
  return sinh(w * (x - 0.5 * span) / H);
}

double catenary_sag(double span, double w, double H)
{
  if (w == 0.0) return 0.0;
  double a = H / w, s = sinh(0.25 * span / a);
  return 2.0 * a * s * s; /* a (cosh(l/2a) - 1) */
}

double catenary_length(double span, double w, double H)
{
  if (w == 0.0) return span;
  double a = H / w;
  return 2.0 * a * sinh(0.5 * span / a);
}

typedef struct { double span, w, sag; } sag_eq;

static double sag_residual(double H, void *p)
{
  const sag_eq *q = p;
  return catenary_sag(q->span, q->w, H) - q->sag;
}

double catenary_H_from_sag(double span, double w, double sag)
{
  if (!(span > 0.0) || !(w > 0.0) || !(sag > 0.0)) return -1.0;
  sag_eq q = { span, w, sag };
  /* The catenary sags more than the parabola with the same H, so the
   * parabolic H is a lower bound; the sag falls monotonically with H. */
  double lo = w * span * span / (8.0 * sag), hi = lo;
  if (sag_residual(lo, &q) < 0.0) return -1.0;
  for (int i = 0; sag_residual(hi, &q) > 0.0; i++) {
    if (i > 200) return -1.0;
    lo = hi;
    hi *= 2.0;
  }
  double H;
  return brent_root(sag_residual, &q, lo, hi, &H) == 0 ? H : -1.0;
}

/* ---------------------------------------------------------------------- */
/* Irvine's parameter and the linear frequencies. */

double irvine_lambda2(double span, double w, double H, double EA)
{
  double d = w * span * span / (8.0 * H);
  double Le = span * (1.0 + 8.0 * (d / span) * (d / span));
  double r = w * span / H;
  return r * r * span / (H * Le / EA);
}

double irvine_out_of_plane_hz(int n, double span, double H, double m)
{
  return n / (2.0 * span) * sqrt(H / m);
}

double irvine_antisymmetric_hz(int n, double span, double H, double m)
{
  return n / span * sqrt(H / m);
}

/* With y = wbar/2 and c = 4/lambda^2 the symmetric modes solve
 * tan y = y - c y^3.  F(y) = tan y - y + c y^3 has F' = tan^2 y + 3 c y^2 > 0,
 * and F > 0 on (0, pi/2), so exactly one root lies on each branch
 * ((n - 1/2) pi, (n + 1/2) pi), n = 1, 2, ...  Brent works on
 * G = cos(y) F(y) = sin y - cos y (y - c y^3), which has the same roots
 * inside the branch and is +-1 (of opposite signs) at its two asymptotes. */
static double sym_residual(double y, void *p)
{
  double c = *(const double *)p;
  return sin(y) - cos(y) * (y - c * y * y * y);
}

double irvine_symmetric_hz(int n, double span, double H, double m, double lambda2)
{
  if (n < 1) return NAN;
  double scale = sqrt(H / m) / (2.0 * M_PI * span); /* f = wbar * scale */
  if (!(lambda2 > 0.0)) return (2.0 * n - 1.0) * M_PI * scale; /* taut string */
  double c = 4.0 / lambda2, y;
  double lo = (n - 0.5) * M_PI, hi = (n + 0.5) * M_PI;
  if (brent_root(sym_residual, &c, lo, hi, &y) != 0) return NAN;
  return 2.0 * y * scale;
}

/* ---------------------------------------------------------------------- */
/* Elastic catenary with level supports (Irvine, sec. 2.2). */

typedef struct { double span, L0, Wt, EA; } elcat_eq;

static double elcat_residual(double H, void *p)
{
  const elcat_eq *q = p;
  double r = q->Wt / (2.0 * H);
  /* (2 H L0/Wt) asinh(Wt/2H) = L0 asinh(r)/r, increasing in H */
  return H * q->L0 / q->EA + q->L0 * asinh(r) / r - q->span;
}

int elastic_catenary(double span, double L0, double Wt, double EA, double *H,
                     double *sag)
{
  if (!(span > 0.0) || !(L0 > 0.0) || !(Wt > 0.0) || !(EA > 0.0)) return -1;
  elcat_eq q = { span, L0, Wt, EA };
  double lo = Wt, hi = Wt;
  for (int i = 0; elcat_residual(lo, &q) > 0.0; i++) {
    if (i > 400) return -1;
    lo *= 0.5;
  }
  for (int i = 0; elcat_residual(hi, &q) < 0.0; i++) {
    if (i > 400) return -1;
    hi *= 2.0;
  }
  double h;
  if (brent_root(elcat_residual, &q, lo, hi, &h) != 0) return -1;
  double r = Wt / (2.0 * h);
  *H = h;
  *sag = Wt * L0 / (8.0 * EA) + (h * L0 / Wt) * (sqrt(1.0 + r * r) - 1.0);
  return 0;
}
