/*
 * so3.h -- rotations in 3D: skew matrices, the exponential and logarithm of
 * SO(3), and the tangent operator of the exponential map.
 *
 * Conventions used throughout gallop:
 *   - 3x3 matrices are double[9], row-major: A[3*i + j] = A_ij.
 *   - A rotation vector theta (|theta| = angle, theta/|theta| = axis) maps to
 *     R = exp([theta]x) by Rodrigues' formula.
 *   - Spin variations: a variation of a rotation is written delta R = [dw]x R
 *     (dw is the spatial, i.e. left, spin).  For R = exp([theta]x) one has
 *     dw = T(theta) dtheta with T the tangent operator below.
 */
#ifndef GALLOP_SO3_H
#define GALLOP_SO3_H

/* S = [w]x, the skew matrix with S v = w x v. */
void so3_skew(const double w[3], double S[9]);

/* R = exp([theta]x). Accurate for small and large angles. */
void so3_exp(const double theta[3], double R[9]);

/* theta = log(R), |theta| in [0, pi]. R must be a rotation matrix. */
void so3_log(const double R[9], double theta[3]);

/* T(theta) with dw = T(theta) dtheta:
 * T = I + (1 - cos t)/t^2 [theta]x + (t - sin t)/t^3 [theta]x^2. */
void so3_tangent(const double theta[3], double T[9]);

/* Tinv = T(theta)^-1 = I - 1/2 [theta]x + (1 - (t/2) cot(t/2))/t^2 [theta]x^2. */
void so3_tangent_inv(const double theta[3], double Tinv[9]);

/* Small dense helpers (row-major). */
void mat3_mul(const double A[9], const double B[9], double C[9]);    /* C = A B   */
void mat3_tmul(const double A[9], const double B[9], double C[9]);   /* C = A^T B */
void mat3_mult(const double A[9], const double B[9], double C[9]);   /* C = A B^T */
void mat3_vec(const double A[9], const double v[3], double w[3]);    /* w = A v   */
void mat3_tvec(const double A[9], const double v[3], double w[3]);   /* w = A^T v */
void mat3_identity(double A[9]);
void vec3_cross(const double a[3], const double b[3], double c[3]);  /* c = a x b */
double vec3_dot(const double a[3], const double b[3]);
double vec3_norm(const double a[3]);

#endif
