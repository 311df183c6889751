/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The fits' linear algebra: eigen-decomposition, Cholesky, 3x3 helpers. */
#include <math.h>
#include <stdio.h>

#include "../common/check.h"
#include "rs_linalg.h"

static void test_eigen(void) {
  test_rng r = {11};
  for (size_t n = 1; n <= RS_CALIB_LA_MAX; n++) {
    for (int trial = 0; trial < 20; trial++) {
      enum { N = RS_CALIB_LA_MAX };
      double a[N * N], w[N], v[N * N];
      for (size_t i = 0; i < n; i++)
        for (size_t j = i; j < n; j++)
          a[i * n + j] = a[j * n + i] = test_normal(&r) * (trial % 3 ? 1 : 1e6);
      CHECK(rs_calib_la_sym_eigen(a, n, w, v));
      double scale = 0;
      for (size_t i = 0; i < n * n; i++)
        scale = fmax(scale, fabs(a[i]));
      for (size_t k = 0; k < n; k++) {
        if (k)
          CHECK(w[k] >= w[k - 1]);
        /* A v = w v, and v orthonormal */
        for (size_t i = 0; i < n; i++) {
          double s = 0;
          for (size_t j = 0; j < n; j++)
            s += a[i * n + j] * v[j * n + k];
          CHECK_NEAR(s, w[k] * v[i * n + k], 1e-10 * scale * (double)n);
        }
        for (size_t l = 0; l < n; l++) {
          double d = 0;
          for (size_t i = 0; i < n; i++)
            d += v[i * n + k] * v[i * n + l];
          CHECK_NEAR(d, k == l ? 1 : 0, 1e-12 * (double)n);
        }
      }
    }
  }
  double big[RS_CALIB_LA_MAX + 1] = {0}, w[1], v[1];
  CHECK(!rs_calib_la_sym_eigen(big, RS_CALIB_LA_MAX + 1, w, v));
  CHECK(!rs_calib_la_sym_eigen(big, 0, w, v));
}

static void test_cholesky(void) {
  test_rng r = {12};
  for (size_t n = 1; n <= RS_CALIB_LA_MAX; n++) {
    enum { N = RS_CALIB_LA_MAX };
    double b[N * N], a[N * N] = {0}, x[N], y[N], got[N];
    for (size_t i = 0; i < n * n; i++)
      b[i] = test_normal(&r);
    for (size_t i = 0; i < n; i++) /* a = b b' + I is positive definite */
      for (size_t j = 0; j < n; j++) {
        for (size_t k = 0; k < n; k++)
          a[i * n + j] += b[i * n + k] * b[j * n + k];
        a[i * n + j] += i == j;
      }
    for (size_t i = 0; i < n; i++)
      x[i] = test_normal(&r);
    for (size_t i = 0; i < n; i++) {
      y[i] = 0;
      for (size_t j = 0; j < n; j++)
        y[i] += a[i * n + j] * x[j];
    }
    CHECK(rs_calib_la_cholesky_solve(a, y, n, got));
    for (size_t i = 0; i < n; i++)
      CHECK_NEAR(got[i], x[i], 1e-8);
  }
  double indefinite[4] = {1, 2, 2, 1}, y2[2] = {1, 1}, x2[2];
  CHECK(!rs_calib_la_cholesky_solve(indefinite, y2, 2, x2));
}

static void test_m3(void) {
  double a[3][3] = {{4, 1, 0.5}, {1, 3, 0.2}, {0.5, 0.2, 2}}, inv[3][3], p[3][3], s[3][3];
  CHECK(rs_calib_m3_inverse(a, inv));
  rs_calib_m3_mul(a, inv, p);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      CHECK_NEAR(p[i][j], i == j, 1e-14);
  CHECK(rs_calib_m3_sym_sqrt(a, s));
  rs_calib_m3_mul(s, s, p);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      CHECK_NEAR(p[i][j], a[i][j], 1e-13);
      CHECK_NEAR(s[i][j], s[j][i], 1e-15);
    }
  CHECK_NEAR(rs_calib_m3_det(a), 4 * (6 - 0.04) - 1 * (2 - 0.1) + 0.5 * (0.2 - 1.5), 1e-14);
  double sing[3][3] = {{1, 2, 3}, {2, 4, 6}, {0, 0, 1}};
  CHECK(!rs_calib_m3_inverse(sing, inv));
  double v[3] = {3, 4, 12};
  CHECK(rs_calib_v3_norm(v) == 13);
}

int main(void) {
  test_eigen();
  test_cholesky();
  test_m3();
  printf("linalg: all checks passed\n");
  return 0;
}
