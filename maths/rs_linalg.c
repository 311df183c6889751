/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs_linalg.h"

#include <math.h>
#include <string.h>

bool rs_la_sym_eigen(double *w, double *v, const double *a_in, size_t n) {
  if (n == 0 || n > RS_LA_MAX)
    return false;
  double a[RS_LA_MAX * RS_LA_MAX];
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

bool rs_la_cholesky(double *l, const double *a, size_t n) {
  if (n == 0 || n > RS_LA_MAX)
    return false;
  memset(l, 0, n * n * sizeof *l);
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
  return true;
}

bool rs_la_cholesky_solve(double *x, const double *a, const double *b, size_t n) {
  double l[RS_LA_MAX * RS_LA_MAX];
  if (!rs_la_cholesky(l, a, n))
    return false;
  double y[RS_LA_MAX]; /* l y = b, then lᵀ x = y */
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

bool rs_la_spd_inverse(double *inv, const double *a, size_t n) {
  double l[RS_LA_MAX * RS_LA_MAX], li[RS_LA_MAX * RS_LA_MAX] = {0};
  if (!rs_la_cholesky(l, a, n))
    return false;
  for (size_t j = 0; j < n; j++) { /* li = l^-1, lower triangular */
    li[j * n + j] = 1.0 / l[j * n + j];
    for (size_t i = j + 1; i < n; i++) {
      double s = 0.0;
      for (size_t m = j; m < i; m++)
        s -= l[i * n + m] * li[m * n + j];
      li[i * n + j] = s / l[i * n + i];
    }
  }
  for (size_t i = 0; i < n; i++) /* a^-1 = liᵀ li */
    for (size_t j = 0; j < n; j++) {
      double s = 0.0;
      for (size_t m = (i > j ? i : j); m < n; m++)
        s += li[m * n + i] * li[m * n + j];
      inv[i * n + j] = s;
    }
  return true;
}
