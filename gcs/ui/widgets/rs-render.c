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
rs_snapshot_text (GtkSnapshot *snapshot, PangoLayout *layout, const char *text, double x, double y,
                  double xalign, const GdkRGBA *colour)
{
  int w, h;
  pango_layout_set_text (layout, text, -1);
  pango_layout_get_pixel_size (layout, &w, &h);
  gtk_snapshot_save (snapshot);
  gtk_snapshot_translate (snapshot,
                          &GRAPHENE_POINT_INIT ((float) (x - xalign * w), (float) (y - h / 2.0)));
  gtk_snapshot_append_layout (snapshot, layout, colour);
  gtk_snapshot_restore (snapshot);
  return w;
}

GskRenderNode *
rs_image_node_new (cairo_surface_t *image, const graphene_rect_t *bounds)
{
  GskRenderNode *node = gsk_cairo_node_new (bounds);
  cairo_t *cr = gsk_cairo_node_get_draw_context (node);
  cairo_set_source_surface (cr, image, bounds->origin.x, bounds->origin.y);
  cairo_paint (cr);
  cairo_destroy (cr);
  return node;
}

/* ---- text cache ---------------------------------------------------------- */

#define TEXT_CACHE_MAX 400

struct _RsTextCache {
  GHashTable *entries; /* key -> TextEntry */
  GString *key;        /* scratch */
};

typedef struct {
  GskRenderNode *node; /* at the origin */
  int width, height;
} TextEntry;

static void
text_entry_free (gpointer p)
{
  TextEntry *e = p;
  g_clear_pointer (&e->node, gsk_render_node_unref);
  g_free (e);
}

RsTextCache *
rs_text_cache_new (void)
{
  RsTextCache *self = g_new0 (RsTextCache, 1);
  self->entries = g_hash_table_new_full (g_str_hash, g_str_equal, g_free, text_entry_free);
  self->key = g_string_sized_new (64);
  return self;
}

void
rs_text_cache_free (RsTextCache *self)
{
  if (!self)
    return;
  g_hash_table_destroy (self->entries);
  g_string_free (self->key, TRUE);
  g_free (self);
}

void
rs_text_cache_clear (RsTextCache *self)
{
  g_hash_table_remove_all (self->entries);
}

static TextEntry *
text_entry (RsTextCache *self, PangoLayout *layout, const char *text, gboolean markup,
            const GdkRGBA *colour)
{
  g_string_printf (self->key, "%c%08x%08x%08x%08x:%s", markup ? 'm' : 't',
                   (guint) (colour->red * 65535), (guint) (colour->green * 65535),
                   (guint) (colour->blue * 65535), (guint) (colour->alpha * 65535), text);
  TextEntry *e = g_hash_table_lookup (self->entries, self->key->str);
  if (e)
    return e;
  if (g_hash_table_size (self->entries) >= TEXT_CACHE_MAX)
    g_hash_table_remove_all (self->entries); /* values that changed, mostly */
  e = g_new0 (TextEntry, 1);
  if (markup)
    pango_layout_set_markup (layout, text, -1);
  else
    pango_layout_set_text (layout, text, -1);
  pango_layout_get_pixel_size (layout, &e->width, &e->height);
  GtkSnapshot *s = gtk_snapshot_new ();
  gtk_snapshot_append_layout (s, layout, colour);
  e->node = gtk_snapshot_free_to_node (s); /* NULL for an empty text */
  if (markup)
    pango_layout_set_attributes (layout, NULL);
  g_hash_table_insert (self->entries, g_strdup (self->key->str), e);
  return e;
}

double
rs_text_cache_draw (RsTextCache *self, GtkSnapshot *snapshot, PangoLayout *layout, const char *text,
                    gboolean markup, double x, double y, double xalign, const GdkRGBA *colour)
{
  TextEntry *e = text_entry (self, layout, text, markup, colour);
  if (e->node)
    {
      gtk_snapshot_save (snapshot);
      gtk_snapshot_translate (snapshot, &GRAPHENE_POINT_INIT ((float) (x - xalign * e->width),
                                                              (float) (y - e->height / 2.0)));
      gtk_snapshot_append_node (snapshot, e->node);
      gtk_snapshot_restore (snapshot);
    }
  return e->width;
}
