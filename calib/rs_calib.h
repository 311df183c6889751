/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rs_calib: one sensor calibration, the record every fit produces and every
 * consumer applies. The same shape serves the magnetometer, the
 * accelerometer and the gyro:
 *
 *     v_cal = alignment · matrix · (v_raw − offset)
 *
 * in the units of the input (µT, gauss, counts, m/s², g, rad/s... as the
 * caller stated them in `unit`). Vectors are in the body frame (x forward,
 * y right, z down) after the axis mapping `axes` (sensor -> body), which the
 * record keeps so the same mapping can be applied to new data.
 *
 * rs_calib_json.h writes and reads it as JSON (docs/calibration.md).
 */
#pragma once

#include <stdbool.h>
#include <stddef.h>

#include "rs_axes.h"

typedef enum { RS_CALIB_MAG = 0, RS_CALIB_ACCEL = 1, RS_CALIB_GYRO = 2 } rs_calib_kind;

#define RS_CALIB_MAX_REASONS 12
#define RS_CALIB_REASON_LEN 360

/* Sentences for the user: why a calibration was not accepted (reasons), or
 * what to know about it (notes). */
typedef struct {
  size_t n;
  char text[RS_CALIB_MAX_REASONS][RS_CALIB_REASON_LEN];
} rs_calib_text;

void rs_calib_text_add(rs_calib_text *t, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

typedef struct {
  rs_calib_kind kind;
  char method[24]; /* "ellipsoid", "sphere", "minmax", "six-face", "rest" */
  char unit[16];   /* unit of the input as stated ("uT", "gauss", "g", "m/s2", "rad/s",
                      "dps"...); "" when unknown */
  rs_axes axes;    /* sensor -> body mapping the input went through */
  double offset[3];
  double matrix[3][3];
  /* mag: the small rotation from the magnetometer's calibrated frame into
   * the accelerometer's (rs_mag_align.h); the identity when not fitted and
   * for the other kinds */
  double alignment[3][3];
  double alignment_deg; /* its angle; NAN when not fitted */
  /* mag: the calibrated field strength |v_cal| (input units); accel: the
   * gravity the fit scaled to (input units); gyro: 0 */
  double reference;
  double inclination_deg; /* mag: the field's dip below horizontal, NAN unknown */

  /* quality when fitted (NAN / 0 where it does not apply) */
  double residual_rms_pct; /* RMS of (|v_cal| − reference) / reference, in % */
  double coverage_pct;     /* mag: share of sphere regions with readings */
  double wobble_pct;       /* mag: how far the centre moves between data subsets */
  double axis_ratio;       /* mag: longest / shortest axis of the fitted ellipsoid */
  double condition;        /* condition number of the fit's normal matrix */
  double noise_rms[3];     /* accel, gyro: per-axis noise while still */
  size_t samples;          /* readings used */
  size_t outliers;         /* readings left out as not fitting */

  bool accepted;         /* every quality gate passed */
  rs_calib_text reasons; /* why not accepted */
  rs_calib_text notes;   /* other things worth knowing */
} rs_calib;

/* An identity calibration of a kind: offset 0, matrix I, axes identity,
 * metrics NAN, not accepted. */
void rs_calib_init(rs_calib *c, rs_calib_kind kind);

/* out = alignment · matrix · (raw − offset): the whole calibration, so
 * every user of a magnetometer calibration gets the alignment with it. raw
 * and out may be the same array. The
 * axis mapping is NOT applied: raw must already be in the body frame (use
 * rs_calib_apply_sensor for sensor-frame input). */
void rs_calib_apply(const rs_calib *c, const double raw[3], double out[3]);
/* out = alignment · matrix · (axes(sensor) − offset). */
void rs_calib_apply_sensor(const rs_calib *c, const double sensor[3], double out[3]);

/* "mag", "accel", "gyro"; and back (false when unknown). */
const char *rs_calib_kind_name(rs_calib_kind k);
bool rs_calib_kind_parse(const char *name, rs_calib_kind *out);
