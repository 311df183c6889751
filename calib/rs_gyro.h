/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Gyroscope bias at rest: the mean rate while the rig sits still (on a
 * table, not held) is the zero-rate offset,
 *
 *     w_cal = w_raw − offset      (matrix = identity)
 *
 * Readings count only while the stillness window (rs_still.h) is still, for
 * the gyro and, when given, the accelerometer.
 */
#pragma once

#include <stdbool.h>
#include <stddef.h>

#include "rs_calib.h"
#include "rs_still.h"

typedef struct {
  const char *unit;       /* "rad/s" (default) or "dps" */
  size_t samples;         /* still readings to average (default 200) */
  size_t window;          /* stillness window (default 20) */
  double still_tolerance; /* per-axis gyro std while still, input unit; 0: 0.01 rad/s */
  double accel_tolerance; /* per-axis accel std while still, accel's unit; 0: 1.5 % of |f| */
} rs_gyro_config;

void rs_gyro_config_default(rs_gyro_config *c);

typedef struct {
  bool still;      /* the window is full and still */
  bool counted;    /* this reading was averaged in */
  double progress; /* 0..1 */
  bool complete;
} rs_gyro_status;

typedef struct {
  rs_gyro_config cfg;
  double tol, unit_per_rad; /* input units per rad/s */
  rs_still gyr, acc;
  bool have_accel;
  size_t offered, moving, count;
  double sum[3], sumsq[3];
} rs_gyro_bias;

void rs_gyro_bias_init(rs_gyro_bias *c, const rs_gyro_config *cfg);
/* One gyro reading w (body frame), with the specific force f when
 * available (NULL otherwise). */
rs_gyro_status rs_gyro_bias_add(rs_gyro_bias *c, const double w[3], const double f[3]);
/* Fill out (kind gyro, method "rest"); reasons when too few still readings
 * were seen. Returns out->accepted. */
bool rs_gyro_bias_fit(const rs_gyro_bias *c, rs_calib *out);
