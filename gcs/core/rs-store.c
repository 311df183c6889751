/* SPDX-License-Identifier: GPL-3.0-or-later */
/* RsStore: sessions, statistics and calibrations (rs-store.h). */
#include "rs-journal-private.h"
#include "rs-store-private.h"

#include <glib/gstdio.h>
#include <math.h>
#include <string.h>

#include "rs-convert.h"

struct _RsStore {
  GObject parent_instance;
  sqlite3 *db;
  char *path;
  gboolean read_only;
};

G_DEFINE_FINAL_TYPE(RsStore, rs_store, G_TYPE_OBJECT)

static void rs_store_finalize(GObject *obj) {
  RsStore *self = RS_STORE(obj);
  sqlite3_close_v2(self->db);
  g_free(self->path);
  G_OBJECT_CLASS(rs_store_parent_class)->finalize(obj);
}

static void rs_store_class_init(RsStoreClass *klass) {
  G_OBJECT_CLASS(klass)->finalize = rs_store_finalize;
}

static void rs_store_init(RsStore *self) {}

char *rs_store_resolve_path(const char *option) {
  if (option && *option)
    return g_strdup(option);
  const char *env = g_getenv("RIGSCOPE_DB");
  if (env && *env)
    return g_strdup(env);
  return g_build_filename(g_get_user_data_dir(), "rigscope", "rigscope.db", NULL);
}

RsStore *rs_store_open(const char *path, RsStoreOpenFlags flags, GError **error) {
  g_return_val_if_fail(path != NULL, NULL);
  /* a recording that died (kill -9, a crash) left its last seconds in a
   * journal beside the library: they go in first, when it can be written */
  _rs_journal_recover(path);
  sqlite3 *db = _rs_db_open(path, flags, error);
  if (!db)
    return NULL;
  RsStore *self = g_object_new(RS_TYPE_STORE, NULL);
  self->db = db;
  self->path = g_strdup(path);
  self->read_only = (flags & RS_STORE_OPEN_READ_ONLY) != 0;
  return self;
}

const char *rs_store_get_path(RsStore *self) {
  g_return_val_if_fail(RS_IS_STORE(self), NULL);
  return self->path;
}

gboolean rs_store_is_read_only(RsStore *self) {
  g_return_val_if_fail(RS_IS_STORE(self), TRUE);
  return self->read_only;
}

sqlite3 *_rs_store_db(RsStore *self) { return self->db; }

/* ---- sessions ---- */

void rs_session_info_free(RsSessionInfo *info) {
  if (!info)
    return;
  g_free(info->origin);
  g_free(info->port);
  g_free(info->usb_serial);
  g_free(info->fw_version);
  g_free(info->notes);
  g_free(info->axes);
  g_free(info);
}

static char *col_text(sqlite3_stmt *st, int i) {
  const unsigned char *t = sqlite3_column_text(st, i);
  return t ? g_strdup((const char *)t) : NULL;
}

#define SESSION_COLUMNS                                                                            \
  "id, start_us, end_us, origin, port, usb_serial, baud, fw_version, notes, axes,"                 \
  " duration_us, frames, raw_bytes"

static RsSessionInfo *session_from_row(sqlite3_stmt *st) {
  RsSessionInfo *s = g_new0(RsSessionInfo, 1);
  s->id = sqlite3_column_int64(st, 0);
  s->start_us = sqlite3_column_int64(st, 1);
  s->end_us = sqlite3_column_int64(st, 2);
  s->origin = col_text(st, 3);
  s->port = col_text(st, 4);
  s->usb_serial = col_text(st, 5);
  s->baud = (guint)sqlite3_column_int64(st, 6);
  s->fw_version = col_text(st, 7);
  s->notes = col_text(st, 8);
  s->axes = col_text(st, 9);
  if (!s->axes)
    s->axes = g_strdup(RS_AXES_DEFAULT);
  if (!s->origin)
    s->origin = g_strdup("live");
  s->duration_s = sqlite3_column_int64(st, 10) * 1e-6;
  s->frames = sqlite3_column_int64(st, 11);
  s->raw_bytes = sqlite3_column_int64(st, 12);
  return s;
}

GPtrArray *rs_store_list_sessions(RsStore *self, GError **error) {
  g_return_val_if_fail(RS_IS_STORE(self), NULL);
  sqlite3_stmt *st = _rs_db_prepare(
      self->db, "SELECT " SESSION_COLUMNS " FROM session ORDER BY start_us, id", self->path, error);
  if (!st)
    return NULL;
  GPtrArray *out = g_ptr_array_new_with_free_func((GDestroyNotify)rs_session_info_free);
  int rc;
  while ((rc = sqlite3_step(st)) == SQLITE_ROW)
    g_ptr_array_add(out, session_from_row(st));
  sqlite3_finalize(st);
  if (rc != SQLITE_DONE) {
    _rs_db_error(error, self->db, rc, self->path, "reading the sessions");
    g_ptr_array_unref(out);
    return NULL;
  }
  return out;
}

RsSessionInfo *rs_store_get_session(RsStore *self, gint64 id, GError **error) {
  g_return_val_if_fail(RS_IS_STORE(self), NULL);
  sqlite3_stmt *st = _rs_db_prepare(
      self->db, "SELECT " SESSION_COLUMNS " FROM session WHERE id = ?1", self->path, error);
  if (!st)
    return NULL;
  sqlite3_bind_int64(st, 1, id);
  RsSessionInfo *s = NULL;
  int rc = sqlite3_step(st);
  if (rc == SQLITE_ROW)
    s = session_from_row(st);
  else if (rc == SQLITE_DONE)
    g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_NOT_FOUND,
                "there is no session %" G_GINT64_FORMAT " in %s (rigscope-cli sessions "
                "lists them)",
                id, self->path);
  else
    _rs_db_error(error, self->db, rc, self->path, "reading a session");
  sqlite3_finalize(st);
  return s;
}

gint64 rs_store_find_session(RsStore *self, const char *spec, GError **error) {
  g_return_val_if_fail(RS_IS_STORE(self), 0);
  gint64 id = 0;
  if (spec && !g_ascii_strcasecmp(spec, "last")) {
    sqlite3_stmt *st =
        _rs_db_prepare(self->db, "SELECT id FROM session ORDER BY start_us DESC, id DESC LIMIT 1",
                       self->path, error);
    if (!st)
      return 0;
    int rc = sqlite3_step(st);
    if (rc == SQLITE_ROW)
      id = sqlite3_column_int64(st, 0);
    sqlite3_finalize(st);
    if (rc == SQLITE_DONE)
      g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_NOT_FOUND,
                  "there is no session in %s yet: record one (rigscope-cli record --port P)",
                  self->path);
    else if (rc != SQLITE_ROW)
      _rs_db_error(error, self->db, rc, self->path, "reading the sessions");
    return id;
  }
  guint64 v = 0;
  if (!spec || !g_ascii_string_to_unsigned(spec, 10, 1, G_MAXINT64, &v, NULL)) {
    g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_INVALID,
                "'%s' is not a session: give its number (rigscope-cli sessions lists them) "
                "or 'last'",
                spec ? spec : "");
    return 0;
  }
  RsSessionInfo *info = rs_store_get_session(self, (gint64)v, error);
  if (!info)
    return 0;
  rs_session_info_free(info);
  return (gint64)v;
}

static gboolean check_writable(RsStore *self, GError **error) {
  if (!self->read_only)
    return TRUE;
  g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_READ_ONLY, "%s was opened read-only",
              self->path);
  return FALSE;
}

/* Step a prepared one-row UPDATE and finalize it; FALSE with
 * RS_STORE_ERROR_NOT_FOUND when no row `what` (session, calibration) has
 * that id. */
static gboolean step_update(RsStore *self, sqlite3_stmt *st, const char *what, gint64 id,
                            GError **error) {
  int rc = sqlite3_step(st);
  sqlite3_finalize(st);
  if (rc != SQLITE_DONE) {
    g_autofree char *doing = g_strdup_printf("updating a %s", what);
    return _rs_db_error(error, self->db, rc, self->path, doing);
  }
  if (sqlite3_changes(self->db) == 0) {
    g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_NOT_FOUND,
                "there is no %s %" G_GINT64_FORMAT " in %s", what, id, self->path);
    return FALSE;
  }
  return TRUE;
}

/* A session update with (text or NULL, id). */
static gboolean update_session(RsStore *self, const char *sql, const char *text, gint64 id,
                               GError **error) {
  if (!check_writable(self, error))
    return FALSE;
  sqlite3_stmt *st = _rs_db_prepare(self->db, sql, self->path, error);
  if (!st)
    return FALSE;
  if (text)
    sqlite3_bind_text(st, 1, text, -1, SQLITE_TRANSIENT);
  else
    sqlite3_bind_null(st, 1);
  sqlite3_bind_int64(st, 2, id);
  return step_update(self, st, "session", id, error);
}

gboolean rs_store_set_session_notes(RsStore *self, gint64 id, const char *notes, GError **error) {
  g_return_val_if_fail(RS_IS_STORE(self), FALSE);
  return update_session(self, "UPDATE session SET notes = ?1 WHERE id = ?2", notes, id, error);
}

gboolean rs_store_set_session_axes(RsStore *self, gint64 id, const char *axes, GError **error) {
  g_return_val_if_fail(RS_IS_STORE(self), FALSE);
  rs_axes a;
  if (!rs_axes_parse(axes, &a, NULL)) {
    g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_INVALID,
                "'%s' is not an axis mapping: write the body x, y, z axes as chip "
                "axes with signs, like x,-y,-z",
                axes ? axes : "");
    return FALSE;
  }
  char txt[16];
  rs_axes_format(&a, txt, sizeof txt);
  return update_session(self, "UPDATE session SET axes = ?1 WHERE id = ?2", txt, id, error);
}

gboolean rs_store_session_is_recording(RsStore *self, gint64 id) {
  g_return_val_if_fail(RS_IS_STORE(self), FALSE);
  return _rs_journal_is_live(self->path, id);
}

gboolean rs_store_delete_session(RsStore *self, gint64 id, GError **error) {
  g_return_val_if_fail(RS_IS_STORE(self), FALSE);
  if (!check_writable(self, error))
    return FALSE;
  if (_rs_journal_is_live(self->path, id)) {
    g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_BUSY,
                "session %" G_GINT64_FORMAT " is being recorded: stop the recording first", id);
    return FALSE;
  }
  /* the session's rows in every table, its own row last */
  static const char *const deletes[] = {
      "DELETE FROM imu_frame WHERE session = ?1",   "DELETE FROM mag_frame WHERE session = ?1",
      "DELETE FROM range_frame WHERE session = ?1", "DELETE FROM status_frame WHERE session = ?1",
      "DELETE FROM text_frame WHERE session = ?1",  "DELETE FROM other_frame WHERE session = ?1",
      "DELETE FROM event WHERE session = ?1",       "DELETE FROM raw_chunk WHERE session = ?1",
      "DELETE FROM counters WHERE session = ?1",    "DELETE FROM session WHERE id = ?1"};
  if (!_rs_db_exec(self->db, "BEGIN IMMEDIATE", self->path, error))
    return FALSE;
  int rc = SQLITE_OK;
  for (guint i = 0; i < G_N_ELEMENTS(deletes) && rc == SQLITE_OK; i++) {
    sqlite3_stmt *st = NULL;
    rc = sqlite3_prepare_v2(self->db, deletes[i], -1, &st, NULL);
    if (rc == SQLITE_OK) {
      sqlite3_bind_int64(st, 1, id);
      rc = sqlite3_step(st);
      rc = rc == SQLITE_DONE ? SQLITE_OK : rc;
    }
    sqlite3_finalize(st);
  }
  gboolean found = rc == SQLITE_OK && sqlite3_changes(self->db) > 0; /* the session row */
  if (found)
    rc = sqlite3_exec(self->db, "COMMIT", NULL, NULL, NULL);
  if (rc != SQLITE_OK || !found) {
    if (rc != SQLITE_OK)
      _rs_db_error(error, self->db, rc, self->path, "deleting a session");
    else
      g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_NOT_FOUND,
                  "there is no session %" G_GINT64_FORMAT " in %s", id, self->path);
    sqlite3_exec(self->db, "ROLLBACK", NULL, NULL, NULL);
    return FALSE;
  }
  /* what a dead recording of it left (the open folded it already, unless
   * the library could not be written then) goes too */
  g_autofree char *journal = _rs_journal_path(self->path, id);
  g_unlink(journal);
  return TRUE;
}

/* ---- finding an import again ---- */

typedef struct {
  GChecksum *sum;
} hash_ctx;

static gboolean hash_raw(const guint8 *data, gsize len, gint64 host_us, gpointer user_data) {
  g_checksum_update(((hash_ctx *)user_data)->sum, data, (gssize)len);
  return TRUE;
}

gint64 rs_store_find_import(RsStore *self, gint64 size, const char *sha256, GError **error) {
  g_return_val_if_fail(RS_IS_STORE(self), 0);
  g_return_val_if_fail(sha256 != NULL, 0);
  /* an import stores the capture's bytes as they are: only sessions of the
   * same size can be the same, and only those are read and hashed */
  sqlite3_stmt *st = _rs_db_prepare(
      self->db, "SELECT id FROM session WHERE origin = 'import' AND raw_bytes = ?1 ORDER BY id",
      self->path, error);
  if (!st)
    return 0;
  sqlite3_bind_int64(st, 1, size);
  g_autoptr(GArray) ids = g_array_new(FALSE, FALSE, sizeof(gint64));
  int rc;
  while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
    gint64 id = sqlite3_column_int64(st, 0);
    g_array_append_val(ids, id);
  }
  sqlite3_finalize(st);
  if (rc != SQLITE_DONE) {
    _rs_db_error(error, self->db, rc, self->path, "reading the sessions");
    return 0;
  }
  for (guint i = 0; i < ids->len; i++) {
    gint64 id = g_array_index(ids, gint64, i);
    hash_ctx c = {g_checksum_new(G_CHECKSUM_SHA256)};
    gboolean ok = rs_store_read_raw(self, id, hash_raw, &c, error);
    gboolean same = ok && !g_ascii_strcasecmp(g_checksum_get_string(c.sum), sha256);
    g_checksum_free(c.sum);
    if (!ok)
      return 0;
    if (same)
      return id;
  }
  return 0;
}

/* ---- statistics ---- */

/*
 * The statistics come from one query per table. Each runs with ?1 bound to
 * the session and hands its result rows to a reader; type and kind say
 * which message type and sample kind a frame table holds (-1: none).
 */
typedef void (*stats_reader)(sqlite3_stmt *st, int type, int kind, RsSessionStats *out);

/* A sum of counts (SQL total(), a double) as gint64: a hostile library's
 * counts of 2^63 made the conversion undefined. */
static gint64 sum_i64(double v) {
  if (isnan(v))
    return 0;
  return v >= 9.2e18 ? G_MAXINT64 : v <= -9.2e18 ? G_MININT64 : (gint64)v;
}

/* frames (rows) and samples (elements) of a frame table */
static void read_frames(sqlite3_stmt *st, int type, int kind, RsSessionStats *out) {
  if (type >= 0) {
    out->frames_per_type[type] = sqlite3_column_int64(st, 0);
    out->frames += sqlite3_column_int64(st, 0);
  }
  out->samples[kind] = sum_i64(sqlite3_column_double(st, 1));
}

/* frames of the types without a table of their own: (type, count) */
static void read_other_frames(sqlite3_stmt *st, int type, int kind, RsSessionStats *out) {
  gint64 t = sqlite3_column_int64(st, 0), n = sqlite3_column_int64(st, 1);
  if (t >= 0 && t < RS_MSG_TYPE_COUNT)
    out->frames_per_type[t] += n;
  out->frames += n;
}

/* the newest link counters (run after read_events: the decoder's restarts
 * win over the events counted, which a session without counters keeps) */
static void read_counters(sqlite3_stmt *st, int type, int kind, RsSessionStats *out) {
  out->bytes_in = sqlite3_column_int64(st, 0);
  out->integrity_failures = sqlite3_column_int64(st, 1);
  out->lost_frames = sqlite3_column_int64(st, 2);
  out->restarts = sqlite3_column_int64(st, 3);
}

/* events per kind: (kind, count, total value, max value) */
static void read_events(sqlite3_stmt *st, int type, int kind, RsSessionStats *out) {
  int k = rs_event_kind_from_name((const char *)sqlite3_column_text(st, 0));
  gint64 n = sqlite3_column_int64(st, 1);
  if (k == RS_EVENT_DISCONNECTED)
    out->gaps = (guint)n;
  else if (k == RS_EVENT_RECONNECTED) {
    out->gaps_unclosed = (guint)n; /* reconnections, for now */
    out->gap_total_s = sqlite3_column_double(st, 2);
    out->gap_max_s = sqlite3_column_double(st, 3);
  } else if (k == RS_EVENT_WRONG_BAUD)
    out->wrong_baud_events = (guint)n;
  else if (k == RS_EVENT_RIG_RESTART)
    out->restarts = n;
}

/* what the rig itself reported last */
static void read_rig_report(sqlite3_stmt *st, int type, int kind, RsSessionStats *out) {
  out->rig_frames_sent = sqlite3_column_int64(st, 0);
  out->rig_tx_dropped = sqlite3_column_int64(st, 1);
}

gboolean rs_store_get_session_stats(RsStore *self, gint64 id, RsSessionStats *out, GError **error) {
  g_return_val_if_fail(RS_IS_STORE(self), FALSE);
  g_return_val_if_fail(out != NULL, FALSE);
  memset(out, 0, sizeof *out);
  g_autoptr(RsSessionInfo) info = rs_store_get_session(self, id, error);
  if (!info)
    return FALSE;
  static const struct {
    const char *sql;
    stats_reader read;
    int type, kind;
  } queries[] = {
      {"SELECT count(*), total(count) FROM imu_frame WHERE session = ?1", read_frames, RS_MSG_IMU,
       RS_SAMPLE_IMU},
      {"SELECT count(*), total(count) FROM mag_frame WHERE session = ?1", read_frames, RS_MSG_MAG,
       RS_SAMPLE_MAG},
      {"SELECT count(*), total(count) FROM range_frame WHERE session = ?1", read_frames,
       RS_MSG_RANGE, RS_SAMPLE_RANGE},
      {"SELECT count(*), count(*) FROM status_frame WHERE session = ?1", read_frames, RS_MSG_STATUS,
       RS_SAMPLE_STATUS},
      {"SELECT count(*), count(*) FROM text_frame WHERE session = ?1", read_frames, RS_MSG_TEXT,
       RS_SAMPLE_TEXT},
      {"SELECT 0, count(*) FROM event WHERE session = ?1", read_frames, -1, RS_SAMPLE_EVENT},
      {"SELECT type, count(*) FROM other_frame WHERE session = ?1 GROUP BY type", read_other_frames,
       -1, -1},
      {"SELECT kind, count(*), total(value), max(value) FROM event WHERE session = ?1"
       " GROUP BY kind",
       read_events, -1, -1},
      {"SELECT bytes_in, integrity_failures, lost_frames, restarts FROM counters"
       " WHERE session = ?1 ORDER BY host_us DESC, id DESC LIMIT 1",
       read_counters, -1, -1},
      {"SELECT frames_sent, tx_dropped FROM status_frame WHERE session = ?1"
       " ORDER BY t_us DESC, id DESC LIMIT 1",
       read_rig_report, -1, -1},
  };
  for (guint i = 0; i < G_N_ELEMENTS(queries); i++) {
    sqlite3_stmt *st = _rs_db_prepare(self->db, queries[i].sql, self->path, error);
    if (!st)
      return FALSE;
    sqlite3_bind_int64(st, 1, id);
    int rc;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW)
      queries[i].read(st, queries[i].type, queries[i].kind, out);
    sqlite3_finalize(st);
    if (rc != SQLITE_DONE)
      return _rs_db_error(error, self->db, rc, self->path, "reading the session's statistics");
  }
  /* disconnections that no reconnection closed */
  out->gaps_unclosed = out->gaps > out->gaps_unclosed ? out->gaps - out->gaps_unclosed : 0;
  return TRUE;
}

/* ---- calibrations ---- */

void rs_calibration_free(RsCalibration *c) {
  if (!c)
    return;
  g_free(c->kind);
  g_free(c->json);
  g_free(c);
}

#define CALIB_COLUMNS "id, kind, json, created_us, session, accepted"

static RsCalibration *calib_from_row(sqlite3_stmt *st) {
  RsCalibration *c = g_new0(RsCalibration, 1);
  c->id = sqlite3_column_int64(st, 0);
  c->kind = col_text(st, 1);
  c->json = col_text(st, 2);
  c->created_us = sqlite3_column_int64(st, 3);
  c->session = sqlite3_column_int64(st, 4);
  c->accepted = sqlite3_column_int64(st, 5) != 0;
  return c;
}

gint64 rs_store_add_calibration(RsStore *self, const char *kind, const char *json, gint64 session,
                                gboolean accepted, GError **error) {
  g_return_val_if_fail(RS_IS_STORE(self), 0);
  if (!kind || !*kind || !json || !g_utf8_validate(json, -1, NULL) ||
      !g_utf8_validate(kind, -1, NULL)) {
    g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_INVALID,
                "a calibration needs a kind and UTF-8 JSON text");
    return 0;
  }
  if (!check_writable(self, error))
    return 0;
  sqlite3_stmt *st =
      _rs_db_prepare(self->db,
                     "INSERT INTO calibration (kind, json, created_us, session, accepted)"
                     " VALUES (?1, ?2, ?3, ?4, ?5)",
                     self->path, error);
  if (!st)
    return 0;
  sqlite3_bind_text(st, 1, kind, -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(st, 2, json, -1, SQLITE_TRANSIENT);
  sqlite3_bind_int64(st, 3, g_get_real_time());
  if (session > 0)
    sqlite3_bind_int64(st, 4, session);
  else
    sqlite3_bind_null(st, 4);
  sqlite3_bind_int(st, 5, accepted ? 1 : 0);
  int rc = sqlite3_step(st);
  sqlite3_finalize(st);
  if (rc != SQLITE_DONE) {
    _rs_db_error(error, self->db, rc, self->path, "saving a calibration");
    return 0;
  }
  gint64 id = sqlite3_last_insert_rowid(self->db);
  if (id <= 0) {
    /* a damaged file whose numbers are all negative: SQLite counts on
     * from the largest, to 0 and below, which names no calibration */
    g_autofree char *del =
        g_strdup_printf("DELETE FROM calibration WHERE id = %" G_GINT64_FORMAT, id);
    _rs_db_exec(self->db, del, self->path, NULL);
    g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_CORRUPT,
                "%s is damaged: its calibrations are numbered below 1; save the calibration "
                "into another library (--db)",
                self->path);
    return 0;
  }
  return id;
}

static GPtrArray *calib_query(RsStore *self, const char *sql, const char *text, gint64 num,
                              int limit_one, GError **error) {
  sqlite3_stmt *st = _rs_db_prepare(self->db, sql, self->path, error);
  if (!st)
    return NULL;
  if (text)
    sqlite3_bind_text(st, 1, text, -1, SQLITE_TRANSIENT);
  else
    sqlite3_bind_int64(st, 1, num);
  GPtrArray *out = g_ptr_array_new_with_free_func((GDestroyNotify)rs_calibration_free);
  int rc;
  while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
    g_ptr_array_add(out, calib_from_row(st));
    if (limit_one) {
      rc = SQLITE_DONE;
      break;
    }
  }
  sqlite3_finalize(st);
  if (rc != SQLITE_DONE) {
    _rs_db_error(error, self->db, rc, self->path, "reading calibrations");
    g_ptr_array_unref(out);
    return NULL;
  }
  return out;
}

RsCalibration *rs_store_get_calibration(RsStore *self, gint64 id, GError **error) {
  g_return_val_if_fail(RS_IS_STORE(self), NULL);
  g_autoptr(GPtrArray) a = calib_query(
      self, "SELECT " CALIB_COLUMNS " FROM calibration WHERE id = ?1", NULL, id, 1, error);
  if (!a)
    return NULL;
  if (a->len == 0) {
    g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_NOT_FOUND,
                "there is no calibration %" G_GINT64_FORMAT " in %s", id, self->path);
    return NULL;
  }
  return g_ptr_array_steal_index(a, 0);
}

RsCalibration *rs_store_latest_calibration(RsStore *self, const char *kind, gboolean accepted_only,
                                           GError **error) {
  g_return_val_if_fail(RS_IS_STORE(self), NULL);
  g_return_val_if_fail(kind != NULL, NULL);
  g_autoptr(GPtrArray) a = calib_query(
      self,
      accepted_only ? "SELECT " CALIB_COLUMNS " FROM calibration WHERE kind = ?1 AND accepted"
                      " ORDER BY created_us DESC, id DESC"
                    : "SELECT " CALIB_COLUMNS " FROM calibration WHERE kind = ?1"
                      " ORDER BY created_us DESC, id DESC",
      kind, 0, 1, error);
  if (!a || a->len == 0)
    return NULL;
  return g_ptr_array_steal_index(a, 0);
}

GPtrArray *rs_store_list_calibrations(RsStore *self, const char *kind, GError **error) {
  g_return_val_if_fail(RS_IS_STORE(self), NULL);
  if (kind)
    return calib_query(self,
                       "SELECT " CALIB_COLUMNS " FROM calibration WHERE kind = ?1"
                       " ORDER BY created_us DESC, id DESC",
                       kind, 0, 0, error);
  return calib_query(self,
                     "SELECT " CALIB_COLUMNS " FROM calibration WHERE ?1 = ?1"
                     " ORDER BY created_us DESC, id DESC",
                     NULL, 0, 0, error);
}

gboolean rs_store_set_calibration_accepted(RsStore *self, gint64 id, gboolean accepted,
                                           GError **error) {
  g_return_val_if_fail(RS_IS_STORE(self), FALSE);
  if (!check_writable(self, error))
    return FALSE;
  sqlite3_stmt *st = _rs_db_prepare(self->db, "UPDATE calibration SET accepted = ?1 WHERE id = ?2",
                                    self->path, error);
  if (!st)
    return FALSE;
  sqlite3_bind_int(st, 1, accepted ? 1 : 0);
  sqlite3_bind_int64(st, 2, id);
  return step_update(self, st, "calibration", id, error);
}
