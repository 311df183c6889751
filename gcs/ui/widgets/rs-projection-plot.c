/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-projection-plot.h"

#include <math.h>

#include "rs-time-axis.h" /* rs_nice_step */
#include "rs-render.h"
#include "rs-palette.h"

#define MARGIN 26.0

struct _RsProjectionPlot {
  GtkWidget parent_instance;
  RsPlane plane;
  char *unit;
  GArray *set[2]; /* float pairs in the plane */
  double reference;
  PangoLayout *layout;
};

G_DEFINE_FINAL_TYPE (RsProjectionPlot, rs_projection_plot, GTK_TYPE_WIDGET)

static const char *plane_axes[3][2] = { { "x", "y" }, { "y", "z" }, { "x", "z" } };
static const int plane_idx[3][2] = { { 0, 1 }, { 1, 2 }, { 0, 2 } };

/* the plot's square inside the widget */
static void
plot_area (RsProjectionPlot *self, graphene_rect_t *out)
{
  double w = gtk_widget_get_width (GTK_WIDGET (self)),
         h = gtk_widget_get_height (GTK_WIDGET (self));
  double side = MAX (10, MIN (w, h) - 2 * MARGIN);
  graphene_rect_init (out, (float) ((w - side) / 2), (float) MARGIN, (float) side, (float) side);
}

/* raw readings (set 0) and calibrated (1) */
static void
set_colour (RsProjectionPlot *self, guint set, GdkRGBA *out)
{
  RsPalette pal;
  rs_palette_for_widget (GTK_WIDGET (self), &pal);
  *out = set == 0 ? pal.series[3] : pal.series[2];
}

static void
rs_projection_plot_snapshot (GtkWidget *widget, GtkSnapshot *snapshot)
{
  RsProjectionPlot *self = RS_PROJECTION_PLOT (widget);
  RsPalette pal;
  rs_palette_for_widget (widget, &pal);
  graphene_rect_t r;
  plot_area (self, &r);

  /* symmetric range about 0 holding every point and the reference */
  double ext = self->reference > 0 ? self->reference : 0;
  for (int s = 0; s < 2; s++)
    for (guint i = 0; i < self->set[s]->len; i++)
      ext = MAX (ext, fabs (g_array_index (self->set[s], float, i)));
  if (!(ext > 0))
    ext = 1;
  double step = rs_nice_step (2 * ext * 1.1, 4, FALSE);
  ext = ceil (ext * 1.05 / step) * step;
  double k = r.size.width / (2 * ext);
  double cx = r.origin.x + r.size.width / 2, cy = r.origin.y + r.size.height / 2;

  gtk_snapshot_append_color (snapshot, &pal.plot_bg, &r);
  cairo_t *cr = gtk_snapshot_append_cairo (snapshot, &r);
  cairo_set_line_width (cr, 1);
  gdk_cairo_set_source_rgba (cr, &pal.grid);
  for (double v = -ext; v <= ext + step * 1e-6; v += step)
    {
      cairo_move_to (cr, cx + v * k, r.origin.y);
      cairo_line_to (cr, cx + v * k, r.origin.y + r.size.height);
      cairo_move_to (cr, r.origin.x, cy - v * k);
      cairo_line_to (cr, r.origin.x + r.size.width, cy - v * k);
    }
  cairo_stroke (cr);
  if (self->reference > 0)
    {
      cairo_arc (cr, cx, cy, self->reference * k, 0, 2 * G_PI);
      gdk_cairo_set_source_rgba (cr, &pal.fg_dim);
      cairo_set_dash (cr, (double[]){ 4, 3 }, 2, 0);
      cairo_stroke (cr);
      cairo_set_dash (cr, NULL, 0, 0);
    }
  for (int s = 0; s < 2; s++)
    {
      GdkRGBA c;
      set_colour (self, s, &c);
      gdk_cairo_set_source_rgba (cr, &c);
      for (guint i = 0; i + 1 < self->set[s]->len; i += 2)
        {
          double a = g_array_index (self->set[s], float, i),
                 b = g_array_index (self->set[s], float, i + 1);
          cairo_rectangle (cr, cx + a * k - 1.5, cy - b * k - 1.5, 3, 3);
        }
      cairo_fill (cr);
    }
  cairo_destroy (cr);

  char buf[64];
  g_snprintf (buf, sizeof buf, "%s (%s)", plane_axes[self->plane][0], self->unit);
  rs_snapshot_text (snapshot, self->layout, buf, r.origin.x + r.size.width,
                    r.origin.y + r.size.height + 10, 1, &pal.fg_dim);
  g_snprintf (buf, sizeof buf, "%g", -ext);
  rs_snapshot_text (snapshot, self->layout, buf, r.origin.x, r.origin.y + r.size.height + 10, 0,
                    &pal.fg_dim);
  g_snprintf (buf, sizeof buf, "%s–%s plane", plane_axes[self->plane][0],
              plane_axes[self->plane][1]);
  rs_snapshot_text (snapshot, self->layout, buf, r.origin.x, MARGIN / 2, 0, &pal.fg);
  /* legend: which colour is which */
  {
    GdkRGBA c0, c1;
    set_colour (self, 0, &c0);
    set_colour (self, 1, &c1);
    float ly = r.origin.y + r.size.height + 10;
    float lx = r.origin.x + r.size.width / 2 - 70;
    gtk_snapshot_append_color (snapshot, &c0, &GRAPHENE_RECT_INIT (lx, ly - 3, 6, 6));
    rs_snapshot_text (snapshot, self->layout, "raw", lx + 9, ly, 0, &pal.fg_dim);
    gtk_snapshot_append_color (snapshot, &c1, &GRAPHENE_RECT_INIT (lx + 48, ly - 3, 6, 6));
    rs_snapshot_text (snapshot, self->layout, "calibrated", lx + 57, ly, 0, &pal.fg_dim);
  }
  g_snprintf (buf, sizeof buf, "%s ↑ %g", plane_axes[self->plane][1], ext);
  rs_snapshot_text (snapshot, self->layout, buf, r.origin.x + r.size.width, MARGIN / 2, 1,
                    &pal.fg_dim);
}

static void
rs_projection_plot_measure (GtkWidget *w, GtkOrientation o, int for_size, int *min, int *nat,
                            int *min_base, int *nat_base)
{
  *min = 160;
  *nat = 260;
}

static void
rs_projection_plot_finalize (GObject *obj)
{
  RsProjectionPlot *self = RS_PROJECTION_PLOT (obj);
  g_array_unref (self->set[0]);
  g_array_unref (self->set[1]);
  g_free (self->unit);
  g_clear_object (&self->layout);
  G_OBJECT_CLASS (rs_projection_plot_parent_class)->finalize (obj);
}

static void
rs_projection_plot_class_init (RsProjectionPlotClass *klass)
{
  G_OBJECT_CLASS (klass)->finalize = rs_projection_plot_finalize;
  GTK_WIDGET_CLASS (klass)->snapshot = rs_projection_plot_snapshot;
  GTK_WIDGET_CLASS (klass)->measure = rs_projection_plot_measure;
  gtk_widget_class_set_css_name (GTK_WIDGET_CLASS (klass), "rs-projection-plot");
}

static void
rs_projection_plot_init (RsProjectionPlot *self)
{
  self->set[0] = g_array_new (FALSE, FALSE, sizeof (float));
  self->set[1] = g_array_new (FALSE, FALSE, sizeof (float));
  self->unit = g_strdup ("µT");
  self->layout = gtk_widget_create_pango_layout (GTK_WIDGET (self), NULL);
}

GtkWidget *
rs_projection_plot_new (RsPlane plane)
{
  RsProjectionPlot *self = g_object_new (RS_TYPE_PROJECTION_PLOT, NULL);
  self->plane = plane;
  return GTK_WIDGET (self);
}

void
rs_projection_plot_set_points (RsProjectionPlot *self, guint set, guint n,
                               const double (*points)[3])
{
  g_return_if_fail (RS_IS_PROJECTION_PLOT (self) && set < 2);
  GArray *a = self->set[set];
  g_array_set_size (a, 0);
  const int *ix = plane_idx[self->plane];
  for (guint i = 0; i < n; i++)
    {
      float xy[2] = { (float) points[i][ix[0]], (float) points[i][ix[1]] };
      g_array_append_vals (a, xy, 2);
    }
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

void
rs_projection_plot_set_reference (RsProjectionPlot *self, double radius)
{
  self->reference = radius;
  gtk_widget_queue_draw (GTK_WIDGET (self));
}
