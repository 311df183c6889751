/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The Airframe page: a motor-test log (CSV) through gcs/airframe's fits —
 * steady speed, thrust, torque, the step response and, on request, the
 * duty curves — each drawn over its data points with its parameters,
 * standard errors, goodness of fit and throttle window (rs-fit-card.h),
 * or the reason the data could not give it; then a parts file (masses and
 * sizes) and those fits built into the airframe file the model flies,
 * saved as JSON (docs/airframe.md). The fitting, the inertia and the file
 * are the library's. Properties (read-only, notified on change):
 * "summary", what the airframe is (mass, inertia, every propulsion value
 * and where it came from) or what is still needed, and "can-save" (an
 * airframe is built: Save writes it).
 */
#pragma once

#include <gtk/gtk.h>

#include "rs-fit-card.h"
#include "rs_af_motor.h"

G_BEGIN_DECLS

#define RS_TYPE_AIRFRAME_PAGE (rs_airframe_page_get_type ())
G_DECLARE_FINAL_TYPE (RsAirframePage, rs_airframe_page, RS, AIRFRAME_PAGE, GtkWidget)

GtkWidget *rs_airframe_page_new (void);

/* Read and fit a motor-test CSV; FALSE with the library's sentence (the
 * line and column of a bad field, a missing column) when it cannot. */
gboolean rs_airframe_page_load_log (RsAirframePage *self, const char *csv_path, GError **error);
/* The throttle window in the log's own unit (%, µs, fraction); NAN: the
 * lowest and highest levels. Fits again. */
void rs_airframe_page_set_window (RsAirframePage *self, double low, double high);

/* The fits as run (skipped ones included) and the card of a kind (NULL
 * when that fit was not run or skipped). */
guint rs_airframe_page_get_n_runs (RsAirframePage *self);
const rs_af_fit_run *rs_airframe_page_get_run (RsAirframePage *self, guint i);
RsFitCard *rs_airframe_page_get_card (RsAirframePage *self, rs_af_fit_kind kind);

/* A parts file (JSON: motors, ESCs, hub, arms, frame; SI or g/cm) to build
 * the airframe with the fits; FALSE with the library's sentence. */
gboolean rs_airframe_page_load_parts (RsAirframePage *self, const char *json_path, GError **error);
/* Write the airframe JSON the model loads. */
gboolean rs_airframe_page_save_airframe (RsAirframePage *self, const char *path, GError **error);

G_END_DECLS
