/*
 * cable_theory.h -- closed-form small-sag cable theory (Irvine, Cable Structures,
 * 1981) and the catenary: used by `gallop check`, the mesh generator and the
 * tests as independent references.
 */
#ifndef GALLOP_CABLE_THEORY_H
#define GALLOP_CABLE_THEORY_H

/* Rigid catenary through level supports at x = 0 and x = span, z up:
 * z(x) = (H/w) (cosh(w (x - span/2)/H) - cosh(w span/(2H))),  w = weight per length. */
double catenary_z(double x, double span, double w, double H);
double catenary_slope(double x, double span, double w, double H);
double catenary_sag(double span, double w, double H);
double catenary_length(double span, double w, double H);
/* H such that the rigid catenary has the given sag (returns < 0 on failure). */
double catenary_H_from_sag(double span, double w, double sag);

/* lambda^2 = (w l / H)^2 l / (H L_e / EA), L_e = l (1 + 8 (d/l)^2), d the parabolic sag w l^2/(8H). */
double irvine_lambda2(double span, double w, double H, double EA);

/* Frequencies in Hz of the n-th mode (n = 1, 2, ...) of each family:
 * out-of-plane, in-plane antisymmetric, in-plane symmetric. m = mass per length. */
double irvine_out_of_plane_hz(int n, double span, double H, double m);
double irvine_antisymmetric_hz(int n, double span, double H, double m);
double irvine_symmetric_hz(int n, double span, double H, double m, double lambda2);

/* Elastic catenary with level supports (Irvine): given unstretched length L0,
 * total weight Wt and EA, find H with span = H L0/EA + (2 H L0/Wt) asinh(Wt/(2H)),
 * and the midspan sag.  Returns 0 on success. */
int elastic_catenary(double span, double L0, double Wt, double EA, double *H, double *sag);

#endif
