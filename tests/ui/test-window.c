/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The window against a rig on a pseudo-terminal (tests/core's fake-rig):
 * errors appear in the banner with the action to take (no such port, not a
 * serial port, wrong baud, port gone with a reconnection countdown, disk
 * full while recording), the link health turns amber and red with its
 * reason, and recording shows its time and lands in the library.
 */
#include <math.h>
#include <glib/gstdio.h>
#include <signal.h>

#include "rs-application.h"
#include "rs-replay-page.h"
#include "rs-window.h"
#include "ui-fixture.h"
#include "ui-test-util.h"

static RsApplication *app;
static const char *fake_rig;
static char *tmpdir;

typedef struct {
  GSubprocess *proc;
  char *link;
} Rig;

static Rig *
rig_start (const char *name, ...)
{
  Rig *r = g_new0 (Rig, 1);
  r->link = g_build_filename (tmpdir, name, NULL);
  g_autoptr (GPtrArray) argv = g_ptr_array_new ();
  g_ptr_array_add (argv, (gpointer) fake_rig);
  g_ptr_array_add (argv, (gpointer) "--link");
  g_ptr_array_add (argv, r->link);
  g_ptr_array_add (argv, (gpointer) "--duration");
  g_ptr_array_add (argv, (gpointer) "40");
  va_list ap;
  va_start (ap, name);
  for (const char *a; (a = va_arg (ap, const char *));)
    g_ptr_array_add (argv, (gpointer) a);
  va_end (ap);
  g_ptr_array_add (argv, NULL);
  g_autoptr (GError) err = NULL;
  r->proc = g_subprocess_newv (
      (const char *const *) argv->pdata,
      G_SUBPROCESS_FLAGS_STDOUT_SILENCE | G_SUBPROCESS_FLAGS_STDERR_SILENCE, &err);
  g_assert_no_error (err);
  gint64 end = g_get_monotonic_time () + UI_TEST_WAIT_MS * 1000;
  while (!g_file_test (r->link, G_FILE_TEST_EXISTS) && g_get_monotonic_time () < end)
    ui_test_wait (20); /* polled */
  g_assert_true (g_file_test (r->link, G_FILE_TEST_EXISTS));
  return r;
}

static void
rig_stop (Rig *r)
{
  g_subprocess_send_signal (r->proc, SIGTERM);
  g_subprocess_wait (r->proc, NULL, NULL);
  g_object_unref (r->proc);
  g_free (r->link);
  g_free (r);
}

static RsWindow *
make_window (const char *db)
{
  RsWindow *win = rs_window_new (app, NULL);
  rs_window_set_library (win, db);
  gtk_window_set_default_size (GTK_WINDOW (win), 1280, 860);
  gtk_window_present (GTK_WINDOW (win));
  ui_test_wait_drawn (GTK_WIDGET (win));
  return win;
}

/* Wait until the banner's message contains text (or time runs out). */
static gboolean
wait_banner (RsWindow *win, const char *text, guint ms)
{
  gint64 end = g_get_monotonic_time () + (gint64) ms * 1000;
  RsBanner *b = rs_window_get_banner (win);
  while (g_get_monotonic_time () < end)
    {
      if (rs_banner_is_shown (b) && strstr (rs_banner_get_message (b), text))
        return TRUE;
      ui_test_wait (50); /* polled */
    }
  g_test_message ("banner: %s", rs_banner_is_shown (b) ? rs_banner_get_message (b) : "(none)");
  return FALSE;
}

static gboolean
wait_health (RsWindow *win, RsHealthLevel level, const char *text, guint ms)
{
  gint64 end = g_get_monotonic_time () + (gint64) ms * 1000;
  RsHealthIndicator *h = rs_window_get_health (win);
  while (g_get_monotonic_time () < end)
    {
      const char *reason = ui_test_get_string (h, "reason");
      if (ui_test_get_int (h, "level") == (int) level
          && (!text || (reason && strstr (reason, text))))
        return TRUE;
      ui_test_wait (100); /* polled */
    }
  g_test_message ("health: %s", rs_health_indicator_get_text (h));
  return FALSE;
}

static void
test_no_such_port (void)
{
  RsWindow *win = make_window (NULL);
  g_assert_false (rs_window_connect (win, "/dev/ttyRIGSCOPE-NOPE", 9600));
  RsBanner *b = rs_window_get_banner (win);
  g_assert_true (rs_banner_is_shown (b));
  g_assert_cmpint (ui_test_get_int (b, "level"), ==, RS_BANNER_ERROR);
  g_test_message ("no port: %s", rs_banner_get_message (b));
  g_assert_cmpstr (ui_test_get_string (b, "action-label"), ==, "Refresh ports");
  g_autoptr (GdkTexture) t = ui_test_screenshot (GTK_WIDGET (win), "error-no-port");
  g_assert_false (rs_live_controller_is_connected (rs_window_get_controller (win)));

  /* a file that is not a serial port */
  g_autofree char *file = g_build_filename (tmpdir, "not-a-port", NULL);
  g_assert_true (g_file_set_contents (file, "x", 1, NULL));
  g_assert_false (rs_window_connect (win, file, 9600));
  g_assert_true (rs_banner_is_shown (b));
  g_test_message ("not a port: %s", rs_banner_get_message (b));
  g_assert_cmpint (ui_test_get_int (b, "level"), ==, RS_BANNER_ERROR);
  g_assert_nonnull (ui_test_get_string (b, "action-label"));
  gtk_window_destroy (GTK_WINDOW (win));
}

static void
test_wrong_baud (void)
{
  Rig *rig = rig_start ("rig-garbage", "--garbage", "9600", NULL);
  RsWindow *win = make_window (NULL);
  g_assert_true (rs_window_connect (win, rig->link, 9600));
  g_assert_true (wait_health (win, RS_HEALTH_BAD, "baud", UI_TEST_WAIT_MS));
  g_assert_true (wait_banner (win, "baud", UI_TEST_WAIT_MS));
  g_assert_cmpstr (ui_test_get_string (rs_window_get_banner (win), "action-label"), ==,
                   "Reconnect");
  g_autoptr (GdkTexture) t = ui_test_screenshot (GTK_WIDGET (win), "error-wrong-baud");
  gtk_window_destroy (GTK_WINDOW (win));
  rig_stop (rig);
}

static void
test_lost_frames (void)
{
  /* every 20th frame lost: 5 %, amber; every 5th: 20 %, red */
  Rig *rig = rig_start ("rig-lossy", "--drop-every", "20", NULL);
  RsWindow *win = make_window (NULL);
  g_assert_true (rs_window_connect (win, rig->link, 9600));
  g_assert_true (wait_health (win, RS_HEALTH_WARN, "lost", UI_TEST_WAIT_MS));
  g_autoptr (GdkTexture) t = ui_test_screenshot (GTK_WIDGET (win), "health-amber");
  rs_live_controller_disconnect (rs_window_get_controller (win));
  rig_stop (rig);
  rig = rig_start ("rig-lossier", "--drop-every", "5", NULL);
  g_assert_true (rs_window_connect (win, rig->link, 9600));
  g_assert_true (wait_health (win, RS_HEALTH_BAD, "lost", UI_TEST_WAIT_MS));
  g_autoptr (GdkTexture) t2 = ui_test_screenshot (GTK_WIDGET (win), "health-red");
  gtk_window_destroy (GTK_WINDOW (win));
  rig_stop (rig);
}

/* A port with a long name (a /dev/serial/by-id/ path is 60 characters)
 * does not widen the window: the header shows it cut in the middle. */
static int
width_connected (RsWindow *win, const char *name)
{
  Rig *rig = rig_start (name, NULL);
  g_assert_true (rs_window_connect (win, rig->link, 9600));
  g_assert_true (wait_health (win, RS_HEALTH_OK, NULL, UI_TEST_WAIT_MS));
  ui_test_wait_drawn (GTK_WIDGET (win));
  int w = gtk_widget_get_width (GTK_WIDGET (win));
  g_test_message ("window %d px wide on a port of %zu characters", w, strlen (rig->link));
  rs_live_controller_disconnect (rs_window_get_controller (win));
  rig_stop (rig);
  return w;
}

static void
test_long_port_name (void)
{
  RsWindow *win = make_window (NULL);
  int short_name = width_connected (win, "rig-short");
  g_autofree char *name = g_strnfill (150, 'p');
  g_assert_cmpint (width_connected (win, name), <=, short_name);
  gtk_window_destroy (GTK_WINDOW (win));
}

static void
test_port_gone (void)
{
  /* the unplugging starts with the connection (on a busy machine the port
   * could otherwise be gone before the window opens it) */
  Rig *rig
      = rig_start ("rig-unplug", "--unplug-every", "2", "--unplug-for", "1.5", "--wait-open", NULL);
  RsWindow *win = make_window (NULL);
  g_assert_true (rs_window_connect (win, rig->link, 9600));
  g_assert_true (wait_banner (win, "reconnecting in", UI_TEST_WAIT_MS));
  g_assert_cmpint (rs_live_controller_get_state (rs_window_get_controller (win)), ==,
                   RS_SOURCE_STATE_RECONNECTING);
  g_assert_cmpint (ui_test_get_int (rs_window_get_health (win), "level"), ==, RS_HEALTH_BAD);
  g_autoptr (GdkTexture) t = ui_test_screenshot (GTK_WIDGET (win), "error-port-gone");
  g_assert_true (wait_banner (win, "Reconnected", UI_TEST_WAIT_MS));
  gtk_window_destroy (GTK_WINDOW (win));
  rig_stop (rig);
}

static void
test_record_then_disk_full (void)
{
  g_autofree char *db = g_build_filename (tmpdir, "rec.db", NULL);
  Rig *rig = rig_start ("rig-rec", NULL);
  RsWindow *win = make_window (db);
  g_assert_true (rs_window_connect (win, rig->link, 9600));
  g_action_group_activate_action (G_ACTION_GROUP (win), "record", NULL);
  g_assert_true (rs_live_controller_is_recording (rs_window_get_controller (win)));
  /* the elapsed time counts up: it reads 00:00:02 after two seconds, not
   * before (waited for rather than slept: a busy machine may lag) */
  gint64 started = g_get_monotonic_time ();
  gint64 end = started + 15 * G_USEC_PER_SEC;
  while (g_strcmp0 (ui_test_get_string (win, "record-text"), "00:00:02") != 0
         && g_get_monotonic_time () < end)
    ui_test_wait_notify (win, "record-text", 1000);
  g_test_message ("record button: %s", ui_test_get_string (win, "record-text"));
  g_assert_cmpstr (ui_test_get_string (win, "record-text"), ==, "00:00:02");
  g_assert_cmpint (g_get_monotonic_time () - started, >=, 2 * G_USEC_PER_SEC - 50000);
  g_autoptr (GdkTexture) t = ui_test_screenshot (GTK_WIDGET (win), "recording");
  g_action_group_activate_action (G_ACTION_GROUP (win), "record", NULL);
  g_assert_false (rs_live_controller_is_recording (rs_window_get_controller (win)));
  g_assert_true (wait_banner (win, "saved in", UI_TEST_WAIT_MS));
  RsReplayPage *replay = RS_REPLAY_PAGE (rs_window_get_page (win, "replay"));
  g_assert_cmpuint (rs_replay_page_get_n_sessions (replay), ==, 1);

  /* the disk fills up a few pages on: recording stops, the link goes on */
  GStatBuf st;
  g_assert_cmpint (g_stat (db, &st), ==, 0);
  g_autofree char *pages
      = g_strdup_printf ("max-pages=%" G_GINT64_FORMAT, (gint64) st.st_size / 4096 + 3);
  g_setenv ("RIGSCOPE_DEBUG", pages, TRUE);
  g_action_group_activate_action (G_ACTION_GROUP (win), "record", NULL);
  g_assert_true (wait_banner (win, "Disk full", UI_TEST_WAIT_MS));
  g_unsetenv ("RIGSCOPE_DEBUG");
  g_assert_cmpint (ui_test_get_int (rs_window_get_banner (win), "level"), ==, RS_BANNER_ERROR);
  g_assert_true (rs_live_controller_is_connected (rs_window_get_controller (win)));
  g_autoptr (GdkTexture) t2 = ui_test_screenshot (GTK_WIDGET (win), "error-disk-full");
  gtk_window_destroy (GTK_WINDOW (win));
  rig_stop (rig);
}

static void
count_batch (RsLiveController *c, gconstpointer samples, guint n, guint *batches)
{
  (*batches)++;
}

/* Batches of live samples handed to the window in 3 s. */
static guint
batches_in_3s (RsWindow *win)
{
  guint batches = 0;
  gulong id = g_signal_connect (rs_window_get_controller (win), "samples", G_CALLBACK (count_batch),
                                &batches);
  ui_test_wait (3000); /* the measurement's window, not a wait */
  g_signal_handler_disconnect (rs_window_get_controller (win), id);
  return batches;
}

static void
test_background_pace (void)
{
  /* focused and following, the link hands samples over every 50 ms (each
   * batch the frames that came: the rig's 16 a second); in the background
   * every 250 ms: 4 a second at most */
  Rig *rig = rig_start ("rig-pace", NULL);
  RsWindow *win = make_window (NULL);
  g_assert_true (rs_window_connect (win, rig->link, 9600));
  g_assert_true (wait_health (win, RS_HEALTH_OK, NULL, UI_TEST_WAIT_MS));
  guint focused = gtk_window_is_active (GTK_WINDOW (win)) ? batches_in_3s (win) : 0;
  GtkWidget *other = gtk_window_new ();
  gtk_window_present (GTK_WINDOW (other));
  /* the focus moves to it (Xvfb does; a window manager may refuse: then
   * the background pace is not measured) */
  if (gtk_window_is_active (GTK_WINDOW (win)))
    ui_test_wait_notify (win, "is-active", 10000);
  gboolean inactive = !gtk_window_is_active (GTK_WINDOW (win));
  guint background = batches_in_3s (win);
  /* focused again, the Live page paused: background too */
  gtk_window_destroy (GTK_WINDOW (other));
  if (!gtk_window_is_active (GTK_WINDOW (win)))
    ui_test_wait_notify (win, "is-active", 10000);
  gtk_widget_activate_action (GTK_WIDGET (win), "win.pause-charts", NULL);
  /* not a wait: the batch already under way at the old pace goes first */
  ui_test_wait (300);
  guint paused = batches_in_3s (win);
  g_test_message ("batches in 3 s: %u focused, %u in the background%s, %u paused", focused,
                  background, inactive ? "" : " (focus stayed: not measured)", paused);
  if (focused)
    g_assert_cmpuint (focused, >, 3 * 4 + 2);
  if (inactive)
    g_assert_cmpuint (background, <=, 3 * 4 + 2);
  g_assert_cmpuint (paused, <=, 3 * 4 + 2);
  g_assert_cmpuint (paused, >, 0);
  gtk_window_destroy (GTK_WINDOW (win));
  rig_stop (rig);
}

int
main (int argc, char **argv)
{
  gtk_test_init (&argc, &argv, NULL);
  rs_application_load_style ();
  g_object_set (gtk_settings_get_default (), "gtk-enable-animations", FALSE, NULL);
  /* meson builds fake-rig with the GUI (both need the core): the link
   * tests fail, not skip, without it */
  fake_rig = ui_test_built_part ("RS_FAKE_RIG", "fake-rig");
  if (!fake_rig)
    return 1;
  tmpdir = g_dir_make_tmp ("rigscope-ui-win-XXXXXX", NULL);
  app = rs_application_new ();
  g_application_register (G_APPLICATION (app), NULL, NULL);
  g_test_add_func ("/window/no-such-port", test_no_such_port);
  g_test_add_func ("/window/wrong-baud", test_wrong_baud);
  g_test_add_func ("/window/lost-frames", test_lost_frames);
  g_test_add_func ("/window/port-gone", test_port_gone);
  g_test_add_func ("/window/long-port-name", test_long_port_name);
  g_test_add_func ("/window/record-then-disk-full", test_record_then_disk_full);
  g_test_add_func ("/window/background-pace", test_background_pace);
  int rc = g_test_run ();
  g_object_unref (app);
  ui_test_remove_dir (tmpdir);
  return rc;
}
