/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "sim_math.h"

#include <math.h>

void sim_v3_set(double v[3], double x, double y, double z) {
  v[0] = x;
  v[1] = y;
  v[2] = z;
}

double sim_v3_dot(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

double sim_v3_norm(const double a[3]) { return sqrt(sim_v3_dot(a, a)); }

void sim_v3_cross(const double a[3], const double b[3], double out[3]) {
  double x = a[1] * b[2] - a[2] * b[1];
  double y = a[2] * b[0] - a[0] * b[2];
  double z = a[0] * b[1] - a[1] * b[0];
  sim_v3_set(out, x, y, z);
}

void sim_m3_mul_v(const double m[3][3], const double v[3], double out[3]) {
  double r[3];
  for (int i = 0; i < 3; i++)
    r[i] = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2];
  sim_v3_set(out, r[0], r[1], r[2]);
}

sim_quat sim_q_mul(sim_quat a, sim_quat b) {
  sim_quat r = {
      a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
      a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
      a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
  };
  return r;
}

sim_quat sim_q_conj(sim_quat q) {
  sim_quat r = {q.w, -q.x, -q.y, -q.z};
  return r;
}

sim_quat sim_q_normalise(sim_quat q) {
  double n = sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  sim_quat r = {q.w / n, q.x / n, q.y / n, q.z / n};
  /* keep the scalar part non-negative: one sign per rotation in the CSV */
  if (r.w < 0) {
    r.w = -r.w;
    r.x = -r.x;
    r.y = -r.y;
    r.z = -r.z;
  }
  return r;
}

sim_quat sim_q_axis_angle(double ax, double ay, double az, double angle) {
  double s = sin(angle / 2);
  sim_quat r = {cos(angle / 2), ax * s, ay * s, az * s};
  return r;
}

sim_quat sim_q_from_euler(double roll, double pitch, double yaw) {
  sim_quat qz = sim_q_axis_angle(0, 0, 1, yaw);
  sim_quat qy = sim_q_axis_angle(0, 1, 0, pitch);
  sim_quat qx = sim_q_axis_angle(1, 0, 0, roll);
  return sim_q_mul(sim_q_mul(qz, qy), qx);
}

void sim_q_to_euler(sim_quat q, double *roll, double *pitch, double *yaw) {
  *roll = atan2(2 * (q.w * q.x + q.y * q.z), 1 - 2 * (q.x * q.x + q.y * q.y));
  double s = 2 * (q.w * q.y - q.z * q.x);
  *pitch = s >= 1 ? SIM_PI / 2 : s <= -1 ? -SIM_PI / 2 : asin(s);
  *yaw = atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z));
}

void sim_q_rotate(sim_quat q, const double v[3], double out[3]) {
  sim_quat p = {0, v[0], v[1], v[2]};
  sim_quat r = sim_q_mul(sim_q_mul(q, p), sim_q_conj(q));
  sim_v3_set(out, r.x, r.y, r.z);
}

void sim_q_rotate_inv(sim_quat q, const double v[3], double out[3]) {
  sim_q_rotate(sim_q_conj(q), v, out);
}
