/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Where each session was recorded: the session row's lat_deg, lon_deg,
 * height_m (schema version 3; NULL when unknown), its migration from
 * version 2, and reading and setting it. A version 2 library opened
 * read-only has no such columns: its sessions read as without a location.
 */
#include "rs-store-private.h"

#include <math.h>
#include <string.h>

int _rs_store_migrate_v2_to_v3(sqlite3 *db) {
  return sqlite3_exec(db, SCHEMA_V3_LOCATION, NULL, NULL, NULL);
}

int _rs_store_write_location(sqlite3 *db, gint64 session, const RsLocation *where) {
  sqlite3_stmt *st = NULL;
  int rc = sqlite3_prepare_v2(db,
                              "UPDATE session SET lat_deg = ?1, lon_deg = ?2, height_m = ?3"
                              " WHERE id = ?4",
                              -1, &st, NULL);
  if (rc != SQLITE_OK)
    return rc;
  for (int k = 0; k < 3; k++) {
    double v = k == 0 ? where->lat_deg : k == 1 ? where->lon_deg : where->height_m;
    if (where->known)
      sqlite3_bind_double(st, k + 1, v);
    else
      sqlite3_bind_null(st, k + 1);
  }
  sqlite3_bind_int64(st, 4, session);
  rc = sqlite3_step(st);
  sqlite3_finalize(st);
  return rc == SQLITE_DONE ? SQLITE_OK : rc;
}

static gboolean valid(const RsLocation *w, GError **error) {
  if (!w->known)
    return TRUE;
  if (isfinite(w->lat_deg) && fabs(w->lat_deg) <= 90 && isfinite(w->lon_deg) &&
      fabs(w->lon_deg) <= 360 && isfinite(w->height_m) && fabs(w->height_m) <= 1e8)
    return TRUE;
  g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_INVALID,
              "a location is a latitude within 90 degrees, a longitude within 360 and a "
              "height in metres");
  return FALSE;
}

gboolean rs_store_set_session_location(RsStore *self, gint64 id, const RsLocation *where,
                                       GError **error) {
  g_return_val_if_fail(RS_IS_STORE(self), FALSE);
  if (!valid(where, error))
    return FALSE;
  if (rs_store_is_read_only(self)) {
    g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_READ_ONLY, "%s was opened read-only",
                rs_store_get_path(self));
    return FALSE;
  }
  sqlite3 *db = _rs_store_db(self);
  int rc = _rs_store_write_location(db, id, where);
  if (rc != SQLITE_OK)
    return _rs_db_error(error, db, rc, rs_store_get_path(self), "storing a session's location");
  if (sqlite3_changes(db) == 0) {
    g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_NOT_FOUND,
                "there is no session %" G_GINT64_FORMAT " in %s", id, rs_store_get_path(self));
    return FALSE;
  }
  return TRUE;
}

gboolean rs_store_get_session_location(RsStore *self, gint64 id, RsLocation *out, GError **error) {
  g_return_val_if_fail(RS_IS_STORE(self), FALSE);
  memset(out, 0, sizeof *out);
  sqlite3 *db = _rs_store_db(self);
  sqlite3_stmt *st = NULL;
  int rc = sqlite3_prepare_v2(db, "SELECT lat_deg, lon_deg, height_m FROM session WHERE id = ?1",
                              -1, &st, NULL);
  if (rc != SQLITE_OK) {
    /* a version 2 library opened read-only: no location columns yet */
    sqlite3_stmt *v = NULL;
    gint64 version = 0;
    if (sqlite3_prepare_v2(db, "PRAGMA user_version", -1, &v, NULL) == SQLITE_OK &&
        sqlite3_step(v) == SQLITE_ROW)
      version = sqlite3_column_int64(v, 0);
    sqlite3_finalize(v);
    if (version < 3) {
      g_autoptr(RsSessionInfo) info = rs_store_get_session(self, id, error);
      return info != NULL;
    }
    return _rs_db_error(error, db, rc, rs_store_get_path(self), "reading a session's location");
  }
  sqlite3_bind_int64(st, 1, id);
  rc = sqlite3_step(st);
  if (rc == SQLITE_ROW) {
    out->known =
        sqlite3_column_type(st, 0) != SQLITE_NULL && sqlite3_column_type(st, 1) != SQLITE_NULL;
    if (out->known) {
      out->lat_deg = sqlite3_column_double(st, 0);
      out->lon_deg = sqlite3_column_double(st, 1);
      out->height_m = sqlite3_column_type(st, 2) == SQLITE_NULL ? 0 : sqlite3_column_double(st, 2);
    }
    rc = SQLITE_OK;
  } else if (rc == SQLITE_DONE) {
    sqlite3_finalize(st);
    g_set_error(error, RS_STORE_ERROR, RS_STORE_ERROR_NOT_FOUND,
                "there is no session %" G_GINT64_FORMAT " in %s (rigscope-cli sessions "
                "lists them)",
                id, rs_store_get_path(self));
    return FALSE;
  }
  sqlite3_finalize(st);
  if (rc != SQLITE_OK)
    return _rs_db_error(error, db, rc, rs_store_get_path(self), "reading a session's location");
  return TRUE;
}
