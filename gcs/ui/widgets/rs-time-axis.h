/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The time span a group of charts shows. Charts on one page share one, so
 * zooming or panning one moves all; "follow" keeps the right edge on the
 * newest sample (live) or on the replay cursor. Properties (notified on
 * change): "follow" and "span" [s], and "latest" (read-only: the newest
 * time there is data for [s]).
 */
#pragma once

#include <gtk/gtk.h>

G_BEGIN_DECLS

#define RS_TYPE_TIME_AXIS (rs_time_axis_get_type ())
G_DECLARE_FINAL_TYPE (RsTimeAxis, rs_time_axis, RS, TIME_AXIS, GObject)

RsTimeAxis *rs_time_axis_new (double span_s);

double rs_time_axis_get_end (RsTimeAxis *self);
double rs_time_axis_get_span (RsTimeAxis *self);
void rs_time_axis_get_range (RsTimeAxis *self, double *t0, double *t1);
gboolean rs_time_axis_get_follow (RsTimeAxis *self);
void rs_time_axis_set_follow (RsTimeAxis *self, gboolean follow);
void rs_time_axis_set_span (RsTimeAxis *self, double span_s);

/* The newest time there is data for ("latest"); moves the view when
 * following. */
void rs_time_axis_set_latest (RsTimeAxis *self, double t);

/* Show [end - span, end]; stops following. */
void rs_time_axis_set_view (RsTimeAxis *self, double end, double span_s);
/* Zoom by factor (< 1 in) keeping time anchor where it is on screen. */
void rs_time_axis_zoom (RsTimeAxis *self, double factor, double anchor);
void rs_time_axis_pan (RsTimeAxis *self, double dt);

/* Tick step for about max_ticks ticks over span: 1, 2 or 5 x 10^k (and
 * 15 s, 30 s and whole minutes when is_time). */
double rs_nice_step (double span, guint max_ticks, gboolean is_time);
/* Text for a tick at t (seconds) with the given step: seconds below two
 * minutes of span, m:ss above. */
void rs_format_time (char *buf, gsize len, double t, double step);

G_END_DECLS
