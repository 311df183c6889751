/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rs_axes: mapping a sensor's axes onto another frame, written as a spec such
 * as "x,-y,-z": the three comma-separated items are the output x, y and z,
 * each one input axis with an optional sign. So "x,-y,-z" means
 * out = (in.x, -in.y, -in.z). Every input axis must be used exactly once
 * (a signed permutation); anything else is an error.
 *
 * The rig's default chip -> body mapping is RS_AXES_DEFAULT, "x,-y,-z":
 * the MPU6050 and HMC5883L boards are mounted with chip x forward and chip z
 * up (so chip y points left), while the body frame is x forward, y right,
 * z down. The shared MPU6050 + HMC5883L recording uses the same chip axes.
 *
 * A mapping with determinant -1 mirrors the frame (swaps handedness); real
 * mountings never do that, so callers should warn (rs_axes_det tells).
 */
#pragma once

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "rs_error.h"

#define RS_AXES_DEFAULT "x,-y,-z"

typedef struct {
  int8_t axis[3]; /* out[i] = sign[i] * in[axis[i]]; 0, 1, 2 = input x, y, z */
  int8_t sign[3]; /* +1 or -1 */
} rs_axes;

/* The identity "x,y,z". */
rs_axes rs_axes_identity(void);
/* *a = the rig's default mapping RS_AXES_DEFAULT. */
void rs_axes_default(rs_axes *a);

/* Parse a spec: three items separated by commas, each [+|-](x|y|z), case
 * and blanks ignored. False with *a untouched and err (may be NULL) filled:
 * RS_ERR_SYNTAX, "bad axis mapping 'x,y,y': axis 'y' is used twice (...)". */
bool rs_axes_parse(const char *spec, rs_axes *a, rs_error *err);

/* Write the canonical spec ("x,-y,-z") into out, truncated to cap bytes
 * with its NUL; RS_AXES_SPEC_LEN always suffices. */
#define RS_AXES_SPEC_LEN 12
void rs_axes_format(const rs_axes *a, char *out, size_t cap);

/* out = a applied to in; in and out may be the same array. */
void rs_axes_apply(const rs_axes *a, const double in[3], double out[3]);

/* The mapping that applies `first`, then `then`. */
rs_axes rs_axes_compose(const rs_axes *first, const rs_axes *then);
/* The mapping that undoes a. */
rs_axes rs_axes_invert(const rs_axes *a);
/* The 3x3 matrix M with out = M in. */
void rs_axes_matrix(const rs_axes *a, double m[3][3]);
/* +1 for a rotation, -1 for a mirror. */
int rs_axes_det(const rs_axes *a);
bool rs_axes_equal(const rs_axes *a, const rs_axes *b);
