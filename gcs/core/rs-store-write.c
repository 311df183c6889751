/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Writing rows: one per frame, raw chunks, events, counters (see
 * rs-store-private.h). Only bound parameters. A row that is already there
 * (the same key: a journal folded again after a crash) is left alone and
 * not counted. */
#include "rs-store-private.h"

#include <math.h>
#include <string.h>

#include "rs-convert.h"

enum {
  ST_IMU,
  ST_MAG,
  ST_RANGE,
  ST_STATUS,
  ST_TEXT,
  ST_OTHER,
  ST_EVENT,
  ST_RAW,
  ST_COUNTERS,
  ST_SUMMARY,
  ST_FW,
  ST_COUNT
};

#define HEAD "session, t_us, id, host_us, seq, restart"

static const char *const sql[ST_COUNT] = {
    [ST_IMU] = "INSERT OR IGNORE INTO imu_frame (" HEAD ", n, period_us, cfg, count, data)"
               " VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11)",
    [ST_MAG] = "INSERT OR IGNORE INTO mag_frame (" HEAD ", period_ms, cfg, count, data)"
               " VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10)",
    [ST_RANGE] =
        "INSERT OR IGNORE INTO range_frame (" HEAD ", period_ms, temp_cC, flags, count, data)"
        " VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11)",
    [ST_STATUS] =
        "INSERT OR IGNORE INTO status_frame (" HEAD ", uptime_ms, frames_sent, tx_dropped, frame)"
        " VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10)",
    [ST_TEXT] = "INSERT OR IGNORE INTO text_frame (" HEAD ", level, text)"
                " VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)",
    [ST_OTHER] = "INSERT OR IGNORE INTO other_frame (" HEAD ", type, frame)"
                 " VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)",
    [ST_EVENT] = "INSERT OR IGNORE INTO event (session, t_us, id, host_us, kind, value, text)"
                 " VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)",
    /* raw_chunk has a rowid of its own: a chunk is there when its offset is */
    [ST_RAW] = "INSERT INTO raw_chunk (session, offset, host_us, data) SELECT ?1, ?2, ?3, ?4"
               " WHERE NOT EXISTS (SELECT 1 FROM raw_chunk WHERE session = ?1 AND offset = ?2)",
    [ST_COUNTERS] = "INSERT OR IGNORE INTO counters (session, host_us, id, bytes_in, frames_ok,"
                    " integrity_failures, lost_frames, restarts, resyncs, bytes_discarded,"
                    " rtt_us) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11)",
    [ST_SUMMARY] = "UPDATE session SET duration_us = max(duration_us, ?2), frames = ?3,"
                   " raw_bytes = ?4, max_span_us = max(max_span_us, ?5) WHERE id = ?1",
    [ST_FW] = "UPDATE session SET fw_version = ?2 WHERE id = ?1 AND fw_version IS NULL",
};

G_STATIC_ASSERT(ST_COUNT <= G_N_ELEMENTS(((_rs_writer *)0)->st));

static int query_i64(sqlite3 *db, const char *q, gint64 session, gint64 *out) {
  sqlite3_stmt *st = NULL;
  int rc = sqlite3_prepare_v2(db, q, -1, &st, NULL);
  if (rc == SQLITE_OK) {
    sqlite3_bind_int64(st, 1, session);
    rc = sqlite3_step(st);
    if (rc == SQLITE_ROW) {
      *out = sqlite3_column_int64(st, 0);
      rc = SQLITE_OK;
    }
  }
  sqlite3_finalize(st);
  return rc;
}

int _rs_writer_init(_rs_writer *w, sqlite3 *db, gint64 session) {
  memset(w, 0, sizeof *w);
  w->db = db;
  w->session = session;
  for (int i = 0; i < ST_COUNT; i++) {
    int rc = sqlite3_prepare_v3(db, sql[i], -1, SQLITE_PREPARE_PERSISTENT, &w->st[i], NULL);
    if (rc != SQLITE_OK) {
      _rs_writer_clear(w);
      return rc;
    }
  }
  /* continue an existing session's totals (a migration appends) */
  int rc = query_i64(db, "SELECT frames FROM session WHERE id = ?1", session, &w->frames);
  if (rc == SQLITE_OK)
    rc = query_i64(db, "SELECT raw_bytes FROM session WHERE id = ?1", session, &w->raw_bytes);
  if (rc == SQLITE_OK)
    rc = query_i64(db,
                   "SELECT 1 + max(coalesce((SELECT max(id) FROM event WHERE session = ?1), 0),"
                   " coalesce((SELECT max(id) FROM counters WHERE session = ?1), 0))",
                   session, &w->next_id);
  if (rc != SQLITE_OK)
    _rs_writer_clear(w);
  return rc;
}

void _rs_writer_clear(_rs_writer *w) {
  for (int i = 0; i < ST_COUNT; i++) {
    sqlite3_finalize(w->st[i]);
    w->st[i] = NULL;
  }
}

static int step_reset(sqlite3_stmt *st) {
  int rc = sqlite3_step(st);
  sqlite3_reset(st);
  return rc == SQLITE_DONE ? SQLITE_OK : rc;
}

/* The row id to use: the one given, else the next. */
static gint64 row_id(_rs_writer *w, gint64 id) {
  if (id < 0)
    return w->next_id++;
  if (id >= w->next_id)
    w->next_id = id + 1;
  return id;
}

static void bind_head(_rs_writer *w, sqlite3_stmt *st, const rs_msg *m, gint64 t_us, gint64 host_us,
                      gint64 id) {
  sqlite3_bind_int64(st, 1, w->session);
  sqlite3_bind_int64(st, 2, t_us);
  sqlite3_bind_int64(st, 3, row_id(w, id));
  sqlite3_bind_int64(st, 4, host_us);
  sqlite3_bind_int(st, 5, m->seq);
  sqlite3_bind_int(st, 6, m->restart);
}

static void put16(guint8 *p, guint v) {
  p[0] = (guint8)v;
  p[1] = (guint8)(v >> 8);
}

static void put32(guint8 *p, guint32 v) {
  for (int i = 0; i < 4; i++)
    p[i] = (guint8)(v >> (8 * i));
}

static void note_span(_rs_writer *w, const rs_msg *m, gint64 t_us) {
  size_t n = rs_msg_sample_count(m);
  gint64 span = n ? rs_msg_element_offset_us(m, n - 1) : 0;
  if (span > w->max_span_us)
    w->max_span_us = span;
  if (t_us + span > w->max_t_us)
    w->max_t_us = t_us + span;
}

int _rs_writer_frame(_rs_writer *w, const rs_msg *m, gint64 t_us, gint64 host_us, gint64 id) {
  sqlite3_stmt *st;
  guint8 blob[RS_IMU_BLOCKS_MAX * RS_IMU_BLOB_BLOCK];
  int rc;
  size_t n = rs_msg_sample_count(m);
  switch (m->type) {
  case RS_MSG_IMU: {
    const rs_imu *x = &m->u.imu;
    for (size_t b = 0; b < n; b++) {
      guint8 *p = blob + b * RS_IMU_BLOB_BLOCK;
      for (int a = 0; a < 3; a++) {
        put16(p + 2 * a, (guint16)x->block[b].acc[a]);
        put32(p + 6 + 4 * a, (guint32)x->block[b].gyr_sum[a]);
      }
    }
    st = w->st[ST_IMU];
    bind_head(w, st, m, t_us, host_us, id);
    sqlite3_bind_int(st, 7, x->n);
    sqlite3_bind_int(st, 8, x->period_us);
    sqlite3_bind_int(
        st, 9, (x->accel_fs & 3) | (x->gyro_fs & 3) << 2 | (x->dlpf & 7) << 4 | (x->held & 1) << 7);
    sqlite3_bind_int(st, 10, (int)n);
    sqlite3_bind_blob(st, 11, blob, (int)(n * RS_IMU_BLOB_BLOCK), SQLITE_STATIC);
    rc = step_reset(st);
    break;
  }
  case RS_MSG_MAG: {
    const rs_mag *x = &m->u.mag;
    for (size_t i = 0; i < n; i++)
      for (int a = 0; a < 3; a++)
        put16(blob + i * RS_MAG_BLOB_SAMPLE + 2 * a, (guint16)x->xyz[i][a]);
    st = w->st[ST_MAG];
    bind_head(w, st, m, t_us, host_us, id);
    sqlite3_bind_int(st, 7, x->period_ms);
    sqlite3_bind_int(
        st, 8, (x->gain & 7) | (x->rate & 7) << 3 | (x->overflow & 1) << 6 | (x->chip & 1) << 7);
    sqlite3_bind_int(st, 9, (int)n);
    sqlite3_bind_blob(st, 10, blob, (int)(n * RS_MAG_BLOB_SAMPLE), SQLITE_STATIC);
    rc = step_reset(st);
    break;
  }
  case RS_MSG_RANGE: {
    const rs_range *x = &m->u.range;
    for (size_t i = 0; i < n; i++)
      put16(blob + i * RS_RANGE_BLOB_SAMPLE, x->echo_us[i]);
    st = w->st[ST_RANGE];
    bind_head(w, st, m, t_us, host_us, id);
    sqlite3_bind_int(st, 7, x->period_ms);
    sqlite3_bind_int(st, 8, x->temp_cC);
    sqlite3_bind_int(st, 9, x->flags);
    sqlite3_bind_int(st, 10, (int)n);
    sqlite3_bind_blob(st, 11, blob, (int)(n * RS_RANGE_BLOB_SAMPLE), SQLITE_STATIC);
    rc = step_reset(st);
    break;
  }
  case RS_MSG_STATUS: {
    guint8 f[RS_FRAME_MAX];
    size_t len = rs_encode(m, f, sizeof f);
    const rs_status *s = &m->u.status;
    st = w->st[ST_STATUS];
    bind_head(w, st, m, t_us, host_us, id);
    sqlite3_bind_int64(st, 7, s->uptime_ms);
    sqlite3_bind_int64(st, 8, s->frames_sent);
    sqlite3_bind_int64(st, 9, s->tx_dropped);
    sqlite3_bind_blob(st, 10, f, (int)len, SQLITE_STATIC);
    rc = step_reset(st);
    if (rc == SQLITE_OK && !w->fw_known) {
      char v[24];
      g_snprintf(v, sizeof v, "%u.%u.%u", s->fw_major, s->fw_minor, s->fw_patch);
      sqlite3_bind_int64(w->st[ST_FW], 1, w->session);
      sqlite3_bind_text(w->st[ST_FW], 2, v, -1, SQLITE_TRANSIENT);
      rc = step_reset(w->st[ST_FW]);
      w->fw_known = TRUE;
    }
    break;
  }
  case RS_MSG_TEXT: {
    char text[RS_TEXT_MAX + 1];
    size_t len = MIN(m->u.text.len, RS_TEXT_MAX);
    memcpy(text, m->u.text.text, len);
    text[len] = '\0';
    /* the rig's bytes may be anything: store valid UTF-8 only */
    g_autofree char *clean = g_utf8_make_valid(text, -1);
    st = w->st[ST_TEXT];
    bind_head(w, st, m, t_us, host_us, id);
    sqlite3_bind_int(st, 7, m->u.text.level);
    sqlite3_bind_text(st, 8, clean, -1, SQLITE_TRANSIENT);
    rc = step_reset(st);
    break;
  }
  default: {
    guint8 f[RS_FRAME_MAX];
    size_t len = rs_encode(m, f, sizeof f);
    st = w->st[ST_OTHER];
    bind_head(w, st, m, t_us, host_us, id);
    sqlite3_bind_int(st, 7, m->type);
    sqlite3_bind_blob(st, 8, f, (int)len, SQLITE_STATIC);
    rc = step_reset(st);
    break;
  }
  }
  if (rc == SQLITE_OK && sqlite3_changes(w->db) > 0) {
    w->frames++;
    note_span(w, m, t_us);
  }
  return rc;
}

int _rs_writer_raw(_rs_writer *w, const guint8 *data, gsize len, gint64 host_us, gint64 offset) {
  if (len == 0)
    return SQLITE_OK;
  if (offset < 0)
    offset = w->raw_bytes;
  sqlite3_stmt *st = w->st[ST_RAW];
  sqlite3_bind_int64(st, 1, w->session);
  sqlite3_bind_int64(st, 2, offset);
  sqlite3_bind_int64(st, 3, host_us);
  sqlite3_bind_blob(st, 4, data, (int)len, SQLITE_STATIC);
  int rc = step_reset(st);
  if (rc == SQLITE_OK)
    w->raw_bytes = MAX(w->raw_bytes, offset + (gint64)len);
  return rc;
}

int _rs_writer_event(_rs_writer *w, guint kind, gint64 t_us, gint64 host_us, double value,
                     const char *text, gint64 id) {
  sqlite3_stmt *st = w->st[ST_EVENT];
  g_autofree char *clean = g_utf8_make_valid(text ? text : "", -1);
  sqlite3_bind_int64(st, 1, w->session);
  sqlite3_bind_int64(st, 2, t_us);
  sqlite3_bind_int64(st, 3, row_id(w, id));
  sqlite3_bind_int64(st, 4, host_us);
  sqlite3_bind_text(st, 5, rs_event_kind_name(kind), -1, SQLITE_STATIC);
  sqlite3_bind_double(st, 6, value);
  sqlite3_bind_text(st, 7, clean, -1, SQLITE_TRANSIENT);
  return step_reset(st);
}

int _rs_writer_counters(_rs_writer *w, const rs_counters *c, gint64 host_us, double rtt_s,
                        gint64 id) {
  sqlite3_stmt *st = w->st[ST_COUNTERS];
  sqlite3_bind_int64(st, 1, w->session);
  sqlite3_bind_int64(st, 2, host_us);
  sqlite3_bind_int64(st, 3, row_id(w, id));
  sqlite3_bind_int64(st, 4, c->bytes_in);
  sqlite3_bind_int64(st, 5, c->frames_ok);
  sqlite3_bind_int64(st, 6, c->integrity_failures);
  sqlite3_bind_int64(st, 7, c->lost_frames);
  sqlite3_bind_int64(st, 8, c->restarts);
  sqlite3_bind_int64(st, 9, c->resyncs);
  sqlite3_bind_int64(st, 10, c->bytes_discarded);
  if (isnan(rtt_s))
    sqlite3_bind_null(st, 11);
  else
    sqlite3_bind_int64(st, 11, (gint64)(rtt_s * 1e6));
  return step_reset(st);
}

int _rs_writer_summary(_rs_writer *w) {
  sqlite3_stmt *st = w->st[ST_SUMMARY];
  sqlite3_bind_int64(st, 1, w->session);
  sqlite3_bind_int64(st, 2, MAX(w->max_t_us, 0));
  sqlite3_bind_int64(st, 3, w->frames);
  sqlite3_bind_int64(st, 4, w->raw_bytes);
  sqlite3_bind_int64(st, 5, w->max_span_us);
  return step_reset(st);
}
