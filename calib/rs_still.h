/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Stillness detector: the last `window` vectors, their per-axis mean and
 * standard deviation. Still means every axis's deviation is below the
 * tolerance over a full window. Used by the accelerometer and gyro
 * calibrations (a rig placed on a table, not held).
 */
#pragma once

#include <stdbool.h>
#include <stddef.h>

#define RS_STILL_MAX_WINDOW 512

typedef struct {
  size_t window, n, head;
  double buf[RS_STILL_MAX_WINDOW][3];
} rs_still;

/* window 2..RS_STILL_MAX_WINDOW (clamped). */
void rs_still_init(rs_still *s, size_t window);
void rs_still_reset(rs_still *s);
void rs_still_add(rs_still *s, const double v[3]);
/* Whether the window is full; mean and std (either may be NULL) of it. */
bool rs_still_stats(const rs_still *s, double mean[3], double std[3]);
/* Full and every axis's std < tol. */
bool rs_still_is_still(const rs_still *s, double tol);
