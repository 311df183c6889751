/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rigscope-cli replay: print a session's decoded samples, in time. */
#include <glib-unix.h>
#include <math.h>
#include <stdio.h>

#include "cli-store.h"
#include "cli.h"
#include "rs-replay.h"

typedef struct {
  GMainLoop *loop;
  double to;
  guint kinds;
  gboolean broken_pipe;
} replay_ctx;

static void print_sample(const rs_sample *s) {
  printf("%12.6f %-6s ", s->t, rs_sample_kind_name(s->kind));
  switch (s->kind) {
  case RS_SAMPLE_IMU: {
    const rs_imu_sample *x = &s->u.imu;
    printf("f %8.4f %8.4f %8.4f m/s2  w %8.5f %8.5f %8.5f rad/s  dt %.4f s  n %u%s\n", x->f[0],
           x->f[1], x->f[2], x->w[0], x->w[1], x->w[2], x->dt, x->n, x->held ? "  held" : "");
    break;
  }
  case RS_SAMPLE_MAG: {
    const rs_mag_sample *x = &s->u.mag;
    printf("b %8.3f %8.3f %8.3f uT%s\n", x->b[0], x->b[1], x->b[2],
           x->overflow ? "  OVERFLOW" : "");
    break;
  }
  case RS_SAMPLE_RANGE: {
    const rs_range_sample *x = &s->u.range;
    if (x->no_sensor)
      printf("no sensor\n");
    else if (x->no_echo)
      printf("no echo (nothing in range)\n");
    else
      printf("%.3f m  (echo %u us, %.1f C)\n", x->distance, x->echo_raw_us, x->temp_c);
    break;
  }
  case RS_SAMPLE_STATUS: {
    const rs_status *x = &s->u.status;
    printf("fw %u.%u.%u  uptime %.1f s  sent %u  tx_dropped %u  twi_errors %u  cpu %.1f%%\n",
           x->fw_major, x->fw_minor, x->fw_patch, x->uptime_ms / 1000.0, x->frames_sent,
           x->tx_dropped, x->twi_errors, x->cpu_load_pm / 10.0);
    break;
  }
  case RS_SAMPLE_TEXT: {
    static const char *const lv[] = {"info", "warn", "error"};
    g_autofree char *text = rs_cli_printable(s->u.text.text); /* the rig's words, escaped */
    printf("[%s] %s\n", s->u.text.level < 3 ? lv[s->u.text.level] : "?", text);
    break;
  }
  case RS_SAMPLE_EVENT: {
    g_autofree char *text = rs_cli_printable(s->u.event.text);
    printf("%s  %g  %s\n", rs_event_kind_name(s->u.event.kind), s->u.event.value, text);
    break;
  }
  default: printf("\n");
  }
}

static void on_samples(RsSource *src, const rs_sample *s, guint n, gpointer data) {
  replay_ctx *c = data;
  for (guint i = 0; i < n; i++) {
    if (s[i].t >= c->to) {
      g_main_loop_quit(c->loop);
      break;
    }
    if (c->kinds & RS_KIND(s[i].kind))
      print_sample(&s[i]);
  }
  if (fflush(stdout) != 0) {
    c->broken_pipe = TRUE;
    g_main_loop_quit(c->loop);
  }
}

static void on_state(GObject *o, GParamSpec *p, gpointer data) {
  replay_ctx *c = data;
  if (rs_source_get_state(RS_SOURCE(o)) == RS_SOURCE_STATE_ENDED)
    g_main_loop_quit(c->loop);
}

static gboolean on_signal(gpointer data) {
  g_main_loop_quit(((replay_ctx *)data)->loop);
  return G_SOURCE_CONTINUE;
}

static gboolean print_one(const rs_sample *s, gpointer data) {
  print_sample(s);
  return !ferror(stdout);
}

/* "imu,mag" → mask; 0 when a name is unknown */
static guint parse_kinds(const char *text) {
  if (!text)
    return RS_KINDS_ALL;
  guint mask = 0;
  g_auto(GStrv) parts = g_strsplit(text, ",", -1);
  for (int i = 0; parts[i]; i++) {
    int k = rs_sample_kind_from_name(g_strstrip(parts[i]));
    if (k < 0)
      return 0;
    mask |= RS_KIND(k);
  }
  return mask;
}

int rs_cli_replay(int argc, char **argv) {
  g_autofree char *db = NULL, *kinds_text = NULL;
  gdouble speed = 1, from = 0, to = INFINITY;
  gboolean fast = FALSE;
  GOptionEntry entries[] = {
      {"db", 0, 0, G_OPTION_ARG_FILENAME, &db,
       "Library file (default $RIGSCOPE_DB, else $XDG_DATA_HOME/rigscope/rigscope.db)", "F"},
      {"speed", 's', 0, G_OPTION_ARG_DOUBLE, &speed, "Replay speed, 0.1 to 50 (default 1)", "X"},
      {"from", 0, 0, G_OPTION_ARG_DOUBLE, &from, "Start at rig time T [s] (default 0)", "T"},
      {"to", 0, 0, G_OPTION_ARG_DOUBLE, &to, "Stop at rig time T [s] (default: the end)", "T"},
      {"kinds", 'k', 0, G_OPTION_ARG_STRING, &kinds_text,
       "Only these kinds: imu,mag,range,status,text,event (default all)", "LIST"},
      {"fast", 0, 0, G_OPTION_ARG_NONE, &fast, "Print at once instead of in replayed time", NULL},
      {NULL}};
  if (!rs_cli_parse_options(
          &argc, &argv, "SESSION - print a session's samples in time", entries,
          "SESSION is a number from 'rigscope-cli sessions', or 'last'. One line per\n"
          "sample: rig time [s], kind, values in SI units in the body frame (x forward,\n"
          "y right, z down). Ctrl-C stops.\n\n"
          "Example: rigscope-cli replay last --speed 10 --kinds imu,mag"))
    return RS_EXIT_USAGE;
  if (!rs_cli_check_db(db))
    return RS_EXIT_USAGE;
  if (argc != 2) {
    rs_cli_error("replay needs one SESSION (see 'rigscope-cli replay --help')");
    return RS_EXIT_USAGE;
  }
  if (!(speed >= RS_REPLAY_SPEED_MIN && speed <= RS_REPLAY_SPEED_MAX)) {
    rs_cli_error("--speed must be between 0.1 and 50");
    return RS_EXIT_USAGE;
  }
  if (isnan(from) || isnan(to) || to <= from) {
    rs_cli_error("--to must come after --from");
    return RS_EXIT_USAGE;
  }
  guint kinds = parse_kinds(kinds_text);
  if (!kinds) {
    rs_cli_error("--kinds takes imu, mag, range, status, text, event separated by commas");
    return RS_EXIT_USAGE;
  }
  g_autoptr(GError) error = NULL;
  gint64 id;
  int rc;
  g_autoptr(RsStore) store = rs_cli_open_session(db, argv[1], RS_STORE_OPEN_READ_ONLY, &id, &rc);
  if (!store)
    return rc;
  if (fast) {
    if (!rs_store_read_samples(store, id, from, to, kinds, print_one, NULL, &error)) {
      rs_cli_error("%s", error->message);
      return RS_EXIT_RUNTIME;
    }
    return RS_EXIT_OK;
  }
  g_autoptr(RsReplaySource) replay = rs_replay_source_new(store, id, &error);
  if (!replay) {
    rs_cli_error("%s", error->message);
    return RS_EXIT_RUNTIME;
  }
  RsSource *src = RS_SOURCE(replay);
  replay_ctx c = {.loop = g_main_loop_new(NULL, FALSE), .to = to, .kinds = kinds};
  g_signal_connect(replay, "samples", G_CALLBACK(on_samples), &c);
  g_signal_connect(replay, "notify::state", G_CALLBACK(on_state), &c);
  guint s1 = g_unix_signal_add(SIGINT, on_signal, &c);
  guint s2 = g_unix_signal_add(SIGTERM, on_signal, &c);
  rs_source_set_speed(src, speed, NULL);
  rs_source_seek(src, from, NULL);
  if (!rs_source_play(src, &error)) {
    rs_cli_error("%s", error->message);
    return RS_EXIT_RUNTIME;
  }
  g_main_loop_run(c.loop);
  g_source_remove(s1);
  g_source_remove(s2);
  g_main_loop_unref(c.loop);
  const GError *e = rs_source_get_error(src);
  if (e) {
    rs_cli_error("%s", e->message);
    return RS_EXIT_RUNTIME;
  }
  return RS_EXIT_OK;
}
