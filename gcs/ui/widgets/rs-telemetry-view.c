/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-telemetry-view.h"

#include <math.h>

#include "../rs-attitude-feed.h"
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
};

G_DEFINE_FINAL_TYPE (RsTelemetryView, rs_telemetry_view, GTK_TYPE_WIDGET)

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

static void
rs_telemetry_view_dispose (GObject *obj)
{
  RsTelemetryView *self = RS_TELEMETRY_VIEW (obj);
  g_clear_pointer (&self->paned, gtk_widget_unparent);
  g_clear_object (&self->axis);
  G_OBJECT_CLASS (rs_telemetry_view_parent_class)->dispose (obj);
}

static void
rs_telemetry_view_class_init (RsTelemetryViewClass *klass)
{
  G_OBJECT_CLASS (klass)->dispose = rs_telemetry_view_dispose;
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
      rs_compass_set_heading (self->compass, hm, ht, flags);
      /* every calibrated field reading: the estimator judges it (as it
       * does for a recorded session) */
      rs_attitude_feed_mag (&self->feed, s->t, cal);
    }
  else
    rs_compass_set_heading (self->compass, 0, 0, flags | RS_COMPASS_UNCALIBRATED);
}

static void
push_range (RsTelemetryView *self, const rs_sample *s)
{
  const rs_range_sample *r = &s->u.range;
  RsRangeState st = r->no_sensor ? RS_RANGE_STATE_NO_SENSOR : r->no_echo ? RS_RANGE_STATE_NO_ECHO : RS_RANGE_STATE_OK;
  rs_strip_chart_append (self->chart[RS_CHART_RANGE], 0, s->t, st == RS_RANGE_STATE_OK ? r->distance : NAN);
  rs_range_readout_set (self->range, st, r->distance,
                        r->temp_c);
}

void
rs_telemetry_view_push (RsTelemetryView *self, const rs_sample *samples, guint n)
{
  g_return_if_fail (RS_IS_TELEMETRY_VIEW (self));
  gboolean attitude_moved = FALSE;
  for (guint k = 0; k < n; k++)
    {
      const rs_sample *s = &samples[k];
      switch (s->kind)
        {
        case RS_SAMPLE_IMU:
          {
            rs_sample corrected;
            const rs_sample *c = self->imu_fn && self->imu_fn (self->imu_data, s, &corrected)
                                   ? &corrected : s;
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
        case RS_SAMPLE_MAG:
          push_mag (self, s);
          break;
        case RS_SAMPLE_RANGE:
          push_range (self, s);
          break;
        default:
          continue;
        }
      if (s->t > self->latest)
        self->latest = s->t;
    }
  if (attitude_moved)
    {
      double q[4], r, p, y;
      if (rs_attitude_feed_get (&self->feed, q, &r, &p, &y))
        rs_attitude_view_set_attitude (self->attitude, q, r, p, y);
    }
  rs_time_axis_set_latest (self->axis, self->latest);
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
  self->latest = 0;
  self->have_acc = FALSE;
}

double
rs_telemetry_view_get_latest (RsTelemetryView *self)
{
  return self->latest;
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
rs_telemetry_view_set_estimator (RsTelemetryView *self, rs_est_kind kind)
{
  rs_attitude_feed_init (&self->feed, kind);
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
