/*
 * beam_corot_terms.h -- private to the corotational beam (beam_corot.c) and
 * its tests: the element's pieces, one function per step of docs/theory.md,
 * section "Corotational beam element", so that a test can check each tangent
 * term against central differences of the one factor it differentiates.
 *
 * With d_l the spin variations in element-frame components and
 *   f = E (r_l N + P^T m),   m_i = Ts^-T(theta_i) m_ibar,
 * the tangent K = E K_loc E^T is the sum of
 *   (1) B^T K_l B        beam_corot_k_material   variation of N, m_bar (K_l)
 *   (2) P^T K_h P        beam_corot_k_h          variation of Ts^-T at fixed m_bar
 *   (3) D N              beam_corot_k_dn         the chord turns under N
 *   (4) -Q~ G^T          beam_corot_k_frame      the frame E turns under Q = P^T m
 *   (5) -dG (m1 + m2)    beam_corot_k_dg         P varies at fixed m
 * Each term function ADDS its 12x12 local block to Kc (row-major [12][12]).
 * Local 12-vectors are ordered [u1 (0-2), w1 (3-5), u2 (6-8), w2 (9-11)].
 */
#ifndef GALLOP_BEAM_COROT_TERMS_H
#define GALLOP_BEAM_COROT_TERMS_H

/* The element's kinematics at one state: frame, local rotations, G^T, P. */
typedef struct {
  double ln;                /* chord length l_n                                  */
  double Rr[9];             /* element frame [r1 r2 r3] (columns)                */
  double q1b[3], q2b[3];    /* R_r^T q1, R_r^T q2 (nodal y-axes, local comps)    */
  double qx, qy;            /* R_r^T q = (qx, qy, 0), qy = |r1 x q| > 0          */
  double eta, eta11, eta12, eta21, eta22; /* Battini's eta coefficients          */
  double th1[3], th2[3];    /* local rotations theta_i = log(R_r^T R_i T_i)      */
  double Gt[3][12];         /* G^T: frame spin = R_r G^T d_l                     */
  double P[6][12];          /* local nodal spins [dw1bar; dw2bar] = P d_l        */
} beam_corot_kin;

/* Element frame (l_n, R_r, q1b, q2b, qy), docs/theory.md "Element frame".
 * T1, T2: the nodes' reference triads as the element sees them (E0 when
 * straight).  Returns -1 if degenerate (coincident nodes, r1 x q = 0),
 * 1 if outside the formulation's range (|q| or q near the chord), else 0. */
int beam_corot_frame(const double x1[3], const double x2[3], const double R1[9],
                     const double R2[9], const double T1[9], const double T2[9],
                     beam_corot_kin *k);

/* Local rotations th1, th2 ("Local deformations").  Returns 1 if one of
 * them exceeds the formulation's limit 0.95 pi, else 0. */
int beam_corot_local_rotations(const double R1[9], const double R2[9], const double T1[9],
                               const double T2[9], beam_corot_kin *k);

/* eta's, G^T and P from the frame ("Variations"). */
void beam_corot_gp(beam_corot_kin *k);

/* All three above.  Returns -1 (degenerate), 1 (flagged) or 0. */
int beam_corot_kinematics(const double x1[3], const double x2[3], const double R1[9],
                          const double R2[9], const double T1[9], const double T2[9],
                          beam_corot_kin *k);

/* Internal force in local components, fl12 = r_l N + P^T m ("Internal
 * force"); Q = P^T m (12) is returned too (term 4 needs it). */
void beam_corot_force_local(const beam_corot_kin *k, double N, const double m[6],
                            double Q[12], double fl12[12]);

/* The five tangent terms ("Tangent"), each added to Kc. */
/* (1) B^T K_l B, B = [r_l; Tb P], Tb = diag(Ti1, Ti2) = diag(Ts^-1(theta_i)). */
void beam_corot_k_material(const beam_corot_kin *k, const double Kl[49], const double Ti1[9],
                           const double Ti2[9], double Kc[12][12]);
/* (2) P^T diag(K_h1, K_h2) P, K_hi = d(Ts^-T(th) mbar_i)/dth Ts^-1(th_i) at
 * fixed mbar (mbar = fl + 1: the six local moments). */
void beam_corot_k_h(const beam_corot_kin *k, const double mbar[6], const double Ti1[9],
                    const double Ti2[9], double Kc[12][12]);
/* (3) D N: the axial force turns with the chord. */
void beam_corot_k_dn(const beam_corot_kin *k, double N, double Kc[12][12]);
/* (4) -Q~ G^T: Q = P^T m turns with the element frame. */
void beam_corot_k_frame(const beam_corot_kin *k, const double Q[12], double Kc[12][12]);
/* (5) -dG (m1 + m2)/dd_l: variation of G (1/l_n and the eta's) at fixed m. */
void beam_corot_k_dg(const beam_corot_kin *k, const double m[6], double Kc[12][12]);

/* K = E Kc E^T block by block (K 144, row-major). */
void beam_corot_to_global(const double Rr[9], const double Kc[12][12], double K[144]);

/* The K_h block of one node (3x3): d(Ts^-T(th) m)/dth * Tinv, Tinv = Ts^-1(th). */
void beam_corot_kh_block(const double th[3], const double m[3], const double Tinv[9],
                         double Kh[9]);

#endif
