/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The window's header bar and the link behind it: the port chooser, baud,
 * connect, record with its elapsed time, the link's health, the banner's
 * messages with the action to take, and the emulated rig. */
#include "rs-window-private.h"

#include "rs-helpers.h"
#include "rs-serial.h"
#include "rs-store.h"

static const guint bauds[] = { 2400, 4800, 9600, 19200, 38400, 57600, 115200 };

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
        default: show_error (self, err, "Try again", "win.connect"); return;
        }
    }
  if (err->domain == RS_LINK_ERROR)
    {
      switch (err->code)
        {
        case RS_LINK_ERROR_WRONG_BAUD:
        case RS_LINK_ERROR_SILENT:
          rs_banner_show (self->banner, RS_BANNER_WARNING, err->message, "Reconnect",
                          "win.reconnect");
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
                               "kept. Free some space, then press Record again. (%s)",
                               err->message);
      else
        msg = g_strdup_printf ("Recording stopped, the data written so far is kept: %s",
                               err->message);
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
        rs_banner_show (self->banner, RS_BANNER_INFO,
                        "Reconnected: the gap is marked in the session.", NULL, NULL);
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
  gint64 now = g_get_monotonic_time ();
  if (rs_live_controller_get_health (self->live, &h) && h.retry_in_s > 0)
    {
      self->retry_in_s = h.retry_in_s;
      self->retry_at_us = now;
    }
  /* every other second in the background, with the views' news (a frame
   * drawn for it alone costs as much as for the charts) */
  if (!gtk_window_is_active (GTK_WINDOW (self)) && now - self->health_shown_us < 1900000)
    return;
  self->health_shown_us = now;
  update_header (self);
}

/* Live data show on the Live page while it follows and on the
 * calibration page, in a focused window; otherwise the link may hand them
 * over in fewer, larger batches. */
static void
update_background (RsWindow *self)
{
  const char *page = gtk_stack_get_visible_child_name (GTK_STACK (self->stack));
  RsTimeAxis *axis = rs_telemetry_view_get_axis (rs_live_page_get_view (self->live_page));
  gboolean shown = (!g_strcmp0 (page, "live") && rs_time_axis_get_follow (axis))
                   || !g_strcmp0 (page, "calibrate");
  rs_live_controller_set_background (self->live,
                                     !gtk_window_is_active (GTK_WINDOW (self)) || !shown);
}

static void
on_background_changed (GObject *obj, GParamSpec *ps, RsWindow *self)
{
  update_background (self);
}

static void
on_live_samples (RsLiveController *c, gconstpointer samples, guint n, RsWindow *self)
{
  rs_live_page_push (self->live_page, samples, n);
  rs_calib_page_push_live (self->calib_page, samples, n);
}

/* ---- ports ---------------------------------------------------------------- */

void
_rs_window_select_port (RsWindow *self, const char *path)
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
    _rs_window_select_port (self, self->want_port);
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

void
_rs_window_select_baud (RsWindow *self, guint baud)
{
  for (guint i = 0; i < G_N_ELEMENTS (bauds); i++)
    if (bauds[i] == baud)
      gtk_drop_down_set_selected (GTK_DROP_DOWN (self->baud_dropdown), i);
}

gboolean
rs_window_connect (RsWindow *self, const char *path, guint baud)
{
  if (baud)
    _rs_window_select_baud (self, baud);
  else
    baud = chosen_baud (self);
  /* ptys and symlinks are not listed: offer this one from now on */
  if (rs_live_controller_find_port (self->live, path) == G_MAXUINT)
    rs_live_controller_add_port (self->live, path, NULL);
  g_free (self->want_port);
  self->want_port = g_strdup (path);
  _rs_window_select_port (self, path);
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
                      "the emulated rig with 'rigscope --sim'.",
                      "Refresh ports", "win.refresh-ports");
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
  else if (!rs_live_controller_start_recording (self->live, rs_window_get_library (self), NULL,
                                                &err))
    report_link_error (self, err);
  else if (!self->record_timer)
    self->record_timer = g_timeout_add_seconds (1, on_record_tick, self);
  update_header (self);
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

/* ---- set-up ---------------------------------------------------------------- */

/* Port labels: in the header at most PORT_CHARS characters wide, cut in
 * the middle, whole in the list that opens and in a tooltip. A USB
 * adapter's label is about 50 characters and a /dev/serial/by-id/ name 60:
 * whole, they widened the window past a laptop's screen (and the charts
 * with it, which cost CPU in every frame). */
#define PORT_CHARS 20

static void
port_label_setup (GtkSignalListItemFactory *f, GtkListItem *item, gpointer ellipsize)
{
  GtkWidget *label = gtk_label_new (NULL);
  gtk_label_set_xalign (GTK_LABEL (label), 0);
  gtk_list_item_set_child (item, label);
}

static void
port_label_bind (GtkSignalListItemFactory *f, GtkListItem *item, gpointer ellipsize)
{
  GtkLabel *label = GTK_LABEL (gtk_list_item_get_child (item));
  const char *text
      = gtk_string_object_get_string (GTK_STRING_OBJECT (gtk_list_item_get_item (item)));
  gtk_label_set_text (label, text);
  /* the drop-down gives its label the minimum width: a short name's is
   * itself, a long one is cut to PORT_CHARS keeping both ends
   * ("ttyUSB0 — USB2.…, likely the radio)") */
  gboolean cut = ellipsize && g_utf8_strlen (text, -1) > PORT_CHARS;
  gtk_label_set_ellipsize (label, cut ? PANGO_ELLIPSIZE_MIDDLE : PANGO_ELLIPSIZE_NONE);
  gtk_label_set_width_chars (label, cut ? PORT_CHARS : -1);
  gtk_label_set_max_width_chars (label, cut ? PORT_CHARS : -1);
  gtk_widget_set_tooltip_text (GTK_WIDGET (label), cut ? text : NULL);
}

static GtkListItemFactory *
port_label_factory (gboolean ellipsize)
{
  GtkListItemFactory *f = gtk_signal_list_item_factory_new ();
  g_signal_connect (f, "setup", G_CALLBACK (port_label_setup), GINT_TO_POINTER (ellipsize));
  g_signal_connect (f, "bind", G_CALLBACK (port_label_bind), GINT_TO_POINTER (ellipsize));
  return f;
}

void
_rs_window_link_init (RsWindow *self)
{
  static const GActionEntry entries[] = {
    { "connect", act_connect, NULL, NULL, NULL, { 0 } },
    { "reconnect", act_reconnect, NULL, NULL, NULL, { 0 } },
    { "refresh-ports", act_refresh_ports, NULL, NULL, NULL, { 0 } },
    { "record", act_record, NULL, "false", NULL, { 0 } },
    { "dismiss-banner", act_dismiss, NULL, NULL, NULL, { 0 } },
    { "start-sim", act_start_sim, NULL, NULL, NULL, { 0 } },
  };
  g_action_map_add_action_entries (G_ACTION_MAP (self), entries, G_N_ELEMENTS (entries), self);
  self->live = rs_live_controller_new ();
  g_autoptr (GtkListItemFactory) button = port_label_factory (TRUE);
  g_autoptr (GtkListItemFactory) list = port_label_factory (FALSE);
  gtk_drop_down_set_factory (GTK_DROP_DOWN (self->port_dropdown), button);
  gtk_drop_down_set_list_factory (GTK_DROP_DOWN (self->port_dropdown), list);
  gtk_drop_down_set_model (GTK_DROP_DOWN (self->port_dropdown),
                           rs_live_controller_get_port_labels (self->live));
  g_signal_connect (self->port_dropdown, "notify::selected", G_CALLBACK (on_port_selected), self);
  g_signal_connect (self->live, "changed", G_CALLBACK (on_live_changed), self);
  g_signal_connect (self->live, "health", G_CALLBACK (on_live_health), self);
  g_signal_connect (self->live, "samples", G_CALLBACK (on_live_samples), self);
  g_signal_connect (self->live, "ports-changing", G_CALLBACK (on_ports_changing), self);
  g_signal_connect (self->live, "ports-changed", G_CALLBACK (on_ports_changed), self);
  _rs_window_select_baud (self, 9600);
  g_signal_connect (self, "notify::is-active", G_CALLBACK (on_background_changed), self);
  g_signal_connect (self->stack, "notify::visible-child-name", G_CALLBACK (on_background_changed),
                    self);
  g_signal_connect_object (rs_telemetry_view_get_axis (rs_live_page_get_view (self->live_page)),
                           "notify::follow", G_CALLBACK (on_background_changed), self, 0);
  update_background (self);
  update_header (self);
}
