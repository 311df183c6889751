/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-telemetry-view.h"

#include <math.h>

#include "rs-attitude-feed.h"
#include "rs_heading.h"

struct _RsTelemetryView {
  GtkWidget parent_instance;
  GtkWidget *paned;
  RsTimeAxis *axis;
  RsStripChart *chart[RS_N_CHARTS];
  RsAttitudeView *attitude;
  RsCompass *compass;
  RsRangeReadout *range;
  RsAttitudeFeed feed;
  gboolean practical;
  double latest;
  RsHeadingFunc heading_fn;
  gpointer heading_data;
  RsImuCalibFunc imu_fn;
  gpointer imu_data;
  gboolean calibrated_charts;
  double last_acc[3];
  gboolean have_acc;
  gboolean tilt_from_attitude;

  /* the pacing: what the side views and the axis show next */
  double end;    /* the charts' right edge when following */
  gboolean news; /* something below is not shown yet */
  gboolean att_news, heading_news, range_news;
  double att_q[4], att_r, att_p, att_y;
  double head_m, head_t;
  RsCompassFlags head_flags;
  RsRangeState range_state;
  double range_m, range_temp;
  guint tick_id, slow_id;
  gint64 shown_us;   /* when news were last shown */
  GtkWindow *window; /* whose focus sets the pace, while mapped */
  gulong active_handler, follow_handler;
};

/* The pace: at most one update every FOCUSED_MS (the data come in 12–17
 * batches a second; a strip chart moved ten times a second reads as
 * smoothly, for two thirds of the frames), one every UNFOCUSED_MS while
 * the window is not focused (what is left of its CPU then is mostly the
 * link's and the frame itself: under 1 % of a core). */
#define FOCUSED_MS 100
#define UNFOCUSED_MS 2000

G_DEFINE_FINAL_TYPE (RsTelemetryView, rs_telemetry_view, GTK_TYPE_WIDGET)

enum { PROP_0, PROP_LATEST, N_PROPS };
static GParamSpec *props[N_PROPS];

/* samples a second a series may get at most: IMU blocks at full rate */
#define MAX_RATE_HZ 250.0

static void
apply_units (RsTelemetryView *self)
{
  gboolean p = self->practical;
  rs_strip_chart_set_unit (self->chart[RS_CHART_ACCEL], p ? "g" : "m/s²", p ? 1 / RS_G0 : 1);
  rs_strip_chart_set_unit (self->chart[RS_CHART_GYRO], p ? "°/s" : "rad/s", p ? 180 / G_PI : 1);
  rs_strip_chart_set_unit (self->chart[RS_CHART_MAG], "µT", 1);
  rs_strip_chart_set_unit (self->chart[RS_CHART_RANGE], p ? "cm" : "m", p ? 100 : 1);
  rs_range_readout_set_centimetres (self->range, p);
}

/* ---- pacing ------------------------------------------------------------------ */

static void
show_news (RsTelemetryView *self)
{
  if (!self->news)
    return;
  self->news = FALSE;
  self->shown_us = g_get_monotonic_time ();
  if (self->att_news)
    rs_attitude_view_set_attitude (self->attitude, self->att_q, self->att_r, self->att_p,
                                   self->att_y);
  if (self->heading_news)
    rs_compass_set_heading (self->compass, self->head_m, self->head_t, self->head_flags);
  if (self->range_news)
    rs_range_readout_set (self->range, self->range_state, self->range_m, self->range_temp);
  self->att_news = self->heading_news = self->range_news = FALSE;
  rs_time_axis_set_latest (self->axis, self->end);
  for (guint i = 0; i < RS_N_CHARTS; i++)
    rs_strip_chart_show_new (self->chart[i]); /* a late series inside the view */
}

static gboolean
on_tick (GtkWidget *w, GdkFrameClock *clock, gpointer data)
{
  RsTelemetryView *self = data;
  self->tick_id = 0;
  show_news (self);
  return G_SOURCE_REMOVE; /* the frame clock stops when nothing more comes */
}

static gboolean
on_slow (gpointer data)
{
  RsTelemetryView *self = data;
  self->slow_id = 0;
  if (self->window && gtk_window_is_active (self->window))
    {
      /* at the frame after the wait */
      if (!self->tick_id)
        self->tick_id = gtk_widget_add_tick_callback (GTK_WIDGET (self), on_tick, self, NULL);
    }
  else
    show_news (self);
  return G_SOURCE_REMOVE;
}

static void
cancel_pacing (RsTelemetryView *self)
{
  if (self->tick_id)
    gtk_widget_remove_tick_callback (GTK_WIDGET (self), self->tick_id);
  self->tick_id = 0;
  g_clear_handle_id (&self->slow_id, g_source_remove);
}

/* News came: shown at the next frame, or later (see push's comment). */
static void
schedule (RsTelemetryView *self)
{
  self->news = TRUE;
  if (!gtk_widget_get_mapped (GTK_WIDGET (self)))
    {
      show_news (self); /* nothing is drawn: the readouts stay current */
      return;
    }
  if (!rs_time_axis_get_follow (self->axis))
    return; /* paused: held until it follows again */
  if (self->tick_id || self->slow_id)
    return; /* on its way */
  gboolean focused = !self->window || gtk_window_is_active (self->window);
  gint64 wait_us
      = self->shown_us + (focused ? FOCUSED_MS : UNFOCUSED_MS) * 1000 - g_get_monotonic_time ();
  if (!focused)
    self->slow_id = g_timeout_add ((guint) MAX (wait_us / 1000, 0), on_slow, self);
  else if (wait_us > 2000)
    self->slow_id = g_timeout_add ((guint) (wait_us / 1000), on_slow, self);
  else
    self->tick_id = gtk_widget_add_tick_callback (GTK_WIDGET (self), on_tick, self, NULL);
}

static void
on_active (GObject *win, GParamSpec *ps, RsTelemetryView *self)
{
  /* focused again: the news at once, not at the end of the slow wait */
  g_clear_handle_id (&self->slow_id, g_source_remove);
  self->shown_us = 0;
  if (self->news)
    schedule (self);
}

static void
on_follow (GObject *axis, GParamSpec *ps, RsTelemetryView *self)
{
  if (self->news)
    schedule (self);
}

static void
rs_telemetry_view_map (GtkWidget *w)
{
  RsTelemetryView *self = RS_TELEMETRY_VIEW (w);
  GTK_WIDGET_CLASS (rs_telemetry_view_parent_class)->map (w);
  GtkRoot *root = gtk_widget_get_root (w);
  if (GTK_IS_WINDOW (root))
    {
      self->window = GTK_WINDOW (root);
      self->active_handler
          = g_signal_connect (root, "notify::is-active", G_CALLBACK (on_active), self);
    }
  show_news (self);
}

static void
rs_telemetry_view_unmap (GtkWidget *w)
{
  RsTelemetryView *self = RS_TELEMETRY_VIEW (w);
  if (self->window)
    g_clear_signal_handler (&self->active_handler, self->window);
  self->window = NULL;
  cancel_pacing (self);
  GTK_WIDGET_CLASS (rs_telemetry_view_parent_class)->unmap (w);
}

static void
rs_telemetry_view_dispose (GObject *obj)
{
  RsTelemetryView *self = RS_TELEMETRY_VIEW (obj);
  cancel_pacing (self);
  if (self->axis)
    g_clear_signal_handler (&self->follow_handler, self->axis);
  g_clear_pointer (&self->paned, gtk_widget_unparent);
  g_clear_object (&self->axis);
  G_OBJECT_CLASS (rs_telemetry_view_parent_class)->dispose (obj);
}

static void
rs_telemetry_view_get_property (GObject *obj, guint id, GValue *value, GParamSpec *pspec)
{
  RsTelemetryView *self = RS_TELEMETRY_VIEW (obj);
  switch (id)
    {
    case PROP_LATEST: g_value_set_double (value, self->latest); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (obj, id, pspec);
    }
}

static void
rs_telemetry_view_class_init (RsTelemetryViewClass *klass)
{
  G_OBJECT_CLASS (klass)->dispose = rs_telemetry_view_dispose;
  G_OBJECT_CLASS (klass)->get_property = rs_telemetry_view_get_property;
  /* the newest sample's time [s], 0 when none */
  props[PROP_LATEST]
      = g_param_spec_double ("latest", NULL, NULL, -G_MAXDOUBLE, G_MAXDOUBLE, 0,
                             G_PARAM_READABLE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  g_object_class_install_properties (G_OBJECT_CLASS (klass), N_PROPS, props);
  GTK_WIDGET_CLASS (klass)->map = rs_telemetry_view_map;
  GTK_WIDGET_CLASS (klass)->unmap = rs_telemetry_view_unmap;
  gtk_widget_class_set_layout_manager_type (GTK_WIDGET_CLASS (klass), GTK_TYPE_BIN_LAYOUT);
  gtk_widget_class_set_css_name (GTK_WIDGET_CLASS (klass), "rs-telemetry-view");
}

static RsStripChart *
add_chart (RsTelemetryView *self, GtkWidget *box, const char *title, const char *const *names,
           guint n, double min_span)
{
  RsStripChart *c = RS_STRIP_CHART (rs_strip_chart_new (title));
  rs_strip_chart_set_axis (c, self->axis);
  for (guint i = 0; i < n; i++)
    rs_strip_chart_add_series (c, names[i], i);
  rs_strip_chart_set_min_span (c, min_span);
  rs_strip_chart_set_paced (c, TRUE); /* drawn at show_news */
  gtk_widget_set_vexpand (GTK_WIDGET (c), TRUE);
  gtk_box_append (GTK_BOX (box), GTK_WIDGET (c));
  return c;
}

static void
rs_telemetry_view_init (RsTelemetryView *self)
{
  static const char *const xyz[] = { "x", "y", "z" };
  static const char *const dist[] = { "distance" };
  self->axis = rs_time_axis_new (30);
  self->latest = 0;
  self->follow_handler
      = g_signal_connect (self->axis, "notify::follow", G_CALLBACK (on_follow), self);

  GtkWidget *charts = gtk_box_new (GTK_ORIENTATION_VERTICAL, 2);
  self->chart[RS_CHART_ACCEL] = add_chart (self, charts, "Accelerometer", xyz, 3, 2.0);
  self->chart[RS_CHART_GYRO] = add_chart (self, charts, "Gyroscope", xyz, 3, 0.2);
  self->chart[RS_CHART_MAG] = add_chart (self, charts, "Magnetometer", xyz, 3, 10.0);
  self->chart[RS_CHART_RANGE] = add_chart (self, charts, "Range", dist, 1, 0.1);
  /* range comes at about 16 Hz: a missed echo or two is not a gap */
  rs_strip_chart_set_gap (self->chart[RS_CHART_RANGE], 1.0);

  GtkWidget *side = gtk_box_new (GTK_ORIENTATION_VERTICAL, 8);
  gtk_widget_set_size_request (side, 300, -1);
  self->attitude = RS_ATTITUDE_VIEW (rs_attitude_view_new ());
  gtk_widget_set_vexpand (GTK_WIDGET (self->attitude), TRUE);
  self->compass = RS_COMPASS (rs_compass_new ());
  self->range = RS_RANGE_READOUT (rs_range_readout_new ());
  gtk_widget_set_margin_start (GTK_WIDGET (self->range), 8);
  gtk_widget_set_margin_end (GTK_WIDGET (self->range), 8);
  gtk_widget_set_margin_bottom (GTK_WIDGET (self->range), 6);
  gtk_box_append (GTK_BOX (side), GTK_WIDGET (self->attitude));
  gtk_box_append (GTK_BOX (side), GTK_WIDGET (self->compass));
  gtk_box_append (GTK_BOX (side), GTK_WIDGET (self->range));

  self->paned = gtk_paned_new (GTK_ORIENTATION_HORIZONTAL);
  gtk_paned_set_start_child (GTK_PANED (self->paned), charts);
  gtk_paned_set_end_child (GTK_PANED (self->paned), side);
  gtk_paned_set_resize_end_child (GTK_PANED (self->paned), FALSE);
  gtk_paned_set_shrink_end_child (GTK_PANED (self->paned), FALSE);
  gtk_widget_set_parent (self->paned, GTK_WIDGET (self));

  rs_attitude_feed_init (&self->feed, RS_EST_ROBUST);
  self->calibrated_charts = TRUE;
  self->tilt_from_attitude = TRUE;
  apply_units (self);
  rs_telemetry_view_set_history (self, 30 * 60);
}

GtkWidget *
rs_telemetry_view_new (void)
{
  return g_object_new (RS_TYPE_TELEMETRY_VIEW, NULL);
}

RsTimeAxis *
rs_telemetry_view_get_axis (RsTelemetryView *self)
{
  return self->axis;
}

RsStripChart *
rs_telemetry_view_get_chart (RsTelemetryView *self, RsChartKind kind)
{
  g_return_val_if_fail (kind < RS_N_CHARTS, NULL);
  return self->chart[kind];
}

RsAttitudeView *
rs_telemetry_view_get_attitude (RsTelemetryView *self)
{
  return self->attitude;
}

RsCompass *
rs_telemetry_view_get_compass (RsTelemetryView *self)
{
  return self->compass;
}

RsRangeReadout *
rs_telemetry_view_get_range (RsTelemetryView *self)
{
  return self->range;
}

static void
push_mag (RsTelemetryView *self, const rs_sample *s)
{
  const rs_mag_sample *m = &s->u.mag;
  if (m->overflow)
    {
      /* an overflowed axis is not a reading: leave a gap */
      for (guint i = 0; i < 3; i++)
        rs_strip_chart_append (self->chart[RS_CHART_MAG], i, s->t, NAN);
      return;
    }
  double cal[3], hm, ht;
  RsCompassFlags flags = RS_COMPASS_UNCALIBRATED;
  /* the tilt comes from the calibrated specific force (last_acc), or from
   * the attitude estimate while the rig accelerates */
  double tilt[3], q[4], r, p, y, fe[3];
  gboolean est = self->tilt_from_attitude && rs_attitude_feed_get (&self->feed, q, &r, &p, &y);
  if (est)
    rs_heading_force_of_attitude (q, RS_G0, fe);
  rs_heading_tilt_force (self->last_acc, est ? fe : NULL, RS_G0, 0.03, tilt);
  gboolean have = self->heading_fn && self->have_acc
                  && self->heading_fn (self->heading_data, m->b, tilt, cal, &hm, &ht, &flags);
  const double *shown = have && self->calibrated_charts ? cal : m->b;
  for (guint i = 0; i < 3; i++)
    rs_strip_chart_append (self->chart[RS_CHART_MAG], i, s->t, shown[i]);
  if (have)
    {
      /* every calibrated field reading: the estimator judges it (as it
       * does for a recorded session) */
      rs_attitude_feed_mag (&self->feed, s->t, cal);
    }
  else
    hm = ht = 0, flags |= RS_COMPASS_UNCALIBRATED;
  self->head_m = hm;
  self->head_t = ht;
  self->head_flags = flags;
  self->heading_news = TRUE;
}

static void
push_range (RsTelemetryView *self, const rs_sample *s)
{
  const rs_range_sample *r = &s->u.range;
  RsRangeState st = r->no_sensor ? RS_RANGE_STATE_NO_SENSOR
                    : r->no_echo ? RS_RANGE_STATE_NO_ECHO
                                 : RS_RANGE_STATE_OK;
  rs_strip_chart_append (self->chart[RS_CHART_RANGE], 0, s->t,
                         st == RS_RANGE_STATE_OK ? r->distance : NAN);
  self->range_state = st;
  self->range_m = r->distance;
  self->range_temp = r->temp_c;
  self->range_news = TRUE;
}

void
rs_telemetry_view_push (RsTelemetryView *self, const rs_sample *samples, guint n)
{
  g_return_if_fail (RS_IS_TELEMETRY_VIEW (self));
  gboolean attitude_moved = FALSE;
  double latest = self->latest;
  for (guint k = 0; k < n; k++)
    {
      const rs_sample *s = &samples[k];
      switch (s->kind)
        {
        case RS_SAMPLE_IMU:
          {
            rs_sample corrected;
            const rs_sample *c
                = self->imu_fn && self->imu_fn (self->imu_data, s, &corrected) ? &corrected : s;
            const rs_sample *shown = self->calibrated_charts ? c : s;
            for (guint i = 0; i < 3; i++)
              {
                rs_strip_chart_append (self->chart[RS_CHART_ACCEL], i, s->t, shown->u.imu.f[i]);
                rs_strip_chart_append (self->chart[RS_CHART_GYRO], i, s->t, shown->u.imu.w[i]);
                self->last_acc[i] = c->u.imu.f[i];
              }
            self->have_acc = TRUE;
            attitude_moved |= rs_attitude_feed_imu (&self->feed, c);
          }
          break;
        case RS_SAMPLE_MAG: push_mag (self, s); break;
        case RS_SAMPLE_RANGE: push_range (self, s); break;
        default: continue;
        }
      if (s->t > self->latest)
        self->latest = s->t;
    }
  if (attitude_moved
      && rs_attitude_feed_get (&self->feed, self->att_q, &self->att_r, &self->att_p, &self->att_y))
    self->att_news = TRUE;
  if (self->latest > self->end)
    self->end = self->latest;
  if (self->latest != latest)
    g_object_notify_by_pspec (G_OBJECT (self), props[PROP_LATEST]);
  if (n)
    schedule (self);
}

void
rs_telemetry_view_set_end (RsTelemetryView *self, double t)
{
  g_return_if_fail (RS_IS_TELEMETRY_VIEW (self));
  self->end = t;
  schedule (self);
}

void
rs_telemetry_view_flush (RsTelemetryView *self)
{
  g_return_if_fail (RS_IS_TELEMETRY_VIEW (self));
  cancel_pacing (self);
  show_news (self);
}

void
rs_telemetry_view_clear (RsTelemetryView *self)
{
  g_return_if_fail (RS_IS_TELEMETRY_VIEW (self));
  for (guint i = 0; i < RS_N_CHARTS; i++)
    rs_strip_chart_clear (self->chart[i]);
  rs_attitude_feed_reset (&self->feed);
  rs_attitude_view_clear (self->attitude);
  rs_compass_clear (self->compass);
  rs_range_readout_set (self->range, RS_RANGE_STATE_NONE, NAN, NAN);
  if (self->latest != 0)
    {
      self->latest = 0;
      g_object_notify_by_pspec (G_OBJECT (self), props[PROP_LATEST]);
    }
  self->end = 0;
  self->have_acc = FALSE;
  cancel_pacing (self);
  self->news = self->att_news = self->heading_news = self->range_news = FALSE;
}

void
rs_telemetry_view_set_practical_units (RsTelemetryView *self, gboolean practical)
{
  self->practical = practical;
  apply_units (self);
}

void
rs_telemetry_view_set_history (RsTelemetryView *self, double seconds)
{
  gsize cap = (gsize) (MAX (seconds, 10) * MAX_RATE_HZ);
  for (guint i = 0; i < RS_N_CHARTS; i++)
    rs_strip_chart_set_capacity (self->chart[i], cap);
}

void
rs_telemetry_view_set_heading_func (RsTelemetryView *self, RsHeadingFunc fn, gpointer user_data)
{
  self->heading_fn = fn;
  self->heading_data = user_data;
}

void
rs_telemetry_view_set_imu_calibration (RsTelemetryView *self, RsImuCalibFunc fn, gpointer user_data)
{
  self->imu_fn = fn;
  self->imu_data = user_data;
}

void
rs_telemetry_view_set_calibrated_charts (RsTelemetryView *self, gboolean calibrated)
{
  self->calibrated_charts = calibrated;
}

void
rs_telemetry_view_set_tilt_from_attitude (RsTelemetryView *self, gboolean on)
{
  self->tilt_from_attitude = on;
}

gboolean
rs_telemetry_view_get_calibrated_charts (RsTelemetryView *self)
{
  return self->calibrated_charts;
}
