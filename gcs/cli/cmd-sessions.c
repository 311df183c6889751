/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rigscope-cli sessions: the sessions in the library. */
#include <stdio.h>

#include "cli-store.h"
#include "cli.h"

static char *format_time(gint64 us) {
  g_autoptr(GDateTime) t = g_date_time_new_from_unix_local((us) / G_USEC_PER_SEC);
  return t ? g_date_time_format(t, "%Y-%m-%d %H:%M:%S") : g_strdup("?");
}

int rs_cli_sessions(int argc, char **argv) {
  g_autofree char *db = NULL;
  gboolean json = FALSE;
  GOptionEntry entries[] = {
      {"db", 0, 0, G_OPTION_ARG_FILENAME, &db,
       "Library file (default $RIGSCOPE_DB, else $XDG_DATA_HOME/rigscope/rigscope.db)", "F"},
      {"json", 0, 0, G_OPTION_ARG_NONE, &json, "Print JSON instead of a table", NULL},
      {NULL}};
  if (!rs_cli_parse_options(
          &argc, &argv, "- list the recorded sessions", entries,
          "One line per session: number, start (local time), length of rig time,\n"
          "frames stored, port, notes. A session without an end was interrupted\n"
          "(or is still recording). Use the number with info, replay and export.") ||
      !rs_cli_no_arguments(argc, argv) || !rs_cli_check_db(db))
    return RS_EXIT_USAGE;
  g_autoptr(GError) error = NULL;
  g_autoptr(RsStore) store = rs_cli_open_library(db, RS_STORE_OPEN_READ_ONLY);
  if (!store)
    return RS_EXIT_RUNTIME;
  g_autoptr(GPtrArray) list = rs_store_list_sessions(store, &error);
  if (!list) {
    rs_cli_error("%s", error->message);
    return RS_EXIT_RUNTIME;
  }
  if (json) {
    rs_strbuf b = RS_STRBUF_INIT;
    rs_json_writer w;
    rs_json_writer_init(&w, &b, true);
    rs_json_begin_array(&w);
    for (guint i = 0; i < list->len; i++) {
      const RsSessionInfo *s = list->pdata[i];
      rs_json_begin_object(&w);
      rs_cli_session_json(&w, s);
      rs_json_key(&w, "frames");
      rs_json_write_int(&w, s->frames);
      rs_json_end_object(&w);
    }
    rs_json_end_array(&w);
    rs_json_writer_finish(&w);
    rs_cli_print_json(&b);
    return RS_EXIT_OK;
  }
  if (list->len == 0) {
    printf("no sessions in %s yet: record one with 'rigscope-cli record --port P'\n",
           rs_store_get_path(store));
    return RS_EXIT_OK;
  }
  printf("%5s  %-19s  %10s  %8s  %-16s  %s\n", "ID", "START", "LENGTH", "FRAMES", "PORT", "NOTES");
  for (guint i = 0; i < list->len; i++) {
    const RsSessionInfo *s = list->pdata[i];
    g_autofree char *start = format_time(s->start_us);
    char len[32];
    g_snprintf(len, sizeof len, "%.1f s%s", s->duration_s, s->end_us ? "" : "*");
    g_autofree char *port = rs_cli_printable(s->port), *notes = rs_cli_printable(s->notes);
    printf("%5" G_GINT64_FORMAT "  %-19s  %10s  %8" G_GINT64_FORMAT "  %-16s  %s\n", s->id, start,
           len, s->frames, port ? port : "-", notes ? notes : "");
  }
  gboolean open_ended = FALSE;
  for (guint i = 0; i < list->len; i++)
    open_ended |= ((const RsSessionInfo *)list->pdata[i])->end_us == 0;
  if (open_ended)
    printf("* no end recorded: interrupted (or still recording)\n");
  return RS_EXIT_OK;
}
