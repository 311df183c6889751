/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Libraries with hostile contents that fuzz-library found mishandled, one
 * case each (their inputs are also kept as the fuzz target's seeds in
 * tests/fuzz/regressions/library/, run under the sanitizers by the suite:
 * some of these show only there, as undefined behaviour).
 */
#include <glib/gstdio.h>
#include <math.h>
#include <sqlite3.h>
#include <string.h>

#include "rs-recorder.h"
#include "rs-replay.h"
#include "rs-store.h"

static char *tmpdir;

/* a library with one short session, then sql run on it directly */
static char *library(const char *name, const char *sql) {
  char *db = g_build_filename(tmpdir, name, NULL);
  g_autoptr(GError) error = NULL;
  RsRecorder *r = rs_recorder_new_sync(db, &(RsSessionParams){.port = "p"}, &error);
  g_assert_no_error(error);
  rs_msg m;
  memset(&m, 0, sizeof m);
  m.type = RS_MSG_MAG;
  m.u.mag.count = 1;
  m.u.mag.gain = 1;
  for (int i = 0; i < 10; i++) {
    m.seq = (uint16_t)i;
    rs_frame_event f = {.msg = &m, .t_us = i * 100000, .host_us = i * 100000};
    rs_recorder_push_frame(r, &f);
  }
  g_assert_true(rs_recorder_finish(r, &error));
  sqlite3 *h = NULL;
  g_assert_cmpint(sqlite3_open(db, &h), ==, SQLITE_OK);
  g_assert_cmpint(sqlite3_exec(h, sql, NULL, NULL, NULL), ==, SQLITE_OK);
  sqlite3_close(h);
  return db;
}

/* A session "2^63 µs long": replay converted it to µs out of range
 * (undefined; on x86 the duration came out negative). */
static void huge_duration(void) {
  g_autofree char *db = library("huge.db", "UPDATE session SET duration_us = 9223372036854775807");
  g_autoptr(GError) error = NULL;
  g_autoptr(RsStore) s = rs_store_open(db, RS_STORE_OPEN_READ_ONLY, &error);
  g_assert_no_error(error);
  g_autoptr(RsReplaySource) rp = rs_replay_source_new(s, 1, &error);
  g_assert_no_error(error);
  double d = rs_source_get_duration(RS_SOURCE(rp));
  g_assert_true(isfinite(d) && d > 0);
  g_assert_true(rs_source_seek(RS_SOURCE(rp), 1e300, &error));
  g_assert_no_error(error);
  g_assert_true(rs_source_get_position(RS_SOURCE(rp)) >= 0);
  g_assert_true(rs_source_seek(RS_SOURCE(rp), 0.15, &error));
  g_assert_no_error(error);
}

/* reads everything of session 1 (under the sanitizers: without undefined
 * behaviour) and returns the samples */
static guint read_all(const char *db) {
  g_autoptr(GError) error = NULL;
  g_autoptr(RsStore) s = rs_store_open(db, RS_STORE_OPEN_READ_ONLY, &error);
  g_assert_no_error(error);
  g_autoptr(GArray) a =
      rs_store_read_samples_array(s, 1, -INFINITY, INFINITY, RS_KINDS_ALL, &error);
  g_assert_no_error(error);
  g_autoptr(GArray) b = rs_store_read_samples_array(s, 1, 0.25, 0.55, RS_KINDS_ALL, &error);
  g_assert_no_error(error);
  return a->len;
}

/* A negative longest frame span: the range's lower bound overflowed. */
static void negative_span(void) {
  g_autofree char *db = library("span.db", "UPDATE session SET max_span_us = -1");
  g_assert_cmpuint(read_all(db), ==, 10);
}

/* A frame at the very end of time: its later elements' times overflowed. */
static void frame_at_end_of_time(void) {
  g_autofree char *db =
      library("end.db",
              "UPDATE mag_frame SET t_us = 9223372036854775806, count = 2,"
              " data = CAST(data || data AS BLOB) WHERE t_us = (SELECT max(t_us) FROM mag_frame)");
  guint n = read_all(db);
  g_assert_cmpuint(n, >=, 9);
}

/* A frame of 2^63 samples: the statistics' sum was converted out of
 * range (undefined; on x86 a negative count). */
static void huge_count(void) {
  g_autofree char *db = library("count.db", "UPDATE mag_frame SET count = 9223372036854775807"
                                            " WHERE t_us = (SELECT min(t_us) FROM mag_frame)");
  g_autoptr(GError) error = NULL;
  g_autoptr(RsStore) s = rs_store_open(db, RS_STORE_OPEN_READ_ONLY, &error);
  g_assert_no_error(error);
  RsSessionStats st;
  g_assert_true(rs_store_get_session_stats(s, 1, &st, &error));
  g_assert_cmpint(st.samples[RS_SAMPLE_MAG], >=, 0);
  g_assert_cmpint(st.frames_per_type[RS_MSG_MAG], ==, 10);
  g_assert_cmpuint(read_all(db), ==, 9); /* the row does not hold its count: skipped */
}

/* Every session or calibration numbered below 1: SQLite numbers the next
 * one 0 (or below), which the store handed out as if valid (the CLI then
 * printed a missing error's message). Refused, and nothing is added. */
static void numbers_below_one(void) {
  g_autofree char *db = library("ids.db", "UPDATE session SET id = -1;"
                                          " INSERT INTO calibration (id, kind, json, created_us,"
                                          " accepted) VALUES (-5, 'mag', '{}', 0, 0)");
  g_autoptr(GError) error = NULL;
  RsRecorder *r = rs_recorder_new_sync(db, &(RsSessionParams){.port = "p"}, &error);
  g_assert_null(r);
  g_assert_error(error, RS_STORE_ERROR, RS_STORE_ERROR_CORRUPT);
  g_assert_nonnull(strstr(error->message, "numbered below 1"));
  g_clear_error(&error);
  g_autoptr(RsStore) s = rs_store_open(db, RS_STORE_OPEN_NO_CREATE, &error);
  g_assert_no_error(error);
  g_assert_cmpint(rs_store_add_calibration(s, "gyro", "{}", 0, FALSE, &error), ==, 0);
  g_assert_error(error, RS_STORE_ERROR, RS_STORE_ERROR_CORRUPT);
  g_clear_error(&error);
  g_autoptr(GPtrArray) sessions = rs_store_list_sessions(s, &error);
  g_assert_no_error(error);
  g_assert_cmpuint(sessions->len, ==, 1);
  g_autoptr(GPtrArray) cal = rs_store_list_calibrations(s, NULL, &error);
  g_assert_no_error(error);
  g_assert_cmpuint(cal->len, ==, 1);
}

int main(int argc, char **argv) {
  g_test_init(&argc, &argv, NULL);
  tmpdir = g_dir_make_tmp("rs-test-hostile-XXXXXX", NULL);
  g_assert_nonnull(tmpdir);
  g_test_add_func("/hostile-library/huge-duration", huge_duration);
  g_test_add_func("/hostile-library/negative-span", negative_span);
  g_test_add_func("/hostile-library/frame-at-end-of-time", frame_at_end_of_time);
  g_test_add_func("/hostile-library/huge-count", huge_count);
  g_test_add_func("/hostile-library/numbers-below-one", numbers_below_one);
  int rc = g_test_run();
  g_autofree char *cmd = g_strdup_printf("rm -rf '%s'", tmpdir);
  if (system(cmd) != 0)
    g_warning("could not remove %s", tmpdir);
  g_free(tmpdir);
  return rc;
}
