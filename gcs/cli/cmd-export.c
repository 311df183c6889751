/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rigscope-cli export: a session (or a time range of it) to CSV in SI
 * units. The default layout has one row per IMU block with the newest
 * magnetometer sample held beside it, under the column names the calib and
 * model commands read (t, ax..az, gx..gz, mx..mz).
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "rs-store.h"
#include "rs_csv.h"

typedef enum { LAYOUT_WIDE, LAYOUT_IMU, LAYOUT_MAG, LAYOUT_RANGE, LAYOUT_EVENTS } layout;

typedef struct {
  layout lay;
  FILE *out;
  rs_strbuf buf;
  rs_csv_writer w;
  gboolean has_mag;      /* wide: the session has magnetometer samples */
  gboolean have_mag;     /* wide: one was seen */
  rs_sample mag;         /* the newest usable one */
  double range_m;        /* newest distance, NAN when none */
  guint64 rows, skipped_before_mag, skipped_overflow;
  double from, span;     /* for progress */
  gboolean progress;
  gint64 last_progress_us;
  int write_errno;
} export_ctx;

static void write_header(export_ctx *c, gboolean units) {
  /* units in the names by default; calib and model read either spelling,
   * --plain-names gives the bare ones (t, ax, ...) for other tools */
  static const char *const wide[] = {"t", "ax", "ay", "az", "gx", "gy", "gz", "mx", "my", "mz"};
  static const char *const wide_u[] = {"t_s", "ax_m_s2", "ay_m_s2", "az_m_s2", "gx_rad_s",
                                       "gy_rad_s", "gz_rad_s", "mx_uT", "my_uT", "mz_uT"};
  const char *const *base = units ? wide_u : wide;
  const char *names[24];
  size_t n = 0;
  switch (c->lay) {
  case LAYOUT_WIDE:
  case LAYOUT_IMU:
    for (int i = 0; i < 7; i++)
      names[n++] = base[i];
    if (c->lay == LAYOUT_WIDE && c->has_mag)
      for (int i = 7; i < 10; i++)
        names[n++] = base[i];
    names[n++] = "dt_s";
    names[n++] = "dthx_rad";
    names[n++] = "dthy_rad";
    names[n++] = "dthz_rad";
    names[n++] = "n";
    names[n++] = "held";
    if (c->lay == LAYOUT_WIDE) {
      if (c->has_mag)
        names[n++] = "mag_age_s";
      names[n++] = "range_m";
    }
    names[n++] = "host_t_s";
    break;
  case LAYOUT_MAG:
    names[n++] = base[0];
    names[n++] = base[7];
    names[n++] = base[8];
    names[n++] = base[9];
    names[n++] = "mx_raw";
    names[n++] = "my_raw";
    names[n++] = "mz_raw";
    names[n++] = "host_t_s";
    break;
  case LAYOUT_RANGE:
    names[n++] = base[0];
    names[n++] = "range_m";
    names[n++] = "echo_s";
    names[n++] = "temp_C";
    names[n++] = "no_echo";
    names[n++] = "no_sensor";
    names[n++] = "host_t_s";
    break;
  case LAYOUT_EVENTS:
    names[n++] = base[0];
    names[n++] = "host_t_s";
    names[n++] = "kind";
    names[n++] = "value";
    names[n++] = "text";
    break;
  }
  rs_csv_write_header(&c->w, names, n);
}

static void flush_buf(export_ctx *c, gboolean force) {
  if (!force && c->buf.len < 64 * 1024)
    return;
  if (c->buf.len && fwrite(c->buf.data, 1, c->buf.len, c->out) != c->buf.len && !c->write_errno)
    c->write_errno = errno ? errno : EIO;
  rs_strbuf_clear(&c->buf);
}

static void show_progress(export_ctx *c, double t) {
  if (!c->progress)
    return;
  gint64 now = g_get_monotonic_time();
  if (now - c->last_progress_us < 250000)
    return;
  c->last_progress_us = now;
  double pct = c->span > 0 ? 100.0 * (t - c->from) / c->span : 100.0;
  fprintf(stderr, "\rexporting: %5.1f %%  (%" G_GUINT64_FORMAT " rows)", CLAMP(pct, 0, 100),
          c->rows);
}

static void imu_columns(export_ctx *c, const rs_sample *s, gboolean with_mag) {
  const rs_imu_sample *x = &s->u.imu;
  rs_csv_write_number(&c->w, s->t);
  for (int i = 0; i < 3; i++)
    rs_csv_write_number(&c->w, x->f[i]);
  for (int i = 0; i < 3; i++)
    rs_csv_write_number(&c->w, x->w[i]);
  if (with_mag)
    for (int i = 0; i < 3; i++)
      rs_csv_write_number(&c->w, c->mag.u.mag.b[i]);
  rs_csv_write_number(&c->w, x->dt);
  for (int i = 0; i < 3; i++)
    rs_csv_write_number(&c->w, x->dtheta[i]);
  rs_csv_write_number(&c->w, x->n);
  rs_csv_write_number(&c->w, x->held);
}

static gboolean on_sample(const rs_sample *s, gpointer data) {
  export_ctx *c = data;
  switch (c->lay) {
  case LAYOUT_WIDE:
    if (s->kind == RS_SAMPLE_MAG) {
      if (s->u.mag.overflow)
        c->skipped_overflow++;
      else {
        c->mag = *s;
        c->have_mag = TRUE;
      }
      return TRUE;
    }
    if (s->kind == RS_SAMPLE_RANGE) {
      c->range_m = s->u.range.distance;
      return TRUE;
    }
    if (s->kind != RS_SAMPLE_IMU)
      return TRUE;
    if (c->has_mag && !c->have_mag) {
      c->skipped_before_mag++;
      return TRUE;
    }
    imu_columns(c, s, c->has_mag);
    if (c->has_mag)
      rs_csv_write_number(&c->w, s->t - c->mag.t);
    rs_csv_write_number(&c->w, c->range_m);
    rs_csv_write_number(&c->w, s->host_t);
    break;
  case LAYOUT_IMU:
    imu_columns(c, s, FALSE);
    rs_csv_write_number(&c->w, s->host_t);
    break;
  case LAYOUT_MAG:
    if (s->u.mag.overflow) {
      c->skipped_overflow++;
      return TRUE;
    }
    rs_csv_write_number(&c->w, s->t);
    for (int i = 0; i < 3; i++)
      rs_csv_write_number(&c->w, s->u.mag.b[i]);
    for (int i = 0; i < 3; i++)
      rs_csv_write_number(&c->w, s->u.mag.raw[i]);
    rs_csv_write_number(&c->w, s->host_t);
    break;
  case LAYOUT_RANGE:
    rs_csv_write_number(&c->w, s->t);
    rs_csv_write_number(&c->w, s->u.range.distance);
    rs_csv_write_number(&c->w, s->u.range.echo);
    rs_csv_write_number(&c->w, s->u.range.temp_c);
    rs_csv_write_number(&c->w, s->u.range.no_echo);
    rs_csv_write_number(&c->w, s->u.range.no_sensor);
    rs_csv_write_number(&c->w, s->host_t);
    break;
  case LAYOUT_EVENTS:
    rs_csv_write_number(&c->w, s->t);
    rs_csv_write_number(&c->w, s->host_t);
    rs_csv_write_text(&c->w, rs_event_kind_name(s->u.event.kind));
    rs_csv_write_number(&c->w, s->u.event.value);
    rs_csv_write_text(&c->w, s->u.event.text);
    break;
  }
  rs_csv_end_row(&c->w);
  c->rows++;
  flush_buf(c, FALSE);
  show_progress(c, s->t);
  return c->write_errno == 0;
}

static gboolean parse_layout(const char *s, layout *out) {
  static const char *const names[] = {"wide", "imu", "mag", "range", "events"};
  for (int i = 0; i < 5; i++)
    if (!g_strcmp0(s, names[i])) {
      *out = (layout)i;
      return TRUE;
    }
  return FALSE;
}

int rs_cli_export(int argc, char **argv) {
  g_autofree char *db = NULL, *csv = NULL, *kind = NULL;
  gdouble from = -INFINITY, to = INFINITY;
  gboolean plain = FALSE, units = FALSE;
  GOptionEntry entries[] = {
      {"csv", 'o', 0, G_OPTION_ARG_FILENAME, &csv, "Write CSV to OUT ('-': stdout) (required)",
       "OUT"},
      {"from", 0, 0, G_OPTION_ARG_DOUBLE, &from, "From rig time T [s] (default: the start)", "T"},
      {"to", 0, 0, G_OPTION_ARG_DOUBLE, &to, "Up to rig time T [s], excluded (default: the end)",
       "T"},
      {"kind", 'k', 0, G_OPTION_ARG_STRING, &kind,
       "Rows: wide (default: IMU rows + held MAG), imu, mag, range, events", "K"},
      {"units-in-names", 0, G_OPTION_FLAG_HIDDEN, G_OPTION_ARG_NONE, &units,
       "The default since 0.1: kept so older scripts still run", NULL},
      {"plain-names", 0, 0, G_OPTION_ARG_NONE, &plain,
       "Column names without units (t, ax, gx, mx... instead of t_s, ax_m_s2, gx_rad_s, mx_uT...)",
       NULL},
      {"db", 0, 0, G_OPTION_ARG_FILENAME, &db,
       "Library file (default $RIGSCOPE_DB, else $XDG_DATA_HOME/rigscope/rigscope.db)", "F"},
      {NULL}};
  GOptionContext *ctx = g_option_context_new("SESSION - export a session to CSV in SI units");
  g_option_context_add_main_entries(ctx, entries, NULL);
  g_option_context_set_description(
      ctx,
      "SESSION is a number from 'rigscope-cli sessions', or 'last'. Units: t [s] rig\n"
      "time; ax, ay, az [m/s^2] specific force (level at rest az = -9.81); gx, gy, gz\n"
      "[rad/s]; mx, my, mz [uT]; body frame x forward, y right, z down. Extra columns\n"
      "carry their unit in their name (dt_s, dthx_rad, range_m, host_t_s...).\n"
      "'wide' rows are IMU blocks with the newest magnetometer sample beside them\n"
      "(rows before the first one are left out; overflowed samples are skipped):\n"
      "the file is the input of 'calibrate' and 'model' as it is.\n\n"
      "Example: rigscope-cli export last --csv run.csv --from 10 --to 70");
  gboolean ok = rs_cli_parse(ctx, &argc, &argv);
  g_option_context_free(ctx);
  if (!ok)
    return RS_EXIT_USAGE;
  layout lay = LAYOUT_WIDE;
  if (argc != 2 || !csv || (kind && !parse_layout(kind, &lay)) || isnan(from) || isnan(to) ||
      to <= from) {
    rs_cli_error(argc != 2  ? "export needs one SESSION (see 'export --help')"
                 : !csv     ? "export needs --csv OUT"
                 : to <= from ? "--to must come after --from"
                            : "--kind is wide, imu, mag, range or events");
    return RS_EXIT_USAGE;
  }
  g_autoptr(GError) error = NULL;
  g_autofree char *path = rs_store_resolve_path(db);
  g_autoptr(RsStore) store = rs_store_open(path, RS_STORE_OPEN_READ_ONLY, &error);
  if (!store) {
    rs_cli_error("%s", error->message);
    return RS_EXIT_RUNTIME;
  }
  gint64 id = rs_store_find_session(store, argv[1], &error);
  if (!id) {
    rs_cli_error("%s", error->message);
    return error->code == RS_STORE_ERROR_INVALID ? RS_EXIT_USAGE : RS_EXIT_RUNTIME;
  }
  g_autoptr(RsSessionInfo) info = rs_store_get_session(store, id, &error);
  RsSessionStats st;
  if (!info || !rs_store_get_session_stats(store, id, &st, &error)) {
    rs_cli_error("%s", error->message);
    return RS_EXIT_RUNTIME;
  }
  gboolean to_stdout = !strcmp(csv, "-");
  export_ctx c = {
      .lay = lay,
      .out = to_stdout ? stdout : fopen(csv, "wb"),
      .buf = RS_STRBUF_INIT,
      .has_mag = st.samples[RS_SAMPLE_MAG] > 0,
      .range_m = NAN,
      .from = isfinite(from) ? MAX(from, 0) : 0,
      .progress = isatty(STDERR_FILENO) && st.frames > 20000,
  };
  c.span = (isfinite(to) ? MIN(to, info->duration_s) : info->duration_s) - c.from;
  if (!c.out) {
    rs_cli_error("cannot write %s: %s", csv, g_strerror(errno));
    return RS_EXIT_RUNTIME;
  }
  rs_csv_writer_init(&c.w, &c.buf);
  write_header(&c, units || !plain);
  static const guint masks[] = {
      [LAYOUT_WIDE] = RS_KIND(RS_SAMPLE_IMU) | RS_KIND(RS_SAMPLE_MAG) | RS_KIND(RS_SAMPLE_RANGE),
      [LAYOUT_IMU] = RS_KIND(RS_SAMPLE_IMU),
      [LAYOUT_MAG] = RS_KIND(RS_SAMPLE_MAG),
      [LAYOUT_RANGE] = RS_KIND(RS_SAMPLE_RANGE),
      [LAYOUT_EVENTS] = RS_KIND(RS_SAMPLE_EVENT)};
  gboolean read_ok = rs_store_read_samples(store, id, from, to, masks[lay], on_sample, &c, &error);
  flush_buf(&c, TRUE);
  if (c.progress)
    fputs("\r\033[K", stderr);
  if (!to_stdout && fclose(c.out) != 0 && !c.write_errno)
    c.write_errno = errno;
  else if (to_stdout && fflush(stdout) != 0 && !c.write_errno)
    c.write_errno = errno;
  rs_strbuf_free(&c.buf);
  if (!read_ok) {
    rs_cli_error("%s", error->message);
    return RS_EXIT_RUNTIME;
  }
  if (c.write_errno) {
    rs_cli_error("writing %s failed: %s", csv, g_strerror(c.write_errno));
    return RS_EXIT_RUNTIME;
  }
  if (c.skipped_before_mag)
    rs_cli_error("note: %" G_GUINT64_FORMAT " IMU rows before the first magnetometer sample "
                 "were left out (use --kind imu for all of them)",
                 c.skipped_before_mag);
  if (c.skipped_overflow)
    rs_cli_error("note: %" G_GUINT64_FORMAT " overflowed magnetometer samples were skipped",
                 c.skipped_overflow);
  if (!to_stdout)
    fprintf(stderr, "wrote %" G_GUINT64_FORMAT " rows to %s\n", c.rows, csv);
  return RS_EXIT_OK;
}
