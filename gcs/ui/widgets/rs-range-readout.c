/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-range-readout.h"

#include <math.h>
#include <string.h>

#include "rs-palette.h"

#define RANGE_MAX_M 4.0 /* the HC-SR04's datasheet reach */

struct _RsRangeReadout {
  GtkWidget parent_instance;
  RsRangeState state;
  double distance, temperature;
  gboolean cm;
  char text[64];
  PangoLayout *layout;
};

G_DEFINE_FINAL_TYPE (RsRangeReadout, rs_range_readout, GTK_TYPE_WIDGET)

enum { PROP_0, PROP_TEXT, N_PROPS };
static GParamSpec *props[N_PROPS];

static void
update_text (RsRangeReadout *self)
{
  char old[sizeof self->text];
  g_strlcpy (old, self->text, sizeof old);
  switch (self->state)
    {
    case RS_RANGE_STATE_OK:
      if (self->cm)
        g_snprintf (self->text, sizeof self->text, "%.1f cm", self->distance * 100);
      else
        g_snprintf (self->text, sizeof self->text, "%.3f m", self->distance);
      break;
    case RS_RANGE_STATE_NO_ECHO: g_strlcpy (self->text, "no echo", sizeof self->text); break;
    case RS_RANGE_STATE_NO_SENSOR: g_strlcpy (self->text, "no sensor", sizeof self->text); break;
    default: g_strlcpy (self->text, "—", sizeof self->text);
    }
  if (strcmp (old, self->text) != 0)
    g_object_notify_by_pspec (G_OBJECT (self), props[PROP_TEXT]);
}

static void
rs_range_readout_snapshot (GtkWidget *widget, GtkSnapshot *s)
{
  RsRangeReadout *self = RS_RANGE_READOUT (widget);
  RsPalette pal;
  rs_palette_for_widget (widget, &pal);
  float w = (float) gtk_widget_get_width (widget);
  int tw, th;
  char buf[160];

  g_snprintf (buf, sizeof buf, "<span size='x-large'><b>%s</b></span>", self->text);
  pango_layout_set_markup (self->layout, buf, -1);
  pango_layout_get_pixel_size (self->layout, &tw, &th);
  gtk_snapshot_save (s);
  gtk_snapshot_translate (s, &GRAPHENE_POINT_INIT (0, 0));
  gtk_snapshot_append_layout (s, self->layout,
                              self->state == RS_RANGE_STATE_OK ? &pal.fg : &pal.warn);
  gtk_snapshot_restore (s);

  float y = (float) th + 4;
  gtk_snapshot_append_color (s, &pal.grid, &GRAPHENE_RECT_INIT (0, y, w, 8));
  if (self->state == RS_RANGE_STATE_OK)
    {
      float f = (float) CLAMP (self->distance / RANGE_MAX_M, 0, 1);
      gtk_snapshot_append_color (s, &pal.series[2], &GRAPHENE_RECT_INIT (0, y, w * f, 8));
    }
  y += 12;

  const char *hint = self->state == RS_RANGE_STATE_NO_ECHO ? "nothing within 4 m, or a soft target"
                     : self->state == RS_RANGE_STATE_NO_SENSOR
                         ? "check the HC-SR04's wiring (echo on pin 8)"
                         : NULL;
  if (hint)
    g_snprintf (buf, sizeof buf, "%s", hint);
  else if (!isnan (self->temperature) && self->state == RS_RANGE_STATE_OK)
    g_snprintf (buf, sizeof buf, "sound speed for %.1f °C", self->temperature);
  else
    buf[0] = 0;
  pango_layout_set_attributes (self->layout, NULL);
  pango_layout_set_text (self->layout, buf, -1);
  gtk_snapshot_save (s);
  gtk_snapshot_translate (s, &GRAPHENE_POINT_INIT (0, y));
  gtk_snapshot_append_layout (s, self->layout, &pal.fg_dim);
  gtk_snapshot_restore (s);
}

static void
rs_range_readout_measure (GtkWidget *w, GtkOrientation o, int for_size, int *min, int *nat,
                          int *min_base, int *nat_base)
{
  *min = o == GTK_ORIENTATION_HORIZONTAL ? 160 : 70;
  *nat = o == GTK_ORIENTATION_HORIZONTAL ? 260 : 70;
}

static void
rs_range_readout_dispose (GObject *obj)
{
  g_clear_object (&RS_RANGE_READOUT (obj)->layout);
  G_OBJECT_CLASS (rs_range_readout_parent_class)->dispose (obj);
}

static void
rs_range_readout_get_property (GObject *obj, guint id, GValue *value, GParamSpec *pspec)
{
  switch (id)
    {
    case PROP_TEXT: g_value_set_string (value, RS_RANGE_READOUT (obj)->text); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (obj, id, pspec);
    }
}

static void
rs_range_readout_class_init (RsRangeReadoutClass *klass)
{
  G_OBJECT_CLASS (klass)->dispose = rs_range_readout_dispose;
  G_OBJECT_CLASS (klass)->get_property = rs_range_readout_get_property;
  /* the reading as shown: "1.234 m", "123.4 cm", "no echo", "no sensor" */
  props[PROP_TEXT]
      = g_param_spec_string ("text", NULL, NULL, NULL,
                             G_PARAM_READABLE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  g_object_class_install_properties (G_OBJECT_CLASS (klass), N_PROPS, props);
  GTK_WIDGET_CLASS (klass)->snapshot = rs_range_readout_snapshot;
  GTK_WIDGET_CLASS (klass)->measure = rs_range_readout_measure;
  gtk_widget_class_set_css_name (GTK_WIDGET_CLASS (klass), "rs-range-readout");
}

static void
rs_range_readout_init (RsRangeReadout *self)
{
  self->temperature = NAN;
  self->layout = gtk_widget_create_pango_layout (GTK_WIDGET (self), NULL);
  update_text (self);
}

GtkWidget *
rs_range_readout_new (void)
{
  return g_object_new (RS_TYPE_RANGE_READOUT, NULL);
}

void
rs_range_readout_set (RsRangeReadout *self, RsRangeState state, double distance_m,
                      double temperature_c)
{
  g_return_if_fail (RS_IS_RANGE_READOUT (self));
  char old[sizeof self->text];
  g_strlcpy (old, self->text, sizeof old);
  gboolean same = state == self->state
                  && (round (temperature_c * 10) == round (self->temperature * 10)
                      || (isnan (temperature_c) && isnan (self->temperature)));
  self->state = state;
  self->distance = distance_m;
  self->temperature = temperature_c;
  update_text (self);
  /* a readout every 60 ms: drawn again only when what it shows changed
   * (the bar moves with the text: 1 mm is far below a pixel of it) */
  if (!same || strcmp (old, self->text) != 0)
    gtk_widget_queue_draw (GTK_WIDGET (self));
}

void
rs_range_readout_set_centimetres (RsRangeReadout *self, gboolean cm)
{
  self->cm = cm;
  update_text (self);
  gtk_widget_queue_draw (GTK_WIDGET (self));
}
