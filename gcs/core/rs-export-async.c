/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rs_export_csv in a GTask thread, its progress brought back to the
 * caller's main context (rs-export.h). */
#include "rs-export.h"

typedef struct {
  char *db_path, *csv_path;
  gint64 session;
  RsExportOptions opts;
  GMainContext *context; /* the caller's, where progress goes */
  RsExportProgressFunc progress;
  gpointer progress_data;
  RsExportSummary summary;
} Job;

static void job_free(gpointer p) {
  Job *j = p;
  g_free(j->db_path);
  g_free(j->csv_path);
  g_main_context_unref(j->context);
  g_free(j);
}

typedef struct {
  GTask *task; /* a reference: the job lives as long as it */
  double fraction;
  guint64 rows;
} Tick;

static gboolean deliver_tick(gpointer data) {
  Tick *t = data;
  Job *j = g_task_get_task_data(t->task);
  if (!g_task_get_completed(t->task))
    j->progress(t->fraction, t->rows, j->progress_data);
  return G_SOURCE_REMOVE;
}

static void tick_free(gpointer data) {
  Tick *t = data;
  g_object_unref(t->task);
  g_free(t);
}

/* In the export thread: hand the figures to the caller's main context. */
static void on_progress(double fraction, guint64 rows, gpointer data) {
  GTask *task = data;
  Job *j = g_task_get_task_data(task);
  Tick *t = g_new(Tick, 1);
  *t = (Tick){g_object_ref(task), fraction, rows};
  /* always through the caller's loop, in order, before the result (at the
   * same priority): g_main_context_invoke would run it here, in this
   * thread, whenever it could acquire the context */
  GSource *src = g_idle_source_new();
  g_source_set_priority(src, G_PRIORITY_DEFAULT);
  g_source_set_callback(src, deliver_tick, t, tick_free);
  g_source_attach(src, j->context);
  g_source_unref(src);
}

static void run(GTask *task, gpointer source, gpointer data, GCancellable *cancellable) {
  Job *j = data;
  GError *err = NULL;
  g_autofree char *path = rs_store_resolve_path(j->db_path);
  /* a connection of this thread's own: an RsStore is one thread's at a time */
  g_autoptr(RsStore) store = rs_store_open(path, RS_STORE_OPEN_READ_ONLY, &err);
  if (store &&
      rs_export_csv(store, j->session, &j->opts, j->csv_path, j->progress ? on_progress : NULL,
                    task, cancellable, &j->summary, &err))
    g_task_return_boolean(task, TRUE);
  else
    g_task_return_error(task, err);
}

void rs_export_async(const char *db_path, gint64 session, const RsExportOptions *opts,
                     const char *path, RsExportProgressFunc progress, gpointer progress_data,
                     GCancellable *cancellable, GAsyncReadyCallback callback, gpointer user_data) {
  g_return_if_fail(path && *path);
  g_autoptr(GTask) task = g_task_new(NULL, cancellable, callback, user_data);
  g_task_set_source_tag(task, rs_export_async);
  /* the file appears whole or not at all: a cancelled export reports it
   * as such (from the exporter), never as done */
  g_task_set_return_on_cancel(task, FALSE);
  Job *j = g_new0(Job, 1);
  j->db_path = g_strdup(db_path);
  j->csv_path = g_strdup(path);
  j->session = session;
  if (opts)
    j->opts = *opts;
  else
    rs_export_options_init(&j->opts);
  j->context = g_main_context_ref_thread_default();
  j->progress = progress;
  j->progress_data = progress_data;
  g_task_set_task_data(task, j, job_free);
  g_task_run_in_thread(task, run);
}

gboolean rs_export_finish(GAsyncResult *result, RsExportSummary *summary, GError **error) {
  g_return_val_if_fail(g_task_is_valid(result, NULL), FALSE);
  g_return_val_if_fail(g_task_get_source_tag(G_TASK(result)) == rs_export_async, FALSE);
  if (!g_task_propagate_boolean(G_TASK(result), error))
    return FALSE;
  if (summary) {
    Job *j = g_task_get_task_data(G_TASK(result));
    *summary = j->summary;
  }
  return TRUE;
}
