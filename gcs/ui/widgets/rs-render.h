/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Rendering a widget as it is on screen into a texture or a PNG file. */
#pragma once

#include <gtk/gtk.h>

G_BEGIN_DECLS

/* The widget must be realized inside a window. NULL with error when not. */
GdkTexture *rs_widget_render_texture (GtkWidget *widget, GError **error);
gboolean    rs_widget_save_png (GtkWidget *widget, const char *path, GError **error);

G_END_DECLS
