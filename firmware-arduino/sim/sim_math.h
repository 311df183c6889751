/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Small vector and quaternion helpers for the emulated board's truth
 * motion. Quaternions are Hamilton, scalar first, and rotate body-frame
 * vectors into the earth frame (NED): v_ned = q * v_body * conj(q).
 */
#ifndef SIM_MATH_H
#define SIM_MATH_H

#define SIM_PI 3.14159265358979323846
#define SIM_DEG (SIM_PI / 180.0)
#define SIM_G 9.80665 /* standard gravity, m/s^2 */

typedef struct {
  double w, x, y, z;
} sim_quat;

void sim_v3_set(double v[3], double x, double y, double z);
double sim_v3_dot(const double a[3], const double b[3]);
double sim_v3_norm(const double a[3]);
void sim_v3_cross(const double a[3], const double b[3], double out[3]);
void sim_m3_mul_v(const double m[3][3], const double v[3], double out[3]);

sim_quat sim_q_mul(sim_quat a, sim_quat b);
sim_quat sim_q_conj(sim_quat q);
sim_quat sim_q_normalise(sim_quat q);
/* Rotation of angle (rad) about a unit axis. */
sim_quat sim_q_axis_angle(double ax, double ay, double az, double angle);
/* Aerospace Z-Y-X Euler angles (yaw psi, pitch theta, roll phi), rad. */
sim_quat sim_q_from_euler(double roll, double pitch, double yaw);
void sim_q_to_euler(sim_quat q, double *roll, double *pitch, double *yaw);
/* body -> earth and earth -> body rotations of a vector */
void sim_q_rotate(sim_quat q, const double v[3], double out[3]);
void sim_q_rotate_inv(sim_quat q, const double v[3], double out[3]);

#endif
