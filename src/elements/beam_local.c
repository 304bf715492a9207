/*
 * beam_local.c -- the local Euler-Bernoulli element of the corotational beam
 * (see beam_local.h for the energy).  Axial and torsional interpolation
 * linear, transverse cubic (Hermite), and Crisfield's bowing term: the mean
 * over the element of (v'^2 + w'^2)/2 for the cubic shapes added to the axial
 * strain (Crisfield, Non-linear FE analysis of solids and structures, vol. 1
 * sec. 7.3 and vol. 2 ch. 17).
 */
#include "elements/beam_local.h"

#include <stddef.h>


/* Crisfield's bowing form: mean of (v'^2 + w'^2)/2 over the element for the
 * cubic shapes with end slopes given by the local rotations. */
static double bowing(const double a[7])
{
  const double t1y = a[2], t1z = a[3], t2y = a[5], t2z = a[6];
  return (2.0 * t1z * t1z - t1z * t2z + 2.0 * t2z * t2z + 2.0 * t1y * t1y - t1y * t2y
          + 2.0 * t2y * t2y) / 30.0;
}

double beam_local_eval(const beam_section *s, double L0, const double a[7],
                       int opts, double fl[7], double Kl[49])
{
  return beam_local_eval_ref(s, L0, a, NULL, opts, fl, Kl);
}

double beam_local_eval_ref(const beam_section *s, double L0, const double a[7], const double *a0,
                           int opts, double fl[7], double Kl[49])
{
  static const double zero[7] = { 0 };
  if (!a0) a0 = zero;
  const double u = a[0];
  const double t1y = a[2], t1z = a[3];
  const double t2y = a[5], t2z = a[6];
  /* bending and torsion act on the change of the rotations from the reference */
  const double t1x = a[1] - a0[1], d1y = t1y - a0[2], d1z = t1z - a0[3];
  const double t2x = a[4] - a0[4], d2y = t2y - a0[5], d2z = t2z - a0[6];
  const double bow = (opts & BEAM_OPT_NO_BOWING) ? 0.0 : 1.0 / 30.0;

  /* eps = u/L0 + c(t) - c(t0); g = d eps / d a.  c is the bowing of the
   * cubic with the total end slopes, so a curved reference keeps its arc
   * length when its ends turn together about the chord. */
  const double eps = u / L0 + bow * 30.0 * (bowing(a) - bowing(a0));
  double g[7];
  g[0] = 1.0 / L0;
  g[1] = 0.0;
  g[2] = bow * (4.0 * t1y - t2y);
  g[3] = bow * (4.0 * t1z - t2z);
  g[4] = 0.0;
  g[5] = bow * (4.0 * t2y - t1y);
  g[6] = bow * (4.0 * t2z - t1z);

  const double N = s->EA * eps;
  const double NL = N * L0;                 /* dU/d eps = EA L0 eps */
  const double ky = s->EIy / L0, kz = s->EIz / L0, kt = s->GJ / L0;

  for (int i = 0; i < 7; i++) fl[i] = NL * g[i];
  fl[1] += -kt * (t2x - t1x);
  fl[4] += kt * (t2x - t1x);
  fl[2] += ky * (4.0 * d1y + 2.0 * d2y);
  fl[5] += ky * (2.0 * d1y + 4.0 * d2y);
  fl[3] += kz * (4.0 * d1z + 2.0 * d2z);
  fl[6] += kz * (2.0 * d1z + 4.0 * d2z);

  if (Kl) {
    /* Kl = EA L0 g g^T + N L0 d2eps/da2 + bending + torsion */
    const double EAL = s->EA * L0;
    for (int i = 0; i < 7; i++)
      for (int j = i; j < 7; j++) Kl[7 * i + j] = Kl[7 * j + i] = EAL * g[i] * g[j];
    const double gb = NL * bow; /* geometric (bowing) stiffness N L0/30 [4 -1; -1 4] */
    Kl[7 * 2 + 2] += 4.0 * gb + 4.0 * ky;
    Kl[7 * 5 + 5] += 4.0 * gb + 4.0 * ky;
    Kl[7 * 2 + 5] += -gb + 2.0 * ky;
    Kl[7 * 5 + 2] += -gb + 2.0 * ky;
    Kl[7 * 3 + 3] += 4.0 * gb + 4.0 * kz;
    Kl[7 * 6 + 6] += 4.0 * gb + 4.0 * kz;
    Kl[7 * 3 + 6] += -gb + 2.0 * kz;
    Kl[7 * 6 + 3] += -gb + 2.0 * kz;
    Kl[7 * 1 + 1] += kt;
    Kl[7 * 4 + 4] += kt;
    Kl[7 * 1 + 4] += -kt;
    Kl[7 * 4 + 1] += -kt;
  }
  return N;
}
