/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The Replay page: the library's sessions (date, duration, port, notes,
 * size), and the chosen one played back through the core's RsReplaySource
 * into the same charts and views as live: a timeline labelled in time,
 * play / pause / speed / step, CSV export of the visible range (the
 * core's exporter in a thread, with progress and Cancel) and charts saved
 * as PNG. Properties (read-only, notified on change): "playing",
 * "position" [s], "position-text" (the time under the timeline,
 * "1:23.4 / 10:00.0"), "duration" (the open session's length [s], 0 with
 * none open), "exporting" and "export-fraction" (0..1, how far the
 * running or last export got, as its bar shows).
 */
#pragma once

#include <gtk/gtk.h>

#include "rs-session-list.h"
#include "rs-telemetry-view.h"

G_BEGIN_DECLS

#define RS_TYPE_REPLAY_PAGE (rs_replay_page_get_type ())
G_DECLARE_FINAL_TYPE (RsReplayPage, rs_replay_page, RS, REPLAY_PAGE, GtkWidget)
/* NULL: the core's default library. Re-reads the session list. */
void rs_replay_page_set_library (RsReplayPage *self, const char *db_path);
void rs_replay_page_refresh (RsReplayPage *self);
guint rs_replay_page_get_n_sessions (RsReplayPage *self);
/* Open a session by id; FALSE with error when it cannot be read. */
gboolean rs_replay_page_open (RsReplayPage *self, gint64 session, GError **error);
/* The same from "3" or "last". */
gboolean rs_replay_page_open_spec (RsReplayPage *self, const char *spec, GError **error);
gint64 rs_replay_page_get_session (RsReplayPage *self);
/* Delete the open session (the list's Delete, with its undo bar); FALSE
 * with error when none is open or it cannot be deleted. */
gboolean rs_replay_page_delete_session (RsReplayPage *self, GError **error);
RsSessionList *rs_replay_page_get_session_list (RsReplayPage *self);
/* what the session list says when it is empty */
const char *rs_replay_page_get_empty_text (RsReplayPage *self);

void rs_replay_page_toggle_play (RsReplayPage *self);
void rs_replay_page_set_speed (RsReplayPage *self, double speed);
/* Seek to t [s]: the views show the window ending at t. */
void rs_replay_page_seek (RsReplayPage *self, double t);
void rs_replay_page_step (RsReplayPage *self, int n);

/* Ask for a file and export the charts' visible time range to CSV. */
void rs_replay_page_export_visible (RsReplayPage *self);
/* The same to a given file; done is called when it finished (one export
 * at a time: another meanwhile fails with G_IO_ERROR_BUSY). */
void rs_replay_page_export_range (RsReplayPage *self, double t0, double t1, const char *csv_path,
                                  GAsyncReadyCallback done, gpointer user_data);
/* TRUE with the rows written; G_IO_ERROR_CANCELLED when cancelled. */
gboolean rs_replay_page_export_finish (RsReplayPage *self, GAsyncResult *res, guint64 *rows,
                                       GError **error);
void rs_replay_page_cancel_export (RsReplayPage *self);

void rs_replay_page_set_practical_units (RsReplayPage *self, gboolean practical);
RsTelemetryView *rs_replay_page_get_view (RsReplayPage *self);

G_END_DECLS
