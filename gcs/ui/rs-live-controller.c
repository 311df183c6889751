/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-live-controller.h"

#include <string.h>

#include "rs-port-role.h"
#include "rs-serial.h"
#include "rs-store.h"

struct _RsLiveController {
  GObject parent_instance;
  RsPortMonitor *monitor;
  GtkStringList *labels;
  GPtrArray *paths; /* char*, parallel to labels */
  GPtrArray *extra; /* char* path, char* label pairs */
  RsLinkSource *link;
  gulong h_samples, h_health, h_state, h_error;
  char *db_path;
  gint64 session;
  gint64 rec_start_us;
  RsLocation location;
  gboolean background; /* rs_live_controller_set_background */
};

G_DEFINE_FINAL_TYPE (RsLiveController, rs_live_controller, G_TYPE_OBJECT)

enum { SIG_SAMPLES, SIG_HEALTH, SIG_CHANGED, SIG_PORTS_CHANGING, SIG_PORTS, N_SIGNALS };
static guint signals[N_SIGNALS];

static void
rs_live_controller_dispose (GObject *obj)
{
  RsLiveController *self = RS_LIVE_CONTROLLER (obj);
  if (self->monitor)
    g_signal_handlers_disconnect_by_data (self->monitor, self);
  rs_live_controller_disconnect (self);
  g_clear_object (&self->monitor);
  g_clear_object (&self->labels);
  g_clear_pointer (&self->paths, g_ptr_array_unref);
  g_clear_pointer (&self->extra, g_ptr_array_unref);
  g_clear_pointer (&self->db_path, g_free);
  G_OBJECT_CLASS (rs_live_controller_parent_class)->dispose (obj);
}

static void
rs_live_controller_class_init (RsLiveControllerClass *klass)
{
  G_OBJECT_CLASS (klass)->dispose = rs_live_controller_dispose;
  GType t = G_TYPE_FROM_CLASS (klass);
  signals[SIG_SAMPLES] = g_signal_new ("samples", t, G_SIGNAL_RUN_LAST, 0, NULL, NULL, NULL,
                                       G_TYPE_NONE, 2, G_TYPE_POINTER, G_TYPE_UINT);
  signals[SIG_HEALTH]
      = g_signal_new ("health", t, G_SIGNAL_RUN_LAST, 0, NULL, NULL, NULL, G_TYPE_NONE, 0);
  signals[SIG_CHANGED]
      = g_signal_new ("changed", t, G_SIGNAL_RUN_LAST, 0, NULL, NULL, NULL, G_TYPE_NONE, 0);
  signals[SIG_PORTS_CHANGING]
      = g_signal_new ("ports-changing", t, G_SIGNAL_RUN_LAST, 0, NULL, NULL, NULL, G_TYPE_NONE, 0);
  signals[SIG_PORTS]
      = g_signal_new ("ports-changed", t, G_SIGNAL_RUN_LAST, 0, NULL, NULL, NULL, G_TYPE_NONE, 0);
}

static char *
port_label (const RsPortInfo *p)
{
  g_autofree char *base = g_path_get_basename (p->path);
  GString *s = g_string_new (p->pty ? p->path : base);
  /* a built-in UART's description is its own name: say it once */
  if (p->description && *p->description && strcmp (p->description, s->str) != 0)
    g_string_append_printf (s, " — %s", p->description);
  else if (p->pty)
    g_string_append (s, " — pseudo-terminal");
  const rs_port_kind *k = p->usb ? rs_port_kind_lookup (p->vid, p->pid) : NULL;
  if (k && !(p->description && *p->description))
    g_string_append_printf (s, " — %s", k->chip);
  if (p->usb)
    g_string_append_printf (s, " (%04x:%04x%s%s)", p->vid, p->pid, k ? ", " : "", k ? k->hint : "");
  return g_string_free (s, FALSE);
}

void
rs_live_controller_refresh_ports (RsLiveController *self)
{
  GPtrArray *ports = self->monitor ? rs_port_monitor_get_ports (self->monitor) : NULL;
  g_autoptr (GPtrArray) labels = g_ptr_array_new_with_free_func (g_free);
  g_ptr_array_set_size (self->paths, 0);
  for (guint i = 0; ports && i < ports->len; i++)
    {
      const RsPortInfo *p = g_ptr_array_index (ports, i);
      g_ptr_array_add (self->paths, g_strdup (p->path));
      g_ptr_array_add (labels, port_label (p));
    }
  /* ptys are not listed by libserialport: offer the known ones that exist */
  for (guint i = 0; i + 1 < self->extra->len; i += 2)
    {
      const char *path = g_ptr_array_index (self->extra, i);
      if (!g_file_test (path, G_FILE_TEST_EXISTS)
          || rs_live_controller_find_port (self, path) != G_MAXUINT)
        continue;
      g_ptr_array_add (self->paths, g_strdup (path));
      g_ptr_array_add (labels, g_strdup (g_ptr_array_index (self->extra, i + 1)));
    }
  /* a drop-down loses its selection when its list is replaced: only when
   * something changed, and with "ports-changing" first so the window can
   * tell that from a user's choice */
  guint old = g_list_model_get_n_items (G_LIST_MODEL (self->labels));
  gboolean same = old == labels->len;
  for (guint i = 0; same && i < old; i++)
    same
        = g_str_equal (gtk_string_list_get_string (self->labels, i), g_ptr_array_index (labels, i));
  if (same)
    return;
  g_ptr_array_add (labels, NULL);
  g_signal_emit (self, signals[SIG_PORTS_CHANGING], 0);
  gtk_string_list_splice (self->labels, 0, old, (const char *const *) labels->pdata);
  g_signal_emit (self, signals[SIG_PORTS], 0);
}

static void
on_ports_changed (RsPortMonitor *m, RsLiveController *self)
{
  rs_live_controller_refresh_ports (self);
}

static void
rs_live_controller_init (RsLiveController *self)
{
  self->labels = gtk_string_list_new (NULL);
  self->paths = g_ptr_array_new_with_free_func (g_free);
  self->extra = g_ptr_array_new_with_free_func (g_free);
  self->monitor = rs_port_monitor_new ();
  g_signal_connect (self->monitor, "changed", G_CALLBACK (on_ports_changed), self);
  /* the emulated rig's usual link and the one start-main uses */
  const char *env_link = g_getenv ("RIGSCOPE_LINK");
  if (env_link && *env_link)
    rs_live_controller_add_port (self, env_link, NULL);
  rs_live_controller_add_port (self, "/tmp/rig0", NULL);
}

RsLiveController *
rs_live_controller_new (void)
{
  RsLiveController *self = g_object_new (RS_TYPE_LIVE_CONTROLLER, NULL);
  rs_live_controller_refresh_ports (self);
  return self;
}

GListModel *
rs_live_controller_get_port_labels (RsLiveController *self)
{
  return G_LIST_MODEL (self->labels);
}

const char *
rs_live_controller_get_port_path (RsLiveController *self, guint index)
{
  return index < self->paths->len ? g_ptr_array_index (self->paths, index) : NULL;
}

guint
rs_live_controller_find_port (RsLiveController *self, const char *path)
{
  for (guint i = 0; path && i < self->paths->len; i++)
    if (g_str_equal (g_ptr_array_index (self->paths, i), path))
      return i;
  return G_MAXUINT;
}

void
rs_live_controller_add_port (RsLiveController *self, const char *path, const char *label)
{
  /* a known path is offered again (it may exist only now: the emulated rig's
   * pty appears when it starts) and takes the new label if there is one */
  guint i = 0;
  while (i + 1 < self->extra->len && !g_str_equal (g_ptr_array_index (self->extra, i), path))
    i += 2;
  if (i + 1 >= self->extra->len)
    {
      g_ptr_array_add (self->extra, g_strdup (path));
      g_ptr_array_add (self->extra,
                       label ? g_strdup (label) : g_strdup_printf ("%s — pseudo-terminal", path));
    }
  else if (label)
    {
      g_free (g_ptr_array_index (self->extra, i + 1));
      g_ptr_array_index (self->extra, i + 1) = g_strdup (label);
    }
  rs_live_controller_refresh_ports (self);
}

/* ---- the link -------------------------------------------------------------- */

static void
on_samples (RsSource *src, gconstpointer samples, guint n, RsLiveController *self)
{
  g_signal_emit (self, signals[SIG_SAMPLES], 0, samples, n);
}

static void
on_health (RsSource *src, RsLiveController *self)
{
  g_signal_emit (self, signals[SIG_HEALTH], 0);
}

static void
on_notify (GObject *src, GParamSpec *ps, RsLiveController *self)
{
  if (self->link && !rs_link_source_is_recording (self->link) && self->session)
    self->rec_start_us = 0; /* the recording stopped by itself (disk full) */
  g_signal_emit (self, signals[SIG_CHANGED], 0);
}

/* The views take batches every 50 ms: reading the port every 20 ms spares
 * a wake-up per byte from the emulated rig's pty. In the background the
 * views show news every 2 s at most (rs-telemetry-view.c), the link's
 * health once a second. */
static void
apply_pace (RsLiveController *self, RsLinkSource *link)
{
  rs_link_source_set_read_pace (link, self->background ? 50 : 20);
  rs_link_source_set_publish_interval (link, self->background ? 250 : 50);
}

void
rs_live_controller_set_background (RsLiveController *self, gboolean background)
{
  g_return_if_fail (RS_IS_LIVE_CONTROLLER (self));
  if (self->background == !!background)
    return;
  self->background = !!background;
  if (self->link)
    apply_pace (self, self->link);
}

gboolean
rs_live_controller_connect (RsLiveController *self, const char *path, guint baud, GError **error)
{
  g_return_val_if_fail (path && *path, FALSE);
  rs_live_controller_disconnect (self);
  RsLinkSource *link = rs_link_source_new (path, baud);
  apply_pace (self, link);
  if (!rs_link_source_start (link, error))
    {
      g_object_unref (link);
      g_signal_emit (self, signals[SIG_CHANGED], 0);
      return FALSE;
    }
  self->link = link;
  /* nobody chooses a port while connected: no listing every second */
  rs_port_monitor_set_paused (self->monitor, TRUE);
  self->h_samples = g_signal_connect (link, "samples", G_CALLBACK (on_samples), self);
  self->h_health = g_signal_connect (link, "health", G_CALLBACK (on_health), self);
  self->h_state = g_signal_connect (link, "notify::state", G_CALLBACK (on_notify), self);
  self->h_error = g_signal_connect (link, "notify::error", G_CALLBACK (on_notify), self);
  g_signal_emit (self, signals[SIG_CHANGED], 0);
  return TRUE;
}

void
rs_live_controller_disconnect (RsLiveController *self)
{
  if (!self->link)
    return;
  RsLinkSource *link = g_steal_pointer (&self->link);
  g_clear_signal_handler (&self->h_samples, link);
  g_clear_signal_handler (&self->h_health, link);
  g_clear_signal_handler (&self->h_state, link);
  g_clear_signal_handler (&self->h_error, link);
  /* stopping closes the recording first: its data is kept */
  rs_link_source_stop (link);
  g_object_unref (link);
  self->rec_start_us = 0;
  if (self->monitor)
    rs_port_monitor_set_paused (self->monitor, FALSE);
  g_signal_emit (self, signals[SIG_CHANGED], 0);
}

RsLinkSource *
rs_live_controller_get_link (RsLiveController *self)
{
  return self->link;
}

gboolean
rs_live_controller_is_connected (RsLiveController *self)
{
  return self->link != NULL;
}

RsSourceState
rs_live_controller_get_state (RsLiveController *self)
{
  return self->link ? rs_source_get_state (RS_SOURCE (self->link)) : RS_SOURCE_STATE_IDLE;
}

gboolean
rs_live_controller_get_health (RsLiveController *self, RsLinkHealth *out)
{
  return self->link && rs_source_get_health (RS_SOURCE (self->link), out);
}

const GError *
rs_live_controller_get_error (RsLiveController *self)
{
  return self->link ? rs_source_get_error (RS_SOURCE (self->link)) : NULL;
}

/* ---- recording ------------------------------------------------------------- */

void
rs_live_controller_set_location (RsLiveController *self, const RsLocation *where)
{
  if (where && where->known)
    self->location = *where;
  else
    memset (&self->location, 0, sizeof self->location);
}

gboolean
rs_live_controller_start_recording (RsLiveController *self, const char *db_path, const char *notes,
                                    GError **error)
{
  if (!self->link)
    {
      g_set_error (error, G_IO_ERROR, G_IO_ERROR_NOT_CONNECTED,
                   "Connect to the rig first: there is nothing to record");
      return FALSE;
    }
  g_free (self->db_path);
  self->db_path = rs_store_resolve_path (db_path);
  gint64 id = 0;
  rs_link_source_set_location (self->link, &self->location);
  if (!rs_link_source_start_recording (self->link, self->db_path, notes, &id, error))
    return FALSE;
  self->session = id;
  self->rec_start_us = g_get_monotonic_time ();
  g_signal_emit (self, signals[SIG_CHANGED], 0);
  return TRUE;
}

gboolean
rs_live_controller_stop_recording (RsLiveController *self, GError **error)
{
  self->rec_start_us = 0;
  gboolean ok = TRUE;
  if (self->link && rs_link_source_is_recording (self->link))
    ok = rs_link_source_stop_recording (self->link, error);
  g_signal_emit (self, signals[SIG_CHANGED], 0);
  return ok;
}

gboolean
rs_live_controller_is_recording (RsLiveController *self)
{
  return self->link && rs_link_source_is_recording (self->link);
}

double
rs_live_controller_get_recording_time (RsLiveController *self)
{
  if (!rs_live_controller_is_recording (self) || !self->rec_start_us)
    return 0;
  return (g_get_monotonic_time () - self->rec_start_us) / 1e6;
}

gint64
rs_live_controller_get_session (RsLiveController *self)
{
  return self->session;
}

const char *
rs_live_controller_get_db_path (RsLiveController *self)
{
  return self->db_path;
}
