/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * End to end through rigscope-cli with fake-rig on a pty: sequence
 * accounting, kill -9 mid-recording, unplug/replug, the error paths and
 * their exit codes, wrong baud, import/export. Figures go to stdout as
 * "# FIG" lines (meson keeps them in the test log).
 *
 * Environment (set by meson): RS_CLI, RS_FAKE_RIG; RS_RIG_SIM and
 * RS_RIG_SIM_FIRMWARE when meson builds the emulated board (unset: its
 * cases skip; set but not there: the test fails).
 */
#include <gio/gio.h>
#include <glib/gstdio.h>
#include <math.h>
#include <sqlite3.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "gen-capture.h"
#include "rs_csv.h"
#include "rs_json.h"
#include "rs_proto.h"

#define RS_G0_TEST 9.80665

G_DEFINE_AUTOPTR_CLEANUP_FUNC(rs_json, rs_json_free)

static const char *cli, *fake_rig, *rig_sim;
static char *tmpdir;
static int link_no;

static char *tmp(const char *name) { return g_build_filename(tmpdir, name, NULL); }

static char *new_link(void) { return g_strdup_printf("%s/rig%d", tmpdir, link_no++); }

/* ---- processes ---- */

static void drop_to_nobody(gpointer data) {
  if (setgid(65534) != 0 || setuid(65534) != 0)
    _exit(99);
}

typedef struct {
  int status; /* exit code, or -1 when killed by a signal */
  char *out, *err;
} result;

static void result_clear(result *r) {
  g_free(r->out);
  g_free(r->err);
}

static GSubprocess *spawn_env(const char *const *argv, const char *const *env, gboolean nobody) {
  g_autoptr(GSubprocessLauncher) l =
      g_subprocess_launcher_new(G_SUBPROCESS_FLAGS_STDOUT_PIPE | G_SUBPROCESS_FLAGS_STDERR_PIPE);
  for (int i = 0; env && env[i]; i += 2)
    g_subprocess_launcher_setenv(l, env[i], env[i + 1], TRUE);
  if (nobody)
    g_subprocess_launcher_set_child_setup(l, drop_to_nobody, NULL, NULL);
  g_autoptr(GError) error = NULL;
  GSubprocess *p = g_subprocess_launcher_spawnv(l, argv, &error);
  g_assert_no_error(error);
  return p;
}

static GSubprocess *spawn(const char *const *argv) { return spawn_env(argv, NULL, FALSE); }

static result finish(GSubprocess *p) {
  result r = {0};
  g_autoptr(GError) error = NULL;
  g_subprocess_communicate_utf8(p, NULL, NULL, &r.out, &r.err, &error);
  g_assert_no_error(error);
  r.status = g_subprocess_get_if_exited(p) ? g_subprocess_get_exit_status(p) : -1;
  g_object_unref(p);
  return r;
}

static result run_env(const char *const *argv, const char *const *env, gboolean nobody) {
  return finish(spawn_env(argv, env, nobody));
}

static result run(const char *const *argv) { return run_env(argv, NULL, FALSE); }

/* Record (argv, without --duration) until the rig has ended, then stop
 * the recorder as Ctrl-C does. The rig ends once the recorder has read all
 * it sent, so every frame it delivered is the recorder's however late a
 * busy machine runs either (a recorder on a fixed duration stopped before
 * a delayed rig was done: stored 456 of 459 delivered). */
static result record_past(const char *const *argv, GSubprocess *rig, result *rig_result) {
  GSubprocess *p = spawn(argv);
  *rig_result = finish(rig);
  g_subprocess_send_signal(p, SIGINT);
  return finish(p);
}

/* How long a wait for something another process does may take: far more
 * than it needs on an idle machine (a fraction of a second), so that a
 * machine busy with other builds is not read as a fault. */
#define WAIT_S 60

/* Wait until path exists (a rig's link): polled, at most WAIT_S. */
static void wait_exists(const char *path) {
  gint64 give_up = g_get_monotonic_time() + WAIT_S * G_USEC_PER_SEC;
  while (!g_file_test(path, G_FILE_TEST_EXISTS)) {
    if (g_get_monotonic_time() > give_up)
      g_error("%s did not appear in %d s", path, WAIT_S);
    g_usleep(10000);
  }
}

/* ---- reading results ---- */

static gint64 sql_int(const char *db, const char *sql) {
  sqlite3 *h = NULL;
  g_assert_cmpint(sqlite3_open_v2(db, &h, SQLITE_OPEN_READWRITE, NULL), ==, SQLITE_OK);
  sqlite3_busy_timeout(h, 5000); /* a recorder may be writing */
  sqlite3_stmt *st = NULL;
  g_assert_cmpint(sqlite3_prepare_v2(h, sql, -1, &st, NULL), ==, SQLITE_OK);
  gint64 v = sqlite3_step(st) == SQLITE_ROW ? sqlite3_column_int64(st, 0) : G_MININT64;
  sqlite3_finalize(st);
  sqlite3_close(h);
  return v;
}

/* The same, or `otherwise` when the query cannot run (a library not
 * created yet, or being created). */
static gint64 sql_int_or(const char *db, const char *sql, gint64 otherwise) {
  sqlite3 *h = NULL;
  gint64 v = otherwise;
  if (sqlite3_open_v2(db, &h, SQLITE_OPEN_READONLY, NULL) == SQLITE_OK) {
    sqlite3_stmt *st = NULL;
    if (sqlite3_prepare_v2(h, sql, -1, &st, NULL) == SQLITE_OK && sqlite3_step(st) == SQLITE_ROW)
      v = sqlite3_column_int64(st, 0);
    sqlite3_finalize(st);
  }
  sqlite3_close(h);
  return v;
}

/* Wait (polled, at most WAIT_S) until session `session` has committed
 * frames: the recorder is then past its start, holds the port and records. */
static void wait_recording(const char *db, int session) {
  g_autofree char *q = g_strdup_printf("SELECT count(*) FROM frame WHERE session = %d", session);
  gint64 give_up = g_get_monotonic_time() + WAIT_S * G_USEC_PER_SEC;
  while (sql_int_or(db, q, 0) == 0) {
    if (g_get_monotonic_time() > give_up)
      g_error("session %d of %s recorded no frame in %d s", session, db, WAIT_S);
    g_usleep(20000);
  }
}

static gboolean integrity_ok(const char *db) {
  sqlite3 *h = NULL;
  if (sqlite3_open_v2(db, &h, SQLITE_OPEN_READWRITE, NULL) != SQLITE_OK)
    return FALSE;
  sqlite3_stmt *st = NULL;
  gboolean ok = sqlite3_prepare_v2(h, "PRAGMA integrity_check", -1, &st, NULL) == SQLITE_OK &&
                sqlite3_step(st) == SQLITE_ROW &&
                !g_strcmp0((const char *)sqlite3_column_text(st, 0), "ok");
  sqlite3_finalize(st);
  sqlite3_close(h);
  return ok;
}

static rs_json *load_json(const char *path) {
  g_autofree char *text = NULL;
  gsize len = 0;
  g_assert_true(g_file_get_contents(path, &text, &len, NULL));
  rs_error e;
  rs_json *j = rs_json_parse(text, len, &e);
  if (!j)
    g_error("%s: %s", path, e.message);
  return j;
}

static rs_json *parse_json(const char *text) {
  rs_error e;
  rs_json *j = rs_json_parse(text, strlen(text), &e);
  if (!j)
    g_error("json: %s in %s", e.message, text);
  return j;
}

static double jnum(const rs_json *j, const char *key) {
  double v = NAN;
  g_assert_true(rs_json_number(rs_json_get(j, key), &v));
  return v;
}

static rs_json *info_json(const char *db, const char *session) {
  const char *argv[] = {cli, "info", session, "--json", "--db", db, NULL};
  result r = run(argv);
  g_assert_cmpint(r.status, ==, 0);
  rs_json *j = parse_json(r.out);
  result_clear(&r);
  return j;
}

/* ---- tests ---- */

/* 30 s of rig time (at 5× speed), the link model dropping every 17th
 * frame: stored = delivered exactly, lost = dropped. */
static void accounting(void) {
  g_autofree char *link = new_link(), *db = tmp("acct.db"), *stats = tmp("acct.json");
  const char *rig[] = {fake_rig, "--link",       link, "--speed",     "5",       "--duration",
                       "30",     "--drop-every", "17", "--wait-open", "--stats", stats,
                       NULL};
  GSubprocess *r = spawn(rig);
  wait_exists(link);
  const char *rec[] = {cli, "record", "--port", link, "--db", db, "--note", "accounting", NULL};
  result fr, rr = record_past(rec, r, &fr);
  g_assert_cmpint(fr.status, ==, 0);
  g_assert_cmpint(rr.status, ==, 0);
  g_autoptr(rs_json) s = NULL;
  s = load_json(stats);
  double sent = jnum(s, "sent"), dropped = jnum(s, "dropped"), delivered = jnum(s, "delivered");
  const rs_json *seqs = rs_json_get(s, "delivered_seq");
  g_assert_cmpfloat(delivered, ==, sent - dropped);
  g_assert_cmpuint(rs_json_count(seqs), ==, (size_t)delivered);
  /* every delivered frame is stored, once, and nothing else */
  gint64 stored = sql_int(db, "SELECT count(*) FROM frame WHERE session = 1");
  g_assert_cmpint(stored, ==, (gint64)delivered);
  gint64 distinct = sql_int(db, "SELECT count(DISTINCT seq) FROM frame WHERE session = 1");
  g_assert_cmpint(distinct, ==, stored);
  double seq_sum = 0;
  for (size_t i = 0; i < rs_json_count(seqs); i++) {
    double v;
    rs_json_number(rs_json_at(seqs, i), &v);
    seq_sum += v;
  }
  g_assert_cmpint(sql_int(db, "SELECT sum(seq) FROM frame WHERE session = 1"), ==, (gint64)seq_sum);
  g_autoptr(rs_json) info = info_json(db, "1");
  g_assert_cmpfloat(jnum(info, "frames"), ==, delivered);
  g_assert_cmpfloat(jnum(info, "lost_frames"), ==, dropped);
  g_assert_cmpfloat(jnum(info, "integrity_failures"), ==, 0);
  g_assert_cmpfloat(jnum(info, "duration_s"), >, 29.0);
  /* each IMU frame holds 4 blocks */
  const rs_json *per = rs_json_get(info, "frames_per_type");
  const rs_json *smp = rs_json_get(info, "samples");
  g_assert_cmpfloat(jnum(smp, "imu"), ==, 4 * jnum(per, "imu"));
  g_assert_cmpfloat(jnum(smp, "mag"), ==, 3 * jnum(per, "mag"));
  g_assert_true(integrity_ok(db));
  printf("# FIG accounting: rig time 30 s at 5x; sent %.0f, dropped by the link model %.0f, "
         "delivered %.0f, stored %" G_GINT64_FORMAT
         ", lost (counted) %.0f, integrity failures %.0f\n",
         sent, dropped, delivered, stored, jnum(info, "lost_frames"),
         jnum(info, "integrity_failures"));
  result_clear(&rr);
  result_clear(&fr);
}

/*
 * How late the scheduler runs things: a thread that wakes every 5 ms keeps
 * the longest wait it saw, so a kill on a machine too busy to run the
 * recorder at all is judged fairly (the bound is the recorder's, the delay
 * is the machine's; on an idle machine it is a few ms).
 */
typedef struct {
  gint stop;
  gint64 last_wake, worst_us;
  GMutex lock;
} lag_probe;

static gpointer lag_thread(gpointer data) {
  lag_probe *p = data;
  while (!g_atomic_int_get(&p->stop)) {
    gint64 t0 = g_get_monotonic_time();
    g_usleep(5000); /* the probe itself: how late this 5 ms sleep wakes */
    gint64 late = g_get_monotonic_time() - t0 - 5000;
    g_mutex_lock(&p->lock);
    p->worst_us = MAX(p->worst_us, late);
    g_mutex_unlock(&p->lock);
  }
  return NULL;
}

static gint64 lag_take(lag_probe *p) {
  g_mutex_lock(&p->lock);
  gint64 w = p->worst_us;
  p->worst_us = 0;
  g_mutex_unlock(&p->lock);
  return w;
}

/* kill -9 the recorder 20 times: the file stays sound and at most 250 ms
 * of data before the kill is missing (plus the scheduler's delay, which
 * is measured and printed). The recorder's last seconds are in its journal
 * beside the library until the next rigscope opens it (here `sessions`),
 * which folds them in. */
static void kill9(void) {
  lag_probe probe = {0};
  g_mutex_init(&probe.lock);
  GThread *lag = g_thread_new("lag", lag_thread, &probe);
  double worst_lag = 0;
  g_autofree char *db = tmp("kill.db");
  double worst = 0, total = 0;
  GRand *rng = g_rand_new_with_seed(42);
  for (int i = 1; i <= 20; i++) {
    g_autofree char *link = new_link();
    /* the fake rig, light on the CPU: on a busy machine the emulated board
     * at 4x fell behind and sent nothing for a while before the kill, which
     * read as data the recorder lost (the recorder is what is tested) */
    const char *rig[] = {fake_rig,     "--link", link,          "--speed", "4",
                         "--duration", "400",    "--wait-open", NULL};
    GSubprocess *r = spawn(rig);
    wait_exists(link);
    const char *rec[] = {cli, "record", "--port", link, "--db", db, NULL};
    GSubprocess *p = spawn(rec);
    /* kill at a random moment of steady recording, not during start-up
     * (on a busy machine starting can take longer than the bound) */
    wait_recording(db, i);
    lag_take(&probe);
    /* the scenario, not a wait: 0.2-0.8 s more, so the kills fall at
     * random points of the recorder's commit cycle */
    g_usleep((gulong)g_rand_int_range(rng, 200000, 800000));
    double lag_ms = (double)lag_take(&probe) * 1e-3;
    worst_lag = MAX(worst_lag, lag_ms);
    gint64 kill_at = g_get_real_time();
    g_subprocess_force_exit(p);
    result pr = finish(p);
    g_assert_cmpint(pr.status, ==, -1); /* it died of the signal */
    g_subprocess_send_signal(r, SIGTERM);
    result fr = finish(r);
    result_clear(&pr);
    result_clear(&fr);
    g_assert_true(integrity_ok(db));
    g_autofree char *journal = g_strdup_printf("%s-rec-%d", db, i);
    g_assert_true(g_file_test(journal, G_FILE_TEST_EXISTS));
    const char *ls[] = {cli, "sessions", "--db", db, NULL};
    result lr = run(ls);
    g_assert_cmpint(lr.status, ==, 0);
    result_clear(&lr);
    g_assert_false(g_file_test(journal, G_FILE_TEST_EXISTS));
    g_assert_true(integrity_ok(db));
    g_autofree char *q = g_strdup_printf(
        "SELECT s.start_us + max(f.host_us) FROM frame f JOIN session s ON s.id = f.session"
        " WHERE f.session = %d",
        i);
    gint64 last = sql_int(db, q);
    g_assert_cmpint(last, >, 0);
    double loss = (kill_at - last) * 1e-3;
    if (loss > 250.0)
      g_printerr("kill %d: %.0f ms missing, the scheduler was %.0f ms late meanwhile\n", i, loss,
                 lag_ms);
    g_assert_cmpfloat(loss, <=, 250.0 + lag_ms);
    worst = MAX(worst, loss);
    total += loss;
  }
  /* all 20 sessions are there, none with an end (they were killed) */
  g_assert_cmpint(sql_int(db, "SELECT count(*) FROM session WHERE end_us IS NULL"), ==, 20);
  const char *ls[] = {cli, "sessions", "--db", db, NULL};
  result r = run(ls);
  g_assert_cmpint(r.status, ==, 0);
  g_assert_nonnull(strstr(r.out, "interrupted"));
  result_clear(&r);
  printf(
      "# FIG kill -9 (fake-rig at 4x): 20 kills, every file passed integrity_check; data missing "
      "before the kill (newest stored frame's receive time to the kill): mean %.0f ms, worst "
      "%.0f ms (commit interval 50 ms, goal <= 250 ms); the scheduler's worst delay meanwhile "
      "%.0f ms\n",
      total / 20, worst, worst_lag);
  g_rand_free(rng);
  g_atomic_int_set(&probe.stop, 1);
  g_thread_join(lag);
  g_mutex_clear(&probe.lock);
}

/* The port goes away 10 times: each time the recorder is back within 2 s
 * of the port's return, and every frame sent while plugged is stored. */
static void unplug(void) {
  g_autofree char *link = new_link(), *db = tmp("unplug.db"), *stats = tmp("unplug.json");
  const char *rig[] = {fake_rig,  "--link",       link,   "--speed",
                       "2",       "--duration",   "13.6", "--unplug-every",
                       "0.4",     "--unplug-for", "0.2",  "--wait-open",
                       "--stats", stats,          NULL};
  GSubprocess *r = spawn(rig);
  wait_exists(link);
  /* the recorder outlasts the rig, so every frame the rig delivered is read
   * however busy the machine is */
  const char *rec[] = {cli, "record", "--port", link, "--db", db, NULL};
  result fr, rr = record_past(rec, r, &fr);
  g_assert_cmpint(rr.status, ==, 0);
  g_assert_cmpint(fr.status, ==, 0);
  g_autoptr(rs_json) s = load_json(stats);
  const rs_json *plugs = rs_json_get(s, "plugs_us");
  g_assert_cmpuint(rs_json_count(plugs), >=, 11);
  /* the reconnections, in order, against the plug times after the first */
  sqlite3 *h = NULL;
  g_assert_cmpint(sqlite3_open_v2(db, &h, SQLITE_OPEN_READONLY, NULL), ==, SQLITE_OK);
  sqlite3_stmt *st = NULL;
  sqlite3_prepare_v2(h,
                     "SELECT s.start_us + e.host_us, e.value FROM event e JOIN session s"
                     " ON s.id = e.session WHERE e.kind = 'reconnected' ORDER BY e.t_us, e.id",
                     -1, &st, NULL);
  guint n = 0;
  double worst = 0, sum = 0, gap_sum = 0;
  while (sqlite3_step(st) == SQLITE_ROW) {
    double plug;
    g_assert_true(rs_json_number(rs_json_at(plugs, n + 1), &plug));
    double back_ms = (sqlite3_column_int64(st, 0) - plug) * 1e-3;
    /* session times run on the monotonic clock from a wall-clock start: a
     * few ms either way against fake-rig's wall clock */
    g_assert_cmpfloat(back_ms, >=, -20);
    g_assert_cmpfloat(back_ms, <=, 2000);
    worst = MAX(worst, back_ms);
    sum += back_ms;
    gap_sum += sqlite3_column_double(st, 1);
    n++;
  }
  sqlite3_finalize(st);
  sqlite3_close(h);
  g_assert_cmpuint(n, >=, 10);
  g_autoptr(rs_json) info = info_json(db, "1");
  g_assert_cmpfloat(jnum(info, "gaps"), >=, 10);
  g_assert_cmpfloat(jnum(info, "frames"), ==, jnum(s, "delivered"));
  g_assert_cmpfloat(jnum(info, "lost_frames"), ==, jnum(s, "unplugged_lost"));
  g_assert_true(integrity_ok(db));
  printf("# FIG unplug: %u unplug/replug cycles (0.2 s unplugged each); reconnected after the "
         "port returned: mean %.0f ms, worst %.0f ms (goal <= 2000 ms); gaps recorded %.0f "
         "(mean length %.2f s); frames delivered %.0f = stored %.0f; lost while unplugged %.0f = "
         "counted %.0f\n",
         n, sum / n, worst, jnum(info, "gaps"), gap_sum / n, jnum(s, "delivered"),
         jnum(info, "frames"), jnum(s, "unplugged_lost"), jnum(info, "lost_frames"));
  result_clear(&rr);
  result_clear(&fr);
}

static void write_bytes(const char *path, const char *data, gsize len) {
  g_assert_true(g_file_set_contents(path, data, (gssize)len, NULL));
}

static void expect(const char *const *argv, int code, const char *needle) {
  result r = run(argv);
  if (r.status != code || (needle && !strstr(r.err, needle)))
    g_error("%s %s: exit %d (expected %d), stderr: %s", argv[1], argv[2] ? argv[2] : "", r.status,
            code, r.err);
  result_clear(&r);
}

static void errors(void) {
  g_autofree char *link = new_link(), *db = tmp("err.db");
  const char *rig[] = {fake_rig, "--link", link, "--duration", "30", NULL};
  GSubprocess *r = spawn(rig);
  wait_exists(link);
  /* busy: a second recorder on the same port */
  const char *rec1[] = {cli, "record", "--port", link, "--db", db, NULL};
  GSubprocess *first = spawn(rec1);
  wait_recording(db, 1); /* it holds the port */
  const char *rec2[] = {cli, "record", "--port", link, "--db", db, "--duration", "1", NULL};
  expect(rec2, 1, "busy");
  g_subprocess_send_signal(first, SIGINT);
  result fr = finish(first);
  g_assert_cmpint(fr.status, ==, 0); /* SIGINT is a clean stop */
  g_assert_nonnull(strstr(fr.out, "interrupted"));
  result_clear(&fr);
  g_assert_cmpint(sql_int(db, "SELECT count(*) FROM session"), ==, 1); /* no empty session */
  g_assert_cmpint(sql_int(db, "SELECT count(*) FROM session WHERE end_us IS NOT NULL"), ==, 1);

  /* no such port */
  g_autofree char *nothing = tmp("no-such-port");
  const char *rec3[] = {cli, "record", "--port", nothing, "--db", db, NULL};
  expect(rec3, 1, "plugged in");

  /* permission denied: as an unprivileged user on a port it cannot open */
  gboolean root = geteuid() == 0;
  g_autofree char *slave = g_file_read_link(link, NULL);
  if (!root)
    g_chmod(slave, 0);
  g_autofree char *nobody_db = tmp("nobody/x.db");
  const char *rec4[] = {cli, "record", "--port", link, "--db", nobody_db, "--duration", "1", NULL};
  result pr = run_env(rec4, NULL, root);
  g_assert_cmpint(pr.status, ==, 1);
  g_assert_nonnull(strstr(pr.err, "dialout"));
  g_assert_nonnull(strstr(pr.err, "usermod -aG dialout"));
  result_clear(&pr);
  if (!root)
    g_chmod(slave, 0600);

  /* disk full: the library may not grow past 60 pages */
  g_autofree char *full = tmp("full.db");
  const char *env[] = {"RIGSCOPE_DEBUG", "max-pages=60", NULL};
  g_autofree char *link2 = new_link();
  const char *rig2[] = {fake_rig,     "--link", link2,         "--speed", "20",
                        "--duration", "600",    "--wait-open", NULL};
  GSubprocess *r2 = spawn(rig2);
  wait_exists(link2);
  /* it stops by itself when the disk is full (exit 1 and the message; at
   * --duration's end it would exit 0): the duration only bounds a recorder
   * that never stops, far beyond the few seconds the library takes to fill */
  const char *rec5[] = {cli, "record", "--port", link2, "--db", full, "--duration", "240", NULL};
  result dr = run_env(rec5, env, FALSE);
  g_assert_cmpint(dr.status, ==, 1);
  g_assert_nonnull(strstr(dr.err, "disk is full"));
  g_assert_nonnull(strstr(dr.err, "kept"));
  result_clear(&dr);
  g_subprocess_send_signal(r2, SIGTERM);
  result f2 = finish(r2);
  result_clear(&f2);
  g_assert_true(integrity_ok(full));
  g_assert_cmpint(sql_int(full, "SELECT count(*) FROM frame"), >, 50);
  g_assert_cmpint(sql_int(full, "SELECT frames FROM session WHERE id = 1"), ==,
                  sql_int(full, "SELECT count(*) FROM frame"));

  /* a read-only library: recording refuses, reading works */
  g_autofree char *rodir = tmp("ro");
  g_mkdir(rodir, 0777);
  g_chmod(rodir, 0777);
  g_autofree char *ro = tmp("ro/lib.db");
  {
    g_autofree char *gen = tmp("ro-cap.bin");
    FILE *f = fopen(gen, "wb");
    gen_capture_stats st;
    gen_capture_write(f, &(gen_capture_opts){.seconds = 5, .t0_us = 1000}, &st);
    fclose(f);
    const char *imp[] = {cli, "import", gen, "--db", ro, NULL};
    expect(imp, 0, NULL);
  }
  g_chmod(ro, 0444);
  const char *rec6[] = {cli, "record", "--port", link, "--db", ro, "--duration", "1", NULL};
  result rr = run_env(rec6, NULL, root);
  g_assert_cmpint(rr.status, ==, 1);
  g_assert_nonnull(strstr(rr.err, "read-only"));
  result_clear(&rr);
  const char *ls_ro[] = {cli, "sessions", "--db", ro, NULL};
  result lr = run_env(ls_ro, NULL, root);
  g_assert_cmpint(lr.status, ==, 0);
  g_assert_nonnull(strstr(lr.out, "ro-cap.bin"));
  result_clear(&lr);

  /* damaged, foreign, newer */
  g_autofree char *garbage = tmp("garbage.db");
  char junk[4096];
  for (size_t i = 0; i < sizeof junk; i++)
    junk[i] = (char)(i * 13 + 7);
  write_bytes(garbage, junk, sizeof junk);
  const char *ls1[] = {cli, "sessions", "--db", garbage, NULL};
  expect(ls1, 1, "damaged");
  const char *rec7[] = {cli, "record", "--port", link, "--db", garbage, "--duration", "1", NULL};
  expect(rec7, 1, "damaged");
  g_autofree char *foreign = tmp("foreign.db");
  sqlite3 *h;
  sqlite3_open(foreign, &h);
  sqlite3_exec(h, "CREATE TABLE photos (path TEXT)", NULL, NULL, NULL);
  sqlite3_close(h);
  const char *ls2[] = {cli, "sessions", "--db", foreign, NULL};
  expect(ls2, 1, "another program");
  g_autofree char *newer = g_strdup(db);
  sqlite3_open(newer, &h);
  sqlite3_exec(h, "PRAGMA user_version = 7", NULL, NULL, NULL);
  sqlite3_close(h);
  const char *ls3[] = {cli, "sessions", "--db", newer, NULL};
  expect(ls3, 1, "upgrade rigscope");
  const char *info3[] = {cli, "info", "1", "--db", newer, NULL};
  expect(info3, 1, "newer rigscope");

  /* usage errors are exit 2, --help is 0 */
  const char *u1[] = {cli, "record", NULL};
  expect(u1, 2, "--port");
  const char *u2[] = {cli, "info", "--db", ro, NULL};
  expect(u2, 2, "SESSION");
  const char *u3[] = {cli, "export", "1", "--db", ro, NULL};
  expect(u3, 2, "--csv");
  const char *u4[] = {cli, "replay", "1", "--speed", "100", "--db", ro, NULL};
  expect(u4, 2, "0.1 and 50");
  const char *u5[] = {cli, "sessions", "--bogus", NULL};
  expect(u5, 2, "--help");
  const char *u6[] = {cli, "info", "first", "--db", ro, NULL};
  expect(u6, 2, "not a session");
  const char *u7[] = {cli, "info", "99", "--db", ro, NULL};
  expect(u7, 1, "no session 99");
  static const char *const cmds[] = {"ports",  "record", "sessions", "info",
                                     "replay", "export", "import",   NULL};
  for (int i = 0; cmds[i]; i++) {
    const char *hv[] = {cli, cmds[i], "--help", NULL};
    result hr = run(hv);
    g_assert_cmpint(hr.status, ==, 0);
    g_assert_nonnull(strstr(hr.out, "Usage:"));
    /* the usage line names the whole command, as it is typed */
    g_autofree char *typed = g_strdup_printf("rigscope-cli %s [OPTION", cmds[i]);
    g_assert_nonnull(strstr(hr.out, typed));
    result_clear(&hr);
  }
  g_subprocess_send_signal(r, SIGTERM);
  result rf = finish(r);
  result_clear(&rf);
  printf("# FIG errors: port busy, missing port, permission denied (dialout), disk full "
         "(max_page_count 60: stopped, %" G_GINT64_FORMAT " frames kept, integrity ok), "
         "read-only, damaged, foreign and newer-schema files: each its message, exit 1; usage "
         "errors exit 2\n",
         sql_int(full, "SELECT count(*) FROM frame"));
}

static void wrong_baud(void) {
  g_autofree char *link = new_link(), *db = tmp("baud.db");
  const char *rig[] = {fake_rig, "--link", link, "--garbage", "9600", "--duration", "30", NULL};
  GSubprocess *r = spawn(rig);
  wait_exists(link);
  const char *rec[] = {cli, "record", "--port", link, "--db", db, "--duration", "4", NULL};
  result rr = run(rec);
  g_assert_cmpint(rr.status, ==, 1);
  g_assert_nonnull(strstr(rr.err, "check the baud rate"));
  g_autoptr(rs_json) info = info_json(db, "last");
  g_assert_cmpfloat(jnum(info, "wrong_baud_events"), >=, 1);
  g_assert_cmpfloat(jnum(info, "frames"), ==, 0);
  g_assert_cmpfloat(jnum(info, "raw_bytes"), >, 1000); /* the bytes are kept anyway */
  g_subprocess_send_signal(r, SIGTERM);
  result fr = finish(r);
  result_clear(&fr);
  result_clear(&rr);
}

static size_t read_file(void *ctx, char *buf, size_t cap) { return fread(buf, 1, cap, ctx); }

/* A generated capture imports exactly; its export reads back by the
 * calib/model column names. */
static void import_export(void) {
  g_autofree char *cap = tmp("cap.bin"), *db = tmp("imp.db"), *csv = tmp("imp.csv");
  FILE *f = fopen(cap, "wb");
  gen_capture_stats st;
  /* starts 60 s before the 32-bit wrap: the clock must unwrap */
  g_assert_cmpint(
      gen_capture_write(
          f, &(gen_capture_opts){.seconds = 120, .drop_every = 23, .t0_us = UINT32_MAX - 60000000u},
          &st),
      ==, 0);
  fclose(f);
  const char *imp[] = {cli, "import", cap, "--db", db, "--note", "generated", NULL};
  result ir = run(imp);
  g_assert_cmpint(ir.status, ==, 0);
  g_assert_nonnull(strstr(ir.out, "session 1"));
  result_clear(&ir);
  g_autoptr(rs_json) info = info_json(db, "1");
  g_assert_cmpfloat(jnum(info, "frames"), ==, (double)st.written);
  g_assert_cmpfloat(jnum(info, "lost_frames"), ==, (double)st.dropped);
  g_assert_cmpfloat(jnum(info, "integrity_failures"), ==, 0);
  g_assert_cmpfloat(jnum(info, "raw_bytes"), ==, (double)st.bytes);
  g_assert_cmpfloat(jnum(info, "duration_s"), >, 119.0);
  g_assert_cmpfloat(jnum(info, "duration_s"), <, 120.1);
  const rs_json *smp = rs_json_get(info, "samples");
  g_assert_cmpfloat(jnum(smp, "imu"), ==, (double)st.imu_blocks);
  g_assert_cmpfloat(jnum(smp, "mag"), ==, (double)st.mag_samples);
  g_assert_cmpfloat(jnum(smp, "range"), ==, (double)st.range_samples);

  const char *ex[] = {cli, "export", "1",  "--csv", csv,  "--db",
                      db,  "--from", "10", "--to",  "70", NULL};
  result er = run(ex);
  g_assert_cmpint(er.status, ==, 0);
  result_clear(&er);
  FILE *in = fopen(csv, "r");
  rs_csv_column cols[] = {{"t_s"},      {"ax_m_s2"},  {"ay_m_s2"}, {"az_m_s2"}, {"gx_rad_s"},
                          {"gy_rad_s"}, {"gz_rad_s"}, {"mx_uT"},   {"my_uT"},   {"mz_uT"}};
  rs_error ce;
  rs_csv_reader *rd = rs_csv_open(read_file, in, cols, G_N_ELEMENTS(cols), &ce);
  if (!rd)
    g_error("export is not readable by name: %s", ce.message);
  double v[10];
  guint rows = 0;
  double first_t = NAN, last_t = NAN, az_sum = 0;
  int got;
  while ((got = rs_csv_next(rd, v, &ce)) == 1) {
    if (rows == 0)
      first_t = v[0];
    last_t = v[0];
    az_sum += v[3];
    /* 1.7 °/s about chip z (up) is -1.7 °/s about body z (down) */
    g_assert_cmpfloat(fabs(v[6] + 1.7 * M_PI / 180), <, 1e-6);
    rows++;
  }
  if (got < 0)
    g_error("export line %lu: %s", ce.line, ce.message);
  rs_csv_close(rd);
  fclose(in);
  /* 60 s of IMU blocks at 20 per second, less the dropped frames */
  g_assert_cmpuint(rows, >, 60 * 20 * 22 / 23 - 30);
  g_assert_cmpuint(rows, <, 60 * 20 + 1);
  g_assert_cmpfloat(first_t, >=, 10.0);
  g_assert_cmpfloat(last_t, <, 70.0);
  g_assert_cmpfloat(fabs(az_sum / rows + RS_G0_TEST), <, 0.01); /* level: -9.81 */

  /* not a capture: an error and no session left behind */
  g_autofree char *junk = tmp("junk.bin");
  write_bytes(junk, "hello, this is not a capture\n", 29);
  const char *imp2[] = {cli, "import", junk, "--db", db, NULL};
  expect(imp2, 1, "no rigscope frame");
  g_assert_cmpint(sql_int(db, "SELECT count(*) FROM session"), ==, 1);
  /* replay --fast prints every sample */
  const char *rp[] = {cli, "replay", "1", "--fast", "--kinds", "range", "--db", db, NULL};
  result pr = run(rp);
  g_assert_cmpint(pr.status, ==, 0);
  guint lines = 0;
  for (const char *p = pr.out; (p = strchr(p, '\n')); p++)
    lines++;
  g_assert_cmpuint(lines, ==, st.range_samples);
  result_clear(&pr);
}

/*
 * A rig that streamed for 4 s with nobody listening (termios kept all of
 * it queued on a pty, so a session began with the rig's stale seconds
 * arriving at once): only what arrived after the open is recorded. The
 * session's rig time then spans no more than its host time, which starts
 * at the open (1 s of slack for a machine too busy to run fake-rig; the
 * stale data alone would add 4 s).
 */
/* Start the rig (argv with "--link", link), let it stream for idle_s
 * with nobody reading (the case tested), record 2 s into db, stop the
 * rig; its result (stderr) is returned. */
static result record_after_idle(const char *const *rig, const char *link, double idle_s,
                                const char *db) {
  GSubprocess *r = spawn(rig);
  wait_exists(link);
  /* the scenario, not a wait: the rig streams with nobody reading */
  g_usleep((gulong)(idle_s * G_USEC_PER_SEC));
  const char *rec[] = {cli, "record", "--port", link, "--db", db, "--duration", "2", NULL};
  result rr = run(rec);
  g_assert_cmpint(rr.status, ==, 0);
  result_clear(&rr);
  g_subprocess_send_signal(r, SIGTERM);
  return finish(r);
}

static void fresh_on_open(void) {
  g_autofree char *link = new_link(), *db = tmp("fresh.db");
  const char *rig[] = {fake_rig, "--link", link, "--duration", "60", NULL};
  result fr = record_after_idle(rig, link, 4, db);
  result_clear(&fr);
  gint64 frames = sql_int(db, "SELECT count(*) FROM frame WHERE session = 1");
  gint64 rig_span = sql_int(db, "SELECT max(t_us) - min(t_us) FROM frame WHERE session = 1");
  gint64 host_span = sql_int(db, "SELECT max(host_us) FROM frame WHERE session = 1");
  g_assert_cmpint(frames, >, 10);
  g_assert_cmpint(rig_span, <=, host_span + G_USEC_PER_SEC);
  printf("# FIG fresh on open (fake-rig idle 4 s before the open): %" G_GINT64_FORMAT
         " frames; rig time spanned %.2f s, host time since the open %.2f s\n",
         frames, rig_span * 1e-6, host_span * 1e-6);
}

/* Processes creating one new library at once (two recorders started
 * together, imports from a script): every one of them succeeds ("table
 * session already exists" was the rule), 8 times over with 4 at once. */
static void new_library_race(void) {
  enum { ROUNDS = 8, AT_ONCE = 4 };
  char *cap[AT_ONCE];
  for (int k = 0; k < AT_ONCE; k++) {
    cap[k] = g_strdup_printf("%s/race-cap%d.bin", tmpdir, k);
    FILE *f = fopen(cap[k], "wb");
    gen_capture_stats st;
    g_assert_cmpint(
        gen_capture_write(f, &(gen_capture_opts){.seconds = 2, .t0_us = 1000u + 7u * k}, &st), ==,
        0);
    fclose(f);
  }
  guint ok = 0;
  for (int round = 0; round < ROUNDS; round++) {
    g_autofree char *db = g_strdup_printf("%s/race%d/lib.db", tmpdir, round);
    GSubprocess *p[AT_ONCE];
    for (int k = 0; k < AT_ONCE; k++) {
      const char *imp[] = {cli, "import", cap[k], "--db", db, NULL};
      p[k] = spawn(imp);
    }
    for (int k = 0; k < AT_ONCE; k++) {
      result r = finish(p[k]);
      if (r.status != 0)
        g_error("round %d, import %d: exit %d: %s", round, k, r.status, r.err);
      ok++;
      result_clear(&r);
    }
    g_assert_cmpint(sql_int(db, "SELECT count(*) FROM session"), ==, AT_ONCE);
    g_assert_true(integrity_ok(db));
  }
  for (int k = 0; k < AT_ONCE; k++)
    g_free(cap[k]);
  printf("# FIG new library race: %d rounds of %d imports at once into a library none had "
         "created: %u of %u succeeded\n",
         ROUNDS, AT_ONCE, ok, ROUNDS * AT_ONCE);
}

static gint64 file_size(const char *path) {
  GStatBuf st;
  return g_stat(path, &st) == 0 ? (gint64)st.st_size : -1;
}

/* Run a shell command line; its result. */
static result run_sh(const char *line) {
  const char *argv[] = {"/bin/sh", "-c", line, NULL};
  return run(argv);
}

/*
 * Refused imports leave the library as it was (not even created when it
 * was not there): a file of zeros, /dev/zero (at most 64 MiB read from a
 * device or pipe), the same capture again (from the file or a pipe) unless
 * --again; `delete` asks (the answer from the standard input) unless --yes,
 * and refuses a session being recorded; a text input read whole is capped
 * (calibrate mag -i /dev/zero).
 */
static void import_refusals(void) {
  g_autofree char *db = tmp("refuse.db"), *zeros = tmp("zeros.bin"), *cap = tmp("refuse.bin");
  {
    FILE *f = fopen(cap, "wb");
    gen_capture_stats st;
    g_assert_cmpint(gen_capture_write(f, &(gen_capture_opts){.seconds = 10, .t0_us = 5000}, &st),
                    ==, 0);
    fclose(f);
    f = fopen(zeros, "wb");
    static const char block[1 << 16];
    for (int i = 0; i < 320; i++) /* 20 MiB */
      fwrite(block, 1, sizeof block, f);
    fclose(f);
  }
  const char *imp_zeros[] = {cli, "import", zeros, "--db", db, NULL};
  expect(imp_zeros, 1, "Nothing was written");
  g_assert_false(g_file_test(db, G_FILE_TEST_EXISTS));
  const char *imp[] = {cli, "import", cap, "--db", db, NULL};
  expect(imp, 0, NULL);
  gint64 size = file_size(db);
  g_assert_cmpint(size, >, 0);
  expect(imp_zeros, 1, "Nothing was written");
  const char *imp_dev[] = {cli, "import", "/dev/zero", "--db", db, NULL};
  expect(imp_dev, 1, "64 MiB");
  expect(imp, 1, "as session 1");
  g_autofree char *piped =
      g_strdup_printf("cat '%s' | '%s' import /dev/stdin --db '%s'", cap, cli, db);
  result pr = run_sh(piped);
  g_assert_cmpint(pr.status, ==, 1);
  g_assert_nonnull(strstr(pr.err, "as session 1"));
  result_clear(&pr);
  g_assert_cmpint(file_size(db), ==, size);
  g_assert_cmpint(sql_int(db, "SELECT count(*) FROM session"), ==, 1);
  const char *again[] = {cli, "import", cap, "--db", db, "--again", NULL};
  expect(again, 0, NULL);
  g_assert_cmpint(sql_int(db, "SELECT count(*) FROM session"), ==, 2);

  /* delete: asks, and only y deletes */
  g_autofree char *no = g_strdup_printf("'%s' delete 2 --db '%s' < /dev/null", cli, db);
  result nr = run_sh(no);
  g_assert_cmpint(nr.status, ==, 1);
  g_assert_nonnull(strstr(nr.err, "[y/N]"));
  g_assert_nonnull(strstr(nr.err, "not deleted"));
  result_clear(&nr);
  g_autofree char *n2 = g_strdup_printf("echo n | '%s' delete 2 --db '%s'", cli, db);
  nr = run_sh(n2);
  g_assert_cmpint(nr.status, ==, 1);
  result_clear(&nr);
  g_assert_cmpint(sql_int(db, "SELECT count(*) FROM session"), ==, 2);
  g_autofree char *yes = g_strdup_printf("echo y | '%s' delete 2 --db '%s'", cli, db);
  result yr = run_sh(yes);
  g_assert_cmpint(yr.status, ==, 0);
  g_assert_nonnull(strstr(yr.out, "session 2 deleted"));
  result_clear(&yr);
  g_assert_cmpint(sql_int(db, "SELECT count(*) FROM session"), ==, 1);
  g_assert_cmpint(sql_int(db, "SELECT count(*) FROM raw_chunk WHERE session = 2"), ==, 0);
  const char *del2[] = {cli, "delete", "2", "--yes", "--db", db, NULL};
  expect(del2, 1, "no session 2");
  const char *del_usage[] = {cli, "delete", "--yes", "--db", db, NULL};
  expect(del_usage, 2, "SESSION");

  /* a session being recorded is not deleted */
  g_autofree char *link = new_link();
  const char *rig[] = {fake_rig, "--link", link, "--duration", "60", "--wait-open", NULL};
  GSubprocess *r = spawn(rig);
  wait_exists(link);
  const char *rec[] = {cli, "record", "--port", link, "--db", db, NULL};
  GSubprocess *p = spawn(rec);
  wait_recording(db, 2); /* the number freed by the deletion */
  const char *del3[] = {cli, "delete", "2", "--yes", "--db", db, NULL};
  expect(del3, 1, "being recorded");
  g_subprocess_send_signal(p, SIGINT);
  result rr = finish(p);
  g_assert_cmpint(rr.status, ==, 0);
  result_clear(&rr);
  g_subprocess_send_signal(r, SIGTERM);
  result fr = finish(r);
  result_clear(&fr);
  expect(del3, 0, NULL);
  g_assert_cmpint(sql_int(db, "SELECT count(*) FROM session"), ==, 1);
  g_autofree char *journal = g_strdup_printf("%s-rec-2", db);
  g_assert_false(g_file_test(journal, G_FILE_TEST_EXISTS));

  /* text inputs read whole: capped with a message */
  const char *cal[] = {cli, "calibrate", "mag", "-i", "/dev/zero", NULL};
  expect(cal, 1, "128 MiB");
}

/* ---- with the emulated board (rig-sim running the real firmware) ---- */

/* meson sets RS_RIG_SIM only when it builds rig-sim and the firmware
 * (main checks that what it names is there) */
static gboolean need_rig_sim(void) {
  if (rig_sim)
    return TRUE;
  g_test_skip("meson did not build rig-sim (it needs simavr and avr-gcc)");
  return FALSE;
}

static gint64 import_count(const char *file, const char *db, const char *what) {
  /* --again: the recorded bytes may be the whole capture, imported already */
  const char *imp[] = {cli, "import", file, "--db", db, "--again", NULL};
  result r = run(imp);
  if (r.status != 0)
    g_error("import %s: exit %d: %s", file, r.status, r.err);
  result_clear(&r);
  g_autofree char *q = g_strdup_printf("SELECT %s FROM session ORDER BY id DESC LIMIT 1", what);
  return sql_int(db, q);
}

/* Frames a plain decoder finds in bytes (0 for none: import refuses those). */
static guint count_frames(const guint8 *data, gsize len) {
  uint8_t buf[RS_FRAME_INNER_MAX];
  rs_decoder d;
  rs_decoder_init(&d, buf, sizeof buf);
  rs_msg m;
  guint n = 0;
  for (gsize i = 0; i < len; i++)
    n += (guint)rs_decoder_push(&d, data[i], &m);
  return n;
}

/* Where the bytes `raw` start in `cap`, or -1. */
static gssize find_bytes(const guint8 *cap, gsize caplen, const guint8 *raw, gsize len) {
  for (gsize off = 0; len && off + len <= caplen; off++)
    if (cap[off] == raw[0] && !memcmp(cap + off, raw, len))
      return (gssize)off;
  return -1;
}

/* What rig-sim and a recording of it add up to (rigsim_account). */
typedef struct {
  double sent, damaged, intact, stored, lost, integrity_failures;
  guint recorded_bytes, before_frames, tail_frames, tail_bytes;
  gssize before_bytes;
} rigsim_tally;

/*
 * A recording (session of db) of rig-sim (its --capture cap and --stats
 * stats): the recorder's raw bytes are exactly what rig-sim delivered from
 * the moment the recorder opened the port (what came before is flushed),
 * and the frames stored exactly those in them: the radio's intact frames
 * (rig-sim's own count) less those before the open and any that rig-sim
 * delivered after the recorder read its last byte (it closes the pty at
 * the end, throwing away what is unread); a frame cut by either end is
 * lost too. scratch: a library for imports.
 */
static rigsim_tally rigsim_account(const char *db, gint64 session, const char *cap,
                                   const char *stats, const char *scratch) {
  rigsim_tally t = {0};
  g_autoptr(rs_json) st = load_json(stats);
  const rs_json *down = rs_json_get(rs_json_get(st, "radio"), "down");
  t.sent = jnum(down, "frames_in");
  t.intact = jnum(down, "frames_intact");
  t.damaged = jnum(down, "frames_damaged");

  /* the bytes: the recording is a run of the capture, from the open on */
  g_autofree char *capd = NULL;
  gsize caplen = 0;
  g_assert_true(g_file_get_contents(cap, &capd, &caplen, NULL));
  sqlite3 *h = NULL;
  sqlite3_open_v2(db, &h, SQLITE_OPEN_READONLY, NULL);
  sqlite3_stmt *q = NULL;
  sqlite3_prepare_v2(h, "SELECT data FROM raw_chunk WHERE session = ?1 ORDER BY offset", -1, &q,
                     NULL);
  sqlite3_bind_int64(q, 1, session);
  GByteArray *raw = g_byte_array_new();
  while (sqlite3_step(q) == SQLITE_ROW)
    g_byte_array_append(raw, sqlite3_column_blob(q, 0), (guint)sqlite3_column_bytes(q, 0));
  sqlite3_finalize(q);
  sqlite3_close(h);
  g_assert_cmpuint(raw->len, >, 1000);
  gssize off = find_bytes((const guint8 *)capd, caplen, raw->data, raw->len);
  g_assert_cmpint(off, >=, 0);
  g_assert_cmpuint(off + raw->len + RS_FRAME_MAX, >=, caplen);
  g_autofree char *part = g_strdup_printf("%s.part", cap);
  g_assert_true(g_file_set_contents(part, (const char *)raw->data, raw->len, NULL));
  t.recorded_bytes = raw->len;
  t.tail_bytes = (guint)(caplen - off - raw->len);
  t.before_bytes = off;
  t.before_frames = count_frames((const guint8 *)capd, (gsize)off);
  t.tail_frames = count_frames((const guint8 *)capd + caplen - t.tail_bytes, t.tail_bytes);
  g_byte_array_unref(raw);

  /* the frames: the whole capture decodes to rig-sim's intact frames; the
   * recording holds those of its bytes */
  gint64 in_capture = import_count(cap, scratch, "frames");
  gint64 in_part = import_count(part, scratch, "frames");
  g_assert_cmpint(in_capture, ==, (gint64)t.intact);
  g_autofree char *id = g_strdup_printf("%" G_GINT64_FORMAT, session);
  g_autoptr(rs_json) info = info_json(db, id);
  t.stored = jnum(info, "frames");
  t.lost = jnum(info, "lost_frames");
  t.integrity_failures = jnum(info, "integrity_failures");
  if (t.stored != (double)in_part || t.stored + t.before_frames + t.tail_frames < t.intact - 2)
    g_printerr("session %" G_GINT64_FORMAT " of %s: %.0f intact, %.0f stored, %" G_GINT64_FORMAT
               " in its bytes, %u before the open (%" G_GSSIZE_FORMAT " bytes), %u after the "
               "last read (%u bytes)\n",
               session, cap, t.intact, t.stored, in_part, t.before_frames, t.before_bytes,
               t.tail_frames, t.tail_bytes);
  g_assert_cmpfloat(t.stored, ==, (double)in_part);
  g_assert_cmpfloat(t.stored + t.before_frames + t.tail_frames, >=, t.intact - 2);
  /* frames lost = the sequence numbers missing between the first and the
   * last stored frame */
  g_autofree char *sq = g_strdup_printf(
      "SELECT max(seq) - min(seq) + 1 FROM frame WHERE session = %" G_GINT64_FORMAT, session);
  g_assert_cmpfloat(t.lost, ==, (double)sql_int(db, sq) - t.stored);
  return t;
}

/* 30 s of the tumble scenario through rig-sim's radio model losing bytes,
 * every frame accounted for (rigsim_account). */
static void rigsim_accounting(void) {
  if (!need_rig_sim())
    return;
  g_autofree char *link = new_link(), *db = tmp("sim.db"), *stats = tmp("sim.json"),
                  *cap = tmp("sim-cap.bin"), *db2 = tmp("sim2.db");
  const char *sim[] = {rig_sim, "--scenario", "tumble", "--link",      link,    "--speed",
                       "6",     "--duration", "30",     "--byte-loss", "0.002", "--capture",
                       cap,     "--stats",    stats,    "--quiet",     NULL};
  GSubprocess *r = spawn(sim);
  wait_exists(link);
  const char *rec[] = {cli, "record", "--port", link, "--db", db, "--duration", "7.5", NULL};
  result rr = run(rec);
  result fr = finish(r);
  g_assert_cmpint(fr.status, ==, 0);
  g_assert_cmpint(rr.status, ==, 0);
  result_clear(&rr);
  result_clear(&fr);
  rigsim_tally t = rigsim_account(db, 1, cap, stats, db2);
  g_assert_true(integrity_ok(db));
  printf("# FIG rig-sim accounting: tumble 30 s at 6x, byte loss 0.002: firmware sent %.0f "
         "frames, the link model damaged %.0f, delivered intact %.0f; stored %.0f (= the frames "
         "in the %u recorded bytes; %u frames in the %" G_GSSIZE_FORMAT " bytes before the open, "
         "%u in the %u bytes rig-sim delivered after the recorder's last read at its exit); "
         "lost (sequence gaps) %.0f; integrity failures %.0f\n",
         t.sent, t.damaged, t.intact, t.stored, t.recorded_bytes, t.before_frames, t.before_bytes,
         t.tail_frames, t.tail_bytes, t.lost, t.integrity_failures);
}

/*
 * Two rigs, one library: two rig-sims record 60 s of rig time each (at 6x)
 * into one new library while a third process reads it all the time
 * (sessions, info, export of both sessions as they grow). Both recordings
 * end well (none stops the other: "locked by another program" was common),
 * every frame of each is accounted for, and every read succeeds.
 */
static void two_recorders(void) {
  if (!need_rig_sim())
    return;
  g_autofree char *db = tmp("two.db"), *scratch = tmp("two-scratch.db"), *csv = tmp("two.csv");
  char *link[2], *cap[2], *stats[2];
  GSubprocess *sim[2], *rec[2];
  static const char *const scenario[2] = {"tumble", "yaw-sweep"};
  for (int k = 0; k < 2; k++) {
    link[k] = new_link();
    cap[k] = g_strdup_printf("%s/two-cap%d.bin", tmpdir, k);
    stats[k] = g_strdup_printf("%s/two-stats%d.json", tmpdir, k);
    const char *argv[] = {rig_sim,   "--scenario", scenario[k],  "--link",  link[k],
                          "--speed", "6",          "--duration", "60",      "--capture",
                          cap[k],    "--stats",    stats[k],     "--quiet", NULL};
    sim[k] = spawn(argv);
  }
  for (int k = 0; k < 2; k++)
    wait_exists(link[k]);
  /* they start together, on a library neither has created yet */
  for (int k = 0; k < 2; k++) {
    const char *argv[] = {cli, "record", "--port", link[k], "--db", db, "--duration", "15", NULL};
    rec[k] = spawn(argv);
  }
  /* the reader, until both recorders are done */
  guint reads = 0, exports = 0;
  gint64 give_up = g_get_monotonic_time() + 120 * G_USEC_PER_SEC;
  for (guint i = 0;; i++) {
    gboolean done = TRUE;
    for (int k = 0; k < 2; k++)
      done &= g_subprocess_get_identifier(rec[k]) == NULL;
    if (done)
      break;
    if (g_get_monotonic_time() > give_up)
      g_error("the recorders did not end");
    if (sql_int_or(db, "SELECT count(*) FROM session WHERE frames > 0", 0) < 2) {
      g_usleep(20000); /* polled: both recording (give_up bounds it) */
      continue;
    }
    g_autofree char *id = g_strdup_printf("%u", 1 + i % 2);
    const char *ls[] = {cli, "sessions", "--db", db, NULL};
    const char *in[] = {cli, "info", id, "--db", db, NULL};
    const char *ex[] = {cli, "export", id, "--csv", csv, "--db", db, NULL};
    const char *const *argv = i % 3 == 0 ? ls : i % 3 == 1 ? in : ex;
    result r = run(argv);
    if (r.status != 0)
      g_error("%s during the recordings: exit %d: %s", argv[1], r.status, r.err);
    result_clear(&r);
    reads++;
    exports += i % 3 == 2;
  }
  for (int k = 0; k < 2; k++) {
    result rr = finish(rec[k]);
    if (rr.status != 0)
      g_error("recorder %d: exit %d: %s", k, rr.status, rr.err);
    result_clear(&rr);
    result fr = finish(sim[k]);
    g_assert_cmpint(fr.status, ==, 0);
    result_clear(&fr);
  }
  g_assert_cmpint(sql_int(db, "SELECT count(*) FROM session WHERE end_us IS NOT NULL"), ==, 2);
  g_assert_true(integrity_ok(db));
  rigsim_tally t[2];
  for (int k = 0; k < 2; k++) {
    g_autofree char *q = g_strdup_printf("SELECT id FROM session WHERE port = '%s'", link[k]);
    gint64 session = sql_int(db, q);
    g_assert_cmpint(session, >, 0);
    t[k] = rigsim_account(db, session, cap[k], stats[k], scratch);
  }
  printf("# FIG two recorders, one library: rig-sim tumble and yaw-sweep, 60 s of rig time each "
         "at 6x, recorded at once into a new library while %u reads ran (sessions, info, %u "
         "exports), every one exit 0; rig 1: %.0f frames intact, %.0f stored, %u before the "
         "open, %u after the last read; rig 2: %.0f intact, %.0f stored, %u before the open, "
         "%u after the last read; lost (sequence gaps) %.0f / %.0f\n",
         reads, exports, t[0].intact, t[0].stored, t[0].before_frames, t[0].tail_frames,
         t[1].intact, t[1].stored, t[1].before_frames, t[1].tail_frames, t[0].lost, t[1].lost);
  g_assert_cmpuint(exports, >, 0);
  for (int k = 0; k < 2; k++) {
    g_free(link[k]);
    g_free(cap[k]);
    g_free(stats[k]);
  }
}

/* rig-sim unplugs its pty 10 times: the recorder is back within 2 s of the
 * port's return each time and records the gaps. */
static void rigsim_unplug(void) {
  if (!need_rig_sim())
    return;
  g_autofree char *link = new_link(), *db = tmp("simu.db");
  const char *sim[] = {rig_sim, "--scenario", "yaw-sweep", "--link",         link, "--speed",
                       "2",     "--duration", "21.5",      "--unplug-every", "2",  "--unplug-for",
                       "0.6",   "--quiet",    NULL};
  GSubprocess *r = spawn(sim);
  wait_exists(link);
  const char *rec[] = {cli, "record", "--port", link, "--db", db, "--duration", "11.5", NULL};
  GSubprocess *p = spawn(rec);
  /* watch the port come and go from here, every 2 ms */
  GArray *backs = g_array_new(FALSE, FALSE, sizeof(gint64));
  gboolean present = TRUE;
  gint64 end = g_get_monotonic_time() + 11 * G_USEC_PER_SEC;
  while (g_get_monotonic_time() < end) {
    gboolean now = g_file_test(link, G_FILE_TEST_EXISTS);
    if (now && !present) {
      gint64 t = g_get_real_time();
      g_array_append_val(backs, t);
    }
    present = now;
    g_usleep(2000); /* the watcher's sampling interval */
  }
  result pr = finish(p);
  g_subprocess_send_signal(r, SIGTERM);
  result fr = finish(r);
  g_assert_cmpint(pr.status, ==, 0);
  result_clear(&pr);
  result_clear(&fr);
  g_assert_cmpuint(backs->len, >=, 10);
  sqlite3 *h = NULL;
  sqlite3_open_v2(db, &h, SQLITE_OPEN_READONLY, NULL);
  sqlite3_stmt *st = NULL;
  sqlite3_prepare_v2(h,
                     "SELECT s.start_us + e.host_us FROM event e JOIN session s ON s.id = e.session"
                     " WHERE e.kind = 'reconnected' ORDER BY e.t_us, e.id",
                     -1, &st, NULL);
  double worst = 0, sum = 0;
  guint n = 0;
  while (sqlite3_step(st) == SQLITE_ROW && n < backs->len) {
    double ms = (sqlite3_column_int64(st, 0) - g_array_index(backs, gint64, n)) * 1e-3;
    /* not (much) before this test saw the port: it polls, and lags when busy */
    g_assert_cmpfloat(ms, >, -200);
    g_assert_cmpfloat(ms, <=, 2000);
    worst = MAX(worst, ms);
    sum += ms;
    n++;
  }
  sqlite3_finalize(st);
  sqlite3_close(h);
  g_assert_cmpuint(n, >=, 10);
  g_autoptr(rs_json) info = info_json(db, "1");
  g_assert_cmpfloat(jnum(info, "gaps"), >=, 10);
  g_assert_cmpfloat(jnum(info, "frames"), >, 100);
  g_assert_true(integrity_ok(db));
  printf("# FIG rig-sim unplug: %u unplug/replug cycles (0.6 s of rig time unplugged at 2x); "
         "reconnected after the port reappeared: mean %.0f ms, worst %.0f ms (goal <= 2000 ms); "
         "%.0f gaps recorded, %.1f s in all; %.0f frames stored, %.0f lost in the gaps\n",
         n, sum / MAX(n, 1), worst, jnum(info, "gaps"), jnum(info, "gap_total_s"),
         jnum(info, "frames"), jnum(info, "lost_frames"));
  g_array_unref(backs);
}

/*
 * The case on the emulated board: the rig streams for long with
 * nobody reading, so the pty fills and rig-sim holds more back (as an
 * adapter's buffer would); on Record the port is opened and flushed, and
 * rig-sim drops what it held (it reports the rig time of the flush on
 * stderr). The session's first frame is then no older than that flush:
 * frames are placed on the rig's clock through a STATUS frame's uptime.
 */
static void rigsim_fresh_on_open(void) {
  if (!need_rig_sim())
    return;
  g_autofree char *link = new_link(), *db = tmp("simfresh.db");
  const char *sim[] = {rig_sim,   "--scenario", "static",     "--link", link,
                       "--speed", "20",         "--duration", "600",    NULL};
  /* nobody reads for 5 s: up to 100 s of rig time queue up */
  result fr = record_after_idle(sim, link, 5, db);
  const char *at = strstr(fr.err, "flushed its input at ");
  g_assert_nonnull(at);
  double flush_s = g_ascii_strtod(at + strlen("flushed its input at "), NULL);
  g_assert_cmpfloat(flush_s, >, 5);
  result_clear(&fr);
  /* the rig clock of session time 0: a STATUS frame's uptime less its t_us */
  gint64 base_us = sql_int(db, "SELECT uptime_ms * 1000 - t_us FROM status_frame"
                               " WHERE session = 1 ORDER BY t_us LIMIT 1");
  gint64 first_us = sql_int(db, "SELECT min(t_us) FROM frame WHERE session = 1");
  double first_s = (base_us + first_us) * 1e-6;
  /* a frame's time is when its first sample was taken, before it was sent
   * and crossed the radio: allow half a second of rig time for that */
  g_assert_cmpfloat(first_s, >=, flush_s - 0.5);
  printf("# FIG fresh on open (rig-sim at 20x, nobody reading for 5 s): the port was flushed "
         "at rig time %.3f s; the session's first frame is from %.3f s\n",
         flush_s, first_s);
}

/* The path meson gave in `env` for a part it built: NULL when unset (and
 * not required) or, with a message, when it names a file not there. */
static const char *built_part(const char *env, gboolean required) {
  const char *path = g_getenv(env);
  if (!path || !*path) {
    if (required)
      g_printerr("%s is not set: meson sets it to the part it built (run this with meson test)\n",
                 env);
    return NULL;
  }
  if (!g_file_test(path, G_FILE_TEST_EXISTS)) {
    g_printerr("%s is not there (%s), though meson built it for this test\n", path, env);
    return NULL;
  }
  return path;
}

int main(int argc, char **argv) {
  g_test_init(&argc, &argv, NULL);
  /* meson builds rigscope-cli and fake-rig with this test: without them it
   * fails; rig-sim and its firmware only when meson names them */
  cli = built_part("RS_CLI", TRUE);
  fake_rig = built_part("RS_FAKE_RIG", TRUE);
  rig_sim = built_part("RS_RIG_SIM", FALSE);
  if (!cli || !fake_rig || (rig_sim && !built_part("RS_RIG_SIM_FIRMWARE", TRUE)))
    return 1;
  tmpdir = g_dir_make_tmp("rs-e2e-XXXXXX", NULL);
  g_chmod(tmpdir, 0777); /* the permission tests run a child as nobody */
  g_test_add_func("/e2e/accounting", accounting);
  g_test_add_func("/e2e/kill9", kill9);
  g_test_add_func("/e2e/unplug", unplug);
  g_test_add_func("/e2e/errors", errors);
  g_test_add_func("/e2e/wrong-baud", wrong_baud);
  g_test_add_func("/e2e/import-export", import_export);
  g_test_add_func("/e2e/import-refusals", import_refusals);
  g_test_add_func("/e2e/fresh-on-open", fresh_on_open);
  g_test_add_func("/e2e/new-library-race", new_library_race);
  g_test_add_func("/e2e/rig-sim/accounting", rigsim_accounting);
  g_test_add_func("/e2e/rig-sim/two-recorders", two_recorders);
  g_test_add_func("/e2e/rig-sim/unplug", rigsim_unplug);
  g_test_add_func("/e2e/rig-sim/fresh-on-open", rigsim_fresh_on_open);
  int rc = g_test_run();
  g_autofree char *cmd = g_strdup_printf("rm -rf '%s'", tmpdir);
  if (system(cmd) != 0)
    g_warning("could not remove %s", tmpdir);
  return rc;
}
