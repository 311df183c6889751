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

typedef struct _RsSeries RsSeries;

RsSeries *rs_series_new (void);
void      rs_series_free (RsSeries *self);
G_DEFINE_AUTOPTR_CLEANUP_FUNC (RsSeries, rs_series_free)

/* Samples beyond this count make the oldest ones go, in large steps. */
void      rs_series_set_capacity (RsSeries *self, gsize max_samples);
gsize     rs_series_get_capacity (const RsSeries *self);

void      rs_series_clear (RsSeries *self);
/* t must not decrease (a sample earlier than the last is ignored and
 * FALSE returned); v may be NAN to mark a gap. */
gboolean  rs_series_append (RsSeries *self, double t, float v);
gsize     rs_series_len (const RsSeries *self);
/* FALSE when empty. */
gboolean  rs_series_time_range (const RsSeries *self, double *t_first, double *t_last);
void      rs_series_get (const RsSeries *self, gsize i, double *t, float *v);
/* The index of the first sample at or after t (len when none). */
gsize     rs_series_lower_bound (const RsSeries *self, double t);
/* The value of the last sample at or before t; FALSE when there is none. */
gboolean  rs_series_value_at (const RsSeries *self, double t, double *t_found, float *v);

/*
 * Reduce [t0, t1) to n columns of equal width: mn[i], mx[i] get the least
 * and greatest value whose time falls in column i, NAN when the column holds
 * no sample. Samples are taken from the coarsest pyramid level whose blocks
 * are at most a column long, so a block's tail can land one column early. Returns the number of entries visited (for the benchmark).
 */
gsize     rs_series_decimate (const RsSeries *self, double t0, double t1,
                              guint n, float *mn, float *mx);

/* Least and greatest value in [t0, t1] (FALSE when none), from the
 * pyramid: for autoscaling. */
gboolean  rs_series_bounds (const RsSeries *self, double t0, double t1,
                            float *lo, float *hi);

G_END_DECLS
