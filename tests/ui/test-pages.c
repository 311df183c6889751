/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The application's pages in its window, fed from fixture sessions in a
 * library: each page rendered and saved as PNG under the build directory,
 * charts checked for drawn data, seeking checked to move the views, the
 * calibration wizard's gates checked to follow the fit (good data accepted
 * with every gate passing, data turned about one axis refused with that
 * gate failing), the accelerometer and gyro steps, and the model page.
 */
#include <math.h>

#include "rs-application.h"
#include "rs-calib-page.h"
#include "rs-model-page.h"
#include "rs_json.h"
#include "rs-recorder.h"
#include "rs-replay-page.h"
#include "rs-store.h"
#include "rs_calib_json.h"
#include "rs-window.h"
#include "ui-fixture.h"
#include "ui-test-util.h"

static char *db_path;
static char *truth_path;
static gint64 good_id, planar_id;
static RsApplication *app;

static RsWindow *
make_window (void)
{
  RsWindow *win = rs_window_new (app, NULL);
  rs_window_set_library (win, db_path);
  gtk_window_set_default_size (GTK_WINDOW (win), 1280, 860);
  gtk_window_present (GTK_WINDOW (win));
  ui_test_wait_drawn (GTK_WIDGET (win));
  return win;
}

/* Pixels of every series of a chart, in the texture of widget `in`. */
static guint
chart_pixels (RsStripChart *chart, GtkWidget *in, GdkTexture *tex, guint series)
{
  graphene_rect_t plot, b;
  rs_strip_chart_get_plot_area (chart, &plot);
  ui_test_bounds_in (GTK_WIDGET (chart), in, &b);
  plot.origin.x += b.origin.x;
  plot.origin.y += b.origin.y;
  GdkRGBA c;
  rs_strip_chart_get_series_color (chart, series, &c);
  return ui_test_count_colour (tex, &plot, &c, 40);
}

/* The library's sessions, counted there (not in the list). */
static guint
library_sessions (const char *db)
{
  g_autoptr (GError) err = NULL;
  g_autoptr (RsStore) store = rs_store_open (db, RS_STORE_OPEN_READ_ONLY, &err);
  g_assert_no_error (err);
  g_autoptr (GPtrArray) list = rs_store_list_sessions (store, &err);
  g_assert_no_error (err);
  return list->len;
}

typedef struct {
  const char *db;
  guint want;
} LibraryCount;

static gboolean
library_has (gpointer data)
{
  LibraryCount *c = data;
  return library_sessions (c->db) == c->want;
}

typedef struct {
  RsReplayPage *page;
  double beyond;
} PastPosition;

static gboolean
position_past (gpointer data)
{
  PastPosition *p = data;
  return ui_test_get_double (p->page, "position") > p->beyond;
}

/* A gauge of the page (a level bar shown on it) has moved off zero: the
 * page's refresh timer has run since readings came in. */
static gboolean
gauge_moved (gpointer widget)
{
  for (GtkWidget *w = gtk_widget_get_first_child (widget); w; w = gtk_widget_get_next_sibling (w))
    {
      if (GTK_IS_LEVEL_BAR (w) && gtk_widget_is_drawable (w)
          && gtk_level_bar_get_value (GTK_LEVEL_BAR (w)) > 0)
        return TRUE;
      if (gauge_moved (w))
        return TRUE;
    }
  return FALSE;
}

static void
count_call (guint *n)
{
  (*n)++;
}

/* Delete in the session list takes a session out at once and deletes it
 * from the library only when the undo bar goes; Undo brings it back; a
 * session being recorded is refused. */
static void
test_replay_delete_undo (void)
{
  g_autofree char *db = ui_fixture_temp_db ();
  UiFixtureSpec spec;
  ui_fixture_spec_default (&spec);
  spec.seconds = 5;
  g_autoptr (GError) err = NULL;
  gint64 a = ui_fixture_make_session (db, &spec, &err);
  g_assert_no_error (err);
  gint64 b = ui_fixture_make_session (db, &spec, &err);
  g_assert_no_error (err);
  RsWindow *win = rs_window_new (app, NULL);
  rs_window_set_library (win, db);
  gtk_window_set_default_size (GTK_WINDOW (win), 1280, 860);
  gtk_window_present (GTK_WINDOW (win));
  rs_window_show_page (win, "replay");
  ui_test_wait_drawn (GTK_WIDGET (win));
  RsReplayPage *page = RS_REPLAY_PAGE (rs_window_get_page (win, "replay"));
  RsSessionList *list = rs_replay_page_get_session_list (page);
  g_assert_cmpuint (rs_replay_page_get_n_sessions (page), ==, 2);
  g_assert_null (ui_test_get_string (list, "undo-text"));
  guint undo_notes = 0;
  g_signal_connect_swapped (list, "notify::undo-text", G_CALLBACK (count_call), &undo_notes);

  /* the open session, from the page's button: gone from the list and the
   * page, still in the library while Undo is offered */
  g_assert_true (rs_replay_page_open (page, a, &err));
  g_assert_true (rs_replay_page_delete_session (page, &err));
  g_assert_no_error (err);
  g_assert_cmpuint (rs_replay_page_get_n_sessions (page), ==, 1);
  g_assert_cmpint (rs_replay_page_get_session (page), ==, 0);
  g_autofree char *want = g_strdup_printf ("Session %" G_GINT64_FORMAT " (", a);
  g_assert_nonnull (ui_test_get_string (list, "undo-text"));
  g_assert_true (g_str_has_prefix (ui_test_get_string (list, "undo-text"), want));
  g_assert_cmpuint (undo_notes, ==, 1);
  g_assert_cmpuint (library_sessions (db), ==, 2);
  g_autoptr (GdkTexture) t = ui_test_screenshot (GTK_WIDGET (win), "replay-delete-undo");
  /* a refresh does not bring it back; Undo does */
  rs_replay_page_refresh (page);
  g_assert_cmpuint (rs_replay_page_get_n_sessions (page), ==, 1);
  g_assert_true (rs_session_list_undo_delete (list));
  g_assert_cmpuint (rs_replay_page_get_n_sessions (page), ==, 2);
  g_assert_null (ui_test_get_string (list, "undo-text"));
  g_assert_cmpuint (undo_notes, ==, 2);
  g_signal_handlers_disconnect_by_data (list, &undo_notes);
  g_assert_false (rs_session_list_undo_delete (list));
  g_assert_cmpuint (library_sessions (db), ==, 2);

  /* deleted for good when the delay is over (here: at once) */
  g_assert_true (rs_session_list_delete (list, b, &err));
  g_assert_true (rs_session_list_finish_delete (list, &err));
  g_assert_no_error (err);
  g_assert_cmpuint (library_sessions (db), ==, 1);
  g_assert_cmpuint (rs_replay_page_get_n_sessions (page), ==, 1);
  g_assert_cmpint (rs_session_list_get_id (list, 0), ==, a);
  g_assert_false (rs_session_list_undo_delete (list));

  /* a session being recorded (here by a recorder of this process) */
  RsRecorder *rec = rs_recorder_new (db, &(RsSessionParams){ .port = "live" }, &err);
  g_assert_no_error (err);
  gint64 live = rs_recorder_get_session (rec);
  rs_replay_page_refresh (page);
  g_assert_cmpuint (rs_replay_page_get_n_sessions (page), ==, 2);
  g_assert_false (rs_session_list_delete (list, live, &err));
  g_assert_error (err, RS_STORE_ERROR, RS_STORE_ERROR_BUSY);
  g_clear_error (&err);
  g_assert_cmpuint (rs_replay_page_get_n_sessions (page), ==, 2);
  g_assert_true (rs_recorder_finish (rec, &err));

  /* the window goes while a deletion waits: it is carried out */
  g_assert_true (rs_session_list_delete (list, live, &err));
  gtk_window_destroy (GTK_WINDOW (win));
  g_assert_true (ui_test_wait_until (library_has, &(LibraryCount){ db, 1 }, UI_TEST_WAIT_MS));
  g_autofree char *dir = g_path_get_dirname (db);
  ui_test_remove_dir (dir);
}

static void
test_replay_seek (void)
{
  RsWindow *win = make_window ();
  rs_window_show_page (win, "replay");
  RsReplayPage *page = RS_REPLAY_PAGE (rs_window_get_page (win, "replay"));
  g_assert_cmpuint (rs_replay_page_get_n_sessions (page), ==, 2);
  g_autoptr (GError) err = NULL;
  g_assert_true (rs_replay_page_open (page, good_id, &err));
  g_assert_no_error (err);
  g_assert_cmpfloat (ui_test_get_double (page, "duration"), >, 85);

  RsTelemetryView *view = rs_replay_page_get_view (page);
  RsTimeAxis *axis = rs_telemetry_view_get_axis (view);
  rs_replay_page_seek (page, 30); /* shown at once (the screenshot draws a frame first) */
  g_assert_cmpfloat_with_epsilon (ui_test_get_double (page, "position"), 30, 0.05);
  g_assert_cmpfloat_with_epsilon (rs_time_axis_get_end (axis), 30, 0.05);
  g_autofree char *text30 = g_strdup (ui_test_get_string (page, "position-text"));
  double r30, p30, y30;
  g_object_get (rs_telemetry_view_get_attitude (view), "roll", &r30, "pitch", &p30, "yaw", &y30,
                NULL);
  g_autoptr (GdkTexture) a = ui_test_screenshot (GTK_WIDGET (win), "replay-page");
  for (guint c = 0; c < RS_N_CHARTS; c++)
    {
      RsStripChart *chart = rs_telemetry_view_get_chart (view, c);
      guint px = chart_pixels (chart, GTK_WIDGET (win), a, 0);
      g_test_message ("replay at 30 s: chart %u: %u pixels", c, px);
      g_assert_cmpuint (px, >, 100);
    }

  /* seeking moves the views: the charts' window, the attitude, the time */
  rs_replay_page_seek (page, 70);
  g_assert_cmpfloat_with_epsilon (rs_time_axis_get_end (axis), 70, 0.05);
  g_assert_cmpstr (ui_test_get_string (page, "position-text"), !=, text30);
  double r70, p70, y70;
  g_object_get (rs_telemetry_view_get_attitude (view), "roll", &r70, "pitch", &p70, "yaw", &y70,
                NULL);
  g_assert_true (fabs (r70 - r30) + fabs (p70 - p30) + fabs (y70 - y30) > 0.05);
  g_autoptr (GdkTexture) b = ui_test_screenshot (GTK_WIDGET (win), "replay-page-after-seek");
  RsStripChart *gyro = rs_telemetry_view_get_chart (view, RS_CHART_GYRO);
  graphene_rect_t plot, gb;
  rs_strip_chart_get_plot_area (gyro, &plot);
  ui_test_bounds_in (GTK_WIDGET (gyro), GTK_WIDGET (win), &gb);
  plot.origin.x += gb.origin.x;
  plot.origin.y += gb.origin.y;
  /* the same chart area now shows other data: count the pixels of the x
   * series that moved */
  GdkRGBA xc;
  rs_strip_chart_get_series_color (gyro, 0, &xc);
  guint before = ui_test_count_colour (a, &plot, &xc, 40);
  guint after = ui_test_count_colour (b, &plot, &xc, 40);
  g_assert_cmpuint (after, >, 100);
  g_assert_true (before != after);

  /* stepping moves by one sample */
  double pos = ui_test_get_double (page, "position");
  rs_replay_page_step (page, 5);
  g_assert_cmpfloat (ui_test_get_double (page, "position"), >, pos);
  g_assert_cmpfloat (ui_test_get_double (page, "position"), <, pos + 1);
  rs_replay_page_step (page, -5);
  g_assert_cmpfloat_with_epsilon (ui_test_get_double (page, "position"), pos, 0.2);

  /* playing advances the position */
  rs_replay_page_set_speed (page, 10);
  rs_replay_page_toggle_play (page);
  g_assert_true (ui_test_get_boolean (page, "playing"));
  g_assert_true (
      ui_test_wait_until (position_past, &(PastPosition){ page, pos + 1 }, UI_TEST_WAIT_MS));
  rs_replay_page_toggle_play (page);
  g_assert_false (ui_test_get_boolean (page, "playing"));
  g_assert_cmpfloat (ui_test_get_double (page, "position"), >, pos + 1);
  gtk_window_destroy (GTK_WINDOW (win));
}

typedef struct {
  gboolean done;
  guint64 rows;
  GError *error;
} ExportResult;

static void
on_export_done (GObject *src, GAsyncResult *res, gpointer data)
{
  ExportResult *r = data;
  rs_replay_page_export_finish (RS_REPLAY_PAGE (src), res, &r->rows, &r->error);
  r->done = TRUE;
}

static void
test_replay_export_csv (void)
{
  RsWindow *win = make_window ();
  RsReplayPage *page = RS_REPLAY_PAGE (rs_window_get_page (win, "replay"));
  g_autoptr (GError) err = NULL;
  g_assert_true (rs_replay_page_open (page, good_id, &err));
  g_autofree char *dir = g_path_get_dirname (db_path);
  g_autofree char *csv = g_build_filename (dir, "visible.csv", NULL);
  ExportResult r = { 0 };
  rs_replay_page_export_range (page, 10, 20, csv, on_export_done, &r);
  /* it runs in a thread: the call comes back at once, the page shows it */
  g_assert_false (r.done);
  g_assert_true (ui_test_get_boolean (page, "exporting"));
  /* one at a time */
  ExportResult busy = { 0 };
  rs_replay_page_export_range (page, 0, 5, csv, on_export_done, &busy);
  g_assert_true (ui_test_wait_for (&busy.done, UI_TEST_WAIT_MS));
  g_assert_error (busy.error, G_IO_ERROR, G_IO_ERROR_BUSY);
  g_clear_error (&busy.error);
  g_assert_true (ui_test_wait_for (&r.done, 30000));
  g_assert_no_error (r.error);
  g_assert_false (ui_test_get_boolean (page, "exporting"));
  /* the progress bar got to the end before the page was told it was done */
  g_assert_cmpfloat (ui_test_get_double (page, "export-fraction"), ==, 1.0);
  g_autofree char *text = NULL;
  g_assert_true (g_file_get_contents (csv, &text, NULL, NULL));
  /* SI units named in the header, rows only from the visible range */
  g_assert_true (g_str_has_prefix (text, "t_s,ax_m_s2,ay_m_s2,az_m_s2,gx_rad_s,"));
  g_assert_nonnull (strstr (text, ",mx_uT,"));
  g_auto (GStrv) lines = g_strsplit (text, "\n", -1);
  guint rows = 0;
  for (guint i = 1; lines[i]; i++)
    {
      if (!*lines[i] || lines[i][0] == '#')
        continue;
      double t = g_ascii_strtod (lines[i], NULL);
      g_assert_cmpfloat (t, >=, 10 - 1e-6);
      g_assert_cmpfloat (t, <, 20);
      rows++;
    }
  g_test_message ("exported %u rows of 10..20 s", rows);
  g_assert_cmpuint (rows, >, 150); /* 20 IMU blocks a second */
  g_assert_cmpuint (rows, ==, r.rows);

  /* cancelled: an error that says so, the file there before untouched */
  g_assert_true (g_file_set_contents (csv, "earlier\n", -1, NULL));
  ExportResult c = { 0 };
  rs_replay_page_export_range (page, 0, 90, csv, on_export_done, &c);
  rs_replay_page_cancel_export (page);
  g_assert_true (ui_test_wait_for (&c.done, 30000));
  g_assert_error (c.error, G_IO_ERROR, G_IO_ERROR_CANCELLED);
  g_clear_error (&c.error);
  g_clear_pointer (&text, g_free);
  g_assert_true (g_file_get_contents (csv, &text, NULL, NULL));
  g_assert_cmpstr (text, ==, "earlier\n");
  g_assert_false (ui_test_get_boolean (page, "exporting"));

  /* a folder that is not there: the core's sentence */
  ExportResult e = { 0 };
  rs_replay_page_export_range (page, 10, 20, "/nonexistent-rigscope/x.csv", on_export_done, &e);
  g_assert_true (ui_test_wait_for (&e.done, 30000));
  g_assert_error (e.error, G_IO_ERROR, G_IO_ERROR_NOT_FOUND);
  g_assert_nonnull (strstr (e.error->message, "choose a folder"));
  g_clear_error (&e.error);
  gtk_window_destroy (GTK_WINDOW (win));
}

static void
check_gate (RsCalibPage *page, const char *name, const char *want)
{
  GVariantIter it;
  const char *n, *measured, *needed, *v;
  g_variant_iter_init (&it, ui_test_get_variant (page, "gates"));
  while (g_variant_iter_next (&it, "(&s&s&s&s)", &n, &measured, &needed, &v))
    if (g_str_equal (n, name))
      {
        g_assert_cmpstr (v, ==, want);
        return;
      }
  g_assert_not_reached ();
}

static void
test_calib_gates_follow_fit (void)
{
  RsWindow *win = make_window ();
  rs_window_show_page (win, "calibrate");
  RsCalibPage *page = RS_CALIB_PAGE (rs_window_get_page (win, "calibrate"));
  g_autoptr (GError) err = NULL;

  /* good data: every direction, known hard and soft iron */
  /* read, fitted and shown before it returns */
  g_assert_true (rs_calib_page_use_session (page, RS_CALIB_STEP_MAG, good_id, &err));
  g_assert_no_error (err);
  g_assert_cmpstr (ui_test_get_string (page, "step"), ==, "result");
  const rs_calib *c = ui_test_get_boxed (page, "result");
  g_assert_nonnull (c);
  for (guint i = 0; i < c->reasons.n; i++)
    g_test_message ("reason: %s", c->reasons.text[i]);
  g_assert_true (c->accepted);
  GVariant *gates = ui_test_get_variant (page, "gates");
  g_assert_cmpuint (g_variant_n_children (gates), >=, 10);
  GVariantIter it;
  const char *n, *measured, *needed, *v;
  g_variant_iter_init (&it, gates);
  while (g_variant_iter_next (&it, "(&s&s&s&s)", &n, &measured, &needed, &v))
    {
      g_test_message ("good: %s: %s (%s, %s)", n, v, measured, needed);
      g_assert_cmpstr (v, ==, "pass");
    }
  /* the fit found the fixture's hard iron (12, -7, 4) µT */
  g_assert_cmpfloat_with_epsilon (c->offset[0], 12, 1.0);
  g_assert_cmpfloat_with_epsilon (c->offset[1], -7, 1.0);
  g_assert_cmpfloat_with_epsilon (c->offset[2], 4, 1.0);
  g_assert_true (ui_test_get_boolean (page, "can-apply"));
  g_assert_nonnull (strstr (ui_test_get_string (page, "verdict"), "Accepted"));
  g_autoptr (GdkTexture) good = ui_test_screenshot (GTK_WIDGET (win), "calib-result-accepted");
  g_autofree char *json = rs_calib_page_to_json (page);
  g_assert_nonnull (strstr (json, "\"accepted\": true"));

  /* bad data: turned about the vertical only */
  g_assert_true (rs_calib_page_use_session (page, RS_CALIB_STEP_MAG, planar_id, &err));
  c = ui_test_get_boxed (page, "result");
  g_assert_false (c->accepted);
  g_assert_cmpuint (c->reasons.n, >, 0);
  check_gate (page, "Readings", "pass");
  check_gate (page, "Turned about every axis", "fail");
  check_gate (page, "Directions covered", "not checked");
  g_assert_false (ui_test_get_boolean (page, "can-apply"));
  g_assert_nonnull (strstr (ui_test_get_string (page, "verdict"), "Not accepted"));
  g_autoptr (GdkTexture) bad = ui_test_screenshot (GTK_WIDGET (win), "calib-result-refused");
  gtk_window_destroy (GTK_WINDOW (win));
}

static void
test_calib_collect_live (void)
{
  RsWindow *win = make_window ();
  rs_window_show_page (win, "calibrate");
  RsCalibPage *page = RS_CALIB_PAGE (rs_window_get_page (win, "calibrate"));
  rs_calib_page_start_live (page, RS_CALIB_STEP_MAG);
  g_assert_cmpstr (ui_test_get_string (page, "step"), ==, "collect");
  g_autoptr (GError) err = NULL;
  g_autoptr (RsStore) store = rs_store_open (db_path, RS_STORE_OPEN_READ_ONLY, &err);
  g_autoptr (GArray) a
      = rs_store_read_samples_array (store, good_id, 0, 40, RS_KINDS_SENSORS, &err);
  g_assert_no_error (err);
  rs_calib_page_push_live (page, (const rs_sample *) a->data, a->len);
  /* the page takes the readings in on its refresh: waited for, not slept */
  gint64 end = g_get_monotonic_time () + 15 * G_USEC_PER_SEC;
  while (ui_test_get_uint (page, "n-readings") <= 200 && g_get_monotonic_time () < end)
    ui_test_wait_notify (page, "n-readings", 1000);
  /* the gauges and the quick fit catch up (on the page's refresh timer)
   * before the screenshot */
  g_assert_true (ui_test_wait_until (gauge_moved, page, UI_TEST_WAIT_MS));
  g_test_message ("collected %u readings", ui_test_get_uint (page, "n-readings"));
  g_assert_cmpuint (ui_test_get_uint (page, "n-readings"), >, 200);
  g_autoptr (GdkTexture) tex = ui_test_screenshot (GTK_WIDGET (win), "calib-collect");
  rs_calib_page_fit (page);
  g_assert_cmpstr (ui_test_get_string (page, "step"), ==, "result");
  gtk_window_destroy (GTK_WINDOW (win));
}

/* Still readings with the rig on each face, then at rest with a gyro bias. */
static void
feed_still (RsCalibPage *page, const double f[3], const double w[3], guint n, guint *seed)
{
  GArray *a = g_array_new (FALSE, TRUE, sizeof (rs_sample));
  for (guint i = 0; i < n; i++)
    {
      rs_sample s = { .kind = RS_SAMPLE_IMU, .t = i * 0.05 };
      for (int k = 0; k < 3; k++)
        {
          *seed = *seed * 1103515245u + 12345u;
          s.u.imu.f[k] = f[k] + 0.002 * ((int) (*seed >> 16 & 0xff) - 128) / 128.0;
          s.u.imu.w[k] = w[k];
        }
      s.u.imu.dt = 0.05;
      g_array_append_val (a, s);
    }
  rs_calib_page_push_live (page, (const rs_sample *) a->data, a->len);
  g_array_unref (a);
}

/* n still IMU blocks into the live page from time t0, 20 a second. */
static void
feed_live (RsLivePage *live, const double f[3], const double w[3], guint n, double t0)
{
  GArray *a = g_array_new (FALSE, TRUE, sizeof (rs_sample));
  for (guint i = 0; i < n; i++)
    {
      rs_sample s = { .kind = RS_SAMPLE_IMU, .t = t0 + i * 0.05 };
      memcpy (s.u.imu.f, f, sizeof s.u.imu.f);
      memcpy (s.u.imu.w, w, sizeof s.u.imu.w);
      s.u.imu.dt = 0.05;
      for (int k = 0; k < 3; k++)
        s.u.imu.dtheta[k] = w[k] * 0.05;
      g_array_append_val (a, s);
    }
  rs_live_page_push (live, (const rs_sample *) a->data, a->len);
  g_array_unref (a);
}

static void
test_calib_accel_and_gyro (void)
{
  RsWindow *win = make_window ();
  rs_window_show_page (win, "calibrate");
  RsCalibPage *page = RS_CALIB_PAGE (rs_window_get_page (win, "calibrate"));
  guint seed = 3;
  const double zero[3] = { 0, 0, 0 };
  rs_calib_page_start_live (page, RS_CALIB_STEP_ACCEL);
  /* faces in calib's order, with an offset of 0.2 m/s² on x */
  const double g = 9.80665, off = 0.2;
  const double faces[6][3] = { { -g + off, 0, 0 }, { g + off, 0, 0 }, { off, -g, 0 },
                               { off, g, 0 },      { off, 0, -g },    { off, 0, g } };
  for (int f = 0; f < 6; f++)
    {
      feed_still (page, faces[f], zero, 40, &seed); /* settle */
      feed_still (page, faces[f], zero, 160, &seed);
      if (f == 2)
        {
          /* the face gauges caught up (on the page's refresh timer) */
          g_assert_true (ui_test_wait_until (gauge_moved, page, UI_TEST_WAIT_MS));
          g_autoptr (GdkTexture) t = ui_test_screenshot (GTK_WIDGET (win), "calib-accel-collect");
        }
    }
  rs_calib_page_fit (page); /* fitted and shown before it returns */
  const rs_calib *c = ui_test_get_boxed (page, "result");
  for (guint i = 0; i < c->reasons.n; i++)
    g_test_message ("accel reason: %s", c->reasons.text[i]);
  g_assert_true (c->accepted);
  g_assert_cmpfloat_with_epsilon (c->offset[0], off, 0.02);
  check_gate (page, "Fit accepted", "pass");
  g_autoptr (GdkTexture) acc = ui_test_screenshot (GTK_WIDGET (win), "calib-accel-result");

  /* applied: the live views use it, and say so */
  RsLivePage *live = rs_window_get_live_page (win);
  g_assert_nonnull (strstr (ui_test_get_string (live, "calibration-text"), "accelerometer none"));
  g_assert_true (ui_test_get_boolean (page, "can-apply"));
  g_signal_emit_by_name (page, "apply", c, (gint64) 0);
  g_test_message ("live page: %s", ui_test_get_string (live, "calibration-text"));
  g_assert_nonnull (
      strstr (ui_test_get_string (live, "calibration-text"), "accelerometer (wizard)"));
  g_assert_nonnull (strstr (ui_test_get_string (live, "calibration-text"), "gyro none"));
  /* level, with the offset on x: charted without it, and the attitude
   * level (uncorrected, 0.2 m/s² would tilt it by 1.2°) */
  RsTelemetryView *view = rs_live_page_get_view (live);
  const double level_off[3] = { off, 0, -g };
  feed_live (live, level_off, zero, 200, 0);
  RsChartSeries *ax
      = rs_strip_chart_get_series (rs_telemetry_view_get_chart (view, RS_CHART_ACCEL), 0);
  float shown;
  g_assert_true (rs_chart_series_value_at (ax, 1e9, NULL, &shown));
  g_test_message ("accelerometer x charted: %.4f m/s² (raw %.2f)", shown, off);
  g_assert_cmpfloat (fabs (shown), <, 0.02);
  double roll, pitch, yaw;
  g_object_get (rs_telemetry_view_get_attitude (view), "roll", &roll, "pitch", &pitch, "yaw", &yaw,
                NULL);
  g_test_message ("attitude with the calibration: roll %.3f° pitch %.3f°", roll * 180 / G_PI,
                  pitch * 180 / G_PI);
  g_assert_cmpfloat (fabs (pitch) * 180 / G_PI, <, 0.3);
  /* the charts raw again (the attitude still corrected) */
  rs_telemetry_view_set_calibrated_charts (view, FALSE);
  feed_live (live, level_off, zero, 20, 10);
  g_assert_true (rs_chart_series_value_at (ax, 1e9, NULL, &shown));
  g_assert_cmpfloat_with_epsilon (shown, off, 0.02);
  rs_telemetry_view_set_calibrated_charts (view, TRUE);

  /* gyro: first moving (not counted), then still with a bias */
  rs_calib_page_start_live (page, RS_CALIB_STEP_GYRO);
  const double level[3] = { 0, 0, -g }, bias[3] = { 0.011, -0.02, 0.004 };
  const double turning[3] = { 0.5, 0.2, -0.3 };
  for (int k = 0; k < 10; k++)
    feed_still (page, level, k % 2 ? turning : zero, 10, &seed);
  feed_still (page, level, bias, 300, &seed);
  rs_calib_page_fit (page);
  c = ui_test_get_boxed (page, "result");
  g_assert_true (c->accepted);
  for (int k = 0; k < 3; k++)
    g_assert_cmpfloat_with_epsilon (c->offset[k], bias[k], 1e-3);
  g_autoptr (GdkTexture) gy = ui_test_screenshot (GTK_WIDGET (win), "calib-gyro-result");
  /* applied: the gyroscope chart loses the bias */
  g_signal_emit_by_name (page, "apply", c, (gint64) 0);
  g_assert_nonnull (strstr (ui_test_get_string (live, "calibration-text"), "gyro (wizard)"));
  feed_live (live, level, bias, 20, 20);
  RsChartSeries *gx
      = rs_strip_chart_get_series (rs_telemetry_view_get_chart (view, RS_CHART_GYRO), 1);
  g_assert_true (rs_chart_series_value_at (gx, 1e9, NULL, &shown));
  g_assert_cmpfloat (fabs (shown), <, 1e-4);
  g_autoptr (GdkTexture) lv = ui_test_screenshot (GTK_WIDGET (win), "live-calibrated");
  gtk_window_destroy (GTK_WINDOW (win));
}

static gint64
store_calibration (RsStore *store, rs_calib_kind kind, const char *unit, double off, gboolean ok)
{
  rs_calib c;
  rs_calib_init (&c, kind);
  g_strlcpy (c.unit, unit, sizeof c.unit);
  c.offset[0] = off;
  c.accepted = ok;
  if (kind == RS_CALIB_MAG)
    c.reference = 0.45; /* gauss */
  rs_strbuf b = RS_STRBUF_INIT;
  rs_calib_to_json (&c, &b, FALSE);
  g_autoptr (GError) err = NULL;
  gint64 id = rs_store_add_calibration (store, rs_calib_kind_name (kind), rs_strbuf_str (&b), 0, ok,
                                        &err);
  g_assert_no_error (err);
  rs_strbuf_free (&b);
  return id;
}

/* The library's newest accepted calibration of each kind is what the live
 * views start with; the live page says which; one in the wrong unit is
 * refused where the user sees it. */
static void
test_library_calibrations (void)
{
  g_autofree char *db = ui_fixture_temp_db ();
  g_autoptr (GError) err = NULL;
  {
    g_autoptr (RsStore) store = rs_store_open (db, RS_STORE_OPEN_DEFAULT, &err);
    g_assert_no_error (err);
    store_calibration (store, RS_CALIB_ACCEL, "m/s2", 0.1, TRUE);
    gint64 acc = store_calibration (store, RS_CALIB_ACCEL, "m/s2", 0.3, TRUE);
    store_calibration (store, RS_CALIB_ACCEL, "m/s2", 0.5, FALSE); /* newer, not accepted */
    store_calibration (store, RS_CALIB_GYRO, "rad/s", 0.01, FALSE);
    store_calibration (store, RS_CALIB_MAG, "gauss", 0.1, TRUE);
    g_assert_cmpint (acc, >, 0);
  }
  RsWindow *win = rs_window_new (app, NULL);
  rs_window_set_library (win, db);
  gtk_window_present (GTK_WINDOW (win));
  ui_test_wait_drawn (GTK_WIDGET (win));
  const char *text = ui_test_get_string (rs_window_get_live_page (win), "calibration-text");
  g_test_message ("%s", text);
  g_assert_nonnull (strstr (text, "accelerometer #2"));
  g_assert_nonnull (strstr (text, "gyro none"));
  g_assert_nonnull (strstr (text, "magnetometer none"));
  RsBanner *b = rs_window_get_banner (win);
  g_assert_true (rs_banner_is_shown (b));
  g_test_message ("banner: %s", rs_banner_get_message (b));
  g_assert_nonnull (strstr (rs_banner_get_message (b), "in gauss"));
  /* the stored offset is what the live charts take off */
  RsLivePage *live = rs_window_get_live_page (win);
  const double f[3] = { 0.3, 0, -9.80665 }, zero[3] = { 0, 0, 0 };
  feed_live (live, f, zero, 20, 0);
  float shown;
  RsChartSeries *ax = rs_strip_chart_get_series (
      rs_telemetry_view_get_chart (rs_live_page_get_view (live), RS_CHART_ACCEL), 0);
  g_assert_true (rs_chart_series_value_at (ax, 1e9, NULL, &shown));
  g_assert_cmpfloat (fabs (shown), <, 1e-4);
  gtk_window_destroy (GTK_WINDOW (win));
  g_autofree char *dir = g_path_get_dirname (db);
  ui_test_remove_dir (dir);
}

static void
on_running (GObject *page, GParamSpec *ps, gboolean *done)
{
  gboolean running;
  g_object_get (page, "running", &running, NULL);
  *done = !running;
}

/* The Model page's residuals (property "summary" or "truth-summary"):
 * FALSE (zeros) while there are none. */
static gboolean
get_summary (RsModelPage *page, const char *property, rs_residual_summary *out)
{
  const rs_residual_summary *s = ui_test_get_boxed (page, property);
  *out = s ? *s : (rs_residual_summary){ 0 };
  return s != NULL;
}

/* The Model page runs in a worker thread: wait for the run to finish. */
static void
wait_model (RsModelPage *page)
{
  gboolean done = !ui_test_get_boolean (page, "running");
  gulong id = g_signal_connect (page, "notify::running", G_CALLBACK (on_running), &done);
  g_assert_true (ui_test_wait_for (&done, 60000));
  g_signal_handler_disconnect (page, id);
  ui_test_wait_drawn (GTK_WIDGET (gtk_widget_get_root (GTK_WIDGET (page))));
}

static void
test_model_page (void)
{
  RsWindow *win = make_window ();
  rs_window_show_page (win, "model");
  RsModelPage *page = RS_MODEL_PAGE (rs_window_get_page (win, "model"));
  g_autoptr (GError) err = NULL;
  g_assert_true (rs_model_page_load_session (page, good_id, &err));
  g_assert_no_error (err);
  g_assert_true (rs_model_page_load_truth (page, truth_path, &err));
  g_assert_no_error (err);
  wait_model (page);
  rs_residual_summary vs_meas, vs_truth;
  g_assert_true (get_summary (page, "summary", &vs_meas));
  g_assert_true (get_summary (page, "truth-summary", &vs_truth));
  g_test_message ("robust vs truth: roll %.2f° pitch %.2f° yaw %.2f° RMS", vs_truth.rms_deg[0],
                  vs_truth.rms_deg[1], vs_truth.rms_deg[2]);
  /* lined up in time with the truth: roll and pitch within a few degrees */
  g_assert_cmpfloat (vs_truth.rms_deg[0], <, 5);
  g_assert_cmpfloat (vs_truth.rms_deg[1], <, 5);
  g_autoptr (GdkTexture) tex = ui_test_screenshot (GTK_WIDGET (win), "model-page");
  /* measured and model drawn on every axis (yaw's measured needs a
   * calibration: without one it is the model's heading, under it); the
   * truth mostly under the model */
  for (guint axis = 0; axis < 3; axis++)
    {
      RsStripChart *chart = rs_model_page_get_chart (page, axis);
      guint meas = chart_pixels (chart, GTK_WIDGET (win), tex, 0);
      guint truth = chart_pixels (chart, GTK_WIDGET (win), tex, 1);
      guint model = chart_pixels (chart, GTK_WIDGET (win), tex, 2);
      g_test_message ("model page axis %u: measured %u, truth %u, model %u pixels", axis, meas,
                      truth, model);
      g_assert_cmpuint (model, >, 500);
      /* drawn, though a close estimate hides most of it (model issue 6's
       * filter is within a degree of this truth) */
      g_assert_cmpuint (truth, >, 0);
      if (axis < 2)
        g_assert_cmpuint (meas, >, 500);
    }
  /* with the model's curve hidden, the truth shows whole */
  for (guint axis = 0; axis < 3; axis++)
    rs_strip_chart_set_series_visible (rs_model_page_get_chart (page, axis), 2, FALSE);
  g_autoptr (GdkTexture) tex_truth = ui_test_screenshot (GTK_WIDGET (win), "model-page-truth");
  for (guint axis = 0; axis < 3; axis++)
    {
      RsStripChart *chart = rs_model_page_get_chart (page, axis);
      guint truth = chart_pixels (chart, GTK_WIDGET (win), tex_truth, 1);
      guint model = chart_pixels (chart, GTK_WIDGET (win), tex_truth, 2);
      g_test_message ("model hidden, axis %u: truth %u, model %u pixels", axis, truth, model);
      g_assert_cmpuint (truth, >, 500);
      g_assert_cmpuint (model, ==, 0);
      rs_strip_chart_set_series_visible (chart, 2, TRUE);
    }
  /* another estimator, another result */
  g_assert_cmpint (ui_test_get_int (page, "estimator"), ==, RS_EST_ROBUST);
  rs_model_page_set_estimator (page, RS_EST_STRAPDOWN);
  g_assert_cmpint (ui_test_get_int (page, "estimator"), ==, RS_EST_STRAPDOWN);
  wait_model (page);
  rs_residual_summary strap;
  g_assert_true (get_summary (page, "truth-summary", &strap));
  g_test_message ("strapdown vs truth: roll %.2f° pitch %.2f°", strap.rms_deg[0], strap.rms_deg[1]);
  g_assert_cmpfloat (strap.rms_deg[0], !=, vs_truth.rms_deg[0]);
  gtk_window_destroy (GTK_WINDOW (win));
}

/* One number of `rigscope-cli model --json`'s first filter. */
static double
cli_number (const rs_json *root, const char *against, const char *axis, const char *key)
{
  const rs_json *v = rs_json_get (rs_json_at (rs_json_get (root, "filters"), 0), against);
  if (axis)
    v = rs_json_get (v, axis);
  double x = NAN;
  g_assert_true (rs_json_number (rs_json_get (v, key), &x));
  return x;
}

/* The first RsBanner under w (depth first), or NULL. */
static RsBanner *
find_banner (GtkWidget *w)
{
  if (RS_IS_BANNER (w))
    return RS_BANNER (w);
  for (GtkWidget *c = gtk_widget_get_first_child (w); c; c = gtk_widget_get_next_sibling (c))
    {
      RsBanner *b = find_banner (c);
      if (b)
        return b;
    }
  return NULL;
}

/* A truth file is read by the run, in its worker thread (a day's truth
 * parsed on the main thread froze the window): choosing one returns at
 * once with the run started; a file that is not there is refused then
 * and there; one that is not a truth is said when the run reads it, and
 * the run goes on without it. */
static void
test_model_truth_in_worker (void)
{
  RsWindow *win = make_window ();
  rs_window_show_page (win, "model");
  RsModelPage *page = RS_MODEL_PAGE (rs_window_get_page (win, "model"));
  g_autoptr (GError) err = NULL;
  g_assert_true (rs_model_page_load_session (page, good_id, &err));
  wait_model (page);
  g_assert_false (rs_model_page_load_truth (page, "/nonexistent/truth.csv", &err));
  g_assert_error (err, G_IO_ERROR, G_IO_ERROR_NOT_FOUND);
  g_test_message ("missing: %s", err->message);
  g_clear_error (&err);

  g_autofree char *dir = g_path_get_dirname (db_path);
  g_autofree char *bad = g_build_filename (dir, "not-a-truth.csv", NULL);
  g_assert_true (g_file_set_contents (bad, "time,colour\n1,red\n", -1, NULL));
  g_assert_true (rs_model_page_load_truth (page, bad, &err));
  g_assert_no_error (err);
  g_assert_true (ui_test_get_boolean (page, "running")); /* read by the run */
  wait_model (page);
  RsBanner *banner = find_banner (GTK_WIDGET (page));
  g_assert_nonnull (banner);
  g_assert_true (rs_banner_is_shown (banner));
  g_test_message ("not a truth: %s", rs_banner_get_message (banner));
  g_assert_nonnull (strstr (rs_banner_get_message (banner), "not-a-truth.csv"));
  rs_residual_summary meas, truth;
  g_assert_true (get_summary (page, "summary", &meas)); /* the run went on */
  g_assert_false (get_summary (page, "truth-summary", &truth));

  /* the good one: read in the run, then kept for the next */
  g_assert_true (rs_model_page_load_truth (page, truth_path, &err));
  g_assert_true (ui_test_get_boolean (page, "running"));
  wait_model (page);
  g_assert_true (get_summary (page, "truth-summary", &truth));
  rs_model_page_set_estimator (page, RS_EST_MADGWICK);
  wait_model (page);
  g_assert_true (get_summary (page, "truth-summary", &truth));
  gtk_window_destroy (GTK_WINDOW (win));
}

/* The Model page and rigscope-cli model give the same numbers for a
 * session: one run path (the core's session input, gcs/model's run). */
static void
test_model_page_same_as_cli (void)
{
  const char *cli = g_getenv ("RS_CLI");
  g_assert_nonnull (cli); /* meson sets it: the CLI is built with the GUI */
  RsWindow *win = make_window ();
  RsModelPage *page = RS_MODEL_PAGE (rs_window_get_page (win, "model"));
  g_autoptr (GError) err = NULL;
  g_assert_true (rs_model_page_load_truth (page, truth_path, &err));
  g_assert_true (rs_model_page_load_session (page, good_id, &err));
  g_assert_no_error (err);
  static const rs_est_kind kinds[] = { RS_EST_ROBUST, RS_EST_OFFLINE, RS_EST_MADGWICK };
  for (guint k = 0; k < G_N_ELEMENTS (kinds); k++)
    {
      rs_model_page_set_estimator (page, kinds[k]);
      wait_model (page);
      rs_residual_summary meas, truth;
      g_assert_true (get_summary (page, "summary", &meas));
      g_assert_true (get_summary (page, "truth-summary", &truth));
      g_autofree char *id = g_strdup_printf ("%" G_GINT64_FORMAT, good_id);
      const char *argv[] = { cli,         "model",    "--db",          db_path,
                             "--session", id,         "--filter",      rs_est_name (kinds[k]),
                             "--truth",   truth_path, "--truth-shift", "auto",
                             "--json",    NULL };
      g_autofree char *out = NULL, *errs = NULL;
      int status;
      g_assert_true (g_spawn_sync (NULL, (char **) argv, NULL, G_SPAWN_DEFAULT, NULL, NULL, &out,
                                   &errs, &status, &err));
      g_assert_no_error (err);
      g_assert_true (g_spawn_check_wait_status (status, NULL));
      rs_error je;
      rs_json *root = rs_json_parse (out, strlen (out), &je);
      g_assert_nonnull (root);
      g_test_message ("%s: page vs truth %.6f° total, CLI %.6f°", rs_est_name (kinds[k]),
                      truth.total_rms_deg, cli_number (root, "vs_truth", NULL, "total_rms_deg"));
      static const char *const axes[3] = { "roll", "pitch", "yaw" };
      for (int a = 0; a < 3; a++)
        {
          g_assert_cmpfloat (meas.rms_deg[a], ==,
                             cli_number (root, "vs_measured", axes[a], "rms_deg"));
          g_assert_cmpfloat (truth.rms_deg[a], ==,
                             cli_number (root, "vs_truth", axes[a], "rms_deg"));
          g_assert_cmpfloat (truth.max_deg[a], ==,
                             cli_number (root, "vs_truth", axes[a], "max_deg"));
        }
      g_assert_cmpfloat (truth.total_rms_deg, ==,
                         cli_number (root, "vs_truth", NULL, "total_rms_deg"));
      g_assert_cmpfloat ((double) truth.n_total, ==,
                         cli_number (root, "vs_truth", NULL, "samples"));
      rs_json_free (root);
    }
  gtk_window_destroy (GTK_WINDOW (win));
}

static void
test_live_page_dark (void)
{
  GtkSettings *gs = gtk_settings_get_default ();
  g_object_set (gs, "gtk-application-prefer-dark-theme", TRUE, NULL);
  RsWindow *win = make_window ();
  RsReplayPage *page = RS_REPLAY_PAGE (rs_window_get_page (win, "replay"));
  g_autoptr (GError) err = NULL;
  rs_window_show_page (win, "replay");
  g_assert_true (rs_replay_page_open (page, good_id, &err));
  rs_replay_page_seek (page, 45); /* shown at once; the screenshot draws a frame first */
  g_autoptr (GdkTexture) tex = ui_test_screenshot (GTK_WIDGET (win), "replay-page-dark");
  /* the charts follow the theme: their plot background is dark */
  RsStripChart *chart
      = rs_telemetry_view_get_chart (rs_replay_page_get_view (page), RS_CHART_ACCEL);
  graphene_rect_t plot, b;
  rs_strip_chart_get_plot_area (chart, &plot);
  ui_test_bounds_in (GTK_WIDGET (chart), GTK_WIDGET (win), &b);
  plot.origin.x += b.origin.x;
  plot.origin.y += b.origin.y;
  GdkRGBA bg = { 0x1e / 255.f, 0x1e / 255.f, 0x1e / 255.f, 1 };
  g_assert_cmpuint (ui_test_count_colour (tex, &plot, &bg, 12), >,
                    (guint) (plot.size.width * plot.size.height / 2));
  gtk_window_destroy (GTK_WINDOW (win));
  g_object_set (gs, "gtk-application-prefer-dark-theme", FALSE, NULL);
}

int
main (int argc, char **argv)
{
  gtk_test_init (&argc, &argv, NULL);
  rs_application_load_style ();
  /* no crossfades half-way through a screenshot */
  g_object_set (gtk_settings_get_default (), "gtk-enable-animations", FALSE, NULL);
  db_path = ui_fixture_temp_db ();
  g_autofree char *dir = g_path_get_dirname (db_path);
  truth_path = g_build_filename (dir, "truth.csv", NULL);
  UiFixtureSpec spec;
  ui_fixture_spec_default (&spec);
  spec.seconds = 90;
  spec.hard_iron[0] = 12;
  spec.hard_iron[1] = -7;
  spec.hard_iron[2] = 4;
  spec.soft_iron[0][0] = 1.08;
  spec.soft_iron[1][1] = 0.95;
  spec.soft_iron[0][1] = spec.soft_iron[1][0] = 0.04;
  spec.truth_csv = truth_path;
  g_autoptr (GError) err = NULL;
  good_id = ui_fixture_make_session (db_path, &spec, &err);
  g_assert_no_error (err);
  spec.planar = TRUE;
  spec.seconds = 40;
  spec.truth_csv = NULL;
  planar_id = ui_fixture_make_session (db_path, &spec, &err);
  g_assert_no_error (err);

  app = rs_application_new ();
  g_application_register (G_APPLICATION (app), NULL, &err);
  g_assert_no_error (err);

  g_test_add_func ("/pages/replay-seek", test_replay_seek);
  g_test_add_func ("/pages/replay-delete-undo", test_replay_delete_undo);
  g_test_add_func ("/pages/replay-export-csv", test_replay_export_csv);
  g_test_add_func ("/pages/calib-gates-follow-fit", test_calib_gates_follow_fit);
  g_test_add_func ("/pages/calib-collect-live", test_calib_collect_live);
  g_test_add_func ("/pages/calib-accel-and-gyro", test_calib_accel_and_gyro);
  g_test_add_func ("/pages/library-calibrations", test_library_calibrations);
  g_test_add_func ("/pages/model", test_model_page);
  g_test_add_func ("/pages/model-same-as-cli", test_model_page_same_as_cli);
  g_test_add_func ("/pages/model-truth-in-worker", test_model_truth_in_worker);
  g_test_add_func ("/pages/dark", test_live_page_dark);
  int rc = g_test_run ();
  g_object_unref (app);
  g_autofree char *tmp = g_path_get_dirname (db_path);
  ui_test_remove_dir (tmp);
  return rc;
}
