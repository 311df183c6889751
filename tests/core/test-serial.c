/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Opening ports: what each wrong path is told, and a pty that works; the
 * link's read pace over a pty fed a byte at a time. */
#define _GNU_SOURCE
#include <fcntl.h>
#include <glib/gstdio.h>
#include <poll.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <math.h>

#include "gen-capture.h"
#include "rs-link.h"
#include "rs-serial.h"

static char *tmpdir;

/* rs_serial_open fails with code and a message containing want */
static void refused(const char *path, guint baud, int code, const char *want) {
  g_autoptr(GError) error = NULL;
  RsSerial *s = rs_serial_open(path, baud, &error);
  g_assert_null(s);
  g_assert_error(error, RS_SERIAL_ERROR, code);
  g_test_message("%s: %s", path, error->message);
  g_assert_nonnull(strstr(error->message, want));
  if (code != RS_SERIAL_ERROR_BAUD) /* the baud is the problem, whatever the port */
    g_assert_nonnull(strstr(error->message, path));
}

static void not_a_port(void) {
  g_autofree char *file = g_build_filename(tmpdir, "capture.bin", NULL);
  g_assert_true(g_file_set_contents(file, "abc", 3, NULL));
  refused(file, 9600, RS_SERIAL_ERROR_NOT_SERIAL,
          "is not a serial port: pass the device, e.g. /dev/ttyUSB0, or a pty");
  refused(tmpdir, 9600, RS_SERIAL_ERROR_NOT_SERIAL, "is not a serial port");
  /* a character device that is no terminal */
  refused("/dev/null", 9600, RS_SERIAL_ERROR_NOT_SERIAL, "is not a serial port");
}

static void nothing_there(void) {
  g_autofree char *gone = g_build_filename(tmpdir, "ttyUSB9", NULL);
  refused(gone, 9600, RS_SERIAL_ERROR_NOT_FOUND, "plugged in");
  g_autoptr(GError) error = NULL;
  g_assert_null(rs_serial_describe(gone, &error));
  g_assert_error(error, RS_SERIAL_ERROR, RS_SERIAL_ERROR_NOT_FOUND);
}

static void a_pty(void) {
  int master = posix_openpt(O_RDWR | O_NOCTTY);
  g_assert_cmpint(master, >=, 0);
  g_assert_cmpint(grantpt(master), ==, 0);
  g_assert_cmpint(unlockpt(master), ==, 0);
  const char *slave = ptsname(master);
  g_assert_nonnull(slave);
  g_autofree char *path = g_strdup(slave);
  g_assert_true(rs_serial_is_pty(path));
  refused(path, 12345, RS_SERIAL_ERROR_BAUD, "9600");
  g_autoptr(GError) error = NULL;
  RsSerial *s = rs_serial_open(path, 9600, &error);
  g_assert_no_error(error);
  g_assert_nonnull(s);
  refused(path, 9600, RS_SERIAL_ERROR_BUSY, "busy"); /* ours already */
  g_assert_cmpint(write(master, "xy", 2), ==, 2);
  guint8 buf[8];
  gssize n = 0;
  for (int i = 0; i < 100 && n == 0; i++) {
    n = rs_serial_read(s, buf, sizeof buf, &error);
    if (n == 0)
      g_usleep(10000);
  }
  g_assert_no_error(error);
  g_assert_cmpint(n, ==, 2);
  rs_serial_close(s);
  close(master);
}

typedef struct {
  int master;
  guint8 *bytes;
  gsize len;
} Feed;

/* the rig's bytes one write each, as fast as the pty takes them (a pty
 * at 9600 bps: the same wake-up per byte, slower) */
static gpointer feed_bytes(gpointer data) {
  Feed *f = data;
  for (gsize i = 0; i < f->len; i++)
    if (write(f->master, f->bytes + i, 1) != 1)
      break;
  return NULL;
}

typedef struct {
  guint samples;
  GHashTable *host_times; /* distinct receive times (µs) */
} Got;

static void on_samples(RsSource *src, const rs_sample *s, guint n, gpointer data) {
  Got *g = data;
  g->samples += n;
  for (guint i = 0; i < n; i++)
    g_hash_table_add(g->host_times, GINT_TO_POINTER((gint)llround(s[i].host_t * 1e6)));
}

/* With a read pace of 20 ms the link reads the port in bursts: every
 * frame arrives, received at no more distinct times than 20 ms slots
 * (read as they come, the hundreds of frames would have about as many). */
static void link_read_pace(void) {
  int master = posix_openpt(O_RDWR | O_NOCTTY);
  g_assert_cmpint(master, >=, 0);
  g_assert_cmpint(grantpt(master), ==, 0);
  g_assert_cmpint(unlockpt(master), ==, 0);
  g_autofree char *path = g_strdup(ptsname(master));
  Feed f = {.master = master};
  FILE *mem = open_memstream((char **)&f.bytes, &f.len);
  gen_capture_stats st;
  g_assert_cmpint(gen_capture_write(mem, &(gen_capture_opts){.seconds = 30}, &st), ==, 0);
  fclose(mem);
  g_autoptr(RsLinkSource) link = rs_link_source_new(path, 9600);
  rs_link_source_set_read_pace(link, 20);
  Got got = {.host_times = g_hash_table_new(NULL, NULL)};
  g_signal_connect(link, "samples", G_CALLBACK(on_samples), &got);
  g_autoptr(GError) error = NULL;
  g_assert_true(rs_link_source_start(link, &error));
  gint64 t0 = g_get_monotonic_time();
  GThread *th = g_thread_new("feed", feed_bytes, &f);
  g_thread_join(th);
  double fed_s = (g_get_monotonic_time() - t0) * 1e-6;
  guint64 want = st.imu_blocks + st.mag_samples + st.range_samples + st.status_frames;
  gint64 end = g_get_monotonic_time() + 3 * G_USEC_PER_SEC;
  while (got.samples < want && g_get_monotonic_time() < end)
    g_main_context_iteration(NULL, FALSE), g_usleep(1000);
  /* the last bytes are read after the feeder is done */
  double all_s = (g_get_monotonic_time() - t0) * 1e-6;
  rs_link_source_stop(link);
  guint times = g_hash_table_size(got.host_times);
  g_test_message("%" G_GSIZE_FORMAT " bytes fed in %.2f s, a byte at a time, all read in %.2f s: "
                 "%u samples of %" G_GUINT64_FORMAT ", received at %u distinct times (20 ms "
                 "pace: %.0f slots)",
                 f.len, fed_s, all_s, got.samples, want, times, all_s / 0.02);
  g_assert_cmpuint(got.samples, >=, want);
  g_assert_cmpuint(times, <=, (guint)(all_s / 0.02) + 2);
  g_hash_table_unref(got.host_times);
  free(f.bytes);
  close(master);
}

/* Read what arrives within 200 ms of quiet (as the link does: poll, then
 * read; a read with nothing there answers 0, end of file). */
static GString *read_all(RsSerial *s) {
  GString *got = g_string_new(NULL);
  struct pollfd p = {.fd = rs_serial_fd(s), .events = POLLIN};
  while (poll(&p, 1, 200) > 0 && (p.revents & POLLIN)) {
    g_autoptr(GError) error = NULL;
    char buf[256];
    gssize n = rs_serial_read(s, (guint8 *)buf, sizeof buf, &error);
    g_assert_no_error(error);
    g_string_append_len(got, buf, n);
  }
  return got;
}

/* What an emulator wrote before the port was opened is not read (termios
 * keeps it on a pty); a reopen (reconnection) keeps what came meanwhile. */
static void pty_flushed_on_open(void) {
  int master = posix_openpt(O_RDWR | O_NOCTTY);
  g_assert_cmpint(master, >=, 0);
  g_assert_cmpint(grantpt(master), ==, 0);
  g_assert_cmpint(unlockpt(master), ==, 0);
  g_autofree char *path = g_strdup(ptsname(master));
  /* raw, as emulators set it (a cooked line discipline would hold the
   * bytes back until a newline) */
  int keep = open(path, O_RDWR | O_NOCTTY);
  g_assert_cmpint(keep, >=, 0);
  struct termios t;
  tcgetattr(keep, &t);
  cfmakeraw(&t);
  tcsetattr(keep, TCSANOW, &t);
  g_assert_cmpint(write(master, "stale", 5), ==, 5);
  g_autoptr(GError) error = NULL;
  RsSerial *s = rs_serial_open(path, 9600, &error);
  g_assert_no_error(error);
  g_assert_cmpint(write(master, "fresh", 5), ==, 5);
  g_autoptr(GString) got = read_all(s);
  g_assert_cmpstr(got->str, ==, "fresh");
  rs_serial_close(s);

  g_assert_cmpint(write(master, "meanwhile", 9), ==, 9);
  s = rs_serial_reopen(path, 9600, &error);
  g_assert_no_error(error);
  g_autoptr(GString) kept = read_all(s);
  g_assert_cmpstr(kept->str, ==, "meanwhile");
  rs_serial_close(s);
  close(keep);
  close(master);
}

int main(int argc, char **argv) {
  g_test_init(&argc, &argv, NULL);
  tmpdir = g_dir_make_tmp("rs-serial-XXXXXX", NULL);
  g_test_add_func("/serial/not-a-port", not_a_port);
  g_test_add_func("/serial/nothing-there", nothing_there);
  g_test_add_func("/serial/pty", a_pty);
  g_test_add_func("/serial/link-read-pace", link_read_pace);
  g_test_add_func("/serial/pty-flushed-on-open", pty_flushed_on_open);
  int rc = g_test_run();
  g_autofree char *file = g_build_filename(tmpdir, "capture.bin", NULL);
  g_unlink(file);
  g_rmdir(tmpdir);
  g_free(tmpdir);
  return rc;
}
