/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Before/after of a magnetometer calibration in one plane (xy, yz or xz):
 * the raw samples (an offset ellipse) and the calibrated ones (a circle
 * about the origin), equal scales on both axes, with the expected field
 * as a reference circle.
 */
#pragma once

#include <gtk/gtk.h>

G_BEGIN_DECLS

typedef enum { RS_PLANE_XY, RS_PLANE_YZ, RS_PLANE_XZ } RsPlane;

#define RS_TYPE_PROJECTION_PLOT (rs_projection_plot_get_type ())
G_DECLARE_FINAL_TYPE (RsProjectionPlot, rs_projection_plot, RS, PROJECTION_PLOT, GtkWidget)

GtkWidget *rs_projection_plot_new (RsPlane plane);
/* set 0: before (raw), 1: after (calibrated). n points of 3 values. */
void rs_projection_plot_set_points (RsProjectionPlot *self, guint set, guint n,
                                    const double (*points)[3]);
/* Reference circle radius about the origin (<= 0: none). */
void rs_projection_plot_set_reference (RsProjectionPlot *self, double radius);

G_END_DECLS
