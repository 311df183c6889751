/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-replay-page.h"

#include <math.h>
#include <string.h>

#include "rs-banner.h"
#include "rs-chart-toolbar.h"
#include "rs-replay.h"
#include "rs-export.h"
#include "rs-session-list.h"
#include "rs-store.h"

static const double speeds[] = { 0.1, 0.25, 0.5, 1, 2, 5, 10, 20, 50 };
#define SPEED_1X 3

struct _RsReplayPage {
  GtkWidget parent_instance;
  GtkWidget *paned;
  RsSessionList *sessions;
  RsBanner *banner;
  RsChartToolbar *toolbar;
  GtkWidget *play, *back, *fwd, *speed, *scale, *pos_label, *export_button, *title, *notes;
  GtkWidget *delete_button;
  GtkWidget *export_box, *export_bar;
  RsTelemetryView *view;

  char *db_path;
  RsStore *store;
  RsReplaySource *replay;
  gint64 session;
  gboolean updating;
  char pos_text[64];
  GCancellable *export_cancel; /* while an export runs */
  double export_fraction;
  /* what the page shows, for its properties */
  gboolean playing;
  double position, duration;
};

G_DEFINE_FINAL_TYPE (RsReplayPage, rs_replay_page, GTK_TYPE_WIDGET)

enum {
  PROP_0,
  PROP_PLAYING,
  PROP_POSITION,
  PROP_POSITION_TEXT,
  PROP_DURATION,
  PROP_EXPORTING,
  PROP_EXPORT_FRACTION,
  N_PROPS
};
static GParamSpec *props[N_PROPS];

static void
set_playing (RsReplayPage *self, gboolean playing)
{
  if (self->playing == playing)
    return;
  self->playing = playing;
  g_object_notify_by_pspec (G_OBJECT (self), props[PROP_PLAYING]);
}

static void
set_position (RsReplayPage *self, double position)
{
  if (self->position == position)
    return;
  self->position = position;
  g_object_notify_by_pspec (G_OBJECT (self), props[PROP_POSITION]);
}

static void
set_duration (RsReplayPage *self, double duration)
{
  if (self->duration == duration)
    return;
  self->duration = duration;
  g_object_notify_by_pspec (G_OBJECT (self), props[PROP_DURATION]);
}

static void
set_export_fraction (RsReplayPage *self, double fraction)
{
  if (self->export_fraction == fraction)
    return;
  self->export_fraction = fraction;
  g_object_notify_by_pspec (G_OBJECT (self), props[PROP_EXPORT_FRACTION]);
}

static void
format_pos (char *buf, gsize len, double t)
{
  if (!(t >= 0))
    t = 0;
  int m = (int) (t / 60);
  g_snprintf (buf, len, "%d:%04.1f", m, t - 60 * m);
}

static char *
scale_format (GtkScale *scale, double value, gpointer data)
{
  char buf[32];
  format_pos (buf, sizeof buf, value);
  return g_strdup (buf);
}

static void
update_position (RsReplayPage *self)
{
  double pos = self->replay ? rs_source_get_position (RS_SOURCE (self->replay)) : 0;
  double dur = self->replay ? rs_source_get_duration (RS_SOURCE (self->replay)) : 0;
  char a[32], b[32], text[sizeof self->pos_text];
  format_pos (a, sizeof a, pos);
  format_pos (b, sizeof b, dur);
  g_snprintf (text, sizeof text, "%s / %s", a, b);
  if (strcmp (text, self->pos_text) != 0)
    {
      memcpy (self->pos_text, text, sizeof text);
      gtk_label_set_text (GTK_LABEL (self->pos_label), self->pos_text);
      g_object_notify_by_pspec (G_OBJECT (self), props[PROP_POSITION_TEXT]);
    }
  self->updating = TRUE;
  gtk_range_set_value (GTK_RANGE (self->scale), pos);
  self->updating = FALSE;
  for (guint i = 0; i < RS_N_CHARTS; i++)
    rs_strip_chart_set_cursor (rs_telemetry_view_get_chart (self->view, i), pos);
  set_position (self, pos);
}

static void
update_controls (RsReplayPage *self)
{
  gboolean have = self->replay != NULL;
  gboolean playing
      = have && rs_source_get_state (RS_SOURCE (self->replay)) == RS_SOURCE_STATE_REPLAYING;
  gtk_button_set_icon_name (GTK_BUTTON (self->play), playing ? "media-playback-pause-symbolic"
                                                             : "media-playback-start-symbolic");
  gtk_widget_set_tooltip_text (self->play, playing ? "Pause (Ctrl+P)" : "Play (Ctrl+P)");
  set_playing (self, playing);
  for (GtkWidget *w = gtk_widget_get_first_child (gtk_widget_get_parent (self->play)); w;
       w = gtk_widget_get_next_sibling (w))
    if (w != self->title)
      gtk_widget_set_sensitive (w, have);
}

/* Show the window of data that ends at the replay position. */
typedef struct {
  GArray *a;
} Fill;

static gboolean
collect (const rs_sample *s, gpointer data)
{
  g_array_append_val (((Fill *) data)->a, *s);
  return TRUE;
}

static void
refill (RsReplayPage *self)
{
  if (!self->replay)
    return;
  double pos = rs_source_get_position (RS_SOURCE (self->replay));
  double span = rs_time_axis_get_span (rs_telemetry_view_get_axis (self->view));
  Fill f = { g_array_new (FALSE, FALSE, sizeof (rs_sample)) };
  g_autoptr (GError) err = NULL;
  rs_telemetry_view_clear (self->view);
  if (!rs_source_read_range (RS_SOURCE (self->replay), MAX (0, pos - span), pos + 1e-9,
                             RS_KINDS_SENSORS, collect, &f, &err))
    rs_banner_show (self->banner, RS_BANNER_ERROR, err->message, NULL, NULL);
  rs_telemetry_view_push (self->view, (const rs_sample *) f.a->data, f.a->len);
  /* the right edge is the cursor, even where there is no sample; what
   * was read is shown at once (a seek, a drag of the timeline) */
  rs_telemetry_view_set_end (self->view, pos);
  rs_telemetry_view_flush (self->view);
  g_array_unref (f.a);
  update_position (self);
}

static void
on_samples (RsSource *src, gconstpointer samples, guint n, RsReplayPage *self)
{
  rs_telemetry_view_push (self->view, samples, n);
}

static void
on_position (GObject *src, GParamSpec *ps, RsReplayPage *self)
{
  rs_telemetry_view_set_end (self->view, rs_source_get_position (RS_SOURCE (self->replay)));
  update_position (self);
}

static void
on_state (GObject *src, GParamSpec *ps, RsReplayPage *self)
{
  update_controls (self);
}

static void
close_replay (RsReplayPage *self)
{
  if (!self->replay)
    return;
  g_signal_handlers_disconnect_by_data (self->replay, self);
  rs_source_pause (RS_SOURCE (self->replay), NULL);
  g_clear_object (&self->replay);
  self->session = 0;
  set_playing (self, FALSE);
  set_position (self, 0);
  set_duration (self, 0);
}

static void
add_time_marks (RsReplayPage *self, double dur)
{
  gtk_scale_clear_marks (GTK_SCALE (self->scale));
  if (!(dur > 0))
    return;
  double step = rs_nice_step (dur, 8, TRUE);
  for (double t = 0; t <= dur + 1e-9; t += step)
    {
      char buf[32];
      rs_format_time (buf, sizeof buf, t, step);
      gtk_scale_add_mark (GTK_SCALE (self->scale), t, GTK_POS_BOTTOM, buf);
    }
}

gboolean
rs_replay_page_open (RsReplayPage *self, gint64 session, GError **error)
{
  g_return_val_if_fail (RS_IS_REPLAY_PAGE (self), FALSE);
  close_replay (self);
  if (!self->store)
    {
      g_autofree char *path = rs_store_resolve_path (self->db_path);
      self->store = rs_store_open (path, RS_STORE_OPEN_READ_ONLY, error);
      if (!self->store)
        return FALSE;
    }
  self->replay = rs_replay_source_new (self->store, session, error);
  if (!self->replay)
    {
      update_controls (self);
      return FALSE;
    }
  self->session = session;
  g_signal_connect (self->replay, "samples", G_CALLBACK (on_samples), self);
  g_signal_connect (self->replay, "notify::position", G_CALLBACK (on_position), self);
  g_signal_connect (self->replay, "notify::state", G_CALLBACK (on_state), self);
  const RsSessionInfo *info = rs_replay_source_get_info (self->replay);
  double dur = rs_source_get_duration (RS_SOURCE (self->replay));
  set_duration (self, dur);
  gtk_range_set_range (GTK_RANGE (self->scale), 0, MAX (dur, 0.1));
  add_time_marks (self, dur);
  g_autofree char *title = g_strdup_printf ("Session %" G_GINT64_FORMAT "%s%s", session,
                                            info && info->notes && *info->notes ? ": " : "",
                                            info && info->notes ? info->notes : "");
  gtk_label_set_text (GTK_LABEL (self->title), title);
  rs_session_list_select (self->sessions, session);
  gtk_editable_set_text (GTK_EDITABLE (self->notes), info && info->notes ? info->notes : "");
  rs_source_set_speed (RS_SOURCE (self->replay),
                       speeds[MIN (gtk_drop_down_get_selected (GTK_DROP_DOWN (self->speed)),
                                   G_N_ELEMENTS (speeds) - 1)],
                       NULL);
  rs_banner_hide (self->banner);
  /* show the first window's worth at once, cursor at its end */
  double span = rs_time_axis_get_span (rs_telemetry_view_get_axis (self->view));
  rs_source_seek (RS_SOURCE (self->replay), MIN (span, dur), NULL);
  rs_time_axis_set_follow (rs_telemetry_view_get_axis (self->view), TRUE);
  refill (self);
  update_controls (self);
  return TRUE;
}

gboolean
rs_replay_page_open_spec (RsReplayPage *self, const char *spec, GError **error)
{
  if (!self->store)
    {
      g_autofree char *path = rs_store_resolve_path (self->db_path);
      self->store = rs_store_open (path, RS_STORE_OPEN_READ_ONLY, error);
      if (!self->store)
        return FALSE;
    }
  gint64 id = rs_store_find_session (self->store, spec, error);
  return id > 0 && rs_replay_page_open (self, id, error);
}

/* The session list took a session out to delete it: stop showing it. */
static void
on_session_removed (RsSessionList *list, gint64 id, RsReplayPage *self)
{
  if (id != self->session)
    return;
  close_replay (self);
  rs_telemetry_view_clear (self->view);
  gtk_label_set_text (GTK_LABEL (self->title), "Choose a session above");
  gtk_editable_set_text (GTK_EDITABLE (self->notes), "");
  update_controls (self);
}

gboolean
rs_replay_page_delete_session (RsReplayPage *self, GError **error)
{
  g_return_val_if_fail (RS_IS_REPLAY_PAGE (self), FALSE);
  if (!self->session)
    {
      g_set_error_literal (error, G_IO_ERROR, G_IO_ERROR_NOT_FOUND, "No session is open.");
      return FALSE;
    }
  return rs_session_list_delete (self->sessions, self->session, error);
}

RsSessionList *
rs_replay_page_get_session_list (RsReplayPage *self)
{
  return self->sessions;
}

static void
on_delete_clicked (GtkButton *b, RsReplayPage *self)
{
  g_autoptr (GError) err = NULL;
  if (!rs_replay_page_delete_session (self, &err))
    rs_banner_show (self->banner, RS_BANNER_ERROR, err->message, NULL, NULL);
}

static void
on_session_activated (RsSessionList *list, gint64 id, RsReplayPage *self)
{
  g_autoptr (GError) err = NULL;
  if (!rs_replay_page_open (self, id, &err))
    rs_banner_show (self->banner, RS_BANNER_ERROR, err->message, NULL, NULL);
}

void
rs_replay_page_refresh (RsReplayPage *self)
{
  g_autoptr (GError) err = NULL;
  /* a new connection sees sessions recorded since */
  g_clear_object (&self->store); /* a replay keeps its own reference */
  if (!rs_session_list_load (self->sessions, self->db_path, &err))
    rs_banner_show (self->banner, RS_BANNER_ERROR, err->message, "Try again", NULL);
}

void
rs_replay_page_set_library (RsReplayPage *self, const char *db_path)
{
  g_free (self->db_path);
  self->db_path = g_strdup (db_path);
  close_replay (self);
  rs_replay_page_refresh (self);
}

guint
rs_replay_page_get_n_sessions (RsReplayPage *self)
{
  return rs_session_list_get_n (self->sessions);
}

const char *
rs_replay_page_get_empty_text (RsReplayPage *self)
{
  return rs_session_list_get_empty_text (self->sessions);
}

gint64
rs_replay_page_get_session (RsReplayPage *self)
{
  return self->session;
}

/* ---- transport --------------------------------------------------------------- */

void
rs_replay_page_toggle_play (RsReplayPage *self)
{
  if (!self->replay)
    return;
  g_autoptr (GError) err = NULL;
  RsSource *src = RS_SOURCE (self->replay);
  gboolean ok;
  if (rs_source_get_state (src) == RS_SOURCE_STATE_REPLAYING)
    ok = rs_source_pause (src, &err);
  else
    {
      if (rs_source_get_state (src) == RS_SOURCE_STATE_ENDED)
        rs_telemetry_view_clear (self->view);
      rs_time_axis_set_follow (rs_telemetry_view_get_axis (self->view), TRUE);
      ok = rs_source_play (src, &err);
    }
  if (!ok)
    rs_banner_show (self->banner, RS_BANNER_ERROR, err->message, NULL, NULL);
  update_controls (self);
}

void
rs_replay_page_set_speed (RsReplayPage *self, double speed)
{
  for (guint i = 0; i < G_N_ELEMENTS (speeds); i++)
    if (fabs (speeds[i] - speed) < 1e-9)
      gtk_drop_down_set_selected (GTK_DROP_DOWN (self->speed), i);
}

void
rs_replay_page_seek (RsReplayPage *self, double t)
{
  if (!self->replay)
    return;
  g_autoptr (GError) err = NULL;
  if (!rs_source_seek (RS_SOURCE (self->replay), t, &err))
    {
      rs_banner_show (self->banner, RS_BANNER_ERROR, err->message, NULL, NULL);
      return;
    }
  rs_time_axis_set_follow (rs_telemetry_view_get_axis (self->view), TRUE);
  refill (self);
}

void
rs_replay_page_step (RsReplayPage *self, int n)
{
  if (!self->replay || n == 0)
    return;
  rs_source_step (RS_SOURCE (self->replay), n);
  rs_time_axis_set_follow (rs_telemetry_view_get_axis (self->view), TRUE);
  refill (self);
  update_controls (self);
}

static void
on_scale_changed (GtkRange *r, RsReplayPage *self)
{
  if (!self->updating)
    rs_replay_page_seek (self, gtk_range_get_value (r));
}

static void
on_speed (GObject *dd, GParamSpec *ps, RsReplayPage *self)
{
  guint i = gtk_drop_down_get_selected (GTK_DROP_DOWN (dd));
  if (self->replay && i < G_N_ELEMENTS (speeds))
    rs_source_set_speed (RS_SOURCE (self->replay), speeds[i], NULL);
}

static void
on_play_clicked (GtkButton *b, RsReplayPage *self)
{
  rs_replay_page_toggle_play (self);
}

static void
on_back_clicked (GtkButton *b, RsReplayPage *self)
{
  rs_replay_page_step (self, -1);
}

static void
on_fwd_clicked (GtkButton *b, RsReplayPage *self)
{
  rs_replay_page_step (self, 1);
}

/* ---- export ----------------------------------------------------------------- */

static void
show_export_progress (RsReplayPage *self, gboolean running)
{
  gtk_widget_set_visible (self->export_box, running);
  gtk_widget_set_sensitive (self->export_button, !running);
  if (running)
    {
      gtk_progress_bar_set_fraction (GTK_PROGRESS_BAR (self->export_bar), 0);
      gtk_progress_bar_set_text (GTK_PROGRESS_BAR (self->export_bar), "Exporting…");
    }
}

static void
on_export_progress (double fraction, guint64 rows, gpointer data)
{
  RsReplayPage *self = data;
  char text[64];
  if (!self->paned)
    return; /* disposed while exporting */
  g_snprintf (text, sizeof text, "Exporting: %.0f %% (%" G_GUINT64_FORMAT " rows)", 100 * fraction,
              rows);
  gtk_progress_bar_set_fraction (GTK_PROGRESS_BAR (self->export_bar), fraction);
  gtk_progress_bar_set_text (GTK_PROGRESS_BAR (self->export_bar), text);
  set_export_fraction (self, fraction);
}

static void
on_range_exported (GObject *src, GAsyncResult *res, gpointer data)
{
  GTask *outer = data;
  RsReplayPage *self = g_task_get_source_object (outer);
  GError *err = NULL;
  g_clear_object (&self->export_cancel);
  g_object_notify_by_pspec (G_OBJECT (self), props[PROP_EXPORTING]);
  if (self->paned)
    show_export_progress (self, FALSE);
  RsExportSummary sum;
  if (rs_export_finish (res, &sum, &err))
    g_task_return_int (outer, (gssize) MIN (sum.rows, (guint64) G_MAXSSIZE));
  else
    g_task_return_error (outer, err);
  g_object_unref (outer);
}

void
rs_replay_page_export_range (RsReplayPage *self, double t0, double t1, const char *csv_path,
                             GAsyncReadyCallback done, gpointer user_data)
{
  GTask *task = g_task_new (self, NULL, done, user_data);
  if (!self->replay)
    {
      g_task_return_new_error (task, G_IO_ERROR, G_IO_ERROR_FAILED,
                               "Open a session first: there is nothing to export");
      g_object_unref (task);
      return;
    }
  if (self->export_cancel)
    {
      g_task_return_new_error (task, G_IO_ERROR, G_IO_ERROR_BUSY,
                               "An export is running: wait for it to finish, or cancel it");
      g_object_unref (task);
      return;
    }
  /* the core's exporter in a thread of its own: the page stays live and
   * shows how far it got */
  self->export_cancel = g_cancellable_new ();
  g_object_notify_by_pspec (G_OBJECT (self), props[PROP_EXPORTING]);
  set_export_fraction (self, 0);
  show_export_progress (self, TRUE);
  RsExportOptions opts;
  rs_export_options_init (&opts);
  opts.from = MAX (t0, 0);
  opts.to = t1;
  /* the page lives as long as the task (its source), so as the progress */
  rs_export_async (self->db_path, self->session, &opts, csv_path, on_export_progress, self,
                   self->export_cancel, on_range_exported, task);
}

gboolean
rs_replay_page_export_finish (RsReplayPage *self, GAsyncResult *res, guint64 *rows, GError **error)
{
  g_return_val_if_fail (g_task_is_valid (res, self), FALSE);
  gssize n = g_task_propagate_int (G_TASK (res), error);
  if (n < 0)
    return FALSE;
  if (rows)
    *rows = (guint64) n;
  return TRUE;
}

void
rs_replay_page_cancel_export (RsReplayPage *self)
{
  if (self->export_cancel)
    g_cancellable_cancel (self->export_cancel);
}

static void
on_export_cancel_clicked (GtkButton *b, RsReplayPage *self)
{
  rs_replay_page_cancel_export (self);
}

static void
on_exported (GObject *src, GAsyncResult *res, gpointer path)
{
  RsReplayPage *self = RS_REPLAY_PAGE (src);
  g_autoptr (GError) err = NULL;
  guint64 rows = 0;
  if (rs_replay_page_export_finish (self, res, &rows, &err))
    {
      g_autofree char *msg = g_strdup_printf ("Exported %" G_GUINT64_FORMAT " rows to %s (SI "
                                              "units, named in the header)",
                                              rows, (char *) path);
      rs_banner_show (self->banner, RS_BANNER_INFO, msg, NULL, NULL);
    }
  else if (g_error_matches (err, G_IO_ERROR, G_IO_ERROR_CANCELLED))
    rs_banner_show (self->banner, RS_BANNER_INFO, err->message, NULL, NULL);
  else
    rs_banner_show (self->banner, RS_BANNER_ERROR, err->message, NULL, NULL);
  g_free (path);
}

static void
on_export_file (GtkNativeDialog *dialog, int response, RsReplayPage *self)
{
  if (response == GTK_RESPONSE_ACCEPT)
    {
      g_autoptr (GFile) file = gtk_file_chooser_get_file (GTK_FILE_CHOOSER (dialog));
      char *path = g_file_get_path (file);
      double t0, t1;
      rs_time_axis_get_range (rs_telemetry_view_get_axis (self->view), &t0, &t1);
      rs_replay_page_export_range (self, t0, t1, path, on_exported, path);
    }
  g_object_unref (dialog);
}

void
rs_replay_page_export_visible (RsReplayPage *self)
{
  if (!self->replay)
    {
      rs_banner_show (self->banner, RS_BANNER_WARNING,
                      "Open a session first: there is nothing to export", NULL, NULL);
      return;
    }
  GtkWindow *top = GTK_WINDOW (gtk_widget_get_root (GTK_WIDGET (self)));
  GtkFileChooserNative *fc = gtk_file_chooser_native_new (
      "Export Visible Range to CSV", top, GTK_FILE_CHOOSER_ACTION_SAVE, "_Export", "_Cancel");
  double t0, t1;
  rs_time_axis_get_range (rs_telemetry_view_get_axis (self->view), &t0, &t1);
  g_autofree char *name = g_strdup_printf ("session-%" G_GINT64_FORMAT "-%.0f-%.0fs.csv",
                                           self->session, MAX (t0, 0), t1);
  gtk_file_chooser_set_current_name (GTK_FILE_CHOOSER (fc), name);
  g_signal_connect (fc, "response", G_CALLBACK (on_export_file), self);
  gtk_native_dialog_show (GTK_NATIVE_DIALOG (fc));
}

static void
on_notes_activate (GtkEntry *e, RsReplayPage *self)
{
  if (!self->session)
    return;
  g_autoptr (GError) err = NULL;
  /* the store is opened for writing only for this */
  if (!rs_session_list_set_notes (self->sessions, self->session,
                                  gtk_editable_get_text (GTK_EDITABLE (e)), &err))
    rs_banner_show (self->banner, RS_BANNER_ERROR, err->message, NULL, NULL);
  else
    rs_banner_show (self->banner, RS_BANNER_INFO, "Notes saved", NULL, NULL);
}

static void
on_export_clicked (GtkButton *b, RsReplayPage *self)
{
  rs_replay_page_export_visible (self);
}

/* ---- object ----------------------------------------------------------------- */

static void
rs_replay_page_dispose (GObject *obj)
{
  RsReplayPage *self = RS_REPLAY_PAGE (obj);
  close_replay (self);
  rs_replay_page_cancel_export (self);
  g_clear_object (&self->store);
  gtk_widget_dispose_template (GTK_WIDGET (self), RS_TYPE_REPLAY_PAGE); /* paned NULL: disposed */
  g_clear_pointer (&self->db_path, g_free);
  G_OBJECT_CLASS (rs_replay_page_parent_class)->dispose (obj);
}

static void
rs_replay_page_get_property (GObject *obj, guint id, GValue *value, GParamSpec *pspec)
{
  RsReplayPage *self = RS_REPLAY_PAGE (obj);
  switch (id)
    {
    case PROP_PLAYING: g_value_set_boolean (value, self->playing); break;
    case PROP_POSITION: g_value_set_double (value, self->position); break;
    case PROP_POSITION_TEXT: g_value_set_string (value, self->pos_text); break;
    case PROP_DURATION: g_value_set_double (value, self->duration); break;
    case PROP_EXPORTING: g_value_set_boolean (value, self->export_cancel != NULL); break;
    case PROP_EXPORT_FRACTION: g_value_set_double (value, self->export_fraction); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (obj, id, pspec);
    }
}

static void
rs_replay_page_class_init (RsReplayPageClass *klass)
{
  GtkWidgetClass *wc = GTK_WIDGET_CLASS (klass);
  GObjectClass *oc = G_OBJECT_CLASS (klass);
  oc->dispose = rs_replay_page_dispose;
  oc->get_property = rs_replay_page_get_property;
  const GParamFlags ro = G_PARAM_READABLE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS;
  props[PROP_PLAYING] = g_param_spec_boolean ("playing", NULL, NULL, FALSE, ro);
  /* the replay's position [s], 0 with no session open */
  props[PROP_POSITION] = g_param_spec_double ("position", NULL, NULL, 0, G_MAXDOUBLE, 0, ro);
  /* the time under the timeline ("1:23.4 / 10:00.0") */
  props[PROP_POSITION_TEXT] = g_param_spec_string ("position-text", NULL, NULL, "", ro);
  /* the open session's length [s], 0 with none open */
  props[PROP_DURATION] = g_param_spec_double ("duration", NULL, NULL, 0, G_MAXDOUBLE, 0, ro);
  props[PROP_EXPORTING] = g_param_spec_boolean ("exporting", NULL, NULL, FALSE, ro);
  /* how far the running (or last) export got, as its bar shows */
  props[PROP_EXPORT_FRACTION] = g_param_spec_double ("export-fraction", NULL, NULL, 0, 1, 0, ro);
  g_object_class_install_properties (oc, N_PROPS, props);
  gtk_widget_class_set_layout_manager_type (wc, GTK_TYPE_BIN_LAYOUT);
  gtk_widget_class_set_css_name (wc, "rs-replay-page");
  g_type_ensure (RS_TYPE_SESSION_LIST);
  g_type_ensure (RS_TYPE_BANNER);
  g_type_ensure (RS_TYPE_CHART_TOOLBAR);
  g_type_ensure (RS_TYPE_TELEMETRY_VIEW);
  gtk_widget_class_set_template_from_resource (wc,
                                               "/io/github/rigscope/Rigscope/ui/rs-replay-page.ui");
#define CHILD(n) gtk_widget_class_bind_template_child (wc, RsReplayPage, n)
  CHILD (paned);
  CHILD (sessions);
  CHILD (banner);
  CHILD (toolbar);
  CHILD (play);
  CHILD (back);
  CHILD (fwd);
  CHILD (speed);
  CHILD (scale);
  CHILD (pos_label);
  CHILD (export_button);
  CHILD (title);
  CHILD (notes);
  CHILD (delete_button);
  CHILD (export_box);
  CHILD (export_bar);
  CHILD (view);
#undef CHILD
#define CALLBACK(n) gtk_widget_class_bind_template_callback (wc, n)
  CALLBACK (on_session_activated);
  CALLBACK (on_session_removed);
  CALLBACK (on_back_clicked);
  CALLBACK (on_play_clicked);
  CALLBACK (on_fwd_clicked);
  CALLBACK (on_export_clicked);
  CALLBACK (on_delete_clicked);
  CALLBACK (on_export_cancel_clicked);
  CALLBACK (on_notes_activate);
#undef CALLBACK
}

static void
rs_replay_page_init (RsReplayPage *self)
{
  gtk_widget_init_template (GTK_WIDGET (self));
  gtk_drop_down_set_selected (GTK_DROP_DOWN (self->speed), SPEED_1X);
  g_signal_connect (self->speed, "notify::selected", G_CALLBACK (on_speed), self);
  gtk_scale_set_format_value_func (GTK_SCALE (self->scale), scale_format, NULL, NULL);
  g_signal_connect (self->scale, "value-changed", G_CALLBACK (on_scale_changed), self);
  rs_chart_toolbar_set_axis (self->toolbar, rs_telemetry_view_get_axis (self->view));
  for (guint i = 0; i < RS_N_CHARTS; i++)
    rs_chart_toolbar_add_chart (self->toolbar, rs_telemetry_view_get_chart (self->view, i));
  update_controls (self);
}

void
rs_replay_page_set_practical_units (RsReplayPage *self, gboolean practical)
{
  rs_telemetry_view_set_practical_units (self->view, practical);
}

RsTelemetryView *
rs_replay_page_get_view (RsReplayPage *self)
{
  return self->view;
}
