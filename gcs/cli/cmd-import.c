/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rigscope-cli import: a raw byte capture of the link becomes a session. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"
#include "rs-ingest.h"
#include "rs-recorder.h"
#include "rs-store.h"

typedef struct {
  RsRecorder *rec;
  gint64 newest_us;
} import_ctx;

static void on_frame(void *data, const rs_frame_event *f) {
  import_ctx *c = data;
  if (f->restart)
    rs_recorder_push_event(c->rec, RS_EVENT_RIG_RESTART, f->t_us, f->host_us, 0,
                           "the rig restarted (sequence back to 0)");
  rs_recorder_push_frame(c->rec, f);
  if (f->t_us > c->newest_us)
    c->newest_us = f->t_us;
}

int rs_cli_import(int argc, char **argv) {
  g_autofree char *db = NULL, *note = NULL, *axes = NULL;
  gint baud = 0;
  GOptionEntry entries[] = {
      {"db", 0, 0, G_OPTION_ARG_FILENAME, &db,
       "Library file (default $RIGSCOPE_DB, else $XDG_DATA_HOME/rigscope/rigscope.db)", "F"},
      {"note", 'n', 0, G_OPTION_ARG_STRING, &note, "Notes stored with the session", "TEXT"},
      {"baud", 'b', 0, G_OPTION_ARG_INT, &baud, "Baud rate it was captured at (recorded only)",
       "B"},
      {"axes", 0, 0, G_OPTION_ARG_STRING, &axes, "Chip to body axis mapping (default x,-y,-z)",
       "MAP"},
      {NULL}};
  gboolean ok = rs_cli_parse_options(
      &argc, &argv, "CAPTURE.bin - import a raw byte capture as a session", entries,
      "CAPTURE.bin holds the bytes as they came off the link (e.g. rig-sim --capture,\n"
      "or 'cat /dev/ttyUSB0 > capture.bin' at the right baud). They are decoded as\n"
      "a live link would be and stored with the raw bytes. There is no host clock in\n"
      "a capture: host times equal rig times, and the session starts at the file's\n"
      "modification time.");
  if (!ok)
    return RS_EXIT_USAGE;
  if (!rs_cli_check_db(db))
    return RS_EXIT_USAGE;
  if (argc != 2) {
    rs_cli_error("import needs one CAPTURE file (see 'rigscope-cli import --help')");
    return RS_EXIT_USAGE;
  }
  if (baud < 0) {
    rs_cli_error("--baud must be positive");
    return RS_EXIT_USAGE;
  }
  const char *file = argv[1];
  if (g_file_test(file, G_FILE_TEST_IS_DIR)) {
    /* fopen opens a folder, and reading it fails later without a reason */
    rs_cli_error("%s is a folder: give a capture file in it (the bytes of the link, e.g. from "
                 "rig-sim --capture F)", file);
    return RS_EXIT_RUNTIME;
  }
  FILE *in = fopen(file, "rb");
  if (!in) {
    rs_cli_error("cannot read %s: %s", file, g_strerror(errno));
    return RS_EXIT_RUNTIME;
  }
  struct stat sb;
  gint64 start_us = fstat(fileno(in), &sb) == 0 ? (gint64)sb.st_mtime * G_USEC_PER_SEC : 0;
  gint64 size = fstat(fileno(in), &sb) == 0 ? (gint64)sb.st_size : 0;
  g_autoptr(GError) error = NULL;
  g_autofree char *path = rs_store_resolve_path(db);
  g_autofree char *base = g_path_get_basename(file);
  RsSessionParams p = {.origin = "import", .port = base, .baud = (guint)baud, .notes = note,
                       .axes = axes, .start_us = start_us};
  RsRecorder *rec = rs_recorder_new_sync(path, &p, &error);
  if (!rec) {
    fclose(in);
    rs_cli_error("%s", error->message);
    return error->code == RS_STORE_ERROR_INVALID ? RS_EXIT_USAGE : RS_EXIT_RUNTIME;
  }
  gint64 session = rs_recorder_get_session(rec);
  rs_ingest ing;
  rs_ingest_init(&ing);
  import_ctx c = {.rec = rec};
  gboolean progress = isatty(STDERR_FILENO) && size > 4 * 1024 * 1024;
  gint64 done = 0, last_progress = 0;
  guint8 buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, in)) > 0 && !rs_recorder_failed(rec, NULL)) {
    rs_recorder_push_raw(rec, buf, n, rs_clock_now(&ing.clock, 0));
    rs_ingest_feed(&ing, buf, n, -1, on_frame, &c);
    done += (gint64)n;
    if (progress && g_get_monotonic_time() - last_progress > 250000) {
      last_progress = g_get_monotonic_time();
      fprintf(stderr, "\rimporting: %5.1f %%", 100.0 * (double)done / (double)size);
    }
  }
  if (progress)
    fputs("\r\033[K", stderr);
  gboolean read_err = ferror(in);
  fclose(in);
  rs_decoder_settle(&ing.dec); /* the capture ended: no STATUS is coming */
  rs_recorder_push_counters(rec, &ing.dec.c, c.newest_us, NAN);
  gboolean fine = rs_recorder_finish(rec, &error);
  const rs_counters *k = &ing.dec.c;
  if (!fine) {
    rs_cli_error("%s", error->message);
    rs_cli_error("import stopped; what was written is kept in session %" G_GINT64_FORMAT, session);
    return RS_EXIT_RUNTIME;
  }
  if (read_err || k->frames_ok == 0) {
    /* nothing worth keeping: leave no empty session behind */
    g_autoptr(RsStore) store = rs_store_open(path, RS_STORE_OPEN_NO_CREATE, NULL);
    if (store)
      rs_store_delete_session(store, session, NULL);
    if (read_err)
      rs_cli_error("reading %s failed", file);
    else
      rs_cli_error("no rigscope frame in %s (%" G_GUINT32_FORMAT " bytes): is it a raw capture "
                   "of the rig's link, taken at the right baud?",
                   file, k->bytes_in);
    return RS_EXIT_RUNTIME;
  }
  printf("session %" G_GINT64_FORMAT ": imported %s, %" G_GUINT32_FORMAT " frames, %"
         G_GUINT32_FORMAT " lost, %" G_GUINT32_FORMAT " integrity failures, %.1f s of rig time\n",
         session, file, k->frames_ok, k->lost_frames, k->integrity_failures,
         c.newest_us * 1e-6);
  return RS_EXIT_OK;
}
