/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * libFuzzer harness for opening a hostile library file. A template
 * library (two sessions of generated frames, events, counters, two
 * calibrations) is built once; each input is a list of edits applied to a
 * copy of it through SQLite (cells set to any value, rows deleted or
 * copied, tables and columns dropped, renamed or added, the schema's own
 * text rewritten, the version and application id changed) and then to
 * its bytes. The copy is opened read-only and read-write and everything
 * rigscope reads is read: sessions, statistics, samples, raw bytes, an
 * export, calibrations; read-write also edits, deletes and records a new
 * session. Whatever the file holds: no crash, no undefined behaviour, and
 * every refusal is a GError with a message.
 */
#include <glib.h>
#include <glib/gstdio.h>
#include <sqlite3.h>
#include <unistd.h>

#include "fuzz-common.h"
#include "gen-capture.h"
#include "rs-export.h"
#include "rs-ingest.h"
#include "rs-recorder.h"
#include "rs-replay.h"
#include "rs-store.h"
#include "rs_calib_json.h"

#define MAX_TABLES 24
#define MAX_COLS 16

typedef struct {
  char name[64];
  char pk[96];  /* "rowid" or "(a, b, c)", to compare with */
  char pkl[96]; /* "rowid" or "a, b, c", to select */
  int ncols;
  char col[MAX_COLS][64];
  char type[MAX_COLS][16];
} table_info;

static char *dir, *template_path, *work_path;
static guint8 *template_bytes;
static gsize template_len;
static table_info tables[MAX_TABLES];
static int ntables;

/* ---- the input as a stream of small numbers ---- */

typedef struct {
  const uint8_t *p;
  size_t n, at;
} reader;

static unsigned u8(reader *r) { return r->at < r->n ? r->p[r->at++] : 0; }
static int64_t i64(reader *r) {
  uint64_t v = 0;
  for (int i = 0; i < 8; i++)
    v |= (uint64_t)u8(r) << (8 * i);
  return (int64_t)v;
}

/* ---- files ---- */

static void remove_db(const char *path) {
  g_autofree char *wal = g_strconcat(path, "-wal", NULL);
  g_autofree char *shm = g_strconcat(path, "-shm", NULL);
  g_unlink(path);
  g_unlink(wal);
  g_unlink(shm);
}

static void cleanup(void) {
  if (!dir)
    return;
  remove_db(work_path);
  remove_db(template_path);
  g_autofree char *csv = g_build_filename(dir, "export.csv", NULL);
  g_unlink(csv);
  g_rmdir(dir);
}

/* ---- the template ---- */

static void on_frame(void *data, const rs_frame_event *f) {
  RsRecorder *rec = data;
  if (f->restart)
    rs_recorder_push_event(rec, RS_EVENT_RIG_RESTART, f->t_us, f->host_us, 0, "restart");
  rs_recorder_push_frame(rec, f);
}

static void record_capture(const char *path, double seconds, unsigned drop_every, uint32_t seed) {
  char *buf = NULL;
  size_t len = 0;
  FILE *mem = open_memstream(&buf, &len);
  gen_capture_opts o = {
      .seconds = seconds, .drop_every = drop_every, .t0_us = 4000000000u, .seed = seed};
  gen_capture_stats st;
  FUZZ_CHECK(gen_capture_write(mem, &o, &st) == 0);
  fclose(mem);
  RsSessionParams p = {.origin = "import",
                       .port = "template.bin",
                       .baud = 9600,
                       .notes = "template",
                       .start_us = 1700000000000000};
  GError *error = NULL;
  RsRecorder *rec = rs_recorder_new_sync(path, &p, &error);
  FUZZ_CHECK(rec);
  rs_ingest ing;
  rs_ingest_init(&ing);
  for (size_t at = 0; at < len; at += 500) {
    size_t n = len - at < 500 ? len - at : 500;
    rs_recorder_push_raw(rec, (guint8 *)buf + at, n, rs_clock_now(&ing.clock, 0));
    rs_ingest_feed(&ing, (guint8 *)buf + at, n, -1, on_frame, rec);
  }
  gint64 t = rs_clock_now(&ing.clock, 0);
  rs_recorder_push_event(rec, RS_EVENT_DISCONNECTED, t, t, 0, "port gone");
  rs_recorder_push_event(rec, RS_EVENT_RECONNECTED, t + 1, t + 1, 1.5, "/dev/ttyUSB0");
  rs_recorder_push_event(rec, RS_EVENT_NOTE, t + 2, t + 2, 0, "a note");
  rs_recorder_push_counters(rec, &ing.dec.c, t, 0.02);
  FUZZ_CHECK(rs_recorder_finish(rec, &error));
  free(buf);
}

static void add_calibrations(const char *path) {
  GError *error = NULL;
  RsStore *s = rs_store_open(path, RS_STORE_OPEN_NO_CREATE, &error);
  FUZZ_CHECK(s);
  for (int k = 0; k < 2; k++) {
    rs_calib c;
    rs_calib_init(&c, k ? RS_CALIB_ACCEL : RS_CALIB_MAG);
    c.reference = k ? 9.80665 : 48.0;
    c.offset[0] = 3.5;
    c.accepted = !k;
    rs_strbuf b = RS_STRBUF_INIT;
    FUZZ_CHECK(rs_calib_to_json(&c, &b, false));
    FUZZ_CHECK(rs_store_add_calibration(s, k ? "accel" : "mag", rs_strbuf_str(&b), 1, !k, &error) >
               0);
    rs_strbuf_free(&b);
  }
  g_object_unref(s);
}

static void read_schema(const char *path) {
  sqlite3 *db = NULL;
  FUZZ_CHECK(sqlite3_open_v2(path, &db, SQLITE_OPEN_READONLY, NULL) == SQLITE_OK);
  sqlite3_stmt *st = NULL;
  FUZZ_CHECK(sqlite3_prepare_v2(db,
                                "SELECT name, sql FROM sqlite_schema WHERE type = 'table'"
                                " AND name NOT LIKE 'sqlite_%' ORDER BY name",
                                -1, &st, NULL) == SQLITE_OK);
  while (sqlite3_step(st) == SQLITE_ROW && ntables < MAX_TABLES) {
    table_info *t = &tables[ntables++];
    g_strlcpy(t->name, (const char *)sqlite3_column_text(st, 0), sizeof t->name);
    gboolean no_rowid = strstr((const char *)sqlite3_column_text(st, 1), "WITHOUT ROWID") != NULL;
    g_autofree char *q = g_strdup_printf("PRAGMA table_info(\"%s\")", t->name);
    sqlite3_stmt *ci = NULL;
    FUZZ_CHECK(sqlite3_prepare_v2(db, q, -1, &ci, NULL) == SQLITE_OK);
    GString *pk = g_string_new(NULL);
    while (sqlite3_step(ci) == SQLITE_ROW && t->ncols < MAX_COLS) {
      g_strlcpy(t->col[t->ncols], (const char *)sqlite3_column_text(ci, 1), sizeof t->col[0]);
      g_strlcpy(t->type[t->ncols], (const char *)sqlite3_column_text(ci, 2), sizeof t->type[0]);
      if (sqlite3_column_int(ci, 5) > 0)
        g_string_append_printf(pk, "%s%s", pk->len ? ", " : "", t->col[t->ncols]);
      t->ncols++;
    }
    sqlite3_finalize(ci);
    if (no_rowid) {
      g_snprintf(t->pk, sizeof t->pk, "(%s)", pk->str);
      g_strlcpy(t->pkl, pk->str, sizeof t->pkl);
    } else {
      g_strlcpy(t->pk, "rowid", sizeof t->pk);
      g_strlcpy(t->pkl, "rowid", sizeof t->pkl);
    }
    g_string_free(pk, TRUE);
  }
  sqlite3_finalize(st);
  /* the edits' statements must compile on every table (a harness whose
   * edits all failed would test nothing) */
  for (int i = 0; i < ntables; i++) {
    char q[512];
    g_snprintf(q, sizeof q,
               "SELECT count(*) FROM \"%s\" WHERE %s IN (SELECT %s FROM \"%s\" LIMIT 1)",
               tables[i].name, tables[i].pk, tables[i].pkl, tables[i].name);
    sqlite3_stmt *chk = NULL;
    if (sqlite3_prepare_v2(db, q, -1, &chk, NULL) != SQLITE_OK)
      fprintf(stderr, "%s: %s\n", q, sqlite3_errmsg(db));
    FUZZ_CHECK(chk != NULL);
    sqlite3_finalize(chk);
  }
  sqlite3_close(db);
  FUZZ_CHECK(ntables >= 8);
}

static void init(void) {
  const char *base = g_file_test("/dev/shm", G_FILE_TEST_IS_DIR) && access("/dev/shm", W_OK) == 0
                         ? "/dev/shm"
                         : g_get_tmp_dir();
  char *tmpl = g_build_filename(base, "rigscope-fuzz-library-XXXXXX", NULL);
  dir = g_mkdtemp(tmpl);
  FUZZ_CHECK(dir);
  template_path = g_build_filename(dir, "template.db", NULL);
  work_path = g_build_filename(dir, "work.db", NULL);
  atexit(cleanup);
  record_capture(template_path, 3.0, 0, 1);
  record_capture(template_path, 2.0, 7, 2);
  add_calibrations(template_path);
  /* one file, no WAL beside it */
  sqlite3 *db = NULL;
  FUZZ_CHECK(sqlite3_open(template_path, &db) == SQLITE_OK);
  FUZZ_CHECK(sqlite3_exec(db, "PRAGMA journal_mode = DELETE", NULL, NULL, NULL) == SQLITE_OK);
  sqlite3_close(db);
  FUZZ_CHECK(g_file_get_contents(template_path, (char **)&template_bytes, &template_len, NULL));
  read_schema(template_path);
}

/* ---- edits ---- */

static void bind_value(sqlite3_stmt *st, int idx, reader *r, const char *type) {
  unsigned kind = u8(r) % 8;
  char text[256];
  unsigned len;
  if (kind < 4 && kind != 2) /* the column's own type */
    kind = !strcmp(type, "TEXT") ? 4 : !strcmp(type, "BLOB") ? 5 : !strcmp(type, "REAL") ? 6 : kind;
  switch (kind) {
  case 0: sqlite3_bind_int64(st, idx, i64(r)); break;
  case 1: sqlite3_bind_int64(st, idx, (int8_t)u8(r)); break;
  case 2: { /* the edges of every type */
    static const int64_t special[] = {0,
                                      -1,
                                      1,
                                      INT64_MIN,
                                      INT64_MAX,
                                      4294967295LL,
                                      4294967296LL,
                                      INT64_MAX - 1,
                                      65535,
                                      65536,
                                      2147483647,
                                      -2147483648LL};
    static const double special_d[] = {NAN,  INFINITY, -INFINITY, 1e308, -1e308, 0.0,
                                       -0.0, 5e-324,   1e19,      -1e19, 9.3e18, 1e-300};
    unsigned k = u8(r) % 12u;
    if (!strcmp(type, "REAL"))
      sqlite3_bind_double(st, idx, special_d[k]);
    else
      sqlite3_bind_int64(st, idx, special[k]);
    break;
  }
  case 3: sqlite3_bind_null(st, idx); break;
  case 4:
  case 5:
    len = u8(r);
    for (unsigned i = 0; i < len; i++)
      text[i] = (char)u8(r);
    if (kind == 4)
      sqlite3_bind_text(st, idx, text, (int)len, SQLITE_TRANSIENT);
    else
      sqlite3_bind_blob(st, idx, text, (int)len, SQLITE_TRANSIENT);
    break;
  case 6: {
    int64_t bits = i64(r);
    double d;
    memcpy(&d, &bits, sizeof d);
    sqlite3_bind_double(st, idx, d);
    break;
  }
  default: sqlite3_bind_double(st, idx, (double)(int8_t)u8(r) * 1e6); break;
  }
}

static void run(sqlite3 *db, const char *sql, reader *r, const char *type) {
  sqlite3_stmt *st = NULL;
  if (sqlite3_prepare_v2(db, sql, -1, &st, NULL) != SQLITE_OK)
    return;
  if (type)
    bind_value(st, 1, r, type);
  while (sqlite3_step(st) == SQLITE_ROW)
    ;
  sqlite3_finalize(st);
}

typedef struct {
  uint32_t offset;
  uint8_t x;
} patch;

/* Apply the edits; byte patches are collected for after the file is closed. */
static size_t edit(reader *r, patch *patches, size_t max_patches) {
  sqlite3 *db = NULL;
  size_t np = 0;
  if (sqlite3_open(work_path, &db) != SQLITE_OK)
    return 0;
  sqlite3_exec(db, "PRAGMA synchronous = OFF", NULL, NULL, NULL);
  for (int ops = 0; ops < 24 && r->at < r->n; ops++) {
    const table_info *t = &tables[u8(r) % (unsigned)ntables];
    int c = (int)(u8(r) % (unsigned)t->ncols);
    unsigned row = u8(r) % 64;
    char q[1024];
    switch (u8(r) % 12) {
    case 0:
    case 1:
      g_snprintf(
          q, sizeof q,
          "UPDATE \"%s\" SET \"%s\" = ?1 WHERE %s IN (SELECT %s FROM \"%s\" LIMIT 1 OFFSET %u)",
          t->name, t->col[c], t->pk, t->pkl, t->name, row);
      run(db, q, r, t->type[c]);
      break;
    case 2:
      g_snprintf(q, sizeof q,
                 "DELETE FROM \"%s\" WHERE %s IN (SELECT %s FROM \"%s\" LIMIT 1 OFFSET %u)",
                 t->name, t->pk, t->pkl, t->name, row);
      run(db, q, r, NULL);
      break;
    case 3: { /* a copy of a row with one column changed */
      GString *cols = g_string_new(NULL), *vals = g_string_new(NULL);
      for (int k = 0; k < t->ncols; k++) {
        g_string_append_printf(cols, "%s\"%s\"", k ? ", " : "", t->col[k]);
        g_string_append_printf(vals, "%s%s\"%s\"", k ? ", " : "", k == c ? "?1 AS " : "",
                               t->col[k]);
      }
      g_snprintf(q, sizeof q, "INSERT INTO \"%s\" (%s) SELECT %s FROM \"%s\" LIMIT 1 OFFSET %u",
                 t->name, cols->str, vals->str, t->name, row);
      g_string_free(cols, TRUE);
      g_string_free(vals, TRUE);
      run(db, q, r, t->type[c]);
      break;
    }
    case 4:
      g_snprintf(q, sizeof q, "DROP TABLE \"%s\"", t->name);
      run(db, q, r, NULL);
      break;
    case 5:
      g_snprintf(q, sizeof q, "PRAGMA user_version = %d", (int)(int8_t)u8(r));
      run(db, q, r, NULL);
      break;
    case 6:
      g_snprintf(q, sizeof q, "PRAGMA application_id = %d",
                 u8(r) & 1 ? (int)(int8_t)u8(r) : RS_STORE_APPLICATION_ID);
      run(db, q, r, NULL);
      break;
    case 7:
      g_snprintf(q, sizeof q, "ALTER TABLE \"%s\" DROP COLUMN \"%s\"", t->name, t->col[c]);
      run(db, q, r, NULL);
      break;
    case 8:
      g_snprintf(q, sizeof q, "ALTER TABLE \"%s\" RENAME COLUMN \"%s\" TO \"x%s\"", t->name,
                 t->col[c], t->col[c]);
      run(db, q, r, NULL);
      break;
    case 9: { /* the schema's text itself: loosen or retype a table */
      static const char *const edits[][2] = {
          {"STRICT", ""},      {"NOT NULL", ""},          {"INTEGER", "TEXT"},
          {"BLOB", "INTEGER"}, {"PRIMARY KEY", "UNIQUE"}, {"WITHOUT ROWID", ""}};
      unsigned e = u8(r) % (sizeof edits / sizeof *edits);
      sqlite3_exec(db, "PRAGMA writable_schema = ON", NULL, NULL, NULL);
      g_snprintf(q, sizeof q,
                 "UPDATE sqlite_schema SET sql = replace(sql, '%s', '%s') WHERE name = '%s'",
                 edits[e][0], edits[e][1], t->name);
      sqlite3_exec(db, q, NULL, NULL, NULL);
      /* the connection's copy of the schema is stale now */
      sqlite3_close(db);
      if (sqlite3_open(work_path, &db) != SQLITE_OK)
        return np;
      break;
    }
    case 10:
      if (np < max_patches) {
        patches[np].offset = (uint32_t)(u8(r) | (u8(r) << 8) | (u8(r) << 16));
        patches[np].x = (uint8_t)u8(r);
        np++;
      }
      break;
    default:
      g_snprintf(q, sizeof q,
                 "CREATE TABLE IF NOT EXISTS extra_%u (a); CREATE VIEW IF NOT EXISTS v_%u AS"
                 " SELECT * FROM \"%s\"; CREATE TRIGGER IF NOT EXISTS tr_%u AFTER INSERT ON \"%s\""
                 " BEGIN DELETE FROM \"%s\"; END",
                 row, row, t->name, row, t->name, t->name);
      sqlite3_exec(db, q, NULL, NULL, NULL);
      break;
    }
  }
  sqlite3_close(db);
  return np;
}

/* ---- reading it all ---- */

/* a refusal must say why: a GError with a message */
static void failed_at(GError **error, int line) {
  if (!(*error && (*error)->message && (*error)->message[0]))
    fprintf(stderr, "line %d: refused without a message\n", line);
  FUZZ_CHECK(*error && (*error)->message && (*error)->message[0]);
  g_clear_error(error);
}
#define failed(e) failed_at((e), __LINE__)

static gboolean count_raw(const guint8 *data, gsize len, gint64 host_us, gpointer user_data) {
  *(gsize *)user_data += len;
  return TRUE;
}

static void read_all(RsStore *s, gboolean first_export) {
  GError *error = NULL;
  GPtrArray *list = rs_store_list_sessions(s, &error);
  if (!list) {
    failed(&error);
    return;
  }
  for (guint i = 0; i < list->len && i < 6; i++) {
    const RsSessionInfo *info = g_ptr_array_index(list, i);
    RsSessionInfo *one = rs_store_get_session(s, info->id, &error);
    if (one)
      rs_session_info_free(one);
    else
      failed(&error);
    RsSessionStats st;
    if (!rs_store_get_session_stats(s, info->id, &st, &error))
      failed(&error);
    GArray *a = rs_store_read_samples_array(s, info->id, -INFINITY, INFINITY, RS_KINDS_ALL, &error);
    if (a)
      g_array_unref(a);
    else
      failed(&error);
    a = rs_store_read_samples_array(s, info->id, 0.5, 1.0, RS_KINDS_SENSORS, &error);
    if (a)
      g_array_unref(a);
    else
      failed(&error);
    gsize raw = 0;
    if (!rs_store_read_raw(s, info->id, count_raw, &raw, &error))
      failed(&error);
    RsReplaySource *rp = rs_replay_source_new(s, info->id, &error);
    if (rp)
      g_object_unref(rp);
    else
      failed(&error);
    if (first_export && i == 0) {
      g_autofree char *csv = g_build_filename(dir, "export.csv", NULL);
      RsExportOptions o;
      rs_export_options_init(&o);
      RsExportSummary sum;
      if (!rs_export_csv(s, info->id, &o, csv, NULL, NULL, NULL, &sum, &error))
        failed(&error);
      g_unlink(csv);
    }
  }
  g_ptr_array_unref(list);
  if (rs_store_find_session(s, "last", &error) <= 0)
    g_clear_error(&error);
  GPtrArray *cal = rs_store_list_calibrations(s, NULL, &error);
  if (!cal) {
    failed(&error);
  } else {
    for (guint i = 0; i < cal->len; i++) {
      const RsCalibration *c = g_ptr_array_index(cal, i);
      rs_calib parsed;
      rs_error err;
      if (c->json)
        (void)rs_calib_from_json(c->json, strlen(c->json), &parsed, &err);
    }
    g_ptr_array_unref(cal);
  }
  RsCalibration *latest = rs_store_latest_calibration(s, "mag", TRUE, &error);
  if (latest)
    rs_calibration_free(latest);
  else
    g_clear_error(&error);
}

static void write_some(RsStore *s) {
  GError *error = NULL;
  GPtrArray *list = rs_store_list_sessions(s, &error);
  if (!list) {
    failed(&error);
    return;
  }
  if (list->len > 0) {
    const RsSessionInfo *first = g_ptr_array_index(list, 0);
    const RsSessionInfo *last = g_ptr_array_index(list, list->len - 1);
    if (!rs_store_set_session_notes(s, first->id, "edited", &error))
      failed(&error);
    if (!rs_store_set_session_axes(s, first->id, "x,y,z", &error))
      failed(&error);
    if (!rs_store_delete_session(s, last->id, &error))
      failed(&error);
  }
  g_ptr_array_unref(list);
  if (rs_store_add_calibration(s, "gyro", "{\"format\":\"rigscope-calibration\"}", 0, FALSE,
                               &error) <= 0)
    failed(&error);
}

static void record_more(void) {
  GError *error = NULL;
  RsSessionParams p = {.origin = "live", .port = "/dev/null", .baud = 9600};
  RsRecorder *rec = rs_recorder_new_sync(work_path, &p, &error);
  if (!rec) {
    failed(&error);
    return;
  }
  rs_msg m;
  memset(&m, 0, sizeof m);
  m.type = RS_MSG_TEXT;
  m.u.text.len = 2;
  memcpy(m.u.text.text, "hi", 2);
  rs_frame_event f = {.msg = &m, .t_us = 10, .host_us = 10, .restart = 0};
  rs_recorder_push_frame(rec, &f);
  rs_recorder_push_event(rec, RS_EVENT_NOTE, 11, 11, 0, "note");
  if (!rs_recorder_finish(rec, &error))
    failed(&error);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  if (!dir)
    init();
  remove_db(work_path);
  FUZZ_CHECK(
      g_file_set_contents(work_path, (const char *)template_bytes, (gssize)template_len, NULL));
  reader r = {data, size, 0};
  patch patches[8];
  size_t np = edit(&r, patches, 8);
  if (np) {
    gsize len = 0;
    char *bytes = NULL;
    if (g_file_get_contents(work_path, &bytes, &len, NULL) && len > 0) {
      for (size_t i = 0; i < np; i++)
        bytes[patches[i].offset % len] ^= (char)(patches[i].x ? patches[i].x : 1);
      FUZZ_CHECK(g_file_set_contents(work_path, bytes, (gssize)len, NULL));
    }
    g_free(bytes);
  }
  GError *error = NULL;
  RsStore *s = rs_store_open(work_path, RS_STORE_OPEN_READ_ONLY, &error);
  if (s) {
    read_all(s, TRUE);
    g_object_unref(s);
  } else {
    failed(&error);
  }
  s = rs_store_open(work_path, RS_STORE_OPEN_NO_CREATE, &error);
  if (s) {
    read_all(s, FALSE);
    write_some(s);
    g_object_unref(s);
    record_more();
  } else {
    failed(&error);
  }
  return 0;
}
