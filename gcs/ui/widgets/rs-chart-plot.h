/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The plot area of a strip chart, drawn incrementally. Its raster is cut
 * into tiles of a fixed number of device-pixel columns at fixed times —
 * column k holds the samples of [k·dtc, (k+1)·dtc) — so a tile once traced
 * stays right while the view scrolls, and new samples redraw only the
 * columns they fall in and the neighbours their trace joins. Each tile is
 * kept as a render node the renderer reuses from frame to frame: GL keeps
 * its texture uploaded, GTK's cairo renderer copies its pixels. A change
 * of zoom, size, y range, grid, colours or series redraws every tile.
 *
 * Drawing is per pixel column as before: min/max spans (rs_trace) where a
 * series has more samples than two per column, a polyline through the
 * samples when zoomed in closer.
 */
#pragma once

#include <gtk/gtk.h>

#include "rs-chart-series.h"

G_BEGIN_DECLS

#define RS_PLOT_MAX_SERIES 8
#define RS_PLOT_MAX_HLINES 48

typedef struct {
  const RsChartSeries *data;
  GdkRGBA colour;
  gboolean visible;
} RsPlotSeries;

typedef struct {
  int width, height; /* the plot, logical pixels */
  int scale;         /* device pixels per logical pixel */
  double dtc;        /* seconds per device column */
  double y_lo, y_hi; /* the y range, SI */
  double gap_s;      /* a longer time without samples breaks the trace */
  GdkRGBA bg, grid;
  guint n_hlines;
  double hline_y[RS_PLOT_MAX_HLINES]; /* grid rows, logical pixels from the top */
  double xstep;                       /* time grid step [s] */
  guint n_series;
  RsPlotSeries series[RS_PLOT_MAX_SERIES];
  gboolean cairo_nodes; /* nodes for GTK's cairo renderer (else textures for GL) */
} RsPlotView;

typedef struct _RsChartPlot RsChartPlot;

RsChartPlot *rs_chart_plot_new (void);
void rs_chart_plot_free (RsChartPlot *self);
/* Everything is drawn again at the next snapshot. */
void rs_chart_plot_invalidate (RsChartPlot *self);
/* A sample at t was added: its column and the neighbours its trace joins
 * are drawn again at the next snapshot. */
void rs_chart_plot_changed_from (RsChartPlot *self, double t);
/* Append the plot of columns [k_first, k_first + width·scale) at the
 * snapshot's origin, clipped to width x height. */
void rs_chart_plot_snapshot (RsChartPlot *self, GtkSnapshot *snapshot, const RsPlotView *view,
                             gint64 k_first);

/* The last snapshot's work, for the benchmark and tests: series entries
 * visited, and device columns traced again. */
gsize rs_chart_plot_get_last_visits (const RsChartPlot *self);
guint rs_chart_plot_get_last_columns (const RsChartPlot *self);

G_END_DECLS
