/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rs_linalg: small dense symmetric matrices, n x n with n <= RS_LA_MAX, as
 * row-major double arrays (a[i * n + j]): the eigen-decomposition (cyclic
 * Jacobi) and Cholesky's factor, solve and inverse. Results first
 * (rs_vec3.h); the inputs are only read.
 */
#pragma once

#include <stdbool.h>
#include <stddef.h>

#define RS_LA_MAX 10

/* w[n] the eigenvalues of the symmetric a in ascending order, v[n*n] with
 * eigenvector k in column k (v[i*n+k]). False when it did not converge. */
bool rs_la_sym_eigen(double *w, double *v, const double *a, size_t n);

/* The lower triangular l with a = l lᵀ (its upper triangle is zeroed);
 * false when a is not positive definite (to working precision). */
bool rs_la_cholesky(double *l, const double *a, size_t n);
/* x with a x = b, a symmetric positive definite; false when it is not. */
bool rs_la_cholesky_solve(double *x, const double *a, const double *b, size_t n);
/* The inverse of the symmetric positive definite a; false when it is not. */
bool rs_la_spd_inverse(double *inv, const double *a, size_t n);
