/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Core benchmarks (figures, not pass/fail on speed):
 *  1. importing a generated one-hour raw capture (the `import` path:
 *     ingest + the synchronous recorder), in frames per second, beside a
 *     bare SQLite insert loop in the same run: one prepared INSERT per
 *     frame into a plain table, and the same loop writing as many rows as
 *     the import does;
 *  2. opening that session for replay, and seeking in it.
 * Goals: import >= half the bare per-frame loop; open < 200 ms; seek < 20 ms.
 * Usage: bench-core [--hours H] [--dir DIR]
 */
#include <glib/gstdio.h>
#include <math.h>
#include <sqlite3.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "gen-capture.h"
#include "rs-ingest.h"
#include "rs-recorder.h"
#include "rs-replay.h"

/* CPU time of this thread: the machine is shared, and wall time swings
 * with what others run; CPU time does much less. Wall figures are printed
 * too. */
static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}
static double wall_s(void) { return g_get_monotonic_time() * 1e-6; }

static void on_frame(void *data, const rs_frame_event *f) { rs_recorder_push_frame(data, f); }

/* The import path, as cmd-import.c does it. Returns seconds. */
static double import(const char *cap, const char *db, guint64 *frames, gint64 *session) {
  double t0 = now_s();
  g_autoptr(GError) error = NULL;
  RsRecorder *rec =
      rs_recorder_new_sync(db, &(RsSessionParams){.origin = "import", .port = "bench"}, &error);
  g_assert_no_error(error);
  *session = rs_recorder_get_session(rec);
  rs_ingest in;
  rs_ingest_init(&in);
  FILE *f = fopen(cap, "rb");
  guint8 buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, f)) > 0) {
    rs_recorder_push_raw(rec, buf, n, rs_clock_now(&in.clock, 0));
    rs_ingest_feed(&in, buf, n, -1, on_frame, rec);
  }
  fclose(f);
  rs_recorder_push_counters(rec, &in.dec.c, rs_clock_now(&in.clock, 0), NAN);
  g_assert_true(rs_recorder_finish(rec, &error));
  *frames = in.dec.c.frames_ok;
  return now_s() - t0;
}

static void count_frame(void *data, const rs_frame_event *f) { (*(guint64 *)data)++; }

/* Decoding alone (proto's decoder and the rig clock), no store. */
static double decode_only(const char *cap) {
  gsize len = 0;
  g_autofree char *bytes = NULL;
  g_assert_true(g_file_get_contents(cap, &bytes, &len, NULL));
  double t0 = now_s();
  rs_ingest in;
  rs_ingest_init(&in);
  guint64 n = 0;
  rs_ingest_feed(&in, (const guint8 *)bytes, len, -1, count_frame, &n);
  g_assert_cmpuint(n, >, 0);
  return now_s() - t0;
}

/* A bare loop: rows of 8 integers into one plain table, the same
 * connection settings as the store (WAL, synchronous NORMAL), 20000 rows
 * per transaction as the synchronous recorder commits. Returns seconds. */
static double bare_loop(const char *db, guint64 rows) {
  double t0 = now_s();
  sqlite3 *h = NULL;
  g_assert_cmpint(sqlite3_open(db, &h), ==, SQLITE_OK);
  sqlite3_exec(h,
               "PRAGMA journal_mode = WAL; PRAGMA synchronous = NORMAL;"
               "CREATE TABLE t (a INTEGER, b INTEGER, c INTEGER, d INTEGER, e INTEGER,"
               " f INTEGER, g INTEGER, h INTEGER) STRICT",
               NULL, NULL, NULL);
  sqlite3_stmt *st = NULL;
  sqlite3_prepare_v2(h, "INSERT INTO t VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)", -1, &st, NULL);
  sqlite3_exec(h, "BEGIN", NULL, NULL, NULL);
  for (guint64 i = 0; i < rows; i++) {
    for (int k = 1; k <= 8; k++)
      sqlite3_bind_int64(st, k, (gint64)(i * 7 + (guint64)k));
    g_assert_cmpint(sqlite3_step(st), ==, SQLITE_DONE);
    sqlite3_reset(st);
    if (i % 20000 == 19999) {
      sqlite3_exec(h, "COMMIT", NULL, NULL, NULL);
      sqlite3_exec(h, "BEGIN", NULL, NULL, NULL);
    }
  }
  sqlite3_exec(h, "COMMIT", NULL, NULL, NULL);
  sqlite3_finalize(st);
  sqlite3_close(h);
  return now_s() - t0;
}

/* The same loop with rows shaped like the store's IMU frames: the key
 * (session, t_us, id) of a WITHOUT ROWID table, eight more integers and a
 * 60-byte blob. What SQLite alone costs for our rows. Returns seconds. */
static double bare_loop_shaped(const char *db, guint64 rows) {
  double t0 = now_s();
  sqlite3 *h = NULL;
  g_assert_cmpint(sqlite3_open(db, &h), ==, SQLITE_OK);
  sqlite3_exec(h,
               "PRAGMA journal_mode = WAL; PRAGMA synchronous = NORMAL;"
               "CREATE TABLE t (s INTEGER NOT NULL, t INTEGER NOT NULL, id INTEGER NOT NULL,"
               " a INTEGER NOT NULL, b INTEGER NOT NULL, c INTEGER NOT NULL, d INTEGER NOT NULL,"
               " e INTEGER NOT NULL, f INTEGER NOT NULL, g INTEGER NOT NULL, h INTEGER NOT NULL,"
               " data BLOB NOT NULL, PRIMARY KEY (s, t, id)) STRICT, WITHOUT ROWID",
               NULL, NULL, NULL);
  sqlite3_stmt *st = NULL;
  sqlite3_prepare_v2(h, "INSERT INTO t VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12)",
                     -1, &st, NULL);
  guint8 blob[60];
  memset(blob, 0x5A, sizeof blob);
  sqlite3_exec(h, "BEGIN", NULL, NULL, NULL);
  for (guint64 i = 0; i < rows; i++) {
    sqlite3_bind_int64(st, 1, 1);
    sqlite3_bind_int64(st, 2, (gint64)(i * 50000));
    sqlite3_bind_int64(st, 3, (gint64)i);
    for (int k = 4; k <= 11; k++)
      sqlite3_bind_int64(st, k, (gint64)(i * 7 + (guint64)k));
    blob[i % sizeof blob] = (guint8)i;
    sqlite3_bind_blob(st, 12, blob, sizeof blob, SQLITE_STATIC);
    g_assert_cmpint(sqlite3_step(st), ==, SQLITE_DONE);
    sqlite3_reset(st);
    if (i % 20000 == 19999) {
      sqlite3_exec(h, "COMMIT", NULL, NULL, NULL);
      sqlite3_exec(h, "BEGIN", NULL, NULL, NULL);
    }
  }
  sqlite3_exec(h, "COMMIT", NULL, NULL, NULL);
  sqlite3_finalize(st);
  sqlite3_close(h);
  return now_s() - t0;
}

static gint64 rows_written(const char *db) {
  static const char *const tables[] = {"imu_frame",  "mag_frame",   "range_frame", "status_frame",
                                       "text_frame", "other_frame", "event",       "raw_chunk",
                                       "counters",   NULL};
  sqlite3 *h = NULL;
  sqlite3_open(db, &h);
  gint64 total = 0;
  for (int i = 0; tables[i]; i++) {
    g_autofree char *sql = g_strdup_printf("SELECT count(*) FROM %s", tables[i]);
    sqlite3_stmt *st = NULL;
    sqlite3_prepare_v2(h, sql, -1, &st, NULL);
    if (sqlite3_step(st) == SQLITE_ROW)
      total += sqlite3_column_int64(st, 0);
    sqlite3_finalize(st);
  }
  sqlite3_close(h);
  return total;
}

/* A database and its WAL files. */
static void unlink_db(const char *path) {
  g_autofree char *wal = g_strconcat(path, "-wal", NULL), *shm = g_strconcat(path, "-shm", NULL);
  g_unlink(path);
  g_unlink(wal);
  g_unlink(shm);
}

static void on_samples(RsSource *s, const rs_sample *x, guint n, gpointer data) {
  *(guint *)data += n;
}

int main(int argc, char **argv) {
  double hours = 1;
  const char *dir_opt = NULL;
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--hours") && i + 1 < argc)
      hours = g_ascii_strtod(argv[++i], NULL);
    else if (!strcmp(argv[i], "--dir") && i + 1 < argc)
      dir_opt = argv[++i];
    else {
      fprintf(stderr, "usage: bench-core [--hours H] [--dir DIR]\n");
      return 2;
    }
  }
  g_autofree char *dir = dir_opt ? g_strdup(dir_opt) : g_dir_make_tmp("rs-bench-XXXXXX", NULL);
  g_autofree char *cap = g_build_filename(dir, "hour.bin", NULL);
  g_autofree char *db = g_build_filename(dir, "bench.db", NULL);
  g_autofree char *bare1 = g_build_filename(dir, "bare1.db", NULL);
  g_autofree char *bare2 = g_build_filename(dir, "bare2.db", NULL);
  g_autofree char *bare3 = g_build_filename(dir, "bare3.db", NULL);
  FILE *f = fopen(cap, "wb");
  gen_capture_stats gs;
  double tg = now_s();
  gen_capture_write(f, &(gen_capture_opts){.seconds = hours * 3600, .t0_us = 123456}, &gs);
  fclose(f);
  tg = now_s() - tg;
  printf("capture: %.2f h at the default rates, %" G_GUINT64_FORMAT " frames, %.1f MB "
         "(generated in %.2f s)\n",
         hours, gs.written, gs.bytes / 1e6, tg);

  /* best of three of each, interleaved, so a busy moment of this shared
   * machine does not decide the ratio */
  guint64 frames = 0;
  gint64 session = 0, rows = 0;
  double ti = INFINITY, tb1 = INFINITY, tb2 = INFINITY, tb3 = INFINITY, td = INFINITY,
         tw = INFINITY;
  for (int run = 0; run < 3; run++) {
    unlink_db(db);
    unlink_db(bare1);
    unlink_db(bare2);
    unlink_db(bare3);
    /* (MIN() evaluates its arguments twice: time first, then compare) */
    double w0 = wall_s();
    double t = import(cap, db, &frames, &session);
    tw = MIN(tw, wall_s() - w0);
    ti = MIN(ti, t);
    rows = rows_written(db);
    t = bare_loop(bare1, frames);
    tb1 = MIN(tb1, t);
    t = bare_loop(bare2, (guint64)rows);
    tb2 = MIN(tb2, t);
    t = bare_loop_shaped(bare3, frames);
    tb3 = MIN(tb3, t);
    t = decode_only(cap);
    td = MIN(td, t);
  }
  double fi = frames / ti, fb1 = frames / tb1, fb2 = frames / tb2, fb3 = frames / tb3;
  printf("times are CPU seconds of the benchmark's thread, best of 3\n");
  printf("import:            %8.0f frames/s  (%.3f s, %.3f s wall; %" G_GINT64_FORMAT
         " rows, %.1f per frame)\n",
         fi, ti, tw, rows, (double)rows / frames);
  printf("bare insert loop:  %8.0f frames/s  (one 8-integer row per frame, %.3f s)\n", fb1, tb1);
  printf("bare insert loop:  %8.0f frames/s  (as many rows as the import, %.3f s)\n", fb2, tb2);
  printf("bare insert loop:  %8.0f frames/s  (rows shaped like ours: WITHOUT ROWID key, 8 integers,"
         " a 60-byte blob, %.3f s)\n",
         fb3, tb3);
  printf("  of which decoding: %.3f s (%.0f %%: proto's decoder)\n", td, 100 * td / ti);
  printf("  storing alone:     %8.0f frames/s, %.2f of the per-frame loop\n", frames / (ti - td),
         (frames / (ti - td)) / fb1);
  printf("import / bare:     %.2f of the per-frame loop, %.2f of the same-rows loop, %.2f of the "
         "loop with rows shaped like ours (goal >= 0.5)\n",
         fi / fb1, fi / fb2, fi / fb3);
  printf("one hour imports in %.2f s wall: %.0fx faster than real time\n", tw / hours,
         3600 * hours / tw);

  /* open and seek, as the GUI does: a fresh store connection, the replay
   * source, then seeks each followed by the first sample there */
  double to = wall_s();
  g_autoptr(GError) error = NULL;
  RsStore *store = rs_store_open(db, RS_STORE_OPEN_READ_ONLY, &error);
  g_assert_no_error(error);
  RsReplaySource *r = rs_replay_source_new(store, session, &error);
  g_assert_no_error(error);
  double open_ms = (wall_s() - to) * 1e3;
  guint got = 0;
  g_signal_connect(r, "samples", G_CALLBACK(on_samples), &got);
  double dur = rs_source_get_duration(RS_SOURCE(r));
  GRand *rng = g_rand_new_with_seed(7);
  double worst = 0, sum = 0;
  const int seeks = 200;
  for (int i = 0; i < seeks; i++) {
    double t = g_rand_double_range(rng, 0, dur);
    double ts = wall_s();
    rs_source_seek(RS_SOURCE(r), t, NULL);
    rs_source_step(RS_SOURCE(r), 1);
    /* and a chart's window of 10 s around it */
    g_autoptr(GArray) a =
        rs_store_read_samples_array(store, session, t - 5, t + 5, RS_KINDS_SENSORS, NULL);
    double ms = (wall_s() - ts) * 1e3;
    worst = MAX(worst, ms);
    sum += ms;
    g_assert_nonnull(a);
  }
  g_assert_cmpuint(got, ==, (guint)seeks);
  printf("open a %.2f h session for replay: %.1f ms wall (goal < 200 ms)\n", dur / 3600, open_ms);
  printf("seek + first sample + a 10 s window: mean %.2f ms, worst %.2f ms wall over %d seeks "
         "(goal < 20 ms)\n",
         sum / seeks, worst, seeks);
  g_rand_free(rng);
  g_object_unref(r);
  g_object_unref(store);
  if (!dir_opt) {
    g_autofree char *cmd = g_strdup_printf("rm -rf '%s'", dir);
    if (system(cmd) != 0)
      fprintf(stderr, "could not remove %s\n", dir);
  }
  return 0;
}
