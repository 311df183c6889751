/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs_quat.h"

#include <math.h>

#include "rs_vec3.h"

void rs_q_identity(double q[4]) {
  q[0] = 1.0;
  q[1] = q[2] = q[3] = 0.0;
}

void rs_q_copy(double out[4], const double q[4]) {
  for (int i = 0; i < 4; i++)
    out[i] = q[i];
}

void rs_q_mul(double out[4], const double a[4], const double b[4]) {
  double w = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
  double x = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
  double y = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
  double z = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
  out[0] = w;
  out[1] = x;
  out[2] = y;
  out[3] = z;
}

void rs_q_conj(double out[4], const double q[4]) {
  out[0] = q[0];
  out[1] = -q[1];
  out[2] = -q[2];
  out[3] = -q[3];
}

double rs_q_norm(const double q[4]) {
  return sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
}

void rs_q_make_positive(double q[4]) {
  if (q[0] < 0)
    for (int i = 0; i < 4; i++)
      q[i] = -q[i];
}

double rs_q_normalize(double q[4]) {
  double n = rs_q_norm(q);
  if (n > 0.0 && isfinite(n)) {
    for (int i = 0; i < 4; i++)
      q[i] /= n;
  } else {
    rs_q_identity(q);
  }
  return n;
}

/* v' = v + 2w (u x v) + 2 u x (u x v), u the vector part: cheaper than two
 * quaternion products. */
void rs_q_rotate(double out[3], const double q[4], const double v[3]) {
  const double u[3] = {q[1], q[2], q[3]};
  double t[3], t2[3];
  rs_v3_cross(t, u, v);
  rs_v3_scale(t, t, 2.0);
  rs_v3_cross(t2, u, t);
  for (int i = 0; i < 3; i++)
    out[i] = v[i] + q[0] * t[i] + t2[i];
}

void rs_q_rotate_inv(double out[3], const double q[4], const double v[3]) {
  double c[4];
  rs_q_conj(c, q);
  rs_q_rotate(out, c, v);
}

void rs_q_from_rotvec(double q[4], const double r[3]) {
  double a = rs_v3_norm(r);
  double h = 0.5 * a;
  /* sin(h)/a by its series near zero keeps tiny rotations exact */
  double s = a > 1e-8 ? sin(h) / a : 0.5 - a * a / 48.0;
  q[0] = cos(h);
  q[1] = r[0] * s;
  q[2] = r[1] * s;
  q[3] = r[2] * s;
}

void rs_q_to_rotvec(double r[3], const double q[4]) {
  double w = q[0], x = q[1], y = q[2], z = q[3];
  if (w < 0) {
    w = -w;
    x = -x;
    y = -y;
    z = -z;
  }
  double s = sqrt(x * x + y * y + z * z);
  double a = 2.0 * atan2(s, w);
  double k = s > 1e-12 ? a / s : 2.0 / (w > 0 ? w : 1.0);
  r[0] = x * k;
  r[1] = y * k;
  r[2] = z * k;
}

double rs_q_angle(const double q[4]) {
  double s = sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  return 2.0 * atan2(s, fabs(q[0]));
}

void rs_q_from_axis_angle(double q[4], const double axis[3], double angle) {
  double r[3];
  double n = rs_v3_norm(axis);
  if (n <= 0.0) {
    rs_q_identity(q);
    return;
  }
  rs_v3_scale(r, axis, angle / n);
  rs_q_from_rotvec(q, r);
}

void rs_q_from_two_vectors(double q[4], const double a[3], const double b[3]) {
  double c[3];
  rs_v3_cross(c, a, b);
  double d = rs_v3_dot(a, b);
  double na = rs_v3_norm(a), nb = rs_v3_norm(b);
  double w = na * nb + d;
  if (w < 1e-12 * na * nb) {
    /* opposite vectors: turn by pi about any axis normal to a */
    double t[3] = {1, 0, 0};
    if (fabs(a[0]) > fabs(a[2]))
      rs_v3_set(t, 0, 0, 1);
    rs_v3_cross(c, a, t);
    q[0] = 0.0;
    q[1] = c[0];
    q[2] = c[1];
    q[3] = c[2];
  } else {
    q[0] = w;
    q[1] = c[0];
    q[2] = c[1];
    q[3] = c[2];
  }
  rs_q_normalize(q);
}

void rs_q_to_dcm(double R[3][3], const double q[4]) {
  double w = q[0], x = q[1], y = q[2], z = q[3];
  R[0][0] = 1 - 2 * (y * y + z * z);
  R[0][1] = 2 * (x * y - w * z);
  R[0][2] = 2 * (x * z + w * y);
  R[1][0] = 2 * (x * y + w * z);
  R[1][1] = 1 - 2 * (x * x + z * z);
  R[1][2] = 2 * (y * z - w * x);
  R[2][0] = 2 * (x * z - w * y);
  R[2][1] = 2 * (y * z + w * x);
  R[2][2] = 1 - 2 * (x * x + y * y);
}

/* Shepperd's method: pick the largest diagonal term for stability. */
void rs_q_from_dcm(double q[4], const double M[3][3]) {
  double tr = M[0][0] + M[1][1] + M[2][2];
  if (tr > M[0][0] && tr > M[1][1] && tr > M[2][2]) {
    double s = 2.0 * sqrt(1.0 + tr);
    q[0] = 0.25 * s;
    q[1] = (M[2][1] - M[1][2]) / s;
    q[2] = (M[0][2] - M[2][0]) / s;
    q[3] = (M[1][0] - M[0][1]) / s;
  } else if (M[0][0] > M[1][1] && M[0][0] > M[2][2]) {
    double s = 2.0 * sqrt(1.0 + M[0][0] - M[1][1] - M[2][2]);
    q[0] = (M[2][1] - M[1][2]) / s;
    q[1] = 0.25 * s;
    q[2] = (M[0][1] + M[1][0]) / s;
    q[3] = (M[0][2] + M[2][0]) / s;
  } else if (M[1][1] > M[2][2]) {
    double s = 2.0 * sqrt(1.0 + M[1][1] - M[0][0] - M[2][2]);
    q[0] = (M[0][2] - M[2][0]) / s;
    q[1] = (M[0][1] + M[1][0]) / s;
    q[2] = 0.25 * s;
    q[3] = (M[1][2] + M[2][1]) / s;
  } else {
    double s = 2.0 * sqrt(1.0 + M[2][2] - M[0][0] - M[1][1]);
    q[0] = (M[1][0] - M[0][1]) / s;
    q[1] = (M[0][2] + M[2][0]) / s;
    q[2] = (M[1][2] + M[2][1]) / s;
    q[3] = 0.25 * s;
  }
  rs_q_make_positive(q);
  rs_q_normalize(q);
}

void rs_q_from_euler(double q[4], double roll, double pitch, double yaw) {
  double cr = cos(0.5 * roll), sr = sin(0.5 * roll);
  double cp = cos(0.5 * pitch), sp = sin(0.5 * pitch);
  double cy = cos(0.5 * yaw), sy = sin(0.5 * yaw);
  q[0] = cy * cp * cr + sy * sp * sr;
  q[1] = cy * cp * sr - sy * sp * cr;
  q[2] = cy * sp * cr + sy * cp * sr;
  q[3] = sy * cp * cr - cy * sp * sr;
}

void rs_q_to_euler(double *roll, double *pitch, double *yaw, const double q[4]) {
  double w = q[0], x = q[1], y = q[2], z = q[3];
  double sp = 2.0 * (w * y - x * z);
  if (sp > 1.0)
    sp = 1.0;
  if (sp < -1.0)
    sp = -1.0;
  if (roll)
    *roll = atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y));
  if (pitch)
    *pitch = asin(sp);
  if (yaw)
    *yaw = atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

void rs_q_derivative(double qdot[4], const double q[4], const double w[3]) {
  const double p[4] = {0.0, w[0], w[1], w[2]};
  rs_q_mul(qdot, q, p);
  for (int i = 0; i < 4; i++)
    qdot[i] *= 0.5;
}

void rs_q_slerp(double out[4], const double a[4], const double b[4], double u) {
  double bb[4];
  double d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  double sign = d < 0 ? -1.0 : 1.0;
  for (int i = 0; i < 4; i++)
    bb[i] = sign * b[i];
  d = fabs(d);
  if (d > 0.9995) {
    for (int i = 0; i < 4; i++)
      out[i] = a[i] + u * (bb[i] - a[i]);
    rs_q_normalize(out);
    return;
  }
  double th = acos(d);
  double s = sin(th);
  double ka = sin((1.0 - u) * th) / s, kb = sin(u * th) / s;
  for (int i = 0; i < 4; i++)
    out[i] = ka * a[i] + kb * bb[i];
  rs_q_normalize(out);
}

double rs_wrap_pi(double a) {
  if (!isfinite(a))
    return a;
  a = fmod(a + RS_PI, 2.0 * RS_PI);
  if (a <= 0.0)
    a += 2.0 * RS_PI;
  return a - RS_PI;
}

bool rs_q_finite(const double q[4]) {
  return isfinite(q[0]) && isfinite(q[1]) && isfinite(q[2]) && isfinite(q[3]);
}
