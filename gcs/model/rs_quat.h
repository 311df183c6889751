/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Small vector and quaternion toolkit for the model and the estimators.
 *
 * Quaternions are Hamilton, scalar first (q[0] = w), and an attitude q
 * rotates body-frame vectors into the earth frame (NED): v_n = q v_b q*.
 * Euler angles are the aerospace Z-Y-X sequence: yaw psi, then pitch
 * theta, then roll phi, all in radians.
 */
#pragma once

#include <math.h>
#include <stdbool.h>

#ifndef RS_PI
#define RS_PI 3.14159265358979323846
#endif
#define RS_DEG (RS_PI / 180.0) /* multiply degrees by this to get radians */

/* vectors (3) */
void rs_v3_set(double out[3], double x, double y, double z);
void rs_v3_copy(double out[3], const double a[3]);
void rs_v3_add(double out[3], const double a[3], const double b[3]);
void rs_v3_sub(double out[3], const double a[3], const double b[3]);
void rs_v3_scale(double out[3], const double a[3], double s);
void rs_v3_axpy(double out[3], double s, const double a[3]); /* out += s a */
double rs_v3_dot(const double a[3], const double b[3]);
void rs_v3_cross(double out[3], const double a[3], const double b[3]);
static inline double rs_v3_norm(const double a[3]) {
  return sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}
/* Normalise in place; returns the previous norm (0 leaves a unchanged). */
double rs_v3_normalize(double a[3]);

/* quaternions (4) */
void rs_q_identity(double q[4]);
void rs_q_copy(double out[4], const double q[4]);
void rs_q_mul(double out[4], const double a[4], const double b[4]); /* out = a b */
void rs_q_conj(double out[4], const double q[4]);
double rs_q_norm(const double q[4]);
/* Normalise in place and make w >= 0 is NOT done (sign is kept). Returns the
 * previous norm; a zero quaternion becomes the identity. */
double rs_q_normalize(double q[4]);
/* Rotate v by q: out = q v q*  (body -> earth for an attitude). */
void rs_q_rotate(double out[3], const double q[4], const double v[3]);
/* Rotate v by q*: out = q* v q  (earth -> body for an attitude). */
void rs_q_rotate_inv(double out[3], const double q[4], const double v[3]);
/* Rotation by angle |r| about r/|r| (a rotation vector), exact. */
void rs_q_from_rotvec(double q[4], const double r[3]);
/* The rotation vector of q (angle in [0, pi] times axis). */
void rs_q_to_rotvec(double r[3], const double q[4]);
/* Rotation angle of q in [0, pi]. */
double rs_q_angle(const double q[4]);
/* Rotation about a unit axis by angle. */
void rs_q_from_axis_angle(double q[4], const double axis[3], double angle);
/* The smallest rotation taking unit vector a onto unit vector b. */
void rs_q_from_two_vectors(double q[4], const double a[3], const double b[3]);
/* Rotation matrix R (row major) with v_n = R v_b. */
void rs_q_to_dcm(double R[9], const double q[4]);
void rs_q_from_dcm(double q[4], const double R[9]);

/* Euler Z-Y-X (radians). */
void rs_q_from_euler(double q[4], double roll, double pitch, double yaw);
void rs_q_to_euler(const double q[4], double *roll, double *pitch, double *yaw);

/* Time derivative of q for body rate w: qdot = 1/2 q (0, w). */
void rs_q_derivative(double qdot[4], const double q[4], const double w[3]);

/* Spherical interpolation between a and b (shortest path), u in [0, 1]. */
void rs_q_slerp(double out[4], const double a[4], const double b[4], double u);

/* Wrap an angle to (-pi, pi]. */
double rs_wrap_pi(double a);

/* True when every component is finite. */
bool rs_q_finite(const double q[4]);
bool rs_v3_finite(const double v[3]);
