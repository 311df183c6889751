/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-chart-plot.h"

#include <math.h>
#include <string.h>

#include "rs-render.h"
#include "rs-trace.h"

/* Device columns a tile. Small enough that the newest tile, the one
 * redrawn and uploaded every frame, is cheap (a copy of 256 × height
 * pixels); large enough that the renderer has few textures to draw: GL on
 * llvmpipe spends per texture drawn, and 64-column tiles (80 textures in
 * the benchmark's window) cost about a millisecond a frame more. */
#define TILE 256

typedef struct {
  gint64 index; /* columns [index·TILE, (index + 1)·TILE) of its view */
  RsTrace *raster;
  GskRenderNode *node; /* NULL when the raster changed since */
  int part_a, part_b;  /* an edge tile shows only tile columns [a, b): */
  GskRenderNode *part; /* their node (no clip node: GL would test every pixel) */
} Tile;

typedef enum { MODE_NONE, MODE_SPANS, MODE_LINE } Mode;

struct _RsChartPlot {
  GHashTable *tiles; /* gint64 index -> Tile */
  RsPlotView view;   /* what the tiles were drawn for */
  gboolean have_view;
  Mode mode[RS_PLOT_MAX_SERIES];
  guint level[RS_PLOT_MAX_SERIES];    /* pyramid level the spans use, the same for every tile */
  double first_t[RS_PLOT_MAX_SERIES]; /* oldest sample: moves when the series drops old ones */
  double dirty_t, dirty_t1; /* new samples since the last frame lie in [dirty_t, dirty_t1] */
  float *mn, *mx;           /* decimation scratch */
  guint scratch_n;
  gsize last_visits;
  guint last_columns;
};

static void
tile_free (gpointer p)
{
  Tile *t = p;
  rs_trace_free (t->raster);
  g_clear_pointer (&t->node, gsk_render_node_unref);
  g_clear_pointer (&t->part, gsk_render_node_unref);
  g_free (t);
}

RsChartPlot *
rs_chart_plot_new (void)
{
  RsChartPlot *self = g_new0 (RsChartPlot, 1);
  self->tiles = g_hash_table_new_full (g_int64_hash, g_int64_equal, NULL, tile_free);
  self->dirty_t = INFINITY;
  self->dirty_t1 = -INFINITY;
  return self;
}

void
rs_chart_plot_free (RsChartPlot *self)
{
  if (!self)
    return;
  g_hash_table_destroy (self->tiles);
  g_free (self->mn);
  g_free (self->mx);
  g_free (self);
}

void
rs_chart_plot_invalidate (RsChartPlot *self)
{
  g_hash_table_remove_all (self->tiles);
  self->have_view = FALSE;
}

void
rs_chart_plot_changed_from (RsChartPlot *self, double t)
{
  if (t < self->dirty_t)
    self->dirty_t = t;
  if (t > self->dirty_t1)
    self->dirty_t1 = t;
}

gsize
rs_chart_plot_get_last_visits (const RsChartPlot *self)
{
  return self->last_visits;
}

guint
rs_chart_plot_get_last_columns (const RsChartPlot *self)
{
  return self->last_columns;
}

static gboolean
same_colour (const GdkRGBA *a, const GdkRGBA *b)
{
  return a->red == b->red && a->green == b->green && a->blue == b->blue && a->alpha == b->alpha;
}

/* Whether tiles drawn for a are right for b. */
static gboolean
same_view (const RsPlotView *a, const RsPlotView *b)
{
  if (a->width != b->width || a->height != b->height || a->scale != b->scale || a->dtc != b->dtc
      || a->y_lo != b->y_lo || a->y_hi != b->y_hi || a->gap_s != b->gap_s || a->xstep != b->xstep
      || a->n_hlines != b->n_hlines || a->n_series != b->n_series
      || a->cairo_nodes != b->cairo_nodes || !same_colour (&a->bg, &b->bg)
      || !same_colour (&a->grid, &b->grid))
    return FALSE;
  for (guint i = 0; i < a->n_hlines; i++)
    if (a->hline_y[i] != b->hline_y[i])
      return FALSE;
  for (guint i = 0; i < a->n_series; i++)
    if (a->series[i].data != b->series[i].data || a->series[i].visible != b->series[i].visible
        || !same_colour (&a->series[i].colour, &b->series[i].colour))
      return FALSE;
  return TRUE;
}

static gint64
floor_div (gint64 a, gint64 b)
{
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}

/* Columns a span's join and a short gap's bridge reach across. */
static gint64
context_columns (const RsPlotView *v)
{
  double g = ceil (v->gap_s / v->dtc) + 2;
  return (gint64) MIN (g, 4096.0);
}

#define MAP_Y(v) (ph - ((v) -ylo) * ky)

/* Min/max spans of one series over columns [ca, cb) of tile t: each
 * column's span reaches halfway to its neighbours' ranges so the trace is
 * continuous, and a gap shorter than gap_s is bridged. The neighbours up
 * to the context on either side are decimated as well, so the columns
 * come out as a full redraw would draw them. */
static void
draw_spans (RsChartPlot *self, Tile *t, const RsPlotView *v, const RsPlotSeries *s, gint64 ca,
            gint64 cb)
{
  gint64 g = context_columns (v);
  gint64 c0 = ca - g - 1, c1 = cb + g + 1;
  guint n = (guint) (c1 - c0);
  if (n > self->scratch_n)
    {
      self->mn = g_renew (float, self->mn, n);
      self->mx = g_renew (float, self->mx, n);
      self->scratch_n = n;
    }
  float *mn = self->mn, *mx = self->mx;
  self->last_visits += rs_chart_series_decimate_level (s->data, c0 * v->dtc, c1 * v->dtc, n,
                                                       self->level[s - v->series], mn, mx);
  double ph = v->height, ylo = v->y_lo, ky = ph / (v->y_hi - v->y_lo);
  double gap_cols = v->gap_s / v->dtc;
  const double half = 0.75; /* half the trace's thickness, logical px */
  guint first = (guint) (ca - c0), last = (guint) (cb - c0); /* columns to write */
  gint64 base = c0 - t->index * TILE;                        /* tile column of scratch 0 */
  guint prev = G_MAXUINT;
  for (guint c = 0; c < n; c++)
    {
      if (isnan (mn[c]))
        continue;
      gboolean join_prev = prev != G_MAXUINT && c - prev - 1 <= gap_cols;
      guint next = c + 1;
      while (next < n && isnan (mn[next]))
        next++;
      gboolean join_next = next < n && next - c - 1 <= gap_cols;
      if (c >= first && c < last)
        {
          float lo = mn[c], hi = mx[c];
          if (join_prev)
            {
              if (mx[prev] < lo)
                lo = 0.5f * (lo + mx[prev]);
              if (mn[prev] > hi)
                hi = 0.5f * (hi + mn[prev]);
            }
          if (join_next)
            {
              if (mx[next] < lo)
                lo = 0.5f * (mn[c] + mx[next]);
              if (mn[next] > hi)
                hi = 0.5f * (mx[c] + mn[next]);
            }
          rs_trace_span (t->raster, (int) (base + c), MAP_Y (hi) - half, MAP_Y (lo) + half,
                         &s->colour);
        }
      /* bridge the empty columns of a short gap */
      if (join_next && next > c + 1 && next > first && c + 1 < last)
        {
          double ya = MAP_Y (0.5f * (mn[c] + mx[c])), yb = MAP_Y (0.5f * (mn[next] + mx[next]));
          for (guint k = MAX (c + 1, first); k < MIN (next, last); k++)
            {
              double f = (double) (k - c) / (next - c);
              double y = ya + f * (yb - ya);
              rs_trace_span (t->raster, (int) (base + k), y - half, y + half, &s->colour);
            }
        }
      prev = c;
    }
}

/* A polyline through the samples of columns [ca, cb) of tile t (and one
 * beyond on each side), clipped to those columns. */
static void
draw_line (RsChartPlot *self, Tile *t, const RsPlotView *v, const RsPlotSeries *s, gint64 ca,
           gint64 cb, cairo_t *cr)
{
  const RsChartSeries *d = s->data;
  gsize len = rs_chart_series_len (d);
  gsize a = rs_chart_series_lower_bound (d, (ca - 2) * v->dtc);
  gsize b = MIN (rs_chart_series_lower_bound (d, (cb + 2) * v->dtc) + 1, len);
  a = a > 0 ? a - 1 : 0;
  if (a >= b)
    return;
  double ph = v->height, ylo = v->y_lo, ky = ph / (v->y_hi - v->y_lo);
  double sc = v->scale, x0 = (double) t->index * TILE;
  gboolean pen = FALSE;
  double prev_t = NAN;
  for (gsize i = a; i < b; i++)
    {
      double ts;
      float val;
      rs_chart_series_get (d, i, &ts, &val);
      if (isnan (val) || (!isnan (prev_t) && ts - prev_t > v->gap_s))
        pen = FALSE;
      prev_t = ts;
      if (isnan (val))
        continue;
      double x = (ts / v->dtc - x0) / sc;
      if (pen)
        cairo_line_to (cr, x, MAP_Y (val));
      else
        cairo_move_to (cr, x, MAP_Y (val));
      pen = TRUE;
    }
  self->last_visits += b - a;
  gdk_cairo_set_source_rgba (cr, &s->colour);
  cairo_stroke (cr);
}

#undef MAP_Y

/* Trace columns [ca, cb) of tile t from scratch: background, grid, series. */
static void
draw_columns (RsChartPlot *self, Tile *t, const RsPlotView *v, gint64 ca, gint64 cb)
{
  gint64 k0 = t->index * TILE;
  ca = MAX (ca, k0);
  cb = MIN (cb, k0 + TILE);
  if (cb <= ca)
    return;
  int la = (int) (ca - k0), lb = (int) (cb - k0);
  rs_trace_fill_columns (t->raster, la, lb, &v->bg);
  for (guint i = 0; i < v->n_hlines; i++)
    rs_trace_hline_columns (t->raster, MIN (v->hline_y[i], v->height - 1), la, lb, &v->grid);
  /* time grid: a line in the column of each multiple of xstep */
  double m0 = floor (ca * v->dtc / v->xstep), m1 = ceil (cb * v->dtc / v->xstep);
  for (double m = m0; m <= m1; m++)
    {
      gint64 col = (gint64) floor (m * v->xstep / v->dtc);
      if (col >= ca && col < cb)
        rs_trace_vline_column (t->raster, (int) (col - k0), &v->grid);
    }
  cairo_t *cr = NULL; /* one for the polylines of every series */
  for (guint i = 0; i < v->n_series; i++)
    {
      const RsPlotSeries *s = &v->series[i];
      if (!s->visible || !rs_chart_series_len (s->data))
        continue;
      if (self->mode[i] == MODE_SPANS)
        {
          if (cr) /* the spans write the pixels cairo has drawn so far */
            cairo_surface_flush (cairo_get_target (cr));
          draw_spans (self, t, v, s, ca, cb);
          if (cr)
            cairo_surface_mark_dirty (cairo_get_target (cr));
          continue;
        }
      if (!cr)
        {
          cr = rs_trace_cairo (t->raster);
          cairo_rectangle (cr, (ca - k0) / (double) v->scale, 0, (cb - ca) / (double) v->scale,
                           v->height);
          cairo_clip (cr);
          cairo_set_line_width (cr, 1.5);
          cairo_set_line_join (cr, CAIRO_LINE_JOIN_ROUND);
        }
      draw_line (self, t, v, s, ca, cb, cr);
    }
  if (cr)
    cairo_destroy (cr);
  self->last_columns += (guint) (cb - ca);
}

/* A node of tile columns [a, b), placed at the tile's column a. */
static GskRenderNode *
tile_node (Tile *t, const RsPlotView *v, int a, int b)
{
  double scale = rs_trace_get_scale (t->raster);
  graphene_rect_t bounds
      = GRAPHENE_RECT_INIT ((float) (a / scale), 0, (float) ((b - a) / scale), (float) v->height);
  if (v->cairo_nodes)
    {
      cairo_surface_t *copy = rs_trace_copy_surface (t->raster, a, b, v->bg.alpha >= 1);
      GskRenderNode *node = rs_image_node_new (copy, &bounds);
      cairo_surface_destroy (copy);
      return node;
    }
  g_autoptr (GdkTexture) tex = rs_trace_copy_texture (t->raster, a, b);
  return gsk_texture_node_new (tex, &bounds);
}

/* The node showing tile columns [a, b) of t, made again only when they or
 * the raster changed. */
static GskRenderNode *
visible_node (Tile *t, const RsPlotView *v, int a, int b)
{
  /* GTK's cairo renderer clips to a rectangle as cheaply as it copies:
   * the edge tiles are the whole tile's node clipped, not a copy of their
   * visible part at every step of the scroll */
  if ((a == 0 && b == TILE) || v->cairo_nodes)
    {
      if (!t->node)
        t->node = tile_node (t, v, 0, TILE);
      if (a == 0 && b == TILE)
        return t->node;
      if (!t->part || t->part_a != a || t->part_b != b)
        {
          g_clear_pointer (&t->part, gsk_render_node_unref);
          double scale = rs_trace_get_scale (t->raster);
          t->part = gsk_clip_node_new (t->node, &GRAPHENE_RECT_INIT ((float) (a / scale), 0,
                                                                     (float) ((b - a) / scale),
                                                                     (float) v->height));
          t->part_a = a;
          t->part_b = b;
        }
      return t->part;
    }
  if (!t->part || t->part_a != a || t->part_b != b)
    {
      g_clear_pointer (&t->part, gsk_render_node_unref);
      t->part = tile_node (t, v, a, b);
      t->part_a = a;
      t->part_b = b;
    }
  return t->part;
}

/* Polyline or spans for each series, and the pyramid level for the
 * spans, from the samples in view; with some hysteresis so a view near a
 * threshold does not flip from frame to frame. */
static gboolean
update_modes (RsChartPlot *self, const RsPlotView *v, gint64 k_first, guint n)
{
  gboolean changed = FALSE;
  for (guint i = 0; i < v->n_series; i++)
    {
      const RsChartSeries *d = v->series[i].data;
      gsize i0 = rs_chart_series_lower_bound (d, k_first * v->dtc);
      gsize i1 = rs_chart_series_lower_bound (d, (k_first + n) * v->dtc);
      double per_col = (double) (i1 - i0) / n;
      Mode m = self->mode[i];
      if (m == MODE_NONE)
        m = per_col >= 2 ? MODE_SPANS : MODE_LINE;
      else if (m == MODE_LINE && per_col >= 2.2)
        m = MODE_SPANS;
      else if (m == MODE_SPANS && per_col < 1.8)
        m = MODE_LINE;
      guint level = rs_chart_series_level_for (per_col);
      if (m == self->mode[i] && level != self->level[i]
          && rs_chart_series_level_for (per_col * 1.15) >= self->level[i]
          && rs_chart_series_level_for (per_col / 1.15) <= self->level[i])
        level = self->level[i]; /* within 15 % of the threshold: stay */
      if (level != self->level[i])
        changed = TRUE;
      self->level[i] = level;
      double first = NAN;
      rs_chart_series_time_range (d, &first, NULL);
      /* old samples dropped (or the series cleared): what tiles show of
       * them is gone */
      if (m != self->mode[i]
          || !(first == self->first_t[i] || (isnan (first) && isnan (self->first_t[i]))))
        changed = TRUE;
      self->mode[i] = m;
      self->first_t[i] = first;
    }
  return changed;
}

/* The times whose columns the samples new in [dirty_t, dirty_t1] change:
 * from the previous sample's (its trace now joins them; in spans, from
 * the start of the pyramid block it is in, as blocks are placed in the
 * column of their first sample) to the next sample's after them (a
 * series that arrived late joins what was drawn). Within those columns a
 * trace reaches no further than a column or two either side. */
static void
dirty_times (const RsChartPlot *self, const RsPlotView *v, double *ta, double *tb)
{
  *ta = self->dirty_t;
  *tb = self->dirty_t1;
  for (guint i = 0; i < v->n_series; i++)
    {
      const RsChartSeries *d = v->series[i].data;
      gsize len = rs_chart_series_len (d);
      if (!v->series[i].visible || !len)
        continue;
      gsize block = self->mode[i] == MODE_SPANS ? (gsize) 1 << (2 * self->level[i]) : 1;
      gsize a = rs_chart_series_lower_bound (d, self->dirty_t);
      if (a > 0)
        a--;
      a -= a % block;
      double t;
      rs_chart_series_get (d, a, &t, NULL);
      *ta = MIN (*ta, t);
      gsize b = rs_chart_series_lower_bound (d, self->dirty_t1);
      while (b < len)
        {
          rs_chart_series_get (d, b, &t, NULL);
          if (t > self->dirty_t1)
            break;
          b++;
        }
      if (b < len)
        *tb = MAX (*tb, t);
    }
}

void
rs_chart_plot_snapshot (RsChartPlot *self, GtkSnapshot *snapshot, const RsPlotView *v,
                        gint64 k_first)
{
  g_return_if_fail (v->n_series <= RS_PLOT_MAX_SERIES && v->n_hlines <= RS_PLOT_MAX_HLINES);
  self->last_visits = 0;
  self->last_columns = 0;
  guint n = (guint) MAX (1, v->width * v->scale);
  if (!(v->dtc > 0) || !(v->y_hi > v->y_lo))
    return;
  if (!self->have_view || !same_view (&self->view, v))
    {
      g_hash_table_remove_all (self->tiles);
      memset (self->mode, 0, sizeof self->mode);
    }
  if (update_modes (self, v, k_first, n))
    g_hash_table_remove_all (self->tiles);
  self->view = *v;
  self->have_view = TRUE;

  gint64 j0 = floor_div (k_first, TILE), j1 = floor_div (k_first + n - 1, TILE);
  /* the columns whose drawing the new samples change: theirs, and the
   * neighbours their trace joins or bridges to */
  gint64 dirty = G_MAXINT64 / 2, dirty_end = G_MININT64 / 2;
  if (isfinite (self->dirty_t) && isfinite (self->dirty_t1))
    {
      double ta, tb;
      dirty_times (self, v, &ta, &tb);
      dirty = (gint64) floor (ta / v->dtc) - 2;
      dirty_end = (gint64) floor (tb / v->dtc) + 3;
    }
  self->dirty_t = INFINITY;
  self->dirty_t1 = -INFINITY;

  /* tiles out of view go */
  GHashTableIter it;
  gpointer key, value;
  g_hash_table_iter_init (&it, self->tiles);
  while (g_hash_table_iter_next (&it, &key, &value))
    {
      Tile *t = value;
      if (t->index < j0 || t->index > j1)
        g_hash_table_iter_remove (&it);
    }

  for (gint64 j = j0; j <= j1; j++)
    {
      Tile *t = g_hash_table_lookup (self->tiles, &j);
      if (!t)
        {
          t = g_new0 (Tile, 1);
          t->index = j;
          t->raster
              = rs_trace_new (TILE / v->scale + (TILE % v->scale != 0), v->height, v->scale, NULL);
          g_hash_table_insert (self->tiles, &t->index, t);
          draw_columns (self, t, v, j * TILE, (j + 1) * TILE);
        }
      else if (dirty < (j + 1) * TILE && dirty_end > j * TILE)
        {
          draw_columns (self, t, v, MAX (dirty, j * TILE), MIN (dirty_end, (j + 1) * TILE));
          g_clear_pointer (&t->node, gsk_render_node_unref);
          g_clear_pointer (&t->part, gsk_render_node_unref);
        }
      int a = (int) (MAX (k_first, j * TILE) - j * TILE);
      int b = (int) (MIN (k_first + (gint64) n, (j + 1) * TILE) - j * TILE);
      gtk_snapshot_save (snapshot);
      gtk_snapshot_translate (snapshot,
                              &GRAPHENE_POINT_INIT ((float) (j * TILE - k_first) / v->scale, 0));
      gtk_snapshot_append_node (snapshot, visible_node (t, v, a, b));
      gtk_snapshot_restore (snapshot);
    }
}
