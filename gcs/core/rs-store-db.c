/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Opening the library file: defensive settings for untrusted files, the
 * checks that tell ours from foreign, damaged and newer files, the schema
 * and its migrations, and readable errors for SQLite's result codes.
 */
#include "rs-store-private.h"

#include <errno.h>
#include <glib/gstdio.h>
#include <string.h>
#include <unistd.h>

#include "rs-ingest.h"

G_DEFINE_QUARK(rs - store - error - quark, rs_store_error)

/*
 * The tables every version shares. Times: t_us rig time and host_us host
 * receive time, both µs since the session start.
 */
#define SCHEMA_COMMON                                                                              \
  "CREATE TABLE session ("                                                                         \
  " id INTEGER PRIMARY KEY,"                                                                       \
  " start_us INTEGER NOT NULL,"                                                                    \
  " end_us INTEGER,"                                                                               \
  " origin TEXT NOT NULL,"                                                                         \
  " port TEXT,"                                                                                    \
  " usb_serial TEXT,"                                                                              \
  " baud INTEGER NOT NULL DEFAULT 0,"                                                              \
  " fw_version TEXT,"                                                                              \
  " notes TEXT,"                                                                                   \
  " axes TEXT NOT NULL DEFAULT 'x,-y,-z',"                                                         \
  " duration_us INTEGER NOT NULL DEFAULT 0,"                                                       \
  " frames INTEGER NOT NULL DEFAULT 0,"                                                            \
  " raw_bytes INTEGER NOT NULL DEFAULT 0"                                                          \
  ") STRICT;"                                                                                      \
  "CREATE TABLE event ("                                                                           \
  " session INTEGER NOT NULL, t_us INTEGER NOT NULL, id INTEGER NOT NULL,"                         \
  " host_us INTEGER NOT NULL, kind TEXT NOT NULL, value REAL NOT NULL,"                            \
  " text TEXT NOT NULL,"                                                                           \
  " PRIMARY KEY (session, t_us, id)) STRICT, WITHOUT ROWID;"                                       \
  "CREATE TABLE raw_chunk ("                                                                       \
  " id INTEGER PRIMARY KEY, session INTEGER NOT NULL, offset INTEGER NOT NULL,"                    \
  " host_us INTEGER NOT NULL, data BLOB NOT NULL) STRICT;"                                         \
  "CREATE INDEX raw_chunk_offset ON raw_chunk (session, offset);"                                  \
  "CREATE TABLE counters ("                                                                        \
  " session INTEGER NOT NULL, host_us INTEGER NOT NULL, id INTEGER NOT NULL,"                      \
  " bytes_in INTEGER NOT NULL, frames_ok INTEGER NOT NULL,"                                        \
  " integrity_failures INTEGER NOT NULL, lost_frames INTEGER NOT NULL,"                            \
  " restarts INTEGER NOT NULL, resyncs INTEGER NOT NULL,"                                          \
  " bytes_discarded INTEGER NOT NULL, rtt_us INTEGER,"                                             \
  " PRIMARY KEY (session, host_us, id)) STRICT, WITHOUT ROWID;"                                    \
  "CREATE TABLE calibration ("                                                                     \
  " id INTEGER PRIMARY KEY, kind TEXT NOT NULL, json TEXT NOT NULL,"                               \
  " created_us INTEGER NOT NULL, session INTEGER,"                                                 \
  " accepted INTEGER NOT NULL) STRICT;"                                                            \
  "CREATE INDEX calibration_kind ON calibration (kind, created_us);"                               \
  "CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL) STRICT;"

/*
 * Version 2's frame tables: one row per accepted frame, clustered on
 * (session, t_us, id) so a time range is one walk of the key. Sample
 * values stay raw (converted on read with the session's axis mapping); the
 * elements of a frame are packed in `data` (rs-store-private.h has the
 * layouts). The view `frame` lists every frame for people with sqlite3
 * (rigscope itself never uses views).
 */
#define FRAME_HEAD                                                                                 \
  " session INTEGER NOT NULL, t_us INTEGER NOT NULL, id INTEGER NOT NULL,"                         \
  " host_us INTEGER NOT NULL, seq INTEGER NOT NULL, restart INTEGER NOT NULL,"
#define FRAME_KEY " PRIMARY KEY (session, t_us, id)) STRICT, WITHOUT ROWID;"
#define SCHEMA_V2_FRAMES                                                                           \
  "CREATE TABLE imu_frame (" FRAME_HEAD " n INTEGER NOT NULL, period_us INTEGER NOT NULL,"         \
  " cfg INTEGER NOT NULL," /* accel_fs | gyro_fs << 2 | dlpf << 4 | held << 7 */                   \
  " count INTEGER NOT NULL, data BLOB NOT NULL," FRAME_KEY "CREATE TABLE mag_frame (" FRAME_HEAD   \
  " period_ms INTEGER NOT NULL,"                                                                   \
  " cfg INTEGER NOT NULL," /* gain | rate << 3 | overflow << 6 | chip << 7 */                      \
  " count INTEGER NOT NULL, data BLOB NOT NULL," FRAME_KEY "CREATE TABLE range_frame (" FRAME_HEAD \
  " period_ms INTEGER NOT NULL, temp_cC INTEGER NOT NULL, flags INTEGER NOT NULL,"                 \
  " count INTEGER NOT NULL, data BLOB NOT NULL," FRAME_KEY                                         \
  "CREATE TABLE status_frame (" FRAME_HEAD                                                         \
  " uptime_ms INTEGER NOT NULL, frames_sent INTEGER NOT NULL,"                                     \
  " tx_dropped INTEGER NOT NULL, frame BLOB NOT NULL," FRAME_KEY                                   \
  "CREATE TABLE text_frame (" FRAME_HEAD " level INTEGER NOT NULL, text TEXT NOT NULL," FRAME_KEY  \
  "CREATE TABLE other_frame (" FRAME_HEAD " type INTEGER NOT NULL, frame BLOB NOT NULL," FRAME_KEY \
  "CREATE VIEW frame AS"                                                                           \
  " SELECT session, t_us, host_us, seq, restart, 1 AS type FROM imu_frame"                         \
  " UNION ALL SELECT session, t_us, host_us, seq, restart, 2 FROM mag_frame"                       \
  " UNION ALL SELECT session, t_us, host_us, seq, restart, 3 FROM range_frame"                     \
  " UNION ALL SELECT session, t_us, host_us, seq, restart, 4 FROM status_frame"                    \
  " UNION ALL SELECT session, t_us, host_us, seq, restart, 5 FROM text_frame"                      \
  " UNION ALL SELECT session, t_us, host_us, seq, restart, type FROM other_frame;"

/* A new file gets the current version at once. */
static const char schema_current[] = SCHEMA_COMMON SCHEMA_V2_FRAMES
    "ALTER TABLE session ADD COLUMN max_span_us INTEGER NOT NULL DEFAULT 0;" SCHEMA_V3_LOCATION;

/*
 * Version 1 (the first development format) kept one row per sample. Its
 * frames are decoded again from the session's raw bytes, which is what the
 * raw chunks are kept for. Host times then come from the chunks (at most
 * one commit, 100 ms, apart).
 */
typedef struct {
  _rs_writer *w;
  int rc;
} redecode_ctx;

static void redecode_frame(void *data, const rs_frame_event *f) {
  redecode_ctx *c = data;
  if (c->rc == SQLITE_OK)
    c->rc = _rs_writer_frame(c->w, f->msg, f->t_us, f->host_us, -1);
}

static int redecode_session(sqlite3 *db, gint64 session) {
  _rs_writer w;
  int rc = _rs_writer_init(&w, db, session);
  if (rc != SQLITE_OK)
    return rc;
  sqlite3_stmt *st = NULL;
  rc = sqlite3_prepare_v2(db,
                          "SELECT data, host_us FROM raw_chunk WHERE session = ?1"
                          " ORDER BY offset, id",
                          -1, &st, NULL);
  rs_ingest in;
  rs_ingest_init(&in);
  redecode_ctx c = {.w = &w, .rc = SQLITE_OK};
  if (rc == SQLITE_OK) {
    sqlite3_bind_int64(st, 1, session);
    while ((rc = sqlite3_step(st)) == SQLITE_ROW && c.rc == SQLITE_OK)
      rs_ingest_feed(&in, sqlite3_column_blob(st, 0), (size_t)sqlite3_column_bytes(st, 0),
                     sqlite3_column_int64(st, 1), redecode_frame, &c);
    rc = rc == SQLITE_DONE || rc == SQLITE_ROW ? c.rc : rc;
  }
  sqlite3_finalize(st);
  if (rc == SQLITE_OK)
    rc = _rs_writer_summary(&w);
  _rs_writer_clear(&w);
  return rc;
}

static int migrate_v1_to_v2(sqlite3 *db) {
  int rc = sqlite3_exec(db,
                        "DROP TABLE frame; DROP TABLE imu_sample; DROP TABLE mag_sample;"
                        " DROP TABLE range_sample; DROP TABLE status_frame;"
                        " DROP TABLE text_frame;" SCHEMA_V2_FRAMES
                        "ALTER TABLE session ADD COLUMN max_span_us INTEGER NOT NULL DEFAULT 0;"
                        "UPDATE session SET frames = 0;",
                        NULL, NULL, NULL);
  sqlite3_stmt *st = NULL;
  if (rc == SQLITE_OK)
    rc = sqlite3_prepare_v2(db, "SELECT id FROM session ORDER BY id", -1, &st, NULL);
  GArray *ids = g_array_new(FALSE, FALSE, sizeof(gint64));
  while (rc == SQLITE_OK && (rc = sqlite3_step(st)) == SQLITE_ROW) {
    gint64 id = sqlite3_column_int64(st, 0);
    g_array_append_val(ids, id);
    rc = SQLITE_OK;
  }
  if (rc == SQLITE_DONE)
    rc = SQLITE_OK;
  sqlite3_finalize(st);
  for (guint i = 0; i < ids->len && rc == SQLITE_OK; i++)
    rc = redecode_session(db, g_array_index(ids, gint64, i));
  g_array_unref(ids);
  return rc;
}

/* steps[v - 1] turns version v into v + 1 */
static int (*const steps[RS_STORE_SCHEMA_VERSION - 1])(sqlite3 *db) = {migrate_v1_to_v2,
                                                                       _rs_store_migrate_v2_to_v3};

gboolean _rs_db_error(GError **error, sqlite3 *db, int rc, const char *path, const char *doing) {
  const char *msg = db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
  int err = db ? sqlite3_system_errno(db) : 0;
  switch (rc & 0xFF) {
  case SQLITE_FULL:
    g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_FULL,
                "the disk is full (%s, %s): what was written before is kept; "
                "free some space or record into a library on another disk (--db)",
                path, doing);
    break;
  case SQLITE_READONLY:
    g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_READ_ONLY,
                "%s cannot be written (%s): make it and its folder writable "
                "(chmod u+w) or choose another library with --db",
                path, doing);
    break;
  case SQLITE_CORRUPT:
  case SQLITE_NOTADB:
    g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_CORRUPT,
                "%s is damaged or is not a database (%s: %s); keep a copy, "
                "and choose another library with --db (sqlite3's .recover may "
                "rescue part of it)",
                path, doing, msg);
    break;
  case SQLITE_BUSY:
  case SQLITE_LOCKED:
    g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_BUSY,
                "%s is locked by another program (%s); close it and try again", path, doing);
    break;
  case SQLITE_CANTOPEN:
    if (err == EACCES || err == EPERM || err == EROFS)
      g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_READ_ONLY,
                  "%s cannot be opened (%s: %s): check the permissions of the "
                  "file and its folder, or choose another library with --db",
                  path, doing, g_strerror(err));
    else
      g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_FAILED, "%s cannot be opened (%s: %s%s%s)",
                  path, doing, msg, err ? ", " : "", err ? g_strerror(err) : "");
    break;
  default:
    g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_FAILED, "%s: %s failed: %s", path, doing,
                msg);
    break;
  }
  return FALSE;
}

sqlite3_stmt *_rs_db_prepare(sqlite3 *db, const char *sql, const char *path, GError **error) {
  sqlite3_stmt *st = NULL;
  int rc = sqlite3_prepare_v3(db, sql, -1, SQLITE_PREPARE_PERSISTENT, &st, NULL);
  if (rc != SQLITE_OK) {
    _rs_db_error(error, db, rc, path, "preparing a query");
    return NULL;
  }
  return st;
}

gboolean _rs_db_exec(sqlite3 *db, const char *sql, const char *path, GError **error) {
  int rc = sqlite3_exec(db, sql, NULL, NULL, NULL);
  if (rc != SQLITE_OK)
    return _rs_db_error(error, db, rc, path, "updating the library");
  return TRUE;
}

static gboolean query_int(sqlite3 *db, const char *sql, gint64 *out, const char *path,
                          GError **error) {
  sqlite3_stmt *st = NULL;
  int rc = sqlite3_prepare_v2(db, sql, -1, &st, NULL);
  if (rc == SQLITE_OK) {
    rc = sqlite3_step(st);
    if (rc == SQLITE_ROW) {
      *out = sqlite3_column_int64(st, 0);
      rc = SQLITE_OK;
    } else if (rc == SQLITE_DONE) {
      *out = 0;
      rc = SQLITE_OK;
    }
  }
  if (rc != SQLITE_OK)
    _rs_db_error(error, db, rc, path, "reading the library's header");
  sqlite3_finalize(st);
  return rc == SQLITE_OK;
}

/* Settings that make a hostile file harmless: no extensions, no functions
 * with side effects from the schema, no triggers or views run. */
static void harden(sqlite3 *db) {
  sqlite3_db_config(db, SQLITE_DBCONFIG_DEFENSIVE, 1, NULL);
  sqlite3_db_config(db, SQLITE_DBCONFIG_TRUSTED_SCHEMA, 0, NULL);
  sqlite3_db_config(db, SQLITE_DBCONFIG_ENABLE_LOAD_EXTENSION, 0, NULL);
  sqlite3_db_config(db, SQLITE_DBCONFIG_ENABLE_TRIGGER, 0, NULL);
  sqlite3_db_config(db, SQLITE_DBCONFIG_ENABLE_VIEW, 0, NULL);
  sqlite3_limit(db, SQLITE_LIMIT_LENGTH, 16 * 1024 * 1024);
  sqlite3_limit(db, SQLITE_LIMIT_SQL_LENGTH, 1024 * 1024);
  sqlite3_limit(db, SQLITE_LIMIT_ATTACHED, 0);
  sqlite3_exec(db, "PRAGMA cell_size_check = ON", NULL, NULL, NULL);
}

/*
 * Create the schema or upgrade it from version `from`, in one exclusive
 * transaction. Another process may have done it since `from` was read
 * (two recorders starting on a new library): the version is read again
 * inside the transaction, and nothing is done when it is current.
 */
static gboolean create_or_migrate(sqlite3 *db, gint64 from, const char *path, GError **error) {
  if (!_rs_db_exec(db, "BEGIN EXCLUSIVE", path, error))
    return FALSE;
  gint64 now = 0, app_id = 0;
  if (!query_int(db, "PRAGMA user_version", &now, path, error) ||
      !query_int(db, "PRAGMA application_id", &app_id, path, error)) {
    sqlite3_exec(db, "ROLLBACK", NULL, NULL, NULL);
    return FALSE;
  }
  if (now != from) {
    sqlite3_exec(db, "ROLLBACK", NULL, NULL, NULL);
    if (now == RS_STORE_SCHEMA_VERSION && app_id == RS_STORE_APPLICATION_ID)
      return TRUE; /* done by the other one meanwhile */
    g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_BUSY,
                "%s was changed by another program while rigscope opened it "
                "(library format %" G_GINT64_FORMAT "): try again",
                path, now);
    return FALSE;
  }
  int rc = SQLITE_OK;
  if (from == 0)
    rc = sqlite3_exec(db, schema_current, NULL, NULL, NULL);
  for (gint64 v = from; v > 0 && v < RS_STORE_SCHEMA_VERSION && rc == SQLITE_OK; v++)
    rc = steps[v - 1](db);
  if (rc == SQLITE_OK) {
    char *q = g_strdup_printf("PRAGMA application_id = %d; PRAGMA user_version = %d;",
                              RS_STORE_APPLICATION_ID, RS_STORE_SCHEMA_VERSION);
    rc = sqlite3_exec(db, q, NULL, NULL, NULL);
    g_free(q);
  }
  if (rc == SQLITE_OK)
    rc = sqlite3_exec(db, "COMMIT", NULL, NULL, NULL);
  if (rc != SQLITE_OK) {
    _rs_db_error(error, db, rc, path, from == 0 ? "creating the library" : "upgrading the library");
    sqlite3_exec(db, "ROLLBACK", NULL, NULL, NULL);
    return FALSE;
  }
  return TRUE;
}

/* Before an upgrade: the old file as it was, beside it (PATH.vN.bak, or
 * PATH.vN.bak.K when that is taken), in case the new format loses
 * something the old one held. */
static gboolean back_up(sqlite3 *db, const char *path, gint64 version, GError **error) {
  g_autofree char *bak = NULL;
  for (int k = 0; k < 100 && (!bak || g_file_test(bak, G_FILE_TEST_EXISTS)); k++) {
    g_free(bak);
    bak = k ? g_strdup_printf("%s.v%" G_GINT64_FORMAT ".bak.%d", path, version, k)
            : g_strdup_printf("%s.v%" G_GINT64_FORMAT ".bak", path, version);
  }
  char *q = sqlite3_mprintf("VACUUM INTO %Q", bak);
  /* VACUUM INTO attaches its output, which harden() forbids for files */
  sqlite3_limit(db, SQLITE_LIMIT_ATTACHED, 1);
  int rc = sqlite3_exec(db, q, NULL, NULL, NULL);
  sqlite3_limit(db, SQLITE_LIMIT_ATTACHED, 0);
  sqlite3_free(q);
  if (rc != SQLITE_OK) {
    g_autofree char *doing = g_strdup_printf("keeping a copy of the old library as %s before "
                                             "upgrading it; nothing was changed",
                                             bak);
    return _rs_db_error(error, db, rc, path, doing);
  }
  return TRUE;
}

/* An older library opened read-only: upgraded first (with its backup) by
 * a writing open, then opened as asked. */
static sqlite3 *upgrade_then_open(const char *path, gint64 version, RsStoreOpenFlags flags,
                                  GError **error) {
  GError *e = NULL;
  sqlite3 *w = _rs_db_open(path, RS_STORE_OPEN_NO_CREATE, &e);
  if (!w) {
    if (e->code == RS_STORE_ERROR_READ_ONLY) {
      g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_READ_ONLY,
                  "%s is in an older library format (version %" G_GINT64_FORMAT "), which "
                  "rigscope upgrades when it can write the file (keeping a copy of the old one "
                  "as %s.v%" G_GINT64_FORMAT ".bak); it cannot here: make the file and its "
                  "folder writable (chmod u+w), or open a copy of it in a folder of yours",
                  path, version, path, version);
      g_error_free(e);
    } else {
      g_propagate_error(error, e);
    }
    return NULL;
  }
  sqlite3_close(w);
  return _rs_db_open(path, flags, error);
}

/*
 * PRAGMA journal_mode = WAL; its step's result code. Switching a new file
 * takes an exclusive lock from a shared one: two processes doing it at once
 * would wait for each other, so SQLite answers BUSY at once, without the
 * busy handler. Tried again for up to the busy timeout.
 */
static int set_wal(sqlite3 *db) {
  int rc = SQLITE_BUSY;
  for (int i = 0; i < 250 && (rc & 0xFF) == SQLITE_BUSY; i++) {
    if (i)
      g_usleep(20000);
    sqlite3_stmt *st = NULL;
    rc = sqlite3_prepare_v2(db, "PRAGMA journal_mode = WAL", -1, &st, NULL);
    if (rc == SQLITE_OK)
      rc = sqlite3_step(st);
    sqlite3_finalize(st);
  }
  return rc;
}

sqlite3 *_rs_db_open(const char *path, RsStoreOpenFlags flags, GError **error) {
  gboolean ro = (flags & RS_STORE_OPEN_READ_ONLY) != 0;
  gboolean exists = g_file_test(path, G_FILE_TEST_EXISTS);
  if (!exists && (ro || (flags & RS_STORE_OPEN_NO_CREATE))) {
    g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_NOT_FOUND,
                "there is no library at %s yet: record a session first "
                "(rigscope-cli record --port P) or give another file with --db",
                path);
    return NULL;
  }
  if (exists && g_file_test(path, G_FILE_TEST_IS_DIR)) {
    g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_INVALID,
                "%s is a folder: give the library's file name (--db FILE)", path);
    return NULL;
  }
  if (!exists) {
    g_autofree char *dir = g_path_get_dirname(path);
    if (g_mkdir_with_parents(dir, 0700) != 0) {
      int e = errno;
      g_set_error(error, RS_STORE_ERROR,
                  e == EACCES || e == EROFS ? RS_STORE_ERROR_READ_ONLY : RS_STORE_ERROR_FAILED,
                  "cannot create the folder %s for the library: %s", dir, g_strerror(e));
      return NULL;
    }
    /* SQLite would say "No such file or directory" for a folder it cannot write */
    if (g_access(dir, W_OK) != 0) {
      int e = errno;
      g_set_error(error, RS_STORE_ERROR,
                  e == EACCES || e == EROFS || e == EPERM ? RS_STORE_ERROR_READ_ONLY
                                                          : RS_STORE_ERROR_FAILED,
                  "cannot create a new library %s: the folder %s cannot be written (%s); "
                  "choose a folder of yours with --db, or make that one writable",
                  path, dir, g_strerror(e));
      return NULL;
    }
  }
  static gsize configured = 0;
  if (g_once_init_enter(&configured)) {
    /* no global allocation statistics: they take a mutex on every malloc.
     * Fails harmlessly (SQLITE_MISUSE) when SQLite is already in use. */
    sqlite3_config(SQLITE_CONFIG_MEMSTATUS, 0);
    g_once_init_leave(&configured, 1);
  }
  sqlite3 *db = NULL;
  int oflags = (ro ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE) |
               SQLITE_OPEN_NOMUTEX;
  int rc = sqlite3_open_v2(path, &db, oflags, NULL);
  if (rc != SQLITE_OK) {
    _rs_db_error(error, db, rc, path, "opening");
    sqlite3_close(db);
    return NULL;
  }
  sqlite3_extended_result_codes(db, 1);
  harden(db);
  sqlite3_busy_timeout(db, 5000);

  /* the three in one read transaction: another process may be creating
   * the schema meanwhile (an empty file then looks foreign, or ours) */
  gint64 app_id = 0, version = 0, tables = 0;
  if (!_rs_db_exec(db, "BEGIN", path, error) ||
      !query_int(db, "PRAGMA application_id", &app_id, path, error) ||
      !query_int(db, "PRAGMA user_version", &version, path, error) ||
      !query_int(db, "SELECT count(*) FROM sqlite_schema", &tables, path, error)) {
    sqlite3_close(db);
    return NULL;
  }
  sqlite3_exec(db, "COMMIT", NULL, NULL, NULL);
  gboolean empty = app_id == 0 && version == 0 && tables == 0;
  if (!empty && app_id != RS_STORE_APPLICATION_ID) {
    g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_FOREIGN,
                "%s is an SQLite database of another program, not a rigscope "
                "library: rigscope leaves it alone; choose another file with --db",
                path);
    sqlite3_close(db);
    return NULL;
  }
  if (version > RS_STORE_SCHEMA_VERSION) {
    g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_NEWER,
                "%s was written by a newer rigscope (library format %" G_GINT64_FORMAT
                "; this rigscope %s reads up to %d): upgrade rigscope to open it",
                path, version, RIGSCOPE_VERSION, RS_STORE_SCHEMA_VERSION);
    sqlite3_close(db);
    return NULL;
  }
  if (!ro && sqlite3_db_readonly(db, "main") == 1) {
    g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_READ_ONLY,
                "%s is read-only: rigscope cannot record into it; make it writable "
                "(chmod u+w %s) or choose another library with --db",
                path, path);
    sqlite3_close(db);
    return NULL;
  }
  /* read-only, a version whose tables we still read is taken as it is */
  if (version < RS_STORE_SCHEMA_VERSION && !(ro && version >= RS_STORE_READ_COMPAT_VERSION)) {
    if (ro && empty) {
      g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_READ_ONLY,
                  "%s is empty: it is not a rigscope library yet", path);
      sqlite3_close(db);
      return NULL;
    }
    if (ro) {
      /* tables this rigscope no longer reads: upgrade it as a writer would */
      sqlite3_close(db);
      return upgrade_then_open(path, version, flags, error);
    }
    /* WAL before the first table: the file never exists in another mode */
    if ((rc = set_wal(db)) != SQLITE_ROW && rc != SQLITE_DONE) {
      _rs_db_error(error, db, rc, path, "switching to WAL mode");
      sqlite3_close(db);
      return NULL;
    }
    if ((!empty && !back_up(db, path, version, error)) ||
        !create_or_migrate(db, version, path, error)) {
      sqlite3_close(db);
      return NULL;
    }
  }
  if (!ro) {
    /* journal_mode answers a row; a read-only folder fails here */
    rc = set_wal(db);
    if (rc != SQLITE_ROW && rc != SQLITE_DONE) {
      _rs_db_error(error, db, rc, path, "switching to WAL mode");
      sqlite3_close(db);
      return NULL;
    }
    sqlite3_exec(db, "PRAGMA synchronous = NORMAL", NULL, NULL, NULL);
  }
  /* catch a damaged schema now rather than at the first query */
  rc = sqlite3_exec(db, "SELECT id FROM session LIMIT 1", NULL, NULL, NULL);
  if (rc != SQLITE_OK) {
    _rs_db_error(error, db, rc, path, "reading the sessions");
    sqlite3_close(db);
    return NULL;
  }
  return db;
}
