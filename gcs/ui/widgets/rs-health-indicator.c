/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-health-indicator.h"

#include <math.h>
#include <string.h>

struct _RsHealthIndicator {
  GtkWidget parent_instance;
  GtkWidget *box, *dot, *label;
  RsHealthLevel level;
  char reason[200];
  char tip[512]; /* shown when asked for (it changes every second) */
};

G_DEFINE_FINAL_TYPE (RsHealthIndicator, rs_health_indicator, GTK_TYPE_WIDGET)

G_DEFINE_ENUM_TYPE (RsHealthLevel, rs_health_level, G_DEFINE_ENUM_VALUE (RS_HEALTH_OFF, "off"),
                    G_DEFINE_ENUM_VALUE (RS_HEALTH_OK, "ok"),
                    G_DEFINE_ENUM_VALUE (RS_HEALTH_WARN, "warn"),
                    G_DEFINE_ENUM_VALUE (RS_HEALTH_BAD, "bad"))

enum { PROP_0, PROP_LEVEL, PROP_REASON, N_PROPS };
static GParamSpec *props[N_PROPS];

/* How bad is bad: a radio at 9600 bps loses a frame now and then; a few
 * percent is a weak signal, ten is barely usable. */
#define LOST_WARN_PCT 2.0
#define LOST_BAD_PCT 10.0
#define SILENT_BAD_S 3.0
#define RTT_WARN_S 1.5

static RsHealthLevel
rs_health_judge (RsSourceState state, const RsLinkHealth *h, char *reason, gsize len)
{
  reason[0] = 0;
  switch (state)
    {
    case RS_SOURCE_STATE_IDLE:
    case RS_SOURCE_STATE_ENDED: return RS_HEALTH_OFF;
    case RS_SOURCE_STATE_REPLAYING:
    case RS_SOURCE_STATE_PAUSED: return RS_HEALTH_OFF;
    case RS_SOURCE_STATE_RECONNECTING:
      if (h && h->retry_in_s > 0)
        g_snprintf (reason, len, "Port gone: reconnecting in %.0f s", ceil (h->retry_in_s));
      else
        g_snprintf (reason, len, "Port gone: reconnecting");
      return RS_HEALTH_BAD;
    default: break;
    }
  if (!h)
    return RS_HEALTH_OFF;
  if (h->wrong_baud)
    {
      g_snprintf (reason, len, "Bytes but no valid frames: check the baud rate");
      return RS_HEALTH_BAD;
    }
  if (state == RS_SOURCE_STATE_CONNECTING || h->frames_ok == 0)
    {
      if (h->since_frame_s >= SILENT_BAD_S)
        {
          g_snprintf (reason, len, "No frames yet: is the rig on, and the baud right?");
          return RS_HEALTH_BAD;
        }
      g_snprintf (reason, len, "Waiting for the first frame…");
      return RS_HEALTH_WARN;
    }
  if (h->since_frame_s >= SILENT_BAD_S)
    {
      g_snprintf (reason, len, "No frames for %.0f s: the rig or its radio went quiet",
                  h->since_frame_s);
      return RS_HEALTH_BAD;
    }
  if (h->lost_pct >= LOST_BAD_PCT)
    {
      g_snprintf (reason, len, "%.0f %% of frames lost: bring the radios closer or lower the rates",
                  h->lost_pct);
      return RS_HEALTH_BAD;
    }
  if (h->lost_pct >= LOST_WARN_PCT)
    {
      g_snprintf (reason, len, "%.1f %% of frames lost: weak radio signal", h->lost_pct);
      return RS_HEALTH_WARN;
    }
  if (!isnan (h->rtt_s) && h->rtt_s >= RTT_WARN_S)
    {
      g_snprintf (reason, len, "Round trip %.1f s: the uplink is slow or losing commands",
                  h->rtt_s);
      return RS_HEALTH_WARN;
    }
  return RS_HEALTH_OK;
}

void
rs_health_indicator_set (RsHealthIndicator *self, RsSourceState state, const RsLinkHealth *h)
{
  g_return_if_fail (RS_IS_HEALTH_INDICATOR (self));
  RsHealthLevel was = self->level;
  char was_reason[sizeof self->reason];
  g_strlcpy (was_reason, self->reason, sizeof was_reason);
  self->level = rs_health_judge (state, h, self->reason, sizeof self->reason);
  char rtt[32] = "—", text[256], *tip = self->tip;
  tip[0] = 0;
  if (h && !isnan (h->rtt_s))
    g_snprintf (rtt, sizeof rtt, "%.0f ms", h->rtt_s * 1000);
  if (self->level == RS_HEALTH_OFF)
    g_strlcpy (text,
               state == RS_SOURCE_STATE_REPLAYING || state == RS_SOURCE_STATE_PAUSED
                   ? "Replay"
                   : "Not connected",
               sizeof text);
  else if (self->level == RS_HEALTH_OK)
    g_snprintf (text, sizeof text, "%.1f fr/s · %.1f %% lost · %" G_GUINT64_FORMAT " bad · %s",
                h->frames_per_s, h->lost_pct, h->integrity_failures, rtt);
  else
    g_strlcpy (text, self->reason, sizeof text);
  if (h)
    g_snprintf (tip, sizeof self->tip,
                "Frames: %.1f/s (%" G_GUINT64_FORMAT " in all)\nBytes: %.0f/s\n"
                "Lost over the last 10 s: %.1f %% (%" G_GUINT64_FORMAT " in all)\n"
                "Integrity failures: %" G_GUINT64_FORMAT "\nRound trip: %s\n"
                "Reconnections: %u, rig restarts: %" G_GUINT64_FORMAT,
                h->frames_per_s, h->frames_ok, h->bytes_per_s, h->lost_pct, h->lost_frames,
                h->integrity_failures, rtt, h->reconnects, h->restarts);
  gtk_inscription_set_text (GTK_INSCRIPTION (self->label), text);
  gtk_widget_set_has_tooltip (GTK_WIDGET (self), tip[0] != 0);
  if (strcmp (was_reason, self->reason) != 0)
    g_object_notify_by_pspec (G_OBJECT (self), props[PROP_REASON]);
  /* restyled and drawn again only when the level changes: once a second
   * otherwise */
  if (self->level == was)
    return;
  static const char *classes[] = { "rs-off", "rs-ok", "rs-warn", "rs-bad" };
  gtk_widget_remove_css_class (GTK_WIDGET (self), classes[was]);
  gtk_widget_add_css_class (GTK_WIDGET (self), classes[self->level]);
  gtk_widget_queue_draw (self->dot);
  g_object_notify_by_pspec (G_OBJECT (self), props[PROP_LEVEL]);
}

/* The tooltip's text is made when it is shown: setting it every second
 * costs a round trip to the X server each time. */
static gboolean
on_query_tooltip (GtkWidget *w, int x, int y, gboolean keyboard, GtkTooltip *tooltip, gpointer data)
{
  RsHealthIndicator *self = RS_HEALTH_INDICATOR (w);
  if (!self->tip[0])
    return FALSE;
  gtk_tooltip_set_text (tooltip, self->tip);
  return TRUE;
}

const char *
rs_health_indicator_get_text (RsHealthIndicator *self)
{
  return gtk_inscription_get_text (GTK_INSCRIPTION (self->label));
}

static void
draw_dot (GtkDrawingArea *area, cairo_t *cr, int w, int h, gpointer data)
{
  RsHealthIndicator *self = data;
  static const guint32 colour[] = { 0x9a9996, 0x2ec27e, 0xe5a50a, 0xe01b24 };
  guint32 c = colour[self->level];
  cairo_arc (cr, w / 2.0, h / 2.0, MIN (w, h) / 2.0 - 1, 0, 2 * G_PI);
  cairo_set_source_rgb (cr, ((c >> 16) & 0xff) / 255.0, ((c >> 8) & 0xff) / 255.0,
                        (c & 0xff) / 255.0);
  cairo_fill (cr);
}

static void
rs_health_indicator_dispose (GObject *obj)
{
  RsHealthIndicator *self = RS_HEALTH_INDICATOR (obj);
  g_clear_pointer (&self->box, gtk_widget_unparent);
  G_OBJECT_CLASS (rs_health_indicator_parent_class)->dispose (obj);
}

static void
rs_health_indicator_get_property (GObject *obj, guint id, GValue *value, GParamSpec *pspec)
{
  RsHealthIndicator *self = RS_HEALTH_INDICATOR (obj);
  switch (id)
    {
    case PROP_LEVEL: g_value_set_enum (value, self->level); break;
    case PROP_REASON: g_value_set_string (value, self->reason[0] ? self->reason : NULL); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (obj, id, pspec);
    }
}

static void
rs_health_indicator_class_init (RsHealthIndicatorClass *klass)
{
  GObjectClass *oclass = G_OBJECT_CLASS (klass);
  oclass->dispose = rs_health_indicator_dispose;
  oclass->get_property = rs_health_indicator_get_property;
  props[PROP_LEVEL]
      = g_param_spec_enum ("level", NULL, NULL, RS_TYPE_HEALTH_LEVEL, RS_HEALTH_OFF,
                           G_PARAM_READABLE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  /* why it is amber or red, with what to do; NULL when fine */
  props[PROP_REASON]
      = g_param_spec_string ("reason", NULL, NULL, NULL,
                             G_PARAM_READABLE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  g_object_class_install_properties (oclass, N_PROPS, props);
  gtk_widget_class_set_layout_manager_type (GTK_WIDGET_CLASS (klass), GTK_TYPE_BIN_LAYOUT);
  gtk_widget_class_set_css_name (GTK_WIDGET_CLASS (klass), "rs-health-indicator");
}

static void
rs_health_indicator_init (RsHealthIndicator *self)
{
  self->box = gtk_box_new (GTK_ORIENTATION_HORIZONTAL, 6);
  self->dot = gtk_drawing_area_new ();
  gtk_drawing_area_set_content_width (GTK_DRAWING_AREA (self->dot), 10);
  gtk_drawing_area_set_content_height (GTK_DRAWING_AREA (self->dot), 10);
  gtk_widget_set_valign (self->dot, GTK_ALIGN_CENTER);
  gtk_drawing_area_set_draw_func (GTK_DRAWING_AREA (self->dot), draw_dot, self, NULL);
  /* an inscription: its size is its character counts', so the new text
   * every second is drawn again without laying the window out again (a
   * label's asks for that, and X11 then asks the X server for the work
   * area: round trips once a second) */
  self->label = gtk_inscription_new ("Not connected");
  gtk_inscription_set_text_overflow (GTK_INSCRIPTION (self->label),
                                     GTK_INSCRIPTION_OVERFLOW_ELLIPSIZE_END);
  gtk_inscription_set_min_chars (GTK_INSCRIPTION (self->label), 34);
  gtk_inscription_set_nat_chars (GTK_INSCRIPTION (self->label), 56);
  gtk_widget_set_valign (self->label, GTK_ALIGN_CENTER);
  gtk_box_append (GTK_BOX (self->box), self->dot);
  gtk_box_append (GTK_BOX (self->box), self->label);
  gtk_widget_set_parent (self->box, GTK_WIDGET (self));
  gtk_widget_add_css_class (GTK_WIDGET (self), "rs-off");
  g_signal_connect (self, "query-tooltip", G_CALLBACK (on_query_tooltip), NULL);
}
