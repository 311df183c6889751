/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * A time series kept for drawing: samples appended in time order, with a
 * min/max pyramid beside the raw values so a chart can reduce any visible
 * range to one min/max pair per pixel column while touching only a few
 * entries a column, however many samples are in view.
 */
#pragma once

#include <glib.h>

G_BEGIN_DECLS

typedef struct _RsChartSeries RsChartSeries;

RsChartSeries *rs_chart_series_new (void);
void rs_chart_series_free (RsChartSeries *self);
G_DEFINE_AUTOPTR_CLEANUP_FUNC (RsChartSeries, rs_chart_series_free)

/* Samples beyond this count make the oldest ones go, in large steps. */
void rs_chart_series_set_capacity (RsChartSeries *self, gsize max_samples);
gsize rs_chart_series_get_capacity (const RsChartSeries *self);

void rs_chart_series_clear (RsChartSeries *self);
/* t must not decrease (a sample earlier than the last is ignored and
 * FALSE returned); v may be NAN to mark a gap. */
gboolean rs_chart_series_append (RsChartSeries *self, double t, float v);
gsize rs_chart_series_len (const RsChartSeries *self);
/* FALSE when empty. */
gboolean rs_chart_series_time_range (const RsChartSeries *self, double *t_first, double *t_last);
void rs_chart_series_get (const RsChartSeries *self, gsize i, double *t, float *v);
/* The index of the first sample at or after t (len when none). */
gsize rs_chart_series_lower_bound (const RsChartSeries *self, double t);
/* The value of the last sample at or before t; FALSE when there is none. */
gboolean rs_chart_series_value_at (const RsChartSeries *self, double t, double *t_found, float *v);

/*
 * Reduce [t0, t1) to n columns of equal width: mn[i], mx[i] get the least
 * and greatest value whose time falls in column i, NAN when the column holds
 * no sample. Samples are taken from the coarsest pyramid level whose blocks
 * are at most a column long, so a block's tail can land one column early. Returns the number of
 * entries visited (for the benchmark).
 */
gsize rs_chart_series_decimate (const RsChartSeries *self, double t0, double t1, guint n, float *mn,
                                float *mx);

/* The same with the pyramid level given (0: every sample; k: blocks of
 * 4^k samples at most), so that pieces of a range decimated apart agree
 * with the range decimated at once. */
gsize rs_chart_series_decimate_level (const RsChartSeries *self, double t0, double t1, guint n,
                                      guint level, float *mn, float *mx);
/* The level rs_chart_series_decimate picks for samples_per_column. */
guint rs_chart_series_level_for (double samples_per_column);

/* Least and greatest value in [t0, t1] (FALSE when none), from the
 * pyramid: for autoscaling. */
gboolean rs_chart_series_bounds (const RsChartSeries *self, double t0, double t1, float *lo,
                                 float *hi);

G_END_DECLS
