/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Recorded and live samples as the attitude estimators' input: the one
 * conversion that `rigscope-cli model`, the GUI's Model page and the live
 * attitude all use, so that they give the same answer for the same data.
 *
 * An IMU block becomes a sample set with its delta angle over dt (ending at
 * t + dt: the block's time is its first sample's) and its mean specific
 * force; a magnetometer reading becomes a sample set of its own at its
 * time. Blocks without a length and overflowed fields are left out.
 * Calibrations are applied by gcs/model's rs_model_input_calibrate, in the
 * order gyro, accelerometer, magnetometer.
 */
#pragma once

#include <glib.h>

#include "rs-sample.h"
#include "rs-store.h"
#include "rs_calib.h"
#include "rs_estimator.h"
#include "rs_model_io.h"

G_BEGIN_DECLS

/* One core sample as a sample set; FALSE when it is not one. */
gboolean rs_est_sample_from_core(const rs_sample *s, rs_est_sample *out);

/* Calibrations to apply, by kind (RS_CALIB_MAG, _ACCEL, _GYRO). */
typedef struct {
  rs_calib calib[3];
  gboolean have[3];
  gint64 id[3]; /* the library's id, 0 when not from the library */
} RsEstCalibs;

/* The library's newest accepted calibration of each kind. FALSE with error
 * set when one is there but unreadable (its id and the reason). */
gboolean rs_est_calibs_from_store(RsStore *store, RsEstCalibs *out, GError **error);
/* Apply them to a whole input. */
void rs_est_calibs_apply_input(const RsEstCalibs *c, rs_model_input *in);

/* A session's IMU blocks and field readings as estimator input, in time
 * order, calibrated with calibs (NULL: as recorded). clock_offset (may be
 * NULL) gets the rig's uptime at the session's t = 0 from its first
 * STATUS, NAN without one (a truth from rig-sim counts from power-on).
 * FALSE with error set when the store fails or the session has neither
 * IMU nor field samples; in is then empty. */
gboolean rs_session_est_input(RsStore *store, gint64 session, const RsEstCalibs *calibs,
                              rs_model_input *in, double *clock_offset, GError **error);

/* The fraction of the session read so far; FALSE stops the read. */
typedef gboolean (*RsReadProgressFunc)(double fraction, gpointer user_data);
/* The same, streamed from the store (a day's session is millions of rows:
 * no copy of them all first), telling progress (may be NULL) the fraction
 * read now and then; stopped by it: FALSE with G_IO_ERROR_CANCELLED. */
gboolean rs_session_est_input_progress(RsStore *store, gint64 session, const RsEstCalibs *calibs,
                                       rs_model_input *in, double *clock_offset,
                                       RsReadProgressFunc progress, gpointer user_data,
                                       GError **error);

G_END_DECLS
