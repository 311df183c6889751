/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * A strip chart: several series over time, a y axis in the unit chosen for
 * display, a legend with the values under the pointer (or the newest),
 * zoom (wheel), pan (drag, shift+wheel), y zoom (ctrl+wheel) and reset
 * (double click). Drawing reduces each series to one min/max pair per
 * pixel column, so the cost depends on the width, not on the samples, and
 * is incremental: new samples trace only the columns they fall in
 * (rs-chart-plot.h). Property (read-only, notified on change): "unit",
 * the unit the values are shown in.
 */
#pragma once

#include <gtk/gtk.h>

#include "rs-chart-series.h"
#include "rs-time-axis.h"

G_BEGIN_DECLS

#define RS_TYPE_STRIP_CHART (rs_strip_chart_get_type ())
G_DECLARE_FINAL_TYPE (RsStripChart, rs_strip_chart, RS, STRIP_CHART, GtkWidget)

GtkWidget *rs_strip_chart_new (const char *title);
const char *rs_strip_chart_get_title (RsStripChart *self);

/* Charts given the same axis scroll and zoom together. */
void rs_strip_chart_set_axis (RsStripChart *self, RsTimeAxis *axis);
RsTimeAxis *rs_strip_chart_get_axis (RsStripChart *self);

/* Values are stored in SI; shown as value x scale with label as unit
 * ("unit"). */
void rs_strip_chart_set_unit (RsStripChart *self, const char *label, double scale);

/* Autoscale never shows less than this span (SI), so noise stays small. */
void rs_strip_chart_set_min_span (RsStripChart *self, double span_si);
/* A fixed y range (SI); lo >= hi goes back to autoscale. */
void rs_strip_chart_set_y_range (RsStripChart *self, double lo_si, double hi_si);
void rs_strip_chart_get_y_range (RsStripChart *self, double *lo_si, double *hi_si);

/* A gap in time longer than this breaks the line (default 0.5 s). */
void rs_strip_chart_set_gap (RsStripChart *self, double gap_s);

guint rs_strip_chart_add_series (RsStripChart *self, const char *name, guint colour);
guint rs_strip_chart_get_n_series (RsStripChart *self);
RsChartSeries *rs_strip_chart_get_series (RsStripChart *self, guint index);
void rs_strip_chart_get_series_color (RsStripChart *self, guint index, GdkRGBA *out);
void rs_strip_chart_set_series_visible (RsStripChart *self, guint index, gboolean visible);

/* Append (t in s, v in SI); the chart redraws on the next frame. */
void rs_strip_chart_append (RsStripChart *self, guint index, double t, double v);
/* paced: appending never asks for a frame; the owner says when the new
 * samples show (rs_strip_chart_show_new), at its own pace. */
void rs_strip_chart_set_paced (RsStripChart *self, gboolean paced);
void rs_strip_chart_show_new (RsStripChart *self);
void rs_strip_chart_clear (RsStripChart *self);
/* Put data (built elsewhere, e.g. in a worker thread; taken) in place of
 * a series' samples: a whole run at once, without appending each. */
void rs_strip_chart_take_series_data (RsStripChart *self, guint index, RsChartSeries *data);
/* Samples kept per series (older ones go). */
void rs_strip_chart_set_capacity (RsStripChart *self, gsize samples);

/* A vertical marker (the replay cursor); NAN for none. */
void rs_strip_chart_set_cursor (RsStripChart *self, double t);

/* The time the title row reads under the pointer (shown beside the title),
 * or NAN when it reads the newest values: the pointer is not over the
 * plot, or has not moved since the chart appeared under it. */
double rs_strip_chart_get_hover_time (RsStripChart *self);

/* Where the plot is inside the widget, for tests and exports. */
void rs_strip_chart_get_plot_area (RsStripChart *self, graphene_rect_t *out);

/* Entries the last frame visited for all series (benchmark figure). */
gsize rs_strip_chart_get_last_visits (RsStripChart *self);
/* Device columns of the plot the last frame traced again (the rest came
 * from the plot's tiles). */
guint rs_strip_chart_get_last_columns (RsStripChart *self);
/* CPU time the last frame's snapshot of the chart took, in ns. */
gint64 rs_strip_chart_get_last_snapshot_ns (RsStripChart *self);

/* Render the chart alone into a PNG of its current size. */
gboolean rs_strip_chart_save_png (RsStripChart *self, const char *path, GError **error);

G_END_DECLS
