/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Reading a session's samples in time order: one statement per sample
 * table, each walking its (session, t_us) key, merged here. Raw counts are
 * converted with the session's axis mapping.
 */
#include "rs-store-private.h"

#include <math.h>
#include <string.h>

#include "rs-convert.h"

static const char *const read_sql[RS_SAMPLE_KIND_COUNT] = {
    [RS_SAMPLE_IMU] = "SELECT t_us, host_us, seq, restart, n, period_us, cfg, count, data"
                      " FROM imu_frame WHERE session = ?1 AND t_us >= ?2 AND t_us < ?3"
                      " ORDER BY t_us, id",
    [RS_SAMPLE_MAG] = "SELECT t_us, host_us, seq, restart, period_ms, cfg, count, data"
                      " FROM mag_frame WHERE session = ?1 AND t_us >= ?2 AND t_us < ?3"
                      " ORDER BY t_us, id",
    [RS_SAMPLE_RANGE] = "SELECT t_us, host_us, seq, restart, period_ms, temp_cC, flags, count,"
                        " data FROM range_frame WHERE session = ?1 AND t_us >= ?2 AND t_us < ?3"
                        " ORDER BY t_us, id",
    [RS_SAMPLE_STATUS] = "SELECT t_us, host_us, seq, restart, frame"
                         " FROM status_frame WHERE session = ?1 AND t_us >= ?2 AND t_us < ?3"
                         " ORDER BY t_us, id",
    [RS_SAMPLE_TEXT] = "SELECT t_us, host_us, seq, restart, level, text"
                       " FROM text_frame WHERE session = ?1 AND t_us >= ?2 AND t_us < ?3"
                       " ORDER BY t_us, id",
    [RS_SAMPLE_EVENT] = "SELECT t_us, host_us, 0, 0, kind, value, text"
                        " FROM event WHERE session = ?1 AND t_us >= ?2 AND t_us < ?3"
                        " ORDER BY t_us, id",
};

/* One table's walk: the current row (a frame) and the element of it that
 * is the cursor's sample. */
typedef struct {
  sqlite3_stmt *st;
  unsigned kind;
  gboolean have;
  gint64 t_us; /* of the current sample */
  rs_sample s;
  /* the current frame */
  gint64 frame_t_us;
  guint elem, count;
  guint8 data[RS_IMU_BLOCKS_MAX * RS_IMU_BLOB_BLOCK];
  union {
    rs_imu_raw imu;
    rs_mag_raw mag;
    rs_range_raw range;
  } raw;
  gint64 step_us; /* between elements */
} cursor;

typedef struct {
  const rs_axes *axes;
  gint64 lo, hi; /* the range asked for, µs */
} read_ctx;

static gint64 to_us(double t, gint64 dflt) {
  if (isnan(t))
    return dflt;
  if (t <= -9.2e12)
    return G_MININT64;
  if (t >= 9.2e12)
    return G_MAXINT64;
  return (gint64)floor(t * 1e6 + 0.5);
}

static gint64 i64(sqlite3_stmt *st, int i) { return sqlite3_column_int64(st, i); }
static gint16 get16(const guint8 *p) { return (gint16)(p[0] | p[1] << 8); }
static gint32 get32(const guint8 *p) {
  return (gint32)((guint32)p[0] | (guint32)p[1] << 8 | (guint32)p[2] << 16 | (guint32)p[3] << 24);
}

/* Copy the row's blob; FALSE when it does not hold `count` elements. */
static gboolean load_blob(cursor *c, int col, guint elem_size) {
  const guint8 *b = sqlite3_column_blob(c->st, col);
  int len = sqlite3_column_bytes(c->st, col);
  if (!b || c->count == 0 || (guint)len != c->count * elem_size || (gsize)len > sizeof c->data)
    return FALSE;
  memcpy(c->data, b, (size_t)len);
  return TRUE;
}

/* The head of every sample from the current row. */
static void row_head(cursor *c) {
  memset(&c->s, 0, sizeof c->s);
  c->s.kind = (uint8_t)c->kind;
  c->s.host_t = i64(c->st, 1) * 1e-6;
  c->s.seq = (uint16_t)i64(c->st, 2);
  c->s.restart = (uint8_t)i64(c->st, 3);
}

/* Parse a frame row of IMU/MAG/RANGE; FALSE when it is malformed (skip). */
static gboolean parse_frame(cursor *c) {
  sqlite3_stmt *st = c->st;
  c->frame_t_us = i64(st, 0);
  c->elem = 0;
  switch (c->kind) {
  case RS_SAMPLE_IMU: {
    gint64 cfg = i64(st, 6);
    c->raw.imu = (rs_imu_raw){
        .n = (uint8_t)i64(st, 4),
        .period_us = (uint16_t)i64(st, 5),
        .accel_fs = (uint8_t)(cfg & 3),
        .gyro_fs = (uint8_t)((cfg >> 2) & 3),
        .dlpf = (uint8_t)((cfg >> 4) & 7),
        .held = (uint8_t)((cfg >> 7) & 1),
    };
    c->count = (guint)CLAMP(i64(st, 7), 0, RS_IMU_BLOCKS_MAX);
    c->step_us = (gint64)c->raw.imu.n * c->raw.imu.period_us;
    return load_blob(c, 8, RS_IMU_BLOB_BLOCK);
  }
  case RS_SAMPLE_MAG: {
    gint64 cfg = i64(st, 5);
    c->raw.mag = (rs_mag_raw){
        .period_ms = (uint8_t)i64(st, 4),
        .gain = (uint8_t)(cfg & 7),
        .rate = (uint8_t)((cfg >> 3) & 7),
        .frame_overflow = (uint8_t)((cfg >> 6) & 1),
        .chip = (uint8_t)((cfg >> 7) & 1),
    };
    c->count = (guint)CLAMP(i64(st, 6), 0, RS_MAG_SAMPLES_MAX);
    c->step_us = (gint64)c->raw.mag.period_ms * 1000;
    return load_blob(c, 7, RS_MAG_BLOB_SAMPLE);
  }
  case RS_SAMPLE_RANGE:
    c->raw.range = (rs_range_raw){
        .period_ms = (uint8_t)i64(st, 4),
        .temp_cC = (int16_t)i64(st, 5),
        .flags = (uint8_t)i64(st, 6),
    };
    c->count = (guint)CLAMP(i64(st, 7), 0, RS_RANGE_SAMPLES_MAX);
    c->step_us = (gint64)c->raw.range.period_ms * 1000;
    return load_blob(c, 8, RS_RANGE_BLOB_SAMPLE);
  default:
    c->count = 1;
    c->step_us = 0;
    return TRUE;
  }
}

/* Make element c->elem of the current frame the cursor's sample. */
static void convert_element(cursor *c, const rs_axes *axes, gint64 t_us) {
  row_head(c);
  c->t_us = t_us;
  c->s.t = c->t_us * 1e-6;
  sqlite3_stmt *st = c->st;
  switch (c->kind) {
  case RS_SAMPLE_IMU: {
    const guint8 *p = c->data + c->elem * RS_IMU_BLOB_BLOCK;
    rs_imu_raw r = c->raw.imu;
    for (int a = 0; a < 3; a++) {
      r.acc[a] = get16(p + 2 * a);
      r.gyr_sum[a] = get32(p + 6 + 4 * a);
    }
    rs_convert_imu(&r, axes, &c->s.u.imu);
    break;
  }
  case RS_SAMPLE_MAG: {
    const guint8 *p = c->data + c->elem * RS_MAG_BLOB_SAMPLE;
    rs_mag_raw r = c->raw.mag;
    for (int a = 0; a < 3; a++)
      r.xyz[a] = get16(p + 2 * a);
    rs_convert_mag(&r, axes, &c->s.u.mag);
    break;
  }
  case RS_SAMPLE_RANGE: {
    rs_range_raw r = c->raw.range;
    r.echo_us = (uint16_t)get16(c->data + c->elem * RS_RANGE_BLOB_SAMPLE);
    rs_convert_range(&r, &c->s.u.range);
    break;
  }
  case RS_SAMPLE_STATUS: {
    const guint8 *blob = sqlite3_column_blob(st, 4);
    int len = sqlite3_column_bytes(st, 4);
    rs_msg m;
    /* the stored frame ends with its delimiter */
    if (blob && len > 1 && rs_frame_decode(blob, (size_t)len - 1, &m) == RS_FRAME_OK &&
        m.type == RS_MSG_STATUS)
      c->s.u.status = m.u.status;
    break;
  }
  case RS_SAMPLE_TEXT: {
    c->s.u.text.level = (uint8_t)i64(st, 4);
    const char *t = (const char *)sqlite3_column_text(st, 5);
    g_strlcpy(c->s.u.text.text, t ? t : "", sizeof c->s.u.text.text);
    break;
  }
  case RS_SAMPLE_EVENT: {
    int k = rs_event_kind_from_name((const char *)sqlite3_column_text(st, 4));
    c->s.u.event.kind = (uint16_t)(k > 0 ? k : 0);
    c->s.u.event.value = sqlite3_column_double(st, 5);
    const char *t = (const char *)sqlite3_column_text(st, 6);
    g_strlcpy(c->s.u.event.text, t ? t : "", sizeof c->s.u.event.text);
    break;
  }
  }
}

/* Move to the next sample inside [lo, hi). */
static int advance(cursor *c, const read_ctx *r) {
  for (;;) {
    if (c->have && c->elem + 1 < c->count) {
      c->elem++;
    } else {
      int rc = sqlite3_step(c->st);
      if (rc != SQLITE_ROW) {
        c->have = FALSE;
        return rc == SQLITE_DONE ? SQLITE_OK : rc;
      }
      c->have = TRUE;
      if (!parse_frame(c)) {
        c->count = 0; /* a malformed row: skip it */
        continue;
      }
    }
    /* a hostile row's time may sit at the end of gint64: saturate */
    gint64 off = (gint64)c->elem * c->step_us;
    gint64 t = c->frame_t_us > G_MAXINT64 - off ? G_MAXINT64 : c->frame_t_us + off;
    if (t < r->lo)
      continue;
    if (t >= r->hi) {
      c->count = 0; /* the rest of this frame is past the end too */
      continue;
    }
    convert_element(c, r->axes, t);
    return SQLITE_OK;
  }
}

static gboolean session_axes(sqlite3 *db, const char *path, gint64 session, rs_axes *axes,
                             gint64 *max_span_us, GError **error) {
  sqlite3_stmt *st =
      _rs_db_prepare(db, "SELECT axes, max_span_us FROM session WHERE id = ?1", path, error);
  if (!st)
    return FALSE;
  sqlite3_bind_int64(st, 1, session);
  int rc = sqlite3_step(st);
  if (rc == SQLITE_ROW) {
    if (!rs_axes_parse((const char *)sqlite3_column_text(st, 0), axes, NULL))
      rs_axes_default(axes);
    /* a span is a length: a hostile negative one made the range's lower
     * bound overflow */
    *max_span_us = MAX(0, sqlite3_column_int64(st, 1));
  }
  sqlite3_finalize(st);
  if (rc == SQLITE_DONE) {
    g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_NOT_FOUND,
                "there is no session %" G_GINT64_FORMAT " in %s (rigscope-cli sessions "
                "lists them)",
                session, path);
    return FALSE;
  }
  if (rc != SQLITE_ROW)
    return _rs_db_error(error, db, rc, path, "reading a session");
  return TRUE;
}

gboolean rs_store_read_samples(RsStore *self, gint64 session, double t0, double t1, guint kinds,
                               RsSampleFunc fn, gpointer user_data, GError **error) {
  g_return_val_if_fail(RS_IS_STORE(self), FALSE);
  g_return_val_if_fail(fn != NULL, FALSE);
  sqlite3 *db = _rs_store_db(self);
  const char *path = rs_store_get_path(self);
  rs_axes axes;
  gint64 span = 0;
  if (!session_axes(db, path, session, &axes, &span, error))
    return FALSE;
  read_ctx r = {.axes = &axes, .lo = to_us(t0, G_MININT64), .hi = to_us(t1, G_MAXINT64)};
  /* a frame that starts up to `span` before lo may reach into the range */
  gint64 frame_lo = r.lo > G_MININT64 + span ? r.lo - span : G_MININT64;
  cursor cur[RS_SAMPLE_KIND_COUNT];
  memset(cur, 0, sizeof cur);
  gboolean ok = TRUE;
  int rc = SQLITE_OK;
  for (unsigned k = 0; k < RS_SAMPLE_KIND_COUNT && ok; k++) {
    cur[k].kind = k;
    if (!(kinds & RS_KIND(k)))
      continue;
    cur[k].st = _rs_db_prepare(db, read_sql[k], path, error);
    if (!cur[k].st) {
      ok = FALSE;
      break;
    }
    sqlite3_bind_int64(cur[k].st, 1, session);
    sqlite3_bind_int64(cur[k].st, 2, k <= RS_SAMPLE_RANGE ? frame_lo : r.lo);
    sqlite3_bind_int64(cur[k].st, 3, r.hi);
    rc = advance(&cur[k], &r);
    if (rc != SQLITE_OK)
      ok = FALSE;
  }
  while (ok) {
    int best = -1;
    for (unsigned k = 0; k < RS_SAMPLE_KIND_COUNT; k++)
      if (cur[k].have && (best < 0 || cur[k].t_us < cur[best].t_us))
        best = (int)k;
    if (best < 0)
      break;
    if (!fn(&cur[best].s, user_data))
      break;
    rc = advance(&cur[best], &r);
    if (rc != SQLITE_OK)
      ok = FALSE;
  }
  if (!ok && rc != SQLITE_OK)
    _rs_db_error(error, db, rc, path, "reading samples");
  for (unsigned k = 0; k < RS_SAMPLE_KIND_COUNT; k++)
    sqlite3_finalize(cur[k].st);
  return ok;
}

static gboolean append_sample(const rs_sample *s, gpointer user_data) {
  g_array_append_vals(user_data, s, 1);
  return TRUE;
}

GArray *rs_store_read_samples_array(RsStore *self, gint64 session, double t0, double t1,
                                    guint kinds, GError **error) {
  GArray *a = g_array_new(FALSE, FALSE, sizeof(rs_sample));
  if (!rs_store_read_samples(self, session, t0, t1, kinds, append_sample, a, error)) {
    g_array_unref(a);
    return NULL;
  }
  return a;
}

gboolean rs_store_read_raw(RsStore *self, gint64 session, RsRawFunc fn, gpointer user_data,
                           GError **error) {
  g_return_val_if_fail(RS_IS_STORE(self), FALSE);
  g_return_val_if_fail(fn != NULL, FALSE);
  sqlite3 *db = _rs_store_db(self);
  const char *path = rs_store_get_path(self);
  sqlite3_stmt *st = _rs_db_prepare(
      db, "SELECT data, host_us FROM raw_chunk WHERE session = ?1 ORDER BY offset, id", path,
      error);
  if (!st)
    return FALSE;
  sqlite3_bind_int64(st, 1, session);
  int rc;
  while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
    const guint8 *data = sqlite3_column_blob(st, 0);
    int len = sqlite3_column_bytes(st, 0);
    if (len > 0 && !fn(data, (gsize)len, sqlite3_column_int64(st, 1), user_data)) {
      rc = SQLITE_DONE;
      break;
    }
  }
  sqlite3_finalize(st);
  if (rc != SQLITE_DONE)
    return _rs_db_error(error, db, rc, path, "reading raw bytes");
  return TRUE;
}
