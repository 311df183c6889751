/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The chart's series store: per-column min/max from the pyramid agree with
 * a direct scan, trimming keeps the newest samples, bounds and lookups. */
#include <math.h>

#include "rs-chart-series.h"

static void
brute (RsChartSeries *s, double t0, double t1, guint n, float *mn, float *mx)
{
  for (guint c = 0; c < n; c++)
    mn[c] = mx[c] = NAN;
  for (gsize i = 0; i < rs_chart_series_len (s); i++)
    {
      double t;
      float v;
      rs_chart_series_get (s, i, &t, &v);
      if (t < t0 || t >= t1 || isnan (v))
        continue;
      gint64 c = (gint64) floor ((t - t0) * n / (t1 - t0));
      c = CLAMP (c, 0, (gint64) n - 1);
      if (isnan (mn[c]) || v < mn[c])
        mn[c] = v;
      if (isnan (mx[c]) || v > mx[c])
        mx[c] = v;
    }
}

/* Fill a series with a random walk at 100 Hz with jitter and some NaNs. */
static RsChartSeries *
make (GRand *r, gsize n)
{
  RsChartSeries *s = rs_chart_series_new ();
  double t = 0;
  float v = 0;
  for (gsize i = 0; i < n; i++)
    {
      t += 0.01 * g_rand_double_range (r, 0.5, 1.5);
      v += (float) g_rand_double_range (r, -1, 1);
      g_assert_true (rs_chart_series_append (s, t, g_rand_int_range (r, 0, 500) == 0 ? NAN : v));
    }
  return s;
}

static void
test_decimate_matches_scan (void)
{
  g_autoptr (GRand) r = g_rand_new_with_seed (7);
  g_autoptr (RsChartSeries) s = make (r, 200000);
  double first, last;
  g_assert_true (rs_chart_series_time_range (s, &first, &last));
  float mn[800], mx[800], bmn[800], bmx[800];
  for (int trial = 0; trial < 40; trial++)
    {
      double t0 = g_rand_double_range (r, first - 10, last);
      double t1 = t0 + g_rand_double_range (r, 0.5, last - first);
      guint n = (guint) g_rand_int_range (r, 50, 800);
      gsize visits = rs_chart_series_decimate (s, t0, t1, n, mn, mx);
      brute (s, t0, t1, n, bmn, bmx);
      /* the global extremes over the range are exact; a block may land in
       * the neighbouring column, never further */
      float gmn = NAN, gmx = NAN, hmn = NAN, hmx = NAN;
      for (guint c = 0; c < n; c++)
        {
          if (!isnan (mn[c]) && (isnan (gmn) || mn[c] < gmn))
            gmn = mn[c];
          if (!isnan (mx[c]) && (isnan (gmx) || mx[c] > gmx))
            gmx = mx[c];
          if (!isnan (bmn[c]) && (isnan (hmn) || bmn[c] < hmn))
            hmn = bmn[c];
          if (!isnan (bmx[c]) && (isnan (hmx) || bmx[c] > hmx))
            hmx = bmx[c];
          if (isnan (bmn[c]))
            continue;
          float lo = bmn[c], hi = bmx[c];
          for (int d = -1; d <= 1; d++)
            {
              gint64 k = (gint64) c + d;
              if (k < 0 || k >= n || isnan (bmn[k]))
                continue;
              lo = MIN (lo, bmn[k]);
              hi = MAX (hi, bmx[k]);
            }
          g_assert_false (isnan (mn[c]) && isnan (mn[MAX (c, 1) - 1])
                          && isnan (mn[MIN (c + 1, n - 1)]));
          if (!isnan (mn[c]))
            {
              g_assert_cmpfloat (mn[c], >=, lo);
              g_assert_cmpfloat (mx[c], <=, hi);
            }
        }
      g_assert_cmpfloat (gmn, ==, hmn);
      g_assert_cmpfloat (gmx, ==, hmx);
      /* the pyramid bounds the work: blocks at least a quarter column
       * long, so about 8 entries a column at most, plus the unaligned ends */
      g_assert_cmpuint (visits, <=, 8 * n + 8 * 4 * 2);
    }
}

static void
test_bounds_and_lookup (void)
{
  g_autoptr (RsChartSeries) s = rs_chart_series_new ();
  for (int i = 0; i < 10000; i++)
    rs_chart_series_append (s, i * 0.1, (float) sin (i * 0.01) * 3);
  float lo, hi;
  g_assert_true (rs_chart_series_bounds (s, 0, 1e9, &lo, &hi));
  g_assert_cmpfloat_with_epsilon (lo, -3, 1e-3);
  g_assert_cmpfloat_with_epsilon (hi, 3, 1e-3);
  g_assert_true (rs_chart_series_bounds (s, 0, 10, &lo, &hi)); /* samples 0..100 */
  g_assert_cmpfloat_with_epsilon (lo, 0, 1e-6);
  g_assert_cmpfloat_with_epsilon (hi, (float) sin (1.0) * 3, 1e-5);
  g_assert_false (rs_chart_series_bounds (s, 2000, 3000, &lo, &hi));
  double tf;
  float v;
  g_assert_true (rs_chart_series_value_at (s, 5.05, &tf, &v));
  g_assert_cmpfloat_with_epsilon (tf, 5.0, 1e-9);
  g_assert_false (rs_chart_series_value_at (s, -1, &tf, &v));
  /* time going back is refused */
  g_assert_false (rs_chart_series_append (s, 1.0, 0));
  g_assert_cmpuint (rs_chart_series_len (s), ==, 10000);
}

static void
test_trim_keeps_newest (void)
{
  g_autoptr (RsChartSeries) s = rs_chart_series_new ();
  rs_chart_series_set_capacity (s, 5000);
  for (int i = 0; i < 23456; i++)
    rs_chart_series_append (s, i, (float) i);
  g_assert_cmpuint (rs_chart_series_len (s), <=, 5000);
  double first, last;
  rs_chart_series_time_range (s, &first, &last);
  g_assert_cmpfloat (last, ==, 23455);
  g_assert_cmpfloat (first, ==, 23456 - rs_chart_series_len (s));
  /* the pyramid was rebuilt: bounds over everything kept are exact */
  float lo, hi;
  g_assert_true (rs_chart_series_bounds (s, first, last, &lo, &hi));
  g_assert_cmpfloat (lo, ==, (float) first);
  g_assert_cmpfloat (hi, ==, 23455);
  float mn[10], mx[10];
  rs_chart_series_decimate (s, first, last + 1, 10, mn, mx);
  g_assert_cmpfloat (mn[0], ==, (float) first);
  g_assert_cmpfloat (mx[9], ==, 23455);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/series/decimate-matches-scan", test_decimate_matches_scan);
  g_test_add_func ("/series/bounds-and-lookup", test_bounds_and_lookup);
  g_test_add_func ("/series/trim-keeps-newest", test_trim_keeps_newest);
  return g_test_run ();
}
