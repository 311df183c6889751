/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The rig's attitude in 3D: the board and its axes (x forward red, y right
 * green, z down blue) over the horizon and a ground grid, with roll, pitch
 * and yaw read out in degrees. Drawn with GL (GtkGLArea + libepoxy); when
 * GL is unavailable (GDK_DEBUG=gl-disable, no driver, a failed context or
 * shader), or the window draws with GTK's cairo renderer (which would read
 * the GL pixels back at every frame), the same scene is drawn with cairo.
 * Drawn again only when the attitude moved (a tenth of a degree, or the
 * readout's last digit). Properties (read-only, notified on change):
 * "roll", "pitch" and "yaw" (radians, the attitude shown) and "backend"
 * ("gl" or "cairo": how it is drawn now).
 */
#pragma once

#include <gtk/gtk.h>

G_BEGIN_DECLS

#define RS_TYPE_ATTITUDE_VIEW (rs_attitude_view_get_type ())
G_DECLARE_FINAL_TYPE (RsAttitudeView, rs_attitude_view, RS, ATTITUDE_VIEW, GtkWidget)

GtkWidget *rs_attitude_view_new (void);

/* q: body-to-NED Hamilton quaternion (w, x, y, z); roll, pitch, yaw in
 * radians as the estimator gives them (shown in degrees). */
void rs_attitude_view_set_attitude (RsAttitudeView *self, const double q[4], double roll,
                                    double pitch, double yaw);
/* No attitude to show (no data yet): a placeholder. */
void rs_attitude_view_clear (RsAttitudeView *self);

G_END_DECLS
