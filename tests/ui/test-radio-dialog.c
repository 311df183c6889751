/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The radios dialog against two emulated APC-220s (two rig-sims, each
 * ground module held in configuration mode by its --radio-set file): it
 * reads both, warns that their air rates differ, writes the first one's
 * settings to the second, and the warning goes once both are read again.
 * usage: test-ui-radio-dialog RIG_SIM
 */
#include <gio/gio.h>

#include "rs-radio-dialog.h"
#include "ui-test-util.h"

static const char *rig_sim;

static GSubprocess *
start_sim (const char *dir, const char *name, const char *ground, char **link)
{
  *link = g_build_filename (dir, name, NULL);
  g_autofree char *set = g_strdup_printf ("%s.set", *link);
  g_assert_true (g_file_set_contents (set, "", 0, NULL)); /* SET held low */
  g_autoptr (GError) error = NULL;
  GSubprocess *p = g_subprocess_new (G_SUBPROCESS_FLAGS_STDERR_SILENCE, &error, rig_sim, "--link",
                                     *link, "--radio-set", set, "--ground-radio", ground,
                                     "--duration", "100", "--quiet", NULL);
  g_assert_no_error (error);
  gint64 end = g_get_monotonic_time () + UI_TEST_WAIT_MS * 1000;
  while (!g_file_test (*link, G_FILE_TEST_EXISTS) && g_get_monotonic_time () < end)
    g_usleep (50000); /* polled */
  g_assert_true (g_file_test (*link, G_FILE_TEST_EXISTS));
  return p;
}

static void
wait_idle (RsRadioDialog *d)
{
  if (ui_test_get_boolean (d, "busy"))
    ui_test_wait_notify (d, "busy", UI_TEST_WAIT_MS);
  ui_test_drain (); /* the worker's last notes, queued before it ended */
  g_assert_false (ui_test_get_boolean (d, "busy"));
}

/* A radio's settings from the dialog's property: FALSE while NULL. */
static gboolean
get_settings (RsRadioDialog *d, const char *property, rs_apc220_settings *out)
{
  g_autofree RsApc220Settings *s = NULL;
  g_object_get (d, property, &s, NULL);
  if (!s)
    return FALSE;
  *out = *s;
  return TRUE;
}

static void
test_read_both_and_match (void)
{
  g_autofree char *dir = g_dir_make_tmp ("rigscope-ui-radio-XXXXXX", NULL);
  g_autofree char *a = NULL, *b = NULL;
  GSubprocess *pa = start_sim (dir, "ground", "434000,9600,9,9600,none", &a);
  GSubprocess *pb = start_sim (dir, "rig", "434000,19200,5,9600,none", &b);

  RsRadioDialog *d = rs_radio_dialog_new (NULL, a);
  rs_radio_dialog_set_port (d, RS_RADIO_RIG, b);
  gtk_window_present (GTK_WINDOW (d));
  ui_test_wait_drawn (GTK_WIDGET (d));
  g_assert_cmpstr (ui_test_get_string (d, "warning"), ==, "");
  rs_apc220_settings g, r;
  g_assert_false (get_settings (d, "ground-settings", &g)); /* nothing read yet */

  g_assert_true (rs_radio_dialog_read (d, RS_RADIO_GROUND));
  g_assert_false (rs_radio_dialog_read (d, RS_RADIO_RIG)); /* one at a time */
  wait_idle (d);
  g_assert_true (get_settings (d, "ground-settings", &g));
  g_assert_false (get_settings (d, "rig-settings", &r));
  g_assert_cmpuint (g.air_bps, ==, 9600);
  g_assert_cmpstr (ui_test_get_string (d, "warning"), ==, ""); /* one read: nothing to compare */
  g_assert_true (rs_radio_dialog_read (d, RS_RADIO_RIG));
  wait_idle (d);
  g_assert_true (get_settings (d, "rig-settings", &r));
  g_assert_cmpuint (r.air_bps, ==, 19200);
  g_assert_cmpuint (r.power, ==, 5);
  const char *w = ui_test_get_string (d, "warning");
  g_test_message ("warning: %s", w);
  g_assert_nonnull (strstr (w, "air rates differ (9600 and 19200 bps)"));
  g_assert_nonnull (strstr (w, "will not hear each other"));
  g_autoptr (GdkTexture) shot = ui_test_screenshot (GTK_WIDGET (d), "radio-dialog-differ");

  /* the form holds the first radio's settings: write them to the second */
  g_assert_true (rs_radio_dialog_write (d, RS_RADIO_RIG));
  wait_idle (d);
  g_assert_nonnull (strstr (ui_test_get_string (d, "status"), "written and read back the same"));
  g_assert_true (get_settings (d, "rig-settings", &r));
  g_assert_true (rs_apc220_equal (&g, &r));
  g_assert_cmpstr (ui_test_get_string (d, "warning"), ==, "");
  g_autoptr (GdkTexture) shot2 = ui_test_screenshot (GTK_WIDGET (d), "radio-dialog-matched");

  /* a port that is not there: said in the status line */
  rs_radio_dialog_set_port (d, RS_RADIO_GROUND, "/nonexistent/ttyUSB9");
  g_assert_true (rs_radio_dialog_read (d, RS_RADIO_GROUND));
  wait_idle (d);
  g_assert_nonnull (strstr (ui_test_get_string (d, "status"), "there is no port"));

  gtk_window_destroy (GTK_WINDOW (d));
  g_subprocess_send_signal (pa, SIGINT);
  g_subprocess_send_signal (pb, SIGINT);
  g_subprocess_wait (pa, NULL, NULL);
  g_subprocess_wait (pb, NULL, NULL);
  g_object_unref (pa);
  g_object_unref (pb);
  ui_test_remove_dir (dir);
}

int
main (int argc, char **argv)
{
  gtk_test_init (&argc, &argv, NULL);
  if (argc < 2)
    {
      g_printerr ("usage: test-ui-radio-dialog RIG_SIM\n");
      return 2;
    }
  rig_sim = argv[1];
  g_test_add_func ("/ui/radio-dialog/read-both-and-match", test_read_both_and_match);
  return g_test_run ();
}
