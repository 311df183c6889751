/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-compass.h"

#include <math.h>
#include <string.h>

#include "rs-palette.h"

struct _RsCompass {
  GtkWidget parent_instance;
  gboolean have;
  double magnetic, true_heading;
  RsCompassFlags flags;
  gboolean true_north;
  double declination_deg;
  /* the read-out and the warning, as the properties say them */
  char text[160];
  const char *warning;
  PangoLayout *layout;
};

G_DEFINE_FINAL_TYPE (RsCompass, rs_compass, GTK_TYPE_WIDGET)

G_DEFINE_FLAGS_TYPE (RsCompassFlags, rs_compass_flags, G_DEFINE_ENUM_VALUE (RS_COMPASS_OK, "ok"),
                     G_DEFINE_ENUM_VALUE (RS_COMPASS_UNCALIBRATED, "uncalibrated"),
                     G_DEFINE_ENUM_VALUE (RS_COMPASS_DISTURBED, "disturbed"),
                     G_DEFINE_ENUM_VALUE (RS_COMPASS_TILTED, "tilted"))

enum { PROP_0, PROP_MAGNETIC, PROP_TRUE_HEADING, PROP_FLAGS, PROP_TEXT, PROP_WARNING, N_PROPS };
static GParamSpec *props[N_PROPS];

static const char *
warning_of (const RsCompass *self)
{
  if (!self->have)
    return NULL;
  /* the most useful action first */
  if (self->flags & RS_COMPASS_UNCALIBRATED)
    return "Not calibrated: run the calibration wizard";
  if (self->flags & RS_COMPASS_DISTURBED)
    return "Field disturbed: move away from metal and magnets";
  if (self->flags & RS_COMPASS_TILTED)
    return "Tilted too far for a heading: level the rig";
  return NULL;
}

static void
format_text (const RsCompass *self, char *buf, gsize len)
{
  gboolean show = self->have && !(self->flags & RS_COMPASS_UNCALIBRATED);
  double mag = fmod (self->magnetic * 180 / G_PI + 360, 360);
  double tru = fmod (self->true_heading * 180 / G_PI + 360, 360);
  if (show && self->true_north)
    g_snprintf (buf, len, "%.1f° true · %.1f° magnetic · declination %+.1f°", tru, mag,
                self->declination_deg);
  else if (show)
    g_snprintf (buf, len, "%.1f° magnetic (no location: set one in Preferences for true north)",
                mag);
  else
    g_strlcpy (buf, self->have ? "no calibrated heading" : "no heading yet", len);
}

/* The read-out and the warning after a change, each notified when it
 * changed. */
static void
update_text (RsCompass *self)
{
  char text[sizeof self->text];
  format_text (self, text, sizeof text);
  if (strcmp (text, self->text) != 0)
    {
      memcpy (self->text, text, sizeof text);
      g_object_notify_by_pspec (G_OBJECT (self), props[PROP_TEXT]);
    }
  const char *warning = warning_of (self);
  if (warning != self->warning)
    {
      self->warning = warning;
      g_object_notify_by_pspec (G_OBJECT (self), props[PROP_WARNING]);
    }
}

static void
text_at (RsCompass *self, GtkSnapshot *s, const char *markup, double x, double y, const GdkRGBA *c)
{
  int w, h;
  pango_layout_set_markup (self->layout, markup, -1);
  pango_layout_get_pixel_size (self->layout, &w, &h);
  gtk_snapshot_save (s);
  gtk_snapshot_translate (s, &GRAPHENE_POINT_INIT ((float) (x - w / 2.0), (float) (y - h / 2.0)));
  gtk_snapshot_append_layout (s, self->layout, c);
  gtk_snapshot_restore (s);
}

static void
rs_compass_snapshot (GtkWidget *widget, GtkSnapshot *snapshot)
{
  RsCompass *self = RS_COMPASS (widget);
  RsPalette pal;
  rs_palette_for_widget (widget, &pal);
  double w = gtk_widget_get_width (widget), h = gtk_widget_get_height (widget);
  double text_h = 44;
  double r = MAX (10, MIN (w, h - text_h) / 2 - 6);
  double cx = w / 2, cy = 4 + r;

  cairo_t *cr
      = gtk_snapshot_append_cairo (snapshot, &GRAPHENE_RECT_INIT (0, 0, (float) w, (float) h));
  cairo_arc (cr, cx, cy, r, 0, 2 * G_PI);
  gdk_cairo_set_source_rgba (cr, &pal.plot_bg);
  cairo_fill_preserve (cr);
  gdk_cairo_set_source_rgba (cr, &pal.fg_dim);
  cairo_set_line_width (cr, 1.5);
  cairo_stroke (cr);
  /* ticks every 10 degrees, longer every 30 */
  for (int d = 0; d < 360; d += 10)
    {
      double a = d * G_PI / 180, len = d % 30 ? 0.06 : 0.12;
      cairo_move_to (cr, cx + sin (a) * r, cy - cos (a) * r);
      cairo_line_to (cr, cx + sin (a) * r * (1 - len), cy - cos (a) * r * (1 - len));
    }
  cairo_set_line_width (cr, 1);
  cairo_stroke (cr);
  gboolean show = self->have && !(self->flags & RS_COMPASS_UNCALIBRATED);
  if (show)
    {
      const GdkRGBA *needle = self->flags ? &pal.warn : &pal.bad;
      /* the true heading as a faint line (when known), the magnetic as the
       * needle */
      double at = self->true_heading;
      if (self->true_north)
        {
          cairo_move_to (cr, cx, cy);
          cairo_line_to (cr, cx + sin (at) * r * 0.8, cy - cos (at) * r * 0.8);
          gdk_cairo_set_source_rgba (cr, &pal.fg_dim);
          cairo_set_line_width (cr, 2);
          cairo_stroke (cr);
        }
      double a = self->magnetic;
      double nx = sin (a), ny = -cos (a), px = -ny, py = nx, L = r * 0.78, W = r * 0.09;
      cairo_move_to (cr, cx + nx * L, cy + ny * L);
      cairo_line_to (cr, cx + px * W, cy + py * W);
      cairo_line_to (cr, cx - nx * L * 0.35, cy - ny * L * 0.35);
      cairo_line_to (cr, cx - px * W, cy - py * W);
      cairo_close_path (cr);
      gdk_cairo_set_source_rgba (cr, needle);
      cairo_fill (cr);
      cairo_arc (cr, cx, cy, W * 0.6, 0, 2 * G_PI);
      gdk_cairo_set_source_rgba (cr, &pal.fg);
      cairo_fill (cr);
    }
  cairo_destroy (cr);

  static const char *cardinal[4] = { "N", "E", "S", "W" };
  for (int k = 0; k < 4; k++)
    {
      double a = k * G_PI / 2;
      char buf[32];
      g_snprintf (buf, sizeof buf, "<b>%s</b>", cardinal[k]);
      text_at (self, snapshot, buf, cx + sin (a) * r * 0.72, cy - cos (a) * r * 0.72,
               k == 0 ? &pal.bad : &pal.fg);
    }

  char buf[200];
  double mag = fmod (self->magnetic * 180 / G_PI + 360, 360);
  double tru = fmod (self->true_heading * 180 / G_PI + 360, 360);
  /* the heading's north said on the same line */
  if (show && self->true_north)
    g_snprintf (buf, sizeof buf, "<b>%.1f°</b> true · %.1f° mag · D %+.1f°", tru, mag,
                self->declination_deg);
  else if (show)
    g_snprintf (buf, sizeof buf, "<b>%.1f°</b> magnetic · no location", mag);
  else
    g_strlcpy (buf, self->text, sizeof buf);
  text_at (self, snapshot, buf, cx, cy + r + 14, &pal.fg);
  const char *warn = self->warning;
  if (warn)
    {
      g_autofree char *esc = g_markup_escape_text (warn, -1);
      text_at (self, snapshot, esc, cx, cy + r + 34, &pal.warn);
    }
}

static void
rs_compass_measure (GtkWidget *w, GtkOrientation o, int for_size, int *min, int *nat, int *min_base,
                    int *nat_base)
{
  *min = o == GTK_ORIENTATION_HORIZONTAL ? 160 : 180;
  *nat = o == GTK_ORIENTATION_HORIZONTAL ? 300 : 260;
}

static void
rs_compass_dispose (GObject *obj)
{
  g_clear_object (&RS_COMPASS (obj)->layout);
  G_OBJECT_CLASS (rs_compass_parent_class)->dispose (obj);
}

static void
rs_compass_get_property (GObject *obj, guint id, GValue *value, GParamSpec *pspec)
{
  RsCompass *self = RS_COMPASS (obj);
  switch (id)
    {
    case PROP_MAGNETIC: g_value_set_double (value, self->magnetic); break;
    case PROP_TRUE_HEADING: g_value_set_double (value, self->true_heading); break;
    case PROP_FLAGS: g_value_set_flags (value, self->flags); break;
    case PROP_TEXT: g_value_set_string (value, self->text); break;
    case PROP_WARNING: g_value_set_string (value, self->warning); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (obj, id, pspec);
    }
}

static void
rs_compass_class_init (RsCompassClass *klass)
{
  GObjectClass *oclass = G_OBJECT_CLASS (klass);
  oclass->dispose = rs_compass_dispose;
  oclass->get_property = rs_compass_get_property;
  /* the last headings given, radians clockwise from north (kept when
   * cleared) */
  props[PROP_MAGNETIC]
      = g_param_spec_double ("magnetic", NULL, NULL, -G_MAXDOUBLE, G_MAXDOUBLE, 0,
                             G_PARAM_READABLE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  props[PROP_TRUE_HEADING]
      = g_param_spec_double ("true-heading", NULL, NULL, -G_MAXDOUBLE, G_MAXDOUBLE, 0,
                             G_PARAM_READABLE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  props[PROP_FLAGS]
      = g_param_spec_flags ("flags", NULL, NULL, RS_TYPE_COMPASS_FLAGS, RS_COMPASS_OK,
                            G_PARAM_READABLE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  /* the read-out (e.g. "61.2° true · 59.1° magnetic · declination
   * +2.1°"), and the warning shown (NULL when none) */
  props[PROP_TEXT]
      = g_param_spec_string ("text", NULL, NULL, NULL,
                             G_PARAM_READABLE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  props[PROP_WARNING]
      = g_param_spec_string ("warning", NULL, NULL, NULL,
                             G_PARAM_READABLE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  g_object_class_install_properties (oclass, N_PROPS, props);
  GTK_WIDGET_CLASS (klass)->snapshot = rs_compass_snapshot;
  GTK_WIDGET_CLASS (klass)->measure = rs_compass_measure;
  gtk_widget_class_set_css_name (GTK_WIDGET_CLASS (klass), "rs-compass");
}

static void
rs_compass_init (RsCompass *self)
{
  self->layout = gtk_widget_create_pango_layout (GTK_WIDGET (self), NULL);
  format_text (self, self->text, sizeof self->text);
  gtk_accessible_update_property (GTK_ACCESSIBLE (self), GTK_ACCESSIBLE_PROPERTY_LABEL, "Heading",
                                  -1);
}

GtkWidget *
rs_compass_new (void)
{
  return g_object_new (RS_TYPE_COMPASS, NULL);
}

void
rs_compass_set_heading (RsCompass *self, double magnetic, double true_heading, RsCompassFlags flags)
{
  g_return_if_fail (RS_IS_COMPASS (self));
  /* drawn again only when what it shows changed: the readout's tenth of a
   * degree (the needle moves less than a pixel for that) or a warning */
  gboolean same = self->have && flags == self->flags
                  && round (magnetic * 1800 / G_PI) == round (self->magnetic * 1800 / G_PI)
                  && round (true_heading * 1800 / G_PI) == round (self->true_heading * 1800 / G_PI);
  self->have = TRUE;
  g_object_freeze_notify (G_OBJECT (self));
  if (magnetic != self->magnetic)
    {
      self->magnetic = magnetic;
      g_object_notify_by_pspec (G_OBJECT (self), props[PROP_MAGNETIC]);
    }
  if (true_heading != self->true_heading)
    {
      self->true_heading = true_heading;
      g_object_notify_by_pspec (G_OBJECT (self), props[PROP_TRUE_HEADING]);
    }
  if (flags != self->flags)
    {
      self->flags = flags;
      g_object_notify_by_pspec (G_OBJECT (self), props[PROP_FLAGS]);
    }
  update_text (self);
  g_object_thaw_notify (G_OBJECT (self));
  if (!same)
    gtk_widget_queue_draw (GTK_WIDGET (self));
}

void
rs_compass_set_north (RsCompass *self, gboolean true_north, double declination_deg)
{
  g_return_if_fail (RS_IS_COMPASS (self));
  self->true_north = true_north;
  self->declination_deg = true_north ? declination_deg : 0;
  update_text (self);
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

void
rs_compass_clear (RsCompass *self)
{
  self->have = FALSE;
  update_text (self);
  gtk_widget_queue_draw (GTK_WIDGET (self));
}
