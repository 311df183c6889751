/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Opening ports: what each wrong path is told, and a pty that works. */
#define _GNU_SOURCE
#include <fcntl.h>
#include <glib/gstdio.h>
#include <poll.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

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
  g_test_add_func("/serial/pty-flushed-on-open", pty_flushed_on_open);
  int rc = g_test_run();
  g_autofree char *file = g_build_filename(tmpdir, "capture.bin", NULL);
  g_unlink(file);
  g_rmdir(tmpdir);
  g_free(tmpdir);
  return rc;
}
