/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The Model page: a recorded session run through one of the model's
 * estimators, its roll, pitch and yaw charted against the attitude
 * measured by the accelerometer and magnetometer alone, and against the
 * truth when the session came from the emulated rig (rig-sim --truth), with
 * the model's residual table (RMS, max, drift per axis). The estimators and
 * the residuals are gcs/model's, run by rs_model_run as `rigscope-cli model
 * --session` runs them, on the same input (gcs/core's rs_session_est_input),
 * so the two give the same numbers. Properties (notified on change):
 * "running" (a run in the worker thread is in progress), "progress" (the
 * bar's fraction of it, 0 when not running), "estimator" (RsEstKind, the
 * one chosen; read-write: another runs it), "summary" and
 * "truth-summary" (RsResidualSummary: the last run's residuals against
 * the measured attitude and against the truth, NULL when there are none);
 * all but "estimator" read-only.
 */
#pragma once

#include <gtk/gtk.h>

#include "rs-strip-chart.h"
#include "rs_compare.h"
#include "rs_estimator.h"

G_BEGIN_DECLS

/* The model's estimator kinds and residuals as GTypes, for the properties. */
typedef rs_est_kind RsEstKind;
#define RS_TYPE_EST_KIND (rs_est_kind_get_type ())
GType rs_est_kind_get_type (void) G_GNUC_CONST;
typedef rs_residual_summary RsResidualSummary;
#define RS_TYPE_RESIDUAL_SUMMARY (rs_residual_summary_get_type ())
GType rs_residual_summary_get_type (void) G_GNUC_CONST;

#define RS_TYPE_MODEL_PAGE (rs_model_page_get_type ())
G_DECLARE_FINAL_TYPE (RsModelPage, rs_model_page, RS, MODEL_PAGE, GtkWidget)
void rs_model_page_set_library (RsModelPage *self, const char *db_path);
/* Read a session (with the library's accepted calibrations) and run the
 * chosen estimator over it in a worker thread: the property "running" is
 * TRUE until the charts and the residuals are in. FALSE at once when there
 * is no such session or its calibrations are unreadable; a failure to read
 * its samples shows in the page's banner. */
gboolean rs_model_page_load_session (RsModelPage *self, gint64 session, GError **error);
/* Stop the run in progress (the charts stay empty, the status says so). */
void rs_model_page_cancel (RsModelPage *self);
/* rig-sim's truth CSV for the session (NULL: none); runs again, the file
 * read by the run in its worker thread (FALSE here only when it is not
 * there; a file that is not a truth is said in the banner after). */
gboolean rs_model_page_load_truth (RsModelPage *self, const char *csv_path, GError **error);
/* Choose the estimator (the property "estimator"): runs it. */
void rs_model_page_set_estimator (RsModelPage *self, rs_est_kind kind);
/* 0 roll, 1 pitch, 2 yaw; series 0 measured, 1 truth, 2 model. */
RsStripChart *rs_model_page_get_chart (RsModelPage *self, guint axis);

G_END_DECLS
