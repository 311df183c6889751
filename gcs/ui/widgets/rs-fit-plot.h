/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * A motor-test fit drawn as gcs/airframe keeps it: the data points it was
 * fitted to (fit->x, fit->y) and its curve (rs_af_fit_eval) across them,
 * with the axes labelled as the fit names them ("throttle", "omega
 * [rad/s]"...). Draws only; the fit is the library's.
 */
#pragma once

#include <gtk/gtk.h>

#include "rs_af_motor.h"

G_BEGIN_DECLS

#define RS_TYPE_FIT_PLOT (rs_fit_plot_get_type ())
G_DECLARE_FINAL_TYPE (RsFitPlot, rs_fit_plot, RS, FIT_PLOT, GtkWidget)

GtkWidget *rs_fit_plot_new (void);
/* The fit to draw (kept by pointer: it must outlive its use here, or be
 * replaced first); NULL for none. A fit without a curve (the step fit's
 * summary) draws its points alone. */
void rs_fit_plot_set_fit (RsFitPlot *self, const rs_af_fit *fit);
const rs_af_fit *rs_fit_plot_get_fit (RsFitPlot *self);

/* For tests: the plot area in the widget, and the colours of the points
 * and of the curve. */
void rs_fit_plot_get_area (RsFitPlot *self, graphene_rect_t *out);
void rs_fit_plot_get_colours (RsFitPlot *self, GdkRGBA *points, GdkRGBA *curve);

G_END_DECLS
