/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The strip chart's insides, shared by its three files: rs-strip-chart.c
 * (the object and its API), rs-strip-chart-draw.c (the snapshot: axes,
 * legend, overlays around the plot of rs-chart-plot.h) and
 * rs-strip-chart-input.c (zoom, pan, hover, legend clicks).
 */
#pragma once

#include "rs-chart-plot.h"
#include "rs-render.h"
#include "rs-strip-chart.h"

G_BEGIN_DECLS

#define RS_STRIP_CHART_MARGIN_LEFT 58.0
#define RS_STRIP_CHART_MARGIN_RIGHT 10.0
#define RS_STRIP_CHART_MARGIN_TOP 24.0
#define RS_STRIP_CHART_MARGIN_BOTTOM 20.0

typedef struct {
  char *name;
  guint colour;
  gboolean visible;
  RsChartSeries *data;
  double legend_x0, legend_x1; /* where its legend entry was drawn */
  char legend[48];             /* its text, and when it was made */
  gint64 legend_us;
} RsStripSeries;

struct _RsStripChart {
  GtkWidget parent_instance;

  char *title;
  char *unit;
  double unit_scale;
  double min_span;
  double gap_s;
  double cursor_t;

  RsTimeAxis *axis;
  gulong axis_handler;

  GPtrArray *series; /* RsStripSeries* */
  RsChartPlot *plot;

  /* y axis in SI; auto unless fixed */
  gboolean y_auto;
  double y_lo, y_hi;

  /* the time the plot shows, on whole device columns: [view_t0, view_t1) */
  double view_t0, view_t1;

  /* pointer */
  double hover_x; /* NAN when outside */
  double drag_end0, drag_span0, drag_ylo0, drag_yhi0;

  gsize last_visits;
  gint64 last_snapshot_ns; /* thread CPU time of the last snapshot */

  PangoLayout *layout;
  RsTextCache *text;     /* its labels, laid out once */
  guint legend_timer;    /* the legend's values drawn again when they were paced */
  gboolean paced, fresh; /* rs_strip_chart_set_paced; samples not shown yet */
};

/* Where the plot is inside the widget. */
void rs_strip_chart_plot_rect (RsStripChart *self, graphene_rect_t *r);
/* The time at widget x, from the last frame's view. */
double rs_strip_chart_x_to_time (RsStripChart *self, double x);

void rs_strip_chart_snapshot (GtkWidget *widget, GtkSnapshot *snapshot);
void rs_strip_chart_add_controllers (RsStripChart *self);

G_END_DECLS
