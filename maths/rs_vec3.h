/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rs_vec3: 3-vectors as double[3].
 *
 * The kit's one argument order (every header of maths/ keeps it): results
 * come first, then the inputs, then sizes and options, as in memcpy:
 * rs_v3_cross(out, a, b) is out = a × b. A result may be the same array as
 * an input unless a function says otherwise.
 */
#pragma once

#include <math.h>
#include <stdbool.h>

void rs_v3_set(double out[3], double x, double y, double z);
void rs_v3_copy(double out[3], const double a[3]);
void rs_v3_add(double out[3], const double a[3], const double b[3]);
void rs_v3_sub(double out[3], const double a[3], const double b[3]);
void rs_v3_scale(double out[3], const double a[3], double s);
void rs_v3_axpy(double out[3], double s, const double a[3]); /* out += s a */
static inline double rs_v3_dot(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
void rs_v3_cross(double out[3], const double a[3], const double b[3]);
static inline double rs_v3_norm(const double a[3]) { return sqrt(rs_v3_dot(a, a)); }
/* Normalise in place; returns the previous norm (0 leaves a unchanged). */
double rs_v3_normalize(double a[3]);
/* True when every component is finite. */
bool rs_v3_finite(const double a[3]);
