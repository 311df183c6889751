/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Benchmark: the application's CPU while live on the emulated rig (tumble,
 * default rates) in three states, one after the other in the same run:
 * following (the window focused), the Live page paused (Ctrl+Space), and
 * following while another window has the focus. For each: this process's
 * CPU time (GTK, its renderer, the link's reader thread, the estimator;
 * not rig-sim, not the X server) over 20 s in % of one core, and the
 * frames the window painted a second. Goals (issue 16): following <= 5 %,
 * paused or unfocused <= 1 %.
 */
#include <time.h>

#include "rs-application.h"
#include "rs-helpers.h"
#include "rs-window.h"
#include "ui-test-util.h"

static guint painted;

static void
on_after_paint (GdkFrameClock *clock, gpointer data)
{
  painted++;
}

static double
cpu_s (void)
{
  struct timespec ts;
  clock_gettime (CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}

/* CPU % of one core and frames a second over the next `seconds`. */
static void
measure (const char *what, RsWindow *win, double seconds)
{
  ui_test_wait (3000); /* settle into the state */
  guint f0 = painted;
  double c0 = cpu_s ();
  gint64 w0 = g_get_monotonic_time ();
  ui_test_wait ((guint) (seconds * 1000));
  double wall = (g_get_monotonic_time () - w0) * 1e-6;
  double cpu = cpu_s () - c0;
  printf ("%-36s %5.1f %% of one core, %5.1f frames/s (window %s)\n", what, 100 * cpu / wall,
          (painted - f0) / wall,
          gtk_window_is_active (GTK_WINDOW (win)) ? "focused" : "not focused");
}

int
main (int argc, char **argv)
{
  gtk_init ();
  rs_application_load_style ();
  /* meson defines this benchmark only when it builds rig-sim */
  g_autofree char *sim = ui_test_rig_sim ();
  if (!sim)
    return 1;
  g_autoptr (RsApplication) app = rs_application_new ();
  g_application_register (G_APPLICATION (app), NULL, NULL);
  g_autofree char *dir = g_dir_make_tmp ("rigscope-bench-idle-XXXXXX", NULL);
  g_autofree char *link = g_build_filename (dir, "rig0", NULL);
  g_autofree char *db = g_build_filename (dir, "lib.db", NULL);
  g_setenv ("RIGSCOPE_LINK", link, TRUE);
  RsWindow *win = rs_window_new (app, NULL);
  rs_window_set_library (win, db);
  gtk_window_set_default_size (GTK_WINDOW (win), 1280, 860);
  gtk_window_present (GTK_WINDOW (win));
  rs_window_start_sim (win, "tumble");
  gint64 end = g_get_monotonic_time () + 20 * G_USEC_PER_SEC;
  while (rs_live_controller_get_state (rs_window_get_controller (win)) != RS_SOURCE_STATE_LIVE
         && g_get_monotonic_time () < end)
    ui_test_wait (50);
  if (rs_live_controller_get_state (rs_window_get_controller (win)) != RS_SOURCE_STATE_LIVE)
    {
      printf ("the emulated rig did not come live\n");
      return 1;
    }
  GdkFrameClock *clock = gtk_widget_get_frame_clock (GTK_WIDGET (win));
  g_signal_connect (clock, "after-paint", G_CALLBACK (on_after_paint), NULL);
  printf ("renderer: %s\n", G_OBJECT_TYPE_NAME (gtk_native_get_renderer (GTK_NATIVE (win))));
  ui_test_wait (2000);

  measure ("live, following:", win, 20);
  gtk_widget_activate_action (GTK_WIDGET (win), "win.pause-charts", NULL);
  measure ("live, Live page paused:", win, 20);
  gtk_widget_activate_action (GTK_WIDGET (win), "win.pause-charts", NULL);
  /* another window takes the focus (Xvfb has no window manager: GTK
   * focuses the window it presents) */
  GtkWidget *other = gtk_window_new ();
  gtk_window_set_default_size (GTK_WINDOW (other), 200, 100);
  gtk_window_present (GTK_WINDOW (other));
  measure ("live, following, window not focused:", win, 20);

  double load = -1;
  FILE *la = fopen ("/proc/loadavg", "r");
  if (la)
    {
      if (fscanf (la, "%lf", &load) != 1)
        load = -1;
      fclose (la);
    }
  printf ("machine load average: %.2f on %d cores\n", load, (int) g_get_num_processors ());
  gtk_window_destroy (GTK_WINDOW (other));
  rs_window_stop_sim (win);
  gtk_window_destroy (GTK_WINDOW (win));
  ui_test_remove_dir (dir);
  return 0;
}
