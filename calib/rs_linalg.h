/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Small dense linear algebra for the calibration fits: 3x3 helpers, a
 * symmetric eigen-solver (cyclic Jacobi, n <= RS_CALIB_LA_MAX) and a damped
 * Cholesky solve. Matrices are row-major double arrays. Internal to calib/
 * (the GUI and the model have their own needs), but tested on its own: the
 * names carry calib's prefix (rs_calib_la_, rs_calib_m3_, rs_calib_v3_) so
 * they cannot clash with another library's vector helpers (gcs/model has
 * rs_v3_* of its own) in a program that links both.
 */
#pragma once

#include <stdbool.h>
#include <stddef.h>

#define RS_CALIB_LA_MAX 10

/* Eigen-decomposition of the symmetric n x n matrix a (row-major, only
 * read): w[n] eigenvalues in ascending order, v[n*n] with eigenvector k in
 * column k (v[i*n+k]). Returns false when it did not converge. */
bool rs_calib_la_sym_eigen(const double *a, size_t n, double *w, double *v);

/* Solve a x = b for a symmetric positive definite n x n matrix by Cholesky;
 * false when a is not positive definite (to working precision). */
bool rs_calib_la_cholesky_solve(const double *a, const double *b, size_t n, double *x);

/* 3x3 helpers */
void rs_calib_m3_mul(const double a[3][3], const double b[3][3], double out[3][3]);
void rs_calib_m3_mul_v(const double a[3][3], const double v[3], double out[3]);
double rs_calib_m3_det(const double a[3][3]);
bool rs_calib_m3_inverse(const double a[3][3], double out[3][3]);
void rs_calib_m3_identity(double out[3][3]);
/* Eigen-decomposition of a symmetric 3x3: ascending w, eigenvector k in
 * column k of v. */
bool rs_calib_m3_sym_eigen(const double a[3][3], double w[3], double v[3][3]);
/* The symmetric square root of a symmetric positive semi-definite matrix
 * (negative eigenvalues, from rounding, are clamped to 0). */
bool rs_calib_m3_sym_sqrt(const double a[3][3], double out[3][3]);

static inline double rs_calib_v3_dot(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
double rs_calib_v3_norm(const double a[3]);
