/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private to the store and the recorder: opening a connection safely, the
 * schema, and turning SQLite's result codes into RS_STORE_ERRORs. */
#pragma once

#include <sqlite3.h>

#include "rs-store.h"

G_BEGIN_DECLS

/* Open a connection to path, hardened for untrusted files, checked as
 * ours, created or migrated when writable. NULL with error set. */
sqlite3 *_rs_db_open(const char *path, RsStoreOpenFlags flags, GError **error);

/* Set *error from rc (and the connection's message) about path while
 * doing something ("reading sessions"). Returns FALSE for convenience. */
gboolean _rs_db_error(GError **error, sqlite3 *db, int rc, const char *path, const char *doing);

/* Prepare sql or set *error. */
sqlite3_stmt *_rs_db_prepare(sqlite3 *db, const char *sql, const char *path, GError **error);

/* Run SQL without results (no parameters). */
gboolean _rs_db_exec(sqlite3 *db, const char *sql, const char *path, GError **error);

/* The store's connection (for rs-store-read.c). */
sqlite3 *_rs_store_db(RsStore *self);

/* Version 3: where each session was recorded (NULL: unknown). */
#define SCHEMA_V3_LOCATION                                                                         \
  "ALTER TABLE session ADD COLUMN lat_deg REAL;"                                                   \
  "ALTER TABLE session ADD COLUMN lon_deg REAL;"                                                   \
  "ALTER TABLE session ADD COLUMN height_m REAL;"
/* The migration step 2 -> 3, and writing a session's location (an
 * SQLite result code; the caller owns the transaction). */
int _rs_store_migrate_v2_to_v3(sqlite3 *db);
int _rs_store_write_location(sqlite3 *db, gint64 session, const RsLocation *where);

G_END_DECLS

G_BEGIN_DECLS

/*
 * The row writer shared by the recorder and the migrations: prepared
 * statements on one connection, one row per frame. Callers own the
 * transaction; every call returns an SQLite result code.
 */
typedef struct {
  sqlite3 *db;
  sqlite3_stmt *st[16];
  gint64 session;
  gint64 next_id;     /* unique per row within the session (above every id written) */
  gint64 max_t_us;    /* newest element time written */
  gint64 max_span_us; /* longest frame (first to last element) */
  gint64 frames;
  gint64 raw_bytes;
  gboolean fw_known;
} _rs_writer;

/* Prepare the statements for session (rows continue after what the
 * session already holds). */
int _rs_writer_init(_rs_writer *w, sqlite3 *db, gint64 session);
void _rs_writer_clear(_rs_writer *w);
/* id: the row's id within the session, -1 for the next one; offset: of
 * the raw bytes in the session's stream, -1 to append. A row whose key is
 * already there is skipped (a journal folded twice stores each row once). */
int _rs_writer_frame(_rs_writer *w, const rs_msg *m, gint64 t_us, gint64 host_us, gint64 id);
int _rs_writer_raw(_rs_writer *w, const guint8 *data, gsize len, gint64 host_us, gint64 offset);
int _rs_writer_event(_rs_writer *w, guint kind, gint64 t_us, gint64 host_us, double value,
                     const char *text, gint64 id);
int _rs_writer_counters(_rs_writer *w, const rs_counters *c, gint64 host_us, double rtt_s,
                        gint64 id);
/* Store the running totals in the session row. */
int _rs_writer_summary(_rs_writer *w);

/* Blob layouts of the per-frame sample tables (little-endian):
 * imu_frame.data   count × (acc int16 ×3, gyr_sum int32 ×3) = 18 B a block
 * mag_frame.data   count × (x, y, z int16)                  =  6 B a sample
 * range_frame.data count × echo_us uint16                   =  2 B a sample */
#define RS_IMU_BLOB_BLOCK 18
#define RS_MAG_BLOB_SAMPLE 6
#define RS_RANGE_BLOB_SAMPLE 2

G_END_DECLS
