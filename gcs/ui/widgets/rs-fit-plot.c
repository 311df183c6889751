/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-fit-plot.h"

#include <math.h>

#include "rs-time-axis.h" /* rs_nice_step */
#include "rs-render.h"
#include "rs-palette.h"

#define MARGIN_LEFT 62.0
#define MARGIN_RIGHT 14.0
#define MARGIN_TOP 10.0
#define MARGIN_BOTTOM 38.0
#define CURVE_STEPS 240

struct _RsFitPlot {
  GtkWidget parent_instance;
  const rs_af_fit *fit;
  PangoLayout *layout;
};

G_DEFINE_FINAL_TYPE (RsFitPlot, rs_fit_plot, GTK_TYPE_WIDGET)

void
rs_fit_plot_get_area (RsFitPlot *self, graphene_rect_t *out)
{
  double w = gtk_widget_get_width (GTK_WIDGET (self)),
         h = gtk_widget_get_height (GTK_WIDGET (self));
  graphene_rect_init (out, MARGIN_LEFT, MARGIN_TOP,
                      (float) MAX (10, w - MARGIN_LEFT - MARGIN_RIGHT),
                      (float) MAX (10, h - MARGIN_TOP - MARGIN_BOTTOM));
}

void
rs_fit_plot_get_colours (RsFitPlot *self, GdkRGBA *points, GdkRGBA *curve)
{
  RsPalette pal;
  rs_palette_for_widget (GTK_WIDGET (self), &pal);
  if (points)
    *points = pal.series[2];
  if (curve)
    *curve = pal.series[0];
}

/* The range of v[0..n) and of the curve over it, padded by 5 %. */
static void
ranges (const rs_af_fit *f, double *x0, double *x1, double *y0, double *y1)
{
  *x0 = *y0 = INFINITY;
  *x1 = *y1 = -INFINITY;
  for (size_t i = 0; i < f->npoints; i++)
    {
      *x0 = MIN (*x0, f->x[i]);
      *x1 = MAX (*x1, f->x[i]);
      *y0 = MIN (*y0, f->y[i]);
      *y1 = MAX (*y1, f->y[i]);
    }
  if (f->curve != RS_AF_CURVE_NONE)
    for (int k = 0; k <= CURVE_STEPS; k++)
      {
        double y = rs_af_fit_eval (f, *x0 + (*x1 - *x0) * k / CURVE_STEPS);
        if (isfinite (y))
          {
            *y0 = MIN (*y0, y);
            *y1 = MAX (*y1, y);
          }
      }
  if (!(*x1 > *x0))
    *x0 -= 0.5, *x1 += 0.5;
  if (!(*y1 > *y0))
    *y0 -= 0.5, *y1 += 0.5;
  double px = 0.05 * (*x1 - *x0), py = 0.05 * (*y1 - *y0);
  *x0 -= px, *x1 += px, *y0 -= py, *y1 += py;
}

static void
rs_fit_plot_snapshot (GtkWidget *widget, GtkSnapshot *snapshot)
{
  RsFitPlot *self = RS_FIT_PLOT (widget);
  RsPalette pal;
  rs_palette_for_widget (widget, &pal);
  graphene_rect_t r;
  rs_fit_plot_get_area (self, &r);
  gtk_snapshot_append_color (snapshot, &pal.plot_bg, &r);
  const rs_af_fit *f = self->fit;
  if (!f || !f->npoints || !f->x || !f->y)
    {
      rs_snapshot_text (snapshot, self->layout, "No fit", r.origin.x + r.size.width / 2,
                        r.origin.y + r.size.height / 2, 0.5, &pal.fg_dim);
      return;
    }
  double x0, x1, y0, y1;
  ranges (f, &x0, &x1, &y0, &y1);
  double kx = r.size.width / (x1 - x0), ky = r.size.height / (y1 - y0);
#define PX(v) (r.origin.x + ((v) -x0) * kx)
#define PY(v) (r.origin.y + r.size.height - ((v) -y0) * ky)
  char buf[48];
  /* grid and ticks */
  double xs = rs_nice_step (x1 - x0, MAX (2, (guint) (r.size.width / 80)), FALSE);
  for (double x = ceil (x0 / xs) * xs; x <= x1; x += xs)
    {
      gtk_snapshot_append_color (
          snapshot, &pal.grid, &GRAPHENE_RECT_INIT ((float) PX (x), r.origin.y, 1, r.size.height));
      g_snprintf (buf, sizeof buf, "%g", fabs (x) < xs * 1e-6 ? 0 : x);
      rs_snapshot_text (snapshot, self->layout, buf, PX (x), r.origin.y + r.size.height + 9, 0.5,
                        &pal.fg_dim);
    }
  double ys = rs_nice_step (y1 - y0, MAX (3, (guint) (r.size.height / 28)), FALSE);
  for (double y = ceil (y0 / ys) * ys; y <= y1; y += ys)
    {
      gtk_snapshot_append_color (snapshot, &pal.grid,
                                 &GRAPHENE_RECT_INIT (r.origin.x, (float) PY (y), r.size.width, 1));
      g_snprintf (buf, sizeof buf, "%.4g", fabs (y) < ys * 1e-6 ? 0 : y);
      rs_snapshot_text (snapshot, self->layout, buf, r.origin.x - 4, PY (y), 1.0, &pal.fg_dim);
    }
  if (f->x_label)
    rs_snapshot_text (snapshot, self->layout, f->x_label, r.origin.x + r.size.width / 2,
                      r.origin.y + r.size.height + 27, 0.5, &pal.fg);
  if (f->y_label)
    rs_snapshot_text (snapshot, self->layout, f->y_label, r.origin.x + 4, r.origin.y + 8, 0,
                      &pal.fg);

  /* the curve, then the points on top: the data must show even where the
   * fit runs right through them */
  GdkRGBA pc, cc;
  rs_fit_plot_get_colours (self, &pc, &cc);
  cairo_t *cr = gtk_snapshot_append_cairo (snapshot, &r);
  cairo_rectangle (cr, r.origin.x, r.origin.y, r.size.width, r.size.height);
  cairo_clip (cr);
  if (f->curve != RS_AF_CURVE_NONE)
    {
      gboolean pen = FALSE;
      for (int k = 0; k <= CURVE_STEPS; k++)
        {
          double x = x0 + (x1 - x0) * k / CURVE_STEPS, y = rs_af_fit_eval (f, x);
          if (!isfinite (y))
            {
              pen = FALSE;
              continue;
            }
          if (pen)
            cairo_line_to (cr, PX (x), PY (y));
          else
            cairo_move_to (cr, PX (x), PY (y));
          pen = TRUE;
        }
      cairo_set_line_width (cr, 2.0);
      cairo_set_line_join (cr, CAIRO_LINE_JOIN_ROUND);
      gdk_cairo_set_source_rgba (cr, &cc);
      cairo_stroke (cr);
    }
  for (size_t i = 0; i < f->npoints; i++)
    cairo_rectangle (cr, round (PX (f->x[i])) - 2, round (PY (f->y[i])) - 2, 4, 4);
  gdk_cairo_set_source_rgba (cr, &pc);
  cairo_fill (cr);
  cairo_destroy (cr);
#undef PX
#undef PY
}

static void
rs_fit_plot_measure (GtkWidget *w, GtkOrientation o, int for_size, int *min, int *nat,
                     int *min_base, int *nat_base)
{
  if (o == GTK_ORIENTATION_HORIZONTAL)
    *min = 260, *nat = 420;
  else
    *min = 200, *nat = 260;
}

static void
rs_fit_plot_dispose (GObject *obj)
{
  g_clear_object (&RS_FIT_PLOT (obj)->layout);
  G_OBJECT_CLASS (rs_fit_plot_parent_class)->dispose (obj);
}

static void
rs_fit_plot_class_init (RsFitPlotClass *klass)
{
  G_OBJECT_CLASS (klass)->dispose = rs_fit_plot_dispose;
  GtkWidgetClass *wc = GTK_WIDGET_CLASS (klass);
  wc->snapshot = rs_fit_plot_snapshot;
  wc->measure = rs_fit_plot_measure;
  gtk_widget_class_set_css_name (wc, "rs-fit-plot");
}

static void
rs_fit_plot_init (RsFitPlot *self)
{
  self->layout = gtk_widget_create_pango_layout (GTK_WIDGET (self), NULL);
}

GtkWidget *
rs_fit_plot_new (void)
{
  return g_object_new (RS_TYPE_FIT_PLOT, NULL);
}

void
rs_fit_plot_set_fit (RsFitPlot *self, const rs_af_fit *fit)
{
  g_return_if_fail (RS_IS_FIT_PLOT (self));
  self->fit = fit;
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

const rs_af_fit *
rs_fit_plot_get_fit (RsFitPlot *self)
{
  return self->fit;
}
