/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The strip chart draws its series, follows the newest data, zooms and
 * pans through its time axis, and changes colours with the theme. */
#include <math.h>
#include <stdlib.h>

#include "rs-strip-chart.h"
#include "ui-test-util.h"

static GtkWidget *
make_chart (gboolean with_data)
{
  GtkWidget *w = rs_strip_chart_new ("Accelerometer");
  RsStripChart *c = RS_STRIP_CHART (w);
  rs_strip_chart_set_unit (c, "m/s²", 1);
  guint x = rs_strip_chart_add_series (c, "x", 0);
  guint y = rs_strip_chart_add_series (c, "y", 1);
  guint z = rs_strip_chart_add_series (c, "z", 2);
  if (with_data)
    for (int i = 0; i < 200 * 60; i++)
      {
        double t = i / 200.0;
        rs_strip_chart_append (c, x, t, 3 * sin (t));
        rs_strip_chart_append (c, y, t, 2 * cos (0.7 * t) + 4);
        rs_strip_chart_append (c, z, t, -9.81 + 0.3 * sin (5 * t));
      }
  return w;
}

static guint
series_pixels (RsStripChart *c, GdkTexture *tex, guint i)
{
  graphene_rect_t r;
  GdkRGBA col;
  rs_strip_chart_get_plot_area (c, &r);
  rs_strip_chart_get_series_color (c, i, &col);
  return ui_test_count_colour (tex, &r, &col, 40);
}

static void
test_draws_series (void)
{
  GtkWidget *w = make_chart (TRUE);
  GtkWindow *win = ui_test_window (w, 900, 260);
  RsStripChart *c = RS_STRIP_CHART (w);
  g_autoptr (GdkTexture) tex = ui_test_screenshot (w, "strip-chart");
  graphene_rect_t r;
  rs_strip_chart_get_plot_area (c, &r);
  for (guint i = 0; i < 3; i++)
    {
      guint n = series_pixels (c, tex, i);
      g_test_message ("series %u: %u pixels", i, n);
      /* a line across the plot covers at least its width in pixels */
      g_assert_cmpuint (n, >=, (guint) (r.size.width * 0.6));
    }
  gtk_window_destroy (win);
}

static void
test_save_png (void)
{
  GtkWidget *w = make_chart (TRUE);
  GtkWindow *win = ui_test_window (w, 700, 220);
  g_autoptr (GdkTexture) shown = ui_test_screenshot (w, "strip-chart-save"); /* a drawn frame */
  g_autofree char *dir = g_dir_make_tmp ("rigscope-chart-XXXXXX", NULL);
  g_autofree char *path = g_build_filename (dir, "chart.png", NULL);
  g_autoptr (GError) err = NULL;
  g_assert_true (rs_strip_chart_save_png (RS_STRIP_CHART (w), path, &err));
  g_assert_no_error (err);
  g_autoptr (GdkTexture) back = gdk_texture_new_from_filename (path, &err);
  g_assert_no_error (err);
  g_assert_cmpint (gdk_texture_get_width (back), ==, gtk_widget_get_width (w));
  g_assert_cmpint (gdk_texture_get_height (back), ==, gtk_widget_get_height (w));
  /* the file holds the chart: its series colour is there */
  graphene_rect_t r;
  rs_strip_chart_get_plot_area (RS_STRIP_CHART (w), &r);
  g_assert_cmpuint (series_pixels (RS_STRIP_CHART (w), back, 0), >, r.size.width / 2);
  /* a folder that does not exist: an error that says so */
  g_assert_false (rs_strip_chart_save_png (RS_STRIP_CHART (w), "/nonexistent/dir/c.png", &err));
  g_assert_nonnull (err);
  gtk_window_destroy (win);
  ui_test_remove_dir (dir);
}

static void
test_units (void)
{
  GtkWidget *w = make_chart (TRUE);
  RsStripChart *c = RS_STRIP_CHART (w);
  GtkWindow *win = ui_test_window (w, 700, 220);
  /* stored SI, shown in g: the autoscaled range follows the unit */
  rs_strip_chart_set_unit (c, "g", 1 / 9.80665);
  g_autoptr (GdkTexture) t = ui_test_screenshot (w, "strip-chart-in-g");
  g_assert_cmpstr (ui_test_get_string (c, "unit"), ==, "g");
  double lo, hi;
  rs_strip_chart_get_y_range (c, &lo, &hi);
  /* the data span -10.1..6 m/s²: the range holds it, in SI */
  g_assert_cmpfloat (lo, <=, -10.1);
  g_assert_cmpfloat (hi, >=, 6.0);
  gtk_window_destroy (win);
}

static void
test_empty_draws_nothing (void)
{
  GtkWidget *w = make_chart (FALSE);
  GtkWindow *win = ui_test_window (w, 900, 260);
  g_autoptr (GdkTexture) tex = ui_test_screenshot (w, "strip-chart-empty");
  for (guint i = 0; i < 3; i++)
    g_assert_cmpuint (series_pixels (RS_STRIP_CHART (w), tex, i), <, 20);
  gtk_window_destroy (win);
}

static void
test_axis_zoom_pan (void)
{
  g_autoptr (RsTimeAxis) axis = rs_time_axis_new (30);
  rs_time_axis_set_latest (axis, 100);
  double t0, t1;
  rs_time_axis_get_range (axis, &t0, &t1);
  g_assert_cmpfloat (t1, ==, 100);
  g_assert_cmpfloat (t0, ==, 70);
  /* zooming while following keeps the right edge on the newest data */
  rs_time_axis_zoom (axis, 0.5, 85);
  g_assert_true (rs_time_axis_get_follow (axis));
  g_assert_cmpfloat (rs_time_axis_get_span (axis), ==, 15);
  rs_time_axis_set_latest (axis, 110);
  g_assert_cmpfloat (rs_time_axis_get_end (axis), ==, 110);
  /* panning pauses */
  rs_time_axis_pan (axis, -10);
  g_assert_false (rs_time_axis_get_follow (axis));
  rs_time_axis_set_latest (axis, 120);
  g_assert_cmpfloat (rs_time_axis_get_end (axis), ==, 100);
  /* a zoom now keeps the anchor where it is */
  rs_time_axis_zoom (axis, 2, 95);
  rs_time_axis_get_range (axis, &t0, &t1);
  g_assert_cmpfloat_with_epsilon ((95 - t0) / (t1 - t0), (95 - 85.0) / 15, 1e-9);
  rs_time_axis_set_follow (axis, TRUE);
  g_assert_cmpfloat (rs_time_axis_get_end (axis), ==, 120);
}

static void
test_view_changes_drawing (void)
{
  GtkWidget *w = make_chart (TRUE);
  RsStripChart *c = RS_STRIP_CHART (w);
  RsTimeAxis *axis = rs_strip_chart_get_axis (c);
  rs_time_axis_set_latest (axis, 60);
  GtkWindow *win = ui_test_window (w, 900, 260);
  g_autoptr (GdkTexture) a = ui_test_screenshot (w, "strip-chart-follow");
  guint na = series_pixels (c, a, 0);
  /* look where there is no data: nothing of the series is drawn */
  rs_time_axis_set_view (axis, 500, 30); /* the screenshot draws a frame first */
  g_autoptr (GdkTexture) b = ui_test_screenshot (w, "strip-chart-no-data-in-view");
  g_assert_cmpuint (na, >, 400);
  g_assert_cmpuint (series_pixels (c, b, 0), <, 20);
  gtk_window_destroy (win);
}

static void
test_dark_theme_colours (void)
{
  GtkSettings *gs = gtk_settings_get_default ();
  g_object_set (gs, "gtk-application-prefer-dark-theme", TRUE, NULL);
  GtkWidget *w = make_chart (TRUE);
  GtkWindow *win = ui_test_window (w, 900, 260);
  g_autoptr (GdkTexture) tex = ui_test_screenshot (w, "strip-chart-dark");
  graphene_rect_t r;
  rs_strip_chart_get_plot_area (RS_STRIP_CHART (w), &r);
  /* the plot background is dark: most of the plot is near #1e1e1e */
  GdkRGBA bg = { 0x1e / 255.f, 0x1e / 255.f, 0x1e / 255.f, 1 };
  guint dark = ui_test_count_colour (tex, &r, &bg, 12);
  g_assert_cmpuint (dark, >, (guint) (r.size.width * r.size.height * 0.6));
  for (guint i = 0; i < 3; i++)
    g_assert_cmpuint (series_pixels (RS_STRIP_CHART (w), tex, i), >=, (guint) (r.size.width * 0.6));
  gtk_window_destroy (win);
  g_object_set (gs, "gtk-application-prefer-dark-theme", FALSE, NULL);
}

static gint
cmp_uint (gconstpointer a, gconstpointer b)
{
  guint x = *(const guint *) a, y = *(const guint *) b;
  return x < y ? -1 : x > y;
}

/* Pixels of rect that differ between a and b by more than tol in a channel. */
static guint
count_differences (GdkTexture *a, GdkTexture *b, const graphene_rect_t *ra,
                   const graphene_rect_t *rb, int tol)
{
  int w = gdk_texture_get_width (a), h = gdk_texture_get_height (a);
  g_assert_cmpint (w, ==, gdk_texture_get_width (b));
  g_assert_cmpint (h, ==, gdk_texture_get_height (b));
  guint32 *pa = g_new (guint32, (gsize) w * h), *pb = g_new (guint32, (gsize) w * h);
  gdk_texture_download (a, (guchar *) pa, (gsize) w * 4);
  gdk_texture_download (b, (guchar *) pb, (gsize) w * 4);
  guint n = 0;
  for (int y = 0; y < (int) ra->size.height; y++)
    for (int x = 0; x < (int) ra->size.width; x++)
      {
        guint32 ca = pa[(gsize) (y + (int) ra->origin.y) * w + x + (int) ra->origin.x];
        guint32 cb = pb[(gsize) (y + (int) rb->origin.y) * w + x + (int) rb->origin.x];
        for (int k = 0; k < 32; k += 8)
          if (abs ((int) ((ca >> k) & 0xff) - (int) ((cb >> k) & 0xff)) > tol)
            {
              n++;
              break;
            }
      }
  g_free (pa);
  g_free (pb);
  return n;
}

/* Sample i of the comparison's two series at rate: a fast wiggle on a
 * slow one, and a series with a second-long gap and a NaN. */
static void
sample (guint i, double rate, double *t, double *a, double *b)
{
  *t = i / rate;
  *a = 3 * sin (*t) + 0.4 * sin (37 * *t);
  *b = (*t > 20 && *t < 21) ? INFINITY : fabs (*t - 40) < 0.5 / rate ? NAN : 2 * cos (0.7 * *t) + 1;
}

/* Append samples [i0, i1) of series k. */
static void
feed (RsStripChart *c, guint k, guint i0, guint i1, double rate)
{
  for (guint i = i0; i < i1; i++)
    {
      double t, a, b;
      sample (i, rate, &t, &a, &b);
      double v = k == 0 ? a : b;
      if (!isinf (v))
        rs_strip_chart_append (c, k, t, v);
    }
}

static RsStripChart *
compare_chart (double span)
{
  RsStripChart *c = RS_STRIP_CHART (make_chart (FALSE));
  RsTimeAxis *axis = rs_time_axis_new (span);
  rs_strip_chart_set_axis (c, axis);
  g_object_unref (axis);
  rs_strip_chart_set_y_range (c, -5, 6);
  gtk_widget_set_vexpand (GTK_WIDGET (c), TRUE);
  return c;
}

/* A chart fed a little at a time, as live, scrolling as it goes and with
 * one series arriving late, shows what a chart given it all at once does:
 * the tiles traced piece by piece make the same plot. */
static void
test_incremental_matches_full (gconstpointer data)
{
  double rate = ((const double *) data)[0], span = ((const double *) data)[1];
  GtkWidget *box = gtk_box_new (GTK_ORIENTATION_VERTICAL, 0);
  RsStripChart *inc = compare_chart (span), *full = compare_chart (span);
  gtk_box_append (GTK_BOX (box), GTK_WIDGET (inc));
  gtk_box_append (GTK_BOX (box), GTK_WIDGET (full));
  GtkWindow *win = ui_test_window (box, 900, 520);
  graphene_rect_t plot;
  rs_strip_chart_get_plot_area (inc, &plot);
  guint frames = 0, full_redraws = 0;
  g_autoptr (GArray) traced = g_array_new (FALSE, FALSE, sizeof (guint));
  const double end = 60;
  const guint total = (guint) (end * rate), chunk = (guint) (0.4 * rate);
  for (guint i = 0; i < total; i += chunk)
    {
      /* series 0 up to here; series 1 a chunk behind: its samples land in
       * columns already drawn */
      feed (inc, 0, i, MIN (i + chunk, total), rate);
      if (i >= chunk)
        feed (inc, 1, i - chunk, i, rate);
      rs_time_axis_set_latest (rs_strip_chart_get_axis (inc), MIN (i + chunk, total) / rate);
      ui_test_wait_drawn (GTK_WIDGET (inc)); /* one frame for each piece */
      guint cols = rs_strip_chart_get_last_columns (inc);
      if (frames++ < 2)
        continue; /* the first frames draw everything */
      g_array_append_val (traced, cols);
      full_redraws += cols >= plot.size.width;
    }
  feed (inc, 1, (total - 1) / chunk * chunk, total, rate); /* the last chunk of series 1 */
  rs_time_axis_set_latest (rs_strip_chart_get_axis (inc), total / rate);
  feed (full, 0, 0, total, rate);
  feed (full, 1, 0, total, rate);
  rs_time_axis_set_latest (rs_strip_chart_get_axis (full), total / rate);
  g_array_sort (traced, cmp_uint);
  guint median = g_array_index (traced, guint, traced->len / 2);
  g_autofree char *name = g_strdup_printf ("strip-chart-incremental-%.0fhz", rate);
  g_autoptr (GdkTexture) tex = ui_test_screenshot (box, name);
  graphene_rect_t bi, bf;
  ui_test_bounds_in (GTK_WIDGET (inc), box, &bi);
  ui_test_bounds_in (GTK_WIDGET (full), box, &bf);
  graphene_rect_t ri = plot, rf = plot;
  ri.origin.x += bi.origin.x;
  ri.origin.y += bi.origin.y;
  rf.origin.x += bf.origin.x;
  rf.origin.y += bf.origin.y;
  guint differ = count_differences (tex, tex, &ri, &rf, 60);
  guint area = (guint) (plot.size.width * plot.size.height);
  g_test_message ("%.0f Hz over %.0f s: %u of %u plot pixels differ; %u of %.0f columns traced "
                  "again in a median frame, %u full redraws",
                  rate, span, differ, area, median, plot.size.width, full_redraws);
  for (guint i = 0; i < 2; i++)
    {
      GdkRGBA col;
      rs_strip_chart_get_series_color (inc, i, &col);
      g_assert_cmpuint (ui_test_count_colour (tex, &ri, &col, 40), >, plot.size.width / 2);
    }
  g_assert_cmpuint (differ, <, area / 500);
  /* and it was incremental: a frame traced a fraction of the plot (all
   * of it only while the view filled up: polyline to spans, a coarser
   * level of the min/max pyramid) */
  g_assert_cmpuint (median, >, 0);
  g_assert_cmpuint (median, <, plot.size.width / 4);
  g_assert_cmpuint (full_redraws, <=, 5);
  gtk_window_destroy (win);
}

/* A tick step is the same for spans that differ by rounding alone. */
static void
test_nice_step_rounding (void)
{
  static const struct {
    double span;
    guint ticks;
    gboolean is_time;
    double step;
  } cases[] = {
    { 30, 15, TRUE, 2 },    { 30, 6, TRUE, 5 },    { 10, 10, TRUE, 1 }, { 100, 10, FALSE, 10 },
    { 0.5, 5, FALSE, 0.1 }, { 300, 10, TRUE, 30 }, { 30, 13, TRUE, 5 }, { 40, 19, FALSE, 5 },
  };
  for (guint i = 0; i < G_N_ELEMENTS (cases); i++)
    for (int k = -8; k <= 8; k++)
      {
        /* the span of [t - s, t] as the axis computes it, give or take */
        double t = 1e4 + k * 0.37;
        double span = t - (t - cases[i].span) + k * 1e-12;
        double got = rs_nice_step (span, cases[i].ticks, cases[i].is_time);
        if (fabs (got - cases[i].step) > 1e-12 * cases[i].step)
          g_error ("nice step of %.17g s over %u ticks: %g, not %g", span, cases[i].ticks, got,
                   cases[i].step);
      }
}

/* Frames, of 40 following live data, that traced the whole plot again
 * (after the first three, which draw it all). */
static guint
full_redraws_following (RsStripChart *c, RsTimeAxis *axis, double plot_width)
{
  /* times as live: whether a span's rounding crosses a step depends on them */
  const double rate = 40, t0 = 10.0137;
  rs_strip_chart_clear (c);
  rs_strip_chart_set_y_range (c, -5, 6); /* cleared with the data */
  guint full = 0;
  for (guint i = 0; i < 40; i++)
    {
      for (guint j = 0; j < 4; j++)
        {
          double t = t0 + (i * 4 + j) / rate;
          rs_strip_chart_append (c, 0, t, 3 * sin (t));
          rs_strip_chart_append (c, 1, t, 2 * cos (t));
        }
      rs_time_axis_set_latest (axis, t0 + (i * 4 + 3) / rate);
      ui_test_wait_drawn (GTK_WIDGET (c));
      if (i >= 3)
        full += rs_strip_chart_get_last_columns (c) >= plot_width;
    }
  return full;
}

/* Following live data in a view whose span divides exactly into nice
 * steps (1, 2 or 5 s over the tick count the plot's width allows), the
 * grid keeps its step and a frame traces only the new columns: the step
 * flipping on the span's rounding had about one frame in three trace
 * every chart again (at these widths and times). */
static void
test_grid_steady_while_following (void)
{
  static const int widths[] = { 1050, 1200 };
  static const double steps[] = { 1, 2, 5 };
  for (guint w = 0; w < G_N_ELEMENTS (widths); w++)
    {
      RsStripChart *c = compare_chart (30);
      GtkWindow *win = ui_test_window (GTK_WIDGET (c), widths[w], 260);
      graphene_rect_t plot;
      rs_strip_chart_get_plot_area (c, &plot);
      guint ticks = MAX (2, (guint) (plot.size.width / 90)); /* as the chart asks */
      for (guint s = 0; s < G_N_ELEMENTS (steps); s++)
        {
          RsTimeAxis *axis = rs_time_axis_new (steps[s] * ticks);
          rs_strip_chart_set_axis (c, axis);
          g_object_unref (axis);
          guint full = full_redraws_following (c, axis, plot.size.width);
          g_test_message ("%.0f s view, %u ticks, %.0f columns: %u of 37 frames traced it all",
                          steps[s] * ticks, ticks, plot.size.width, full);
          g_assert_cmpuint (full, <=, 1);
        }
      gtk_window_destroy (win);
    }
}

int
main (int argc, char **argv)
{
  gtk_test_init (&argc, &argv, NULL);
  g_test_add_func ("/strip-chart/draws-series", test_draws_series);
  g_test_add_func ("/strip-chart/empty-draws-nothing", test_empty_draws_nothing);
  g_test_add_func ("/strip-chart/save-png", test_save_png);
  g_test_add_func ("/strip-chart/units", test_units);
  g_test_add_func ("/strip-chart/axis-zoom-pan", test_axis_zoom_pan);
  g_test_add_func ("/strip-chart/view-changes-drawing", test_view_changes_drawing);
  g_test_add_func ("/strip-chart/dark-theme-colours", test_dark_theme_colours);
  g_test_add_func ("/strip-chart/nice-step-rounding", test_nice_step_rounding);
  g_test_add_func ("/strip-chart/grid-steady-while-following", test_grid_steady_while_following);
  /* min/max spans (dense) and polylines (sparse) */
  static const double dense[] = { 200, 20 }, sparse[] = { 20, 30 };
  g_test_add_data_func ("/strip-chart/incremental-matches-full/spans", dense,
                        test_incremental_matches_full);
  g_test_add_data_func ("/strip-chart/incremental-matches-full/lines", sparse,
                        test_incremental_matches_full);
  return g_test_run ();
}
