/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rigscope-cli: opening the library and finding sessions (cli-store.h). */
#include "cli-store.h"

#include "cli.h"

RsStore *rs_cli_open_library(const char *db, RsStoreOpenFlags flags) {
  g_autoptr(GError) error = NULL;
  g_autofree char *path = rs_store_resolve_path(db);
  RsStore *store = rs_store_open(path, flags, &error);
  if (!store)
    rs_cli_error("%s", error->message);
  return store;
}

gint64 rs_cli_find_session(RsStore *store, const char *spec, int *exit_code) {
  g_autoptr(GError) error = NULL;
  gint64 id = rs_store_find_session(store, spec, &error);
  if (!id) {
    rs_cli_error("%s", error->message);
    *exit_code = error->code == RS_STORE_ERROR_INVALID ? RS_EXIT_USAGE : RS_EXIT_RUNTIME;
  }
  return id;
}

RsStore *rs_cli_open_session(const char *db, const char *spec, RsStoreOpenFlags flags, gint64 *id,
                             int *exit_code) {
  *id = 0;
  *exit_code = RS_EXIT_RUNTIME;
  RsStore *store = rs_cli_open_library(db, flags);
  if (store && !(*id = rs_cli_find_session(store, spec, exit_code)))
    g_clear_object(&store);
  return store;
}

static void write_time(rs_json_writer *w, const char *key, gint64 us) {
  rs_json_key(w, key);
  g_autoptr(GDateTime) t = us ? g_date_time_new_from_unix_utc(us / G_USEC_PER_SEC) : NULL;
  g_autofree char *text = t ? g_date_time_format_iso8601(t) : NULL;
  rs_json_write_string_or_null(w, text);
}

void rs_cli_session_json(rs_json_writer *w, const RsSessionInfo *s) {
  rs_json_key(w, "id");
  rs_json_write_int(w, s->id);
  write_time(w, "start", s->start_us);
  write_time(w, "end", s->end_us);
  rs_json_key(w, "duration_s");
  rs_json_write_number(w, s->duration_s);
  rs_json_key(w, "origin");
  rs_json_write_string(w, s->origin);
  rs_json_key(w, "port");
  rs_json_write_string_or_null(w, s->port);
  rs_json_key(w, "baud");
  rs_json_write_int(w, s->baud);
  rs_json_key(w, "usb_serial");
  rs_json_write_string_or_null(w, s->usb_serial);
  rs_json_key(w, "fw_version");
  rs_json_write_string_or_null(w, s->fw_version);
  rs_json_key(w, "notes");
  rs_json_write_string_or_null(w, s->notes);
  rs_json_key(w, "axes");
  rs_json_write_string(w, s->axes);
  rs_json_key(w, "raw_bytes");
  rs_json_write_int(w, s->raw_bytes);
}
