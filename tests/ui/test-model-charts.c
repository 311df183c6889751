/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The Model page's chart series, built off the main thread: a short run
 * keeps every sample; a long one is cut to the point budget and keeps its
 * envelope (the least and the greatest value, a spike included) in time
 * order; the truth is charted where it is; a cancelled build leaves
 * nothing. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "rs-model-charts.h"
#include "rs_maths.h"

/* n sample sets at 20 Hz rolling slowly (a sine of 20 deg), every tenth
 * followed by a field reading of its own (not charted); one roll spike. */
static void
make_run (gsize n, gsize spike, rs_model_input *in, double (**q)[4])
{
  memset (in, 0, sizeof *in);
  const double x[3] = { 1, 0, 0 };
  GArray *qs = g_array_new (FALSE, FALSE, sizeof (double[4]));
  for (gsize i = 0; i < n; i++)
    {
      rs_est_sample s = { .t = i * 0.05, .has_accel = TRUE, .accel = { 0, 0, -9.81 } };
      g_assert_true (rs_model_input_append (in, &s));
      double qi[4], roll = i == spike ? 1.2 : 0.35 * sin (i * 1e-3);
      rs_q_from_axis_angle (qi, x, roll);
      g_array_append_val (qs, qi);
      if (i % 10 == 9)
        {
          rs_est_sample m = { .t = i * 0.05 + 0.01, .has_mag = TRUE, .mag = { 20, 0, 40 } };
          g_assert_true (rs_model_input_append (in, &m));
          g_array_append_val (qs, qi);
        }
    }
  *q = (double (*)[4]) g_array_free (qs, FALSE);
}

static void
check_order (const RsChartSeries *s)
{
  double prev = -INFINITY, t;
  float v;
  for (gsize i = 0; i < rs_chart_series_len (s); i++)
    {
      rs_chart_series_get (s, i, &t, &v);
      g_assert_cmpfloat (t, >=, prev);
      prev = t;
    }
}

static void
test_short_keeps_all (void)
{
  rs_model_input in;
  double (*q)[4];
  make_run (1000, 500, &in, &q);
  RsModelCharts c = { 0 };
  g_assert_true (
      rs_model_charts_build (&c, &in, (const double (*)[4]) q, NULL, 0, 4096, NULL, NULL, NULL));
  for (int a = 0; a < 3; a++)
    {
      g_assert_cmpuint (rs_chart_series_len (c.s[a][RS_MODEL_SER_MODEL]), ==, 1000);
      g_assert_cmpuint (rs_chart_series_len (c.s[a][RS_MODEL_SER_MEASURED]), ==, 1000);
      g_assert_cmpuint (rs_chart_series_len (c.s[a][RS_MODEL_SER_TRUTH]), ==, 0);
    }
  g_assert_cmpfloat (fabs (c.t_end - 999 * 0.05), <, 1e-9);
  double t;
  float v;
  rs_chart_series_get (c.s[0][RS_MODEL_SER_MODEL], 500, &t, &v);
  g_assert_cmpfloat (fabs (v - 1.2), <, 1e-5);
  rs_model_charts_clear (&c);
  g_free (q);
  rs_model_input_free (&in);
}

static void
test_long_reduced (void)
{
  const gsize n = 100000, budget = 4096, spike = 61234;
  rs_model_input in;
  double (*q)[4];
  make_run (n, spike, &in, &q);
  /* a truth: the same roll, on a clock 2 s later, over the first half */
  rs_model_truth tr = { 0 };
  tr.n = n / 2;
  tr.t = malloc (tr.n * sizeof *tr.t); /* rs_model_truth_free's */
  tr.q = malloc (tr.n * sizeof *tr.q);
  const double x[3] = { 1, 0, 0 };
  for (gsize i = 0; i < tr.n; i++)
    {
      tr.t[i] = i * 0.05 + 2;
      rs_q_from_axis_angle (tr.q[i], x, 0.35 * sin (i * 1e-3));
    }
  RsModelCharts c = { 0 };
  g_assert_true (
      rs_model_charts_build (&c, &in, (const double (*)[4]) q, &tr, 2, budget, NULL, NULL, NULL));
  for (int a = 0; a < 3; a++)
    for (int s = 0; s < RS_MODEL_N_SER; s++)
      {
        gsize len = rs_chart_series_len (c.s[a][s]);
        g_assert_cmpuint (len, <=, budget + 2);
        check_order (c.s[a][s]);
      }
  const RsChartSeries *roll = c.s[0][RS_MODEL_SER_MODEL];
  g_assert_cmpuint (rs_chart_series_len (roll), >, budget / 2);
  /* the envelope: the spike and the sine's extremes are there */
  float lo, hi;
  g_assert_true (rs_chart_series_bounds (roll, -1, 1e9, &lo, &hi));
  g_assert_cmpfloat (fabs (hi - 1.2), <, 1e-5);
  g_assert_cmpfloat (fabs (lo + 0.35), <, 1e-3);
  /* the truth stops where it does (half way), its extremes as the model's */
  double t0, t1;
  g_assert_true (rs_chart_series_time_range (c.s[0][RS_MODEL_SER_TRUTH], &t0, &t1));
  g_assert_cmpfloat (t1, <, n / 2 * 0.05);
  g_assert_cmpfloat (t1, >, n / 2 * 0.05 - 3);
  g_assert_true (rs_chart_series_bounds (c.s[0][RS_MODEL_SER_TRUTH], -1, 1e9, &lo, &hi));
  g_assert_cmpfloat (fabs (lo + 0.35), <, 1e-3);
  g_assert_cmpfloat (hi, <, 0.36);
  rs_model_charts_clear (&c);

  /* cancelled: nothing */
  GCancellable *cancel = g_cancellable_new ();
  g_cancellable_cancel (cancel);
  g_assert_false (rs_model_charts_build (&c, &in, (const double (*)[4]) q, NULL, 0, budget, cancel,
                                         NULL, NULL));
  g_assert_null (c.s[0][0]);
  g_object_unref (cancel);
  rs_model_truth_free (&tr);
  g_free (q);
  rs_model_input_free (&in);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/model-charts/short-keeps-all", test_short_keeps_all);
  g_test_add_func ("/model-charts/long-reduced", test_long_reduced);
  return g_test_run ();
}
