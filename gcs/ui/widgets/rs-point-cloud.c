/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-point-cloud.h"

#include <math.h>
#include <stdlib.h>

#include "rs-palette.h"

struct _RsPointCloud {
  GtkWidget parent_instance;
  GArray *points; /* floats, three a reading */
  double centre[3], radius;
  guint n_regions;
  float (*regions)[3];
  gboolean *covered;
  double az, el, drag_az, drag_el;
};

G_DEFINE_FINAL_TYPE (RsPointCloud, rs_point_cloud, GTK_TYPE_WIDGET)

static void rs_point_cloud_set_view (RsPointCloud *self, double azimuth, double elevation);

/* body frame (x forward, y right, z down) to screen: turn by azimuth about
 * z, tilt by elevation, then x right-ish, z down the screen */
static void
to_view (RsPointCloud *self, const double p[3], double *sx, double *sy, double *depth)
{
  double ca = cos (self->az), sa = sin (self->az), ce = cos (self->el), se = sin (self->el);
  double x = ca * p[0] - sa * p[1], y = sa * p[0] + ca * p[1], z = p[2];
  /* screen right = y, screen down = z tilted towards the viewer by el */
  *sx = y;
  *sy = ce * z - se * x;
  *depth = ce * x + se * z; /* larger: farther */
}

static void
rs_point_cloud_snapshot (GtkWidget *widget, GtkSnapshot *snapshot)
{
  RsPointCloud *self = RS_POINT_CLOUD (widget);
  RsPalette pal;
  rs_palette_for_widget (widget, &pal);
  double w = gtk_widget_get_width (widget), h = gtk_widget_get_height (widget);
  cairo_t *cr
      = gtk_snapshot_append_cairo (snapshot, &GRAPHENE_RECT_INIT (0, 0, (float) w, (float) h));
  gdk_cairo_set_source_rgba (cr, &pal.plot_bg);
  cairo_paint (cr);

  /* scale: the sphere (or the points' extent) fills 80 % of the view */
  double extent = self->radius;
  if (!(extent > 0))
    for (guint i = 0; i + 3 <= self->points->len; i += 3)
      {
        float *p = &g_array_index (self->points, float, i);
        extent = MAX (extent, sqrt (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]));
      }
  if (!(extent > 0))
    extent = 1;
  double k = 0.4 * MIN (w, h) / extent, cx = w / 2, cy = h / 2;

  /* sphere outline and the coverage regions, far side dim; before there
   * is a sphere the regions sit at the cloud's extent */
  double sphere_r = self->radius > 0 ? self->radius : extent;
  if (self->radius > 0)
    {
      cairo_arc (cr, cx, cy, self->radius * k, 0, 2 * G_PI);
      gdk_cairo_set_source_rgba (cr, &pal.grid);
      cairo_set_line_width (cr, 1.5);
      cairo_stroke (cr);
    }
  if (self->n_regions)
    {
      double dot = MAX (2.5, sphere_r * k * 0.07);
      for (int pass = 0; pass < 2; pass++)
        for (guint i = 0; i < self->n_regions; i++)
          {
            double d[3] = { self->regions[i][0] * sphere_r, self->regions[i][1] * sphere_r,
                            self->regions[i][2] * sphere_r };
            double sx, sy, depth;
            to_view (self, d, &sx, &sy, &depth);
            gboolean near = depth < 0;
            if (near != (pass == 1))
              continue;
            GdkRGBA c = self->covered[i] ? pal.ok : pal.fg_dim;
            c.alpha = near ? (self->covered[i] ? 0.85f : 0.35f) : 0.15f;
            cairo_arc (cr, cx + sx * k, cy + sy * k, dot, 0, 2 * G_PI);
            gdk_cairo_set_source_rgba (cr, &c);
            cairo_fill (cr);
          }
    }

  /* the samples, relative to the sphere's centre */
  GdkRGBA pc = pal.series[2];
  pc.alpha = 0.8f;
  gdk_cairo_set_source_rgba (cr, &pc);
  for (guint i = 0; i + 3 <= self->points->len; i += 3)
    {
      float *p = &g_array_index (self->points, float, i);
      double d[3] = { p[0] - self->centre[0], p[1] - self->centre[1], p[2] - self->centre[2] };
      double sx, sy, depth;
      to_view (self, d, &sx, &sy, &depth);
      cairo_rectangle (cr, cx + sx * k - 1.5, cy + sy * k - 1.5, 3, 3);
    }
  cairo_fill (cr);

  /* axes legend in the corner */
  static const char *names[3] = { "x", "y", "z" };
  double ax0 = 36, ay0 = h - 36;
  for (int a = 0; a < 3; a++)
    {
      double e[3] = { 0, 0, 0 }, sx, sy, depth;
      e[a] = 1;
      to_view (self, e, &sx, &sy, &depth);
      cairo_move_to (cr, ax0, ay0);
      cairo_line_to (cr, ax0 + sx * 24, ay0 + sy * 24);
      gdk_cairo_set_source_rgba (cr, &pal.series[a]);
      cairo_set_line_width (cr, 2);
      cairo_stroke (cr);
      cairo_move_to (cr, ax0 + sx * 30 - 3, ay0 + sy * 30 + 4);
      cairo_show_text (cr, names[a]);
    }
  cairo_destroy (cr);
}

static void
on_drag_begin (GtkGestureDrag *g, double x, double y, RsPointCloud *self)
{
  self->drag_az = self->az;
  self->drag_el = self->el;
}

static void
on_drag_update (GtkGestureDrag *g, double dx, double dy, RsPointCloud *self)
{
  rs_point_cloud_set_view (self, self->drag_az - dx * 0.01, self->drag_el + dy * 0.01);
}

static void
rs_point_cloud_measure (GtkWidget *w, GtkOrientation o, int for_size, int *min, int *nat,
                        int *min_base, int *nat_base)
{
  *min = 200;
  *nat = 360;
}

static void
rs_point_cloud_finalize (GObject *obj)
{
  RsPointCloud *self = RS_POINT_CLOUD (obj);
  g_array_unref (self->points);
  g_free (self->regions);
  g_free (self->covered);
  G_OBJECT_CLASS (rs_point_cloud_parent_class)->finalize (obj);
}

static void
rs_point_cloud_class_init (RsPointCloudClass *klass)
{
  G_OBJECT_CLASS (klass)->finalize = rs_point_cloud_finalize;
  GTK_WIDGET_CLASS (klass)->snapshot = rs_point_cloud_snapshot;
  GTK_WIDGET_CLASS (klass)->measure = rs_point_cloud_measure;
  gtk_widget_class_set_css_name (GTK_WIDGET_CLASS (klass), "rs-point-cloud");
}

static void
rs_point_cloud_init (RsPointCloud *self)
{
  self->points = g_array_new (FALSE, FALSE, sizeof (float));
  self->az = 0.6;
  self->el = 0.45;
  GtkGesture *drag = gtk_gesture_drag_new ();
  g_signal_connect (drag, "drag-begin", G_CALLBACK (on_drag_begin), self);
  g_signal_connect (drag, "drag-update", G_CALLBACK (on_drag_update), self);
  gtk_widget_add_controller (GTK_WIDGET (self), GTK_EVENT_CONTROLLER (drag));
  gtk_accessible_update_property (GTK_ACCESSIBLE (self), GTK_ACCESSIBLE_PROPERTY_LABEL,
                                  "Magnetometer samples and coverage", -1);
}

GtkWidget *
rs_point_cloud_new (void)
{
  return g_object_new (RS_TYPE_POINT_CLOUD, NULL);
}

void
rs_point_cloud_clear (RsPointCloud *self)
{
  g_array_set_size (self->points, 0);
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

void
rs_point_cloud_add (RsPointCloud *self, const double p[3])
{
  g_return_if_fail (RS_IS_POINT_CLOUD (self));
  float f[3] = { (float) p[0], (float) p[1], (float) p[2] };
  g_array_append_vals (self->points, f, 3);
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

void
rs_point_cloud_set_sphere (RsPointCloud *self, const double centre[3], double radius)
{
  for (int i = 0; i < 3; i++)
    self->centre[i] = centre[i];
  self->radius = radius;
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

void
rs_point_cloud_set_coverage (RsPointCloud *self, guint n, const double (*centres)[3],
                             const gboolean *covered)
{
  g_return_if_fail (RS_IS_POINT_CLOUD (self));
  if (n != self->n_regions)
    {
      g_free (self->regions);
      g_free (self->covered);
      self->regions = g_malloc_n (n, sizeof *self->regions);
      self->covered = g_new (gboolean, n);
      self->n_regions = n;
    }
  for (guint i = 0; i < n; i++)
    {
      for (int j = 0; j < 3; j++)
        self->regions[i][j] = (float) centres[i][j];
      self->covered[i] = covered[i];
    }
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

static void
rs_point_cloud_set_view (RsPointCloud *self, double azimuth, double elevation)
{
  self->az = azimuth;
  self->el = CLAMP (elevation, -G_PI / 2, G_PI / 2);
  gtk_widget_queue_draw (GTK_WIDGET (self));
}
