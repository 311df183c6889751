/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The maths kit: 3-vectors, 3x3 matrices, quaternions (Hamilton, scalar
 * first), small symmetric matrices (eigen, Cholesky) and least squares
 * (linear and Levenberg–Marquardt). One argument order throughout: results
 * first, then the inputs, then sizes and options.
 */
#pragma once

#include "rs_angle.h"
#include "rs_linalg.h"
#include "rs_lsq.h"
#include "rs_mat3.h"
#include "rs_quat.h"
#include "rs_vec3.h"
