/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * "Update rig firmware…" against the emulated Uno: rig-sim runs Optiboot
 * (built by build-optiboot.sh from arduino-core-avr's source) with the
 * application erased; the dialog flashes the firmware with its progress
 * bar moving through writing and verifying, and ends with the new
 * firmware's IDENTIFY answer. A port that is not there is said in words.
 * The window's menu opens the same dialog.
 * usage: test-ui-flash-dialog RIG_SIM FIRMWARE_HEX BUILD_OPTIBOOT
 */
#include <gio/gio.h>

#include "rs-application.h"
#include "rs-flash-dialog.h"
#include "rs-window.h"
#include "ui-test-util.h"

static const char *rig_sim, *fw_hex, *build_optiboot;

/* every step of the bar, not only those a poll would see */
static void
on_fraction (GObject *d, GParamSpec *pspec, gpointer data)
{
  double *max_mid = data, f = ui_test_get_double (d, "fraction");
  if (f > 0 && f < 1 && f > *max_mid)
    *max_mid = f;
}

static void
wait_done (RsFlashDialog *d, double *max_mid)
{
  gulong id
      = max_mid ? g_signal_connect (d, "notify::fraction", G_CALLBACK (on_fraction), max_mid) : 0;
  if (ui_test_get_boolean (d, "busy"))
    ui_test_wait_notify (d, "busy", 90000);
  if (id)
    g_signal_handler_disconnect (d, id);
  g_assert_false (ui_test_get_boolean (d, "busy"));
}

static void
test_flash (void)
{
  if (!g_find_program_in_path ("avrdude")
      || !g_file_test ("/usr/share/arduino/hardware/arduino/avr/bootloaders/optiboot/optiboot.c",
                       G_FILE_TEST_EXISTS))
    {
      g_test_skip ("avrdude or arduino-core-avr is not installed (./dev installs them)");
      return;
    }
  g_autofree char *dir = g_dir_make_tmp ("rigscope-ui-flash-XXXXXX", NULL);
  g_autofree char *boot = g_build_filename (dir, "optiboot.hex", NULL);
  g_autofree char *link = g_build_filename (dir, "uno0", NULL);
  const char *build[] = { "sh", build_optiboot, boot, NULL };
  int status = -1;
  g_assert_true (g_spawn_sync (NULL, (char **) build, NULL, G_SPAWN_SEARCH_PATH, NULL, NULL, NULL,
                               NULL, &status, NULL));
  g_assert_cmpint (status, ==, 0);
  g_autoptr (GError) error = NULL;
  GSubprocess *sim
      = g_subprocess_new (G_SUBPROCESS_FLAGS_STDERR_SILENCE, &error, rig_sim, "--bootloader", boot,
                          "--link", link, "--duration", "200", "--quiet", NULL);
  g_assert_no_error (error);
  gint64 give_up = g_get_monotonic_time () + UI_TEST_WAIT_MS * 1000;
  while (!g_file_test (link, G_FILE_TEST_EXISTS) && g_get_monotonic_time () < give_up)
    g_usleep (50000); /* polled */
  g_assert_true (g_file_test (link, G_FILE_TEST_EXISTS));

  RsFlashDialog *d = rs_flash_dialog_new (NULL, link, fw_hex);
  gtk_window_present (GTK_WINDOW (d));
  ui_test_wait_drawn (GTK_WIDGET (d));
  g_assert_true (rs_flash_dialog_start (d));
  g_assert_false (rs_flash_dialog_start (d)); /* one at a time */
  double mid = 0;
  /* a screenshot halfway */
  gint64 end = g_get_monotonic_time () + 60 * G_USEC_PER_SEC;
  while (ui_test_get_double (d, "fraction") < 0.3 && ui_test_get_boolean (d, "busy")
         && g_get_monotonic_time () < end)
    ui_test_wait_notify (d, "fraction", 1000);
  g_autoptr (GdkTexture) shot = ui_test_screenshot (GTK_WIDGET (d), "flash-dialog-writing");
  wait_done (d, &mid);
  g_test_message ("status: %s", ui_test_get_string (d, "status"));
  g_assert_true (ui_test_get_boolean (d, "succeeded"));
  g_assert_cmpfloat (mid, >, 0.6); /* the bar went through writing into verifying */
  g_assert_cmpfloat (ui_test_get_double (d, "fraction"), ==, 1.0);
  g_assert_nonnull (
      strstr (ui_test_get_string (d, "status"), "The rig answers: rigscope-fw 0.1.0 m328p"));
  g_autoptr (GdkTexture) shot2 = ui_test_screenshot (GTK_WIDGET (d), "flash-dialog-done");

  rs_flash_dialog_set_port (d, "/nonexistent/ttyACM9");
  g_assert_true (rs_flash_dialog_start (d));
  wait_done (d, NULL);
  g_assert_false (ui_test_get_boolean (d, "succeeded"));
  g_assert_nonnull (strstr (ui_test_get_string (d, "status"), "there is no port"));

  gtk_window_destroy (GTK_WINDOW (d));
  g_subprocess_send_signal (sim, SIGINT);
  g_subprocess_wait (sim, NULL, NULL);
  g_object_unref (sim);
  ui_test_remove_dir (dir);
}

/* the menu's entries open the dialogs on the header bar's port */
static void
test_menu (void)
{
  RsApplication *app = rs_application_new ();
  g_application_register (G_APPLICATION (app), NULL, NULL);
  RsWindow *win = rs_window_new (app, NULL);
  GtkWindow *f = rs_window_open_flash (win);
  g_assert_true (RS_IS_FLASH_DIALOG (f));
  g_assert_true (gtk_window_get_transient_for (f) == GTK_WINDOW (win));
  GtkWindow *r = rs_window_open_radios (win);
  g_assert_true (gtk_window_get_transient_for (r) == GTK_WINDOW (win));
  g_assert_true (g_action_group_has_action (G_ACTION_GROUP (win), "flash"));
  g_assert_true (g_action_group_has_action (G_ACTION_GROUP (win), "radios"));
  gtk_window_destroy (f);
  gtk_window_destroy (r);
  gtk_window_destroy (GTK_WINDOW (win));
  g_object_unref (app);
}

int
main (int argc, char **argv)
{
  gtk_test_init (&argc, &argv, NULL);
  if (argc < 4)
    {
      g_printerr ("usage: test-ui-flash-dialog RIG_SIM FIRMWARE_HEX BUILD_OPTIBOOT\n");
      return 2;
    }
  rig_sim = argv[1];
  fw_hex = argv[2];
  build_optiboot = argv[3];
  g_test_add_func ("/ui/flash-dialog/flash", test_flash);
  g_test_add_func ("/ui/flash-dialog/menu", test_menu);
  return g_test_run ();
}
