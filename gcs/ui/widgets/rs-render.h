/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Rendering a widget as it is on screen into a texture or a PNG file, and
 * text placed in a snapshot. */
#pragma once

#include <gtk/gtk.h>

G_BEGIN_DECLS

/* The widget must be realized inside a window. NULL with error when not. */
GdkTexture *rs_widget_render_texture (GtkWidget *widget, GError **error);
gboolean rs_widget_save_png (GtkWidget *widget, const char *path, GError **error);

/* text drawn with layout, its left edge at x - xalign * width (0 left,
 * 0.5 centred, 1 right) and centred vertically on y; returns its width */
double rs_snapshot_text (GtkSnapshot *snapshot, PangoLayout *layout, const char *text, double x,
                         double y, double xalign, const GdkRGBA *colour);

/* A node painting an image surface at bounds (the surface is referenced:
 * do not draw into it afterwards). For GTK's cairo renderer, which paints
 * such a node as a plain copy, where it would convert a texture's pixels
 * again at every frame. */
GskRenderNode *rs_image_node_new (cairo_surface_t *image, const graphene_rect_t *bounds);

/* Text laid out once and kept as a render node, for labels drawn at every
 * frame: the tick labels, titles and legends of a chart. Keyed by the
 * text and its colour; emptied when it grows past a few hundred entries
 * and by rs_text_cache_clear (call it when the widget's font or theme
 * changes). */
typedef struct _RsTextCache RsTextCache;

RsTextCache *rs_text_cache_new (void);
void rs_text_cache_free (RsTextCache *self);
void rs_text_cache_clear (RsTextCache *self);
/* as rs_snapshot_text; markup: the text is Pango markup */
double rs_text_cache_draw (RsTextCache *self, GtkSnapshot *snapshot, PangoLayout *layout,
                           const char *text, gboolean markup, double x, double y, double xalign,
                           const GdkRGBA *colour);

G_END_DECLS
