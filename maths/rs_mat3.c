/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs_mat3.h"

#include <math.h>
#include <string.h>

#include "rs_linalg.h"

void rs_m3_identity(double out[3][3]) {
  memset(out, 0, 9 * sizeof(double));
  out[0][0] = out[1][1] = out[2][2] = 1;
}

void rs_m3_mul(double out[3][3], const double a[3][3], const double b[3][3]) {
  double t[3][3];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      t[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
  memcpy(out, t, sizeof t);
}

void rs_m3_mul_v(double out[3], const double a[3][3], const double v[3]) {
  double t[3];
  for (int i = 0; i < 3; i++)
    t[i] = a[i][0] * v[0] + a[i][1] * v[1] + a[i][2] * v[2];
  memcpy(out, t, sizeof t);
}

void rs_m3_transpose_mul_v(double out[3], const double a[3][3], const double v[3]) {
  double t[3];
  for (int i = 0; i < 3; i++)
    t[i] = a[0][i] * v[0] + a[1][i] * v[1] + a[2][i] * v[2];
  memcpy(out, t, sizeof t);
}

double rs_m3_det(const double a[3][3]) {
  return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
         a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
         a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
}

bool rs_m3_inverse(double out[3][3], const double a[3][3]) {
  double d = rs_m3_det(a);
  if (!(fabs(d) > 0) || !isfinite(d))
    return false;
  double t[3][3];
  t[0][0] = (a[1][1] * a[2][2] - a[1][2] * a[2][1]) / d;
  t[0][1] = (a[0][2] * a[2][1] - a[0][1] * a[2][2]) / d;
  t[0][2] = (a[0][1] * a[1][2] - a[0][2] * a[1][1]) / d;
  t[1][0] = (a[1][2] * a[2][0] - a[1][0] * a[2][2]) / d;
  t[1][1] = (a[0][0] * a[2][2] - a[0][2] * a[2][0]) / d;
  t[1][2] = (a[0][2] * a[1][0] - a[0][0] * a[1][2]) / d;
  t[2][0] = (a[1][0] * a[2][1] - a[1][1] * a[2][0]) / d;
  t[2][1] = (a[0][1] * a[2][0] - a[0][0] * a[2][1]) / d;
  t[2][2] = (a[0][0] * a[1][1] - a[0][1] * a[1][0]) / d;
  memcpy(out, t, sizeof t);
  return true;
}

bool rs_m3_sym_eigen(double w[3], double v[3][3], const double a[3][3]) {
  double flat[9], vf[9];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      flat[i * 3 + j] = 0.5 * (a[i][j] + a[j][i]);
  bool ok = rs_la_sym_eigen(w, vf, flat, 3);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      v[i][j] = vf[i * 3 + j];
  return ok;
}

bool rs_m3_sym_sqrt(double out[3][3], const double a[3][3]) {
  double w[3], v[3][3];
  if (!rs_m3_sym_eigen(w, v, a))
    return false;
  double s[3];
  for (int k = 0; k < 3; k++)
    s[k] = w[k] > 0 ? sqrt(w[k]) : 0;
  for (int i = 0; i < 3; i++)
    for (int j = i; j < 3; j++)
      out[i][j] = out[j][i] =
          v[i][0] * s[0] * v[j][0] + v[i][1] * s[1] * v[j][1] + v[i][2] * s[2] * v[j][2];
  return true;
}

void rs_m3_from_rotvec(double R[3][3], const double r[3]) {
  double th = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  double k[3] = {0, 0, 1};
  if (th > 0)
    for (int i = 0; i < 3; i++)
      k[i] = r[i] / th;
  double c = cos(th), s = sin(th), C = 1 - c;
  R[0][0] = c + k[0] * k[0] * C;
  R[0][1] = k[0] * k[1] * C - k[2] * s;
  R[0][2] = k[0] * k[2] * C + k[1] * s;
  R[1][0] = k[1] * k[0] * C + k[2] * s;
  R[1][1] = c + k[1] * k[1] * C;
  R[1][2] = k[1] * k[2] * C - k[0] * s;
  R[2][0] = k[2] * k[0] * C - k[1] * s;
  R[2][1] = k[2] * k[1] * C + k[0] * s;
  R[2][2] = c + k[2] * k[2] * C;
}

void rs_m3_to_rotvec(double out[3], const double R[3][3]) {
  double tr = (R[0][0] + R[1][1] + R[2][2] - 1) / 2;
  double th = acos(fmax(-1, fmin(1, tr)));
  double ax[3] = {R[2][1] - R[1][2], R[0][2] - R[2][0], R[1][0] - R[0][1]};
  double s = 2 * sin(th);
  /* the skew part is 2 sin θ · axis; near a half turn it vanishes and the
   * axis is lost (the alignments that use this turn by a few degrees) */
  for (int a = 0; a < 3; a++)
    out[a] = s > 1e-12 ? ax[a] / s * th : ax[a] / 2;
}
