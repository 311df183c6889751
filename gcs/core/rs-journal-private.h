/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The recording journal (private to the store and the recorder): a file
 * beside the library, "<library>-rec-<session>", that a live recording
 * appends its rows to every RS_RECORDER_COMMIT_MS and folds into the
 * library every few seconds.
 *
 * Why: a commit to SQLite rewrites whole pages (one per table, index and
 * the session row), so committing every 50 ms wrote some 300 times the
 * bytes received; an append costs about what it holds. A crash or kill -9
 * of the process loses at most what was not appended yet (the kernel
 * keeps what was written); the next rigscope to open the library folds
 * what a dead recording left (_rs_journal_recover).
 *
 * A recording holds an exclusive flock() on its journal while it lives, so
 * a journal that can be locked belongs to a dead one. Folding is
 * idempotent: every row carries its key (session row id, raw offset), and
 * the writer skips keys already stored, so a crash between a fold's commit
 * and the journal's truncation folds nothing twice.
 *
 * Format (little-endian): an 8-byte magic "RSJRNL1\n", the session id and
 * its start_us (int64 each), then records: u32 length of the body, u8
 * kind, body, u32 CRC-32 of kind and body. Reading stops at the first
 * record that is cut short or fails its check (a crash mid-append).
 */
#pragma once

#include "rs-store-private.h"

G_BEGIN_DECLS

typedef struct _RsJournal RsJournal;

/* Create and lock the journal of session (which starts at start_us) of
 * the library at db_path. NULL with error set. */
RsJournal *_rs_journal_create(const char *db_path, gint64 session, gint64 start_us, GError **error);

/* Records, kept in memory until _rs_journal_write. The ids and offsets are
 * those the rows get in the library (the caller numbers them). */
void _rs_journal_add_frame(RsJournal *j, const rs_msg *m, gint64 t_us, gint64 host_us, gint64 id);
void _rs_journal_add_raw(RsJournal *j, const guint8 *data, gsize len, gint64 host_us,
                         gint64 offset);
void _rs_journal_add_event(RsJournal *j, guint kind, gint64 t_us, gint64 host_us, double value,
                           const char *text, gint64 id);
void _rs_journal_add_counters(RsJournal *j, const rs_counters *c, gint64 host_us, double rtt_s,
                              gint64 id);

/* Bytes added and not written yet / written and not folded yet. */
gsize _rs_journal_pending(RsJournal *j);
gsize _rs_journal_unfolded(RsJournal *j);

/* Append what was added to the file. FALSE with error (RS_STORE_ERROR_FULL
 * when the disk is full). */
gboolean _rs_journal_write(RsJournal *j, GError **error);

/*
 * Fold what was written into the library through w (its connection), in
 * transactions of a bounded size, and empty the file when all is folded.
 * Returns SQLITE_OK, SQLITE_BUSY when a transaction could not start (what
 * was folded stays folded: call again later), or another SQLite error
 * (the transaction in progress is rolled back).
 */
int _rs_journal_fold(RsJournal *j, _rs_writer *w);

/* Close and unlock; the file is removed when all it held was folded,
 * else kept for _rs_journal_recover. */
void _rs_journal_close(RsJournal *j);

/* Fold and remove the journals that dead recordings of the library at
 * db_path left. Does nothing (and says nothing) when there are none or
 * the library cannot be written; a recording still alive is left alone. */
void _rs_journal_recover(const char *db_path);

/* The journal of a session, and whether a live recording holds it. */
char *_rs_journal_path(const char *db_path, gint64 session);
gboolean _rs_journal_is_live(const char *db_path, gint64 session);

G_END_DECLS
