/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * One motor-test fit on the Airframe page: what it fits, the curve over
 * its data points (rs-fit-plot.h), the parameters with their standard
 * errors, the goodness of fit and the throttle window, what was left out;
 * or, for a fit the data could not give, the library's reason. The step
 * fit shows one step at a time with a chooser. All figures are gcs/
 * airframe's, only formatted here. Properties (read-only, notified on
 * change): "values" (GStrv: the parameters' Value column, "1147.21"),
 * "goodness" (the goodness line) and "reason" (why the fit failed, ""
 * when it did not).
 */
#pragma once

#include <gtk/gtk.h>

#include "rs-fit-plot.h"
#include "rs_af_motor.h"

G_BEGIN_DECLS

#define RS_TYPE_FIT_CARD (rs_fit_card_get_type ())
G_DECLARE_FINAL_TYPE (RsFitCard, rs_fit_card, RS, FIT_CARD, GtkWidget)

GtkWidget *rs_fit_card_new (void);
/* Show run (kept by pointer until replaced); NULL clears. */
void rs_fit_card_set_run (RsFitCard *self, const rs_af_fit_run *run);
RsFitPlot *rs_fit_card_get_plot (RsFitCard *self);
/* The step fit: which step the plot shows (0-based). */
void rs_fit_card_set_step (RsFitCard *self, guint step);

G_END_DECLS
