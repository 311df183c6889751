/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Libraries with hostile contents that fuzz-library found mishandled, one
 * case each (their inputs are also kept as the fuzz target's seeds in
 * tests/fuzz/regressions/library/, run under the sanitizers by the suite).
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
  g_autofree char *db =
      library("huge.db", "UPDATE session SET duration_us = 9223372036854775807");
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

int main(int argc, char **argv) {
  g_test_init(&argc, &argv, NULL);
  tmpdir = g_dir_make_tmp("rs-test-hostile-XXXXXX", NULL);
  g_assert_nonnull(tmpdir);
  g_test_add_func("/hostile-library/huge-duration", huge_duration);
  int rc = g_test_run();
  g_autofree char *cmd = g_strdup_printf("rm -rf '%s'", tmpdir);
  if (system(cmd) != 0)
    g_warning("could not remove %s", tmpdir);
  g_free(tmpdir);
  return rc;
}
