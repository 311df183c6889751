/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The Model page's charts as data, built in its worker thread: a day's run
 * is millions of estimates, and appending them to the charts on the main
 * thread froze the window for seconds. Roll, pitch and yaw of the model,
 * of the attitude measured by the accelerometer and magnetometer, and of
 * the truth, each series reduced to at most max_points points (the page's:
 * RS_MODEL_CHART_POINTS):
 * past that, the least and the greatest value of each run of consecutive
 * samples, in their order (the envelope a zoomed-out chart draws anyway).
 * At the default rates a session of up to 3.6 h keeps every sample; a day
 * keeps one pair every 0.35 s.
 */
#pragma once

#include <gio/gio.h>

#include "rs-chart-series.h"
#include "rs_model_io.h"

G_BEGIN_DECLS

#define RS_MODEL_CHART_POINTS ((gsize) 1 << 19)

enum { RS_MODEL_SER_MEASURED, RS_MODEL_SER_TRUTH, RS_MODEL_SER_MODEL, RS_MODEL_N_SER };

typedef struct {
  RsChartSeries *s[3][RS_MODEL_N_SER]; /* [roll, pitch, yaw][series] */
  double t_end;                        /* s, the last sample set's time */
} RsModelCharts;

/* q: the estimate after each of in's sample sets; tr may be NULL (its
 * time is the samples' + truth_shift). FALSE when cancel (may be NULL)
 * was cancelled (out is then empty); progress (may be NULL) gets the
 * fraction done. */
gboolean rs_model_charts_build (RsModelCharts *out, const rs_model_input *in, const double (*q)[4],
                                const rs_model_truth *tr, double truth_shift, gsize max_points,
                                GCancellable *cancel,
                                void (*progress) (double fraction, gpointer user_data),
                                gpointer user_data);
void rs_model_charts_clear (RsModelCharts *c);

G_END_DECLS
