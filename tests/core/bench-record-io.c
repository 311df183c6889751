/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Write amplification of a live recording: the bytes this process writes
 * (/proc/self/io: wchar, what it hands to write(); write_bytes, what it
 * sends to the disk) per byte received from the rig, recording the
 * emulated rig (rig-sim running the firmware at its default rates, in real
 * time; fake-rig when rig-sim is not built) into a library that exists
 * already. Goal: <= 30 bytes written per byte received.
 * Usage: bench-record-io [--seconds S]   (RS_RIG_SIM or RS_FAKE_RIG set)
 */
#include <gio/gio.h>
#include <glib/gstdio.h>
#include <stdio.h>
#include <string.h>

#include "rs-link.h"
#include "rs-store.h"

typedef struct {
  guint64 wchar, write_bytes;
} io_counts;

static io_counts read_io(void) {
  io_counts c = {0, 0};
  g_autofree char *text = NULL;
  if (!g_file_get_contents("/proc/self/io", &text, NULL, NULL))
    return c;
  for (char *line = strtok(text, "\n"); line; line = strtok(NULL, "\n")) {
    if (g_str_has_prefix(line, "wchar: "))
      c.wchar = g_ascii_strtoull(line + 7, NULL, 10);
    else if (g_str_has_prefix(line, "write_bytes: "))
      c.write_bytes = g_ascii_strtoull(line + 13, NULL, 10);
  }
  return c;
}

static gboolean quit(gpointer loop) {
  g_main_loop_quit(loop);
  return G_SOURCE_REMOVE;
}

int main(int argc, char **argv) {
  double seconds = 20;
  GOptionEntry entries[] = {
      {"seconds", 0, 0, G_OPTION_ARG_DOUBLE, &seconds, "Recording length (default 20)", "S"},
      {NULL}};
  g_autoptr(GOptionContext) ctx = g_option_context_new("- write amplification of recording");
  g_option_context_add_main_entries(ctx, entries, NULL);
  if (!g_option_context_parse(ctx, &argc, &argv, NULL) || seconds <= 0)
    return 2;
  /* meson always builds fake-rig with this benchmark, and names rig-sim
   * when it builds it: the rig it names must be there */
  const char *sim = g_getenv("RS_RIG_SIM"), *fake = g_getenv("RS_FAKE_RIG");
  gboolean with_sim = sim && *sim;
  const char *rig_exe = with_sim ? sim : fake;
  if (!rig_exe || !*rig_exe) {
    g_printerr("neither RS_RIG_SIM nor RS_FAKE_RIG is set: meson sets them (run this with meson "
               "test --benchmark)\n");
    return 1;
  }
  if (!g_file_test(rig_exe, G_FILE_TEST_IS_EXECUTABLE)) {
    g_printerr("%s is not there, though meson built it for this benchmark\n", rig_exe);
    return 1;
  }
  g_autofree char *dir = g_dir_make_tmp("rs-bench-io-XXXXXX", NULL);
  g_autofree char *db = g_build_filename(dir, "lib.db", NULL);
  g_autofree char *link = g_build_filename(dir, "rig", NULL);
  g_autofree char *until = g_strdup_printf("%.0f", seconds + 60);
  g_autoptr(GError) error = NULL;
  {
    g_autoptr(RsStore) s = rs_store_open(db, RS_STORE_OPEN_DEFAULT, &error);
    g_assert_no_error(error);
  }
  const char *sim_argv[] = {sim,          "--scenario", "tumble",  "--link", link,
                            "--duration", until,        "--quiet", NULL};
  const char *fake_argv[] = {fake, "--link", link, "--duration", until, NULL};
  g_autoptr(GSubprocess) rig =
      g_subprocess_newv(with_sim ? sim_argv : fake_argv, G_SUBPROCESS_FLAGS_NONE, &error);
  g_assert_no_error(error);
  gint64 give_up = g_get_monotonic_time() + 60 * G_USEC_PER_SEC;
  while (!g_file_test(link, G_FILE_TEST_EXISTS)) {
    if (g_get_monotonic_time() > give_up)
      g_error("%s made no link in 60 s", rig_exe);
    g_usleep(10000); /* polled */
  }

  io_counts before = read_io();
  g_autoptr(RsLinkSource) src = rs_link_source_new(link, 9600);
  gint64 id = 0;
  g_assert_true(rs_link_source_start_recording(src, db, "bench", &id, &error));
  g_assert_true(rs_link_source_start(src, &error));
  g_autoptr(GMainLoop) loop = g_main_loop_new(NULL, FALSE);
  g_timeout_add((guint)(seconds * 1000), quit, loop);
  g_main_loop_run(loop);
  g_assert_true(rs_link_source_stop_recording(src, &error));
  rs_link_source_stop(src);
  io_counts after = read_io();

  g_subprocess_send_signal(rig, SIGTERM);
  g_subprocess_wait(rig, NULL, NULL);
  g_autoptr(RsStore) s = rs_store_open(db, RS_STORE_OPEN_READ_ONLY, &error);
  g_assert_no_error(error);
  g_autoptr(RsSessionInfo) info = rs_store_get_session(s, id, &error);
  g_assert_no_error(error);
  double got = (double)info->raw_bytes;
  double wchar = (double)(after.wchar - before.wchar);
  double disk = (double)(after.write_bytes - before.write_bytes);
  printf("recording %s for %.0f s into an existing library: %.0f bytes received (%.0f/s), "
         "%" G_GINT64_FORMAT " frames stored\n",
         with_sim ? "rig-sim (tumble, default rates, real time)" : "fake-rig", seconds, got,
         got / seconds, info->frames);
  printf("  written (wchar):       %9.0f bytes = %5.1f per byte received (goal <= 30), "
         "%.1f MB per hour\n",
         wchar, wchar / MAX(got, 1), wchar / seconds * 3600 / 1e6);
  printf("  written (write_bytes): %9.0f bytes = %5.1f per byte received, %.1f MB per hour\n", disk,
         disk / MAX(got, 1), disk / seconds * 3600 / 1e6);
  g_autofree char *cmd = g_strdup_printf("rm -rf '%s'", dir);
  if (system(cmd) != 0)
    g_warning("could not remove %s", dir);
  return got > 0 ? 0 : 1;
}
