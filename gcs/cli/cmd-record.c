/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rigscope-cli record: record the rig's link into the library. */
#include <glib-unix.h>
#include <math.h>
#include <stdio.h>
#include <unistd.h>

#include "cli-location.h"
#include "cli.h"
#include "rs-link.h"
#include "rs-store.h"

typedef struct {
  GMainLoop *loop;
  RsLinkSource *link;
  gboolean tty;
  gboolean failed; /* the recording failed (disk full...) */
  char *stop_reason;
  gint64 start_us;
  RsLinkHealth last;
  gboolean counters_shown;
} record_ctx;

static gboolean on_signal(gpointer data) {
  record_ctx *c = data;
  if (!c->stop_reason)
    c->stop_reason = g_strdup("interrupted");
  g_main_loop_quit(c->loop);
  return G_SOURCE_CONTINUE;
}

static gboolean on_duration(gpointer data) {
  record_ctx *c = data;
  if (!c->stop_reason)
    c->stop_reason = g_strdup("duration reached");
  g_main_loop_quit(c->loop);
  return G_SOURCE_REMOVE;
}

static void clear_line(record_ctx *c) {
  if (c->tty && c->counters_shown) {
    fputs("\r\033[K", stdout);
    fflush(stdout);
    c->counters_shown = FALSE;
  }
}

static void on_error(GObject *obj, GParamSpec *ps, gpointer data) {
  record_ctx *c = data;
  const GError *e = rs_source_get_error(RS_SOURCE(obj));
  if (!e)
    return;
  clear_line(c);
  rs_cli_error("%s", e->message);
  if (e->domain == RS_STORE_ERROR) {
    /* the recording stopped by itself: nothing more can be written */
    c->failed = TRUE;
    if (!c->stop_reason)
      c->stop_reason = g_strdup("recording failed");
    g_main_loop_quit(c->loop);
  }
}

/* Say when the port comes back; the loss itself arrives as an error. */
static void on_samples(RsSource *src, const rs_sample *s, guint n, gpointer data) {
  record_ctx *c = data;
  for (guint i = 0; i < n; i++) {
    if (s[i].kind != RS_SAMPLE_EVENT)
      continue;
    const rs_event_sample *e = &s[i].u.event;
    if (e->kind == RS_EVENT_RECONNECTED) {
      clear_line(c);
      rs_cli_error("reconnected to %s after %.1f s", e->text, e->value);
    } else if (e->kind == RS_EVENT_RIG_RESTART) {
      clear_line(c);
      rs_cli_error("%s", e->text);
    }
  }
}

static void on_health(RsSource *src, gpointer data) {
  record_ctx *c = data;
  rs_source_get_health(src, &c->last);
  if (!c->tty)
    return;
  const RsLinkHealth *h = &c->last;
  double el = (g_get_monotonic_time() - c->start_us) * 1e-6;
  char rtt[32];
  if (isnan(h->rtt_s))
    g_strlcpy(rtt, "-", sizeof rtt);
  else
    g_snprintf(rtt, sizeof rtt, "%.0f ms", h->rtt_s * 1e3);
  printf("\r\033[K%7.1f s  %s  frames %" G_GUINT64_FORMAT " (%.1f/s)  lost %" G_GUINT64_FORMAT
         " (%.1f%%)  bad %" G_GUINT64_FORMAT "  rtt %s  reconnects %u",
         el, rs_source_state_name(rs_source_get_state(src)), h->frames_ok, h->frames_per_s,
         h->lost_frames, h->lost_pct, h->integrity_failures, rtt, h->reconnects);
  fflush(stdout);
  c->counters_shown = TRUE;
}

int rs_cli_record(int argc, char **argv) {
  g_autofree char *port = NULL, *db = NULL, *note = NULL, *axes = NULL, *location = NULL;
  gint baud = RS_LINK_BAUD_DEFAULT;
  gdouble duration = 0;
  gboolean quiet = FALSE;
  GOptionEntry entries[] = {
      {"port", 'p', 0, G_OPTION_ARG_FILENAME, &port, "Serial port or pty (required)", "P"},
      {"baud", 'b', 0, G_OPTION_ARG_INT, &baud, "Baud rate (default 9600)", "B"},
      {"db", 0, 0, G_OPTION_ARG_FILENAME, &db,
       "Library file (default $RIGSCOPE_DB, else $XDG_DATA_HOME/rigscope/rigscope.db)", "F"},
      {"duration", 'd', 0, G_OPTION_ARG_DOUBLE, &duration,
       "Stop after S seconds (default: until Ctrl-C)", "S"},
      {"note", 'n', 0, G_OPTION_ARG_STRING, &note, "Notes stored with the session", "TEXT"},
      {"axes", 0, 0, G_OPTION_ARG_STRING, &axes, "Chip to body axis mapping (default x,-y,-z)",
       "MAP"},
      {"location", 'l', 0, G_OPTION_ARG_STRING, &location,
       "Where the rig is, stored with the session (default $RIGSCOPE_LOCATION)", "LAT,LON[,H]"},
      {"quiet", 'q', 0, G_OPTION_ARG_NONE, &quiet, "No live counters even on a terminal", NULL},
      {NULL}};
  gboolean ok = rs_cli_parse_options(
      &argc, &argv, "- record the rig's link as a new session", entries,
      "Opens the port (8N1), records every frame, the raw bytes and the link events\n"
      "until Ctrl-C, SIGTERM or --duration. A lost port is retried and the gap\n"
      "recorded. Live counters are shown when stdout is a terminal; the last line\n"
      "names the session.\n\n"
      "Example: rigscope-cli record --port /tmp/rig0 --duration 30 --note 'bench'");
  if (!ok)
    return RS_EXIT_USAGE;
  if (!port) {
    rs_cli_error("record needs --port P (rigscope-cli ports lists them)");
    return RS_EXIT_USAGE;
  }
  if (!rs_cli_no_arguments(argc, argv) || !rs_cli_check_db(db))
    return RS_EXIT_USAGE;
  if (baud <= 0 || duration < 0 || !isfinite(duration)) {
    rs_cli_error("--baud must be positive and --duration not negative");
    return RS_EXIT_USAGE;
  }

  g_autoptr(GError) error = NULL;
  rs_cli_location loc;
  if (!rs_cli_location_get(location, &loc))
    return RS_EXIT_USAGE;
  g_autoptr(RsLinkSource) link = rs_link_source_new(port, (guint)baud);
  if (axes && !rs_link_source_set_axes(link, axes, &error)) {
    rs_cli_error("%s", error->message);
    return RS_EXIT_USAGE;
  }
  if (loc.have) {
    RsLocation l = {TRUE, loc.where.lat_deg, loc.where.lon_deg, loc.where.height_m};
    rs_link_source_set_location(link, &l);
  }
  /* recording first, so nothing the rig sends right after the open is
   * missed; a port that cannot be opened leaves no empty session behind */
  gint64 session = 0;
  g_autofree char *path = rs_store_resolve_path(db);
  if (!rs_link_source_start_recording(link, path, note, &session, &error)) {
    rs_cli_error("%s", error->message);
    return RS_EXIT_RUNTIME;
  }
  if (!rs_link_source_start(link, &error)) {
    rs_cli_error("%s", error->message);
    rs_link_source_stop_recording(link, NULL);
    g_autoptr(RsStore) store = rs_store_open(path, RS_STORE_OPEN_NO_CREATE, NULL);
    if (store)
      rs_store_delete_session(store, session, NULL);
    return RS_EXIT_RUNTIME;
  }

  record_ctx c = {
      .loop = g_main_loop_new(NULL, FALSE),
      .link = link,
      .tty = !quiet && isatty(STDOUT_FILENO),
      .start_us = g_get_monotonic_time(),
  };
  g_signal_connect(link, "notify::error", G_CALLBACK(on_error), &c);
  g_signal_connect(link, "health", G_CALLBACK(on_health), &c);
  g_signal_connect(link, "samples", G_CALLBACK(on_samples), &c);
  guint s1 = g_unix_signal_add(SIGINT, on_signal, &c);
  guint s2 = g_unix_signal_add(SIGTERM, on_signal, &c);
  guint s3 = g_unix_signal_add(SIGHUP, on_signal, &c);
  guint timer = duration > 0 ? g_timeout_add((guint)(duration * 1000), on_duration, &c) : 0;
  if (c.tty)
    printf("recording %s at %d baud into %s (session %" G_GINT64_FORMAT "); Ctrl-C stops\n", port,
           baud, path, session);
  if (c.tty && loc.have) {
    char where[100];
    rs_geo_location_format(&loc.where, where, sizeof where);
    printf("location %s (%s) stored with the session\n", where, loc.source);
  } else if (c.tty) {
    printf("no location (--location or $RIGSCOPE_LOCATION): its headings stay magnetic\n");
  }
  g_main_loop_run(c.loop);
  if (timer && c.stop_reason && !g_str_equal(c.stop_reason, "duration reached"))
    g_source_remove(timer);
  g_source_remove(s1);
  g_source_remove(s2);
  g_source_remove(s3);

  /* quiet from here: the port going away now is expected */
  g_signal_handlers_disconnect_by_data(link, &c);
  RsLinkHealth h;
  rs_source_get_health(RS_SOURCE(link), &h);
  g_autoptr(GError) stop_err = NULL;
  gboolean rec_ok = rs_link_source_stop_recording(link, &stop_err) && !c.failed;
  rs_link_source_stop(link);
  clear_line(&c);
  if (stop_err && !c.failed)
    rs_cli_error("%s", stop_err->message);

  /* the summary is what the library holds */
  RsSessionStats st = {0};
  g_autoptr(RsStore) store = rs_store_open(path, RS_STORE_OPEN_READ_ONLY, NULL);
  gboolean have_st = store && rs_store_get_session_stats(store, session, &st, NULL);
  int rc = RS_EXIT_OK;
  if (!rec_ok) {
    rs_cli_error("recording stopped; what was written before is kept in session %" G_GINT64_FORMAT,
                 session);
    rc = RS_EXIT_RUNTIME;
  } else if (h.frames_ok == 0 && h.bytes_in > 0) {
    rs_cli_error("%" G_GUINT64_FORMAT " bytes arrived from %s but no valid frame: check the "
                 "baud rate (the rig's default is 9600; --baud)",
                 h.bytes_in, port);
    rc = RS_EXIT_RUNTIME;
  } else if (h.frames_ok == 0) {
    rs_cli_error("nothing arrived from %s: is the rig powered and the radio paired?", port);
    rc = RS_EXIT_RUNTIME;
  }
  if (have_st)
    printf("session %" G_GINT64_FORMAT ": %" G_GINT64_FORMAT " frames stored, %" G_GINT64_FORMAT
           " lost, %" G_GINT64_FORMAT " integrity failures, gaps %u (%s) in %s\n",
           session, st.frames, st.lost_frames, st.integrity_failures, st.gaps,
           c.stop_reason ? c.stop_reason : "stopped", path);
  else
    printf("session %" G_GINT64_FORMAT ": %" G_GUINT64_FORMAT " frames received (%s) in %s\n",
           session, h.frames_ok, c.stop_reason ? c.stop_reason : "stopped", path);
  g_free(c.stop_reason);
  g_main_loop_unref(c.loop);
  return rc;
}
