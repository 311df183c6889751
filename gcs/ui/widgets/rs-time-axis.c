/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-time-axis.h"

#include <math.h>

struct _RsTimeAxis {
  GObject parent_instance;
  double end, span, latest;
  gboolean follow, have_latest;
};

G_DEFINE_FINAL_TYPE (RsTimeAxis, rs_time_axis, G_TYPE_OBJECT)

enum { CHANGED, N_SIGNALS };
static guint signals[N_SIGNALS];

enum { PROP_0, PROP_FOLLOW, PROP_SPAN, PROP_LATEST, N_PROPS };
static GParamSpec *props[N_PROPS];

#define SPAN_MIN 0.05
#define SPAN_MAX (24 * 3600.0)

static void
changed (RsTimeAxis *self)
{
  g_signal_emit (self, signals[CHANGED], 0);
}

static void
rs_time_axis_get_property (GObject *obj, guint id, GValue *v, GParamSpec *ps)
{
  RsTimeAxis *self = RS_TIME_AXIS (obj);
  switch (id)
    {
    case PROP_FOLLOW: g_value_set_boolean (v, self->follow); break;
    case PROP_SPAN: g_value_set_double (v, self->span); break;
    case PROP_LATEST: g_value_set_double (v, self->latest); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (obj, id, ps);
    }
}

static void
rs_time_axis_set_property (GObject *obj, guint id, const GValue *v, GParamSpec *ps)
{
  RsTimeAxis *self = RS_TIME_AXIS (obj);
  switch (id)
    {
    case PROP_FOLLOW: rs_time_axis_set_follow (self, g_value_get_boolean (v)); break;
    case PROP_SPAN: rs_time_axis_set_span (self, g_value_get_double (v)); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (obj, id, ps);
    }
}

static void
rs_time_axis_class_init (RsTimeAxisClass *klass)
{
  GObjectClass *oc = G_OBJECT_CLASS (klass);
  oc->get_property = rs_time_axis_get_property;
  oc->set_property = rs_time_axis_set_property;
  props[PROP_FOLLOW]
      = g_param_spec_boolean ("follow", NULL, NULL, TRUE,
                              G_PARAM_READWRITE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  props[PROP_SPAN]
      = g_param_spec_double ("span", NULL, NULL, SPAN_MIN, SPAN_MAX, 30,
                             G_PARAM_READWRITE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  /* the newest time there is data for [s] (read-only: set_latest) */
  props[PROP_LATEST]
      = g_param_spec_double ("latest", NULL, NULL, -G_MAXDOUBLE, G_MAXDOUBLE, 0,
                             G_PARAM_READABLE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  g_object_class_install_properties (oc, N_PROPS, props);
  signals[CHANGED] = g_signal_new ("changed", G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST, 0, NULL,
                                   NULL, NULL, G_TYPE_NONE, 0);
}

static void
rs_time_axis_init (RsTimeAxis *self)
{
  self->span = 30;
  self->follow = TRUE;
}

RsTimeAxis *
rs_time_axis_new (double span_s)
{
  RsTimeAxis *self = g_object_new (RS_TYPE_TIME_AXIS, NULL);
  self->span = CLAMP (span_s, SPAN_MIN, SPAN_MAX);
  self->end = self->span;
  return self;
}

double
rs_time_axis_get_end (RsTimeAxis *self)
{
  return self->end;
}
double
rs_time_axis_get_span (RsTimeAxis *self)
{
  return self->span;
}
gboolean
rs_time_axis_get_follow (RsTimeAxis *self)
{
  return self->follow;
}

void
rs_time_axis_get_range (RsTimeAxis *self, double *t0, double *t1)
{
  *t0 = self->end - self->span;
  *t1 = self->end;
}

void
rs_time_axis_set_follow (RsTimeAxis *self, gboolean follow)
{
  g_return_if_fail (RS_IS_TIME_AXIS (self));
  follow = !!follow;
  if (self->follow == follow)
    return;
  self->follow = follow;
  if (follow && self->have_latest)
    self->end = self->latest;
  g_object_notify_by_pspec (G_OBJECT (self), props[PROP_FOLLOW]);
  changed (self);
}

void
rs_time_axis_set_span (RsTimeAxis *self, double span_s)
{
  g_return_if_fail (RS_IS_TIME_AXIS (self));
  span_s = CLAMP (span_s, SPAN_MIN, SPAN_MAX);
  if (span_s == self->span)
    return;
  self->span = span_s;
  g_object_notify_by_pspec (G_OBJECT (self), props[PROP_SPAN]);
  changed (self);
}

void
rs_time_axis_set_latest (RsTimeAxis *self, double t)
{
  g_return_if_fail (RS_IS_TIME_AXIS (self));
  if (self->latest != t)
    {
      self->latest = t;
      g_object_notify_by_pspec (G_OBJECT (self), props[PROP_LATEST]);
    }
  self->have_latest = TRUE;
  if (self->follow && self->end != t)
    {
      self->end = t;
      changed (self);
    }
}

void
rs_time_axis_set_view (RsTimeAxis *self, double end, double span_s)
{
  g_return_if_fail (RS_IS_TIME_AXIS (self));
  if (self->follow)
    {
      self->follow = FALSE;
      g_object_notify_by_pspec (G_OBJECT (self), props[PROP_FOLLOW]);
    }
  span_s = CLAMP (span_s, SPAN_MIN, SPAN_MAX);
  if (span_s != self->span)
    {
      self->span = span_s;
      g_object_notify_by_pspec (G_OBJECT (self), props[PROP_SPAN]);
    }
  self->end = end;
  changed (self);
}

void
rs_time_axis_zoom (RsTimeAxis *self, double factor, double anchor)
{
  g_return_if_fail (RS_IS_TIME_AXIS (self));
  double span = CLAMP (self->span * factor, SPAN_MIN, SPAN_MAX);
  /* keep anchor at the same fraction of the width */
  double frac = (self->end - anchor) / self->span;
  double end = anchor + frac * span;
  if (self->follow)
    {
      /* zooming while following keeps following: only the span changes */
      self->span = span;
      g_object_notify_by_pspec (G_OBJECT (self), props[PROP_SPAN]);
      changed (self);
      return;
    }
  rs_time_axis_set_view (self, end, span);
}

void
rs_time_axis_pan (RsTimeAxis *self, double dt)
{
  rs_time_axis_set_view (self, self->end + dt, self->span);
}

/* A span is a difference of times, so it carries their rounding (a 30 s
 * view at t = 10⁴ s is 30 ± 4·10⁻¹² s): a raw step this close to a nice
 * one counts as it, or a span that divides exactly into nice steps (30 s
 * over 15 ticks) would flip between two steps from frame to frame — the
 * grid jumping, and every chart traced again each frame. */
#define NICE_TOLERANCE 1e-9

double
rs_nice_step (double span, guint max_ticks, gboolean is_time)
{
  if (!(span > 0) || max_ticks == 0)
    return 1;
  double raw = span / max_ticks * (1 - NICE_TOLERANCE);
  if (is_time && raw > 10)
    {
      static const double steps[] = { 15, 30, 60, 120, 300, 600, 900, 1800, 3600, 7200 };
      for (guint i = 0; i < G_N_ELEMENTS (steps); i++)
        if (steps[i] >= raw)
          return steps[i];
      return 3600 * ceil (raw / 3600);
    }
  double mag = pow (10, floor (log10 (raw)));
  double f = raw / mag;
  double m = f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10;
  return m * mag;
}

void
rs_format_time (char *buf, gsize len, double t, double step)
{
  if (step >= 15)
    {
      gint64 s = (gint64) llround (t);
      const char *sign = s < 0 ? "−" : "";
      s = s < 0 ? -s : s;
      if (s >= 3600)
        g_snprintf (buf, len, "%s%" G_GINT64_FORMAT ":%02d:%02d", sign, s / 3600,
                    (int) (s / 60 % 60), (int) (s % 60));
      else
        g_snprintf (buf, len, "%s%d:%02d", sign, (int) (s / 60), (int) (s % 60));
      return;
    }
  int decimals = step >= 1 ? 0 : step >= 0.1 ? 1 : step >= 0.01 ? 2 : 3;
  if (fabs (t) < step * 1e-6)
    t = 0;
  g_snprintf (buf, len, "%.*f s", decimals, t);
}
