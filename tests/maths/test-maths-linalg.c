/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Small symmetric matrices (eigen-decomposition, Cholesky) and the 3x3 helpers. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "../common/check.h"
#include "rs_maths.h"

static void test_eigen(void) {
  test_rng r = {11};
  for (size_t n = 1; n <= RS_LA_MAX; n++) {
    for (int trial = 0; trial < 20; trial++) {
      enum { N = RS_LA_MAX };
      double a[N * N], w[N], v[N * N];
      for (size_t i = 0; i < n; i++)
        for (size_t j = i; j < n; j++)
          a[i * n + j] = a[j * n + i] = test_normal(&r) * (trial % 3 ? 1 : 1e6);
      CHECK(rs_la_sym_eigen(w, v, a, n));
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
  double big[RS_LA_MAX + 1] = {0}, w[1], v[1];
  CHECK(!rs_la_sym_eigen(w, v, big, RS_LA_MAX + 1));
  CHECK(!rs_la_sym_eigen(w, v, big, 0));
}

static void test_cholesky(void) {
  test_rng r = {12};
  for (size_t n = 1; n <= RS_LA_MAX; n++) {
    enum { N = RS_LA_MAX };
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
    CHECK(rs_la_cholesky_solve(got, a, y, n));
    for (size_t i = 0; i < n; i++)
      CHECK_NEAR(got[i], x[i], 1e-8);
  }
  double indefinite[4] = {1, 2, 2, 1}, y2[2] = {1, 1}, x2[2], l2[4];
  CHECK(!rs_la_cholesky(l2, indefinite, 2));
  CHECK(!rs_la_spd_inverse(l2, indefinite, 2));
  CHECK(!rs_la_cholesky_solve(x2, indefinite, y2, 2));
}

/* l lᵀ = a with l lower triangular, and a a⁻¹ = I */
static void test_factor_and_inverse(void) {
  test_rng r = {13};
  for (size_t n = 1; n <= RS_LA_MAX; n++) {
    enum { N = RS_LA_MAX };
    double b[N * N], a[N * N] = {0}, l[N * N], inv[N * N];
    for (size_t i = 0; i < n * n; i++)
      b[i] = test_normal(&r);
    for (size_t i = 0; i < n; i++)
      for (size_t j = 0; j < n; j++) {
        for (size_t k = 0; k < n; k++)
          a[i * n + j] += b[i * n + k] * b[j * n + k];
        a[i * n + j] += i == j;
      }
    CHECK(rs_la_cholesky(l, a, n));
    CHECK(rs_la_spd_inverse(inv, a, n));
    for (size_t i = 0; i < n; i++)
      for (size_t j = 0; j < n; j++) {
        double ll = 0, ai = 0;
        for (size_t k = 0; k < n; k++) {
          ll += l[i * n + k] * l[j * n + k];
          ai += a[i * n + k] * inv[k * n + j];
        }
        if (j > i)
          CHECK(l[i * n + j] == 0);
        CHECK_NEAR(ll, a[i * n + j], 1e-12 * (double)n * a[i * n + i]);
        CHECK_NEAR(ai, i == j, 1e-9);
        CHECK_NEAR(inv[i * n + j], inv[j * n + i], 1e-12);
      }
  }
  double big[(RS_LA_MAX + 1) * (RS_LA_MAX + 1)] = {0}, l[1];
  CHECK(!rs_la_cholesky(l, big, RS_LA_MAX + 1));
}

static void test_m3(void) {
  double a[3][3] = {{4, 1, 0.5}, {1, 3, 0.2}, {0.5, 0.2, 2}}, inv[3][3], p[3][3], s[3][3];
  CHECK(rs_m3_inverse(inv, a));
  rs_m3_mul(p, a, inv);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      CHECK_NEAR(p[i][j], i == j, 1e-14);
  CHECK(rs_m3_sym_sqrt(s, a));
  rs_m3_mul(p, s, s);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      CHECK_NEAR(p[i][j], a[i][j], 1e-13);
      CHECK_NEAR(s[i][j], s[j][i], 1e-15);
    }
  CHECK_NEAR(rs_m3_det(a), 4 * (6 - 0.04) - 1 * (2 - 0.1) + 0.5 * (0.2 - 1.5), 1e-14);
  double sing[3][3] = {{1, 2, 3}, {2, 4, 6}, {0, 0, 1}};
  CHECK(!rs_m3_inverse(inv, sing));
  double v[3] = {3, 4, 12}, av[3];
  CHECK(rs_v3_norm(v) == 13);
  rs_m3_mul_v(av, a, v);
  CHECK_NEAR(av[0], 12 + 4 + 6, 1e-14);
  CHECK_NEAR(av[2], 1.5 + 0.8 + 24, 1e-14);
  double w[3], e[3][3];
  CHECK(rs_m3_sym_eigen(w, e, a));
  CHECK(w[0] <= w[1] && w[1] <= w[2]);
  CHECK_NEAR(w[0] + w[1] + w[2], 9, 1e-13); /* the trace */
  CHECK_NEAR(w[0] * w[1] * w[2], rs_m3_det(a), 1e-12);
  double id[3][3];
  rs_m3_identity(id);
  rs_m3_mul(p, a, id);
  CHECK(memcmp(p, a, sizeof p) == 0);
}

int main(void) {
  test_eigen();
  test_cholesky();
  test_factor_and_inverse();
  test_m3();
  printf("linalg: all checks passed\n");
  return 0;
}
