/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-live-page.h"

struct _RsLivePage {
  GtkWidget parent_instance;
  GtkWidget *box;
  RsChartToolbar *toolbar;
  RsTelemetryView *view;
  GtkWidget *rig_label, *text_label, *calib_label, *calib_toggle;
  /* the rig's status line, shown once a second at most (each new text a
   * frame), every other second while the window is not focused */
  char *rig_text;
  gint64 rig_shown_us;
  guint rig_timer;
};

G_DEFINE_FINAL_TYPE (RsLivePage, rs_live_page, GTK_TYPE_WIDGET)

enum { PROP_0, PROP_CALIBRATION_TEXT, N_PROPS };
static GParamSpec *props[N_PROPS];

static void
rs_live_page_dispose (GObject *obj)
{
  RsLivePage *self = RS_LIVE_PAGE (obj);
  g_clear_handle_id (&self->rig_timer, g_source_remove);
  g_clear_pointer (&self->rig_text, g_free);
  gtk_widget_dispose_template (GTK_WIDGET (self), RS_TYPE_LIVE_PAGE);
  G_OBJECT_CLASS (rs_live_page_parent_class)->dispose (obj);
}

static void
on_calib_toggled (GtkToggleButton *b, RsLivePage *self)
{
  rs_telemetry_view_set_calibrated_charts (self->view, gtk_toggle_button_get_active (b));
}

static void
rs_live_page_get_property (GObject *obj, guint id, GValue *value, GParamSpec *pspec)
{
  RsLivePage *self = RS_LIVE_PAGE (obj);
  switch (id)
    {
    case PROP_CALIBRATION_TEXT:
      g_value_set_string (value, gtk_label_get_text (GTK_LABEL (self->calib_label)));
      break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (obj, id, pspec);
    }
}

static void
rs_live_page_class_init (RsLivePageClass *klass)
{
  GtkWidgetClass *wc = GTK_WIDGET_CLASS (klass);
  GObjectClass *oc = G_OBJECT_CLASS (klass);
  oc->dispose = rs_live_page_dispose;
  oc->get_property = rs_live_page_get_property;
  /* which calibrations the views use, as the page shows it */
  props[PROP_CALIBRATION_TEXT]
      = g_param_spec_string ("calibration-text", NULL, NULL, NULL,
                             G_PARAM_READABLE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  g_object_class_install_properties (oc, N_PROPS, props);
  gtk_widget_class_set_layout_manager_type (wc, GTK_TYPE_BIN_LAYOUT);
  gtk_widget_class_set_css_name (wc, "rs-live-page");
  g_type_ensure (RS_TYPE_CHART_TOOLBAR);
  g_type_ensure (RS_TYPE_TELEMETRY_VIEW);
  gtk_widget_class_set_template_from_resource (wc,
                                               "/io/github/rigscope/Rigscope/ui/rs-live-page.ui");
#define CHILD(n) gtk_widget_class_bind_template_child (wc, RsLivePage, n)
  CHILD (box);
  CHILD (toolbar);
  CHILD (view);
  CHILD (rig_label);
  CHILD (text_label);
  CHILD (calib_label);
  CHILD (calib_toggle);
#undef CHILD
  gtk_widget_class_bind_template_callback (wc, on_calib_toggled);
}

static void
rs_live_page_init (RsLivePage *self)
{
  gtk_widget_init_template (GTK_WIDGET (self));
  rs_chart_toolbar_set_axis (self->toolbar, rs_telemetry_view_get_axis (self->view));
  for (guint i = 0; i < RS_N_CHARTS; i++)
    rs_chart_toolbar_add_chart (self->toolbar, rs_telemetry_view_get_chart (self->view, i));
  gtk_toggle_button_set_active (GTK_TOGGLE_BUTTON (self->calib_toggle),
                                rs_telemetry_view_get_calibrated_charts (self->view));
  rs_live_page_set_calibration_text (self, "Calibrations: none", FALSE);
}

GtkWidget *
rs_live_page_new (void)
{
  return g_object_new (RS_TYPE_LIVE_PAGE, NULL);
}

RsTelemetryView *
rs_live_page_get_view (RsLivePage *self)
{
  return self->view;
}

RsChartToolbar *
rs_live_page_get_toolbar (RsLivePage *self)
{
  return self->toolbar;
}

static void
show_rig_text (RsLivePage *self)
{
  if (!self->rig_text)
    return;
  gtk_inscription_set_text (GTK_INSCRIPTION (self->rig_label), self->rig_text);
  g_clear_pointer (&self->rig_text, g_free);
  self->rig_shown_us = g_get_monotonic_time ();
}

static gboolean
on_rig_timer (gpointer data)
{
  RsLivePage *self = data;
  self->rig_timer = 0;
  show_rig_text (self);
  return G_SOURCE_REMOVE;
}

static void
show_status (RsLivePage *self, const rs_status *st)
{
  GString *s = g_string_new (NULL);
  g_string_append_printf (s, "firmware %u.%u.%u", st->fw_major, st->fw_minor, st->fw_patch);
  if (st->sensors & RS_SENSOR_MPU)
    g_string_append (s, (st->sensors & RS_SENSOR_MPU_CLONE) ? " · MPU6050 clone" : " · MPU6050");
  else
    g_string_append (s, " · no IMU");
  if (st->sensors & RS_SENSOR_MAG)
    g_string_append (s, (st->sensors & RS_SENSOR_MAG_QMC) ? " · QMC5883L" : " · HMC5883L");
  else
    g_string_append (s, " · no magnetometer");
  g_string_append (s, (st->sensors & RS_SENSOR_RANGE) ? " · HC-SR04" : " · no range echoes");
  g_string_append_printf (s, " · CPU %.0f %%", st->cpu_load_pm / 10.0);
  if (st->tx_dropped)
    g_string_append_printf (s, " · %u frames dropped on the rig", st->tx_dropped);
  if (st->sensors & RS_SENSOR_TWI_HUNG)
    g_string_append (s, " · I²C bus hung, recovering");
  g_free (self->rig_text);
  self->rig_text = g_string_free (s, FALSE);
  GtkRoot *root = gtk_widget_get_root (GTK_WIDGET (self));
  gboolean focused = !GTK_IS_WINDOW (root) || gtk_window_is_active (GTK_WINDOW (root));
  gint64 wait = self->rig_shown_us + (focused ? 1 : 2) * G_USEC_PER_SEC - g_get_monotonic_time ();
  if (wait <= 0)
    show_rig_text (self);
  else if (!self->rig_timer)
    self->rig_timer = g_timeout_add ((guint) (wait / 1000) + 1, on_rig_timer, self);
}

void
rs_live_page_push (RsLivePage *self, const rs_sample *samples, guint n)
{
  g_return_if_fail (RS_IS_LIVE_PAGE (self));
  rs_telemetry_view_push (self->view, samples, n);
  for (guint i = 0; i < n; i++)
    {
      const rs_sample *s = &samples[i];
      if (s->kind == RS_SAMPLE_STATUS)
        show_status (self, &s->u.status);
      else if (s->kind == RS_SAMPLE_TEXT)
        {
          static const char *lvl[] = { "rig", "rig warning", "rig error" };
          g_autofree char *t
              = g_strdup_printf ("%s: %s", lvl[MIN (s->u.text.level, 2)], s->u.text.text);
          gtk_label_set_text (GTK_LABEL (self->text_label), t);
          gtk_widget_set_visible (self->text_label, TRUE);
        }
    }
}

void
rs_live_page_clear (RsLivePage *self)
{
  rs_telemetry_view_clear (self->view);
  g_clear_handle_id (&self->rig_timer, g_source_remove);
  g_clear_pointer (&self->rig_text, g_free);
  gtk_inscription_set_text (GTK_INSCRIPTION (self->rig_label), "No rig connected");
  gtk_widget_set_visible (self->text_label, FALSE);
}

const char *
rs_live_page_get_rig_text (RsLivePage *self)
{
  return self->rig_text ? self->rig_text
                        : gtk_inscription_get_text (GTK_INSCRIPTION (self->rig_label));
}

void
rs_live_page_set_calibration_text (RsLivePage *self, const char *text, gboolean any)
{
  gtk_widget_set_sensitive (self->calib_toggle, any);
  if (g_strcmp0 (gtk_label_get_text (GTK_LABEL (self->calib_label)), text) == 0)
    return;
  gtk_label_set_text (GTK_LABEL (self->calib_label), text);
  gtk_widget_set_tooltip_text (self->calib_label, text);
  g_object_notify_by_pspec (G_OBJECT (self), props[PROP_CALIBRATION_TEXT]);
}
