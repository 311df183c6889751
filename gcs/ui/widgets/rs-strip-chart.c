/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * RsStripChart (rs-strip-chart.h): the object, its series and settings.
 * Drawing is in rs-strip-chart-draw.c (with rs-chart-plot.c for the plot
 * area), input in rs-strip-chart-input.c.
 */
#include <math.h>

#include "rs-render.h"
#include "rs-strip-chart-private.h"
#include "rs-palette.h"

G_DEFINE_FINAL_TYPE (RsStripChart, rs_strip_chart, GTK_TYPE_WIDGET)

static void rs_strip_chart_set_title (RsStripChart *self, const char *title);

enum { PROP_0, PROP_UNIT, N_PROPS };
static GParamSpec *props[N_PROPS];

static void
series_free (gpointer p)
{
  RsStripSeries *s = p;
  g_free (s->name);
  rs_chart_series_free (s->data);
  g_free (s);
}

void
rs_strip_chart_plot_rect (RsStripChart *self, graphene_rect_t *r)
{
  double w = gtk_widget_get_width (GTK_WIDGET (self));
  double h = gtk_widget_get_height (GTK_WIDGET (self));
  graphene_rect_init (r, RS_STRIP_CHART_MARGIN_LEFT, RS_STRIP_CHART_MARGIN_TOP,
                      MAX (1.0, w - RS_STRIP_CHART_MARGIN_LEFT - RS_STRIP_CHART_MARGIN_RIGHT),
                      MAX (1.0, h - RS_STRIP_CHART_MARGIN_TOP - RS_STRIP_CHART_MARGIN_BOTTOM));
}

void
rs_strip_chart_get_plot_area (RsStripChart *self, graphene_rect_t *out)
{
  g_return_if_fail (RS_IS_STRIP_CHART (self));
  rs_strip_chart_plot_rect (self, out);
}

static void
on_axis_changed (RsTimeAxis *axis, RsStripChart *self)
{
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

static void
rs_strip_chart_measure (GtkWidget *w, GtkOrientation o, int for_size, int *min, int *nat,
                        int *min_base, int *nat_base)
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
  g_clear_handle_id (&self->legend_timer, g_source_remove);
  G_OBJECT_CLASS (rs_strip_chart_parent_class)->dispose (obj);
}

static void
rs_strip_chart_finalize (GObject *obj)
{
  RsStripChart *self = RS_STRIP_CHART (obj);
  g_ptr_array_unref (self->series);
  g_free (self->title);
  g_free (self->unit);
  rs_chart_plot_free (self->plot);
  rs_text_cache_free (self->text);
  G_OBJECT_CLASS (rs_strip_chart_parent_class)->finalize (obj);
}

static void
rs_strip_chart_css_changed (GtkWidget *w, GtkCssStyleChange *change)
{
  GTK_WIDGET_CLASS (rs_strip_chart_parent_class)->css_changed (w, change);
  /* theme switched: colours come from the palette at the next frame, the
   * labels are laid out again */
  rs_text_cache_clear (RS_STRIP_CHART (w)->text);
  gtk_widget_queue_draw (w);
}

static void
rs_strip_chart_get_property (GObject *obj, guint id, GValue *value, GParamSpec *pspec)
{
  RsStripChart *self = RS_STRIP_CHART (obj);
  switch (id)
    {
    case PROP_UNIT: g_value_set_string (value, self->unit); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (obj, id, pspec);
    }
}

static void
rs_strip_chart_class_init (RsStripChartClass *klass)
{
  GObjectClass *oc = G_OBJECT_CLASS (klass);
  GtkWidgetClass *wc = GTK_WIDGET_CLASS (klass);
  oc->dispose = rs_strip_chart_dispose;
  oc->finalize = rs_strip_chart_finalize;
  oc->get_property = rs_strip_chart_get_property;
  /* the unit the values are shown in ("g", "°"; "" for SI as stored) */
  props[PROP_UNIT] = g_param_spec_string (
      "unit", NULL, NULL, "", G_PARAM_READABLE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  g_object_class_install_properties (oc, N_PROPS, props);
  wc->snapshot = rs_strip_chart_snapshot;
  wc->measure = rs_strip_chart_measure;
  wc->css_changed = rs_strip_chart_css_changed;
  gtk_widget_class_set_css_name (wc, "rs-strip-chart");
}

static void
rs_strip_chart_init (RsStripChart *self)
{
  self->series = g_ptr_array_new_with_free_func (series_free);
  self->plot = rs_chart_plot_new ();
  self->title = g_strdup ("");
  self->unit = g_strdup ("");
  self->unit_scale = 1;
  self->min_span = 1;
  self->gap_s = 0.5;
  self->cursor_t = NAN;
  self->hover_x = NAN;
  self->y_auto = TRUE;
  self->layout = gtk_widget_create_pango_layout (GTK_WIDGET (self), NULL);
  self->text = rs_text_cache_new ();
  rs_strip_chart_set_axis (self, NULL);
  rs_strip_chart_add_controllers (self);
}

GtkWidget *
rs_strip_chart_new (const char *title)
{
  RsStripChart *self = g_object_new (RS_TYPE_STRIP_CHART, NULL);
  rs_strip_chart_set_title (self, title);
  return GTK_WIDGET (self);
}

static void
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
  if (g_strcmp0 (self->unit, label ? label : "") != 0)
    {
      g_free (self->unit);
      self->unit = g_strdup (label ? label : "");
      g_object_notify_by_pspec (G_OBJECT (self), props[PROP_UNIT]);
    }
  self->unit_scale = scale != 0 ? scale : 1;
  gtk_widget_queue_draw (GTK_WIDGET (self));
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
  RsStripSeries *s = g_new0 (RsStripSeries, 1);
  s->name = g_strdup (name);
  s->colour = colour;
  s->visible = TRUE;
  s->data = rs_chart_series_new ();
  if (self->series->len)
    rs_chart_series_set_capacity (
        s->data, rs_chart_series_get_capacity (
                     ((RsStripSeries *) g_ptr_array_index (self->series, 0))->data));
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
  return ((RsStripSeries *) g_ptr_array_index (self->series, index))->data;
}

void
rs_strip_chart_get_series_color (RsStripChart *self, guint index, GdkRGBA *out)
{
  g_return_if_fail (RS_IS_STRIP_CHART (self) && index < self->series->len);
  RsPalette pal;
  rs_palette_for_widget (GTK_WIDGET (self), &pal);
  *out = pal.series[((RsStripSeries *) g_ptr_array_index (self->series, index))->colour
                    % RS_PALETTE_N_SERIES];
}

void
rs_strip_chart_set_series_visible (RsStripChart *self, guint index, gboolean visible)
{
  g_return_if_fail (RS_IS_STRIP_CHART (self) && index < self->series->len);
  ((RsStripSeries *) g_ptr_array_index (self->series, index))->visible = visible;
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

void
rs_strip_chart_append (RsStripChart *self, guint index, double t, double v)
{
  g_return_if_fail (RS_IS_STRIP_CHART (self) && index < self->series->len);
  RsStripSeries *s = g_ptr_array_index (self->series, index);
  if (rs_chart_series_append (s->data, t, (float) v))
    {
      rs_chart_plot_changed_from (self->plot, t);
      /* drawn again when the sample shows (with its trace's reach to the
       * last one drawn): a sample past the view's end (live data while
       * paused; the view following, which the axis moves at its own pace)
       * waits for the view to get there */
      self->fresh = TRUE;
      if (!self->paced
          && (!(self->view_t1 > self->view_t0)
              || (t < self->view_t1 && t >= self->view_t0 - self->gap_s)))
        gtk_widget_queue_draw (GTK_WIDGET (self));
    }
}

void
rs_strip_chart_set_paced (RsStripChart *self, gboolean paced)
{
  g_return_if_fail (RS_IS_STRIP_CHART (self));
  self->paced = paced;
}

void
rs_strip_chart_show_new (RsStripChart *self)
{
  g_return_if_fail (RS_IS_STRIP_CHART (self));
  if (self->fresh)
    gtk_widget_queue_draw (GTK_WIDGET (self));
  self->fresh = FALSE;
}

void
rs_strip_chart_clear (RsStripChart *self)
{
  g_return_if_fail (RS_IS_STRIP_CHART (self));
  for (guint i = 0; i < self->series->len; i++)
    rs_chart_series_clear (((RsStripSeries *) g_ptr_array_index (self->series, i))->data);
  rs_chart_plot_invalidate (self->plot);
  self->y_lo = self->y_hi = 0;
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

void
rs_strip_chart_take_series_data (RsStripChart *self, guint index, RsChartSeries *data)
{
  g_return_if_fail (RS_IS_STRIP_CHART (self) && index < self->series->len && data);
  RsStripSeries *s = g_ptr_array_index (self->series, index);
  rs_chart_series_free (s->data);
  s->data = data;
  rs_chart_plot_invalidate (self->plot);
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

void
rs_strip_chart_set_capacity (RsStripChart *self, gsize samples)
{
  for (guint i = 0; i < self->series->len; i++)
    rs_chart_series_set_capacity (((RsStripSeries *) g_ptr_array_index (self->series, i))->data,
                                  samples);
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

guint
rs_strip_chart_get_last_columns (RsStripChart *self)
{
  return rs_chart_plot_get_last_columns (self->plot);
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
