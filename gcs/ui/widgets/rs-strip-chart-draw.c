/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The strip chart's frame: the y range (autoscaled in display units),
 * the view put on whole device columns so the plot's tiles stay valid as
 * it scrolls, the grid and tick labels, the plot (rs-chart-plot.h), the
 * replay cursor and the pointer line, the title row with the legend.
 */
#include <math.h>
#include <time.h>

#include "rs-render.h"
#include "rs-strip-chart-private.h"
#include "rs-palette.h"

#define MARGIN_LEFT RS_STRIP_CHART_MARGIN_LEFT
#define MARGIN_TOP RS_STRIP_CHART_MARGIN_TOP
#define MARGIN_BOTTOM RS_STRIP_CHART_MARGIN_BOTTOM

/* ---- y scaling -------------------------------------------------------- */

static void
nice_range (double lo, double hi, double *out_lo, double *out_hi)
{
  double step = rs_nice_step (hi - lo, 4, FALSE);
  *out_lo = floor (lo / step) * step;
  *out_hi = ceil (hi / step) * step;
  if (*out_hi <= *out_lo)
    *out_hi = *out_lo + step;
}

static void
update_autoscale (RsStripChart *self, double t0, double t1)
{
  float lo = NAN, hi = NAN;
  for (guint i = 0; i < self->series->len; i++)
    {
      RsStripSeries *s = g_ptr_array_index (self->series, i);
      float a, b;
      if (!s->visible || !rs_chart_series_bounds (s->data, t0, t1, &a, &b))
        continue;
      if (isnan (lo) || a < lo)
        lo = a;
      if (isnan (hi) || b > hi)
        hi = b;
    }
  if (isnan (lo))
    {
      if (!(self->y_hi > self->y_lo))
        {
          self->y_lo = -self->min_span / 2;
          self->y_hi = self->min_span / 2;
        }
      return;
    }
  double span = MAX ((double) hi - lo, self->min_span);
  double mid = 0.5 * ((double) hi + lo);
  double want_lo = mid - 0.55 * span, want_hi = mid + 0.55 * span;
  /* grow at once, shrink only when the data fill less than 40 % */
  gboolean outside = want_lo < self->y_lo || want_hi > self->y_hi;
  gboolean too_big = (want_hi - want_lo) < 0.4 * (self->y_hi - self->y_lo);
  if (outside || too_big || !(self->y_hi > self->y_lo))
    {
      /* round in display units so the ticks land on round numbers */
      double lo_d, hi_d;
      nice_range (want_lo * self->unit_scale, want_hi * self->unit_scale, &lo_d, &hi_d);
      self->y_lo = lo_d / self->unit_scale;
      self->y_hi = hi_d / self->unit_scale;
      if (self->y_lo > self->y_hi)
        {
          double tmp = self->y_lo;
          self->y_lo = self->y_hi;
          self->y_hi = tmp;
        }
    }
}

/* ---- text ------------------------------------------------------------- */

static void
format_value (char *buf, gsize len, double v)
{
  double a = fabs (v);
  if (a != 0 && (a < 0.01 || a >= 1e5))
    g_snprintf (buf, len, "%.2e", v);
  else
    g_snprintf (buf, len, a < 1 ? "%.3f" : a < 100 ? "%.2f" : "%.0f", v);
}

static void
format_tick (char *buf, gsize len, double v, double step)
{
  int decimals = (int) MAX (0, -floor (log10 (step) + 1e-9));
  if (fabs (v) >= 1e5 || (step < 1e-3 && v != 0))
    g_snprintf (buf, len, "%.1e", v);
  else
    g_snprintf (buf, len, "%.*f", decimals, v);
}

static gboolean
legend_refresh (gpointer data)
{
  RsStripChart *self = data;
  self->legend_timer = 0;
  gtk_widget_queue_draw (GTK_WIDGET (self));
  return G_SOURCE_REMOVE;
}

/* The title row: unit over the y labels, title, legend with the values at
 * t_read (the pointer's time when hovering). */
static void
draw_title_row (RsStripChart *self, GtkSnapshot *snapshot, const RsPalette *pal, gboolean hovering,
                double t_read)
{
  char buf[64];
  rs_text_cache_draw (self->text, snapshot, self->layout, self->unit, FALSE, MARGIN_LEFT - 4,
                      MARGIN_TOP / 2, 1.0, &pal->fg_dim);
  double x = MARGIN_LEFT, w;
  g_snprintf (buf, sizeof buf, "<b>%s</b>", self->title);
  x += rs_text_cache_draw (self->text, snapshot, self->layout, buf, TRUE, x, MARGIN_TOP / 2, 0,
                           &pal->fg)
       + 14;
  if (hovering)
    {
      rs_format_time (buf, sizeof buf, t_read, 0.01);
      w = rs_text_cache_draw (self->text, snapshot, self->layout, buf, FALSE, x, MARGIN_TOP / 2, 0,
                              &pal->fg_dim);
      x += w + 12;
    }
  gboolean stale = FALSE;
  for (guint i = 0; i < self->series->len; i++)
    {
      RsStripSeries *s = g_ptr_array_index (self->series, i);
      const GdkRGBA *c = &pal->series[s->colour % RS_PALETTE_N_SERIES];
      s->legend_x0 = x;
      gtk_snapshot_append_color (snapshot, c,
                                 &GRAPHENE_RECT_INIT ((float) x, MARGIN_TOP / 2 - 1.5f, 12, 3));
      x += 16;
      float v;
      /* the newest values: read out four times a second at most (a new
       * text is laid out anew); the pointer's, at once */
      gint64 now = g_get_monotonic_time ();
      gboolean paced = !hovering && s->visible && rs_time_axis_get_follow (self->axis);
      if (paced && now - s->legend_us < G_USEC_PER_SEC / 4)
        stale = TRUE;
      else
        {
          if (s->visible && rs_chart_series_value_at (s->data, t_read, NULL, &v) && !isnan (v))
            {
              char val[32];
              format_value (val, sizeof val, v * self->unit_scale);
              g_snprintf (s->legend, sizeof s->legend, "%s %s", s->name, val);
            }
          else
            g_snprintf (s->legend, sizeof s->legend, "%s", s->name);
          s->legend_us = paced ? now : 0;
        }
      w = rs_text_cache_draw (self->text, snapshot, self->layout, s->legend, FALSE, x,
                              MARGIN_TOP / 2, 0, s->visible ? &pal->fg : &pal->fg_dim);
      x += w;
      s->legend_x1 = x;
      x += 12;
    }
  /* values held back: drawn once more if no frame comes after this one */
  g_clear_handle_id (&self->legend_timer, g_source_remove);
  if (stale)
    self->legend_timer = g_timeout_add (300, legend_refresh, self);
}

/* ---- the frame ---------------------------------------------------------- */

double
rs_strip_chart_x_to_time (RsStripChart *self, double x)
{
  graphene_rect_t r;
  rs_strip_chart_plot_rect (self, &r);
  double w = ceil (r.size.width);
  if (!(self->view_t1 > self->view_t0)) /* not drawn yet */
    rs_time_axis_get_range (self->axis, &self->view_t0, &self->view_t1);
  return self->view_t0 + (x - r.origin.x) / w * (self->view_t1 - self->view_t0);
}

void
rs_strip_chart_snapshot (GtkWidget *widget, GtkSnapshot *snapshot)
{
  RsStripChart *self = RS_STRIP_CHART (widget);
  RsPalette pal;
  graphene_rect_t r;
  double t0, t1;
  char buf[64];

  struct timespec cpu0, cpu1;
  clock_gettime (CLOCK_THREAD_CPUTIME_ID, &cpu0);
  rs_palette_for_widget (widget, &pal);
  rs_strip_chart_plot_rect (self, &r);
  rs_time_axis_get_range (self->axis, &t0, &t1);

  /* the view on whole device columns, the newest sample's column at the
   * right edge: column k holds [k·dtc, (k+1)·dtc) in every frame */
  RsPlotView v = { 0 };
  v.width = (int) ceil (r.size.width);
  v.height = (int) ceil (r.size.height);
  v.scale = MAX (1, gtk_widget_get_scale_factor (widget));
  guint n = (guint) (v.width * v.scale);
  v.dtc = (t1 - t0) / n;
  gint64 k_first = (gint64) floor (t1 / v.dtc) - n + 1;
  self->view_t0 = k_first * v.dtc;
  self->view_t1 = (k_first + n) * v.dtc;
  double vt0 = self->view_t0, vt1 = self->view_t1;
  if (self->y_auto)
    update_autoscale (self, vt0, vt1);

  /* grid and tick labels: y, in display units */
  double ys = self->unit_scale;
  double dlo = self->y_lo * ys, dhi = self->y_hi * ys;
  double ystep = rs_nice_step (dhi - dlo, MAX (2, (guint) (r.size.height / 36)), FALSE);
  for (double val = ceil (dlo / ystep) * ystep; val <= dhi + ystep * 1e-9; val += ystep)
    {
      double y = r.size.height - (val - dlo) / (dhi - dlo) * r.size.height;
      if (v.n_hlines < RS_PLOT_MAX_HLINES)
        v.hline_y[v.n_hlines++] = y;
      format_tick (buf, sizeof buf, fabs (val) < ystep * 1e-6 ? 0 : val, ystep);
      rs_text_cache_draw (self->text, snapshot, self->layout, buf, FALSE, r.origin.x - 4,
                          r.origin.y + y, 1.0, &pal.fg_dim);
    }
  /* time: a label under each grid line, in the line's column */
  v.xstep = rs_nice_step (vt1 - vt0, MAX (2, (guint) (r.size.width / 90)), TRUE);
  for (double t = ceil (vt0 / v.xstep) * v.xstep; t < vt1; t += v.xstep)
    {
      double x = r.origin.x + (floor (t / v.dtc) - k_first) / v.scale;
      rs_format_time (buf, sizeof buf, t, v.xstep);
      rs_text_cache_draw (self->text, snapshot, self->layout, buf, FALSE, x,
                          r.origin.y + r.size.height + MARGIN_BOTTOM / 2, 0.5, &pal.fg_dim);
    }

  /* the plot: background, grid and traces, from the tiles */
  v.y_lo = self->y_lo;
  v.y_hi = self->y_hi;
  v.gap_s = self->gap_s;
  v.bg = pal.plot_bg;
  v.grid = pal.grid;
  GtkNative *native = gtk_widget_get_native (widget);
  GskRenderer *renderer = native ? gtk_native_get_renderer (native) : NULL;
  v.cairo_nodes = renderer && GSK_IS_CAIRO_RENDERER (renderer);
  gboolean any = FALSE;
  for (guint i = 0; i < self->series->len && v.n_series < RS_PLOT_MAX_SERIES; i++)
    {
      RsStripSeries *s = g_ptr_array_index (self->series, i);
      v.series[v.n_series++]
          = (RsPlotSeries){ s->data, pal.series[s->colour % RS_PALETTE_N_SERIES], s->visible };
      any |= s->visible && rs_chart_series_len (s->data) > 0;
    }
  gtk_snapshot_save (snapshot);
  gtk_snapshot_translate (snapshot, &r.origin);
  rs_chart_plot_snapshot (self->plot, snapshot, &v, k_first);
  gtk_snapshot_restore (snapshot);
  self->last_visits = rs_chart_plot_get_last_visits (self->plot);

  if (!any)
    rs_text_cache_draw (self->text, snapshot, self->layout, "Waiting for data", FALSE,
                        r.origin.x + r.size.width / 2, r.origin.y + r.size.height / 2, 0.5,
                        &pal.fg_dim);

  /* replay cursor and pointer */
  if (!isnan (self->cursor_t) && self->cursor_t >= vt0 && self->cursor_t <= vt1)
    {
      double x = r.origin.x + (self->cursor_t - vt0) / (vt1 - vt0) * v.width;
      gtk_snapshot_append_color (snapshot, &pal.cursor,
                                 &GRAPHENE_RECT_INIT ((float) x - 1, r.origin.y, 2, r.size.height));
    }
  double t_read = t1;
  gboolean hovering = !isnan (self->hover_x) && self->hover_x >= r.origin.x;
  if (hovering)
    {
      t_read = rs_strip_chart_x_to_time (self, self->hover_x);
      gtk_snapshot_append_color (
          snapshot, &pal.grid,
          &GRAPHENE_RECT_INIT ((float) self->hover_x, r.origin.y, 1, r.size.height));
    }
  draw_title_row (self, snapshot, &pal, hovering, t_read);
  clock_gettime (CLOCK_THREAD_CPUTIME_ID, &cpu1);
  self->last_snapshot_ns = (cpu1.tv_sec - cpu0.tv_sec) * G_GINT64_CONSTANT (1000000000)
                           + (cpu1.tv_nsec - cpu0.tv_nsec);
}
