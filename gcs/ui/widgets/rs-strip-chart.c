/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-strip-chart.h"

#include <math.h>
#include <time.h>

#include "rs-render.h"
#include "rs-trace.h"
#include "../rs-theme.h"

#define MARGIN_LEFT 58.0
#define MARGIN_RIGHT 10.0
#define MARGIN_TOP 24.0
#define MARGIN_BOTTOM 20.0

typedef struct {
  char *name;
  guint colour;
  gboolean visible;
  RsChartSeries *data;
  double legend_x0, legend_x1; /* where its legend entry was drawn */
} Series;

struct _RsStripChart {
  GtkWidget parent_instance;

  char *title;
  char *unit;
  double unit_scale;
  double min_span;
  double gap_s;
  double cursor_t;

  RsTimeAxis *axis;
  gulong axis_handler;

  GPtrArray *series; /* Series* */

  /* y axis in SI; auto unless fixed */
  gboolean y_auto;
  double y_lo, y_hi;

  /* pointer */
  double hover_x; /* NAN when outside */
  double drag_end0, drag_span0, drag_ylo0, drag_yhi0;

  /* per-frame scratch */
  float *mn, *mx;
  guint scratch_n;
  gsize last_visits;
  gint64 last_snapshot_ns; /* thread CPU time of the last snapshot */

  PangoLayout *layout;
};

G_DEFINE_FINAL_TYPE (RsStripChart, rs_strip_chart, GTK_TYPE_WIDGET)

static void
series_free (gpointer p)
{
  Series *s = p;
  g_free (s->name);
  rs_chart_series_free (s->data);
  g_free (s);
}

/* ---- geometry ----------------------------------------------------------- */

static void
plot_rect (RsStripChart *self, graphene_rect_t *r)
{
  double w = gtk_widget_get_width (GTK_WIDGET (self));
  double h = gtk_widget_get_height (GTK_WIDGET (self));
  graphene_rect_init (r, MARGIN_LEFT, MARGIN_TOP,
                      MAX (1.0, w - MARGIN_LEFT - MARGIN_RIGHT),
                      MAX (1.0, h - MARGIN_TOP - MARGIN_BOTTOM));
}

void
rs_strip_chart_get_plot_area (RsStripChart *self, graphene_rect_t *out)
{
  g_return_if_fail (RS_IS_STRIP_CHART (self));
  plot_rect (self, out);
}

static double
x_to_time (RsStripChart *self, double x)
{
  graphene_rect_t r;
  double t0, t1;
  plot_rect (self, &r);
  rs_time_axis_get_range (self->axis, &t0, &t1);
  return t0 + (x - r.origin.x) / r.size.width * (t1 - t0);
}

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
      Series *s = g_ptr_array_index (self->series, i);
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

/* ---- drawing ------------------------------------------------------------ */

static void
append_text (GtkSnapshot *snapshot, PangoLayout *layout, const char *text,
             double x, double y, double xalign, const GdkRGBA *colour,
             double *width_out)
{
  int w, h;
  pango_layout_set_text (layout, text, -1);
  pango_layout_get_pixel_size (layout, &w, &h);
  gtk_snapshot_save (snapshot);
  gtk_snapshot_translate (snapshot, &GRAPHENE_POINT_INIT ((float) (x - xalign * w),
                                                          (float) (y - h / 2.0)));
  gtk_snapshot_append_layout (snapshot, layout, colour);
  gtk_snapshot_restore (snapshot);
  if (width_out)
    *width_out = w;
}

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

/* Trace one series into the raster: per-column min/max spans when there
 * are more samples than columns, a polyline through the samples when
 * zoomed in closer. Coordinates are relative to the plot's corner. */
static void
draw_series (RsStripChart *self, RsTrace *trace, Series *s, const GdkRGBA *colour,
             double pw, double ph, double t0, double t1)
{
  double ylo = self->y_lo, yhi = self->y_hi;
  double ky = ph / (yhi - ylo);
#define MAP_Y(v) (ph - ((v) - ylo) * ky)
  gsize i0 = rs_chart_series_lower_bound (s->data, t0);
  gsize i1 = rs_chart_series_lower_bound (s->data, t1);
  gsize len = rs_chart_series_len (s->data);
  guint n = (guint) rs_trace_get_columns (trace);

  if (i1 - i0 < 2 * (gsize) n)
    {
      /* few samples: a polyline through them, one beyond each edge */
      cairo_t *cr = rs_trace_cairo (trace);
      gboolean pen = FALSE;
      gsize a = i0 > 0 ? i0 - 1 : 0, b = MIN (i1 + 1, len);
      double prev_t = NAN;
      for (gsize i = a; i < b; i++)
        {
          double t;
          float v;
          rs_chart_series_get (s->data, i, &t, &v);
          if (isnan (v) || (!isnan (prev_t) && t - prev_t > self->gap_s))
            pen = FALSE;
          prev_t = t;
          if (isnan (v))
            continue;
          double x = (t - t0) / (t1 - t0) * pw;
          if (pen)
            cairo_line_to (cr, x, MAP_Y (v));
          else
            cairo_move_to (cr, x, MAP_Y (v));
          pen = TRUE;
        }
      self->last_visits += b - a;
      cairo_set_line_width (cr, 1.5);
      cairo_set_line_join (cr, CAIRO_LINE_JOIN_ROUND);
      gdk_cairo_set_source_rgba (cr, colour);
      cairo_stroke (cr);
      cairo_destroy (cr);
      return;
    }

  if (n > self->scratch_n)
    {
      self->mn = g_renew (float, self->mn, n);
      self->mx = g_renew (float, self->mx, n);
      self->scratch_n = n;
    }
  float *mn = self->mn, *mx = self->mx;
  self->last_visits += rs_chart_series_decimate (s->data, t0, t1, n, mn, mx);
  /* each column's span reaches halfway to its neighbours' ranges so the
   * trace is continuous; a gap longer than gap_s stays open */
  double gap_cols = self->gap_s / (t1 - t0) * n;
  const double half = 0.75; /* half the trace's thickness, logical px */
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
      float lo = mn[c], hi = mx[c];
      if (join_prev)
        {
          if (mx[prev] < lo) lo = 0.5f * (lo + mx[prev]);
          if (mn[prev] > hi) hi = 0.5f * (hi + mn[prev]);
        }
      if (join_next)
        {
          if (mx[next] < lo) lo = 0.5f * (mn[c] + mx[next]);
          if (mn[next] > hi) hi = 0.5f * (mx[c] + mn[next]);
        }
      rs_trace_span (trace, (int) c, MAP_Y (hi) - half, MAP_Y (lo) + half, colour);
      /* bridge empty columns of a short gap */
      if (join_next && next > c + 1)
        {
          double ya = MAP_Y (0.5f * (mn[c] + mx[c])), yb = MAP_Y (0.5f * (mn[next] + mx[next]));
          for (guint k = c + 1; k < next; k++)
            {
              double f = (double) (k - c) / (next - c);
              double y = ya + f * (yb - ya);
              rs_trace_span (trace, (int) k, y - half, y + half, colour);
            }
        }
      prev = c;
    }
#undef MAP_Y
}

static void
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
  plot_rect (self, &r);
  rs_time_axis_get_range (self->axis, &t0, &t1);
  if (self->y_auto)
    update_autoscale (self, t0, t1);
  self->last_visits = 0;

  /* background, grid and traces are one raster: a single texture for the
   * renderer to draw, which matters most on software GL */
  RsTrace *trace = rs_trace_new ((int) ceil (r.size.width), (int) ceil (r.size.height),
                                 gtk_widget_get_scale_factor (widget), &pal.plot_bg);

  /* grid and tick labels: y */
  double ys = self->unit_scale;
  double dlo = self->y_lo * ys, dhi = self->y_hi * ys;
  double ystep = rs_nice_step (dhi - dlo, MAX (2, (guint) (r.size.height / 36)), FALSE);
  for (double v = ceil (dlo / ystep) * ystep; v <= dhi + ystep * 1e-9; v += ystep)
    {
      double y = r.origin.y + r.size.height - (v - dlo) / (dhi - dlo) * r.size.height;
      rs_trace_hline (trace, MIN (y - r.origin.y, r.size.height - 1), &pal.grid);
      format_tick (buf, sizeof buf, fabs (v) < ystep * 1e-6 ? 0 : v, ystep);
      append_text (snapshot, self->layout, buf, r.origin.x - 4, y, 1.0, &pal.fg_dim, NULL);
    }
  /* grid and tick labels: time */
  double xstep = rs_nice_step (t1 - t0, MAX (2, (guint) (r.size.width / 90)), TRUE);
  for (double t = ceil (t0 / xstep) * xstep; t <= t1; t += xstep)
    {
      double x = r.origin.x + (t - t0) / (t1 - t0) * r.size.width;
      rs_trace_vline (trace, x - r.origin.x, &pal.grid);
      rs_format_time (buf, sizeof buf, t, xstep);
      append_text (snapshot, self->layout, buf, x, r.origin.y + r.size.height + MARGIN_BOTTOM / 2,
                   0.5, &pal.fg_dim, NULL);
    }

  /* the series */
  gboolean any = FALSE;
  for (guint i = 0; i < self->series->len; i++)
    {
      Series *s = g_ptr_array_index (self->series, i);
      if (!s->visible || !rs_chart_series_len (s->data))
        continue;
      any = TRUE;
      draw_series (self, trace, s, &pal.series[s->colour % RS_PALETTE_N_SERIES],
                   r.size.width, r.size.height, t0, t1);
    }
  g_autoptr (GdkTexture) traced = rs_trace_free_to_texture (trace);
  gtk_snapshot_append_texture (snapshot, traced,
                               &GRAPHENE_RECT_INIT (r.origin.x, r.origin.y,
                                                    (float) ceil (r.size.width),
                                                    (float) ceil (r.size.height)));

  if (!any)
    append_text (snapshot, self->layout, "Waiting for data", r.origin.x + r.size.width / 2,
                 r.origin.y + r.size.height / 2, 0.5, &pal.fg_dim, NULL);

  /* replay cursor and pointer */
  if (!isnan (self->cursor_t) && self->cursor_t >= t0 && self->cursor_t <= t1)
    {
      double x = r.origin.x + (self->cursor_t - t0) / (t1 - t0) * r.size.width;
      gtk_snapshot_append_color (snapshot, &pal.cursor,
                                 &GRAPHENE_RECT_INIT ((float) x - 1, r.origin.y, 2, r.size.height));
    }
  double t_read = t1;
  gboolean hovering = !isnan (self->hover_x) && self->hover_x >= r.origin.x;
  if (hovering)
    {
      t_read = x_to_time (self, self->hover_x);
      gtk_snapshot_append_color (snapshot, &pal.grid,
                                 &GRAPHENE_RECT_INIT ((float) self->hover_x, r.origin.y, 1, r.size.height));
    }

  /* title row: unit over the y labels, title, legend with values */
  append_text (snapshot, self->layout, self->unit, MARGIN_LEFT - 4, MARGIN_TOP / 2, 1.0,
               &pal.fg_dim, NULL);
  double x = MARGIN_LEFT, w;
  g_snprintf (buf, sizeof buf, "<b>%s</b>", self->title);
  pango_layout_set_markup (self->layout, buf, -1);
  {
    int tw, th;
    pango_layout_get_pixel_size (self->layout, &tw, &th);
    gtk_snapshot_save (snapshot);
    gtk_snapshot_translate (snapshot, &GRAPHENE_POINT_INIT ((float) x, (float) (MARGIN_TOP / 2 - th / 2.0)));
    gtk_snapshot_append_layout (snapshot, self->layout, &pal.fg);
    gtk_snapshot_restore (snapshot);
    pango_layout_set_attributes (self->layout, NULL);
    x += tw + 14;
  }
  if (hovering)
    {
      rs_format_time (buf, sizeof buf, t_read, 0.01);
      append_text (snapshot, self->layout, buf, x, MARGIN_TOP / 2, 0, &pal.fg_dim, &w);
      x += w + 12;
    }
  for (guint i = 0; i < self->series->len; i++)
    {
      Series *s = g_ptr_array_index (self->series, i);
      const GdkRGBA *c = &pal.series[s->colour % RS_PALETTE_N_SERIES];
      s->legend_x0 = x;
      gtk_snapshot_append_color (snapshot, c,
                                 &GRAPHENE_RECT_INIT ((float) x, MARGIN_TOP / 2 - 1.5f, 12, 3));
      x += 16;
      float v;
      if (s->visible && rs_chart_series_value_at (s->data, t_read, NULL, &v) && !isnan (v))
        {
          char val[32];
          format_value (val, sizeof val, v * ys);
          g_snprintf (buf, sizeof buf, "%s %s", s->name, val);
        }
      else
        g_snprintf (buf, sizeof buf, "%s", s->name);
      append_text (snapshot, self->layout, buf, x, MARGIN_TOP / 2, 0,
                   s->visible ? &pal.fg : &pal.fg_dim, &w);
      x += w;
      s->legend_x1 = x;
      x += 12;
    }
  clock_gettime (CLOCK_THREAD_CPUTIME_ID, &cpu1);
  self->last_snapshot_ns = (cpu1.tv_sec - cpu0.tv_sec) * G_GINT64_CONSTANT (1000000000)
                           + (cpu1.tv_nsec - cpu0.tv_nsec);
}

/* ---- input ----------------------------------------------------------- */

static gboolean
on_scroll (GtkEventControllerScroll *ctl, double dx, double dy, RsStripChart *self)
{
  GdkModifierType mods = gtk_event_controller_get_current_event_state (GTK_EVENT_CONTROLLER (ctl));
  double t0, t1;
  rs_time_axis_get_range (self->axis, &t0, &t1);
  double anchor = isnan (self->hover_x) ? t1 : x_to_time (self, self->hover_x);
  if (mods & GDK_CONTROL_MASK)
    {
      double f = pow (1.2, dy);
      double mid = 0.5 * (self->y_lo + self->y_hi), half = 0.5 * (self->y_hi - self->y_lo) * f;
      rs_strip_chart_set_y_range (self, mid - half, mid + half);
      return TRUE;
    }
  if (mods & GDK_SHIFT_MASK)
    {
      rs_time_axis_pan (self->axis, 0.1 * (dy + dx) * (t1 - t0));
      return TRUE;
    }
  if (dx != 0)
    rs_time_axis_pan (self->axis, 0.1 * dx * (t1 - t0));
  if (dy != 0)
    rs_time_axis_zoom (self->axis, pow (1.25, dy), anchor);
  return TRUE;
}

static void
on_motion (GtkEventControllerMotion *ctl, double x, double y, RsStripChart *self)
{
  self->hover_x = x;
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

static void
on_leave (GtkEventControllerMotion *ctl, RsStripChart *self)
{
  self->hover_x = NAN;
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

static void
on_drag_begin (GtkGestureDrag *g, double x, double y, RsStripChart *self)
{
  self->drag_end0 = rs_time_axis_get_end (self->axis);
  self->drag_span0 = rs_time_axis_get_span (self->axis);
  self->drag_ylo0 = self->y_lo;
  self->drag_yhi0 = self->y_hi;
}

static void
on_drag_update (GtkGestureDrag *g, double ox, double oy, RsStripChart *self)
{
  graphene_rect_t r;
  plot_rect (self, &r);
  if (fabs (ox) >= 2)
    rs_time_axis_set_view (self->axis, self->drag_end0 - ox / r.size.width * self->drag_span0,
                           self->drag_span0);
  if (!self->y_auto && fabs (oy) >= 2)
    {
      double dy = oy / r.size.height * (self->drag_yhi0 - self->drag_ylo0);
      self->y_lo = self->drag_ylo0 + dy;
      self->y_hi = self->drag_yhi0 + dy;
      gtk_widget_queue_draw (GTK_WIDGET (self));
    }
}

static void
on_pressed (GtkGestureClick *g, int n_press, double x, double y, RsStripChart *self)
{
  if (n_press == 2)
    {
      self->y_auto = TRUE;
      rs_time_axis_set_follow (self->axis, TRUE);
      gtk_widget_queue_draw (GTK_WIDGET (self));
    }
  else if (n_press == 1)
    {
      /* a click on a legend entry shows or hides that series */
      if (y > MARGIN_TOP)
        return;
      for (guint i = 0; i < self->series->len; i++)
        {
          Series *s = g_ptr_array_index (self->series, i);
          if (x >= s->legend_x0 && x <= s->legend_x1)
            rs_strip_chart_set_series_visible (self, i, !s->visible);
        }
    }
}

/* ---- object ----------------------------------------------------------- */

static void
on_axis_changed (RsTimeAxis *axis, RsStripChart *self)
{
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

static void
rs_strip_chart_measure (GtkWidget *w, GtkOrientation o, int for_size, int *min,
                        int *nat, int *min_base, int *nat_base)
{
  if (o == GTK_ORIENTATION_HORIZONTAL)
    *min = 240, *nat = 640;
  else
    *min = 110, *nat = 180;
}

static void
rs_strip_chart_dispose (GObject *obj)
{
  RsStripChart *self = RS_STRIP_CHART (obj);
  if (self->axis)
    g_clear_signal_handler (&self->axis_handler, self->axis);
  g_clear_object (&self->axis);
  g_clear_object (&self->layout);
  G_OBJECT_CLASS (rs_strip_chart_parent_class)->dispose (obj);
}

static void
rs_strip_chart_finalize (GObject *obj)
{
  RsStripChart *self = RS_STRIP_CHART (obj);
  g_ptr_array_unref (self->series);
  g_free (self->title);
  g_free (self->unit);
  g_free (self->mn);
  g_free (self->mx);
  G_OBJECT_CLASS (rs_strip_chart_parent_class)->finalize (obj);
}

static void
rs_strip_chart_css_changed (GtkWidget *w, GtkCssStyleChange *change)
{
  GTK_WIDGET_CLASS (rs_strip_chart_parent_class)->css_changed (w, change);
  /* theme switched: colours come from the palette at the next frame */
  gtk_widget_queue_draw (w);
}

static void
rs_strip_chart_class_init (RsStripChartClass *klass)
{
  GObjectClass *oc = G_OBJECT_CLASS (klass);
  GtkWidgetClass *wc = GTK_WIDGET_CLASS (klass);
  oc->dispose = rs_strip_chart_dispose;
  oc->finalize = rs_strip_chart_finalize;
  wc->snapshot = rs_strip_chart_snapshot;
  wc->measure = rs_strip_chart_measure;
  wc->css_changed = rs_strip_chart_css_changed;
  gtk_widget_class_set_css_name (wc, "rs-strip-chart");
}

static void
rs_strip_chart_init (RsStripChart *self)
{
  GtkWidget *w = GTK_WIDGET (self);
  self->series = g_ptr_array_new_with_free_func (series_free);
  self->title = g_strdup ("");
  self->unit = g_strdup ("");
  self->unit_scale = 1;
  self->min_span = 1;
  self->gap_s = 0.5;
  self->cursor_t = NAN;
  self->hover_x = NAN;
  self->y_auto = TRUE;
  self->layout = gtk_widget_create_pango_layout (w, NULL);
  rs_strip_chart_set_axis (self, NULL);

  GtkEventController *scroll = gtk_event_controller_scroll_new (GTK_EVENT_CONTROLLER_SCROLL_BOTH_AXES);
  g_signal_connect (scroll, "scroll", G_CALLBACK (on_scroll), self);
  gtk_widget_add_controller (w, scroll);
  GtkEventController *motion = gtk_event_controller_motion_new ();
  g_signal_connect (motion, "motion", G_CALLBACK (on_motion), self);
  g_signal_connect (motion, "leave", G_CALLBACK (on_leave), self);
  gtk_widget_add_controller (w, motion);
  GtkGesture *drag = gtk_gesture_drag_new ();
  g_signal_connect (drag, "drag-begin", G_CALLBACK (on_drag_begin), self);
  g_signal_connect (drag, "drag-update", G_CALLBACK (on_drag_update), self);
  gtk_widget_add_controller (w, GTK_EVENT_CONTROLLER (drag));
  GtkGesture *click = gtk_gesture_click_new ();
  g_signal_connect (click, "pressed", G_CALLBACK (on_pressed), self);
  gtk_widget_add_controller (w, GTK_EVENT_CONTROLLER (click));
  gtk_widget_set_focusable (w, TRUE);
}

GtkWidget *
rs_strip_chart_new (const char *title)
{
  RsStripChart *self = g_object_new (RS_TYPE_STRIP_CHART, NULL);
  rs_strip_chart_set_title (self, title);
  return GTK_WIDGET (self);
}

void
rs_strip_chart_set_title (RsStripChart *self, const char *title)
{
  g_return_if_fail (RS_IS_STRIP_CHART (self));
  g_free (self->title);
  self->title = g_markup_escape_text (title ? title : "", -1);
  gtk_accessible_update_property (GTK_ACCESSIBLE (self), GTK_ACCESSIBLE_PROPERTY_LABEL,
                                  title ? title : "", -1);
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

const char *
rs_strip_chart_get_title (RsStripChart *self)
{
  return self->title;
}

void
rs_strip_chart_set_axis (RsStripChart *self, RsTimeAxis *axis)
{
  g_return_if_fail (RS_IS_STRIP_CHART (self));
  if (self->axis)
    g_clear_signal_handler (&self->axis_handler, self->axis);
  g_clear_object (&self->axis);
  self->axis = axis ? g_object_ref (axis) : rs_time_axis_new (30);
  self->axis_handler = g_signal_connect (self->axis, "changed", G_CALLBACK (on_axis_changed), self);
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

RsTimeAxis *
rs_strip_chart_get_axis (RsStripChart *self)
{
  return self->axis;
}

void
rs_strip_chart_set_unit (RsStripChart *self, const char *label, double scale)
{
  g_return_if_fail (RS_IS_STRIP_CHART (self));
  g_free (self->unit);
  self->unit = g_strdup (label ? label : "");
  self->unit_scale = scale != 0 ? scale : 1;
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

const char *
rs_strip_chart_get_unit (RsStripChart *self)
{
  return self->unit;
}

void
rs_strip_chart_set_min_span (RsStripChart *self, double span_si)
{
  self->min_span = span_si > 0 ? span_si : 1;
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

void
rs_strip_chart_set_y_range (RsStripChart *self, double lo, double hi)
{
  g_return_if_fail (RS_IS_STRIP_CHART (self));
  self->y_auto = !(hi > lo);
  if (!self->y_auto)
    {
      self->y_lo = lo;
      self->y_hi = hi;
    }
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

void
rs_strip_chart_get_y_range (RsStripChart *self, double *lo, double *hi)
{
  *lo = self->y_lo;
  *hi = self->y_hi;
}

void
rs_strip_chart_set_gap (RsStripChart *self, double gap_s)
{
  self->gap_s = gap_s > 0 ? gap_s : 0.5;
}

guint
rs_strip_chart_add_series (RsStripChart *self, const char *name, guint colour)
{
  g_return_val_if_fail (RS_IS_STRIP_CHART (self), 0);
  Series *s = g_new0 (Series, 1);
  s->name = g_strdup (name);
  s->colour = colour;
  s->visible = TRUE;
  s->data = rs_chart_series_new ();
  if (self->series->len)
    rs_chart_series_set_capacity (s->data, rs_chart_series_get_capacity (
        ((Series *) g_ptr_array_index (self->series, 0))->data));
  g_ptr_array_add (self->series, s);
  return self->series->len - 1;
}

guint
rs_strip_chart_get_n_series (RsStripChart *self)
{
  return self->series->len;
}

RsChartSeries *
rs_strip_chart_get_series (RsStripChart *self, guint index)
{
  g_return_val_if_fail (RS_IS_STRIP_CHART (self) && index < self->series->len, NULL);
  return ((Series *) g_ptr_array_index (self->series, index))->data;
}

const char *
rs_strip_chart_get_series_name (RsStripChart *self, guint index)
{
  g_return_val_if_fail (RS_IS_STRIP_CHART (self) && index < self->series->len, NULL);
  return ((Series *) g_ptr_array_index (self->series, index))->name;
}

void
rs_strip_chart_get_series_color (RsStripChart *self, guint index, GdkRGBA *out)
{
  g_return_if_fail (RS_IS_STRIP_CHART (self) && index < self->series->len);
  RsPalette pal;
  rs_palette_for_widget (GTK_WIDGET (self), &pal);
  *out = pal.series[((Series *) g_ptr_array_index (self->series, index))->colour % RS_PALETTE_N_SERIES];
}

void
rs_strip_chart_set_series_visible (RsStripChart *self, guint index, gboolean visible)
{
  g_return_if_fail (RS_IS_STRIP_CHART (self) && index < self->series->len);
  ((Series *) g_ptr_array_index (self->series, index))->visible = visible;
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

void
rs_strip_chart_append (RsStripChart *self, guint index, double t, double v)
{
  g_return_if_fail (RS_IS_STRIP_CHART (self) && index < self->series->len);
  Series *s = g_ptr_array_index (self->series, index);
  if (rs_chart_series_append (s->data, t, (float) v))
    gtk_widget_queue_draw (GTK_WIDGET (self));
}

void
rs_strip_chart_clear (RsStripChart *self)
{
  g_return_if_fail (RS_IS_STRIP_CHART (self));
  for (guint i = 0; i < self->series->len; i++)
    rs_chart_series_clear (((Series *) g_ptr_array_index (self->series, i))->data);
  self->y_lo = self->y_hi = 0;
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

void
rs_strip_chart_set_capacity (RsStripChart *self, gsize samples)
{
  for (guint i = 0; i < self->series->len; i++)
    rs_chart_series_set_capacity (((Series *) g_ptr_array_index (self->series, i))->data, samples);
}

void
rs_strip_chart_set_cursor (RsStripChart *self, double t)
{
  self->cursor_t = t;
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

gsize
rs_strip_chart_get_last_visits (RsStripChart *self)
{
  return self->last_visits;
}

gint64
rs_strip_chart_get_last_snapshot_ns (RsStripChart *self)
{
  return self->last_snapshot_ns;
}

gboolean
rs_strip_chart_save_png (RsStripChart *self, const char *path, GError **error)
{
  return rs_widget_save_png (GTK_WIDGET (self), path, error);
}
