/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * A session's time range exported to CSV off the main thread: the core's
 * exporter (rs-export.h) run in a GTask thread on its own connection to
 * the library, its progress brought back to the main context. The replay
 * page shows the progress and offers Cancel; the CSV is the core's.
 */
#pragma once

#include <gio/gio.h>

G_BEGIN_DECLS

/* fraction 0..1, rows written so far; called in the main context of the
 * caller of rs_session_export_async. */
typedef void (*RsSessionExportProgress) (double fraction, guint64 rows, gpointer user_data);

/* Export session's [t0, t1) from the library at db_path (NULL: the
 * default) to csv_path in SI units with the units in the header. source
 * owns the task (it is kept alive until done). progress may be NULL. */
void     rs_session_export_async (gpointer source, const char *db_path, gint64 session,
                                  double t0, double t1, const char *csv_path,
                                  GCancellable *cancellable, RsSessionExportProgress progress,
                                  gpointer progress_data, GAsyncReadyCallback done,
                                  gpointer user_data);
/* TRUE with the rows written, or FALSE with the core's error (cancelled:
 * G_IO_ERROR_CANCELLED). */
gboolean rs_session_export_finish (GAsyncResult *res, guint64 *rows, GError **error);

G_END_DECLS
