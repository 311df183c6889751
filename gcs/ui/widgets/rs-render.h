/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Rendering a widget as it is on screen into a texture or a PNG file, and
 * text placed in a snapshot. */
#pragma once

#include <gtk/gtk.h>

G_BEGIN_DECLS

/* The widget must be realized inside a window. NULL with error when not. */
GdkTexture *rs_widget_render_texture (GtkWidget *widget, GError **error);
gboolean    rs_widget_save_png (GtkWidget *widget, const char *path, GError **error);

/* text drawn with layout, its left edge at x - xalign * width (0 left,
 * 0.5 centred, 1 right) and centred vertically on y; returns its width */
double rs_snapshot_text (GtkSnapshot *snapshot, PangoLayout *layout, const char *text, double x,
                       double y, double xalign, const GdkRGBA *colour);

G_END_DECLS
