/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * What the Live and Replay pages both show: strip charts of the
 * accelerometer, gyroscope, magnetometer and range, the attitude view, the
 * compass and the range readout, all fed from the core's sample batches
 * (rs_sample), whichever source they came from. Property (read-only,
 * notified on change): "latest", the newest sample's time [s], 0 when
 * none.
 */
#pragma once

#include <gtk/gtk.h>

#include "rs-attitude-view.h"
#include "rs-compass.h"
#include "rs-range-readout.h"
#include "rs-sample.h"
#include "rs-strip-chart.h"
#include "rs_estimator.h"

G_BEGIN_DECLS

typedef enum {
  RS_CHART_ACCEL,
  RS_CHART_GYRO,
  RS_CHART_MAG,
  RS_CHART_RANGE,
  RS_N_CHARTS
} RsChartKind;

/* Applies the magnetometer calibration and computes the heading: set by
 * the window from calib (rs-calibration-set.h); NULL shows "not
 * calibrated". Returns FALSE when it has no heading for this sample. */
typedef gboolean (*RsHeadingFunc) (gpointer user_data, const double mag_raw_uT[3],
                                   const double accel[3], double mag_cal_uT[3], double *heading_mag,
                                   double *heading_true, RsCompassFlags *flags);

/* Corrects an IMU block with the accelerometer and gyro calibrations
 * (rs-calibration-set.h): out is in's copy with f, w and dtheta
 * calibrated. FALSE when there is nothing to apply (in is used as it is). */
typedef gboolean (*RsImuCalibFunc) (gpointer user_data, const rs_sample *in, rs_sample *out);

#define RS_TYPE_TELEMETRY_VIEW (rs_telemetry_view_get_type ())
G_DECLARE_FINAL_TYPE (RsTelemetryView, rs_telemetry_view, RS, TELEMETRY_VIEW, GtkWidget)

GtkWidget *rs_telemetry_view_new (void);
RsTimeAxis *rs_telemetry_view_get_axis (RsTelemetryView *self);
RsStripChart *rs_telemetry_view_get_chart (RsTelemetryView *self, RsChartKind kind);
RsAttitudeView *rs_telemetry_view_get_attitude (RsTelemetryView *self);
RsCompass *rs_telemetry_view_get_compass (RsTelemetryView *self);
RsRangeReadout *rs_telemetry_view_get_range (RsTelemetryView *self);

/* A batch from a source: charts, attitude, heading and range follow.
 * What is drawn is paced: the charts move and the attitude, compass and
 * range readouts take the news at a frame of the frame clock, ten times a
 * second at most (however many batches came), every two seconds while
 * the window is not focused, and not at all while the charts are paused (they
 * catch up when the charts follow again); the estimator and the charts'
 * data take every sample at once. */
void rs_telemetry_view_push (RsTelemetryView *self, const rs_sample *samples, guint n);
/* Forget everything shown (a new link, a seek backwards). */
void rs_telemetry_view_clear (RsTelemetryView *self);
/* Where the charts' right edge is when following (a replay's cursor,
 * where there may be no sample), paced as push; samples pushed later move
 * it on only past it. */
void rs_telemetry_view_set_end (RsTelemetryView *self, double t);
/* Show the news held back by the pacing now. */
void rs_telemetry_view_flush (RsTelemetryView *self);

/* Show g, °/s, cm instead of m/s², rad/s, m. */
void rs_telemetry_view_set_practical_units (RsTelemetryView *self, gboolean practical);
/* How far back the charts keep samples, in seconds. */
void rs_telemetry_view_set_history (RsTelemetryView *self, double seconds);
void rs_telemetry_view_set_heading_func (RsTelemetryView *self, RsHeadingFunc fn,
                                         gpointer user_data);
/* The attitude and the compass's tilt always use the corrected blocks;
 * the charts do when calibrated_charts is on (the default), and show the
 * magnetometer calibrated too. */
void rs_telemetry_view_set_imu_calibration (RsTelemetryView *self, RsImuCalibFunc fn,
                                            gpointer user_data);
void rs_telemetry_view_set_calibrated_charts (RsTelemetryView *self, gboolean calibrated);
/* The compass's tilt: from the attitude estimate while the rig accelerates
 * (calib's rs_heading_tilt_force: the accelerometer alone is off by the
 * acceleration), the default; FALSE: always the accelerometer (to compare). */
void rs_telemetry_view_set_tilt_from_attitude (RsTelemetryView *self, gboolean on);
gboolean rs_telemetry_view_get_calibrated_charts (RsTelemetryView *self);

G_END_DECLS
