/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rigscope-cli delete: remove a session from the library, after asking. */
#include <stdio.h>
#include <string.h>

#include "cli-store.h"
#include "cli.h"

/* Ask on the terminal (the answer is read from the standard input, so a
 * script can pipe it); TRUE for y or yes. */
static gboolean confirm(const RsSessionInfo *s) {
  g_autoptr(GDateTime) t = g_date_time_new_from_unix_local(s->start_us / G_USEC_PER_SEC);
  g_autofree char *when = t ? g_date_time_format(t, "%Y-%m-%d %H:%M:%S") : g_strdup("?");
  g_autofree char *size = g_format_size((guint64)MAX(s->raw_bytes, 0));
  fprintf(stderr,
          "delete session %" G_GINT64_FORMAT " (%s, %.1f s, %" G_GINT64_FORMAT
          " frames, %s%s%s%s)? "
          "It cannot be undone. [y/N] ",
          s->id, when, s->duration_s, s->frames, size, s->port ? ", " : "", s->port ? s->port : "",
          s->notes && *s->notes ? ", notes: " : "");
  if (s->notes && *s->notes)
    fputs(s->notes, stderr);
  fflush(stderr);
  char line[64];
  if (!fgets(line, sizeof line, stdin))
    return FALSE;
  g_strstrip(line);
  return !g_ascii_strcasecmp(line, "y") || !g_ascii_strcasecmp(line, "yes");
}

int rs_cli_delete(int argc, char **argv) {
  g_autofree char *db = NULL;
  gboolean yes = FALSE;
  GOptionEntry entries[] = {
      {"db", 0, 0, G_OPTION_ARG_FILENAME, &db,
       "Library file (default $RIGSCOPE_DB, else $XDG_DATA_HOME/rigscope/rigscope.db)", "F"},
      {"yes", 'y', 0, G_OPTION_ARG_NONE, &yes, "Delete without asking", NULL},
      {NULL}};
  if (!rs_cli_parse_options(&argc, &argv, "SESSION - remove a session from the library", entries,
                            "SESSION is its number (rigscope-cli sessions lists them) or 'last'.\n"
                            "It asks first (the answer is read from the standard input)\n"
                            "unless --yes is given. A session being recorded is not deleted."))
    return RS_EXIT_USAGE;
  if (argc != 2) {
    rs_cli_error("delete needs one SESSION (see 'rigscope-cli delete --help')");
    return RS_EXIT_USAGE;
  }
  gint64 id = 0;
  int code = RS_EXIT_RUNTIME;
  g_autoptr(RsStore) store = rs_cli_open_session(db, argv[1], RS_STORE_OPEN_NO_CREATE, &id, &code);
  if (!store)
    return code;
  g_autoptr(GError) error = NULL;
  g_autoptr(RsSessionInfo) info = rs_store_get_session(store, id, &error);
  if (!info) {
    rs_cli_error("%s", error->message);
    return RS_EXIT_RUNTIME;
  }
  if (rs_store_session_is_recording(store, id)) {
    rs_cli_error("session %" G_GINT64_FORMAT " is being recorded: stop the recording first", id);
    return RS_EXIT_RUNTIME;
  }
  if (!yes && !confirm(info)) {
    fputc('\n', stderr);
    rs_cli_error("session %" G_GINT64_FORMAT " was not deleted (answer y to delete it, or give "
                 "--yes)",
                 id);
    return RS_EXIT_RUNTIME;
  }
  if (!rs_store_delete_session(store, id, &error)) {
    rs_cli_error("%s", error->message);
    return RS_EXIT_RUNTIME;
  }
  printf("session %" G_GINT64_FORMAT " deleted from %s\n", id, rs_store_get_path(store));
  return RS_EXIT_OK;
}
