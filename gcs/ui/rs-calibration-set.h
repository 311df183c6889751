/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The calibrations the live views use: at most one magnetometer, one
 * accelerometer and one gyro calibration (the newest accepted ones in the
 * library, or what the wizard just fitted), and the declination. They
 * reach the views through two callbacks of the telemetry view:
 *  - the IMU one corrects each IMU block's specific force, rate and delta
 *    angle (calib's rs_calib_apply through the model's
 *    rs_model_input_calibrate, as `rigscope-cli model --calib` does), which
 *    the attitude, the compass's tilt and optionally the charts then use;
 *  - the heading one applies the magnetometer calibration and computes
 *    calib's tilt-compensated heading from the corrected specific force.
 * No maths of its own.
 */
#pragma once

#include <glib.h>

#include "rs-compass.h"
#include "rs-sample.h"
#include "rs_calib.h"

G_BEGIN_DECLS

typedef struct {
  gboolean have;
  rs_calib calib;
  gint64 store_id; /* its id in the library, 0 when not stored */
  char origin[16]; /* "library" or "wizard" */
} RsActiveCalibration;

typedef struct {
  RsActiveCalibration kind[3]; /* by rs_calib_kind */
  gboolean true_north;         /* a declination from the location is known */
  double declination_deg;      /* then: the World Magnetic Model's there; else 0 */
} RsCalibrationSet;

void rs_calibration_set_init (RsCalibrationSet *set);
/* Use c for its kind from now on. FALSE (nothing changed) when its unit is
 * not the live data's (µT, m/s², rad/s; "" unknown is taken as those),
 * with a sentence saying so. */
gboolean rs_calibration_set_use (RsCalibrationSet *set, const rs_calib *c, gint64 store_id,
                                 const char *origin, GError **error);
/* The same from the JSON the store keeps. */
gboolean rs_calibration_set_use_json (RsCalibrationSet *set, const char *json, gint64 store_id,
                                      const char *origin, GError **error);
void rs_calibration_set_clear (RsCalibrationSet *set, rs_calib_kind kind);
const RsActiveCalibration *rs_calibration_set_get (const RsCalibrationSet *set, rs_calib_kind kind);
/* One line for the user: "Calibrations: magnetometer #3 · accelerometer
 * (wizard) · gyro none" (#: its id in the library). Free it. */
char *rs_calibration_set_describe (const RsCalibrationSet *set);

/* An RsImuCalibFunc (rs-telemetry-view.h): user_data is the set. FALSE
 * when it has neither an accelerometer nor a gyro calibration. */
gboolean rs_calibration_set_imu_func (gpointer user_data, const rs_sample *in, rs_sample *out);
/* An RsHeadingFunc: user_data is the set. */
gboolean rs_calibration_set_heading_func (gpointer user_data, const double mag_raw_uT[3],
                                          const double accel[3], double mag_cal_uT[3],
                                          double *heading_mag, double *heading_true,
                                          RsCompassFlags *flags);

G_END_DECLS
