/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Replay: stepping, seeking, playing at a speed; every sample exactly once. */
#include <glib/gstdio.h>
#include <math.h>
#include <string.h>

#include "rs-link.h"
#include "rs-recorder.h"
#include "rs-replay.h"

static char *tmpdir, *db;
static gint64 session;
static guint total; /* samples in the session */

/* 20 s: an IMU frame (4 blocks) every 200 ms and a MAG sample at the same
 * rig time as the frame, so ties between kinds occur. */
static void make_session(void) {
  db = g_build_filename(tmpdir, "replay.db", NULL);
  g_autoptr(GError) error = NULL;
  RsRecorder *r = rs_recorder_new_sync(db, &(RsSessionParams){.port = "p"}, &error);
  g_assert_no_error(error);
  session = rs_recorder_get_session(r);
  for (int i = 0; i < 100; i++) {
    rs_msg m;
    memset(&m, 0, sizeof m);
    m.type = RS_MSG_IMU;
    m.seq = (uint16_t)(2 * i);
    m.u.imu.period_us = 5000;
    m.u.imu.n = 10;
    m.u.imu.count = 4;
    m.u.imu.block[0].acc[0] = (int16_t)i; /* tells the frames apart */
    rs_frame_event f = {.msg = &m, .t_us = (gint64)i * 200000, .host_us = (gint64)i * 200000};
    rs_recorder_push_frame(r, &f);
    memset(&m, 0, sizeof m);
    m.type = RS_MSG_MAG;
    m.seq = (uint16_t)(2 * i + 1);
    m.u.mag.count = 1;
    m.u.mag.gain = 1;
    m.u.mag.xyz[0][0] = (int16_t)i;
    rs_frame_event g = {.msg = &m, .t_us = f.t_us, .host_us = f.host_us};
    rs_recorder_push_frame(r, &g);
  }
  g_assert_true(rs_recorder_finish(r, &error));
  total = 100 * 5;
}

typedef struct {
  GArray *got;
  guint batches;
} sink;

static void on_samples(RsSource *src, const rs_sample *s, guint n, gpointer data) {
  sink *k = data;
  g_array_append_vals(k->got, s, n);
  k->batches++;
}

static RsReplaySource *open_replay(sink *k) {
  g_autoptr(GError) error = NULL;
  g_autoptr(RsStore) store = rs_store_open(db, RS_STORE_OPEN_READ_ONLY, &error);
  g_assert_no_error(error);
  RsReplaySource *r = rs_replay_source_new(store, session, &error);
  g_assert_no_error(error);
  k->got = g_array_new(FALSE, FALSE, sizeof(rs_sample));
  g_signal_connect(r, "samples", G_CALLBACK(on_samples), k);
  return r;
}

static void stepping(void) {
  sink k = {0};
  g_autoptr(RsReplaySource) r = open_replay(&k);
  RsSource *s = RS_SOURCE(r);
  g_assert_cmpint(rs_source_get_state(s), ==, RS_SOURCE_STATE_PAUSED);
  g_assert_false(rs_source_is_live(s));
  g_assert_cmpfloat_with_epsilon(rs_source_get_duration(s), 19.8 + 0.15, 1e-9);
  g_assert_cmpint(rs_source_get_session(s), ==, session);
  /* t = 0 holds IMU block 0 then MAG 0 (kind order on ties) */
  g_assert_cmpuint(rs_source_step(s, 1), ==, 1);
  g_assert_cmpuint(k.got->len, ==, 1);
  g_assert_cmpint(g_array_index(k.got, rs_sample, 0).kind, ==, RS_SAMPLE_IMU);
  g_assert_cmpuint(rs_source_step(s, 1), ==, 1);
  g_assert_cmpint(g_array_index(k.got, rs_sample, 1).kind, ==, RS_SAMPLE_MAG);
  g_assert_cmpfloat(rs_source_get_position(s), ==, 0.0);
  g_assert_cmpuint(rs_source_step(s, 3), ==, 3); /* IMU blocks 1..3 */
  g_assert_cmpuint(k.got->len, ==, 5);
  g_assert_cmpfloat_with_epsilon(rs_source_get_position(s), 0.15, 1e-9);
  /* back one: block 2 */
  g_assert_cmpuint(rs_source_step(s, -1), ==, 1);
  const rs_sample *b = &g_array_index(k.got, rs_sample, k.got->len - 1);
  g_assert_cmpfloat_with_epsilon(b->t, 0.10, 1e-9);
  /* back three more: block 1, MAG 0, IMU 0 ... only two fit before block 0 */
  g_assert_cmpuint(rs_source_step(s, -2), ==, 2);
  b = &g_array_index(k.got, rs_sample, k.got->len - 1);
  g_assert_cmpint(b->kind, ==, RS_SAMPLE_MAG);
  g_assert_cmpuint(rs_source_step(s, -5), ==, 1); /* only IMU 0 is left */
  b = &g_array_index(k.got, rs_sample, k.got->len - 1);
  g_assert_cmpint(b->kind, ==, RS_SAMPLE_IMU);
  g_assert_cmpfloat(b->t, ==, 0.0);
  g_assert_cmpuint(rs_source_step(s, -1), ==, 0);
  /* forward again repeats nothing: the next is MAG 0 */
  rs_source_step(s, 1);
  b = &g_array_index(k.got, rs_sample, k.got->len - 1);
  g_assert_cmpint(b->kind, ==, RS_SAMPLE_MAG);

  /* seek, then the first sample at or after it */
  g_autoptr(GError) error = NULL;
  g_assert_true(rs_source_seek(s, 5.07, &error));
  rs_source_step(s, 1);
  b = &g_array_index(k.got, rs_sample, k.got->len - 1);
  g_assert_cmpfloat_with_epsilon(b->t, 5.10, 1e-9);
  g_assert_true(rs_source_seek(s, 1e9, &error)); /* clamped */
  g_assert_cmpfloat_with_epsilon(rs_source_get_position(s), rs_source_get_duration(s), 1e-9);
  g_assert_false(rs_source_set_speed(s, 51, &error));
  g_assert_error(error, G_IO_ERROR, G_IO_ERROR_INVALID_ARGUMENT);
  g_clear_error(&error);
  g_assert_false(rs_source_set_speed(s, 0.05, &error));
  g_clear_error(&error);
  g_assert_true(rs_source_set_speed(s, 0.1, &error));
  g_array_unref(k.got);
}

static void on_state(GObject *o, GParamSpec *p, gpointer loop) {
  if (rs_source_get_state(RS_SOURCE(o)) == RS_SOURCE_STATE_ENDED)
    g_main_loop_quit(loop);
}

static gboolean quit_loop(gpointer loop) {
  g_main_loop_quit(loop);
  return G_SOURCE_REMOVE;
}

/* At 50× the whole session plays in ~0.4 s: every sample once, in order. */
static void play_all(void) {
  sink k = {0};
  g_autoptr(RsReplaySource) r = open_replay(&k);
  RsSource *s = RS_SOURCE(r);
  GMainLoop *loop = g_main_loop_new(NULL, FALSE);
  g_signal_connect(r, "notify::state", G_CALLBACK(on_state), loop);
  g_autoptr(GError) error = NULL;
  g_assert_true(rs_source_set_speed(s, 50, &error));
  gint64 t0 = g_get_monotonic_time();
  g_assert_true(rs_source_play(s, &error));
  g_assert_cmpint(rs_source_get_state(s), ==, RS_SOURCE_STATE_REPLAYING);
  guint guard = g_timeout_add(5000, quit_loop, loop);
  g_main_loop_run(loop);
  g_source_remove(guard);
  double wall = (g_get_monotonic_time() - t0) * 1e-6;
  g_assert_cmpint(rs_source_get_state(s), ==, RS_SOURCE_STATE_ENDED);
  g_assert_cmpuint(k.got->len, ==, total);
  g_assert_cmpuint(k.batches, >, 5);
  for (guint i = 1; i < k.got->len; i++)
    g_assert_cmpfloat(g_array_index(k.got, rs_sample, i).t, >=,
                      g_array_index(k.got, rs_sample, i - 1).t);
  /* the speed holds: 19.95 s of rig time at 50× */
  g_assert_cmpfloat(wall, >, 19.95 / 50 - 0.02);
  g_assert_cmpfloat(wall, <, 19.95 / 50 + 0.25);
  g_main_loop_unref(loop);
  g_array_unref(k.got);
}

/* Pause stops the clock; play resumes from there; 2× runs at 2×. */
static void pause_resume(void) {
  sink k = {0};
  g_autoptr(RsReplaySource) r = open_replay(&k);
  RsSource *s = RS_SOURCE(r);
  GMainLoop *loop = g_main_loop_new(NULL, FALSE);
  g_autoptr(GError) error = NULL;
  g_assert_true(rs_source_seek(s, 10.0, &error));
  g_assert_true(rs_source_set_speed(s, 2, &error));
  g_assert_true(rs_source_play(s, &error));
  g_timeout_add(300, quit_loop, loop);
  g_main_loop_run(loop);
  g_assert_true(rs_source_pause(s, &error));
  double pos = rs_source_get_position(s);
  g_assert_cmpfloat(pos, >, 10.0 + 2 * 0.3 - 0.05);
  g_assert_cmpfloat(pos, <, 10.0 + 2 * 0.3 + 0.15);
  g_assert_cmpint(rs_source_get_state(s), ==, RS_SOURCE_STATE_PAUSED);
  guint n = k.got->len;
  g_assert_cmpuint(n, >, 0);
  g_assert_cmpfloat(g_array_index(k.got, rs_sample, 0).t, >=, 10.0);
  g_timeout_add(150, quit_loop, loop);
  g_main_loop_run(loop);
  g_assert_cmpuint(k.got->len, ==, n); /* nothing while paused */
  g_assert_cmpfloat(rs_source_get_position(s), ==, pos);
  g_main_loop_unref(loop);
  g_array_unref(k.got);
}

static gboolean count(const rs_sample *s, gpointer data) {
  (*(guint *)data)++;
  return TRUE;
}

static void range_and_live_refusals(void) {
  sink k = {0};
  g_autoptr(RsReplaySource) r = open_replay(&k);
  guint n = 0;
  g_autoptr(GError) error = NULL;
  g_assert_true(
      rs_source_read_range(RS_SOURCE(r), 1.0, 2.0, RS_KIND(RS_SAMPLE_MAG), count, &n, &error));
  g_assert_cmpuint(n, ==, 5);
  /* a live source has no replay controls */
  g_autoptr(RsLinkSource) live = rs_link_source_new("/nonexistent", 9600);
  RsSource *l = RS_SOURCE(live);
  g_assert_true(rs_source_is_live(l));
  g_assert_false(rs_source_seek(l, 1.0, &error));
  g_assert_error(error, G_IO_ERROR, G_IO_ERROR_NOT_SUPPORTED);
  g_clear_error(&error);
  g_assert_cmpuint(rs_source_step(l, 1), ==, 0);
  g_assert_false(rs_source_read_range(l, 0, 1, RS_KINDS_ALL, count, &n, &error));
  g_assert_error(error, G_IO_ERROR, G_IO_ERROR_NOT_SUPPORTED);
  g_clear_error(&error);
  g_assert_false(rs_link_source_start(live, &error));
  g_assert_nonnull(strstr(error->message, "plugged in"));
  g_array_unref(k.got);
}

int main(int argc, char **argv) {
  g_test_init(&argc, &argv, NULL);
  tmpdir = g_dir_make_tmp("rs-test-replay-XXXXXX", NULL);
  make_session();
  g_test_add_func("/replay/stepping", stepping);
  g_test_add_func("/replay/play-all", play_all);
  g_test_add_func("/replay/pause-resume", pause_resume);
  g_test_add_func("/replay/range-and-live", range_and_live_refusals);
  int rc = g_test_run();
  g_autofree char *cmd = g_strdup_printf("rm -rf '%s'", tmpdir);
  if (system(cmd) != 0)
    g_warning("could not remove %s", tmpdir);
  return rc;
}
