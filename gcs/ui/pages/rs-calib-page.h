/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The calibration wizard: explain → collect → fit → before/after with every
 * quality gate → save to the library, export JSON, apply to the live
 * views (heading; attitude and tilt for the accelerometer and gyro). Magnetometer (calib's
 * collector, fit and gates), accelerometer six faces and gyro bias at rest; fed live or from a
 * recorded session. All the fitting and judging is calib's; this page shows it.
 *
 * Signal "apply" (gpointer rs_calib *, gint64 store id or 0): the user
 * wants this (accepted) calibration, of any kind, for the live views.
 * Properties (read-only, notified on change): "step" (the wizard's page
 * shown: "explain", "collect", "result"), "verdict" (the result's
 * headline), "n-readings" (magnetometer readings collected so far),
 * "result" (RsCalib: the last fit, NULL before one; notified with each
 * fit), "gates" (GVariant a(ssss): the table of quality checks, a row
 * (check, measured, needed, result: "pass", "fail" or "not checked") a
 * gate, empty without a result), "can-apply" (the result is accepted) and
 * "face-progress" (GVariant ad: how far the accelerometer step got on each
 * face, 0..1, in rs_face order).
 */
#pragma once

#include <gtk/gtk.h>

#include "rs_wmm.h"

#include "rs-sample.h"
#include "rs_calib.h"

G_BEGIN_DECLS

/* A calibration as a boxed type, for the "result" property. */
typedef rs_calib RsCalib;
#define RS_TYPE_CALIB (rs_calib_get_type ())
GType rs_calib_get_type (void) G_GNUC_CONST;

typedef enum {
  RS_CALIB_STEP_MAG,
  RS_CALIB_STEP_ACCEL,
  RS_CALIB_STEP_GYRO,
} RsCalibStep;

#define RS_TYPE_CALIB_PAGE (rs_calib_page_get_type ())
G_DECLARE_FINAL_TYPE (RsCalibPage, rs_calib_page, RS, CALIB_PAGE, GtkWidget)
void rs_calib_page_set_library (RsCalibPage *self, const char *db_path);

/* Choose what to calibrate and start collecting from the live rig. */
void rs_calib_page_start_live (RsCalibPage *self, RsCalibStep step);
/* Live batches (ignored unless collecting live). */
void rs_calib_page_push_live (RsCalibPage *self, const rs_sample *samples, guint n);
/* Collect from a recorded session and fit at once. */
gboolean rs_calib_page_use_session (RsCalibPage *self, RsCalibStep step, gint64 session,
                                    GError **error);
/* Fit what was collected and show the result page. */
void rs_calib_page_fit (RsCalibPage *self);
/* The accelerometer calibration in use (NULL: none): the magnetometer step
 * corrects the accelerometer's readings with it, measures the dip with
 * them and fits the magnetometer-to-accelerometer alignment. */
void rs_calib_page_set_accel_calibration (RsCalibPage *self, const rs_calib *acc);
/* The Earth's field where the rig is (NULL: no location): the fit's field
 * and dip are checked against it, and the gates show both. */
void rs_calib_page_set_earth_field (RsCalibPage *self, const rs_wmm_field *f);

/* The result as calib's JSON (free it). */
char *rs_calib_page_to_json (RsCalibPage *self);

G_END_DECLS
