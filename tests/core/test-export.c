/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The exporter (rs-export.h): every layout against the store's own
 * samples, units in the header, the time range, progress, cancellation
 * that leaves the target untouched, the errors a user can act on, and the
 * same export in a thread of its own (rs_export_async). */
#include <glib/gstdio.h>
#include <math.h>
#include <string.h>
#include <sys/stat.h>

#include "rs-export.h"
#include "rs-recorder.h"
#include "rs-store.h"
#include "rs_csv.h"

static char *tmpdir;
static char *db;
static gint64 session;

static char *tmp_path(const char *name) { return g_build_filename(tmpdir, name, NULL); }

static void push(RsRecorder *r, const rs_msg *m, gint64 t_us) {
  rs_frame_event f = {.msg = m, .t_us = t_us, .host_us = t_us + 1000};
  rs_recorder_push_frame(r, &f);
}

/* 20 s: an IMU block every 50 ms, a magnetometer sample every 100 ms from
 * 0.12 s (the first IMU rows come before it; one sample overflowed), a
 * range sample every 250 ms, and a gap event. */
static gint64 make_session(const char *path) {
  g_autoptr(GError) error = NULL;
  RsSessionParams p = {.origin = "live", .port = "/dev/ttyFAKE", .baud = 9600};
  RsRecorder *r = rs_recorder_new_sync(path, &p, &error);
  g_assert_no_error(error);
  gint64 id = rs_recorder_get_session(r);
  uint16_t seq = 0;
  for (int i = 0; i < 400; i++) {
    gint64 t = (gint64)i * 50000;
    rs_msg m;
    memset(&m, 0, sizeof m);
    m.type = RS_MSG_IMU;
    m.seq = seq++;
    m.u.imu.t_us = (uint32_t)t;
    m.u.imu.period_us = 5000;
    m.u.imu.n = 10;
    m.u.imu.count = 1;
    m.u.imu.accel_fs = RS_ACCEL_FS_2G;
    m.u.imu.gyro_fs = RS_GYRO_FS_250;
    m.u.imu.block[0].acc[2] = 16384;
    m.u.imu.block[0].gyr_sum[0] = (int16_t)(100 * (i % 7));
    push(r, &m, t);
    if (i % 2 == 0 && t + 120000 < 20000000) {
      memset(&m, 0, sizeof m);
      m.type = RS_MSG_MAG;
      m.seq = seq++;
      m.u.mag.t_us = (uint32_t)(t + 120000);
      m.u.mag.period_ms = 100;
      m.u.mag.gain = 1;
      m.u.mag.count = 1;
      m.u.mag.xyz[0][0] = i == 40 ? RS_MAG_OVERFLOW : (int16_t)(200 + i);
      m.u.mag.xyz[0][1] = -300;
      m.u.mag.xyz[0][2] = 400;
      push(r, &m, t + 120000);
    }
    if (i % 5 == 0) {
      memset(&m, 0, sizeof m);
      m.type = RS_MSG_RANGE;
      m.seq = seq++;
      m.u.range.t_us = (uint32_t)(t + 30000);
      m.u.range.period_ms = 250;
      m.u.range.count = 1;
      m.u.range.temp_cC = 2000;
      m.u.range.echo_us[0] = 5830;
      push(r, &m, t + 30000);
    }
  }
  rs_recorder_push_event(r, RS_EVENT_DISCONNECTED, 3000000, 3000000, 0, "port gone");
  rs_recorder_push_event(r, RS_EVENT_RECONNECTED, 4500000, 4500000, 1.5, "/dev/ttyFAKE");
  g_assert_true(rs_recorder_finish(r, &error));
  g_assert_no_error(error);
  return id;
}

static RsStore *open_store(void) {
  g_autoptr(GError) error = NULL;
  RsStore *s = rs_store_open(db, RS_STORE_OPEN_READ_ONLY, &error);
  g_assert_no_error(error);
  return s;
}

/* The store's samples of a kind in [t0, t1) (the reference). */
typedef struct {
  guint n, n_ok;
  double first_ok_t;
} kind_count;

static gboolean count_kind(const rs_sample *s, gpointer data) {
  kind_count *k = data;
  k->n++;
  if (s->kind != RS_SAMPLE_MAG || !s->u.mag.overflow) {
    if (!k->n_ok++)
      k->first_ok_t = s->t;
  }
  return TRUE;
}

static kind_count store_count(RsStore *s, int kind, double t0, double t1) {
  kind_count k = {0, 0, NAN};
  g_autoptr(GError) error = NULL;
  g_assert_true(rs_store_read_samples(s, session, t0, t1, RS_KIND(kind), count_kind, &k, &error));
  g_assert_no_error(error);
  return k;
}

static size_t read_file_cb(void *ctx, char *buf, size_t cap) { return fread(buf, 1, cap, ctx); }

/* The CSV's rows read by column name: count, and the first and last t. */
typedef struct {
  guint rows;
  double first_t, last_t, col1_first;
} csv_summary;

static csv_summary read_csv(const char *path, const char *const *names, size_t n) {
  FILE *in = fopen(path, "r");
  g_assert_nonnull(in);
  rs_csv_column cols[16];
  g_assert_cmpuint(n, <=, G_N_ELEMENTS(cols));
  memset(cols, 0, sizeof cols);
  for (size_t i = 0; i < n; i++)
    cols[i].name = names[i];
  rs_error ce;
  rs_csv_reader *rd = rs_csv_open(read_file_cb, in, cols, n, &ce);
  if (!rd)
    g_error("%s is not readable by name: %s", path, ce.message);
  csv_summary cs = {0, NAN, NAN, NAN};
  double v[16];
  int got;
  while ((got = rs_csv_next(rd, v, &ce)) == 1) {
    if (!cs.rows++) {
      cs.first_t = v[0];
      cs.col1_first = n > 1 ? v[1] : NAN;
    }
    cs.last_t = v[0];
  }
  if (got < 0)
    g_error("%s line %lu: %s", path, ce.line, ce.message);
  rs_csv_close(rd);
  fclose(in);
  return cs;
}

typedef struct {
  guint calls;
  double last;
  gboolean monotonic;
  GCancellable *cancel_at_first;
} progress_log;

static void on_progress(double f, guint64 rows, gpointer data) {
  progress_log *p = data;
  if (p->calls && f < p->last)
    p->monotonic = FALSE;
  p->last = f;
  p->calls++;
  if (p->cancel_at_first)
    g_cancellable_cancel(p->cancel_at_first);
}

static void wide_range(void) {
  g_autoptr(RsStore) s = open_store();
  g_autofree char *csv = tmp_path("wide.csv");
  RsExportOptions o;
  rs_export_options_init(&o);
  o.from = 5;
  o.to = 15;
  RsExportSummary sum;
  progress_log pl = {.monotonic = TRUE};
  g_autoptr(GError) error = NULL;
  g_assert_true(rs_export_csv(s, session, &o, csv, on_progress, &pl, NULL, &sum, &error));
  g_assert_no_error(error);
  /* every IMU block of the range, SI units named in the header */
  static const char *const names[] = {"t_s",       "az_m_s2", "gx_rad_s", "mx_uT",
                                      "mag_age_s", "range_m", "dt_s",     "host_t_s"};
  csv_summary cs = read_csv(csv, names, G_N_ELEMENTS(names));
  kind_count imu = store_count(s, RS_SAMPLE_IMU, 5, 15);
  g_assert_cmpuint(imu.n, ==, 200);
  /* the rows wait for the range's first field sample */
  kind_count mag = store_count(s, RS_SAMPLE_MAG, 5, 15);
  kind_count before = store_count(s, RS_SAMPLE_IMU, 5, mag.first_ok_t);
  g_assert_cmpuint(before.n, ==, 1);
  g_assert_cmpuint(sum.skipped_before_mag, ==, before.n);
  g_assert_cmpuint(cs.rows, ==, imu.n - before.n);
  g_assert_cmpuint(sum.rows, ==, cs.rows);
  g_assert_cmpfloat(cs.first_t, >=, 5.0);
  g_assert_cmpfloat(cs.last_t, <, 15.0);
  g_assert_cmpfloat(fabs(cs.col1_first + 9.80665), <, 0.01); /* level, z down: -g */
  /* progress: rising, ending at 1 */
  g_assert_cmpuint(pl.calls, >=, 10);
  g_assert_true(pl.monotonic);
  g_assert_cmpfloat(pl.last, ==, 1.0);
  /* no temporary file left beside it */
  g_autoptr(GDir) d = g_dir_open(tmpdir, 0, NULL);
  for (const char *n; (n = g_dir_read_name(d));)
    g_assert_false(g_str_has_prefix(n, ".wide.csv."));
}

static void wide_whole_and_plain(void) {
  g_autoptr(RsStore) s = open_store();
  g_autofree char *csv = tmp_path("plain.csv");
  RsExportOptions o;
  rs_export_options_init(&o);
  o.plain_names = TRUE;
  RsExportSummary sum;
  g_autoptr(GError) error = NULL;
  g_assert_true(rs_export_csv(s, session, &o, csv, NULL, NULL, NULL, &sum, &error));
  g_assert_no_error(error);
  static const char *const names[] = {"t", "ax", "ay", "az", "gx", "mx", "my", "mz"};
  csv_summary cs = read_csv(csv, names, G_N_ELEMENTS(names));
  /* the IMU rows before the first usable field sample are left out */
  kind_count imu = store_count(s, RS_SAMPLE_IMU, -INFINITY, INFINITY);
  kind_count mag = store_count(s, RS_SAMPLE_MAG, -INFINITY, INFINITY);
  kind_count before = store_count(s, RS_SAMPLE_IMU, -INFINITY, mag.first_ok_t);
  g_assert_cmpuint(before.n, >, 0);
  g_assert_cmpuint(sum.skipped_before_mag, ==, before.n);
  g_assert_cmpuint(cs.rows, ==, imu.n - before.n);
  g_assert_cmpuint(sum.skipped_overflow, ==, mag.n - mag.n_ok);
  g_assert_cmpuint(sum.skipped_overflow, ==, 1);
  g_autofree char *text = NULL;
  g_assert_true(g_file_get_contents(csv, &text, NULL, NULL));
  g_assert_true(g_str_has_prefix(text, "t,ax,ay,az,gx,gy,gz,mx,my,mz,dt_s,"));
}

static void other_layouts(void) {
  g_autoptr(RsStore) s = open_store();
  static const struct {
    RsExportLayout lay;
    int kind;
    const char *header;
  } cases[] = {
      {RS_EXPORT_IMU, RS_SAMPLE_IMU,
       "t_s,ax_m_s2,ay_m_s2,az_m_s2,gx_rad_s,gy_rad_s,gz_rad_s,dt_s,"},
      {RS_EXPORT_MAG, RS_SAMPLE_MAG, "t_s,mx_uT,my_uT,mz_uT,mx_raw,my_raw,mz_raw,host_t_s\n"},
      {RS_EXPORT_RANGE, RS_SAMPLE_RANGE, "t_s,range_m,echo_s,temp_C,no_echo,no_sensor,host_t_s\n"},
      {RS_EXPORT_EVENTS, RS_SAMPLE_EVENT, "t_s,host_t_s,kind,value,text\n"},
  };
  for (size_t i = 0; i < G_N_ELEMENTS(cases); i++) {
    g_autofree char *name = g_strdup_printf("%s.csv", rs_export_layout_name(cases[i].lay));
    g_autofree char *csv = tmp_path(name);
    RsExportOptions o;
    rs_export_options_init(&o);
    o.layout = cases[i].lay;
    RsExportSummary sum;
    g_autoptr(GError) error = NULL;
    g_assert_true(rs_export_csv(s, session, &o, csv, NULL, NULL, NULL, &sum, &error));
    g_assert_no_error(error);
    g_autofree char *text = NULL;
    g_assert_true(g_file_get_contents(csv, &text, NULL, NULL));
    g_assert_true(g_str_has_prefix(text, cases[i].header));
    kind_count k = store_count(s, cases[i].kind, -INFINITY, INFINITY);
    guint lines = 0;
    for (const char *p = text; (p = strchr(p, '\n')); p++)
      lines++;
    g_assert_cmpuint(k.n, >, 0);
    g_assert_cmpuint(sum.rows, ==, k.n_ok);
    g_assert_cmpuint(lines, ==, k.n_ok + 1);
  }
  RsExportLayout l;
  g_assert_true(rs_export_layout_parse("range", &l));
  g_assert_cmpint(l, ==, RS_EXPORT_RANGE);
  g_assert_false(rs_export_layout_parse("nope", &l));
}

/* Cancelled half-way: an error saying so, the earlier file as it was. */
static void cancelled(void) {
  g_autoptr(RsStore) s = open_store();
  g_autofree char *csv = tmp_path("keep.csv");
  g_assert_true(g_file_set_contents(csv, "earlier\n", -1, NULL));
  g_autoptr(GCancellable) cancel = g_cancellable_new();
  progress_log pl = {.monotonic = TRUE, .cancel_at_first = cancel};
  RsExportSummary sum;
  g_autoptr(GError) error = NULL;
  g_assert_false(rs_export_csv(s, session, NULL, csv, on_progress, &pl, cancel, &sum, &error));
  g_assert_error(error, G_IO_ERROR, G_IO_ERROR_CANCELLED);
  g_assert_nonnull(strstr(error->message, "cancelled"));
  g_assert_cmpuint(pl.calls, ==, 1);
  g_assert_cmpfloat(pl.last, <, 1.0);
  g_autofree char *text = NULL;
  g_assert_true(g_file_get_contents(csv, &text, NULL, NULL));
  g_assert_cmpstr(text, ==, "earlier\n");
  g_autoptr(GDir) d = g_dir_open(tmpdir, 0, NULL);
  for (const char *n; (n = g_dir_read_name(d));)
    g_assert_false(g_str_has_prefix(n, ".keep.csv."));
  /* the same file replaced by a whole export keeps its permissions */
  g_chmod(csv, 0640);
  g_clear_error(&error);
  g_assert_true(rs_export_csv(s, session, NULL, csv, NULL, NULL, NULL, NULL, &error));
  GStatBuf st;
  g_assert_cmpint(g_stat(csv, &st), ==, 0);
  g_assert_cmpint(st.st_mode & 0777, ==, 0640);
}

static void errors(void) {
  g_autoptr(RsStore) s = open_store();
  g_autoptr(GError) error = NULL;
  RsExportOptions o;
  rs_export_options_init(&o);
  /* no such folder */
  g_assert_false(
      rs_export_csv(s, session, &o, "/nonexistent-rigscope/x.csv", NULL, NULL, NULL, NULL, &error));
  g_assert_error(error, G_IO_ERROR, G_IO_ERROR_NOT_FOUND);
  g_assert_nonnull(strstr(error->message, "choose a folder that exists"));
  g_clear_error(&error);
  /* a full disk */
  if (g_file_test("/dev/full", G_FILE_TEST_EXISTS)) {
    g_assert_false(rs_export_csv(s, session, &o, "/dev/full", NULL, NULL, NULL, NULL, &error));
    g_assert_error(error, G_IO_ERROR, G_IO_ERROR_NO_SPACE);
    g_assert_nonnull(strstr(error->message, "free some space"));
    g_clear_error(&error);
  }
  /* an empty range */
  g_autofree char *csv = tmp_path("never.csv");
  o.from = 10;
  o.to = 10;
  g_assert_false(rs_export_csv(s, session, &o, csv, NULL, NULL, NULL, NULL, &error));
  g_assert_error(error, G_IO_ERROR, G_IO_ERROR_INVALID_ARGUMENT);
  g_assert_nonnull(strstr(error->message, "must come after"));
  g_clear_error(&error);
  g_assert_false(g_file_test(csv, G_FILE_TEST_EXISTS));
  /* a session that is not there */
  rs_export_options_init(&o);
  g_assert_false(rs_export_csv(s, 99, &o, csv, NULL, NULL, NULL, NULL, &error));
  g_assert_error(error, RS_STORE_ERROR, RS_STORE_ERROR_NOT_FOUND);
  g_assert_false(g_file_test(csv, G_FILE_TEST_EXISTS));
}

/* ---- rs_export_async ---- */

typedef struct {
  GThread *caller;
  guint calls, off_thread, backwards, after_done;
  double last;
  gboolean done;
  GError *error;
  RsExportSummary sum;
} async_log;

static void async_progress(double f, guint64 rows, gpointer data) {
  async_log *l = data;
  l->calls++;
  if (g_thread_self() != l->caller)
    l->off_thread++;
  if (f < l->last)
    l->backwards++;
  if (l->done)
    l->after_done++;
  l->last = f;
}

static void async_done(GObject *src, GAsyncResult *res, gpointer data) {
  async_log *l = data;
  g_assert_null(src);
  if (!rs_export_finish(res, &l->sum, &l->error))
    g_assert_nonnull(l->error);
  l->done = TRUE;
}

static void iterate_until(const gboolean *flag) {
  gint64 end = g_get_monotonic_time() + 30 * G_USEC_PER_SEC;
  while (!*flag && g_get_monotonic_time() < end)
    if (!g_main_context_iteration(NULL, FALSE))
      g_usleep(1000);
  g_assert_true(*flag);
}

/* The caller's loop is busy until the file is whole: every figure still
 * arrives in it, in order, before the result, which matches the export
 * run in the calling thread. */
static void async_progress_in_order(void) {
  g_autofree char *csv = tmp_path("async.csv");
  g_unlink(csv);
  async_log l = {.caller = g_thread_self()};
  rs_export_async(db, session, NULL, csv, async_progress, &l, NULL, async_done, &l);
  g_assert_false(l.done);
  gint64 end = g_get_monotonic_time() + 30 * G_USEC_PER_SEC;
  while (!g_file_test(csv, G_FILE_TEST_EXISTS) && g_get_monotonic_time() < end)
    g_usleep(2000);
  g_assert_true(g_file_test(csv, G_FILE_TEST_EXISTS));
  iterate_until(&l.done);
  g_assert_no_error(l.error);
  g_assert_cmpuint(l.calls, >, 10);
  g_assert_cmpuint(l.off_thread, ==, 0);
  g_assert_cmpuint(l.backwards, ==, 0);
  g_assert_cmpuint(l.after_done, ==, 0);
  g_assert_cmpfloat(l.last, ==, 1.0);
  g_autoptr(RsStore) s = open_store();
  RsExportSummary sync;
  g_autofree char *csv2 = tmp_path("sync.csv");
  g_assert_true(rs_export_csv(s, session, NULL, csv2, NULL, NULL, NULL, &sync, NULL));
  g_assert_cmpuint(l.sum.rows, ==, sync.rows);
  g_assert_cmpuint(l.sum.skipped_before_mag, ==, sync.skipped_before_mag);
  g_autofree char *a = NULL, *b = NULL;
  g_assert_true(g_file_get_contents(csv, &a, NULL, NULL));
  g_assert_true(g_file_get_contents(csv2, &b, NULL, NULL));
  g_assert_cmpstr(a, ==, b);
}

/* Cancelled: said, nothing written; a library that is not there: said. */
static void async_errors(void) {
  g_autofree char *csv = tmp_path("async-cancelled.csv");
  g_autoptr(GCancellable) cancel = g_cancellable_new();
  g_cancellable_cancel(cancel);
  async_log l = {.caller = g_thread_self()};
  rs_export_async(db, session, NULL, csv, async_progress, &l, cancel, async_done, &l);
  iterate_until(&l.done);
  g_assert_error(l.error, G_IO_ERROR, G_IO_ERROR_CANCELLED);
  g_assert_false(g_file_test(csv, G_FILE_TEST_EXISTS));
  g_clear_error(&l.error);

  g_autofree char *none = tmp_path("no-such.db");
  async_log m = {.caller = g_thread_self()};
  rs_export_async(none, session, NULL, csv, NULL, NULL, NULL, async_done, &m);
  iterate_until(&m.done);
  g_assert_nonnull(m.error);
  g_assert_nonnull(strstr(m.error->message, "no-such.db"));
  g_assert_false(g_file_test(csv, G_FILE_TEST_EXISTS));
  g_clear_error(&m.error);
}

static void remove_tmpdir(void) {
  g_autoptr(GDir) d = g_dir_open(tmpdir, 0, NULL);
  for (const char *n; d && (n = g_dir_read_name(d));) {
    g_autofree char *p = tmp_path(n);
    g_unlink(p);
  }
  g_rmdir(tmpdir);
}

int main(int argc, char **argv) {
  g_test_init(&argc, &argv, NULL);
  tmpdir = g_dir_make_tmp("rigscope-export-XXXXXX", NULL);
  db = tmp_path("lib.db");
  session = make_session(db);
  g_test_add_func("/export/wide-range", wide_range);
  g_test_add_func("/export/wide-whole-plain", wide_whole_and_plain);
  g_test_add_func("/export/layouts", other_layouts);
  g_test_add_func("/export/cancelled", cancelled);
  g_test_add_func("/export/errors", errors);
  g_test_add_func("/export/async-progress-in-order", async_progress_in_order);
  g_test_add_func("/export/async-errors", async_errors);
  int rc = g_test_run();
  remove_tmpdir();
  g_free(db);
  g_free(tmpdir);
  return rc;
}
