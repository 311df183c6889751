/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-trace.h"

#include <math.h>
#include <string.h>

struct _RsTrace {
  cairo_surface_t *surface;
  guint8 *data;
  int w, h, stride, scale;
  gboolean cairo_dirty; /* cairo drew since the last flush */
};

/* A colour premultiplied into one ARGB32 word, alpha 0..255 */
static guint32
pack (const GdkRGBA *c, float alpha_scale)
{
  float a = CLAMP (c->alpha * alpha_scale, 0.f, 1.f);
  guint32 A = (guint32) (a * 255.f + .5f);
  guint32 R = (guint32) (CLAMP (c->red, 0.f, 1.f) * a * 255.f + .5f);
  guint32 G = (guint32) (CLAMP (c->green, 0.f, 1.f) * a * 255.f + .5f);
  guint32 B = (guint32) (CLAMP (c->blue, 0.f, 1.f) * a * 255.f + .5f);
  return A << 24 | R << 16 | G << 8 | B;
}

RsTrace *
rs_trace_new (int width, int height, int scale, const GdkRGBA *background)
{
  RsTrace *self = g_new0 (RsTrace, 1);
  self->scale = MAX (1, scale);
  self->w = MAX (1, width * self->scale);
  self->h = MAX (1, height * self->scale);
  self->surface = cairo_image_surface_create (CAIRO_FORMAT_ARGB32, self->w, self->h);
  cairo_surface_set_device_scale (self->surface, self->scale, self->scale);
  self->data = cairo_image_surface_get_data (self->surface);
  self->stride = cairo_image_surface_get_stride (self->surface);
  if (background)
    {
      guint32 px = pack (background, 1);
      guint32 *row = (guint32 *) self->data;
      for (int x = 0; x < self->w; x++)
        row[x] = px;
      for (int y = 1; y < self->h; y++)
        memcpy (self->data + (gsize) y * self->stride, row, (gsize) self->w * 4);
    }
  return self;
}

/* dst = src + dst * (1 - src.a), all premultiplied, 8 bits a channel */
static inline guint32
over (guint32 src, guint32 dst)
{
  guint32 inv = 255 - (src >> 24);
  guint32 rb = (dst & 0x00ff00ffu) * inv + 0x00800080u;
  rb = ((rb + ((rb >> 8) & 0x00ff00ffu)) >> 8) & 0x00ff00ffu;
  guint32 ag = ((dst >> 8) & 0x00ff00ffu) * inv + 0x00800080u;
  ag = (ag + ((ag >> 8) & 0x00ff00ffu)) & 0xff00ff00u;
  return src + (rb | ag);
}

/* src scaled by k/256 */
static inline guint32
scale_px (guint32 src, guint32 k)
{
  guint32 rb = ((src & 0x00ff00ffu) * k >> 8) & 0x00ff00ffu;
  guint32 ag = (((src >> 8) & 0x00ff00ffu) * k) & 0xff00ff00u;
  return rb | ag;
}

static inline void
flush_cairo (RsTrace *self)
{
  if (self->cairo_dirty)
    {
      cairo_surface_flush (self->surface);
      self->cairo_dirty = FALSE;
    }
}

void
rs_trace_span (RsTrace *self, int col, double y_top, double y_bot, const GdkRGBA *c)
{
  if (col < 0 || col >= self->w)
    return;
  flush_cairo (self);
  double y0 = y_top * self->scale, y1 = y_bot * self->scale;
  if (y1 <= 0 || y0 >= self->h)
    return;
  y0 = MAX (y0, 0);
  y1 = MIN (y1, (double) self->h);
  guint32 src = pack (c, 1);
  gboolean opaque = (src >> 24) == 255;
  int iy0 = (int) y0, iy1 = (int) ceil (y1);
  guint8 *p = self->data + (gsize) iy0 * self->stride + (gsize) col * 4;
  for (int y = iy0; y < iy1; y++, p += self->stride)
    {
      double cover = MIN (y + 1.0, y1) - MAX ((double) y, y0);
      guint32 *px = (guint32 *) p;
      if (cover >= 0.999)
        *px = opaque ? src : over (src, *px);
      else
        *px = over (scale_px (src, (guint32) (cover * 256)), *px);
    }
}

void
rs_trace_hline_columns (RsTrace *self, double y, int c0, int c1, const GdkRGBA *c)
{
  flush_cairo (self);
  int iy = (int) floor (y * self->scale);
  c0 = MAX (c0, 0);
  c1 = MIN (c1, self->w);
  if (iy < 0 || iy >= self->h)
    return;
  guint32 src = pack (c, 1);
  guint32 *row = (guint32 *) (self->data + (gsize) iy * self->stride);
  for (int x = c0; x < c1; x++)
    row[x] = over (src, row[x]);
}

void
rs_trace_vline_column (RsTrace *self, int ix, const GdkRGBA *c)
{
  flush_cairo (self);
  if (ix < 0 || ix >= self->w)
    return;
  guint32 src = pack (c, 1);
  guint8 *p = self->data + (gsize) ix * 4;
  for (int y = 0; y < self->h; y++, p += self->stride)
    *(guint32 *) p = over (src, *(guint32 *) p);
}

void
rs_trace_fill_columns (RsTrace *self, int c0, int c1, const GdkRGBA *colour)
{
  flush_cairo (self);
  c0 = MAX (c0, 0);
  c1 = MIN (c1, self->w);
  if (c1 <= c0)
    return;
  guint32 px = colour ? pack (colour, 1) : 0;
  guint32 *first = (guint32 *) self->data;
  for (int x = c0; x < c1; x++)
    first[x] = px;
  for (int y = 1; y < self->h; y++)
    memcpy (self->data + (gsize) y * self->stride + (gsize) c0 * 4, first + c0,
            (gsize) (c1 - c0) * 4);
}

int
rs_trace_get_scale (const RsTrace *self)
{
  return self->scale;
}

/* Columns [c0, c1) into dst (rows of stride bytes). */
static void
copy_columns (RsTrace *self, int c0, int c1, guint8 *dst, gsize stride)
{
  cairo_surface_flush (self->surface);
  self->cairo_dirty = FALSE;
  for (int y = 0; y < self->h; y++)
    memcpy (dst + (gsize) y * stride, self->data + (gsize) y * self->stride + (gsize) c0 * 4,
            (gsize) (c1 - c0) * 4);
}

GdkTexture *
rs_trace_copy_texture (RsTrace *self, int c0, int c1)
{
  c0 = CLAMP (c0, 0, self->w - 1);
  c1 = CLAMP (c1, c0 + 1, self->w);
  gsize stride = (gsize) (c1 - c0) * 4;
  guint8 *data = g_malloc (stride * self->h);
  copy_columns (self, c0, c1, data, stride);
  g_autoptr (GBytes) bytes = g_bytes_new_take (data, stride * self->h);
  return gdk_memory_texture_new (c1 - c0, self->h, GDK_MEMORY_DEFAULT, bytes, stride);
}

cairo_surface_t *
rs_trace_copy_surface (RsTrace *self, int c0, int c1, gboolean opaque)
{
  c0 = CLAMP (c0, 0, self->w - 1);
  c1 = CLAMP (c1, c0 + 1, self->w);
  /* the same 32-bit layout: the alpha byte is ignored in RGB24 */
  cairo_surface_t *copy = cairo_image_surface_create (
      opaque ? CAIRO_FORMAT_RGB24 : CAIRO_FORMAT_ARGB32, c1 - c0, self->h);
  copy_columns (self, c0, c1, cairo_image_surface_get_data (copy),
                (gsize) cairo_image_surface_get_stride (copy));
  cairo_surface_mark_dirty (copy);
  cairo_surface_set_device_scale (copy, self->scale, self->scale);
  return copy;
}

cairo_t *
rs_trace_cairo (RsTrace *self)
{
  cairo_surface_mark_dirty (self->surface);
  self->cairo_dirty = TRUE;
  return cairo_create (self->surface);
}

void
rs_trace_free (RsTrace *self)
{
  if (!self)
    return;
  cairo_surface_destroy (self->surface);
  g_free (self);
}
