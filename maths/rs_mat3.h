/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rs_mat3: 3x3 matrices as double[3][3], row major (a[row][column]).
 * Results first (rs_vec3.h says the kit's argument order); a result may be
 * the same array as an input.
 */
#pragma once

#include <stdbool.h>

void rs_m3_identity(double out[3][3]);
void rs_m3_mul(double out[3][3], const double a[3][3], const double b[3][3]);       /* a b */
void rs_m3_mul_v(double out[3], const double a[3][3], const double v[3]);           /* a v */
void rs_m3_transpose_mul_v(double out[3], const double a[3][3], const double v[3]); /* aᵀ v */
double rs_m3_det(const double a[3][3]);
/* False (out untouched) when a is singular or not finite. */
bool rs_m3_inverse(double out[3][3], const double a[3][3]);
/* Eigen-decomposition of the symmetric part of a: ascending w, eigenvector
 * k in column k of v. False when it did not converge. */
bool rs_m3_sym_eigen(double w[3], double v[3][3], const double a[3][3]);
/* The symmetric square root of a symmetric positive semi-definite matrix
 * (negative eigenvalues, from rounding, count as 0). */
bool rs_m3_sym_sqrt(double out[3][3], const double a[3][3]);
/* The rotation by angle |r| about r / |r| (Rodrigues), and back: the
 * rotation vector of a rotation matrix, angle in [0, pi]. */
void rs_m3_from_rotvec(double out[3][3], const double r[3]);
void rs_m3_to_rotvec(double out[3], const double R[3][3]);
