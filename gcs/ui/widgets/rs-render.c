/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-render.h"

GdkTexture *
rs_widget_render_texture (GtkWidget *widget, GError **error)
{
  g_return_val_if_fail (GTK_IS_WIDGET (widget), NULL);
  GtkNative *native = gtk_widget_get_native (widget);
  int w = gtk_widget_get_width (widget), h = gtk_widget_get_height (widget);
  if (!native || !gtk_widget_get_realized (widget) || w <= 0 || h <= 0)
    {
      g_set_error (error, G_IO_ERROR, G_IO_ERROR_FAILED,
                   "Nothing to save: the view is not shown yet");
      return NULL;
    }
  GskRenderer *renderer = gtk_native_get_renderer (native);
  g_autoptr (GdkPaintable) paintable = gtk_widget_paintable_new (widget);
  GtkSnapshot *snapshot = gtk_snapshot_new ();
  gdk_paintable_snapshot (paintable, snapshot, w, h);
  g_autoptr (GskRenderNode) node = gtk_snapshot_free_to_node (snapshot);
  if (!node)
    {
      g_set_error (error, G_IO_ERROR, G_IO_ERROR_FAILED, "The view drew nothing");
      return NULL;
    }
  return gsk_renderer_render_texture (renderer, node, &GRAPHENE_RECT_INIT (0, 0, w, h));
}

gboolean
rs_widget_save_png (GtkWidget *widget, const char *path, GError **error)
{
  g_autoptr (GdkTexture) tex = rs_widget_render_texture (widget, error);
  if (!tex)
    return FALSE;
  if (!gdk_texture_save_to_png (tex, path))
    {
      g_set_error (error, G_IO_ERROR, G_IO_ERROR_FAILED,
                   "Could not write %s: check that the folder exists and is writable", path);
      return FALSE;
    }
  return TRUE;
}

double
rs_snapshot_text (GtkSnapshot *snapshot, PangoLayout *layout, const char *text, double x,
                  double y, double xalign, const GdkRGBA *colour)
{
  int w, h;
  pango_layout_set_text (layout, text, -1);
  pango_layout_get_pixel_size (layout, &w, &h);
  gtk_snapshot_save (snapshot);
  gtk_snapshot_translate (snapshot, &GRAPHENE_POINT_INIT ((float) (x - xalign * w),
                                                          (float) (y - h / 2.0)));
  gtk_snapshot_append_layout (snapshot, layout, colour);
  gtk_snapshot_restore (snapshot);
  return w;
}
