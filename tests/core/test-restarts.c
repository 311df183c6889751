/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * What `restarts` counts, the same everywhere: the decoder's counter, the
 * restart events an import stores and the session statistics `info`
 * reports. A capture that starts at the rig's boot (its first frames
 * flagged RESTART) holds no restart; one with a second boot holds one.
 * (The decoder used to count the first boot, info did not.)
 */
#include <glib/gstdio.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "gen-capture.h"
#include "rs-ingest.h"
#include "rs-recorder.h"
#include "rs-store.h"

static char *tmpdir;

typedef struct {
  RsRecorder *rec;
  guint events;
} ctx;

static void on_frame(void *data, const rs_frame_event *f) {
  ctx *c = data;
  if (f->restart) {
    c->events++;
    rs_recorder_push_event(c->rec, RS_EVENT_RIG_RESTART, f->t_us, f->host_us, 0, "restart");
  }
  rs_recorder_push_frame(c->rec, f);
}

/* import `boots` generated boots one after the other, as `import` does */
static void check(int boots, guint want) {
  char *bytes = NULL;
  size_t len = 0;
  FILE *mem = open_memstream(&bytes, &len);
  for (int b = 0; b < boots; b++) {
    gen_capture_opts o = {.seconds = 3, .t0_us = 1000, .seed = (uint32_t)b + 1};
    gen_capture_stats st;
    g_assert_cmpint(gen_capture_write(mem, &o, &st), ==, 0);
  }
  fclose(mem);
  g_autofree char *name = g_strdup_printf("boots-%d.db", boots);
  g_autofree char *db = g_build_filename(tmpdir, name, NULL);
  GError *error = NULL;
  RsSessionParams p = {.origin = "import", .port = "gen.bin"};
  ctx c = {.rec = rs_recorder_new_sync(db, &p, &error)};
  g_assert_no_error(error);
  gint64 session = rs_recorder_get_session(c.rec);
  rs_ingest ing;
  rs_ingest_init(&ing);
  rs_recorder_push_raw(c.rec, (guint8 *)bytes, len, 0);
  rs_ingest_feed(&ing, (guint8 *)bytes, len, -1, on_frame, &c);
  rs_decoder_settle(&ing.dec);
  rs_recorder_push_counters(c.rec, &ing.dec.c, rs_clock_now(&ing.clock, 0), NAN);
  g_assert_true(rs_recorder_finish(c.rec, &error));
  free(bytes);
  g_assert_cmpuint(ing.dec.c.restarts, ==, want);
  g_assert_cmpuint(c.events, ==, want);
  RsStore *s = rs_store_open(db, RS_STORE_OPEN_READ_ONLY, &error);
  g_assert_no_error(error);
  RsSessionStats st;
  g_assert_true(rs_store_get_session_stats(s, session, &st, &error));
  g_assert_cmpint(st.restarts, ==, (gint64)want);
  g_assert_cmpint(st.lost_frames, ==, 0);
  g_object_unref(s);
}

static void one_boot(void) { check(1, 0); }
static void two_boots(void) { check(2, 1); }

int main(int argc, char **argv) {
  g_test_init(&argc, &argv, NULL);
  tmpdir = g_dir_make_tmp("rs-test-restarts-XXXXXX", NULL);
  g_assert_nonnull(tmpdir);
  g_test_add_func("/restarts/one-boot", one_boot);
  g_test_add_func("/restarts/two-boots", two_boots);
  int rc = g_test_run();
  g_autofree char *cmd = g_strdup_printf("rm -rf '%s'", tmpdir);
  if (system(cmd) != 0)
    g_warning("could not remove %s", tmpdir);
  g_free(tmpdir);
  return rc;
}
