/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs_vec3.h"

void rs_v3_set(double out[3], double x, double y, double z) {
  out[0] = x;
  out[1] = y;
  out[2] = z;
}

void rs_v3_copy(double out[3], const double a[3]) {
  for (int i = 0; i < 3; i++)
    out[i] = a[i];
}

void rs_v3_add(double out[3], const double a[3], const double b[3]) {
  for (int i = 0; i < 3; i++)
    out[i] = a[i] + b[i];
}

void rs_v3_sub(double out[3], const double a[3], const double b[3]) {
  for (int i = 0; i < 3; i++)
    out[i] = a[i] - b[i];
}

void rs_v3_scale(double out[3], const double a[3], double s) {
  for (int i = 0; i < 3; i++)
    out[i] = a[i] * s;
}

void rs_v3_axpy(double out[3], double s, const double a[3]) {
  for (int i = 0; i < 3; i++)
    out[i] += s * a[i];
}

void rs_v3_cross(double out[3], const double a[3], const double b[3]) {
  double x = a[1] * b[2] - a[2] * b[1];
  double y = a[2] * b[0] - a[0] * b[2];
  double z = a[0] * b[1] - a[1] * b[0];
  out[0] = x;
  out[1] = y;
  out[2] = z;
}

double rs_v3_normalize(double a[3]) {
  double n = rs_v3_norm(a);
  if (n > 0.0)
    rs_v3_scale(a, a, 1.0 / n);
  return n;
}

bool rs_v3_finite(const double a[3]) { return isfinite(a[0]) && isfinite(a[1]) && isfinite(a[2]); }
