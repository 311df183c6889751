/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rigscope-cli import: a raw byte capture of the link becomes a session.
 * Nothing is written until the capture is known to hold a frame and not to
 * be in the library already: a refused import leaves the library as it was.
 */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"
#include "rs-ingest.h"
#include "rs-recorder.h"
#include "rs-store.h"

/* What is read from a pipe or a device (not a file, whose size is known):
 * about 19 hours of the link at 9600 baud. */
#define STREAM_MAX (64u << 20)

/* The capture: a regular file read as it goes, or what a pipe or device
 * gave, held in memory. */
typedef struct {
  const char *name;
  FILE *file;      /* a regular file, else NULL */
  GByteArray *mem; /* the bytes of a pipe or device */
  gsize at;        /* read position in mem */
  gint64 size;
  gint64 mtime_us;
} capture;

static size_t capture_read(capture *c, guint8 *buf, size_t cap) {
  if (c->file)
    return fread(buf, 1, cap, c->file);
  size_t n = MIN(cap, c->mem->len - c->at);
  memcpy(buf, c->mem->data + c->at, n);
  c->at += n;
  return n;
}

static gboolean capture_rewind(capture *c) {
  c->at = 0;
  return !c->file || fseek(c->file, 0, SEEK_SET) == 0;
}

static gboolean capture_failed(capture *c) { return c->file && ferror(c->file); }

static void capture_close(capture *c) {
  if (c->file)
    fclose(c->file);
  if (c->mem)
    g_byte_array_unref(c->mem);
}

/* Open the capture; FALSE after saying why. */
static gboolean capture_open(capture *c, const char *name) {
  memset(c, 0, sizeof *c);
  c->name = name;
  int fd = open(name, O_RDONLY | O_CLOEXEC);
  struct stat sb;
  if (fd < 0 || fstat(fd, &sb) != 0) {
    rs_cli_error("cannot read %s: %s", name, g_strerror(errno));
    if (fd >= 0)
      close(fd);
    return FALSE;
  }
  if (S_ISDIR(sb.st_mode)) {
    /* fopen opens a folder, and reading it fails later without a reason */
    rs_cli_error("%s is a folder: give a capture file in it (the bytes of the link, e.g. from "
                 "rig-sim --capture F)",
                 name);
    close(fd);
    return FALSE;
  }
  c->mtime_us = (gint64)sb.st_mtime * G_USEC_PER_SEC;
  if (S_ISREG(sb.st_mode)) {
    c->file = fdopen(fd, "rb");
    c->size = (gint64)sb.st_size;
    if (!c->file) {
      rs_cli_error("cannot read %s: %s", name, g_strerror(errno));
      close(fd);
    }
    return c->file != NULL;
  }
  /* a pipe or a device: no size to go by, and no end for some (/dev/zero) */
  c->mem = g_byte_array_new();
  guint8 buf[65536];
  ssize_t n;
  while ((n = read(fd, buf, sizeof buf)) > 0 || (n < 0 && errno == EINTR)) {
    if (n > 0)
      g_byte_array_append(c->mem, buf, (guint)n);
    if (c->mem->len > STREAM_MAX) {
      rs_cli_error("%s gives more than %u MiB, the most import reads from a pipe or a "
                   "device: save the capture to a file and import that; nothing was written",
                   name, STREAM_MAX >> 20);
      close(fd);
      return FALSE;
    }
  }
  int e = errno;
  close(fd);
  if (n < 0) {
    rs_cli_error("reading %s failed: %s", name, g_strerror(e));
    return FALSE;
  }
  c->size = c->mem->len;
  c->mtime_us = g_get_real_time();
  return TRUE;
}

/* ---- before writing anything ---- */

static void count_frame(void *data, const rs_frame_event *f) { ++*(guint *)data; }

/* Read the capture once: whether it holds a frame, and its SHA-256 (hex,
 * g_free it). NULL after saying why it cannot be read. */
static char *capture_survey(capture *c, gboolean *has_frame) {
  rs_ingest in;
  rs_ingest_init(&in);
  g_autoptr(GChecksum) sum = g_checksum_new(G_CHECKSUM_SHA256);
  guint frames = 0;
  guint8 buf[65536];
  size_t n;
  while ((n = capture_read(c, buf, sizeof buf)) > 0) {
    g_checksum_update(sum, buf, (gssize)n);
    if (!frames)
      rs_ingest_feed(&in, buf, n, -1, count_frame, &frames);
  }
  if (capture_failed(c) || !capture_rewind(c)) {
    rs_cli_error("reading %s failed", c->name);
    return NULL;
  }
  *has_frame = frames > 0;
  return g_strdup(g_checksum_get_string(sum));
}

/* The session already holding these bytes, 0 when none (or no library);
 * -1 after saying why the library cannot be read. */
static gint64 already_imported(const char *path, const capture *c, const char *sha256) {
  if (!g_file_test(path, G_FILE_TEST_EXISTS))
    return 0;
  g_autoptr(GError) error = NULL;
  /* read-write: a library another process is creating just now is made
   * (or waited for), not taken for an empty file */
  g_autoptr(RsStore) store = rs_store_open(path, RS_STORE_OPEN_NO_CREATE, &error);
  gint64 id = store ? rs_store_find_import(store, c->size, sha256, &error) : 0;
  if (error) {
    rs_cli_error("%s", error->message);
    return -1;
  }
  return id;
}

/* ---- the import ---- */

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
  gboolean again = FALSE;
  GOptionEntry entries[] = {
      {"db", 0, 0, G_OPTION_ARG_FILENAME, &db,
       "Library file (default $RIGSCOPE_DB, else $XDG_DATA_HOME/rigscope/rigscope.db)", "F"},
      {"note", 'n', 0, G_OPTION_ARG_STRING, &note, "Notes stored with the session", "TEXT"},
      {"baud", 'b', 0, G_OPTION_ARG_INT, &baud, "Baud rate it was captured at (recorded only)",
       "B"},
      {"axes", 0, 0, G_OPTION_ARG_STRING, &axes, "Chip to body axis mapping (default x,-y,-z)",
       "MAP"},
      {"again", 0, 0, G_OPTION_ARG_NONE, &again,
       "Import it even when the library holds the same capture already", NULL},
      {NULL}};
  gboolean ok = rs_cli_parse_options(
      &argc, &argv, "CAPTURE.bin - import a raw byte capture as a session", entries,
      "CAPTURE.bin holds the bytes as they came off the link (e.g. rig-sim --capture,\n"
      "or 'cat /dev/ttyUSB0 > capture.bin' at the right baud). They are decoded as\n"
      "a live link would be and stored with the raw bytes. There is no host clock in\n"
      "a capture: host times equal rig times, and the session starts at the file's\n"
      "modification time. A capture without a frame, or one the library holds\n"
      "already (the same bytes), is refused and nothing is written; from a pipe or a\n"
      "device at most 64 MiB are read.");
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
  capture cap;
  if (!capture_open(&cap, file)) {
    capture_close(&cap);
    return RS_EXIT_RUNTIME;
  }
  g_autofree char *path = rs_store_resolve_path(db);
  gboolean has_frame = FALSE;
  g_autofree char *sha256 = capture_survey(&cap, &has_frame);
  if (!sha256) {
    capture_close(&cap);
    return RS_EXIT_RUNTIME;
  }
  if (!has_frame) {
    rs_cli_error("no rigscope frame in %s (%" G_GINT64_FORMAT " bytes): is it a raw capture of "
                 "the rig's link, taken at the right baud? Nothing was written",
                 file, cap.size);
    capture_close(&cap);
    return RS_EXIT_RUNTIME;
  }
  gint64 earlier = again ? 0 : already_imported(path, &cap, sha256);
  if (earlier != 0) {
    if (earlier > 0)
      rs_cli_error("%s is in the library already, as session %" G_GINT64_FORMAT " (the same "
                   "%" G_GINT64_FORMAT " bytes, SHA-256 %.16s...): nothing was written; "
                   "import it once more with --again",
                   file, earlier, cap.size, sha256);
    capture_close(&cap);
    return RS_EXIT_RUNTIME;
  }

  g_autoptr(GError) error = NULL;
  g_autofree char *base = g_path_get_basename(file);
  RsSessionParams p = {.origin = "import",
                       .port = base,
                       .baud = (guint)baud,
                       .notes = note,
                       .axes = axes,
                       .start_us = cap.mtime_us};
  RsRecorder *rec = rs_recorder_new_sync(path, &p, &error);
  if (!rec) {
    capture_close(&cap);
    rs_cli_error("%s", error->message);
    return error->code == RS_STORE_ERROR_INVALID ? RS_EXIT_USAGE : RS_EXIT_RUNTIME;
  }
  gint64 session = rs_recorder_get_session(rec);
  rs_ingest ing;
  rs_ingest_init(&ing);
  import_ctx c = {.rec = rec};
  gboolean progress = isatty(STDERR_FILENO) && cap.size > 4 * 1024 * 1024;
  gint64 done = 0, last_progress = 0;
  guint8 buf[4096];
  size_t n;
  while ((n = capture_read(&cap, buf, sizeof buf)) > 0 && !rs_recorder_failed(rec, NULL)) {
    rs_recorder_push_raw(rec, buf, n, rs_clock_now(&ing.clock, 0));
    rs_ingest_feed(&ing, buf, n, -1, on_frame, &c);
    done += (gint64)n;
    if (progress && g_get_monotonic_time() - last_progress > 250000) {
      last_progress = g_get_monotonic_time();
      fprintf(stderr, "\rimporting: %5.1f %%", 100.0 * (double)done / (double)cap.size);
    }
  }
  if (progress)
    fputs("\r\033[K", stderr);
  gboolean read_err = capture_failed(&cap);
  capture_close(&cap);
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
    /* the file changed under us: leave no half or empty session behind */
    g_autoptr(RsStore) store = rs_store_open(path, RS_STORE_OPEN_NO_CREATE, NULL);
    if (store)
      rs_store_delete_session(store, session, NULL);
    rs_cli_error(read_err ? "reading %s failed" : "no rigscope frame in %s any more", file);
    return RS_EXIT_RUNTIME;
  }
  printf("session %" G_GINT64_FORMAT ": imported %s, %" G_GUINT32_FORMAT
         " frames, %" G_GUINT32_FORMAT " lost, %" G_GUINT32_FORMAT
         " integrity failures, %.1f s of rig time\n",
         session, file, k->frames_ok, k->lost_frames, k->integrity_failures, c.newest_us * 1e-6);
  return RS_EXIT_OK;
}
