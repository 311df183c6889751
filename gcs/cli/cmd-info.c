/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rigscope-cli info: one session in detail. */
#include <stdio.h>

#include "cli-store.h"
#include "rs-field-model.h"
#include "cli.h"

static const char *const type_names[RS_MSG_TYPE_COUNT] = {"none",   "imu",  "mag", "range",
                                                          "status", "text", "cmd", "ack"};

/* Frames lost, in % of those sent (stored and lost). */
static double lost_pct_of(const RsSessionStats *st) {
  return st->frames + st->lost_frames > 0
             ? 100.0 * (double)st->lost_frames / (double)(st->frames + st->lost_frames)
             : 0.0;
}

static void location_json(rs_json_writer *w, const RsLocation *loc) {
  if (!loc->known) {
    rs_json_write_null(w);
    return;
  }
  rs_json_begin_object(w);
  rs_json_key(w, "lat_deg");
  rs_json_write_number(w, loc->lat_deg);
  rs_json_key(w, "lon_deg");
  rs_json_write_number(w, loc->lon_deg);
  rs_json_key(w, "height_m");
  rs_json_write_number(w, loc->height_m);
  rs_json_end_object(w);
}

/* The counts, as keys of the session's object. */
static void stats_json(rs_json_writer *w, const RsSessionStats *st) {
  rs_json_key(w, "frames");
  rs_json_write_int(w, st->frames);
  rs_json_key(w, "frames_per_type");
  rs_json_begin_object(w);
  for (int t = 1; t < RS_MSG_TYPE_COUNT; t++) {
    rs_json_key(w, type_names[t]);
    rs_json_write_int(w, st->frames_per_type[t]);
  }
  rs_json_end_object(w);
  rs_json_key(w, "samples");
  rs_json_begin_object(w);
  for (int k = 0; k < RS_SAMPLE_KIND_COUNT; k++) {
    rs_json_key(w, rs_sample_kind_name((unsigned)k));
    rs_json_write_int(w, st->samples[k]);
  }
  rs_json_end_object(w);
  rs_json_key(w, "lost_frames");
  rs_json_write_int(w, st->lost_frames);
  rs_json_key(w, "lost_pct");
  rs_json_write_number(w, lost_pct_of(st));
  rs_json_key(w, "integrity_failures");
  rs_json_write_int(w, st->integrity_failures);
  rs_json_key(w, "bytes_in");
  rs_json_write_int(w, st->bytes_in);
  rs_json_key(w, "rig_restarts");
  rs_json_write_int(w, st->restarts);
  rs_json_key(w, "gaps");
  rs_json_write_int(w, st->gaps);
  rs_json_key(w, "gaps_unclosed");
  rs_json_write_int(w, st->gaps_unclosed);
  rs_json_key(w, "gap_total_s");
  rs_json_write_number(w, st->gap_total_s);
  rs_json_key(w, "gap_max_s");
  rs_json_write_number(w, st->gap_max_s);
  rs_json_key(w, "wrong_baud_events");
  rs_json_write_int(w, st->wrong_baud_events);
  rs_json_key(w, "rig_frames_sent");
  rs_json_write_int(w, st->rig_frames_sent);
  rs_json_key(w, "rig_tx_dropped");
  rs_json_write_int(w, st->rig_tx_dropped);
}

static void print_json(const RsSessionInfo *s, const RsSessionStats *st, const RsLocation *loc) {
  rs_strbuf b = RS_STRBUF_INIT;
  rs_json_writer w;
  rs_json_writer_init(&w, &b, true);
  rs_json_begin_object(&w);
  rs_cli_session_json(&w, s);
  rs_json_key(&w, "ended");
  rs_json_write_bool(&w, s->end_us != 0);
  rs_json_key(&w, "location");
  location_json(&w, loc);
  stats_json(&w, st);
  rs_json_end_object(&w);
  rs_json_writer_finish(&w);
  rs_cli_print_json(&b);
}

/* Where the rig was, and the Earth's field there at the session's start. */
static void print_location(const RsSessionInfo *s, const RsLocation *loc) {
  if (!loc->known) {
    printf("  location         none: its headings are magnetic\n");
    return;
  }
  rs_geo_location w = {loc->lat_deg, loc->lon_deg, loc->height_m};
  char where[100];
  rs_geo_location_format(&w, where, sizeof where);
  printf("  location         %s", where);
  rs_wmm_field f;
  const rs_wmm_model *m = rs_field_model_get(NULL);
  if (m && rs_field_at(&w, s->start_us, &f, NULL))
    printf(" (%s then: declination %+.2f deg, inclination %.2f deg, %.1f uT)", m->name,
           f.declination_deg, f.inclination_deg, f.total_uT);
  printf("\n");
}

/* What the session is: when, how long, from where, with which firmware. */
static void print_header(const RsSessionInfo *s, const RsLocation *loc) {
  g_autoptr(GDateTime) start = g_date_time_new_from_unix_local(s->start_us / G_USEC_PER_SEC);
  g_autofree char *start_txt = start ? g_date_time_format_iso8601(start) : g_strdup("?");
  /* what the library holds may hold anything: shown escaped */
  g_autofree char *origin = rs_cli_printable(s->origin), *port = rs_cli_printable(s->port);
  g_autofree char *fw = rs_cli_printable(s->fw_version), *notes = rs_cli_printable(s->notes);
  g_autofree char *axes = rs_cli_printable(s->axes);
  printf("session %" G_GINT64_FORMAT " (%s)%s\n", s->id, origin,
         s->end_us ? "" : "  [no end recorded: interrupted or still recording]");
  printf("  start            %s\n", start_txt);
  printf("  length           %.3f s of rig time\n", s->duration_s);
  /* an import knows no baud unless it was told one */
  if (s->baud)
    printf("  port             %s at %u baud\n", port ? port : "-", s->baud);
  else
    printf("  port             %s (baud not recorded)\n", port ? port : "-");
  printf("  firmware         %s\n", fw ? fw : "-");
  printf("  axes             %s\n", axes);
  print_location(s, loc);
  if (notes)
    printf("  notes            %s\n", notes);
}

/* What came in, what was lost, and what the rig reported. */
static void print_counts(const RsSessionInfo *s, const RsSessionStats *st) {
  printf("  frames           %" G_GINT64_FORMAT, st->frames);
  const char *sep = " (";
  for (int t = 1; t < RS_MSG_TYPE_COUNT; t++) {
    if (!st->frames_per_type[t])
      continue;
    printf("%s%s %" G_GINT64_FORMAT, sep, type_names[t], st->frames_per_type[t]);
    sep = ", ";
  }
  printf("%s\n", st->frames ? ")" : "");
  printf("  samples          imu %" G_GINT64_FORMAT ", mag %" G_GINT64_FORMAT
         ", range %" G_GINT64_FORMAT "\n",
         st->samples[RS_SAMPLE_IMU], st->samples[RS_SAMPLE_MAG], st->samples[RS_SAMPLE_RANGE]);
  printf("  lost frames      %" G_GINT64_FORMAT " (%.2f %%)\n", st->lost_frames, lost_pct_of(st));
  printf("  integrity fails  %" G_GINT64_FORMAT "\n", st->integrity_failures);
  printf("  bytes received   %" G_GINT64_FORMAT "\n", st->bytes_in ? st->bytes_in : s->raw_bytes);
  printf("  gaps             %u (%.2f s in all, longest %.2f s", st->gaps, st->gap_total_s,
         st->gap_max_s);
  if (st->gaps_unclosed)
    printf("; %u without reconnection, e.g. the port gone at the end", st->gaps_unclosed);
  printf(")\n");
  if (st->restarts)
    printf("  rig restarts     %" G_GINT64_FORMAT "\n", st->restarts);
  if (st->wrong_baud_events)
    printf("  wrong baud       %u warnings: bytes without valid frames (check the baud)\n",
           st->wrong_baud_events);
  if (st->samples[RS_SAMPLE_STATUS])
    printf("  rig reports      %" G_GINT64_FORMAT " frames queued, %" G_GINT64_FORMAT
           " dropped (UART ring full)\n",
           st->rig_frames_sent, st->rig_tx_dropped);
}

int rs_cli_info(int argc, char **argv) {
  g_autofree char *db = NULL;
  gboolean json = FALSE;
  GOptionEntry entries[] = {
      {"db", 0, 0, G_OPTION_ARG_FILENAME, &db,
       "Library file (default $RIGSCOPE_DB, else $XDG_DATA_HOME/rigscope/rigscope.db)", "F"},
      {"json", 0, 0, G_OPTION_ARG_NONE, &json, "Print JSON", NULL},
      {NULL}};
  if (!rs_cli_parse_options(
          &argc, &argv, "SESSION - describe a session", entries,
          "SESSION is a number from 'rigscope-cli sessions', or 'last'.\n"
          "Shows the length, frames stored per message type, frames lost (sequence\n"
          "gaps), integrity failures (rejected candidate frames), the gaps when the\n"
          "port was gone, and what the rig itself reported."))
    return RS_EXIT_USAGE;
  if (!rs_cli_check_db(db))
    return RS_EXIT_USAGE;
  if (argc != 2) {
    rs_cli_error(argc < 2 ? "info needs a SESSION (see 'rigscope-cli info --help')"
                          : "info takes one SESSION (see 'rigscope-cli info --help')");
    return RS_EXIT_USAGE;
  }
  g_autoptr(GError) error = NULL;
  gint64 id;
  int rc;
  g_autoptr(RsStore) store = rs_cli_open_session(db, argv[1], RS_STORE_OPEN_READ_ONLY, &id, &rc);
  if (!store)
    return rc;
  g_autoptr(RsSessionInfo) s = rs_store_get_session(store, id, &error);
  RsSessionStats st;
  RsLocation loc;
  if (!s || !rs_store_get_session_stats(store, id, &st, &error) ||
      !rs_store_get_session_location(store, id, &loc, &error)) {
    rs_cli_error("%s", error->message);
    return RS_EXIT_RUNTIME;
  }
  if (json) {
    print_json(s, &st, &loc);
  } else {
    print_header(s, &loc);
    print_counts(s, &st);
  }
  return RS_EXIT_OK;
}
