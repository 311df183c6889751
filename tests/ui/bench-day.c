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
 * with each one's peak memory (bounded: about the same). Then the Model
 * page runs the day (read in, the estimator, the charts) while a tick
 * callback records the window's frame intervals: the window never freezes
 * (the longest interval, p99); the run's duration; and a second run
 * cancelled, with the time from Cancel to the page standing still.
 * Goals: list and Replay page <= 1 s each, RSS <= 300 MB, drag p99 <= 50 ms,
 * Model page frame intervals well under 100 ms.
 * Usage: bench-day GEN-CAPTURE RIGSCOPE-CLI [--hours H] [--model-only]
 * (--model-only: the capture, the import and the Model page alone)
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
#include "rs-model-page.h"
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

/* The main thread's CPU time and its time waiting for a CPU (runnable,
 * not running: the machine's load) [ms], from the scheduler's counts. */
static void
main_thread_times (double *cpu, double *wait)
{
  unsigned long long run_ns = 0, wait_ns = 0;
  FILE *f = fopen ("/proc/thread-self/schedstat", "r");
  if (!f || fscanf (f, "%llu %llu", &run_ns, &wait_ns) != 2)
    run_ns = wait_ns = 0;
  if (f)
    fclose (f);
  *cpu = run_ns / 1e6;
  *wait = wait_ns / 1e6;
}

/* Blocks read from the disk so far (page cache misses). */
static long
blocks_read (void)
{
  struct rusage ru;
  getrusage (RUSAGE_SELF, &ru);
  return ru.ru_inblock;
}

#define P99(a, n) ((a)[(guint) ((n) *0.99)])

/* n drags to random places; prints p50, p99, max, and where the time of
 * each went: the main thread running, waiting for a CPU, or neither
 * (asleep: the frame clock's wait, the X server, the disk). */
static void
drags (RsReplayPage *page, guint n, const char *what)
{
  double dur = ui_test_get_double (page, "duration");
  GRand *rng = g_rand_new_with_seed (16);
  double *ms = g_new (double, n), *cpu = g_new (double, n), *run = g_new (double, n);
  double *queued = g_new (double, n), *asleep = g_new (double, n);
  long blocks = blocks_read ();
  for (guint i = 0; i < n; i++)
    {
      double t = g_rand_double_range (rng, 0, dur);
      gint64 t0 = g_get_monotonic_time ();
      double c0 = cpu_ms (), r0, q0, r1, q1;
      main_thread_times (&r0, &q0);
      rs_replay_page_seek (page, t);
      ms[i] = until_painted (t0);
      cpu[i] = cpu_ms () - c0;
      main_thread_times (&r1, &q1);
      run[i] = r1 - r0;
      queued[i] = q1 - q0;
      asleep[i] = MAX (0, ms[i] - run[i] - queued[i]);
      g_assert_cmpfloat (fabs (ui_test_get_double (page, "position") - t), <, 1e-3);
    }
  blocks = blocks_read () - blocks;
  /* the slowest drags: what their time was */
  guint *order = g_new (guint, n);
  for (guint i = 0; i < n; i++)
    order[i] = i;
  for (guint i = 1; i < n; i++) /* insertion sort by wall time, slowest last */
    for (guint j = i; j > 0 && ms[order[j]] < ms[order[j - 1]]; j--)
      {
        guint x = order[j];
        order[j] = order[j - 1];
        order[j - 1] = x;
      }
  guint slow = order[(guint) (n * 0.99)];
  double slow_ms = ms[slow], slow_run = run[slow], slow_q = queued[slow], slow_z = asleep[slow];
  qsort (ms, n, sizeof *ms, cmp_double);
  qsort (cpu, n, sizeof *cpu, cmp_double);
  qsort (run, n, sizeof *run, cmp_double);
  qsort (queued, n, sizeof *queued, cmp_double);
  qsort (asleep, n, sizeof *asleep, cmp_double);
  printf ("timeline drag to a random place, %s, until painted: p50 %.1f ms, p99 %.1f ms, "
          "max %.1f ms over %u drags (goal p99 <= 50 ms); CPU of it: p50 %.1f ms, p99 %.1f ms\n",
          what, ms[n / 2], P99 (ms, n), ms[n - 1], n, cpu[n / 2], P99 (cpu, n));
  printf ("  the main thread: running p50 %.1f ms, p99 %.1f ms; waiting for a CPU (load) p50 "
          "%.1f ms, p99 %.1f ms, max %.1f ms; asleep (frame clock, X server, disk) p50 %.1f ms, "
          "p99 %.1f ms; the p99 drag (%.1f ms): %.1f running, %.1f waiting for a CPU, %.1f "
          "asleep; %ld blocks read from the disk\n",
          run[n / 2], P99 (run, n), queued[n / 2], P99 (queued, n), queued[n - 1], asleep[n / 2],
          P99 (asleep, n), slow_ms, slow_run, slow_q, slow_z, blocks);
  g_free (order);
  g_free (ms);
  g_free (cpu);
  g_free (run);
  g_free (queued);
  g_free (asleep);
  g_rand_free (rng);
}

/* ---- the Model page over the day ------------------------------------------- */

/* Frame intervals of the window while the Model page runs: a tick callback
 * keeps the frame clock running and records when each frame came. */
typedef struct {
  gint64 us;         /* monotonic time */
  double run, queue; /* the main thread's times so far [ms] */
} Frame;

typedef struct {
  GArray *us; /* Frame, one a frame */
} Frames;

static gboolean
on_tick (GtkWidget *w, GdkFrameClock *clock, gpointer data)
{
  Frames *f = data;
  Frame fr = { g_get_monotonic_time () };
  main_thread_times (&fr.run, &fr.queue);
  g_array_append_val (f->us, fr);
  return G_SOURCE_CONTINUE;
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

static void
on_running (GObject *page, GParamSpec *ps, gboolean *done)
{
  *done = !ui_test_get_boolean (page, "running");
}

/* Max and p99 of the frame intervals in f [ms]; the count over 50 ms;
 * when the longest ended [s after the first frame], and the main thread's
 * time in it running and waiting for a CPU [ms]. */
static void
frame_figures (const Frames *f, double *max_ms, double *p99_ms, guint *over50, double *max_at,
               double *max_run, double *max_queue)
{
  guint n = f->us->len > 1 ? f->us->len - 1 : 0;
  *max_ms = *p99_ms = NAN;
  *over50 = 0;
  if (!n)
    return;
  double *d = g_new (double, n), longest = -1;
  for (guint i = 0; i < n; i++)
    {
      const Frame *a = &g_array_index (f->us, Frame, i), *b = a + 1;
      d[i] = (b->us - a->us) / 1000.0;
      *over50 += d[i] > 50;
      if (d[i] > longest)
        {
          longest = d[i];
          *max_at = (b->us - g_array_index (f->us, Frame, 0).us) * 1e-6;
          *max_run = b->run - a->run;
          *max_queue = b->queue - a->queue;
        }
    }
  qsort (d, n, sizeof *d, cmp_double);
  *max_ms = d[n - 1];
  *p99_ms = d[(guint) (n * 0.99)];
  g_free (d);
}

/* Wait (the main loop turning, blocking: no polling of ours to compete
 * with the window) until the page's run is over; FALSE on timeout. */
static gboolean
wait_run (RsModelPage *page, guint timeout_ms)
{
  gboolean done = !ui_test_get_boolean (page, "running");
  gulong id = g_signal_connect (page, "notify::running", G_CALLBACK (on_running), &done);
  gint64 end = g_get_monotonic_time () + (gint64) timeout_ms * 1000;
  while (!done && g_get_monotonic_time () < end)
    g_main_context_iteration (NULL, TRUE); /* the tick callback wakes it every frame */
  g_signal_handler_disconnect (page, id);
  return done;
}

static void
model_page (RsWindow *win, gint64 session)
{
  RsModelPage *page = RS_MODEL_PAGE (rs_window_get_page (win, "model"));
  rs_window_show_page (win, "model");
  ui_test_wait (300);
  Frames f = { g_array_new (FALSE, FALSE, sizeof (Frame)) };
  guint tick = gtk_widget_add_tick_callback (GTK_WIDGET (win), on_tick, &f, NULL);
  ui_test_wait (200);
  g_array_set_size (f.us, 0);

  /* the whole run: the session read, the estimator, the charts */
  g_autoptr (GError) err = NULL;
  gint64 t0 = g_get_monotonic_time ();
  double c0 = cpu_ms ();
  g_assert_true (rs_model_page_load_session (page, session, &err));
  g_assert_no_error (err);
  g_assert_true (wait_run (page, 600000));
  double run_s = (g_get_monotonic_time () - t0) * 1e-6, run_cpu = (cpu_ms () - c0) * 1e-3;
  ui_test_wait (300); /* the charts drawn */
  rs_residual_summary sum;
  g_assert_true (get_summary (page, "summary", &sum));
  g_assert_cmpuint (sum.n_total, >, 0);
  double max_ms, p99_ms, max_at, max_run, max_queue;
  guint over;
  frame_figures (&f, &max_ms, &p99_ms, &over, &max_at, &max_run, &max_queue);
  printf ("Model page, %s estimator over the day (read, run, charts): %.1f s, %.1f s of CPU "
          "(all threads); the window meanwhile: %u frames, interval p99 %.0f ms, %u over 50 ms, "
          "max %.0f ms (ending %.1f s in; the main thread in it %.0f ms running, %.0f ms waiting "
          "for a CPU)\n",
          rs_est_name (ui_test_get_int (page, "estimator")), run_s, run_cpu, f.us->len, p99_ms,
          over, max_ms, max_at, max_run, max_queue);
  printf ("RSS with the Model page's run shown: %.0f MB, peak %.0f MB\n", own_mb ("VmRSS:"),
          own_mb ("VmHWM:"));

  /* another estimator (the session already read), cancelled a third of
   * the way: how soon the page stands still */
  g_array_set_size (f.us, 0);
  t0 = g_get_monotonic_time ();
  rs_model_page_set_estimator (page, RS_EST_MAHONY);
  g_assert_true (ui_test_get_boolean (page, "running"));
  gint64 end = t0 + 60 * G_USEC_PER_SEC;
  while (ui_test_get_boolean (page, "running") && ui_test_get_double (page, "progress") < 1 / 3.0
         && g_get_monotonic_time () < end)
    g_main_context_iteration (NULL, TRUE);
  gboolean still = ui_test_get_boolean (page, "running");
  gint64 c_us = g_get_monotonic_time ();
  rs_model_page_cancel (page);
  g_assert_true (wait_run (page, 60000));
  double cancel_ms = (g_get_monotonic_time () - c_us) / 1000.0;
  frame_figures (&f, &max_ms, &p99_ms, &over, &max_at, &max_run, &max_queue);
  if (still)
    g_assert_false (get_summary (page, "summary", &sum));
  printf ("Model page, Cancel %.1f s into a %s run%s: stopped in %.0f ms; the window meanwhile: "
          "interval max %.0f ms, p99 %.0f ms\n",
          (c_us - t0) * 1e-6, rs_est_name (RS_EST_MAHONY),
          still ? "" : " (it had finished: not measured)", cancel_ms, max_ms, p99_ms);
  gtk_widget_remove_tick_callback (GTK_WIDGET (win), tick);
  g_array_unref (f.us);
}

int
main (int argc, char **argv)
{
  if (argc < 3)
    {
      fprintf (stderr, "usage: bench-day GEN-CAPTURE RIGSCOPE-CLI [--hours H] [--model-only]\n");
      return 2;
    }
  double hours = 24;
  gboolean model_only = FALSE;
  for (int i = 3; i < argc; i++)
    if (!strcmp (argv[i], "--hours") && i + 1 < argc)
      hours = g_ascii_strtod (argv[++i], NULL);
    else if (!strcmp (argv[i], "--model-only"))
      model_only = TRUE;
    else
      {
        fprintf (stderr, "bench-day: unknown option %s\n", argv[i]);
        return 2;
      }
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
  double hour_wall = 0, hour_rss = 0, hour_mb = 0, day_wall = 0, day_rss = 0, day_mb = 0;
  if (!model_only)
    {
      const char *export_hour[]
          = { argv[2], "export", "--db", db, "--to", "3600", "-o", csv, "last", NULL };
      run_child (export_hour, &hour_wall, &hour_rss);
      g_assert_cmpint (g_stat (csv, &st), ==, 0);
      hour_mb = st.st_size / 1e6;
      const char *export_day[] = { argv[2], "export", "--db", db, "-o", csv, "last", NULL };
      run_child (export_day, &day_wall, &day_rss);
      g_assert_cmpint (g_stat (csv, &st), ==, 0);
      day_mb = st.st_size / 1e6;
      g_unlink (csv);
    }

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
  g_assert_cmpfloat (fabs (ui_test_get_double (page, "duration") - hours * 3600), <, 5);
  printf ("Replay page opened on the %.1f h session and shown: %.0f ms, %.0f ms of CPU "
          "(goal <= 1000 ms)\n",
          ui_test_get_double (page, "duration") / 3600, open_ms, open_cpu);
  printf ("RSS with the session open: %.0f MB (the window before the library: %.0f MB; "
          "goal <= 300 MB)\n",
          own_mb ("VmRSS:"), rss0);

  if (!model_only)
    {
      drags (page, 200, "30 s window");
      RsTimeAxis *axis = rs_telemetry_view_get_axis (rs_replay_page_get_view (page));
      rs_time_axis_set_span (axis, 600);
      drags (page, 50, "10 min window");
      rs_time_axis_set_span (axis, 30);
      printf ("RSS after the drags: %.0f MB, peak %.0f MB (goal <= 300 MB)\n", own_mb ("VmRSS:"),
              own_mb ("VmHWM:"));
    }
  model_page (win, rs_replay_page_get_session (page));
  gtk_window_destroy (GTK_WINDOW (win));

  if (!model_only)
    {
      printf ("rigscope-cli export, first hour: %.1f s, %.0f MB of CSV, peak RSS %.1f MB\n",
              hour_wall, hour_mb, hour_rss);
      printf ("rigscope-cli export, the whole %g h: %.1f s, %.0f MB of CSV (%.0f MB/s), peak RSS "
              "%.1f MB\n",
              hours, day_wall, day_mb, day_mb / day_wall, day_rss);
    }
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
