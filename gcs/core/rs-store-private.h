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
gboolean _rs_db_error(GError **error, sqlite3 *db, int rc, const char *path,
                      const char *doing);

/* Prepare sql or set *error. */
sqlite3_stmt *_rs_db_prepare(sqlite3 *db, const char *sql, const char *path,
                             GError **error);

/* Run SQL without results (no parameters). */
gboolean _rs_db_exec(sqlite3 *db, const char *sql, const char *path, GError **error);

/* The store's connection (for rs-store-read.c). */
sqlite3 *_rs_store_db(RsStore *self);

G_END_DECLS
