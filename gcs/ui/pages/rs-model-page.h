/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The Model page: a recorded session run through one of the model's
 * estimators, its roll, pitch and yaw charted against the attitude
 * measured by the accelerometer and magnetometer alone, and against the
 * truth when the session came from the emulated rig (rig-sim --truth), with
 * the model's residual table (RMS, max, drift per axis). The estimators and
 * the residuals are gcs/model's, run by rs_model_run as `rigscope-cli model
 * --session` runs them, on the same input (gcs/core's rs_session_est_input),
 * so the two give the same numbers.
 */
#pragma once

#include <gtk/gtk.h>

#include "rs-strip-chart.h"
#include "rs_compare.h"
#include "rs_estimator.h"

G_BEGIN_DECLS

#define RS_TYPE_MODEL_PAGE (rs_model_page_get_type ())
G_DECLARE_FINAL_TYPE (RsModelPage, rs_model_page, RS, MODEL_PAGE, GtkWidget)

GtkWidget *rs_model_page_new (void);
void rs_model_page_set_library (RsModelPage *self, const char *db_path);
/* Read a session (with the library's accepted calibrations) and run the
 * chosen estimator over it in a worker thread: the property "running" is
 * TRUE until the charts and the residuals are in. FALSE at once when there
 * is no such session or its calibrations are unreadable; a failure to read
 * its samples shows in the page's banner. */
gboolean rs_model_page_load_session (RsModelPage *self, gint64 session, GError **error);
gboolean rs_model_page_get_running (RsModelPage *self);
/* The fraction of the run done (reading, estimating, charting); 0 when
 * not running. */
double rs_model_page_get_progress (RsModelPage *self);
/* Stop the run in progress (the charts stay empty, the status says so). */
void rs_model_page_cancel (RsModelPage *self);
/* rig-sim's truth CSV for the session (NULL: none). Runs again. */
gboolean rs_model_page_load_truth (RsModelPage *self, const char *csv_path, GError **error);
void rs_model_page_set_estimator (RsModelPage *self, rs_est_kind kind);
rs_est_kind rs_model_page_get_estimator (RsModelPage *self);
/* 0 roll, 1 pitch, 2 yaw; series 0 measured, 1 truth, 2 model. */
RsStripChart *rs_model_page_get_chart (RsModelPage *self, guint axis);
/* The residuals of the last run; FALSE when there is none (no truth). */
gboolean rs_model_page_get_summary (RsModelPage *self, gboolean vs_truth, rs_residual_summary *out);

G_END_DECLS
