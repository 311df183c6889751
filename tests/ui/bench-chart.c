/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Benchmark: frame time of four strip charts holding 100 000 points per
 * series (three series each), all points in view, new samples arriving
 * every frame as when live. A frame is the snapshot of the window and its
 * rendering by the window's renderer (GL, software under Xvfb; the
 * benchmark ui-chart-frame-time-cairo runs it with GSK_RENDERER=cairo, the
 * renderer rigscope itself picks on software GL).
 * Prints p50, p90, p99 and the worst frame in ms, then two references
 * drawn by the same renderer into the same window at the same 60 Hz pace,
 * outside GTK's frame cycle: the last frame's node tree rendered again as
 * it is (what the renderer alone costs for this picture, with nothing new
 * in it: no samples, no snapshot, no upload), and the window's background
 * alone (the floor of any frame of this size). GTK 4.8's GL renderer
 * repaints the whole window whenever anything in it changes here (Xvfb's
 * software GL reports no buffer age), so the first reference is the floor
 * of the charts' frame on this renderer.
 */
#include <math.h>
#include <time.h>
#include <stdio.h>
#include <stdlib.h>

#include "rs-strip-chart.h"
#include "ui-test-util.h"

#define N_CHARTS 4
static int N_POINTS = 100000;
#define RATE 200.0
#define N_FRAMES 300

typedef struct {
  RsStripChart **charts;
  RsTimeAxis *axis;
  int next, n;
  gint64 start;
  struct timespec cpu_start;
  double *ms, *cpu_ms, *chart_ms;
  gsize visits, columns;
} Bench;

static gboolean
on_tick (GtkWidget *w, GdkFrameClock *clock, gpointer data)
{
  Bench *b = data;
  /* one 60 Hz frame's worth of new samples on every series */
  for (int k = 0; k < (int) (RATE / 60) + 1; k++, b->next++)
    for (int c = 0; c < N_CHARTS; c++)
      for (int s = 0; s < 3; s++)
        rs_strip_chart_append (b->charts[c], s, b->next / RATE, sin (b->next / RATE * (s + 1)));
  rs_time_axis_set_latest (b->axis, b->next / RATE);
  return G_SOURCE_CONTINUE;
}

static void
on_before_paint (GdkFrameClock *clock, Bench *b)
{
  b->start = g_get_monotonic_time ();
  clock_gettime (CLOCK_PROCESS_CPUTIME_ID, &b->cpu_start);
}

static void
on_after_paint (GdkFrameClock *clock, Bench *b)
{
  if (!b->start || b->n >= N_FRAMES)
    return;
  struct timespec now;
  clock_gettime (CLOCK_PROCESS_CPUTIME_ID, &now);
  b->cpu_ms[b->n]
      = (now.tv_sec - b->cpu_start.tv_sec) * 1e3 + (now.tv_nsec - b->cpu_start.tv_nsec) / 1e6;
  b->chart_ms[b->n] = 0;
  for (int c = 0; c < N_CHARTS; c++)
    {
      b->visits += rs_strip_chart_get_last_visits (b->charts[c]);
      b->columns += rs_strip_chart_get_last_columns (b->charts[c]);
      b->chart_ms[b->n] += rs_strip_chart_get_last_snapshot_ns (b->charts[c]) / 1e6;
    }
  b->ms[b->n++] = (g_get_monotonic_time () - b->start) / 1000.0;
  b->start = 0;
}

static int
cmp_double (const void *a, const void *b)
{
  double x = *(const double *) a, y = *(const double *) b;
  return x < y ? -1 : x > y;
}

/* n full renders of node into the window, each timed in ms, sorted. */
static void
time_renders (GskRenderer *renderer, GskRenderNode *node, double *ms, int n)
{
  for (int f = 0; f < n; f++)
    {
      gint64 t0 = g_get_monotonic_time ();
      gsk_renderer_render (renderer, node, NULL);
      ms[f] = (g_get_monotonic_time () - t0) / 1000.0;
      g_main_context_iteration (NULL, FALSE);
      /* at the frame clock's pace, as the frames were drawn */
      gint64 rest = t0 + G_USEC_PER_SEC / 60 - g_get_monotonic_time ();
      if (rest > 0)
        g_usleep (rest);
    }
  qsort (ms, n, sizeof *ms, cmp_double);
}

static void
print_ms (const char *what, const double *ms, int n)
{
  printf ("%s ms: p50 %.2f  p90 %.2f  p99 %.2f  max %.2f\n", what, ms[n / 2], ms[(int) (n * 0.9)],
          ms[(int) (n * 0.99)], ms[n - 1]);
}

int
main (int argc, char **argv)
{
  gtk_init ();
  int win_w = 1280, win_h = 900;
  if (g_getenv ("RS_BENCH_POINTS"))
    N_POINTS = atoi (g_getenv ("RS_BENCH_POINTS"));
  if (g_getenv ("RS_BENCH_SIZE"))
    sscanf (g_getenv ("RS_BENCH_SIZE"), "%dx%d", &win_w, &win_h);
  g_autoptr (RsTimeAxis) axis = rs_time_axis_new (N_POINTS / RATE);
  GtkWidget *box = gtk_box_new (GTK_ORIENTATION_VERTICAL, 4);
  RsStripChart *charts[N_CHARTS];
  GRand *rand = g_rand_new_with_seed (1);
  for (int c = 0; c < N_CHARTS; c++)
    {
      charts[c] = RS_STRIP_CHART (rs_strip_chart_new ("chart"));
      rs_strip_chart_set_axis (charts[c], axis);
      rs_strip_chart_set_unit (charts[c], "m/s²", 1);
      for (int s = 0; s < 3; s++)
        rs_strip_chart_add_series (charts[c], (const char *[]){ "x", "y", "z" }[s], s);
      gtk_widget_set_vexpand (GTK_WIDGET (charts[c]), TRUE);
      gtk_box_append (GTK_BOX (box), GTK_WIDGET (charts[c]));
      for (int i = 0; i < N_POINTS; i++)
        for (int s = 0; s < 3; s++)
          rs_strip_chart_append (charts[c], s, i / RATE,
                                 sin (i / RATE * (s + 1)) + 0.1 * g_rand_double (rand));
    }
  GtkWindow *win = ui_test_window (box, win_w, win_h);
  GtkNative *native = gtk_widget_get_native (box);
  printf ("renderer: %s\n", G_OBJECT_TYPE_NAME (gtk_native_get_renderer (native)));

  /* GTK draws the frames; a frame is timed from its before-paint to its
   * after-paint phase: data appended in the tick callback, layout,
   * snapshot, rendering and the buffer swap. */
  Bench b = { .charts = charts,
              .axis = axis,
              .next = N_POINTS,
              .ms = g_new (double, N_FRAMES),
              .cpu_ms = g_new (double, N_FRAMES),
              .chart_ms = g_new (double, N_FRAMES) };
  GdkFrameClock *clock = gtk_widget_get_frame_clock (box);
  g_signal_connect (clock, "before-paint", G_CALLBACK (on_before_paint), &b);
  g_signal_connect (clock, "after-paint", G_CALLBACK (on_after_paint), &b);
  guint tick = gtk_widget_add_tick_callback (box, on_tick, &b, NULL);
  while (b.n < N_FRAMES)
    g_main_context_iteration (NULL, TRUE);
  double *ms = b.ms;
  gsize visits = b.visits;
  qsort (ms, N_FRAMES, sizeof *ms, cmp_double);
  qsort (b.cpu_ms, N_FRAMES, sizeof *ms, cmp_double);
  qsort (b.chart_ms, N_FRAMES, sizeof *ms, cmp_double);
  printf ("charts: %d x 3 series x %d points in view, %dx%d window, %d frames\n", N_CHARTS,
          N_POINTS, win_w, win_h, N_FRAMES);
  printf ("entries visited per frame: %.0f; plot columns traced per frame: %.0f of %d\n",
          (double) visits / N_FRAMES, (double) b.columns / N_FRAMES,
          N_CHARTS * (int) ceil (gtk_widget_get_width (GTK_WIDGET (charts[0])) - 68.0));
  int over = 0;
  for (int f = 0; f < N_FRAMES; f++)
    over += ms[f] > 16;
  printf ("frame time (new samples appended, layout, snapshot, render, swap) ms: "
          "p50 %.2f  p90 %.2f  p99 %.2f  max %.2f  (goal p99 <= 16); %d of %d frames over 16 ms\n",
          ms[N_FRAMES / 2], ms[(int) (N_FRAMES * 0.9)], ms[(int) (N_FRAMES * 0.99)],
          ms[N_FRAMES - 1], over, N_FRAMES);
  printf ("process CPU per frame ms (GTK, GL renderer threads, charts; not the X server): "
          "p50 %.2f  p99 %.2f\n",
          b.cpu_ms[N_FRAMES / 2], b.cpu_ms[(int) (N_FRAMES * 0.99)]);
  printf ("the four charts' snapshots alone, CPU ms per frame: p50 %.2f  p99 %.2f\n",
          b.chart_ms[N_FRAMES / 2], b.chart_ms[(int) (N_FRAMES * 0.99)]);

  /* the references: the renderer alone, whole window, no new data */
  gtk_widget_remove_tick_callback (box, tick);
  g_signal_handlers_disconnect_by_data (clock, &b);
  g_autoptr (GdkPaintable) paintable = gtk_widget_paintable_new (GTK_WIDGET (win));
  GtkSnapshot *snap = gtk_snapshot_new ();
  gdk_paintable_snapshot (paintable, snap, win_w, win_h);
  g_autoptr (GskRenderNode) scene = gtk_snapshot_free_to_node (snap);
  GskRenderer *renderer = gtk_native_get_renderer (native);
  time_renders (renderer, scene, ms, N_FRAMES);
  print_ms ("reference: the same picture rendered again, nothing new", ms, N_FRAMES);
  GdkRGBA bg = { 0.965f, 0.961f, 0.957f, 1 };
  g_autoptr (GskRenderNode) empty
      = gsk_color_node_new (&bg, &GRAPHENE_RECT_INIT (0, 0, win_w, win_h));
  time_renders (renderer, empty, ms, N_FRAMES);
  print_ms ("reference: an empty window of the same size", ms, N_FRAMES);

  double load[3] = { 0 };
  FILE *la = fopen ("/proc/loadavg", "r");
  if (la)
    {
      if (fscanf (la, "%lf %lf %lf", &load[0], &load[1], &load[2]) != 3)
        load[0] = -1;
      fclose (la);
    }
  printf ("machine load average while measuring: %.2f (on %d cores)\n", load[0],
          (int) g_get_num_processors ());
  g_free (ms);
  g_free (b.cpu_ms);
  g_free (b.chart_ms);
  g_rand_free (rand);
  gtk_window_destroy (win);
  return 0;
}
