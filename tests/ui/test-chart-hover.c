/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The strip chart reads the time under the pointer only once the pointer
 * moves over it: a chart that appears under a pointer at rest (under Xvfb
 * the pointer rests at the screen's centre, over the Live page's
 * Magnetometer chart) draws no time beside its title. The pointer is moved
 * with the X server's own warp, so GTK sees real motion events. */
#include <X11/Xlib.h>
#include <gdk/x11/gdkx.h>
#include <math.h>

#include "rs-strip-chart.h"
#include "ui-test-util.h"

static Display *
xdisplay (void)
{
  GdkDisplay *d = gdk_display_get_default ();
  return GDK_IS_X11_DISPLAY (d) ? gdk_x11_display_get_xdisplay (d) : NULL;
}

/* The pointer to (x, y) of the screen, as a user would move it. */
static void
warp_root (int x, int y)
{
  Display *x11 = xdisplay ();
  XWarpPointer (x11, None, DefaultRootWindow (x11), 0, 0, 0, 0, x, y);
  XSync (x11, False);
}

/* Where the pointer is in the widget's coordinates. */
static graphene_point_t
pointer_in (GtkWidget *w)
{
  Display *x11 = xdisplay ();
  GtkNative *native = gtk_widget_get_native (w);
  Window xid = gdk_x11_surface_get_xid (gtk_native_get_surface (native));
  Window root, child;
  int rx, ry, wx, wy;
  unsigned mask;
  XQueryPointer (x11, xid, &root, &child, &rx, &ry, &wx, &wy, &mask);
  double sx, sy; /* the surface's origin inside the native widget (its shadow) */
  gtk_native_get_surface_transform (native, &sx, &sy);
  graphene_point_t in_native = GRAPHENE_POINT_INIT ((float) (wx - sx), (float) (wy - sy)), out;
  g_assert_true (gtk_widget_compute_point (GTK_WIDGET (native), w, &in_native, &out));
  return out;
}

static gboolean
wait_hover (RsStripChart *c, gboolean want, guint ms)
{
  gint64 end = g_get_monotonic_time () + (gint64) ms * 1000;
  while (g_get_monotonic_time () < end)
    {
      if ((!isnan (rs_strip_chart_get_hover_time (c))) == want)
        return TRUE;
      ui_test_wait (20);
    }
  return (!isnan (rs_strip_chart_get_hover_time (c))) == want;
}

static void
test_rest_then_move (void)
{
  if (!xdisplay ())
    {
      g_test_skip ("not on X11: the pointer cannot be moved from here");
      return;
    }
  /* the pointer has not moved since the X server started: it rests at the
   * screen's centre (800, 600), over the window's chart (tests/ui/test-sim.sh
   * checks the same for the real program's Live page) */
  GtkWidget *w = rs_strip_chart_new ("Magnetometer");
  RsStripChart *c = RS_STRIP_CHART (w);
  rs_strip_chart_add_series (c, "x", 0);
  GtkWindow *win = ui_test_window (w, 1000, 700);
  gtk_widget_set_margin_top (w, 4); /* a layout change under the resting pointer */
  ui_test_wait_drawn (w);
  /* not a wait for something: time for a stray crossing event, which must
   * not come, to arrive */
  ui_test_wait (300);
  graphene_rect_t plot;
  rs_strip_chart_get_plot_area (c, &plot);
  graphene_point_t p = pointer_in (w);
  g_test_message ("pointer at %.0f, %.0f of the chart; plot %.0f..%.0f x %.0f..%.0f", p.x, p.y,
                  plot.origin.x, plot.origin.x + plot.size.width, plot.origin.y,
                  plot.origin.y + plot.size.height);
  g_assert_true (graphene_rect_contains_point (&plot, &p)); /* else the test proves nothing */
  g_assert_true (isnan (rs_strip_chart_get_hover_time (c)));
  g_autoptr (GdkTexture) rest = ui_test_screenshot (w, "chart-pointer-at-rest");

  /* a real move over the plot reads the time under the pointer... */
  warp_root (830, 610);
  g_assert_true (wait_hover (c, TRUE, 3000));
  double t = rs_strip_chart_get_hover_time (c), t0, t1;
  rs_time_axis_get_range (rs_strip_chart_get_axis (c), &t0, &t1);
  g_test_message ("reads %.2f s of %.2f..%.2f s", t, t0, t1);
  g_assert_cmpfloat (t, >, t0);
  g_assert_cmpfloat (t, <, t1);
  g_autoptr (GdkTexture) moved = ui_test_screenshot (w, "chart-pointer-moved");
  /* ...and leaving the window reads the newest values again */
  warp_root (1500, 1100);
  g_assert_true (wait_hover (c, FALSE, 3000));
  gtk_window_destroy (win);
}

int
main (int argc, char **argv)
{
  gtk_test_init (&argc, &argv, NULL);
  g_test_add_func ("/strip-chart/hover/rest-then-move", test_rest_then_move);
  return g_test_run ();
}
