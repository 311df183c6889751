/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs_linalg.h"

#include <math.h>
#include <string.h>

bool rs_calib_la_sym_eigen(const double *a_in, size_t n, double *w, double *v) {
  if (n == 0 || n > RS_CALIB_LA_MAX)
    return false;
  double a[RS_CALIB_LA_MAX * RS_CALIB_LA_MAX];
  memcpy(a, a_in, n * n * sizeof *a);
  for (size_t i = 0; i < n; i++)
    for (size_t j = 0; j < n; j++)
      v[i * n + j] = i == j;
  bool converged = false;
  for (int sweep = 0; sweep < 100; sweep++) {
    double off = 0, diag = 0;
    for (size_t i = 0; i < n; i++) {
      diag += a[i * n + i] * a[i * n + i];
      for (size_t j = i + 1; j < n; j++)
        off += a[i * n + j] * a[i * n + j];
    }
    if (off <= 1e-30 * diag || off == 0) {
      converged = true;
      break;
    }
    for (size_t p = 0; p < n; p++)
      for (size_t q = p + 1; q < n; q++) {
        double apq = a[p * n + q];
        if (apq == 0)
          continue;
        double app = a[p * n + p], aqq = a[q * n + q];
        /* rotation angle that zeroes a[p][q] (the stable form) */
        double theta = (aqq - app) / (2 * apq);
        double t = (theta >= 0 ? 1 : -1) / (fabs(theta) + sqrt(theta * theta + 1));
        double c = 1 / sqrt(t * t + 1), s = t * c;
        for (size_t k = 0; k < n; k++) {
          double akp = a[k * n + p], akq = a[k * n + q];
          a[k * n + p] = c * akp - s * akq;
          a[k * n + q] = s * akp + c * akq;
        }
        for (size_t k = 0; k < n; k++) {
          double apk = a[p * n + k], aqk = a[q * n + k];
          a[p * n + k] = c * apk - s * aqk;
          a[q * n + k] = s * apk + c * aqk;
        }
        for (size_t k = 0; k < n; k++) {
          double vkp = v[k * n + p], vkq = v[k * n + q];
          v[k * n + p] = c * vkp - s * vkq;
          v[k * n + q] = s * vkp + c * vkq;
        }
      }
  }
  for (size_t i = 0; i < n; i++)
    w[i] = a[i * n + i];
  /* ascending order, columns of v along */
  for (size_t i = 0; i + 1 < n; i++) {
    size_t m = i;
    for (size_t j = i + 1; j < n; j++)
      if (w[j] < w[m])
        m = j;
    if (m == i)
      continue;
    double t = w[i];
    w[i] = w[m];
    w[m] = t;
    for (size_t k = 0; k < n; k++) {
      t = v[k * n + i];
      v[k * n + i] = v[k * n + m];
      v[k * n + m] = t;
    }
  }
  return converged;
}

bool rs_calib_la_cholesky_solve(const double *a, const double *b, size_t n, double *x) {
  if (n == 0 || n > RS_CALIB_LA_MAX)
    return false;
  double l[RS_CALIB_LA_MAX * RS_CALIB_LA_MAX] = {0};
  for (size_t i = 0; i < n; i++) {
    for (size_t j = 0; j <= i; j++) {
      double s = a[i * n + j];
      for (size_t k = 0; k < j; k++)
        s -= l[i * n + k] * l[j * n + k];
      if (i == j) {
        if (!(s > 0))
          return false;
        l[i * n + i] = sqrt(s);
      } else {
        l[i * n + j] = s / l[j * n + j];
      }
    }
  }
  double y[RS_CALIB_LA_MAX];
  for (size_t i = 0; i < n; i++) {
    double s = b[i];
    for (size_t k = 0; k < i; k++)
      s -= l[i * n + k] * y[k];
    y[i] = s / l[i * n + i];
  }
  for (size_t i = n; i-- > 0;) {
    double s = y[i];
    for (size_t k = i + 1; k < n; k++)
      s -= l[k * n + i] * x[k];
    x[i] = s / l[i * n + i];
  }
  return true;
}

void rs_calib_m3_mul(const double a[3][3], const double b[3][3], double out[3][3]) {
  double t[3][3];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      t[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
  memcpy(out, t, sizeof t);
}

void rs_calib_m3_mul_v(const double a[3][3], const double v[3], double out[3]) {
  double t[3];
  for (int i = 0; i < 3; i++)
    t[i] = a[i][0] * v[0] + a[i][1] * v[1] + a[i][2] * v[2];
  memcpy(out, t, sizeof t);
}

double rs_calib_m3_det(const double a[3][3]) {
  return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
         a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
         a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
}

bool rs_calib_m3_inverse(const double a[3][3], double out[3][3]) {
  double d = rs_calib_m3_det(a);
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

void rs_calib_m3_identity(double out[3][3]) {
  memset(out, 0, 9 * sizeof(double));
  out[0][0] = out[1][1] = out[2][2] = 1;
}

bool rs_calib_m3_sym_eigen(const double a[3][3], double w[3], double v[3][3]) {
  double flat[9], vf[9];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      flat[i * 3 + j] = 0.5 * (a[i][j] + a[j][i]);
  bool ok = rs_calib_la_sym_eigen(flat, 3, w, vf);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      v[i][j] = vf[i * 3 + j];
  return ok;
}

bool rs_calib_m3_sym_sqrt(const double a[3][3], double out[3][3]) {
  double w[3], v[3][3];
  if (!rs_calib_m3_sym_eigen(a, w, v))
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

double rs_calib_v3_norm(const double a[3]) { return sqrt(rs_calib_v3_dot(a, a)); }
