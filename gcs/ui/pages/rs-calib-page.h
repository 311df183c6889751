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
 * headline) and "n-readings" (magnetometer readings collected so far).
 */
#pragma once

#include <gtk/gtk.h>

#include "rs_wmm.h"

#include "rs-sample.h"
#include "rs_calib.h"

G_BEGIN_DECLS

typedef enum {
  RS_CALIB_STEP_MAG,
  RS_CALIB_STEP_ACCEL,
  RS_CALIB_STEP_GYRO,
} RsCalibStep;

#define RS_TYPE_CALIB_PAGE (rs_calib_page_get_type ())
G_DECLARE_FINAL_TYPE (RsCalibPage, rs_calib_page, RS, CALIB_PAGE, GtkWidget)

GtkWidget *rs_calib_page_new (void);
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
/* Back to the first step. */
void rs_calib_page_restart (RsCalibPage *self);

/* The last fit (NULL before one). */
const rs_calib *rs_calib_page_get_result (RsCalibPage *self);
/* Gate rows shown: name, "pass"/"fail"/"not checked", for tests. */
guint rs_calib_page_get_n_gates (RsCalibPage *self);
void rs_calib_page_get_gate (RsCalibPage *self, guint i, const char **name, const char **verdict);
gboolean rs_calib_page_can_apply (RsCalibPage *self);
/* Save the result to the library; its id, 0 with error. */
gint64 rs_calib_page_save (RsCalibPage *self, GError **error);
/* The result as calib's JSON (free it). */
char *rs_calib_page_to_json (RsCalibPage *self);
/* How far the accelerometer step got on a face (rs_face), 0..1. */
double rs_calib_page_get_face_progress (RsCalibPage *self, int face);

G_END_DECLS
