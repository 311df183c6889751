/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The session browser: the library's sessions in a column view (date,
 * duration, port, notes, size), newest first. Emits "activated" (gint64
 * id) when one is opened, and "removed" (gint64 id) when one is taken out
 * to be deleted. Delete (the key, or rs_session_list_delete) takes a
 * session out at once and deletes it from the library when the undo bar
 * under the list goes, RS_SESSION_LIST_UNDO_S later (Undo brings it back;
 * a list that goes away deletes it then). Property (read-only, notified
 * on change): "undo-text", the undo bar's text, NULL while it is hidden.
 */
#pragma once

#include <gtk/gtk.h>

#include "rs-store.h"

G_BEGIN_DECLS

#define RS_TYPE_SESSION_LIST (rs_session_list_get_type ())
G_DECLARE_FINAL_TYPE (RsSessionList, rs_session_list, RS, SESSION_LIST, GtkWidget)
/* Re-read the list from the library at path (NULL: the default); FALSE
 * with error when the library cannot be opened. A missing library is an
 * empty list, not an error. */
gboolean rs_session_list_load (RsSessionList *self, const char *db_path, GError **error);
/* what the list says when it is empty (which library, or that it is missing) */
const char *rs_session_list_get_empty_text (RsSessionList *self);
guint rs_session_list_get_n (RsSessionList *self);
/* Session id at row i (0 when out of range). */
gint64 rs_session_list_get_id (RsSessionList *self, guint i);
/* Select the row of id (no signal). */
void rs_session_list_select (RsSessionList *self, gint64 id);
/* Change a session's notes in the library and in the list. */
gboolean rs_session_list_set_notes (RsSessionList *self, gint64 id, const char *notes,
                                    GError **error);

#define RS_SESSION_LIST_UNDO_S 10
/* Take session id out of the list, to be deleted from the library after
 * the undo delay (a deletion still waiting is carried out first). FALSE
 * with error (nothing changed) when it is being recorded or not listed. */
gboolean rs_session_list_delete (RsSessionList *self, gint64 id, GError **error);
/* Bring back the session waiting to be deleted; FALSE when there is none. */
gboolean rs_session_list_undo_delete (RsSessionList *self);
/* Delete the waiting session from the library now; FALSE with error (it
 * is back in the list then). TRUE when none waits. */
gboolean rs_session_list_finish_delete (RsSessionList *self, GError **error);

G_END_DECLS
