/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Sessions' locations (schema version 3): stored by a recording, read,
 * set and cleared, refused when impossible; a version 2 library still
 * opens read-only (its sessions have no location) and is upgraded by the
 * first writer, its sessions kept.
 */
#include <math.h>
#include <sqlite3.h>
#include <stdlib.h>
#include <string.h>

#include "rs-recorder.h"
#include "rs-store.h"

static char *tmpdir;

static char *tmp_path(const char *name) { return g_build_filename(tmpdir, name, NULL); }

static gint64 record(const char *db, const RsLocation *where) {
  RsSessionParams p = {.origin = "live", .port = "/dev/x", .notes = "n", .location = where};
  g_autoptr(GError) error = NULL;
  RsRecorder *r = rs_recorder_new_sync(db, &p, &error);
  g_assert_no_error(error);
  gint64 id = rs_recorder_get_session(r);
  g_assert_true(rs_recorder_finish(r, &error));
  g_assert_no_error(error);
  return id;
}

static gint64 user_version(const char *db) {
  sqlite3 *h = NULL;
  g_assert_cmpint(sqlite3_open_v2(db, &h, SQLITE_OPEN_READONLY, NULL), ==, SQLITE_OK);
  sqlite3_stmt *st = NULL;
  sqlite3_prepare_v2(h, "PRAGMA user_version", -1, &st, NULL);
  g_assert_cmpint(sqlite3_step(st), ==, SQLITE_ROW);
  gint64 v = sqlite3_column_int64(st, 0);
  sqlite3_finalize(st);
  sqlite3_close(h);
  return v;
}

static void stored_and_set(void) {
  g_autofree char *db = tmp_path("loc.db");
  RsLocation here = {TRUE, 51.4779, -0.0015, 45};
  gint64 a = record(db, &here), b = record(db, NULL);
  g_assert_cmpint(user_version(db), ==, RS_STORE_SCHEMA_VERSION);
  g_autoptr(GError) error = NULL;
  g_autoptr(RsStore) store = rs_store_open(db, RS_STORE_OPEN_DEFAULT, &error);
  g_assert_no_error(error);
  RsLocation got;
  g_assert_true(rs_store_get_session_location(store, a, &got, &error));
  g_assert_true(got.known);
  g_assert_cmpfloat(got.lat_deg, ==, 51.4779);
  g_assert_cmpfloat(got.lon_deg, ==, -0.0015);
  g_assert_cmpfloat(got.height_m, ==, 45);
  g_assert_true(rs_store_get_session_location(store, b, &got, &error));
  g_assert_false(got.known);
  /* set afterwards, and cleared */
  RsLocation there = {TRUE, -33.9, 151.2, 0};
  g_assert_true(rs_store_set_session_location(store, b, &there, &error));
  g_assert_true(rs_store_get_session_location(store, b, &got, &error));
  g_assert_true(got.known && got.lat_deg == -33.9 && got.lon_deg == 151.2);
  RsLocation none = {FALSE, 0, 0, 0};
  g_assert_true(rs_store_set_session_location(store, a, &none, &error));
  g_assert_true(rs_store_get_session_location(store, a, &got, &error));
  g_assert_false(got.known);
  /* refused: impossible places, sessions that do not exist */
  RsLocation bad = {TRUE, 91, 0, 0};
  g_assert_false(rs_store_set_session_location(store, a, &bad, &error));
  g_assert_error(error, RS_STORE_ERROR, RS_STORE_ERROR_INVALID);
  g_clear_error(&error);
  bad = (RsLocation){TRUE, 0, NAN, 0};
  g_assert_false(rs_store_set_session_location(store, a, &bad, &error));
  g_clear_error(&error);
  g_assert_false(rs_store_set_session_location(store, 99, &there, &error));
  g_assert_error(error, RS_STORE_ERROR, RS_STORE_ERROR_NOT_FOUND);
  g_clear_error(&error);
  g_assert_false(rs_store_get_session_location(store, 99, &got, &error));
  g_assert_error(error, RS_STORE_ERROR, RS_STORE_ERROR_NOT_FOUND);
  g_clear_error(&error);
  /* a read-only store cannot set one */
  g_autoptr(RsStore) ro = rs_store_open(db, RS_STORE_OPEN_READ_ONLY, &error);
  g_assert_no_error(error);
  g_assert_false(rs_store_set_session_location(ro, b, &there, &error));
  g_assert_error(error, RS_STORE_ERROR, RS_STORE_ERROR_READ_ONLY);
}

/* A library as version 2 wrote it: the current one without the location
 * columns. */
static void make_v2(const char *db) {
  RsLocation here = {TRUE, 10, 20, 30};
  record(db, &here);
  sqlite3 *h = NULL;
  g_assert_cmpint(sqlite3_open(db, &h), ==, SQLITE_OK);
  g_assert_cmpint(sqlite3_exec(h,
                               "ALTER TABLE session DROP COLUMN lat_deg;"
                               "ALTER TABLE session DROP COLUMN lon_deg;"
                               "ALTER TABLE session DROP COLUMN height_m;"
                               "PRAGMA user_version = 2;",
                               NULL, NULL, NULL),
                  ==, SQLITE_OK);
  sqlite3_close(h);
}

static void older_library(void) {
  g_autofree char *db = tmp_path("v2.db");
  make_v2(db);
  g_assert_cmpint(user_version(db), ==, 2);
  /* read-only: it opens as it is, its session has no location */
  g_autoptr(GError) error = NULL;
  RsStore *ro = rs_store_open(db, RS_STORE_OPEN_READ_ONLY, &error);
  g_assert_no_error(error);
  g_autoptr(GPtrArray) list = rs_store_list_sessions(ro, &error);
  g_assert_no_error(error);
  g_assert_cmpuint(list->len, ==, 1);
  RsLocation got = {TRUE, 1, 1, 1};
  g_assert_true(rs_store_get_session_location(ro, 1, &got, &error));
  g_assert_no_error(error);
  g_assert_false(got.known);
  g_assert_false(rs_store_get_session_location(ro, 5, &got, &error));
  g_assert_error(error, RS_STORE_ERROR, RS_STORE_ERROR_NOT_FOUND);
  g_clear_error(&error);
  g_object_unref(ro);
  g_assert_cmpint(user_version(db), ==, 2);
  /* the first writer upgrades it: the session kept, a location settable */
  g_autoptr(RsStore) rw = rs_store_open(db, RS_STORE_OPEN_DEFAULT, &error);
  g_assert_no_error(error);
  g_assert_cmpint(user_version(db), ==, 3);
  g_autoptr(RsSessionInfo) info = rs_store_get_session(rw, 1, &error);
  g_assert_no_error(error);
  g_assert_cmpstr(info->notes, ==, "n");
  g_assert_true(rs_store_get_session_location(rw, 1, &got, &error));
  g_assert_false(got.known);
  RsLocation here = {TRUE, 48.85, 2.35, 35};
  g_assert_true(rs_store_set_session_location(rw, 1, &here, &error));
  /* and a new recording into it stores its own */
  gint64 id = record(db, &here);
  g_assert_true(rs_store_get_session_location(rw, id, &got, &error));
  g_assert_true(got.known && got.lat_deg == 48.85);
}

int main(int argc, char **argv) {
  g_test_init(&argc, &argv, NULL);
  tmpdir = g_dir_make_tmp("rs-test-store-loc-XXXXXX", NULL);
  g_assert_nonnull(tmpdir);
  g_test_add_func("/store/location/stored-and-set", stored_and_set);
  g_test_add_func("/store/location/older-library", older_library);
  int rc = g_test_run();
  g_autofree char *cmd = g_strdup_printf("rm -rf '%s'", tmpdir);
  if (system(cmd) != 0)
    g_warning("could not remove %s", tmpdir);
  return rc;
}
