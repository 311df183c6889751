/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-window.h"

#include <math.h>

#include "rs-airframe-page.h"
#include "rs-calib-page.h"
#include "rs-helpers.h"
#include "rs-calibration-set.h"
#include "rs-model-page.h"
#include "rs-replay-page.h"
#include "rs-serial.h"
#include "rs-store.h"

static const guint bauds[] = { 2400, 4800, 9600, 19200, 38400, 57600, 115200 };

struct _RsWindow {
  GtkApplicationWindow parent_instance;

  /* template */
  GtkWidget *header, *port_dropdown, *baud_dropdown, *connect_button, *record_button,
            *record_label, *switcher, *menu_button, *stack;
  RsHealthIndicator *health;
  RsBanner *banner;
  RsLivePage *live_page;
  RsReplayPage *replay_page;
  RsCalibPage *calib_page;
  RsModelPage *model_page;

  GSettings *settings;
  RsLiveController *live;
  RsSim *sim;
  RsCalibrationSet calibs; /* what the live views are corrected with */
  char *library;
  char *want_port; /* select this port when it appears */
  guint record_timer, countdown_timer;
  double retry_in_s;
  gint64 retry_at_us;
  gboolean updating_ports;
  RsSourceState last_state;
};

G_DEFINE_FINAL_TYPE (RsWindow, rs_window, GTK_TYPE_APPLICATION_WINDOW)

/* ---- banner messages ------------------------------------------------------ */

static void
show_error (RsWindow *self, const GError *err, const char *action_label, const char *action)
{
  rs_banner_show (self->banner, RS_BANNER_ERROR, err->message, action_label, action);
}

/* Turn an error into the banner with the action that fixes it. */
static void
report_link_error (RsWindow *self, const GError *err)
{
  if (err->domain == RS_SERIAL_ERROR)
    {
      switch (err->code)
        {
        case RS_SERIAL_ERROR_PERMISSION:
          /* the core's message names the dialout group and the command */
          show_error (self, err, "Try again", "win.connect");
          return;
        case RS_SERIAL_ERROR_NOT_FOUND:
          show_error (self, err, "Refresh ports", "win.refresh-ports");
          return;
        default:
          show_error (self, err, "Try again", "win.connect");
          return;
        }
    }
  if (err->domain == RS_LINK_ERROR)
    {
      switch (err->code)
        {
        case RS_LINK_ERROR_WRONG_BAUD:
        case RS_LINK_ERROR_SILENT:
          rs_banner_show (self->banner, RS_BANNER_WARNING, err->message, "Reconnect", "win.reconnect");
          return;
        case RS_LINK_ERROR_PORT_LOST:
          /* the countdown takes over (update_countdown) */
          return;
        }
    }
  if (err->domain == RS_STORE_ERROR)
    {
      g_autofree char *msg = NULL;
      if (err->code == RS_STORE_ERROR_FULL)
        msg = g_strdup_printf ("Disk full: recording stopped, everything recorded until now is "
                               "kept. Free some space, then press Record again. (%s)", err->message);
      else
        msg = g_strdup_printf ("Recording stopped, the data written so far is kept: %s", err->message);
      rs_banner_show (self->banner, RS_BANNER_ERROR, msg, NULL, NULL);
      return;
    }
  show_error (self, err, NULL, NULL);
}

static gboolean
update_countdown (gpointer data)
{
  RsWindow *self = data;
  if (rs_live_controller_get_state (self->live) != RS_SOURCE_STATE_RECONNECTING)
    {
      self->countdown_timer = 0;
      return G_SOURCE_REMOVE;
    }
  double left = self->retry_in_s - (g_get_monotonic_time () - self->retry_at_us) / 1e6;
  RsLinkSource *link = rs_live_controller_get_link (self->live);
  g_autofree char *msg = g_strdup_printf (
      "The port %s is gone (unplugged?): reconnecting in %.1f s to the same adapter, "
      "whatever name it comes back under. The session is kept.",
      link ? rs_link_source_get_path (link) : "", MAX (left, 0.0));
  rs_banner_show (self->banner, RS_BANNER_WARNING, msg, "Disconnect", "win.connect");
  return G_SOURCE_CONTINUE;
}

/* ---- header bar state ------------------------------------------------------ */

static void
set_action_enabled (RsWindow *self, const char *name, gboolean on)
{
  GAction *a = g_action_map_lookup_action (G_ACTION_MAP (self), name);
  if (a)
    g_simple_action_set_enabled (G_SIMPLE_ACTION (a), on);
}

static void
update_record_label (RsWindow *self)
{
  if (rs_live_controller_is_recording (self->live))
    {
      int s = (int) rs_live_controller_get_recording_time (self->live);
      g_autofree char *t = g_strdup_printf ("%02d:%02d:%02d", s / 3600, s / 60 % 60, s % 60);
      gtk_label_set_text (GTK_LABEL (self->record_label), t);
      gtk_widget_add_css_class (self->record_button, "rs-recording");
    }
  else
    {
      gtk_label_set_text (GTK_LABEL (self->record_label), "Record");
      gtk_widget_remove_css_class (self->record_button, "rs-recording");
    }
}

static gboolean
on_record_tick (gpointer data)
{
  RsWindow *self = data;
  update_record_label (self);
  if (!rs_live_controller_is_recording (self->live))
    {
      self->record_timer = 0;
      return G_SOURCE_REMOVE;
    }
  return G_SOURCE_CONTINUE;
}

static void
update_header (RsWindow *self)
{
  gboolean connected = rs_live_controller_is_connected (self->live);
  gtk_button_set_label (GTK_BUTTON (self->connect_button), connected ? "Disconnect" : "Connect");
  if (connected)
    gtk_widget_remove_css_class (self->connect_button, "suggested-action");
  else
    gtk_widget_add_css_class (self->connect_button, "suggested-action");
  gtk_widget_set_sensitive (self->port_dropdown, !connected);
  gtk_widget_set_sensitive (self->baud_dropdown, !connected);
  set_action_enabled (self, "record", connected);
  GAction *rec = g_action_map_lookup_action (G_ACTION_MAP (self), "record");
  g_simple_action_set_state (G_SIMPLE_ACTION (rec),
                             g_variant_new_boolean (rs_live_controller_is_recording (self->live)));
  update_record_label (self);
  RsLinkHealth h;
  gboolean have = rs_live_controller_get_health (self->live, &h);
  rs_health_indicator_set (self->health, rs_live_controller_get_state (self->live),
                           have ? &h : NULL);
}

static void
on_live_changed (RsLiveController *c, RsWindow *self)
{
  RsSourceState st = rs_live_controller_get_state (self->live);
  if (st != self->last_state)
    {
      if (st == RS_SOURCE_STATE_LIVE && self->last_state == RS_SOURCE_STATE_RECONNECTING)
        rs_banner_show (self->banner, RS_BANNER_INFO, "Reconnected: the gap is marked in the session.",
                        NULL, NULL);
      if (st == RS_SOURCE_STATE_RECONNECTING && !self->countdown_timer)
        {
          RsLinkHealth h;
          self->retry_in_s = rs_live_controller_get_health (self->live, &h) ? h.retry_in_s : 0.25;
          self->retry_at_us = g_get_monotonic_time ();
          update_countdown (self);
          self->countdown_timer = g_timeout_add (100, update_countdown, self);
        }
      self->last_state = st;
    }
  const GError *err = rs_live_controller_get_error (self->live);
  if (err)
    report_link_error (self, err);
  update_header (self);
}

static void
on_live_health (RsLiveController *c, RsWindow *self)
{
  RsLinkHealth h;
  if (rs_live_controller_get_health (self->live, &h) && h.retry_in_s > 0)
    {
      self->retry_in_s = h.retry_in_s;
      self->retry_at_us = g_get_monotonic_time ();
    }
  update_header (self);
}

static void
on_live_samples (RsLiveController *c, gconstpointer samples, guint n, RsWindow *self)
{
  rs_live_page_push (self->live_page, samples, n);
  rs_calib_page_push_live (self->calib_page, samples, n);
}

/* ---- ports ---------------------------------------------------------------- */

static void
select_port (RsWindow *self, const char *path)
{
  guint i = rs_live_controller_find_port (self->live, path);
  if (i != G_MAXUINT)
    {
      self->updating_ports = TRUE;
      gtk_drop_down_set_selected (GTK_DROP_DOWN (self->port_dropdown), i);
      self->updating_ports = FALSE;
    }
}

static void
on_ports_changing (RsLiveController *c, RsWindow *self)
{
  self->updating_ports = TRUE;
}

static void
on_ports_changed (RsLiveController *c, RsWindow *self)
{
  self->updating_ports = FALSE;
  /* keep the choice by path across hot-plug */
  if (self->want_port)
    select_port (self, self->want_port);
  gtk_widget_set_tooltip_text (self->port_dropdown,
                               g_list_model_get_n_items (rs_live_controller_get_port_labels (c))
                                 ? "Serial port (updates when adapters are plugged in)"
                                 : "No serial port found: plug the radio's USB adapter in");
}

static void
on_port_selected (GObject *dd, GParamSpec *ps, RsWindow *self)
{
  if (self->updating_ports)
    return;
  const char *path = rs_live_controller_get_port_path (
      self->live, gtk_drop_down_get_selected (GTK_DROP_DOWN (dd)));
  if (path)
    {
      g_free (self->want_port);
      self->want_port = g_strdup (path);
    }
}

static guint
chosen_baud (RsWindow *self)
{
  guint i = gtk_drop_down_get_selected (GTK_DROP_DOWN (self->baud_dropdown));
  return i < G_N_ELEMENTS (bauds) ? bauds[i] : 9600;
}

static void
select_baud (RsWindow *self, guint baud)
{
  for (guint i = 0; i < G_N_ELEMENTS (bauds); i++)
    if (bauds[i] == baud)
      gtk_drop_down_set_selected (GTK_DROP_DOWN (self->baud_dropdown), i);
}

gboolean
rs_window_connect (RsWindow *self, const char *path, guint baud)
{
  if (baud)
    select_baud (self, baud);
  else
    baud = chosen_baud (self);
  /* ptys and symlinks are not listed: offer this one from now on */
  if (rs_live_controller_find_port (self->live, path) == G_MAXUINT)
    rs_live_controller_add_port (self->live, path, NULL);
  g_free (self->want_port);
  self->want_port = g_strdup (path);
  select_port (self, path);
  rs_banner_hide (self->banner);
  rs_live_page_clear (self->live_page);
  g_autoptr (GError) err = NULL;
  if (!rs_live_controller_connect (self->live, path, baud, &err))
    {
      report_link_error (self, err);
      return FALSE;
    }
  if (self->settings)
    {
      g_settings_set_string (self->settings, "last-port", path);
      g_settings_set_uint (self->settings, "last-baud", baud);
    }
  rs_window_show_page (self, "live");
  return TRUE;
}

/* ---- actions ------------------------------------------------------------- */

static void
act_connect (GSimpleAction *a, GVariant *p, gpointer data)
{
  RsWindow *self = data;
  if (rs_live_controller_is_connected (self->live))
    {
      rs_live_controller_disconnect (self->live);
      rs_banner_hide (self->banner);
      return;
    }
  const char *path = rs_live_controller_get_port_path (
      self->live, gtk_drop_down_get_selected (GTK_DROP_DOWN (self->port_dropdown)));
  if (!path)
    {
      rs_banner_show (self->banner, RS_BANNER_WARNING,
                      "No serial port to connect to: plug the radio's USB adapter in, or start "
                      "the emulated rig with 'rigscope --sim'.", "Refresh ports", "win.refresh-ports");
      return;
    }
  g_autofree char *copy = g_strdup (path);
  rs_window_connect (self, copy, 0);
}

static void
act_reconnect (GSimpleAction *a, GVariant *p, gpointer data)
{
  RsWindow *self = data;
  rs_live_controller_disconnect (self->live);
  act_connect (a, p, data);
}

static void
act_refresh_ports (GSimpleAction *a, GVariant *p, gpointer data)
{
  RsWindow *self = data;
  rs_live_controller_refresh_ports (self->live);
  rs_banner_hide (self->banner);
}

static void
act_record (GSimpleAction *a, GVariant *p, gpointer data)
{
  RsWindow *self = data;
  g_autoptr (GError) err = NULL;
  if (rs_live_controller_is_recording (self->live))
    {
      if (!rs_live_controller_stop_recording (self->live, &err))
        report_link_error (self, err);
      else
        {
          g_autofree char *msg = g_strdup_printf ("Session %" G_GINT64_FORMAT " saved in %s",
                                                  rs_live_controller_get_session (self->live),
                                                  rs_live_controller_get_db_path (self->live));
          rs_banner_show (self->banner, RS_BANNER_INFO, msg, "Replay it", "win.replay-last");
          rs_replay_page_refresh (self->replay_page);
        }
    }
  else if (!rs_live_controller_start_recording (self->live, rs_window_get_library (self), NULL, &err))
    report_link_error (self, err);
  else if (!self->record_timer)
    self->record_timer = g_timeout_add_seconds (1, on_record_tick, self);
  update_header (self);
}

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

static void
act_dismiss (GSimpleAction *a, GVariant *p, gpointer data)
{
  rs_banner_hide (RS_WINDOW (data)->banner);
}

/* ---- the emulated rig -------------------------------------------------- */

static void
on_sim_ready (RsSim *sim, RsWindow *self)
{
  const char *link = rs_sim_get_link (sim);
  g_autofree char *label = g_strdup_printf ("%s — emulated rig", link);
  rs_live_controller_add_port (self->live, link, label);
  rs_window_connect (self, link, 9600);
}

static void
on_sim_exited (RsSim *sim, const char *why, RsWindow *self)
{
  rs_banner_show (self->banner, RS_BANNER_ERROR, why, "Start it again", "win.start-sim");
  g_clear_object (&self->sim);
}

void
rs_window_start_sim (RsWindow *self, const char *scenario)
{
  rs_window_start_sim_full (self, scenario, NULL);
}

void
rs_window_stop_sim (RsWindow *self)
{
  rs_live_controller_disconnect (self->live);
  if (self->sim)
    {
      g_signal_handlers_disconnect_by_data (self->sim, self);
      rs_sim_stop (self->sim);
      g_clear_object (&self->sim);
    }
}

void
rs_window_start_sim_full (RsWindow *self, const char *scenario, const char *const *extra)
{
  if (self->sim)
    return;
  const char *env = g_getenv ("RIGSCOPE_LINK");
  g_autofree char *link = env && *env ? g_strdup (env) : g_strdup ("/tmp/rig0");
  g_autoptr (GError) err = NULL;
  self->sim = rs_sim_start (link, scenario, extra, &err);
  if (!self->sim)
    {
      rs_banner_show (self->banner, RS_BANNER_ERROR, err->message, NULL, NULL);
      return;
    }
  g_signal_connect (self->sim, "ready", G_CALLBACK (on_sim_ready), self);
  g_signal_connect (self->sim, "exited", G_CALLBACK (on_sim_exited), self);
  g_autofree char *msg = g_strdup_printf ("Starting the emulated rig (%s) on %s…", scenario, link);
  rs_banner_show (self->banner, RS_BANNER_INFO, msg, NULL, NULL);
}

static void
act_start_sim (GSimpleAction *a, GVariant *p, gpointer data)
{
  rs_window_start_sim (RS_WINDOW (data), "tumble");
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
    store = rs_store_open (path, RS_STORE_OPEN_READ_ONLY, NULL); /* the replay page reports a bad library */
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
  rs_telemetry_view_set_history (v, 60 * g_settings_get_double (self->settings, "chart-history-min"));
  self->calibs.declination_deg = g_settings_get_double (self->settings, "declination-deg");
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
rs_window_class_init (RsWindowClass *klass)
{
  GObjectClass *oc = G_OBJECT_CLASS (klass);
  GtkWidgetClass *wc = GTK_WIDGET_CLASS (klass);
  oc->dispose = rs_window_dispose;
  oc->finalize = rs_window_finalize;
  GTK_WINDOW_CLASS (klass)->close_request = rs_window_close_request;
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
  rs_calibration_set_init (&self->calibs);
  self->last_state = RS_SOURCE_STATE_IDLE;
  static const GActionEntry entries[] = {
    { "connect", act_connect, NULL, NULL, NULL, { 0 } },
    { "reconnect", act_reconnect, NULL, NULL, NULL, { 0 } },
    { "refresh-ports", act_refresh_ports, NULL, NULL, NULL, { 0 } },
    { "record", act_record, NULL, "false", NULL, { 0 } },
    { "page", act_page, "s", NULL, NULL, { 0 } },
    { "pause-charts", act_pause_charts, NULL, NULL, NULL, { 0 } },
    { "replay-play", act_replay_play, NULL, NULL, NULL, { 0 } },
    { "replay-step", act_replay_step, "i", NULL, NULL, { 0 } },
    { "replay-last", act_replay_last, NULL, NULL, NULL, { 0 } },
    { "export-csv", act_export_csv, NULL, NULL, NULL, { 0 } },
    { "dismiss-banner", act_dismiss, NULL, NULL, NULL, { 0 } },
    { "start-sim", act_start_sim, NULL, NULL, NULL, { 0 } },
  };
  g_action_map_add_action_entries (G_ACTION_MAP (self), entries, G_N_ELEMENTS (entries), self);

  self->live = rs_live_controller_new ();
  gtk_drop_down_set_model (GTK_DROP_DOWN (self->port_dropdown),
                           rs_live_controller_get_port_labels (self->live));
  g_signal_connect (self->port_dropdown, "notify::selected", G_CALLBACK (on_port_selected), self);
  g_signal_connect (self->live, "changed", G_CALLBACK (on_live_changed), self);
  g_signal_connect (self->live, "health", G_CALLBACK (on_live_health), self);
  g_signal_connect (self->live, "samples", G_CALLBACK (on_live_samples), self);
  g_signal_connect (self->live, "ports-changing", G_CALLBACK (on_ports_changing), self);
  g_signal_connect (self->live, "ports-changed", G_CALLBACK (on_ports_changed), self);
  select_baud (self, 9600);
  g_signal_connect (self->calib_page, "apply", G_CALLBACK (on_calibration_applied), self);
  RsTelemetryView *view = rs_live_page_get_view (self->live_page);
  rs_telemetry_view_set_heading_func (view, rs_calibration_set_heading_func, &self->calibs);
  rs_telemetry_view_set_imu_calibration (view, rs_calibration_set_imu_func, &self->calibs);
  update_header (self);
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
          select_port (self, last);
        }
      select_baud (self, g_settings_get_uint (settings, "last-baud"));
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

RsBanner *rs_window_get_banner (RsWindow *self) { return self->banner; }
RsHealthIndicator *rs_window_get_health (RsWindow *self) { return self->health; }
RsLiveController *rs_window_get_controller (RsWindow *self) { return self->live; }
RsLivePage *rs_window_get_live_page (RsWindow *self) { return self->live_page; }

GtkWidget *
rs_window_get_page (RsWindow *self, const char *name)
{
  return gtk_stack_get_child_by_name (GTK_STACK (self->stack), name);
}

const char *
rs_window_get_record_text (RsWindow *self)
{
  return gtk_label_get_text (GTK_LABEL (self->record_label));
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
  g_print ("banner: %s\n", rs_banner_is_shown (self->banner) ? rs_banner_get_message (self->banner) : "");
  g_print ("record: %s\n", rs_window_get_record_text (self));
  g_print ("rig: %s\n", rs_live_page_get_rig_text (self->live_page));
}
