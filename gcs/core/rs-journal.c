/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The recording journal (rs-journal-private.h): appending, folding, recovering. */
#include "rs-journal-private.h"

#include <errno.h>
#include <fcntl.h>
#include <glib/gstdio.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "rs-sample.h"

#define MAGIC "RSJRNL1\n"
#define HEADER_LEN 24
#define RECORD_MAX (1u << 20)  /* a body longer than this is damage */
#define RAW_CHUNK_MAX 4096     /* bytes per raw_chunk row, as the import writes */
#define FOLD_BATCH (32u << 10) /* journal bytes per fold transaction */

enum { REC_FRAME = 1, REC_RAW = 2, REC_EVENT = 3, REC_COUNTERS = 4 };

struct _RsJournal {
  char *path;
  int fd;
  GByteArray *pending;  /* records not written yet */
  GByteArray *unfolded; /* records written and not all folded */
  gsize folded;         /* of unfolded, the bytes already folded */
};

/* ---- encoding ---- */

static guint32 crc32_of(const guint8 *p, gsize n) {
  static guint32 table[256];
  static gsize ready = 0;
  if (g_once_init_enter(&ready)) {
    for (guint32 i = 0; i < 256; i++) {
      guint32 c = i;
      for (int k = 0; k < 8; k++)
        c = c & 1 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      table[i] = c;
    }
    g_once_init_leave(&ready, 1);
  }
  guint32 c = 0xFFFFFFFFu;
  for (gsize i = 0; i < n; i++)
    c = table[(c ^ p[i]) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

static void put_u32(GByteArray *b, guint32 v) {
  guint8 x[4] = {(guint8)v, (guint8)(v >> 8), (guint8)(v >> 16), (guint8)(v >> 24)};
  g_byte_array_append(b, x, 4);
}

static void put_i64(GByteArray *b, gint64 v) {
  guint8 x[8];
  for (int i = 0; i < 8; i++)
    x[i] = (guint8)((guint64)v >> (8 * i));
  g_byte_array_append(b, x, 8);
}

static void put_f64(GByteArray *b, double v) {
  gint64 bits;
  memcpy(&bits, &v, sizeof bits);
  put_i64(b, bits);
}

static guint32 get_u32(const guint8 *p) {
  return (guint32)p[0] | (guint32)p[1] << 8 | (guint32)p[2] << 16 | (guint32)p[3] << 24;
}

static gint64 get_i64(const guint8 *p) {
  guint64 v = 0;
  for (int i = 7; i >= 0; i--)
    v = v << 8 | p[i];
  return (gint64)v;
}

static double get_f64(const guint8 *p) {
  gint64 bits = get_i64(p);
  double v;
  memcpy(&v, &bits, sizeof v);
  return v;
}

/* A record is opened with its kind, filled, then closed (length, CRC). */
static guint record_open(GByteArray *b, guint8 kind) {
  guint at = b->len;
  put_u32(b, 0);
  g_byte_array_append(b, &kind, 1);
  return at;
}

static void record_close(GByteArray *b, guint at) {
  guint32 body = b->len - at - 5;
  guint8 *p = b->data + at;
  p[0] = (guint8)body;
  p[1] = (guint8)(body >> 8);
  p[2] = (guint8)(body >> 16);
  p[3] = (guint8)(body >> 24);
  put_u32(b, crc32_of(b->data + at + 4, body + 1));
}

void _rs_journal_add_frame(RsJournal *j, const rs_msg *m, gint64 t_us, gint64 host_us, gint64 id) {
  guint8 f[RS_FRAME_MAX];
  size_t len = rs_encode(m, f, sizeof f);
  if (len == 0)
    return; /* the decoder accepted it, so it encodes; nothing to keep otherwise */
  guint at = record_open(j->pending, REC_FRAME);
  put_i64(j->pending, t_us);
  put_i64(j->pending, host_us);
  put_i64(j->pending, id);
  g_byte_array_append(j->pending, f, (guint)len);
  record_close(j->pending, at);
}

void _rs_journal_add_raw(RsJournal *j, const guint8 *data, gsize len, gint64 host_us,
                         gint64 offset) {
  guint at = record_open(j->pending, REC_RAW);
  put_i64(j->pending, offset);
  put_i64(j->pending, host_us);
  g_byte_array_append(j->pending, data, (guint)len);
  record_close(j->pending, at);
}

void _rs_journal_add_event(RsJournal *j, guint kind, gint64 t_us, gint64 host_us, double value,
                           const char *text, gint64 id) {
  guint at = record_open(j->pending, REC_EVENT);
  put_i64(j->pending, t_us);
  put_i64(j->pending, host_us);
  put_i64(j->pending, id);
  put_u32(j->pending, kind);
  put_f64(j->pending, value);
  if (text)
    g_byte_array_append(j->pending, (const guint8 *)text, (guint)strlen(text));
  record_close(j->pending, at);
}

void _rs_journal_add_counters(RsJournal *j, const rs_counters *c, gint64 host_us, double rtt_s,
                              gint64 id) {
  guint at = record_open(j->pending, REC_COUNTERS);
  put_i64(j->pending, host_us);
  put_i64(j->pending, id);
  put_f64(j->pending, rtt_s);
  const guint32 v[] = {c->bytes_in, c->frames_ok, c->integrity_failures, c->lost_frames,
                       c->restarts, c->resyncs,   c->bytes_discarded};
  for (guint i = 0; i < G_N_ELEMENTS(v); i++)
    put_u32(j->pending, v[i]);
  record_close(j->pending, at);
}

/* ---- the file ---- */

char *_rs_journal_path(const char *db_path, gint64 session) {
  return g_strdup_printf("%s-rec-%" G_GINT64_FORMAT, db_path, session);
}

static void set_io_error(GError **error, int e, const char *path, const char *doing) {
  g_set_error(error, RS_STORE_ERROR,
              e == ENOSPC || e == EDQUOT  ? RS_STORE_ERROR_FULL
              : e == EACCES || e == EROFS ? RS_STORE_ERROR_READ_ONLY
                                          : RS_STORE_ERROR_FAILED,
              e == ENOSPC || e == EDQUOT
                  ? "the disk is full (%s, %s): what was written before is kept; free some "
                    "space or record into a library on another disk (--db)"
                  : "%s: %s failed: %s",
              path, doing, g_strerror(e));
}

RsJournal *_rs_journal_create(const char *db_path, gint64 session, gint64 start_us,
                              GError **error) {
  g_autofree char *path = _rs_journal_path(db_path, session);
  g_autofree char *tmp = g_strconcat(path, ".tmp", NULL);
  /* made under another name and renamed once locked: a recovery never sees
   * it unlocked while alive */
  int fd = open(tmp, O_RDWR | O_CREAT | O_EXCL | O_APPEND | O_CLOEXEC, 0600);
  if (fd < 0 && errno == EEXIST) {
    g_unlink(tmp); /* left by a crash before the rename: it held nothing */
    fd = open(tmp, O_RDWR | O_CREAT | O_EXCL | O_APPEND | O_CLOEXEC, 0600);
  }
  if (fd < 0) {
    set_io_error(error, errno, tmp, "creating the recording's journal");
    return NULL;
  }
  flock(fd, LOCK_EX);
  GByteArray *h = g_byte_array_new();
  g_byte_array_append(h, (const guint8 *)MAGIC, 8);
  put_i64(h, session);
  put_i64(h, start_us);
  gboolean ok = write(fd, h->data, h->len) == (ssize_t)h->len;
  int e = errno;
  g_byte_array_unref(h);
  if (!ok || rename(tmp, path) != 0) {
    e = ok ? errno : e;
    set_io_error(error, e ? e : EIO, path, "creating the recording's journal");
    close(fd);
    g_unlink(tmp);
    return NULL;
  }
  RsJournal *j = g_new0(RsJournal, 1);
  j->path = g_steal_pointer(&path);
  j->fd = fd;
  j->pending = g_byte_array_new();
  j->unfolded = g_byte_array_new();
  return j;
}

gsize _rs_journal_pending(RsJournal *j) { return j->pending->len; }
gsize _rs_journal_unfolded(RsJournal *j) { return j->unfolded->len - j->folded; }

gboolean _rs_journal_write(RsJournal *j, GError **error) {
  const guint8 *p = j->pending->data;
  gsize left = j->pending->len;
  while (left > 0) {
    ssize_t n = write(j->fd, p, left);
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0) {
      set_io_error(error, n < 0 ? errno : ENOSPC, j->path, "appending to the journal");
      /* what was appended of a record is cut off at the next fold's truncation
       * or skipped as damage by a recovery */
      return FALSE;
    }
    p += n;
    left -= (gsize)n;
  }
  g_byte_array_append(j->unfolded, j->pending->data, j->pending->len);
  g_byte_array_set_size(j->pending, 0);
  return TRUE;
}

/* ---- folding ---- */

/* The next whole, sound record at *pos of buf[len]; FALSE at the end or
 * at damage. */
static gboolean next_record(const guint8 *buf, gsize len, gsize *pos, guint8 *kind,
                            const guint8 **body, gsize *blen) {
  if (len - *pos < 9)
    return FALSE;
  guint32 n = get_u32(buf + *pos);
  if (n > RECORD_MAX || len - *pos - 9 < n)
    return FALSE;
  if (crc32_of(buf + *pos + 4, n + 1) != get_u32(buf + *pos + 5 + n))
    return FALSE;
  *kind = buf[*pos + 4];
  *body = buf + *pos + 5;
  *blen = n;
  *pos += 9 + n;
  return TRUE;
}

/* Raw records are joined into rows of up to RAW_CHUNK_MAX while they
 * follow one another (the same cut every time the same records fold). */
typedef struct {
  GByteArray *bytes;
  gint64 offset, host_us;
} raw_chunk;

static int raw_flush(_rs_writer *w, raw_chunk *c) {
  int rc = SQLITE_OK;
  if (c->bytes->len)
    rc = _rs_writer_raw(w, c->bytes->data, c->bytes->len, c->host_us, c->offset);
  g_byte_array_set_size(c->bytes, 0);
  return rc;
}

static int raw_add(_rs_writer *w, raw_chunk *c, const guint8 *p, gsize n, gint64 offset,
                   gint64 host_us) {
  int rc = SQLITE_OK;
  while (n > 0 && rc == SQLITE_OK) {
    if (c->bytes->len &&
        (c->offset + (gint64)c->bytes->len != offset || c->bytes->len == RAW_CHUNK_MAX))
      rc = raw_flush(w, c);
    if (c->bytes->len == 0) {
      c->offset = offset;
      c->host_us = host_us;
    }
    gsize take = MIN(n, RAW_CHUNK_MAX - c->bytes->len);
    g_byte_array_append(c->bytes, p, (guint)take);
    p += take;
    n -= take;
    offset += (gint64)take;
  }
  return rc;
}

static int apply(_rs_writer *w, raw_chunk *raw, guint8 kind, const guint8 *b, gsize n) {
  switch (kind) {
  case REC_FRAME: {
    if (n < 24)
      return SQLITE_OK;
    uint8_t buf[RS_FRAME_INNER_MAX];
    rs_decoder d;
    rs_decoder_init(&d, buf, sizeof buf);
    rs_msg m;
    int got = 0;
    rs_decoder_feed(&d, b + 24, n - 24, &m, &got);
    if (!got)
      return SQLITE_OK; /* sound record, frame this decoder refuses: skipped */
    return _rs_writer_frame(w, &m, get_i64(b), get_i64(b + 8), get_i64(b + 16));
  }
  case REC_RAW:
    if (n < 16)
      return SQLITE_OK;
    return raw_add(w, raw, b + 16, n - 16, get_i64(b), get_i64(b + 8));
  case REC_EVENT: {
    if (n < 36)
      return SQLITE_OK;
    g_autofree char *text = g_strndup((const char *)b + 36, MIN(n - 36, RS_EVENT_TEXT_MAX));
    return _rs_writer_event(w, get_u32(b + 24), get_i64(b), get_i64(b + 8), get_f64(b + 28), text,
                            get_i64(b + 16));
  }
  case REC_COUNTERS: {
    if (n < 24 + 7 * 4)
      return SQLITE_OK;
    rs_counters c;
    memset(&c, 0, sizeof c);
    const guint8 *v = b + 24;
    c.bytes_in = get_u32(v);
    c.frames_ok = get_u32(v + 4);
    c.integrity_failures = get_u32(v + 8);
    c.lost_frames = get_u32(v + 12);
    c.restarts = get_u32(v + 16);
    c.resyncs = get_u32(v + 20);
    c.bytes_discarded = get_u32(v + 24);
    return _rs_writer_counters(w, &c, get_i64(b), get_f64(b + 16), get_i64(b + 8));
  }
  default: return SQLITE_OK; /* a kind from a newer rigscope: skipped */
  }
}

/* Fold buf[*pos..len) in transactions of about FOLD_BATCH bytes, moving
 * *pos past each committed one. Stops at the end or at damage. */
static int fold_buffer(_rs_writer *w, const guint8 *buf, gsize len, gsize *pos) {
  raw_chunk raw = {g_byte_array_new(), 0, 0};
  int rc = SQLITE_OK;
  gboolean more = TRUE;
  while (more && *pos < len) {
    _rs_writer before = *w; /* the running totals, put back on a rollback */
    rc = sqlite3_exec(w->db, "BEGIN IMMEDIATE", NULL, NULL, NULL);
    if (rc != SQLITE_OK)
      break;
    gsize at = *pos, start = *pos;
    guint8 kind;
    const guint8 *body;
    gsize blen;
    while (rc == SQLITE_OK && at - start < FOLD_BATCH &&
           (more = next_record(buf, len, &at, &kind, &body, &blen)))
      rc = apply(w, &raw, kind, body, blen);
    if (rc == SQLITE_OK)
      rc = raw_flush(w, &raw);
    if (rc == SQLITE_OK)
      rc = _rs_writer_summary(w);
    if (rc == SQLITE_OK)
      rc = sqlite3_exec(w->db, "COMMIT", NULL, NULL, NULL);
    if (rc != SQLITE_OK) {
      sqlite3_exec(w->db, "ROLLBACK", NULL, NULL, NULL);
      *w = before;
      g_byte_array_set_size(raw.bytes, 0);
      break;
    }
    *pos = at;
  }
  g_byte_array_unref(raw.bytes);
  return rc;
}

int _rs_journal_fold(RsJournal *j, _rs_writer *w) {
  int rc = fold_buffer(w, j->unfolded->data, j->unfolded->len, &j->folded);
  if (rc != SQLITE_OK)
    return rc;
  /* all of it is in the library: the file starts again after its header */
  if (j->folded == j->unfolded->len && ftruncate(j->fd, HEADER_LEN) == 0) {
    g_byte_array_set_size(j->unfolded, 0);
    j->folded = 0;
  }
  return SQLITE_OK;
}

void _rs_journal_close(RsJournal *j) {
  if (!j)
    return;
  if (j->pending->len == 0 && j->unfolded->len == j->folded)
    g_unlink(j->path); /* before the unlock: nobody folds it again */
  close(j->fd);
  g_byte_array_unref(j->pending);
  g_byte_array_unref(j->unfolded);
  g_free(j->path);
  g_free(j);
}

/* ---- recovery ---- */

/* Open and lock a journal no live recording holds; -1 when it is held,
 * gone, or not ours to write. */
static int lock_dead(const char *path) {
  int fd = open(path, O_RDWR | O_CLOEXEC | O_NOFOLLOW);
  if (fd < 0)
    return -1;
  struct stat st;
  if (flock(fd, LOCK_EX | LOCK_NB) != 0 || fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) ||
      st.st_nlink == 0) {
    close(fd); /* alive, or removed by the recovery that held it before us */
    return -1;
  }
  return fd;
}

gboolean _rs_journal_is_live(const char *db_path, gint64 session) {
  g_autofree char *path = _rs_journal_path(db_path, session);
  int fd = open(path, O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
  if (fd < 0)
    return FALSE;
  gboolean live = flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  close(fd);
  return live;
}

/* The session of a journal file's name ("<base>-rec-<digits>"), or 0. */
static gint64 session_of(const char *name, const char *base) {
  gsize bl = strlen(base);
  if (strncmp(name, base, bl) != 0 || strncmp(name + bl, "-rec-", 5) != 0)
    return 0;
  guint64 v = 0;
  if (!g_ascii_string_to_unsigned(name + bl + 5, 10, 1, G_MAXINT64, &v, NULL))
    return 0;
  return (gint64)v;
}

/* Fold one dead journal; TRUE when it may be removed. */
static gboolean recover_one(sqlite3 **db, const char *db_path, int fd, gint64 session) {
  g_autoptr(GByteArray) data = g_byte_array_new();
  guint8 chunk[65536];
  ssize_t n;
  while ((n = read(fd, chunk, sizeof chunk)) > 0 || (n < 0 && errno == EINTR))
    if (n > 0)
      g_byte_array_append(data, chunk, (guint)n);
  if (n < 0)
    return FALSE;
  const guint8 *b = data->data;
  gsize len = data->len;
  if (len < HEADER_LEN || memcmp(b, MAGIC, 8) != 0 || get_i64(b + 8) != session)
    return FALSE; /* not a journal of ours: left alone */
  if (!*db && !(*db = _rs_db_open(db_path, RS_STORE_OPEN_NO_CREATE, NULL)))
    return FALSE;
  /* the session it belongs to, with the same start (not another library's) */
  sqlite3_stmt *st = NULL;
  gboolean mine = FALSE, gone = FALSE;
  if (sqlite3_prepare_v2(*db, "SELECT start_us FROM session WHERE id = ?1", -1, &st, NULL) ==
      SQLITE_OK) {
    sqlite3_bind_int64(st, 1, session);
    int rc = sqlite3_step(st);
    mine = rc == SQLITE_ROW && sqlite3_column_int64(st, 0) == get_i64(b + 16);
    gone = rc == SQLITE_DONE;
  }
  sqlite3_finalize(st);
  if (gone)
    return TRUE; /* the session was deleted: what it left goes too */
  if (!mine)
    return FALSE;
  _rs_writer w;
  if (_rs_writer_init(&w, *db, session) != SQLITE_OK)
    return FALSE;
  gsize pos = HEADER_LEN;
  int rc = fold_buffer(&w, b, len, &pos);
  _rs_writer_clear(&w);
  return rc == SQLITE_OK;
}

void _rs_journal_recover(const char *db_path) {
  g_autofree char *dir = g_path_get_dirname(db_path);
  g_autofree char *base = g_path_get_basename(db_path);
  GDir *d = g_dir_open(dir, 0, NULL);
  if (!d)
    return;
  sqlite3 *db = NULL;
  const char *name;
  while ((name = g_dir_read_name(d))) {
    gint64 session = session_of(name, base);
    if (!session)
      continue;
    g_autofree char *path = g_build_filename(dir, name, NULL);
    int fd = lock_dead(path);
    if (fd < 0)
      continue;
    if (recover_one(&db, db_path, fd, session))
      g_unlink(path);
    close(fd);
  }
  g_dir_close(d);
  if (db)
    sqlite3_close_v2(db);
}
