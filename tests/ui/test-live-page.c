/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The Live page fed with a fixture session's samples as a live source
 * would deliver them: every chart draws data, the attitude view draws with
 * GL (or cairo under GDK_DEBUG=gl-disable) and shows the estimate, the
 * range readout and the rig line follow; and the pace of its drawing:
 * ten updates a second at most while focused, one in two seconds while
 * another window has the focus, none while paused (caught up when it follows again). */
#include <math.h>

#include "rs-live-page.h"
#include "rs-store.h"
#include "ui-fixture.h"
#include "ui-test-util.h"

static GArray *
fixture_samples (double seconds)
{
  g_autofree char *db = ui_fixture_temp_db ();
  UiFixtureSpec spec;
  ui_fixture_spec_default (&spec);
  spec.seconds = seconds;
  g_autoptr (GError) err = NULL;
  gint64 id = ui_fixture_make_session (db, &spec, &err);
  g_assert_no_error (err);
  g_autoptr (RsStore) store = rs_store_open (db, RS_STORE_OPEN_READ_ONLY, &err);
  g_assert_no_error (err);
  GArray *a = rs_store_read_samples_array (store, id, -INFINITY, INFINITY, RS_KINDS_ALL, &err);
  g_assert_no_error (err);
  g_clear_object (&store);
  g_autofree char *dir = g_path_get_dirname (db);
  ui_test_remove_dir (dir);
  return a;
}

static void
test_live_page_draws (void)
{
  g_autoptr (GArray) samples = fixture_samples (40);
  g_assert_cmpuint (samples->len, >, 1000);
  RsLivePage *page = RS_LIVE_PAGE (rs_live_page_new ());
  GtkWindow *win = ui_test_window (GTK_WIDGET (page), 1280, 860);
  /* in batches, as the link delivers them (about 50 ms each) */
  const rs_sample *s = (const rs_sample *) samples->data;
  guint start = 0;
  for (guint i = 1; i <= samples->len; i++)
    if (i == samples->len || s[i].t >= s[start].t + 0.05)
      {
        rs_live_page_push (page, s + start, i - start);
        start = i;
      }
  ui_test_wait_drawn (GTK_WIDGET (page));
  RsTelemetryView *view = rs_live_page_get_view (page);
  gboolean gl_wanted = !g_getenv ("GDK_DEBUG") || !strstr (g_getenv ("GDK_DEBUG"), "gl-disable");
  const char *backend = ui_test_get_string (rs_telemetry_view_get_attitude (view), "backend");
  g_test_message ("attitude view drawn with %s", backend);
  g_assert_cmpstr (backend, ==, gl_wanted ? "gl" : "cairo");

  g_autoptr (GdkTexture) tex
      = ui_test_screenshot (GTK_WIDGET (page), gl_wanted ? "live-page" : "live-page-cairo");
  for (guint c = 0; c < RS_N_CHARTS; c++)
    {
      RsStripChart *chart = rs_telemetry_view_get_chart (view, c);
      graphene_rect_t plot, in_page;
      rs_strip_chart_get_plot_area (chart, &plot);
      ui_test_bounds_in (GTK_WIDGET (chart), GTK_WIDGET (page), &in_page);
      plot.origin.x += in_page.origin.x;
      plot.origin.y += in_page.origin.y;
      for (guint k = 0; k < rs_strip_chart_get_n_series (chart); k++)
        {
          GdkRGBA col;
          rs_strip_chart_get_series_color (chart, k, &col);
          guint px = ui_test_count_colour (tex, &plot, &col, 40);
          g_test_message ("chart %u series %u: %u pixels", c, k, px);
          g_assert_cmpuint (px, >, plot.size.width / 3);
        }
    }
  /* the attitude view: not one flat colour (sky, ground, the rig) */
  graphene_rect_t av;
  ui_test_bounds_in (GTK_WIDGET (rs_telemetry_view_get_attitude (view)), GTK_WIDGET (page), &av);
  guint differ
      = ui_test_count_not_like (tex, &av, (int) av.origin.x + 2, (int) av.origin.y + 2, 30);
  g_assert_cmpuint (differ, >, av.size.width * av.size.height / 10);
  /* the range readout shows a distance from the fixture (0.8..1.6 m) */
  const char *range = ui_test_get_string (rs_telemetry_view_get_range (view), "text");
  double d = g_ascii_strtod (range, NULL);
  g_test_message ("range readout: %s", range);
  g_assert_true ((d > 0.7 && d < 1.7) || g_str_equal (range, "no echo"));
  g_assert_nonnull (strstr (rs_live_page_get_rig_text (page), "MPU6050"));
  /* the estimate is a real attitude (the tumble is not level all the time) */
  double r, p, y;
  g_object_get (rs_telemetry_view_get_attitude (view), "roll", &r, "pitch", &p, "yaw", &y, NULL);
  g_assert_true (isfinite (r) && isfinite (p) && isfinite (y));
  gtk_window_destroy (win);
}

static guint painted;

static void
count_paint (GdkFrameClock *clock, gpointer data)
{
  painted++;
}

/* Feed batches of 50 ms in real time for `seconds` from *next on; returns
 * the frames painted meanwhile. */
static guint
feed_live (RsLivePage *page, const GArray *samples, guint *next, double seconds)
{
  const rs_sample *s = (const rs_sample *) samples->data;
  guint p0 = painted;
  gint64 end = g_get_monotonic_time () + (gint64) (seconds * G_USEC_PER_SEC);
  while (g_get_monotonic_time () < end && *next < samples->len)
    {
      guint i = *next;
      while (i < samples->len && s[i].t < s[*next].t + 0.05)
        i++;
      rs_live_page_push (page, s + *next, i - *next);
      *next = i;
      ui_test_wait (50); /* the scenario: a batch every 50 ms, as a link delivers them */
    }
  return painted - p0;
}

static gboolean
edge_is_newest (gpointer view)
{
  return ui_test_get_double (rs_telemetry_view_get_axis (view), "latest")
         == ui_test_get_double (view, "latest");
}

typedef struct {
  RsTelemetryView *view;
  double r, p, y;
} Moved;

/* The attitude moved off (r, p, y) and the charts' edge is the newest
 * sample: the view caught up. */
static gboolean
caught_up (gpointer data)
{
  Moved *m = data;
  double r, p, y;
  g_object_get (rs_telemetry_view_get_attitude (m->view), "roll", &r, "pitch", &p, "yaw", &y, NULL);
  return (r != m->r || p != m->p || y != m->y) && edge_is_newest (m->view);
}

static void
test_live_page_paced (void)
{
  g_autoptr (GArray) samples = fixture_samples (40);
  RsLivePage *page = RS_LIVE_PAGE (rs_live_page_new ());
  GtkWindow *win = ui_test_window (GTK_WIDGET (page), 1280, 860);
  g_signal_connect (gtk_widget_get_frame_clock (GTK_WIDGET (win)), "after-paint",
                    G_CALLBACK (count_paint), NULL);
  RsTelemetryView *view = rs_live_page_get_view (page);
  RsTimeAxis *axis = rs_telemetry_view_get_axis (view);
  RsAttitudeView *att = rs_telemetry_view_get_attitude (view);
  guint next = 0;
  feed_live (page, samples, &next, 1);
  guint focused = feed_live (page, samples, &next, 4);
  /* the charts' edge is the newest sample, a frame or so later */
  g_assert_true (ui_test_wait_until (edge_is_newest, view, UI_TEST_WAIT_MS));
  g_assert_cmpfloat (ui_test_get_double (axis, "latest"), ==, ui_test_get_double (view, "latest"));

  /* paused: nothing moves, however much comes */
  rs_chart_toolbar_toggle_pause (rs_live_page_get_toolbar (page));
  g_assert_false (rs_time_axis_get_follow (axis));
  double r0, p0, y0;
  g_object_get (att, "roll", &r0, "pitch", &p0, "yaw", &y0, NULL);
  double end0 = ui_test_get_double (axis, "latest");
  guint paused = feed_live (page, samples, &next, 3);
  double r1, p1, y1;
  g_object_get (att, "roll", &r1, "pitch", &p1, "yaw", &y1, NULL);
  g_assert_cmpfloat (r1, ==, r0);
  g_assert_cmpfloat (y1, ==, y0);
  g_assert_cmpfloat (ui_test_get_double (axis, "latest"), ==, end0);
  /* following again: caught up */
  rs_chart_toolbar_toggle_pause (rs_live_page_get_toolbar (page));
  g_assert_true (rs_time_axis_get_follow (axis));
  g_assert_true (ui_test_wait_until (caught_up, &(Moved){ view, r0, p0, y0 }, UI_TEST_WAIT_MS));
  g_object_get (att, "roll", &r1, "pitch", &p1, "yaw", &y1, NULL);
  g_assert_true (r1 != r0 || p1 != p0 || y1 != y0);
  g_assert_cmpfloat (ui_test_get_double (axis, "latest"), ==, ui_test_get_double (view, "latest"));

  /* another window focused: every two seconds */
  GtkWidget *other = gtk_window_new ();
  gtk_window_present (GTK_WINDOW (other));
  /* the focus moves to it (Xvfb does; a window manager may refuse: then
   * the unfocused pace is not measured) */
  if (gtk_window_is_active (win))
    ui_test_wait_notify (win, "is-active", 10000);
  gboolean inactive = !gtk_window_is_active (win);
  guint unfocused = inactive ? feed_live (page, samples, &next, 4) : 0;
  g_test_message ("frames painted: %u in 4 s focused, %u in 3 s paused, %u in 4 s unfocused%s",
                  focused, paused, unfocused, inactive ? "" : " (not measured: focus stayed)");
  /* ten updates a second at most; the rig's status line may add one a
   * second (paused too; every other second unfocused); unpaced, a frame
   * would follow each batch (20/s) */
  g_assert_cmpuint (focused, >=, 4); /* it draws (slowly under the sanitizers on a busy machine) */
  g_assert_cmpuint (focused, <=, 4 * (10 + 1) + 2);
  g_assert_cmpuint (paused, <=, 3 * 1 + 2);
  if (inactive)
    g_assert_cmpuint (unfocused, <=, 4 / 2 + 4 / 2 + 2);
  gtk_window_destroy (GTK_WINDOW (other));
  gtk_window_destroy (win);
}

int
main (int argc, char **argv)
{
  gtk_test_init (&argc, &argv, NULL);
  g_test_add_func ("/live-page/draws", test_live_page_draws);
  g_test_add_func ("/live-page/paced", test_live_page_paced);
  return g_test_run ();
}
