/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The store: recording and reading back, sessions, statistics,
 * calibrations, and the files it must refuse. */
#include <glib/gstdio.h>
#include <math.h>
#include <sqlite3.h>
#include <string.h>

#include "gen-capture.h"
#include "rs-recorder.h"
#include "rs-store.h"

static char *tmpdir;

static char *tmp_path(const char *name) { return g_build_filename(tmpdir, name, NULL); }

static rs_msg imu_msg(uint16_t seq, uint32_t t_us, int16_t az) {
  rs_msg m;
  memset(&m, 0, sizeof m);
  m.type = RS_MSG_IMU;
  m.seq = seq;
  m.u.imu.t_us = t_us;
  m.u.imu.period_us = 5000;
  m.u.imu.n = 10;
  m.u.imu.count = 4;
  m.u.imu.accel_fs = RS_ACCEL_FS_2G;
  m.u.imu.gyro_fs = RS_GYRO_FS_250;
  for (int b = 0; b < 4; b++) {
    m.u.imu.block[b].acc[2] = az;
    m.u.imu.block[b].gyr_sum[0] = 1310 * (b + 1);
  }
  return m;
}

static rs_msg mag_msg(uint16_t seq, uint32_t t_us) {
  rs_msg m;
  memset(&m, 0, sizeof m);
  m.type = RS_MSG_MAG;
  m.seq = seq;
  m.u.mag.t_us = t_us;
  m.u.mag.period_ms = 67;
  m.u.mag.gain = 1;
  m.u.mag.count = 3;
  for (int i = 0; i < 3; i++) {
    m.u.mag.xyz[i][0] = 1090;
    m.u.mag.xyz[i][1] = (int16_t)(100 * i);
  }
  return m;
}

static rs_msg status_msg(uint16_t seq, uint32_t sent) {
  rs_msg m;
  memset(&m, 0, sizeof m);
  m.type = RS_MSG_STATUS;
  m.seq = seq;
  m.u.status.frames_sent = sent;
  m.u.status.tx_dropped = 3;
  m.u.status.fw_major = 1;
  m.u.status.fw_minor = 2;
  m.u.status.fw_patch = 3;
  m.u.status.rates.status_period_ds = 10;
  return m;
}

static void push(RsRecorder *r, const rs_msg *m, gint64 t_us, gint64 host_us) {
  rs_frame_event f = {.msg = m, .t_us = t_us, .host_us = host_us};
  rs_recorder_push_frame(r, &f);
}

/* A session of 10 s: IMU every 200 ms, MAG every 200 ms, STATUS every 1 s,
 * one TEXT, a gap event pair and counters. Returns its id. */
static gint64 record_session(const char *db, gboolean sync, int seconds) {
  g_autoptr(GError) error = NULL;
  RsSessionParams p = {.origin = "live",
                       .port = "/dev/ttyFAKE",
                       .baud = 9600,
                       .usb_serial = "A1B2",
                       .notes = "bench test"};
  RsRecorder *r = sync ? rs_recorder_new_sync(db, &p, &error) : rs_recorder_new(db, &p, &error);
  g_assert_no_error(error);
  g_assert_nonnull(r);
  gint64 id = rs_recorder_get_session(r);
  g_assert_cmpint(id, >, 0);
  uint16_t seq = 0;
  for (int i = 0; i < seconds * 5; i++) {
    gint64 t = (gint64)i * 200000;
    rs_msg m = imu_msg(seq++, (uint32_t)t, 16384);
    push(r, &m, t, t + 1000);
    m = mag_msg(seq++, (uint32_t)(t + 10000));
    push(r, &m, t + 10000, t + 11000);
    if (i % 5 == 4) {
      m = status_msg(seq, (uint32_t)seq + 1u);
      seq++;
      push(r, &m, t + 100000, t + 100000);
    }
    guint8 raw[50];
    memset(raw, i & 0xFF, sizeof raw);
    rs_recorder_push_raw(r, raw, sizeof raw, t);
  }
  rs_msg txt;
  memset(&txt, 0, sizeof txt);
  txt.type = RS_MSG_TEXT;
  txt.seq = seq++;
  txt.u.text.len = 5;
  memcpy(txt.u.text.text, "boot!", 5);
  push(r, &txt, 500, 500);
  rs_recorder_push_event(r, RS_EVENT_DISCONNECTED, 3000000, 3000000, 0, "port gone");
  rs_recorder_push_event(r, RS_EVENT_RECONNECTED, 4500000, 4500000, 1.5, "/dev/ttyFAKE");
  rs_counters c;
  memset(&c, 0, sizeof c);
  c.bytes_in = 5000;
  c.frames_ok = seq;
  c.lost_frames = 7;
  c.integrity_failures = 2;
  rs_recorder_push_counters(r, &c, seconds * 1000000, 0.012);
  g_assert_true(rs_recorder_finish(r, &error));
  g_assert_no_error(error);
  return id;
}

typedef struct {
  int n;
  double last_t;
  int last_kind;
  int per_kind[RS_SAMPLE_KIND_COUNT];
  gboolean ordered;
} order_check;

static gboolean check_order(const rs_sample *s, gpointer ud) {
  order_check *o = ud;
  if (o->n > 0 && (s->t < o->last_t || (s->t == o->last_t && s->kind < o->last_kind)))
    o->ordered = FALSE;
  o->last_t = s->t;
  o->last_kind = s->kind;
  o->per_kind[s->kind]++;
  o->n++;
  return TRUE;
}

static void roundtrip(gconstpointer sync_p) {
  gboolean sync = GPOINTER_TO_INT(sync_p);
  g_autofree char *db = tmp_path(sync ? "rt-sync.db" : "rt-thread.db");
  gint64 id = record_session(db, sync, 10);
  g_autoptr(GError) error = NULL;
  g_autoptr(RsStore) store = rs_store_open(db, RS_STORE_OPEN_READ_ONLY, &error);
  g_assert_no_error(error);

  g_autoptr(GPtrArray) list = rs_store_list_sessions(store, &error);
  g_assert_no_error(error);
  g_assert_cmpuint(list->len, ==, 1);
  const RsSessionInfo *info = list->pdata[0];
  g_assert_cmpint(info->id, ==, id);
  g_assert_cmpstr(info->port, ==, "/dev/ttyFAKE");
  g_assert_cmpstr(info->usb_serial, ==, "A1B2");
  g_assert_cmpstr(info->notes, ==, "bench test");
  g_assert_cmpstr(info->fw_version, ==, "1.2.3");
  g_assert_cmpstr(info->axes, ==, "x,-y,-z");
  g_assert_cmpstr(info->origin, ==, "live");
  g_assert_cmpuint(info->baud, ==, 9600);
  g_assert_cmpint(info->end_us, >=, info->start_us);
  g_assert_cmpint(info->frames, ==, 50 + 50 + 10 + 1);
  g_assert_cmpint(info->raw_bytes, ==, 50 * 50);
  /* newest rig time: the last IMU block (frame at 9.8 s, block 3 of 50 ms) */
  g_assert_cmpfloat_with_epsilon(info->duration_s, 9.8 + 3 * 0.05, 1e-9);

  RsSessionStats st;
  g_assert_true(rs_store_get_session_stats(store, id, &st, &error));
  g_assert_cmpint(st.frames, ==, 111);
  g_assert_cmpint(st.frames_per_type[RS_MSG_IMU], ==, 50);
  g_assert_cmpint(st.frames_per_type[RS_MSG_MAG], ==, 50);
  g_assert_cmpint(st.frames_per_type[RS_MSG_STATUS], ==, 10);
  g_assert_cmpint(st.frames_per_type[RS_MSG_TEXT], ==, 1);
  g_assert_cmpint(st.samples[RS_SAMPLE_IMU], ==, 200);
  g_assert_cmpint(st.samples[RS_SAMPLE_MAG], ==, 150);
  g_assert_cmpint(st.lost_frames, ==, 7);
  g_assert_cmpint(st.integrity_failures, ==, 2);
  g_assert_cmpint(st.bytes_in, ==, 5000);
  g_assert_cmpuint(st.gaps, ==, 1);
  g_assert_cmpfloat(st.gap_total_s, ==, 1.5);
  g_assert_cmpint(st.rig_tx_dropped, ==, 3);

  /* everything, in order */
  order_check o = {.ordered = TRUE};
  g_assert_true(
      rs_store_read_samples(store, id, -INFINITY, INFINITY, RS_KINDS_ALL, check_order, &o, &error));
  g_assert_true(o.ordered);
  g_assert_cmpint(o.per_kind[RS_SAMPLE_IMU], ==, 200);
  g_assert_cmpint(o.per_kind[RS_SAMPLE_MAG], ==, 150);
  g_assert_cmpint(o.per_kind[RS_SAMPLE_STATUS], ==, 10);
  g_assert_cmpint(o.per_kind[RS_SAMPLE_TEXT], ==, 1);
  g_assert_cmpint(o.per_kind[RS_SAMPLE_EVENT], ==, 2);

  /* a range of IMU only, converted */
  g_autoptr(GArray) a =
      rs_store_read_samples_array(store, id, 1.0, 2.0, RS_KIND(RS_SAMPLE_IMU), &error);
  g_assert_no_error(error);
  g_assert_cmpuint(a->len, ==, 20);
  const rs_sample *s0 = &g_array_index(a, rs_sample, 0);
  g_assert_cmpfloat_with_epsilon(s0->t, 1.0, 1e-9);
  g_assert_cmpfloat_with_epsilon(s0->host_t, 1.001, 1e-9);
  g_assert_cmpfloat_with_epsilon(s0->u.imu.f[2], -RS_G0, 1e-9);
  g_assert_cmpfloat_with_epsilon(s0->u.imu.w[0], M_PI / 180, 1e-9);
  g_assert_cmpuint(s0->u.imu.n, ==, 10);
  const rs_sample *s1 = &g_array_index(a, rs_sample, 1);
  g_assert_cmpfloat_with_epsilon(s1->t, 1.05, 1e-9);
  g_assert_cmpfloat_with_epsilon(s1->u.imu.w[0], 2 * M_PI / 180, 1e-9);

  /* status decoded from its stored frame, text, events */
  g_autoptr(GArray) b = rs_store_read_samples_array(
      store, id, -INFINITY, INFINITY,
      RS_KIND(RS_SAMPLE_STATUS) | RS_KIND(RS_SAMPLE_TEXT) | RS_KIND(RS_SAMPLE_EVENT), &error);
  const rs_sample *tx = &g_array_index(b, rs_sample, 0);
  g_assert_cmpint(tx->kind, ==, RS_SAMPLE_TEXT);
  g_assert_cmpstr(tx->u.text.text, ==, "boot!");
  const rs_sample *s2 = &g_array_index(b, rs_sample, 1);
  g_assert_cmpint(s2->kind, ==, RS_SAMPLE_STATUS);
  g_assert_cmpint(s2->u.status.fw_minor, ==, 2);
  g_assert_cmpint(s2->u.status.tx_dropped, ==, 3);
  gboolean saw_gap = FALSE;
  for (guint i = 0; i < b->len; i++) {
    const rs_sample *e = &g_array_index(b, rs_sample, i);
    if (e->kind == RS_SAMPLE_EVENT && e->u.event.kind == RS_EVENT_RECONNECTED) {
      g_assert_cmpfloat(e->u.event.value, ==, 1.5);
      g_assert_cmpfloat_with_epsilon(e->t, 4.5, 1e-9);
      saw_gap = TRUE;
    }
  }
  g_assert_true(saw_gap);

  g_assert_null(rs_store_get_session(store, id + 100, &error));
  g_assert_error(error, RS_STORE_ERROR, RS_STORE_ERROR_NOT_FOUND);
}

static gboolean collect_raw(const guint8 *data, gsize len, gint64 host_us, gpointer ud) {
  g_byte_array_append(ud, data, (guint)len);
  return TRUE;
}

static void raw_and_edits(void) {
  g_autofree char *db = tmp_path("edits.db");
  gint64 id = record_session(db, TRUE, 4);
  g_autoptr(GError) error = NULL;
  g_autoptr(RsStore) store = rs_store_open(db, RS_STORE_OPEN_DEFAULT, &error);
  g_assert_no_error(error);
  g_autoptr(GByteArray) raw = g_byte_array_new();
  g_assert_true(rs_store_read_raw(store, id, collect_raw, raw, &error));
  g_assert_cmpuint(raw->len, ==, 20 * 50);
  for (guint i = 0; i < raw->len; i++)
    g_assert_cmpuint(raw->data[i], ==, i / 50);

  /* another axis mapping changes the conversion of what is stored */
  g_assert_true(rs_store_set_session_axes(store, id, "x,y,z", &error));
  g_autoptr(GArray) a =
      rs_store_read_samples_array(store, id, 0, 0.1, RS_KIND(RS_SAMPLE_IMU), &error);
  g_assert_cmpfloat_with_epsilon(g_array_index(a, rs_sample, 0).u.imu.f[2], RS_G0, 1e-9);
  g_assert_false(rs_store_set_session_axes(store, id, "x,x,z", &error));
  g_assert_error(error, RS_STORE_ERROR, RS_STORE_ERROR_INVALID);
  g_clear_error(&error);
  g_assert_true(rs_store_set_session_notes(store, id, "renamed", &error));
  g_autoptr(RsSessionInfo) info = rs_store_get_session(store, id, &error);
  g_assert_cmpstr(info->notes, ==, "renamed");
  g_assert_cmpstr(info->axes, ==, "x,y,z");

  g_assert_true(rs_store_delete_session(store, id, &error));
  g_assert_null(rs_store_get_session(store, id, &error));
  g_assert_error(error, RS_STORE_ERROR, RS_STORE_ERROR_NOT_FOUND);
  g_clear_error(&error);
  RsSessionStats st;
  g_assert_false(rs_store_get_session_stats(store, id, &st, &error));
  g_clear_error(&error);
  g_assert_false(rs_store_delete_session(store, id, &error));
  g_assert_error(error, RS_STORE_ERROR, RS_STORE_ERROR_NOT_FOUND);
}

static void calibrations(void) {
  g_autofree char *db = tmp_path("calib.db");
  g_autoptr(GError) error = NULL;
  g_autoptr(RsStore) store = rs_store_open(db, RS_STORE_OPEN_DEFAULT, &error);
  g_assert_no_error(error);
  g_assert_null(rs_store_latest_calibration(store, "mag", FALSE, &error));
  g_assert_no_error(error);
  gint64 a = rs_store_add_calibration(store, "mag", "{\"offset\":[1,2,3]}", 0, TRUE, &error);
  gint64 b = rs_store_add_calibration(store, "mag", "{\"offset\":[4,5,6]}", 0, FALSE, &error);
  gint64 c = rs_store_add_calibration(store, "gyro", "{}", 0, TRUE, &error);
  g_assert_no_error(error);
  g_assert_cmpint(a, >, 0);
  g_assert_cmpint(b, >, a);
  g_assert_cmpint(c, >, b);
  g_autoptr(RsCalibration) latest = rs_store_latest_calibration(store, "mag", FALSE, &error);
  g_assert_cmpint(latest->id, ==, b);
  g_assert_false(latest->accepted);
  g_autoptr(RsCalibration) acc = rs_store_latest_calibration(store, "mag", TRUE, &error);
  g_assert_cmpint(acc->id, ==, a);
  g_assert_cmpstr(acc->json, ==, "{\"offset\":[1,2,3]}");
  g_assert_cmpstr(acc->kind, ==, "mag");
  g_assert_cmpint(acc->created_us, >, 0);
  g_assert_true(rs_store_set_calibration_accepted(store, b, TRUE, &error));
  g_autoptr(RsCalibration) got = rs_store_get_calibration(store, b, &error);
  g_assert_true(got->accepted);
  g_autoptr(GPtrArray) all = rs_store_list_calibrations(store, NULL, &error);
  g_assert_cmpuint(all->len, ==, 3);
  g_autoptr(GPtrArray) mags = rs_store_list_calibrations(store, "mag", &error);
  g_assert_cmpuint(mags->len, ==, 2);
  g_assert_null(rs_store_get_calibration(store, 999, &error));
  g_assert_error(error, RS_STORE_ERROR, RS_STORE_ERROR_NOT_FOUND);
  g_clear_error(&error);
  g_assert_cmpint(rs_store_add_calibration(store, "mag", "\xff\xfe", 0, TRUE, &error), ==, 0);
  g_assert_error(error, RS_STORE_ERROR, RS_STORE_ERROR_INVALID);
}

static void exec_sql(const char *path, const char *sql) {
  sqlite3 *db = NULL;
  g_assert_cmpint(sqlite3_open(path, &db), ==, SQLITE_OK);
  g_assert_cmpint(sqlite3_exec(db, sql, NULL, NULL, NULL), ==, SQLITE_OK);
  sqlite3_close(db);
}

static void new_file_header(void) {
  g_autofree char *db = tmp_path("sub/dir/new.db");
  g_autoptr(GError) error = NULL;
  g_autoptr(RsStore) store = rs_store_open(db, RS_STORE_OPEN_DEFAULT, &error);
  g_assert_no_error(error);
  g_assert_true(g_file_test(db, G_FILE_TEST_EXISTS));
  sqlite3 *raw = NULL;
  g_assert_cmpint(sqlite3_open_v2(db, &raw, SQLITE_OPEN_READONLY, NULL), ==, SQLITE_OK);
  sqlite3_stmt *st;
  sqlite3_prepare_v2(raw, "PRAGMA application_id", -1, &st, NULL);
  g_assert_cmpint(sqlite3_step(st), ==, SQLITE_ROW);
  g_assert_cmpint(sqlite3_column_int64(st, 0), ==, RS_STORE_APPLICATION_ID);
  sqlite3_finalize(st);
  sqlite3_prepare_v2(raw, "PRAGMA user_version", -1, &st, NULL);
  g_assert_cmpint(sqlite3_step(st), ==, SQLITE_ROW);
  g_assert_cmpint(sqlite3_column_int64(st, 0), ==, RS_STORE_SCHEMA_VERSION);
  sqlite3_finalize(st);
  sqlite3_prepare_v2(raw, "PRAGMA journal_mode", -1, &st, NULL);
  g_assert_cmpint(sqlite3_step(st), ==, SQLITE_ROW);
  g_assert_cmpstr((const char *)sqlite3_column_text(st, 0), ==, "wal");
  sqlite3_finalize(st);
  /* every table is STRICT */
  sqlite3_prepare_v2(raw, "SELECT name, sql FROM sqlite_schema WHERE type = 'table'", -1, &st,
                     NULL);
  int tables = 0;
  while (sqlite3_step(st) == SQLITE_ROW) {
    g_assert_nonnull(strstr((const char *)sqlite3_column_text(st, 1), "STRICT"));
    tables++;
  }
  sqlite3_finalize(st);
  g_assert_cmpint(tables, >=, 10);
  sqlite3_close(raw);

  /* missing file, read-only: not found, not created */
  g_autofree char *missing = tmp_path("missing.db");
  g_assert_null(rs_store_open(missing, RS_STORE_OPEN_READ_ONLY, &error));
  g_assert_error(error, RS_STORE_ERROR, RS_STORE_ERROR_NOT_FOUND);
  g_assert_false(g_file_test(missing, G_FILE_TEST_EXISTS));
}

static void refused_files(void) {
  g_autoptr(GError) error = NULL;
  /* another program's database */
  g_autofree char *foreign = tmp_path("foreign.db");
  exec_sql(foreign, "CREATE TABLE contacts (name TEXT); INSERT INTO contacts VALUES ('x');");
  g_assert_null(rs_store_open(foreign, RS_STORE_OPEN_DEFAULT, &error));
  g_assert_error(error, RS_STORE_ERROR, RS_STORE_ERROR_FOREIGN);
  g_assert_nonnull(strstr(error->message, "another program"));
  g_clear_error(&error);
  /* not a database at all */
  g_autofree char *garbage = tmp_path("garbage.db");
  char junk[8192];
  for (size_t i = 0; i < sizeof junk; i++)
    junk[i] = (char)(i * 7 + 3);
  g_assert_true(g_file_set_contents(garbage, junk, sizeof junk, NULL));
  g_assert_null(rs_store_open(garbage, RS_STORE_OPEN_DEFAULT, &error));
  g_assert_error(error, RS_STORE_ERROR, RS_STORE_ERROR_CORRUPT);
  g_clear_error(&error);
  /* ours, damaged: the schema page overwritten */
  g_autofree char *damaged = tmp_path("damaged.db");
  record_session(damaged, TRUE, 2);
  {
    g_autofree char *data = NULL;
    gsize len = 0;
    g_assert_true(g_file_get_contents(damaged, &data, &len, NULL));
    g_assert_cmpuint(len, >, 4096);
    for (gsize i = 100; i < 4096; i++)
      data[i] = (char)(0xA5 ^ i);
    g_assert_true(g_file_set_contents(damaged, data, (gssize)len, NULL));
  }
  g_assert_null(rs_store_open(damaged, RS_STORE_OPEN_READ_ONLY, &error));
  g_assert_error(error, RS_STORE_ERROR, RS_STORE_ERROR_CORRUPT);
  g_assert_nonnull(strstr(error->message, "damaged"));
  g_clear_error(&error);
  /* from a newer rigscope */
  g_autofree char *newer = tmp_path("newer.db");
  {
    g_autoptr(RsStore) s = rs_store_open(newer, RS_STORE_OPEN_DEFAULT, &error);
    g_assert_no_error(error);
  }
  exec_sql(newer, "PRAGMA user_version = 99");
  g_assert_null(rs_store_open(newer, RS_STORE_OPEN_DEFAULT, &error));
  g_assert_error(error, RS_STORE_ERROR, RS_STORE_ERROR_NEWER);
  g_assert_nonnull(strstr(error->message, "upgrade rigscope"));
  g_clear_error(&error);
  /* a folder */
  g_assert_null(rs_store_open(tmpdir, RS_STORE_OPEN_DEFAULT, &error));
  g_assert_error(error, RS_STORE_ERROR, RS_STORE_ERROR_INVALID);
  g_clear_error(&error);
}

static gint64 query_one(const char *path, const char *sql) {
  sqlite3 *db = NULL;
  g_assert_cmpint(sqlite3_open_v2(path, &db, SQLITE_OPEN_READONLY, NULL), ==, SQLITE_OK);
  sqlite3_stmt *st = NULL;
  g_assert_cmpint(sqlite3_prepare_v2(db, sql, -1, &st, NULL), ==, SQLITE_OK);
  g_assert_cmpint(sqlite3_step(st), ==, SQLITE_ROW);
  gint64 v = sqlite3_column_int64(st, 0);
  sqlite3_finalize(st);
  sqlite3_close(db);
  return v;
}

/* A session that hits the size limit stops and keeps what was folded into
 * the library; the rest waits in its journal, which the next open with
 * room folds in. */
static void disk_full(void) {
  g_autofree char *db = tmp_path("full.db");
  g_autoptr(GError) error = NULL;
  {
    g_autoptr(RsStore) s = rs_store_open(db, RS_STORE_OPEN_DEFAULT, &error);
    g_assert_no_error(error);
  }
  g_setenv("RIGSCOPE_DEBUG", "max-pages=40", TRUE);
  RsRecorder *r = rs_recorder_new(db, &(RsSessionParams){.port = "x"}, &error);
  g_unsetenv("RIGSCOPE_DEBUG");
  g_assert_no_error(error);
  gint64 id = rs_recorder_get_session(r);
  int pushed = 0;
  for (int i = 0; i < 200000 && !rs_recorder_failed(r, NULL); i++) {
    rs_msg m = imu_msg((uint16_t)i, (uint32_t)i * 200000u, 100);
    push(r, &m, (gint64)i * 200000, (gint64)i * 200000);
    pushed++;
    if (i % 20 == 19)
      g_usleep(30000); /* let commits happen, as a live link would */
  }
  g_assert_true(rs_recorder_failed(r, &error));
  g_assert_error(error, RS_STORE_ERROR, RS_STORE_ERROR_FULL);
  g_assert_nonnull(strstr(error->message, "disk is full"));
  g_clear_error(&error);
  g_assert_false(rs_recorder_finish(r, &error));
  g_assert_error(error, RS_STORE_ERROR, RS_STORE_ERROR_FULL);
  g_clear_error(&error);
  /* what was folded is there, counted right, and the file is sound */
  g_autofree char *q =
      g_strdup_printf("SELECT frames FROM session WHERE id = %" G_GINT64_FORMAT, id);
  gint64 folded = query_one(db, q);
  g_assert_cmpint(folded, >, 0);
  g_assert_cmpint(folded, <, pushed);
  g_assert_cmpint(query_one(db, "SELECT count(*) FROM imu_frame"), ==, folded);
  g_assert_cmpint(query_one(db, "PRAGMA page_count"), <=, 40);
  g_autofree char *journal = g_strdup_printf("%s-rec-%" G_GINT64_FORMAT, db, id);
  g_assert_true(g_file_test(journal, G_FILE_TEST_EXISTS));
  /* opened again with room (no limit now): the journal's rows go in too */
  g_autoptr(RsStore) s = rs_store_open(db, RS_STORE_OPEN_READ_ONLY, &error);
  g_assert_no_error(error);
  g_assert_false(g_file_test(journal, G_FILE_TEST_EXISTS));
  g_autoptr(RsSessionInfo) info = rs_store_get_session(s, id, &error);
  g_assert_no_error(error);
  g_assert_cmpint(info->frames, >, folded);
  g_assert_cmpint(info->frames, <=, pushed);
  RsSessionStats st;
  g_assert_true(rs_store_get_session_stats(s, id, &st, &error));
  g_assert_cmpint(st.frames, ==, info->frames);
  g_assert_cmpint(st.samples[RS_SAMPLE_IMU], ==, 4 * info->frames);
}

/* Version 1's schema (the first development format), to test the migration. */
static const char schema_v1[] =
    "CREATE TABLE session ("
    " id INTEGER PRIMARY KEY,"
    " start_us INTEGER NOT NULL,"
    " end_us INTEGER,"
    " origin TEXT NOT NULL,"
    " port TEXT,"
    " usb_serial TEXT,"
    " baud INTEGER NOT NULL DEFAULT 0,"
    " fw_version TEXT,"
    " notes TEXT,"
    " axes TEXT NOT NULL DEFAULT 'x,-y,-z',"
    " duration_us INTEGER NOT NULL DEFAULT 0,"
    " frames INTEGER NOT NULL DEFAULT 0,"
    " raw_bytes INTEGER NOT NULL DEFAULT 0"
    ") STRICT;"
    "CREATE TABLE frame ("
    " session INTEGER NOT NULL, t_us INTEGER NOT NULL, id INTEGER NOT NULL,"
    " host_us INTEGER NOT NULL, seq INTEGER NOT NULL, type INTEGER NOT NULL,"
    " restart INTEGER NOT NULL,"
    " PRIMARY KEY (session, t_us, id)) STRICT, WITHOUT ROWID;"
    "CREATE TABLE imu_sample ("
    " session INTEGER NOT NULL, t_us INTEGER NOT NULL, id INTEGER NOT NULL,"
    " host_us INTEGER NOT NULL, seq INTEGER NOT NULL,"
    " ax INTEGER NOT NULL, ay INTEGER NOT NULL, az INTEGER NOT NULL,"
    " gx INTEGER NOT NULL, gy INTEGER NOT NULL, gz INTEGER NOT NULL,"
    " n INTEGER NOT NULL, period_us INTEGER NOT NULL,"
    " cfg INTEGER NOT NULL," /* accel_fs | gyro_fs << 2 | dlpf << 4 | held << 7 */
    " PRIMARY KEY (session, t_us, id)) STRICT, WITHOUT ROWID;"
    "CREATE TABLE mag_sample ("
    " session INTEGER NOT NULL, t_us INTEGER NOT NULL, id INTEGER NOT NULL,"
    " host_us INTEGER NOT NULL, seq INTEGER NOT NULL,"
    " x INTEGER NOT NULL, y INTEGER NOT NULL, z INTEGER NOT NULL,"
    " period_ms INTEGER NOT NULL,"
    " cfg INTEGER NOT NULL," /* gain | rate << 3 | overflow << 6 | chip << 7 */
    " PRIMARY KEY (session, t_us, id)) STRICT, WITHOUT ROWID;"
    "CREATE TABLE range_sample ("
    " session INTEGER NOT NULL, t_us INTEGER NOT NULL, id INTEGER NOT NULL,"
    " host_us INTEGER NOT NULL, seq INTEGER NOT NULL,"
    " echo_us INTEGER NOT NULL, period_ms INTEGER NOT NULL,"
    " temp_cC INTEGER NOT NULL, flags INTEGER NOT NULL,"
    " PRIMARY KEY (session, t_us, id)) STRICT, WITHOUT ROWID;"
    "CREATE TABLE status_frame ("
    " session INTEGER NOT NULL, t_us INTEGER NOT NULL, id INTEGER NOT NULL,"
    " host_us INTEGER NOT NULL, seq INTEGER NOT NULL,"
    " uptime_ms INTEGER NOT NULL, frames_sent INTEGER NOT NULL,"
    " tx_dropped INTEGER NOT NULL,"
    " frame BLOB NOT NULL," /* the whole wire frame, decoded on read */
    " PRIMARY KEY (session, t_us, id)) STRICT, WITHOUT ROWID;"
    "CREATE TABLE text_frame ("
    " session INTEGER NOT NULL, t_us INTEGER NOT NULL, id INTEGER NOT NULL,"
    " host_us INTEGER NOT NULL, seq INTEGER NOT NULL,"
    " level INTEGER NOT NULL, text TEXT NOT NULL,"
    " PRIMARY KEY (session, t_us, id)) STRICT, WITHOUT ROWID;"
    "CREATE TABLE event ("
    " session INTEGER NOT NULL, t_us INTEGER NOT NULL, id INTEGER NOT NULL,"
    " host_us INTEGER NOT NULL, kind TEXT NOT NULL, value REAL NOT NULL,"
    " text TEXT NOT NULL,"
    " PRIMARY KEY (session, t_us, id)) STRICT, WITHOUT ROWID;"
    "CREATE TABLE raw_chunk ("
    " id INTEGER PRIMARY KEY, session INTEGER NOT NULL, offset INTEGER NOT NULL,"
    " host_us INTEGER NOT NULL, data BLOB NOT NULL) STRICT;"
    "CREATE INDEX raw_chunk_offset ON raw_chunk (session, offset);"
    "CREATE TABLE counters ("
    " session INTEGER NOT NULL, host_us INTEGER NOT NULL, id INTEGER NOT NULL,"
    " bytes_in INTEGER NOT NULL, frames_ok INTEGER NOT NULL,"
    " integrity_failures INTEGER NOT NULL, lost_frames INTEGER NOT NULL,"
    " restarts INTEGER NOT NULL, resyncs INTEGER NOT NULL,"
    " bytes_discarded INTEGER NOT NULL, rtt_us INTEGER," /* NULL: no round trip yet */
    " PRIMARY KEY (session, host_us, id)) STRICT, WITHOUT ROWID;"
    "CREATE TABLE calibration ("
    " id INTEGER PRIMARY KEY, kind TEXT NOT NULL, json TEXT NOT NULL,"
    " created_us INTEGER NOT NULL, session INTEGER,"
    " accepted INTEGER NOT NULL) STRICT;"
    "CREATE INDEX calibration_kind ON calibration (kind, created_us);"
    "CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL) STRICT;";

static void migrate_v1(void) {
  g_autofree char *db = tmp_path("v1.db");
  g_autofree char *cap = tmp_path("v1.bin");
  FILE *f = fopen(cap, "wb");
  gen_capture_stats gs;
  g_assert_cmpint(gen_capture_write(
                      f, &(gen_capture_opts){.seconds = 30, .drop_every = 11, .t0_us = 5000}, &gs),
                  ==, 0);
  fclose(f);
  g_autofree char *bytes = NULL;
  gsize len = 0;
  g_assert_true(g_file_get_contents(cap, &bytes, &len, NULL));
  sqlite3 *h = NULL;
  g_assert_cmpint(sqlite3_open(db, &h), ==, SQLITE_OK);
  g_assert_cmpint(sqlite3_exec(h, schema_v1, NULL, NULL, NULL), ==, SQLITE_OK);
  char *q = g_strdup_printf("PRAGMA application_id = %d; PRAGMA user_version = 1;"
                            "INSERT INTO session (id, start_us, origin, port, axes, duration_us,"
                            " frames, raw_bytes) VALUES (1, 1000, 'live', '/dev/x', 'x,-y,-z',"
                            " 30000000, 5, %" G_GSIZE_FORMAT ");"
                            "INSERT INTO event VALUES (1, 2000000, 1, 2000000, 'note', 0, 'kept');",
                            RS_STORE_APPLICATION_ID, len);
  g_assert_cmpint(sqlite3_exec(h, q, NULL, NULL, NULL), ==, SQLITE_OK);
  g_free(q);
  /* the raw bytes in 4 KB chunks, 100 ms of host time apart */
  sqlite3_stmt *st;
  sqlite3_prepare_v2(
      h, "INSERT INTO raw_chunk (session, offset, host_us, data) VALUES (1, ?1, ?2, ?3)", -1, &st,
      NULL);
  for (gsize off = 0, i = 0; off < len; off += 4096, i++) {
    sqlite3_bind_int64(st, 1, (gint64)off);
    sqlite3_bind_int64(st, 2, (gint64)i * 100000);
    sqlite3_bind_blob(st, 3, bytes + off, (int)MIN(4096, len - off), SQLITE_STATIC);
    g_assert_cmpint(sqlite3_step(st), ==, SQLITE_DONE);
    sqlite3_reset(st);
  }
  sqlite3_finalize(st);
  sqlite3_close(h);

  /* a reader upgrades it as a writer would (the advice was to open it
   * with a command that writes, naming one that only reads), keeping the
   * old file beside it */
  g_autoptr(GError) error = NULL;
  g_autoptr(RsStore) store = rs_store_open(db, RS_STORE_OPEN_READ_ONLY, &error);
  g_assert_no_error(error);
  g_autofree char *bak = g_strdup_printf("%s.v1.bak", db);
  sqlite3 *b = NULL;
  g_assert_cmpint(sqlite3_open_v2(bak, &b, SQLITE_OPEN_READONLY, NULL), ==, SQLITE_OK);
  sqlite3_stmt *bs = NULL;
  sqlite3_prepare_v2(b,
                     "SELECT (SELECT user_version FROM pragma_user_version),"
                     " (SELECT count(*) FROM raw_chunk), (SELECT count(*) FROM imu_sample)",
                     -1, &bs, NULL);
  g_assert_cmpint(sqlite3_step(bs), ==, SQLITE_ROW);
  g_assert_cmpint(sqlite3_column_int(bs, 0), ==, 1); /* the old format, as it was */
  g_assert_cmpint(sqlite3_column_int(bs, 1), ==, (int)((len + 4095) / 4096));
  sqlite3_finalize(bs);
  sqlite3_close(b);
  g_autoptr(RsSessionInfo) info = rs_store_get_session(store, 1, &error);
  g_assert_no_error(error);
  g_assert_cmpint(info->frames, ==, (gint64)gs.written);
  g_assert_cmpstr(info->fw_version, ==, "0.9.0");
  RsSessionStats stt;
  g_assert_true(rs_store_get_session_stats(store, 1, &stt, &error));
  g_assert_cmpint(stt.samples[RS_SAMPLE_IMU], ==, (gint64)gs.imu_blocks);
  g_assert_cmpint(stt.samples[RS_SAMPLE_MAG], ==, (gint64)gs.mag_samples);
  g_assert_cmpint(stt.samples[RS_SAMPLE_RANGE], ==, (gint64)gs.range_samples);
  g_assert_cmpint(stt.samples[RS_SAMPLE_EVENT], ==, 1);
  g_autoptr(GArray) a =
      rs_store_read_samples_array(store, 1, -INFINITY, INFINITY, RS_KIND(RS_SAMPLE_IMU), &error);
  g_assert_cmpuint(a->len, ==, gs.imu_blocks);
  g_assert_cmpfloat_with_epsilon(g_array_index(a, rs_sample, 0).u.imu.f[2], -RS_G0, 0.05);
  /* opening again finds version 2: nothing to do, no second copy */
  g_clear_object(&store);
  store = rs_store_open(db, RS_STORE_OPEN_READ_ONLY, &error);
  g_assert_no_error(error);
  g_autofree char *bak2 = g_strdup_printf("%s.v1.bak.1", db);
  g_assert_false(g_file_test(bak2, G_FILE_TEST_EXISTS));
}

int main(int argc, char **argv) {
  g_test_init(&argc, &argv, NULL);
  tmpdir = g_dir_make_tmp("rs-test-store-XXXXXX", NULL);
  g_assert_nonnull(tmpdir);
  g_test_add_data_func("/store/roundtrip/sync", GINT_TO_POINTER(1), roundtrip);
  g_test_add_data_func("/store/roundtrip/thread", GINT_TO_POINTER(0), roundtrip);
  g_test_add_func("/store/raw-and-edits", raw_and_edits);
  g_test_add_func("/store/calibrations", calibrations);
  g_test_add_func("/store/new-file", new_file_header);
  g_test_add_func("/store/refused-files", refused_files);
  g_test_add_func("/store/disk-full", disk_full);
  g_test_add_func("/store/migrate-v1", migrate_v1);
  int rc = g_test_run();
  g_autofree char *cmd = g_strdup_printf("rm -rf '%s'", tmpdir);
  if (system(cmd) != 0)
    g_warning("could not remove %s", tmpdir);
  g_free(tmpdir);
  return rc;
}
