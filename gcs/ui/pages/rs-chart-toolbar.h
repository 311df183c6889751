/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The bar above a page's charts: pause / follow, the window length, and
 * saving a chart as PNG. Works on a time axis and a set of charts.
 */
#pragma once

#include <gtk/gtk.h>

#include "rs-strip-chart.h"

G_BEGIN_DECLS

#define RS_TYPE_CHART_TOOLBAR (rs_chart_toolbar_get_type ())
G_DECLARE_FINAL_TYPE (RsChartToolbar, rs_chart_toolbar, RS, CHART_TOOLBAR, GtkWidget)
/* The axis it works on (property "axis"; in a .ui, set it in code: the
 * view that owns the axis makes it). Its <child> widgets go at the end. */
void rs_chart_toolbar_set_axis (RsChartToolbar *self, RsTimeAxis *axis);
/* Charts the "Save as PNG" menu offers. */
void rs_chart_toolbar_add_chart (RsChartToolbar *self, RsStripChart *chart);
/* Pause or follow (as the button does). */
void rs_chart_toolbar_toggle_pause (RsChartToolbar *self);

G_END_DECLS
