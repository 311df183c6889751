/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The session writer (rs-recorder.h). Items go through a GAsyncQueue to a
 * thread that appends them to the recording's journal (rs-journal-private.h) at
 * most RS_RECORDER_COMMIT_MS after they came, so a crash of the process
 * loses no more, and folds the journal into the library every
 * RS_RECORDER_FOLD_MS in short transactions on its own connection. A fold
 * that finds the library locked by another writer (a second recorder, an
 * import) waits no longer than a commit interval and is tried again soon:
 * the journal holds the rows meanwhile. The synchronous variant (import)
 * writes straight into the library in large transactions.
 */
#include "rs-recorder.h"

#include <math.h>
#include <string.h>

#include "rs-debug.h"
#include "rs-journal-private.h"
#include "rs-store-private.h"

typedef enum { ITEM_FRAME, ITEM_RAW, ITEM_EVENT, ITEM_COUNTERS, ITEM_STOP } item_kind;

typedef struct {
  item_kind kind;
  gint64 t_us, host_us;
  union {
    struct {
      rs_msg msg;
      int restart;
    } frame;
    GBytes *raw;
    struct {
      guint kind;
      double value;
      char text[RS_EVENT_TEXT_MAX + 1];
    } event;
    struct {
      rs_counters c;
      double rtt_s;
    } counters;
  } u;
} item;

#define RAW_CHUNK_MAX 4096
#define SYNC_COMMIT_ITEMS 20000
#define FIRST_FOLD_MS 500            /* the first rows show in the library soon */
#define FOLD_SOON_BYTES (256u << 10) /* journal bytes that call for a fold at once */
#define FOLD_RETRY_MS 250            /* after the library was found locked */
#define BUSY_GIVE_UP_S 60            /* locked that long: the recording stops */
#define FINISH_BUSY_MS 5000          /* the last fold may wait that long for a lock */

struct _RsRecorder {
  char *path;
  sqlite3 *db;
  _rs_writer w;
  gint64 session;
  gboolean sync;
  GThread *thread;
  GAsyncQueue *queue;

  GMutex lock; /* guards error for readers on other threads */
  GError *error;
  gint failed; /* atomic */

  /* writer state */
  GByteArray *raw;    /* bytes not yet in a raw_chunk row (or a journal record) */
  gint64 raw_host_us; /* host time of its first byte */
  gboolean in_txn;    /* synchronous: a transaction is open */
  guint txn_items;

  /* live: the journal, and when to write and fold it (monotonic µs, 0: no
   * need yet) */
  RsJournal *journal;
  gint64 raw_offset; /* of the next raw byte in the session's stream */
  gint64 write_at, fold_at;
  gint64 busy_since; /* the first fold that found the library locked */
  gboolean folded_once;
};

static void item_free(item *it) {
  if (it->kind == ITEM_RAW)
    g_bytes_unref(it->u.raw);
  g_free(it);
}

static void set_failed(RsRecorder *r, GError *err) {
  g_mutex_lock(&r->lock);
  if (!r->error)
    r->error = err;
  else
    g_error_free(err);
  g_mutex_unlock(&r->lock);
  g_atomic_int_set(&r->failed, 1);
}

static gboolean fail_rc(RsRecorder *r, int rc, const char *doing) {
  GError *err = NULL;
  _rs_db_error(&err, r->db, rc, r->path, doing);
  if (r->in_txn) {
    sqlite3_exec(r->db, "ROLLBACK", NULL, NULL, NULL);
    r->in_txn = FALSE;
  }
  set_failed(r, err);
  return FALSE;
}

static gboolean begin(RsRecorder *r) {
  if (r->in_txn)
    return TRUE;
  int rc = sqlite3_exec(r->db, "BEGIN IMMEDIATE", NULL, NULL, NULL);
  if (rc != SQLITE_OK)
    return fail_rc(r, rc, "starting a transaction");
  r->in_txn = TRUE;
  r->txn_items = 0;
  return TRUE;
}

static gboolean flush_raw(RsRecorder *r) {
  if (r->raw->len == 0)
    return TRUE;
  int rc = _rs_writer_raw(&r->w, r->raw->data, r->raw->len, r->raw_host_us, -1);
  if (rc != SQLITE_OK)
    return fail_rc(r, rc, "writing raw bytes");
  g_byte_array_set_size(r->raw, 0);
  return TRUE;
}

static gboolean commit(RsRecorder *r) {
  if (!r->in_txn)
    return TRUE;
  if (!flush_raw(r))
    return FALSE;
  int rc = _rs_writer_summary(&r->w);
  if (rc != SQLITE_OK)
    return fail_rc(r, rc, "updating the session");
  rc = sqlite3_exec(r->db, "COMMIT", NULL, NULL, NULL);
  if (rc != SQLITE_OK)
    return fail_rc(r, rc, "committing");
  r->in_txn = FALSE;
  return TRUE;
}

/* The raw bytes gathered so far become one journal record. */
static void journal_raw(RsRecorder *r) {
  if (r->raw->len == 0)
    return;
  _rs_journal_add_raw(r->journal, r->raw->data, r->raw->len, r->raw_host_us, r->raw_offset);
  r->raw_offset += r->raw->len;
  g_byte_array_set_size(r->raw, 0);
}

/* Received bytes join those gathered; each RAW_CHUNK_MAX of them goes to
 * a raw_chunk row (synchronous) or a journal record (live). */
static gboolean gather_raw(RsRecorder *r, const item *it) {
  gsize len = 0;
  const guint8 *data = g_bytes_get_data(it->u.raw, &len);
  while (len > 0) {
    if (r->raw->len == 0)
      r->raw_host_us = it->host_us;
    gsize take = MIN(len, (gsize)RAW_CHUNK_MAX - r->raw->len);
    g_byte_array_append(r->raw, data, (guint)take);
    data += take;
    len -= take;
    if (r->raw->len < RAW_CHUNK_MAX)
      continue;
    if (r->journal)
      journal_raw(r);
    else if (!flush_raw(r))
      return FALSE;
  }
  return TRUE;
}

/* Synchronous: one item straight into the library. */
static gboolean write_item(RsRecorder *r, const item *it) {
  if (!begin(r))
    return FALSE;
  int rc = SQLITE_OK;
  const char *doing = "writing samples";
  switch (it->kind) {
  case ITEM_FRAME: rc = _rs_writer_frame(&r->w, &it->u.frame.msg, it->t_us, it->host_us, -1); break;
  case ITEM_RAW:
    if (!gather_raw(r, it))
      return FALSE;
    break;
  case ITEM_EVENT:
    rc = _rs_writer_event(&r->w, it->u.event.kind, it->t_us, it->host_us, it->u.event.value,
                          it->u.event.text, -1);
    doing = "writing an event";
    break;
  case ITEM_COUNTERS:
    rc = _rs_writer_counters(&r->w, &it->u.counters.c, it->host_us, it->u.counters.rtt_s, -1);
    doing = "writing counters";
    break;
  case ITEM_STOP: break;
  }
  if (rc != SQLITE_OK)
    return fail_rc(r, rc, doing);
  if (++r->txn_items >= SYNC_COMMIT_ITEMS)
    return commit(r);
  return TRUE;
}

/* ---- live: the journal ---- */

/* An item into the journal's memory; written within the commit interval. */
static void journal_item(RsRecorder *r, const item *it) {
  RsJournal *j = r->journal;
  switch (it->kind) {
  case ITEM_FRAME:
    _rs_journal_add_frame(j, &it->u.frame.msg, it->t_us, it->host_us, r->w.next_id++);
    break;
  case ITEM_RAW: gather_raw(r, it); break;
  case ITEM_EVENT:
    _rs_journal_add_event(j, it->u.event.kind, it->t_us, it->host_us, it->u.event.value,
                          it->u.event.text, r->w.next_id++);
    break;
  case ITEM_COUNTERS:
    _rs_journal_add_counters(j, &it->u.counters.c, it->host_us, it->u.counters.rtt_s,
                             r->w.next_id++);
    break;
  case ITEM_STOP: return;
  }
  if (!r->write_at)
    r->write_at = g_get_monotonic_time() + RS_RECORDER_COMMIT_MS * 1000;
}

/* Append what was gathered to the journal file, and plan the fold. */
static gboolean journal_write(RsRecorder *r) {
  journal_raw(r);
  r->write_at = 0;
  if (_rs_journal_pending(r->journal) == 0)
    return TRUE;
  GError *err = NULL;
  if (!_rs_journal_write(r->journal, &err)) {
    set_failed(r, err);
    return FALSE;
  }
  gint64 now = g_get_monotonic_time();
  if (!r->fold_at)
    r->fold_at = now + (r->folded_once ? RS_RECORDER_FOLD_MS : FIRST_FOLD_MS) * 1000;
  if (_rs_journal_unfolded(r->journal) >= FOLD_SOON_BYTES)
    r->fold_at = now;
  return TRUE;
}

/* Fold the journal into the library; a lock held by another writer only
 * postpones it (up to BUSY_GIVE_UP_S). */
static gboolean journal_fold(RsRecorder *r) {
  gint64 now = g_get_monotonic_time();
  int rc = _rs_journal_fold(r->journal, &r->w);
  if ((rc & 0xFF) == SQLITE_BUSY || (rc & 0xFF) == SQLITE_LOCKED) {
    if (!r->busy_since)
      r->busy_since = now;
    if (now - r->busy_since < (gint64)BUSY_GIVE_UP_S * G_USEC_PER_SEC) {
      r->fold_at = now + FOLD_RETRY_MS * 1000;
      return TRUE;
    }
  }
  r->busy_since = 0;
  if (rc != SQLITE_OK)
    return fail_rc(r, rc, "folding the recording into the library");
  r->fold_at = 0;
  r->folded_once = TRUE;
  return TRUE;
}

static gpointer writer_thread(gpointer data) {
  RsRecorder *r = data;
  for (;;) {
    gint64 now = g_get_monotonic_time(), wake = now + G_USEC_PER_SEC;
    if (r->write_at)
      wake = MIN(wake, r->write_at);
    if (r->fold_at)
      wake = MIN(wake, r->fold_at);
    item *it = wake > now ? g_async_queue_timeout_pop(r->queue, (guint64)(wake - now))
                          : g_async_queue_try_pop(r->queue);
    if (it) {
      item_kind kind = it->kind;
      if (kind != ITEM_STOP && !g_atomic_int_get(&r->failed))
        journal_item(r, it);
      item_free(it);
      if (kind == ITEM_STOP)
        break;
    }
    now = g_get_monotonic_time();
    if (r->write_at && now >= r->write_at && !g_atomic_int_get(&r->failed))
      journal_write(r);
    if (r->fold_at && now >= r->fold_at && !g_atomic_int_get(&r->failed))
      journal_fold(r);
  }
  /* the end: everything to the journal, and one fold (rs_recorder_finish
   * waits longer for a lock if it must) */
  if (!g_atomic_int_get(&r->failed) && journal_write(r))
    _rs_journal_fold(r->journal, &r->w);
  return NULL;
}

static RsRecorder *recorder_new(const char *db_path, const RsSessionParams *p, gboolean sync,
                                GError **error) {
  if (!sync)
    _rs_journal_recover(db_path); /* what a recording that died left, first */
  sqlite3 *db = _rs_db_open(db_path, RS_STORE_OPEN_DEFAULT, error);
  if (!db)
    return NULL;
  RsRecorder *r = g_new0(RsRecorder, 1);
  r->path = g_strdup(db_path);
  r->db = db;
  r->sync = sync;
  r->raw = g_byte_array_sized_new(RAW_CHUNK_MAX);
  g_mutex_init(&r->lock);
  g_autofree char *pages = rs_debug_get("max-pages");
  if (pages && *pages) {
    g_autofree char *q = g_strdup_printf("PRAGMA max_page_count = %" G_GINT64_FORMAT,
                                         g_ascii_strtoll(pages, NULL, 10));
    sqlite3_exec(db, q, NULL, NULL, NULL);
  }
  /* an import commits rarely: let the WAL grow instead of checkpointing
   * (and syncing) every 4 MB; the close folds it back */
  if (sync)
    sqlite3_exec(db, "PRAGMA wal_autocheckpoint = 16384", NULL, NULL, NULL);
  rs_axes axes;
  char axes_txt[16];
  if (!rs_axes_parse(p && p->axes ? p->axes : RS_AXES_DEFAULT, &axes, NULL)) {
    g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_INVALID,
                "'%s' is not an axis mapping (like x,-y,-z)", p->axes);
    rs_recorder_finish(r, NULL);
    return NULL;
  }
  rs_axes_format(&axes, axes_txt, sizeof axes_txt);
  sqlite3_stmt *st =
      _rs_db_prepare(db,
                     "INSERT INTO session (start_us, origin, port, usb_serial, baud, notes, axes)"
                     " VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)",
                     db_path, error);
  if (!st) {
    rs_recorder_finish(r, NULL);
    return NULL;
  }
  gint64 start_us = p && p->start_us ? p->start_us : g_get_real_time();
  sqlite3_bind_int64(st, 1, start_us);
  sqlite3_bind_text(st, 2, p && p->origin ? p->origin : "live", -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(st, 3, p ? p->port : NULL, -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(st, 4, p ? p->usb_serial : NULL, -1, SQLITE_TRANSIENT);
  sqlite3_bind_int64(st, 5, p ? p->baud : 0);
  sqlite3_bind_text(st, 6, p ? p->notes : NULL, -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(st, 7, axes_txt, -1, SQLITE_TRANSIENT);
  int rc = sqlite3_step(st);
  sqlite3_finalize(st);
  if (rc != SQLITE_DONE) {
    _rs_db_error(error, db, rc, db_path, "creating the session");
    rs_recorder_finish(r, NULL);
    return NULL;
  }
  r->session = sqlite3_last_insert_rowid(db);
  if (r->session <= 0) {
    /* a damaged file whose sessions are all numbered below 1: SQLite counts
     * on from the largest, to 0 and below, which commands cannot name */
    g_autofree char *del =
        g_strdup_printf("DELETE FROM session WHERE id = %" G_GINT64_FORMAT, r->session);
    sqlite3_exec(db, del, NULL, NULL, NULL);
    g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_CORRUPT,
                "%s is damaged: its sessions are numbered below 1; record into another library "
                "(--db)",
                db_path);
    rs_recorder_finish(r, NULL);
    return NULL;
  }
  if (p && p->location && p->location->known &&
      (rc = _rs_store_write_location(db, r->session, p->location)) != SQLITE_OK) {
    _rs_db_error(error, db, rc, db_path, "storing the session's location");
    rs_recorder_finish(r, NULL);
    return NULL;
  }
  rc = _rs_writer_init(&r->w, db, r->session);
  if (rc != SQLITE_OK) {
    _rs_db_error(error, db, rc, db_path, "preparing to record");
    rs_recorder_finish(r, NULL);
    return NULL;
  }
  if (!sync) {
    r->journal = _rs_journal_create(db_path, r->session, start_us, error);
    if (!r->journal) {
      /* nothing can be recorded: no empty session is left behind */
      sqlite3_stmt *del = NULL;
      if (sqlite3_prepare_v2(db, "DELETE FROM session WHERE id = ?1", -1, &del, NULL) ==
          SQLITE_OK) {
        sqlite3_bind_int64(del, 1, r->session);
        sqlite3_step(del);
      }
      sqlite3_finalize(del);
      r->session = 0;
      rs_recorder_finish(r, NULL);
      return NULL;
    }
    /* a fold waits for another writer no longer than a commit interval:
     * the thread must go on appending to the journal meanwhile */
    sqlite3_busy_timeout(db, RS_RECORDER_COMMIT_MS);
    r->queue = g_async_queue_new_full((GDestroyNotify)item_free);
    r->thread = g_thread_new("rs-recorder", writer_thread, r);
  }
  return r;
}

RsRecorder *rs_recorder_new(const char *db_path, const RsSessionParams *p, GError **error) {
  return recorder_new(db_path, p, FALSE, error);
}

RsRecorder *rs_recorder_new_sync(const char *db_path, const RsSessionParams *p, GError **error) {
  return recorder_new(db_path, p, TRUE, error);
}

gint64 rs_recorder_get_session(RsRecorder *r) { return r->session; }

static void enqueue(RsRecorder *r, item *it) {
  if (g_atomic_int_get(&r->failed)) {
    item_free(it);
    return;
  }
  if (r->sync) {
    write_item(r, it);
    item_free(it);
  } else {
    g_async_queue_push(r->queue, it);
  }
}

/* Synchronous writes skip the queue's copies. */
static void sync_done(RsRecorder *r, int rc, const char *doing) {
  if (rc != SQLITE_OK) {
    fail_rc(r, rc, doing);
    return;
  }
  if (++r->txn_items >= SYNC_COMMIT_ITEMS)
    commit(r);
}

void rs_recorder_push_frame(RsRecorder *r, const rs_frame_event *f) {
  if (r->sync) {
    if (!g_atomic_int_get(&r->failed) && begin(r))
      sync_done(r, _rs_writer_frame(&r->w, f->msg, f->t_us, f->host_us, -1), "writing samples");
    return;
  }
  item *it = g_new(item, 1);
  it->kind = ITEM_FRAME;
  it->t_us = f->t_us;
  it->host_us = f->host_us;
  it->u.frame.msg = *f->msg;
  it->u.frame.restart = f->restart;
  enqueue(r, it);
}

void rs_recorder_push_raw(RsRecorder *r, const guint8 *data, gsize len, gint64 host_us) {
  if (len == 0)
    return;
  item *it = g_new(item, 1);
  it->kind = ITEM_RAW;
  it->t_us = 0;
  it->host_us = host_us;
  it->u.raw = g_bytes_new(data, len);
  enqueue(r, it);
}

void rs_recorder_push_event(RsRecorder *r, guint kind, gint64 t_us, gint64 host_us, double value,
                            const char *text) {
  item *it = g_new(item, 1);
  it->kind = ITEM_EVENT;
  it->t_us = t_us;
  it->host_us = host_us;
  it->u.event.kind = kind;
  it->u.event.value = value;
  g_strlcpy(it->u.event.text, text ? text : "", sizeof it->u.event.text);
  enqueue(r, it);
}

void rs_recorder_push_counters(RsRecorder *r, const rs_counters *c, gint64 host_us, double rtt_s) {
  item *it = g_new(item, 1);
  it->kind = ITEM_COUNTERS;
  it->t_us = 0;
  it->host_us = host_us;
  it->u.counters.c = *c;
  it->u.counters.rtt_s = rtt_s;
  enqueue(r, it);
}

gboolean rs_recorder_failed(RsRecorder *r, GError **error) {
  if (!g_atomic_int_get(&r->failed))
    return FALSE;
  g_mutex_lock(&r->lock);
  if (error && r->error)
    *error = g_error_copy(r->error);
  g_mutex_unlock(&r->lock);
  return TRUE;
}

gboolean rs_recorder_finish(RsRecorder *r, GError **error) {
  if (!r)
    return TRUE;
  if (r->thread) {
    item *stop = g_new0(item, 1);
    stop->kind = ITEM_STOP;
    g_async_queue_push(r->queue, stop);
    g_thread_join(r->thread);
    r->thread = NULL;
  } else if (r->db && r->session && !g_atomic_int_get(&r->failed) && !r->journal) {
    commit(r);
  }
  if (r->db)
    sqlite3_busy_timeout(r->db, FINISH_BUSY_MS);
  /* what the thread could not fold (another writer held the lock) */
  if (r->journal && _rs_journal_unfolded(r->journal) && !g_atomic_int_get(&r->failed)) {
    int rc = _rs_journal_fold(r->journal, &r->w);
    if ((rc & 0xFF) != SQLITE_BUSY && rc != SQLITE_OK)
      fail_rc(r, rc, "folding the recording into the library");
    /* still locked: the journal stays beside the library, and whoever opens
     * it next folds it in */
  }
  gboolean ok = !g_atomic_int_get(&r->failed);
  if (r->db && r->session) {
    /* close the session even after a failure: what was committed is kept,
     * and an UPDATE of an existing row usually still fits a full disk */
    sqlite3_stmt *st = NULL;
    if (sqlite3_prepare_v2(r->db, "UPDATE session SET end_us = ?2 WHERE id = ?1", -1, &st, NULL) ==
        SQLITE_OK) {
      sqlite3_bind_int64(st, 1, r->session);
      sqlite3_bind_int64(st, 2, g_get_real_time());
      int rc = sqlite3_step(st);
      if (rc != SQLITE_DONE && ok) {
        GError *err = NULL;
        _rs_db_error(&err, r->db, rc, r->path, "closing the session");
        set_failed(r, err);
        ok = FALSE;
      }
    }
    sqlite3_finalize(st);
  }
  if (!ok && error) {
    g_mutex_lock(&r->lock);
    *error = r->error
                 ? g_error_copy(r->error)
                 : g_error_new_literal(RS_STORE_ERROR, RS_STORE_ERROR_FAILED, "recording failed");
    g_mutex_unlock(&r->lock);
  }
  _rs_writer_clear(&r->w);
  _rs_journal_close(r->journal); /* removed when all of it is in the library */
  if (r->db) {
    /* fold the WAL back into the file when we are the last user */
    sqlite3_exec(r->db, "PRAGMA wal_checkpoint(PASSIVE)", NULL, NULL, NULL);
    sqlite3_close_v2(r->db);
  }
  if (r->queue)
    g_async_queue_unref(r->queue);
  g_byte_array_unref(r->raw);
  g_clear_error(&r->error);
  g_mutex_clear(&r->lock);
  g_free(r->path);
  g_free(r);
  return ok;
}
