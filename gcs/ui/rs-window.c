/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The main window: its pages, their actions, the settings, the
 * calibrations applied to the live views. The header bar and the link
 * are rs-window-link.c. */
#include "rs-window-private.h"

#include "rs-field-model.h"

#include "rs-helpers.h"
#include "rs-serial.h"
#include "rs-store.h"

G_DEFINE_FINAL_TYPE (RsWindow, rs_window, GTK_TYPE_APPLICATION_WINDOW)

enum { PROP_0, PROP_RECORD_TEXT, N_PROPS };
static GParamSpec *props[N_PROPS];

/* ---- actions ------------------------------------------------------------- */

static void
act_page (GSimpleAction *a, GVariant *p, gpointer data)
{
  rs_window_show_page (RS_WINDOW (data), g_variant_get_string (p, NULL));
}

static void
act_pause_charts (GSimpleAction *a, GVariant *p, gpointer data)
{
  RsWindow *self = data;
  const char *page = gtk_stack_get_visible_child_name (GTK_STACK (self->stack));
  if (g_strcmp0 (page, "replay") == 0)
    rs_replay_page_toggle_play (self->replay_page);
  else
    rs_chart_toolbar_toggle_pause (rs_live_page_get_toolbar (self->live_page));
}

static void
act_replay_play (GSimpleAction *a, GVariant *p, gpointer data)
{
  rs_replay_page_toggle_play (RS_WINDOW (data)->replay_page);
}

static void
act_replay_step (GSimpleAction *a, GVariant *p, gpointer data)
{
  rs_replay_page_step (RS_WINDOW (data)->replay_page, g_variant_get_int32 (p));
}

static void
act_export_csv (GSimpleAction *a, GVariant *p, gpointer data)
{
  RsWindow *self = data;
  rs_window_show_page (self, "replay");
  rs_replay_page_export_visible (self->replay_page);
}

static void
act_replay_last (GSimpleAction *a, GVariant *p, gpointer data)
{
  rs_window_open_session (RS_WINDOW (data), "last");
}

/* ---- calibrations applied to the live views ----------------------------- */

static void
show_calibrations (RsWindow *self)
{
  g_autofree char *text = rs_calibration_set_describe (&self->calibs);
  gboolean any = FALSE;
  for (int k = 0; k < 3; k++)
    any |= rs_calibration_set_get (&self->calibs, (rs_calib_kind) k) != NULL;
  rs_live_page_set_calibration_text (self->live_page, text, any);
  /* the wizard measures the dip with the accelerometer as corrected */
  const RsActiveCalibration *acc = rs_calibration_set_get (&self->calibs, RS_CALIB_ACCEL);
  rs_calib_page_set_accel_calibration (self->calib_page, acc ? &acc->calib : NULL);
}

static void
on_calibration_applied (RsCalibPage *page, gpointer calib, gint64 store_id, RsWindow *self)
{
  const rs_calib *c = calib;
  g_autoptr (GError) err = NULL;
  rs_window_show_page (self, "live");
  if (!rs_calibration_set_use (&self->calibs, c, store_id, "wizard", &err))
    {
      rs_banner_show (self->banner, RS_BANNER_ERROR, err->message, NULL, NULL);
      return;
    }
  show_calibrations (self);
  static const char *const what[] = {
    "The new magnetometer calibration now drives the live heading.",
    "The new accelerometer calibration now corrects the attitude, the compass's tilt "
    "compensation and the accelerometer chart.",
    "The new gyro calibration now corrects the attitude and the gyroscope chart.",
  };
  rs_banner_show (self->banner, RS_BANNER_INFO, what[MIN (c->kind, 2)], NULL, NULL);
}

/* The newest accepted calibration of each kind in the library drives the
 * live views. */
static void
load_calibrations (RsWindow *self)
{
  for (int k = 0; k < 3; k++)
    rs_calibration_set_clear (&self->calibs, (rs_calib_kind) k);
  g_autofree char *path = rs_store_resolve_path (rs_window_get_library (self));
  g_autoptr (RsStore) store = NULL;
  if (g_file_test (path, G_FILE_TEST_EXISTS))
    store = rs_store_open (path, RS_STORE_OPEN_READ_ONLY,
                           NULL); /* the replay page reports a bad library */
  for (int k = 0; store && k < 3; k++)
    {
      g_autoptr (GError) err = NULL;
      const char *kind = rs_calib_kind_name ((rs_calib_kind) k);
      g_autoptr (RsCalibration) c = rs_store_latest_calibration (store, kind, TRUE, &err);
      if (c && !rs_calibration_set_use_json (&self->calibs, c->json, c->id, "library", &err))
        rs_banner_show (self->banner, RS_BANNER_WARNING, err->message, NULL, NULL);
    }
  show_calibrations (self);
}

/* ---- settings ------------------------------------------------------------ */

/* The location: the compass's north and declination, the recordings', the
 * calibration's Earth field. The model's field is evaluated for now. */
static void
apply_location (RsWindow *self)
{
  RsLocation loc = { 0 };
  if (g_settings_get_boolean (self->settings, "location-set"))
    loc = (RsLocation){ TRUE, g_settings_get_double (self->settings, "latitude-deg"),
                        g_settings_get_double (self->settings, "longitude-deg"),
                        g_settings_get_double (self->settings, "height-m") };
  rs_wmm_field f;
  g_autoptr (GError) err = NULL;
  rs_geo_location w = { loc.lat_deg, loc.lon_deg, loc.height_m };
  gboolean have = loc.known && rs_field_at (&w, g_get_real_time (), &f, &err);
  if (loc.known && !have)
    rs_banner_show (self->banner, RS_BANNER_WARNING, err->message, NULL, NULL);
  self->calibs.true_north = have;
  self->calibs.declination_deg = have ? f.declination_deg : 0;
  rs_compass_set_north (rs_telemetry_view_get_compass (rs_live_page_get_view (self->live_page)),
                        have, self->calibs.declination_deg);
  rs_live_controller_set_location (self->live, loc.known ? &loc : NULL);
  rs_calib_page_set_earth_field (self->calib_page, have ? &f : NULL);
}

static void
apply_settings (RsWindow *self)
{
  if (!self->settings)
    return;
  gboolean practical = g_settings_get_enum (self->settings, "units") == 1;
  RsTelemetryView *v = rs_live_page_get_view (self->live_page);
  rs_telemetry_view_set_practical_units (v, practical);
  rs_replay_page_set_practical_units (self->replay_page, practical);
  rs_time_axis_set_span (rs_telemetry_view_get_axis (v),
                         g_settings_get_double (self->settings, "chart-window-s"));
  rs_telemetry_view_set_history (v,
                                 60 * g_settings_get_double (self->settings, "chart-history-min"));
  apply_location (self);
}

static void
on_setting_changed (GSettings *s, const char *key, RsWindow *self)
{
  apply_settings (self);
  if (g_str_equal (key, "library"))
    rs_window_set_library (self, NULL);
}

/* ---- object ------------------------------------------------------------- */

static gboolean
rs_window_close_request (GtkWindow *w)
{
  RsWindow *self = RS_WINDOW (w);
  /* stopping the link closes the recording cleanly */
  rs_live_controller_disconnect (self->live);
  if (self->sim)
    rs_sim_stop (self->sim);
  if (self->settings)
    {
      int width, height;
      gtk_window_get_default_size (w, &width, &height);
      g_settings_set (self->settings, "window-size", "(ii)", width, height);
    }
  return GTK_WINDOW_CLASS (rs_window_parent_class)->close_request (w);
}

static void
rs_window_dispose (GObject *obj)
{
  RsWindow *self = RS_WINDOW (obj);
  g_clear_handle_id (&self->record_timer, g_source_remove);
  g_clear_handle_id (&self->countdown_timer, g_source_remove);
  if (self->live)
    g_signal_handlers_disconnect_by_data (self->live, self);
  g_clear_object (&self->live);
  g_clear_object (&self->sim);
  if (self->settings)
    g_signal_handlers_disconnect_by_data (self->settings, self);
  g_clear_object (&self->settings);
  /* the window's own dispose takes its child and title bar down */
  G_OBJECT_CLASS (rs_window_parent_class)->dispose (obj);
}

static void
rs_window_finalize (GObject *obj)
{
  RsWindow *self = RS_WINDOW (obj);
  g_free (self->library);
  g_free (self->want_port);
  G_OBJECT_CLASS (rs_window_parent_class)->finalize (obj);
}

static void
rs_window_get_property (GObject *obj, guint id, GValue *value, GParamSpec *pspec)
{
  RsWindow *self = RS_WINDOW (obj);
  switch (id)
    {
    case PROP_RECORD_TEXT:
      g_value_set_string (value, gtk_label_get_text (GTK_LABEL (self->record_label)));
      break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (obj, id, pspec);
    }
}

/* the label says when its text changes: the window's "record-text" with it */
static void
on_record_label (GObject *label, GParamSpec *pspec, RsWindow *self)
{
  g_object_notify_by_pspec (G_OBJECT (self), props[PROP_RECORD_TEXT]);
}

static void
rs_window_class_init (RsWindowClass *klass)
{
  GObjectClass *oc = G_OBJECT_CLASS (klass);
  GtkWidgetClass *wc = GTK_WIDGET_CLASS (klass);
  oc->dispose = rs_window_dispose;
  oc->finalize = rs_window_finalize;
  oc->get_property = rs_window_get_property;
  GTK_WINDOW_CLASS (klass)->close_request = rs_window_close_request;
  /* the Record button's text: "Record", or the recording's time
   * ("00:01:05") while it records */
  props[PROP_RECORD_TEXT]
      = g_param_spec_string ("record-text", NULL, NULL, NULL,
                             G_PARAM_READABLE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  g_object_class_install_properties (oc, N_PROPS, props);
  g_type_ensure (RS_TYPE_HEALTH_INDICATOR);
  g_type_ensure (RS_TYPE_BANNER);
  g_type_ensure (RS_TYPE_LIVE_PAGE);
  g_type_ensure (RS_TYPE_REPLAY_PAGE);
  g_type_ensure (RS_TYPE_CALIB_PAGE);
  g_type_ensure (RS_TYPE_MODEL_PAGE);
  g_type_ensure (RS_TYPE_AIRFRAME_PAGE);
  gtk_widget_class_set_template_from_resource (wc, "/io/github/rigscope/Rigscope/ui/rs-window.ui");
#define CHILD(name) gtk_widget_class_bind_template_child (wc, RsWindow, name)
  CHILD (header);
  CHILD (port_dropdown);
  CHILD (baud_dropdown);
  CHILD (connect_button);
  CHILD (record_button);
  CHILD (record_label);
  CHILD (switcher);
  CHILD (menu_button);
  CHILD (stack);
  CHILD (health);
  CHILD (banner);
  CHILD (live_page);
  CHILD (replay_page);
  CHILD (calib_page);
  CHILD (model_page);
#undef CHILD
}

static void
rs_window_init (RsWindow *self)
{
  gtk_widget_init_template (GTK_WIDGET (self));
  g_signal_connect_object (self->record_label, "notify::label", G_CALLBACK (on_record_label), self,
                           G_CONNECT_DEFAULT);
  rs_calibration_set_init (&self->calibs);
  self->last_state = RS_SOURCE_STATE_IDLE;
  static const GActionEntry entries[] = {
    { "page", act_page, "s", NULL, NULL, { 0 } },
    { "pause-charts", act_pause_charts, NULL, NULL, NULL, { 0 } },
    { "replay-play", act_replay_play, NULL, NULL, NULL, { 0 } },
    { "replay-step", act_replay_step, "i", NULL, NULL, { 0 } },
    { "replay-last", act_replay_last, NULL, NULL, NULL, { 0 } },
    { "export-csv", act_export_csv, NULL, NULL, NULL, { 0 } },
  };
  g_action_map_add_action_entries (G_ACTION_MAP (self), entries, G_N_ELEMENTS (entries), self);
  _rs_window_link_init (self);
  _rs_window_rig_init (self);
  g_signal_connect (self->calib_page, "apply", G_CALLBACK (on_calibration_applied), self);
  RsTelemetryView *view = rs_live_page_get_view (self->live_page);
  rs_telemetry_view_set_heading_func (view, rs_calibration_set_heading_func, &self->calibs);
  rs_telemetry_view_set_imu_calibration (view, rs_calibration_set_imu_func, &self->calibs);
}

RsWindow *
rs_window_new (RsApplication *app, GSettings *settings)
{
  RsWindow *self = g_object_new (RS_TYPE_WINDOW, "application", app, NULL);
  if (settings)
    {
      self->settings = g_object_ref (settings);
      int w, h;
      g_settings_get (settings, "window-size", "(ii)", &w, &h);
      gtk_window_set_default_size (GTK_WINDOW (self), w, h);
      g_autofree char *last = g_settings_get_string (settings, "last-port");
      if (*last)
        {
          self->want_port = g_strdup (last);
          if (rs_serial_is_pty (last))
            rs_live_controller_add_port (self->live, last, NULL);
          _rs_window_select_port (self, last);
        }
      _rs_window_select_baud (self, g_settings_get_uint (settings, "last-baud"));
      g_signal_connect (settings, "changed", G_CALLBACK (on_setting_changed), self);
      apply_settings (self);
    }
  else
    gtk_window_set_default_size (GTK_WINDOW (self), 1280, 860);
  rs_window_set_library (self, NULL);
  return self;
}

void
rs_window_set_library (RsWindow *self, const char *db_path)
{
  if (db_path)
    {
      g_free (self->library);
      self->library = g_strdup (db_path);
    }
  const char *lib = rs_window_get_library (self);
  rs_replay_page_set_library (self->replay_page, lib);
  rs_calib_page_set_library (self->calib_page, lib);
  rs_model_page_set_library (self->model_page, lib);
  load_calibrations (self);
}

const char *
rs_window_get_library (RsWindow *self)
{
  if (self->library)
    return self->library;
  static char *from_settings;
  if (self->settings)
    {
      g_free (from_settings);
      from_settings = g_settings_get_string (self->settings, "library");
      if (*from_settings)
        return from_settings;
    }
  return NULL; /* the core resolves $RIGSCOPE_DB and the default */
}

void
rs_window_show_page (RsWindow *self, const char *name)
{
  gtk_stack_set_visible_child_name (GTK_STACK (self->stack), name);
}

void
rs_window_open_session (RsWindow *self, const char *spec)
{
  rs_window_show_page (self, "replay");
  g_autoptr (GError) err = NULL;
  if (!rs_replay_page_open_spec (self->replay_page, spec, &err))
    rs_banner_show (self->banner, RS_BANNER_ERROR, err->message, NULL, NULL);
}

RsBanner *
rs_window_get_banner (RsWindow *self)
{
  return self->banner;
}
RsHealthIndicator *
rs_window_get_health (RsWindow *self)
{
  return self->health;
}
RsLiveController *
rs_window_get_controller (RsWindow *self)
{
  return self->live;
}
RsLivePage *
rs_window_get_live_page (RsWindow *self)
{
  return self->live_page;
}

GtkWidget *
rs_window_get_page (RsWindow *self, const char *name)
{
  return gtk_stack_get_child_by_name (GTK_STACK (self->stack), name);
}

void
rs_window_print_state (RsWindow *self)
{
  RsLinkHealth h;
  gboolean have = rs_live_controller_get_health (self->live, &h);
  g_print ("state: %s\n", rs_source_state_name (rs_live_controller_get_state (self->live)));
  GObject *port = gtk_drop_down_get_selected_item (GTK_DROP_DOWN (self->port_dropdown));
  g_print ("port: %s\n", port ? gtk_string_object_get_string (GTK_STRING_OBJECT (port)) : "");
  g_print ("health: %s\n", rs_health_indicator_get_text (self->health));
  if (have)
    g_print ("frames: %" G_GUINT64_FORMAT " ok, %" G_GUINT64_FORMAT " lost\n", h.frames_ok,
             h.lost_frames);
  g_print ("banner: %s\n",
           rs_banner_is_shown (self->banner) ? rs_banner_get_message (self->banner) : "");
  g_print ("record: %s\n", gtk_label_get_text (GTK_LABEL (self->record_label)));
  g_print ("rig: %s\n", rs_live_page_get_rig_text (self->live_page));
  g_print ("page: %s\n", gtk_stack_get_visible_child_name (GTK_STACK (self->stack)));
  /* a chart reading the time under the pointer shows it beside its title */
  RsTelemetryView *tv = rs_live_page_get_view (self->live_page);
  g_autoptr (GString) pointer = g_string_new (NULL);
  for (int k = 0; k < RS_N_CHARTS; k++)
    {
      RsStripChart *c = rs_telemetry_view_get_chart (tv, (RsChartKind) k);
      double t = rs_strip_chart_get_hover_time (c);
      if (!isnan (t))
        g_string_append_printf (pointer, "%s%s at %.2f s", pointer->len ? ", " : "",
                                rs_strip_chart_get_title (c), t);
    }
  g_print ("pointer: %s\n", pointer->len ? pointer->str : "none");
  g_print ("replay: %u sessions, session %" G_GINT64_FORMAT " open\n",
           rs_replay_page_get_n_sessions (self->replay_page),
           rs_replay_page_get_session (self->replay_page));
  if (!rs_replay_page_get_n_sessions (self->replay_page))
    g_print ("replay list: %s\n", rs_replay_page_get_empty_text (self->replay_page));
}
