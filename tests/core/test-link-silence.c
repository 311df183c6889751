/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A silent link is not a wrong baud: a rig that stops (SIGSTOP, a brown
 * out) and comes back with a moment of noise is reported as silent, never
 * as "check the baud rate"; bytes that never make a frame for 3 s still
 * are. The rig is this test, on a pty, writing a generated capture. */
#define _GNU_SOURCE /* posix_openpt, open_memstream */
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "../core/gen-capture.h"
#include "rs-link.h"

typedef struct {
  gboolean wrong_baud, silent;
} seen;

static void on_error(GObject *obj, GParamSpec *ps, gpointer data) {
  seen *s = data;
  const GError *e = rs_source_get_error(RS_SOURCE(obj));
  if (!e || e->domain != RS_LINK_ERROR)
    return;
  g_test_message("link: %s", e->message);
  s->wrong_baud |= e->code == RS_LINK_ERROR_WRONG_BAUD;
  s->silent |= e->code == RS_LINK_ERROR_SILENT;
}

/* Run the main loop for ms (the link's errors arrive through it). */
static void spin(guint ms) {
  gint64 end = g_get_monotonic_time() + (gint64)ms * 1000;
  while (g_get_monotonic_time() < end)
    g_main_context_iteration(NULL, FALSE), g_usleep(2000);
}

static void write_all(int fd, const guint8 *p, size_t n) {
  while (n > 0) {
    ssize_t w = write(fd, p, n);
    g_assert_cmpint(w, >, 0);
    p += w;
    n -= (size_t)w;
  }
}

/* frames for a while, at about the link's pace */
static void send_frames(int fd, const guint8 *cap, size_t *off, size_t len, guint ms) {
  for (guint t = 0; t < ms && *off < len; t += 50) {
    size_t n = MIN(len - *off, 48); /* 9600 baud: ~48 bytes per 50 ms */
    write_all(fd, cap + *off, n);
    *off += n;
    spin(50);
  }
}

static int open_rig(char **slave) {
  int m = posix_openpt(O_RDWR | O_NOCTTY);
  g_assert_cmpint(m, >=, 0);
  g_assert_cmpint(grantpt(m), ==, 0);
  g_assert_cmpint(unlockpt(m), ==, 0);
  *slave = g_strdup(ptsname(m));
  return m;
}

static guint8 *capture(size_t *len) {
  char *buf = NULL;
  FILE *f = open_memstream(&buf, len);
  gen_capture_stats st;
  g_assert_cmpint(gen_capture_write(f, &(gen_capture_opts){.seconds = 30, .t0_us = 1000}, &st), ==,
                  0);
  fclose(f);
  return (guint8 *)buf;
}

static void stopped_then_noise(void) {
  g_autofree char *slave = NULL;
  int m = open_rig(&slave);
  size_t len, off = 0;
  guint8 *cap = capture(&len);
  g_autoptr(RsLinkSource) link = rs_link_source_new(slave, 9600);
  seen s = {0};
  g_signal_connect(link, "notify::error", G_CALLBACK(on_error), &s);
  g_autoptr(GError) error = NULL;
  g_assert_true(rs_link_source_start(link, &error));
  send_frames(m, cap, &off, len, 1500);
  RsLinkHealth h;
  rs_source_get_health(RS_SOURCE(link), &h);
  g_assert_cmpuint(h.frames_ok, >, 10);
  /* stopped mid-frame for 6 s: silent, and said so */
  write_all(m, cap + off, 7);
  off += 7;
  spin(6000);
  g_assert_true(s.silent);
  /* back with a moment of noise, then frames again */
  guint8 noise[96];
  for (size_t i = 0; i < sizeof noise; i++)
    noise[i] = (guint8)(i * 37 + 11);
  write_all(m, noise, sizeof noise);
  spin(600);
  send_frames(m, cap, &off, len, 1500);
  rs_source_get_health(RS_SOURCE(link), &h);
  g_test_message("frames %" G_GUINT64_FORMAT ", wrong baud %d", h.frames_ok, h.wrong_baud);
  g_assert_false(s.wrong_baud); /* it said "check the baud rate" */
  g_assert_false(h.wrong_baud);
  rs_link_source_stop(link);
  free(cap);
  close(m);
}

static void noise_for_good(void) {
  g_autofree char *slave = NULL;
  int m = open_rig(&slave);
  size_t len, off = 0;
  guint8 *cap = capture(&len);
  g_autoptr(RsLinkSource) link = rs_link_source_new(slave, 9600);
  seen s = {0};
  g_signal_connect(link, "notify::error", G_CALLBACK(on_error), &s);
  g_autoptr(GError) error = NULL;
  g_assert_true(rs_link_source_start(link, &error));
  send_frames(m, cap, &off, len, 1000);
  /* then only bytes that make no frame, as at the wrong baud, for 5 s */
  guint8 noise[48];
  for (int k = 0; k < 100 && !s.wrong_baud; k++) {
    for (size_t i = 0; i < sizeof noise; i++)
      noise[i] = (guint8)((k * 48 + i) * 37 + 11);
    write_all(m, noise, sizeof noise);
    spin(50);
  }
  g_assert_true(s.wrong_baud);
  rs_link_source_stop(link);
  free(cap);
  close(m);
}

int main(int argc, char **argv) {
  g_test_init(&argc, &argv, NULL);
  g_test_add_func("/link/silence/stopped-then-noise", stopped_then_noise);
  g_test_add_func("/link/silence/noise-is-wrong-baud", noise_for_good);
  return g_test_run();
}
