/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The raster a chart traces its series into, in device pixels. Decimated
 * series are written as one vertical span per pixel column straight into
 * the pixels (with coverage at the ends): tens of times cheaper than
 * having cairo fill or stroke the same shape, which keeps long series
 * smooth on software rendering. Polylines (zoomed in) go through cairo.
 */
#pragma once

#include <gtk/gtk.h>

G_BEGIN_DECLS

typedef struct _RsTrace RsTrace;

/* width x height logical pixels at the given scale factor, filled with
 * background (NULL: transparent) */
RsTrace *rs_trace_new (int width, int height, int scale, const GdkRGBA *background);
/* Span over column col (device pixels) from y_top to y_bot (logical
 * pixels, y_top <= y_bot), blended over what is there. */
void rs_trace_span (RsTrace *self, int col, double y_top, double y_bot, const GdkRGBA *colour);
/* Columns [c0, c1) (device pixels) set to colour (NULL: transparent). */
void rs_trace_fill_columns (RsTrace *self, int c0, int c1, const GdkRGBA *colour);
/* A one-pixel line at logical y over columns [c0, c1) (device pixels),
 * blended; vline_column: a vertical one at a device column. */
void rs_trace_hline_columns (RsTrace *self, double y, int c0, int c1, const GdkRGBA *colour);
void rs_trace_vline_column (RsTrace *self, int col, const GdkRGBA *colour);
/* A cairo context in logical pixels for polylines; destroy it before the
 * next span. */
cairo_t *rs_trace_cairo (RsTrace *self);
/* A copy of columns [c0, c1) (device pixels) as a texture, or as an image
 * surface (for GTK's cairo renderer, which would convert a texture pixel
 * by pixel on every frame); the raster stays. */
GdkTexture *rs_trace_copy_texture (RsTrace *self, int c0, int c1);
/* opaque: every pixel is (an opaque background under the traces): the
 * copy is RGB24, which cairo paints as a plain copy rather than a blend */
cairo_surface_t *rs_trace_copy_surface (RsTrace *self, int c0, int c1, gboolean opaque);
int rs_trace_get_scale (const RsTrace *self);
void rs_trace_free (RsTrace *self);

G_END_DECLS
