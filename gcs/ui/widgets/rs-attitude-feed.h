/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Feeding the model's attitude estimators from the core's samples: IMU
 * blocks and (calibrated) magnetometer readings through the core's
 * conversion (rs_est_sample_from_core, the one the CLI and the Model page
 * use), the estimate read back as a quaternion and Euler angles. No maths
 * of its own: the estimator, its disturbance rejection and the angles are
 * gcs/model's.
 */
#pragma once

#include <glib.h>

#include "rs-sample.h"
#include "rs_estimator.h"

G_BEGIN_DECLS

typedef struct {
  rs_est est;
  rs_est_kind kind;
  gboolean started;
  double t_last; /* time of the last sample fed */
} RsAttitudeFeed;

void rs_attitude_feed_init (RsAttitudeFeed *f, rs_est_kind kind);
/* Start again (after a seek). */
void rs_attitude_feed_reset (RsAttitudeFeed *f);
/* Feed an IMU sample; magnetometer samples go through feed_mag (with the
 * calibrated field, or not at all when there is no calibration). TRUE when
 * the estimate changed. */
gboolean rs_attitude_feed_imu (RsAttitudeFeed *f, const rs_sample *s);
gboolean rs_attitude_feed_mag (RsAttitudeFeed *f, double t, const double mag_cal_uT[3]);
/* FALSE until the first accelerometer sample. Angles in radians. */
gboolean rs_attitude_feed_get (const RsAttitudeFeed *f, double q[4], double *roll, double *pitch,
                               double *yaw);

/* An IMU sample with its rate as well as its delta angle, for correcting
 * the core's sample with gcs/model's calibration (the live charts). */
void rs_attitude_sample_from_imu (const rs_sample *s, rs_est_sample *out);

G_END_DECLS
