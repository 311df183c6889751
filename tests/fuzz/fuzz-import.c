/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * libFuzzer harness for importing a capture into a library: the bytes go
 * through the ingest (decoder, rig clock, restarts) into a new session as
 * `rigscope-cli import` writes it, once as they are and once with every
 * frame's codes repaired (so the payloads behind the checks are reached).
 * Then the session is read back: the raw bytes stored are the input byte
 * for byte, the frames stored are the frames the decoder accepted, the
 * counters and restart events are the decoder's, and the samples, the
 * statistics and every export layout read without error.
 */
#include <glib.h>
#include <glib/gstdio.h>
#include <unistd.h>

#include "fuzz-common.h"
#include "fuzz-frames.h"
#include "rs-export.h"
#include "rs-ingest.h"
#include "rs-recorder.h"
#include "rs-store.h"

static char *dir, *empty_path;
static gchar *empty_bytes; /* a new library, made once: each run starts from a copy */
static gsize empty_len;

typedef struct {
  RsRecorder *rec;
  gint64 newest_us;
  guint restarts;
} import_ctx;

static void on_frame(void *data, const rs_frame_event *f) {
  import_ctx *c = data;
  if (f->restart) {
    c->restarts++;
    rs_recorder_push_event(c->rec, RS_EVENT_RIG_RESTART, f->t_us, f->host_us, 0,
                           "the rig restarted");
  }
  rs_recorder_push_frame(c->rec, f);
  if (f->t_us > c->newest_us)
    c->newest_us = f->t_us;
}

typedef struct {
  const guint8 *want;
  gsize len, at;
  gboolean same;
} raw_cmp;

static gboolean on_raw(const guint8 *data, gsize len, gint64 host_us, gpointer user_data) {
  raw_cmp *c = user_data;
  if (c->at + len > c->len || memcmp(c->want + c->at, data, len) != 0)
    c->same = FALSE;
  c->at += len;
  return TRUE;
}

static void remove_db(const char *path) {
  g_autofree char *wal = g_strconcat(path, "-wal", NULL);
  g_autofree char *shm = g_strconcat(path, "-shm", NULL);
  g_unlink(path);
  g_unlink(wal);
  g_unlink(shm);
}

static void cleanup(void) {
  g_autofree char *path = g_build_filename(dir, "import.db", NULL);
  remove_db(path);
  remove_db(empty_path);
  g_rmdir(dir);
}

static void import_once(const uint8_t *bytes, size_t size, uint32_t seed) {
  g_autofree char *path = g_build_filename(dir, "import.db", NULL);
  remove_db(path);
  FUZZ_CHECK(g_file_set_contents(path, empty_bytes, (gssize)empty_len, NULL));
  RsSessionParams p = {.origin = "import", .port = "fuzz.bin", .start_us = 1700000000000000};
  GError *error = NULL;
  RsRecorder *rec = rs_recorder_new_sync(path, &p, &error);
  if (!rec)
    fprintf(stderr, "new library: %s\n", error->message);
  FUZZ_CHECK(rec);
  gint64 session = rs_recorder_get_session(rec);
  rs_ingest ing;
  rs_ingest_init(&ing);
  import_ctx c = {.rec = rec};
  size_t at = 0;
  while (at < size) {
    size_t n = 1 + fuzz_next(&seed) % 700;
    if (n > size - at)
      n = size - at;
    rs_recorder_push_raw(rec, bytes + at, n, rs_clock_now(&ing.clock, 0));
    rs_ingest_feed(&ing, bytes + at, n, -1, on_frame, &c);
    at += n;
  }
  rs_decoder_settle(&ing.dec);
  rs_recorder_push_counters(rec, &ing.dec.c, c.newest_us, NAN);
  gboolean fine = rs_recorder_finish(rec, &error);
  if (!fine)
    fprintf(stderr, "finish: %s\n", error->message);
  FUZZ_CHECK(fine);
  const rs_counters *k = &ing.dec.c;
  FUZZ_CHECK(k->bytes_in == size);

  RsStore *store = rs_store_open(path, RS_STORE_OPEN_READ_ONLY, &error);
  FUZZ_CHECK(store);
  RsSessionStats st;
  FUZZ_CHECK(rs_store_get_session_stats(store, session, &st, &error));
  FUZZ_CHECK(st.frames == (gint64)k->frames_ok);
  for (int t = 0; t < RS_MSG_TYPE_COUNT; t++)
    FUZZ_CHECK(st.frames_per_type[t] == (gint64)k->per_type[t]);
  FUZZ_CHECK(st.lost_frames == (gint64)k->lost_frames);
  FUZZ_CHECK(st.integrity_failures == (gint64)k->integrity_failures);
  FUZZ_CHECK(st.bytes_in == (gint64)size);
  FUZZ_CHECK(st.restarts == (gint64)k->restarts);
  FUZZ_CHECK(c.restarts <= k->restarts); /* a restart judged at the end has no frame */
  raw_cmp rc = {bytes, size, 0, TRUE};
  FUZZ_CHECK(rs_store_read_raw(store, session, on_raw, &rc, &error));
  FUZZ_CHECK(rc.same && rc.at == size);
  GArray *all =
      rs_store_read_samples_array(store, session, -INFINITY, INFINITY, RS_KINDS_ALL, &error);
  FUZZ_CHECK(all);
  for (guint i = 0; i < all->len; i++)
    FUZZ_CHECK(isfinite(g_array_index(all, rs_sample, i).t));
  g_array_unref(all);
  /* one export layout per input (each costs a pass over the session) */
  {
    int layout = (int)(seed % RS_EXPORT_LAYOUT_COUNT);
    g_autofree char *csv = g_build_filename(dir, "export.csv", NULL);
    RsExportOptions o;
    rs_export_options_init(&o);
    o.layout = (RsExportLayout)layout;
    RsExportSummary sum;
    if (!rs_export_csv(store, session, &o, csv, NULL, NULL, NULL, &sum, &error)) {
      FUZZ_CHECK(error && error->message[0]);
      g_clear_error(&error);
    }
    g_unlink(csv);
  }
  g_object_unref(store);
  remove_db(path);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  if (!dir) {
    const char *base = g_file_test("/dev/shm", G_FILE_TEST_IS_DIR) && access("/dev/shm", W_OK) == 0
                           ? "/dev/shm"
                           : g_get_tmp_dir();
    g_autofree char *tmpl = g_build_filename(base, "rigscope-fuzz-import-XXXXXX", NULL);
    dir = g_mkdtemp(g_steal_pointer(&tmpl));
    FUZZ_CHECK(dir);
    atexit(cleanup);
    empty_path = g_build_filename(dir, "empty.db", NULL);
    GError *error = NULL;
    RsStore *s = rs_store_open(empty_path, RS_STORE_OPEN_DEFAULT, &error);
    FUZZ_CHECK(s);
    g_object_unref(s);
    FUZZ_CHECK(g_file_get_contents(empty_path, &empty_bytes, &empty_len, NULL));
  }
  uint32_t seed = fuzz_hash(data, size);
  import_once(data, size, seed);
  uint8_t *fixed = g_memdup2(data, size ? size : 1);
  fuzz_repair_frames(fixed, size);
  if (size && memcmp(fixed, data, size) != 0)
    import_once(fixed, size, seed);
  g_free(fixed);
  return 0;
}
