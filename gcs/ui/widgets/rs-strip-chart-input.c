/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The strip chart's input: the wheel zooms time about the pointer,
 * shift+wheel (or a horizontal wheel) and dragging pan, ctrl+wheel zooms
 * the values, a double click goes back to following with autoscale, a
 * click on a legend entry hides or shows that series; the pointer moved
 * over the plot reads its time and values in the title row.
 */
#include <math.h>

#include "rs-strip-chart-private.h"

static gboolean
on_scroll (GtkEventControllerScroll *ctl, double dx, double dy, RsStripChart *self)
{
  GdkModifierType mods = gtk_event_controller_get_current_event_state (GTK_EVENT_CONTROLLER (ctl));
  double t0, t1;
  rs_time_axis_get_range (self->axis, &t0, &t1);
  double anchor = isnan (self->hover_x) ? t1 : rs_strip_chart_x_to_time (self, self->hover_x);
  if (mods & GDK_CONTROL_MASK)
    {
      double f = pow (1.2, dy);
      double mid = 0.5 * (self->y_lo + self->y_hi), half = 0.5 * (self->y_hi - self->y_lo) * f;
      rs_strip_chart_set_y_range (self, mid - half, mid + half);
      return TRUE;
    }
  if (mods & GDK_SHIFT_MASK)
    {
      rs_time_axis_pan (self->axis, 0.1 * (dy + dx) * (t1 - t0));
      return TRUE;
    }
  if (dx != 0)
    rs_time_axis_pan (self->axis, 0.1 * dx * (t1 - t0));
  if (dy != 0)
    rs_time_axis_zoom (self->axis, pow (1.25, dy), anchor);
  return TRUE;
}

static void
on_motion (GtkEventControllerMotion *ctl, double x, double y, RsStripChart *self)
{
  /* After a layout change GTK repeats the pointer's place with a motion of
   * its own, without a time (GDK_CURRENT_TIME): a window that opens, or a
   * chart laid out, under a pointer at rest has not been pointed at (it
   * drew a stray time beside the title of whichever chart was there) */
  GdkEvent *ev = gtk_event_controller_get_current_event (GTK_EVENT_CONTROLLER (ctl));
  if (isnan (self->hover_x) && (!ev || gdk_event_get_time (ev) == GDK_CURRENT_TIME))
    return;
  self->hover_x = x;
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

static void
on_leave (GtkEventControllerMotion *ctl, RsStripChart *self)
{
  self->hover_x = NAN;
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

static void
on_drag_begin (GtkGestureDrag *g, double x, double y, RsStripChart *self)
{
  self->drag_end0 = rs_time_axis_get_end (self->axis);
  self->drag_span0 = rs_time_axis_get_span (self->axis);
  self->drag_ylo0 = self->y_lo;
  self->drag_yhi0 = self->y_hi;
}

static void
on_drag_update (GtkGestureDrag *g, double ox, double oy, RsStripChart *self)
{
  graphene_rect_t r;
  rs_strip_chart_plot_rect (self, &r);
  if (fabs (ox) >= 2)
    rs_time_axis_set_view (self->axis, self->drag_end0 - ox / r.size.width * self->drag_span0,
                           self->drag_span0);
  if (!self->y_auto && fabs (oy) >= 2)
    {
      double dy = oy / r.size.height * (self->drag_yhi0 - self->drag_ylo0);
      self->y_lo = self->drag_ylo0 + dy;
      self->y_hi = self->drag_yhi0 + dy;
      gtk_widget_queue_draw (GTK_WIDGET (self));
    }
}

static void
on_pressed (GtkGestureClick *g, int n_press, double x, double y, RsStripChart *self)
{
  if (n_press == 2)
    {
      self->y_auto = TRUE;
      rs_time_axis_set_follow (self->axis, TRUE);
      gtk_widget_queue_draw (GTK_WIDGET (self));
    }
  else if (n_press == 1)
    {
      /* a click on a legend entry shows or hides that series */
      if (y > RS_STRIP_CHART_MARGIN_TOP)
        return;
      for (guint i = 0; i < self->series->len; i++)
        {
          RsStripSeries *s = g_ptr_array_index (self->series, i);
          if (x >= s->legend_x0 && x <= s->legend_x1)
            rs_strip_chart_set_series_visible (self, i, !s->visible);
        }
    }
}

double
rs_strip_chart_get_hover_time (RsStripChart *self)
{
  g_return_val_if_fail (RS_IS_STRIP_CHART (self), NAN);
  if (isnan (self->hover_x) || self->hover_x < RS_STRIP_CHART_MARGIN_LEFT)
    return NAN;
  return rs_strip_chart_x_to_time (self, self->hover_x);
}

void
rs_strip_chart_add_controllers (RsStripChart *self)
{
  GtkWidget *w = GTK_WIDGET (self);
  GtkEventController *scroll
      = gtk_event_controller_scroll_new (GTK_EVENT_CONTROLLER_SCROLL_BOTH_AXES);
  g_signal_connect (scroll, "scroll", G_CALLBACK (on_scroll), self);
  gtk_widget_add_controller (w, scroll);
  GtkEventController *motion = gtk_event_controller_motion_new ();
  g_signal_connect (motion, "motion", G_CALLBACK (on_motion), self);
  g_signal_connect (motion, "leave", G_CALLBACK (on_leave), self);
  gtk_widget_add_controller (w, motion);
  GtkGesture *drag = gtk_gesture_drag_new ();
  g_signal_connect (drag, "drag-begin", G_CALLBACK (on_drag_begin), self);
  g_signal_connect (drag, "drag-update", G_CALLBACK (on_drag_update), self);
  gtk_widget_add_controller (w, GTK_EVENT_CONTROLLER (drag));
  GtkGesture *click = gtk_gesture_click_new ();
  g_signal_connect (click, "pressed", G_CALLBACK (on_pressed), self);
  gtk_widget_add_controller (w, GTK_EVENT_CONTROLLER (click));
  gtk_widget_set_focusable (w, TRUE);
}
