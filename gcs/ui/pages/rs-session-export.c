/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-session-export.h"

#include "rs-export.h"
#include "rs-store.h"

typedef struct {
  char *db_path, *csv_path;
  gint64 session;
  RsExportOptions opts;
  GMainContext *context;        /* the caller's, where progress goes */
  RsSessionExportProgress progress;
  gpointer progress_data;
} Job;

static void
job_free (gpointer p)
{
  Job *j = p;
  g_free (j->db_path);
  g_free (j->csv_path);
  g_main_context_unref (j->context);
  g_free (j);
}

typedef struct {
  Job *job;
  GTask *task; /* a reference: the job lives as long as it */
  double fraction;
  guint64 rows;
} Tick;

static gboolean
deliver_tick (gpointer data)
{
  Tick *t = data;
  if (!g_task_get_completed (t->task))
    t->job->progress (t->fraction, t->rows, t->job->progress_data);
  return G_SOURCE_REMOVE;
}

static void
tick_free (gpointer data)
{
  Tick *t = data;
  g_object_unref (t->task);
  g_free (t);
}

/* In the export thread: hand the figures to the caller's main context. */
static void
on_progress (double fraction, guint64 rows, gpointer data)
{
  GTask *task = data;
  Job *j = g_task_get_task_data (task);
  Tick *t = g_new (Tick, 1);
  *t = (Tick) { j, g_object_ref (task), fraction, rows };
  /* always through the caller's loop, in order: g_main_context_invoke would
   * run it here, in this thread, whenever it could acquire the context (the
   * main thread between iterations), with GTK calls off the main thread and
   * an older figure queued earlier arriving after the last */
  GSource *src = g_idle_source_new ();
  g_source_set_priority (src, G_PRIORITY_DEFAULT);
  g_source_set_callback (src, deliver_tick, t, tick_free);
  g_source_attach (src, j->context);
  g_source_unref (src);
}

static void
run (GTask *task, gpointer source, gpointer data, GCancellable *cancellable)
{
  Job *j = data;
  GError *err = NULL;
  g_autofree char *path = rs_store_resolve_path (j->db_path);
  /* a connection of this thread's own: RsStore is one thread's at a time */
  g_autoptr (RsStore) store = rs_store_open (path, RS_STORE_OPEN_READ_ONLY, &err);
  RsExportSummary sum;
  if (store && rs_export_csv (store, j->session, &j->opts, j->csv_path,
                              j->progress ? on_progress : NULL, task, cancellable, &sum, &err))
    {
      guint64 *rows = g_new (guint64, 1);
      *rows = sum.rows;
      g_task_return_pointer (task, rows, g_free);
    }
  else
    g_task_return_error (task, err);
}

void
rs_session_export_async (gpointer source, const char *db_path, gint64 session, double t0,
                         double t1, const char *csv_path, GCancellable *cancellable,
                         RsSessionExportProgress progress, gpointer progress_data,
                         GAsyncReadyCallback done, gpointer user_data)
{
  g_autoptr (GTask) task = g_task_new (source, cancellable, done, user_data);
  g_task_set_source_tag (task, rs_session_export_async);
  /* the file either appears whole or not at all: a cancelled export
   * reports it as such, never as done */
  g_task_set_return_on_cancel (task, FALSE);
  Job *j = g_new0 (Job, 1);
  j->db_path = g_strdup (db_path);
  j->csv_path = g_strdup (csv_path);
  j->session = session;
  rs_export_options_init (&j->opts);
  j->opts.from = MAX (t0, 0);
  j->opts.to = t1;
  j->context = g_main_context_ref_thread_default ();
  j->progress = progress;
  j->progress_data = progress_data;
  g_task_set_task_data (task, j, job_free);
  g_task_run_in_thread (task, run);
}

gboolean
rs_session_export_finish (GAsyncResult *res, guint64 *rows, GError **error)
{
  g_return_val_if_fail (G_IS_TASK (res), FALSE);
  guint64 *n = g_task_propagate_pointer (G_TASK (res), error);
  if (!n)
    return FALSE;
  if (rows)
    *rows = *n;
  g_free (n);
  return TRUE;
}
