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
    [RS_SAMPLE_IMU] = "SELECT t_us, host_us, seq, ax, ay, az, gx, gy, gz, n, period_us, cfg"
                      " FROM imu_sample WHERE session = ?1 AND t_us >= ?2 AND t_us < ?3"
                      " ORDER BY t_us, id",
    [RS_SAMPLE_MAG] = "SELECT t_us, host_us, seq, x, y, z, period_ms, cfg"
                      " FROM mag_sample WHERE session = ?1 AND t_us >= ?2 AND t_us < ?3"
                      " ORDER BY t_us, id",
    [RS_SAMPLE_RANGE] = "SELECT t_us, host_us, seq, echo_us, period_ms, temp_cC, flags"
                        " FROM range_sample WHERE session = ?1 AND t_us >= ?2 AND t_us < ?3"
                        " ORDER BY t_us, id",
    [RS_SAMPLE_STATUS] = "SELECT t_us, host_us, seq, frame"
                         " FROM status_frame WHERE session = ?1 AND t_us >= ?2 AND t_us < ?3"
                         " ORDER BY t_us, id",
    [RS_SAMPLE_TEXT] = "SELECT t_us, host_us, seq, level, text"
                       " FROM text_frame WHERE session = ?1 AND t_us >= ?2 AND t_us < ?3"
                       " ORDER BY t_us, id",
    [RS_SAMPLE_EVENT] = "SELECT t_us, host_us, 0, kind, value, text"
                        " FROM event WHERE session = ?1 AND t_us >= ?2 AND t_us < ?3"
                        " ORDER BY t_us, id",
};

typedef struct {
  sqlite3_stmt *st;
  gboolean have;
  gint64 t_us;
  rs_sample s;
} cursor;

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

/* Turn the cursor's current row into its sample. */
static void convert_row(cursor *c, unsigned kind, const rs_axes *axes) {
  sqlite3_stmt *st = c->st;
  rs_sample *s = &c->s;
  memset(s, 0, sizeof *s);
  s->kind = (uint8_t)kind;
  c->t_us = i64(st, 0);
  s->t = c->t_us * 1e-6;
  s->host_t = i64(st, 1) * 1e-6;
  s->seq = (uint16_t)i64(st, 2);
  switch (kind) {
  case RS_SAMPLE_IMU: {
    gint64 cfg = i64(st, 11);
    rs_imu_raw r = {
        .acc = {(int16_t)i64(st, 3), (int16_t)i64(st, 4), (int16_t)i64(st, 5)},
        .gyr_sum = {(int32_t)i64(st, 6), (int32_t)i64(st, 7), (int32_t)i64(st, 8)},
        .n = (uint8_t)i64(st, 9),
        .period_us = (uint16_t)i64(st, 10),
        .accel_fs = (uint8_t)(cfg & 3),
        .gyro_fs = (uint8_t)((cfg >> 2) & 3),
        .dlpf = (uint8_t)((cfg >> 4) & 7),
        .held = (uint8_t)((cfg >> 7) & 1),
    };
    rs_convert_imu(&r, axes, &s->u.imu);
    break;
  }
  case RS_SAMPLE_MAG: {
    gint64 cfg = i64(st, 7);
    rs_mag_raw r = {
        .xyz = {(int16_t)i64(st, 3), (int16_t)i64(st, 4), (int16_t)i64(st, 5)},
        .period_ms = (uint8_t)i64(st, 6),
        .gain = (uint8_t)(cfg & 7),
        .rate = (uint8_t)((cfg >> 3) & 7),
        .frame_overflow = (uint8_t)((cfg >> 6) & 1),
        .chip = (uint8_t)((cfg >> 7) & 1),
    };
    rs_convert_mag(&r, axes, &s->u.mag);
    break;
  }
  case RS_SAMPLE_RANGE: {
    rs_range_raw r = {
        .echo_us = (uint16_t)i64(st, 3),
        .period_ms = (uint8_t)i64(st, 4),
        .temp_cC = (int16_t)i64(st, 5),
        .flags = (uint8_t)i64(st, 6),
    };
    rs_convert_range(&r, &s->u.range);
    break;
  }
  case RS_SAMPLE_STATUS: {
    const guint8 *blob = sqlite3_column_blob(st, 3);
    int len = sqlite3_column_bytes(st, 3);
    rs_msg m;
    /* the stored frame ends with its delimiter */
    if (blob && len > 1 && rs_frame_decode(blob, (size_t)len - 1, &m) == RS_FRAME_OK &&
        m.type == RS_MSG_STATUS) {
      s->u.status = m.u.status;
      s->restart = m.restart;
    }
    break;
  }
  case RS_SAMPLE_TEXT: {
    s->u.text.level = (uint8_t)i64(st, 3);
    const char *t = (const char *)sqlite3_column_text(st, 4);
    g_strlcpy(s->u.text.text, t ? t : "", sizeof s->u.text.text);
    break;
  }
  case RS_SAMPLE_EVENT: {
    int k = rs_event_kind_from_name((const char *)sqlite3_column_text(st, 3));
    s->u.event.kind = (uint16_t)(k > 0 ? k : 0);
    s->u.event.value = sqlite3_column_double(st, 4);
    const char *t = (const char *)sqlite3_column_text(st, 5);
    g_strlcpy(s->u.event.text, t ? t : "", sizeof s->u.event.text);
    break;
  }
  }
}

static int advance(cursor *c, unsigned kind, const rs_axes *axes) {
  int rc = sqlite3_step(c->st);
  c->have = rc == SQLITE_ROW;
  if (c->have)
    convert_row(c, kind, axes);
  return rc == SQLITE_ROW || rc == SQLITE_DONE ? SQLITE_OK : rc;
}

static gboolean session_axes(sqlite3 *db, const char *path, gint64 session, rs_axes *axes,
                             GError **error) {
  sqlite3_stmt *st = _rs_db_prepare(db, "SELECT axes FROM session WHERE id = ?1", path, error);
  if (!st)
    return FALSE;
  sqlite3_bind_int64(st, 1, session);
  int rc = sqlite3_step(st);
  if (rc == SQLITE_ROW) {
    if (rs_axes_parse((const char *)sqlite3_column_text(st, 0), axes) != 0)
      rs_axes_default(axes);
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

gboolean rs_store_read_samples(RsStore *self, gint64 session, double t0, double t1,
                               guint kinds, RsSampleFunc fn, gpointer user_data,
                               GError **error) {
  g_return_val_if_fail(RS_IS_STORE(self), FALSE);
  g_return_val_if_fail(fn != NULL, FALSE);
  sqlite3 *db = _rs_store_db(self);
  const char *path = rs_store_get_path(self);
  rs_axes axes;
  if (!session_axes(db, path, session, &axes, error))
    return FALSE;
  gint64 lo = to_us(t0, G_MININT64), hi = to_us(t1, G_MAXINT64);
  cursor cur[RS_SAMPLE_KIND_COUNT];
  memset(cur, 0, sizeof cur);
  gboolean ok = TRUE;
  int rc = SQLITE_OK;
  for (unsigned k = 0; k < RS_SAMPLE_KIND_COUNT && ok; k++) {
    if (!(kinds & RS_KIND(k)))
      continue;
    cur[k].st = _rs_db_prepare(db, read_sql[k], path, error);
    if (!cur[k].st) {
      ok = FALSE;
      break;
    }
    sqlite3_bind_int64(cur[k].st, 1, session);
    sqlite3_bind_int64(cur[k].st, 2, lo);
    sqlite3_bind_int64(cur[k].st, 3, hi);
    rc = advance(&cur[k], k, &axes);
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
    rc = advance(&cur[best], (unsigned)best, &axes);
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
