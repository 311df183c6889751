/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rs_quat: quaternions as double[4], rotations and Euler angles.
 *
 * Quaternions are Hamilton, scalar first (q[0] = w), and an attitude q
 * rotates body-frame vectors into the earth frame (NED): v_n = q v_b q*.
 * Euler angles are the aerospace Z-Y-X sequence: yaw psi, then pitch
 * theta, then roll phi, all in radians. Results first (rs_vec3.h).
 */
#pragma once

#include <math.h>
#include <stdbool.h>

#include "rs_angle.h"
#include "rs_vec3.h"

/* quaternions (4) */
void rs_q_identity(double q[4]);
void rs_q_copy(double out[4], const double q[4]);
void rs_q_mul(double out[4], const double a[4], const double b[4]); /* out = a b */
void rs_q_conj(double out[4], const double q[4]);
double rs_q_norm(const double q[4]);
/* Normalise in place, keeping the sign. Returns the previous norm; a zero or
 * non-finite quaternion becomes the identity. */
double rs_q_normalize(double q[4]);
/* The same rotation with w >= 0 (q and -q are one rotation). */
void rs_q_make_positive(double q[4]);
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
/* The rotation matrix R with v_n = R v_b (rs_mat3.h), and back (w >= 0). */
void rs_q_to_dcm(double R[3][3], const double q[4]);
void rs_q_from_dcm(double q[4], const double R[3][3]);

/* Euler Z-Y-X (radians). */
void rs_q_from_euler(double q[4], double roll, double pitch, double yaw);
/* Any of the results may be NULL. */
void rs_q_to_euler(double *roll, double *pitch, double *yaw, const double q[4]);

/* Time derivative of q for body rate w: qdot = 1/2 q (0, w). */
void rs_q_derivative(double qdot[4], const double q[4], const double w[3]);

/* Spherical interpolation between a and b (shortest path), u in [0, 1]. */
void rs_q_slerp(double out[4], const double a[4], const double b[4], double u);

/* Wrap an angle to (-pi, pi]. */
double rs_wrap_pi(double a);

/* True when every component is finite. */
bool rs_q_finite(const double q[4]);
