/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Benchmark: a day-long session (issue 16). A 24 h capture at the default
 * rates made by gen-capture (in seconds, where rig-sim would take the day)
 * and imported with `rigscope-cli import`; then, in the application's
 * window: the session list loaded and shown, the session opened on the
 * Replay page and shown, the process's memory, 200 drags of the timeline
 * to random places of the day each timed until the frame showing the new
 * window is painted (and 50 more with a 10-minute window), and
 * `rigscope-cli export` of the whole day beside that of its first hour,
 * with each one's peak memory (bounded: about the same).
 * Goals: list and Replay page <= 1 s each, RSS <= 300 MB, drag p99 <= 50 ms.
 * Usage: bench-day GEN-CAPTURE RIGSCOPE-CLI [--hours H]
 */
#include <glib/gstdio.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "rs-application.h"
#include "rs-replay-page.h"
#include "rs-window.h"
#include "ui-test-util.h"

static guint painted;

static void
on_after_paint (GdkFrameClock *clock, gpointer data)
{
  painted++;
}

static double
cpu_ms (void)
{
  struct timespec ts;
  clock_gettime (CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

/* Wait for the next frame painted after now; returns ms since t0_us. */
static double
until_painted (gint64 t0_us)
{
  guint want = painted + 1;
  gint64 end = g_get_monotonic_time () + 10 * G_USEC_PER_SEC;
  while (painted < want && g_get_monotonic_time () < end)
    g_main_context_iteration (NULL, TRUE);
  g_assert_cmpuint (painted, >=, want);
  return (g_get_monotonic_time () - t0_us) / 1000.0;
}

/* Run argv with stdout to /dev/null; its wall time [s] and peak RSS [MB]. */
static void
run_child (const char *const *argv, double *wall_s, double *rss_mb)
{
  fflush (stdout);
  gint64 t0 = g_get_monotonic_time ();
  pid_t pid = fork ();
  g_assert_cmpint (pid, >=, 0);
  if (pid == 0)
    {
      /* (what they print is not measured) */
      if (!freopen ("/dev/null", "w", stdout) || !freopen ("/dev/null", "w", stderr))
        _exit (126);
      execv (argv[0], (char *const *) argv);
      _exit (127);
    }
  int status = 0;
  struct rusage ru;
  g_assert_cmpint (wait4 (pid, &status, 0, &ru), ==, pid);
  *wall_s = (g_get_monotonic_time () - t0) * 1e-6;
  *rss_mb = ru.ru_maxrss / 1024.0;
  if (!WIFEXITED (status) || WEXITSTATUS (status) != 0)
    g_error ("%s %s failed (status %d)", argv[0], argv[1], status);
}

/* VmRSS or VmHWM of this process [MB]. */
static double
own_mb (const char *field)
{
  g_autofree char *status = NULL;
  g_assert_true (g_file_get_contents ("/proc/self/status", &status, NULL, NULL));
  const char *p = strstr (status, field);
  return p ? g_ascii_strtod (p + strlen (field) + 1, NULL) / 1024.0 : NAN;
}

static int
cmp_double (const void *a, const void *b)
{
  double x = *(const double *) a, y = *(const double *) b;
  return x < y ? -1 : x > y;
}

/* n drags to random places; prints p50, p99, max. */
static void
drags (RsReplayPage *page, guint n, const char *what)
{
  double dur = rs_replay_page_get_duration (page);
  GRand *rng = g_rand_new_with_seed (16);
  double *ms = g_new (double, n), *cpu = g_new (double, n);
  for (guint i = 0; i < n; i++)
    {
      double t = g_rand_double_range (rng, 0, dur);
      gint64 t0 = g_get_monotonic_time ();
      double c0 = cpu_ms ();
      rs_replay_page_seek (page, t);
      ms[i] = until_painted (t0);
      cpu[i] = cpu_ms () - c0;
      g_assert_cmpfloat (fabs (ui_test_get_double (page, "position") - t), <, 1e-3);
    }
  qsort (ms, n, sizeof *ms, cmp_double);
  qsort (cpu, n, sizeof *cpu, cmp_double);
  printf ("timeline drag to a random place, %s, until painted: p50 %.1f ms, p99 %.1f ms, "
          "max %.1f ms over %u drags (goal p99 <= 50 ms); CPU of it: p50 %.1f ms, p99 %.1f ms\n",
          what, ms[n / 2], ms[(guint) (n * 0.99)], ms[n - 1], n, cpu[n / 2], cpu[(guint) (n * 0.99)]);
  g_free (ms);
  g_free (cpu);
  g_rand_free (rng);
}

int
main (int argc, char **argv)
{
  if (argc < 3)
    {
      fprintf (stderr, "usage: bench-day GEN-CAPTURE RIGSCOPE-CLI [--hours H]\n");
      return 2;
    }
  double hours = argc >= 5 && !strcmp (argv[3], "--hours") ? g_ascii_strtod (argv[4], NULL) : 24;
  g_autofree char *dir = g_dir_make_tmp ("rigscope-bench-day-XXXXXX", NULL);
  g_autofree char *cap = g_build_filename (dir, "day.bin", NULL);
  g_autofree char *db = g_build_filename (dir, "lib.db", NULL);
  g_autofree char *csv = g_build_filename (dir, "day.csv", NULL);
  g_autofree char *hours_s = g_strdup_printf ("%g", hours);
  double wall, rss;

  const char *gen[] = { argv[1], "--hours", hours_s, cap, NULL };
  run_child (gen, &wall, &rss);
  GStatBuf st;
  g_assert_cmpint (g_stat (cap, &st), ==, 0);
  printf ("capture: %g h at the default rates, %.1f MB, generated in %.1f s\n", hours,
          st.st_size / 1e6, wall);
  const char *import[] = { argv[2], "import", "--db", db, cap, NULL };
  run_child (import, &wall, &rss);
  g_assert_cmpint (g_stat (db, &st), ==, 0);
  printf ("rigscope-cli import: %.1f s (%.0fx real time), peak RSS %.0f MB; library %.0f MB\n",
          wall, hours * 3600 / wall, rss, st.st_size / 1e6);

  /* exporting streams: the day's peak memory is the hour's. Before GTK
   * starts: a child forked from a small process counts no memory of ours */
  double hour_wall, hour_rss, hour_mb, day_wall, day_rss, day_mb;
  const char *export_hour[] = { argv[2], "export", "--db", db, "--to", "3600", "-o", csv, "last",
                                NULL };
  run_child (export_hour, &hour_wall, &hour_rss);
  g_assert_cmpint (g_stat (csv, &st), ==, 0);
  hour_mb = st.st_size / 1e6;
  const char *export_day[] = { argv[2], "export", "--db", db, "-o", csv, "last", NULL };
  run_child (export_day, &day_wall, &day_rss);
  g_assert_cmpint (g_stat (csv, &st), ==, 0);
  day_mb = st.st_size / 1e6;
  g_unlink (csv);

  gtk_init ();
  rs_application_load_style ();
  /* the application's window, as rigscope shows it */
  g_autoptr (RsApplication) app = rs_application_new ();
  g_application_register (G_APPLICATION (app), NULL, NULL);
  RsWindow *win = rs_window_new (app, NULL);
  gtk_window_set_default_size (GTK_WINDOW (win), 1280, 860);
  gtk_window_present (GTK_WINDOW (win));
  ui_test_wait (500);
  g_signal_connect (gtk_widget_get_frame_clock (GTK_WIDGET (win)), "after-paint",
                    G_CALLBACK (on_after_paint), NULL);
  printf ("renderer: %s\n", G_OBJECT_TYPE_NAME (gtk_native_get_renderer (GTK_NATIVE (win))));
  double rss0 = own_mb ("VmRSS:");

  RsReplayPage *page = RS_REPLAY_PAGE (rs_window_get_page (win, "replay"));
  gint64 t0 = g_get_monotonic_time ();
  double c0 = cpu_ms ();
  rs_window_set_library (win, db);
  rs_window_show_page (win, "replay");
  double list_ms = until_painted (t0), list_cpu = cpu_ms () - c0;
  g_assert_cmpuint (rs_replay_page_get_n_sessions (page), ==, 1);
  printf ("session list loaded and shown: %.0f ms, %.0f ms of CPU (goal <= 1000 ms)\n", list_ms,
          list_cpu);

  t0 = g_get_monotonic_time ();
  c0 = cpu_ms ();
  rs_window_open_session (win, "last");
  double open_ms = until_painted (t0), open_cpu = cpu_ms () - c0;
  g_assert_cmpint (rs_replay_page_get_session (page), >, 0);
  g_assert_cmpfloat (fabs (rs_replay_page_get_duration (page) - hours * 3600), <, 5);
  printf ("Replay page opened on the %.1f h session and shown: %.0f ms, %.0f ms of CPU "
          "(goal <= 1000 ms)\n", rs_replay_page_get_duration (page) / 3600, open_ms, open_cpu);
  printf ("RSS with the session open: %.0f MB (the window before the library: %.0f MB; "
          "goal <= 300 MB)\n", own_mb ("VmRSS:"), rss0);

  drags (page, 200, "30 s window");
  RsTimeAxis *axis = rs_telemetry_view_get_axis (rs_replay_page_get_view (page));
  rs_time_axis_set_span (axis, 600);
  drags (page, 50, "10 min window");
  rs_time_axis_set_span (axis, 30);
  printf ("RSS after the drags: %.0f MB, peak %.0f MB (goal <= 300 MB)\n", own_mb ("VmRSS:"),
          own_mb ("VmHWM:"));
  gtk_window_destroy (GTK_WINDOW (win));

  printf ("rigscope-cli export, first hour: %.1f s, %.0f MB of CSV, peak RSS %.1f MB\n",
          hour_wall, hour_mb, hour_rss);
  printf ("rigscope-cli export, the whole %g h: %.1f s, %.0f MB of CSV (%.0f MB/s), peak RSS "
          "%.1f MB\n", hours, day_wall, day_mb, day_mb / day_wall, day_rss);
  double load = -1;
  FILE *la = fopen ("/proc/loadavg", "r");
  if (la)
    {
      if (fscanf (la, "%lf", &load) != 1)
        load = -1;
      fclose (la);
    }
  printf ("machine load average: %.2f on %d cores\n", load, (int) g_get_num_processors ());
  ui_test_remove_dir (dir);
  return 0;
}
