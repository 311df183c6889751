/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The session writer (rs-recorder.h). Items go through a GAsyncQueue to a
 * thread that owns its own connection. A transaction opens with the first
 * item after a commit and commits RS_RECORDER_COMMIT_MS later, so nothing
 * waits uncommitted longer than that; WAL with synchronous=NORMAL keeps
 * committed data through a crash of the process.
 */
#include "rs-recorder.h"

#include <math.h>
#include <string.h>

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
  GByteArray *raw;     /* bytes not yet in a raw_chunk row */
  gint64 raw_host_us;  /* host time of its first byte */
  gboolean in_txn;
  gint64 txn_deadline; /* monotonic µs */
  guint txn_items;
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
  r->txn_deadline = g_get_monotonic_time() + RS_RECORDER_COMMIT_MS * 1000;
  return TRUE;
}

static gboolean flush_raw(RsRecorder *r) {
  if (r->raw->len == 0)
    return TRUE;
  int rc = _rs_writer_raw(&r->w, r->raw->data, r->raw->len, r->raw_host_us);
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

static gboolean write_item(RsRecorder *r, const item *it) {
  if (!begin(r))
    return FALSE;
  int rc = SQLITE_OK;
  const char *doing = "writing samples";
  switch (it->kind) {
  case ITEM_FRAME:
    rc = _rs_writer_frame(&r->w, &it->u.frame.msg, it->t_us, it->host_us);
    break;
  case ITEM_RAW: {
    gsize len = 0;
    const guint8 *data = g_bytes_get_data(it->u.raw, &len);
    while (len > 0) {
      if (r->raw->len == 0)
        r->raw_host_us = it->host_us;
      gsize take = MIN(len, (gsize)RAW_CHUNK_MAX - r->raw->len);
      g_byte_array_append(r->raw, data, (guint)take);
      data += take;
      len -= take;
      if (r->raw->len >= RAW_CHUNK_MAX && !flush_raw(r))
        return FALSE;
    }
    break;
  }
  case ITEM_EVENT:
    rc = _rs_writer_event(&r->w, it->u.event.kind, it->t_us, it->host_us, it->u.event.value,
                          it->u.event.text);
    doing = "writing an event";
    break;
  case ITEM_COUNTERS:
    rc = _rs_writer_counters(&r->w, &it->u.counters.c, it->host_us, it->u.counters.rtt_s);
    doing = "writing counters";
    break;
  case ITEM_STOP:
    break;
  }
  if (rc != SQLITE_OK)
    return fail_rc(r, rc, doing);
  r->txn_items++;
  if (r->sync && r->txn_items >= SYNC_COMMIT_ITEMS)
    return commit(r);
  return TRUE;
}

static gpointer writer_thread(gpointer data) {
  RsRecorder *r = data;
  for (;;) {
    guint64 timeout = G_USEC_PER_SEC;
    if (r->in_txn) {
      gint64 left = r->txn_deadline - g_get_monotonic_time();
      timeout = left > 0 ? (guint64)left : 0;
    }
    item *it = timeout ? g_async_queue_timeout_pop(r->queue, timeout)
                       : g_async_queue_try_pop(r->queue);
    if (it) {
      item_kind kind = it->kind;
      if (kind != ITEM_STOP && !g_atomic_int_get(&r->failed))
        write_item(r, it);
      item_free(it);
      if (kind == ITEM_STOP)
        break;
    }
    if (r->in_txn && g_get_monotonic_time() >= r->txn_deadline)
      commit(r);
  }
  if (!g_atomic_int_get(&r->failed))
    commit(r);
  return NULL;
}

static RsRecorder *recorder_new(const char *db_path, const RsSessionParams *p, gboolean sync,
                                GError **error) {
  sqlite3 *db = _rs_db_open(db_path, RS_STORE_OPEN_DEFAULT, error);
  if (!db)
    return NULL;
  RsRecorder *r = g_new0(RsRecorder, 1);
  r->path = g_strdup(db_path);
  r->db = db;
  r->sync = sync;
  r->raw = g_byte_array_sized_new(RAW_CHUNK_MAX);
  g_mutex_init(&r->lock);
  const char *pages = g_getenv("RIGSCOPE_TEST_MAX_PAGES");
  if (pages && *pages) {
    g_autofree char *q =
        g_strdup_printf("PRAGMA max_page_count = %" G_GINT64_FORMAT, g_ascii_strtoll(pages, NULL, 10));
    sqlite3_exec(db, q, NULL, NULL, NULL);
  }
  /* an import commits rarely: let the WAL grow instead of checkpointing
   * (and syncing) every 4 MB; the close folds it back */
  if (sync)
    sqlite3_exec(db, "PRAGMA wal_autocheckpoint = 16384", NULL, NULL, NULL);
  rs_axes axes;
  char axes_txt[16];
  if (rs_axes_parse(p && p->axes ? p->axes : RS_AXES_DEFAULT, &axes) != 0) {
    g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_INVALID,
                "'%s' is not an axis mapping (like x,-y,-z)", p->axes);
    rs_recorder_finish(r, NULL);
    return NULL;
  }
  rs_axes_format(&axes, axes_txt, sizeof axes_txt);
  sqlite3_stmt *st = _rs_db_prepare(
      db,
      "INSERT INTO session (start_us, origin, port, usb_serial, baud, notes, axes)"
      " VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)",
      db_path, error);
  if (!st) {
    rs_recorder_finish(r, NULL);
    return NULL;
  }
  sqlite3_bind_int64(st, 1, p && p->start_us ? p->start_us : g_get_real_time());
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
  rc = _rs_writer_init(&r->w, db, r->session);
  if (rc != SQLITE_OK) {
    _rs_db_error(error, db, rc, db_path, "preparing to record");
    rs_recorder_finish(r, NULL);
    return NULL;
  }
  if (!sync) {
    r->queue = g_async_queue_new_full((GDestroyNotify)item_free);
    r->thread = g_thread_new("rs-recorder", writer_thread, r);
  }
  return r;
}

RsRecorder *rs_recorder_new(const char *db_path, const RsSessionParams *p, GError **error) {
  return recorder_new(db_path, p, FALSE, error);
}

RsRecorder *rs_recorder_new_sync(const char *db_path, const RsSessionParams *p,
                                 GError **error) {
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
      sync_done(r, _rs_writer_frame(&r->w, f->msg, f->t_us, f->host_us), "writing samples");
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

void rs_recorder_push_event(RsRecorder *r, guint kind, gint64 t_us, gint64 host_us,
                            double value, const char *text) {
  item *it = g_new(item, 1);
  it->kind = ITEM_EVENT;
  it->t_us = t_us;
  it->host_us = host_us;
  it->u.event.kind = kind;
  it->u.event.value = value;
  g_strlcpy(it->u.event.text, text ? text : "", sizeof it->u.event.text);
  enqueue(r, it);
}

void rs_recorder_push_counters(RsRecorder *r, const rs_counters *c, gint64 host_us,
                               double rtt_s) {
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
  } else if (r->db && r->session && !g_atomic_int_get(&r->failed)) {
    commit(r);
  }
  gboolean ok = !g_atomic_int_get(&r->failed);
  if (r->db && r->session) {
    /* close the session even after a failure: what was committed is kept,
     * and an UPDATE of an existing row usually still fits a full disk */
    sqlite3_stmt *st = NULL;
    if (sqlite3_prepare_v2(r->db, "UPDATE session SET end_us = ?2 WHERE id = ?1", -1, &st,
                           NULL) == SQLITE_OK) {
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
    *error = r->error ? g_error_copy(r->error)
                      : g_error_new_literal(RS_STORE_ERROR, RS_STORE_ERROR_FAILED,
                                            "recording failed");
    g_mutex_unlock(&r->lock);
  }
  _rs_writer_clear(&r->w);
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
