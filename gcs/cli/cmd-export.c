/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rigscope-cli export: a session (or a time range of it) to CSV in SI
 * units, through the core's exporter (rs-export.h), which holds the
 * layouts and column names; this file parses the options, shows progress
 * on a terminal and prints the summary.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "rs-export.h"
#include "rs-store.h"

typedef struct {
  gint64 last_us;
} progress_ctx;

static void show_progress(double fraction, guint64 rows, gpointer data) {
  progress_ctx *p = data;
  gint64 now = g_get_monotonic_time();
  if (now - p->last_us < 250000 && fraction < 1.0)
    return;
  p->last_us = now;
  fprintf(stderr, "\rexporting: %5.1f %%  (%" G_GUINT64_FORMAT " rows)", 100.0 * fraction, rows);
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
      ctx, "SESSION is a number from 'rigscope-cli sessions', or 'last'. Units: t [s] rig\n"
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
  if (!rs_cli_check_db(db))
    return RS_EXIT_USAGE;
  RsExportOptions opts;
  rs_export_options_init(&opts);
  if (argc != 2 || !csv || (kind && !rs_export_layout_parse(kind, &opts.layout)) || isnan(from) ||
      isnan(to) || to <= from) {
    rs_cli_error(argc != 2 ? "export needs one SESSION (see 'rigscope-cli export --help')"
                 : !csv    ? "export needs --csv OUT"
                 : isnan(from) || isnan(to) ? "--from and --to take a rig time in seconds (not nan)"
                 : to <= from               ? "--to must come after --from"
                                            : "--kind is wide, imu, mag, range or events");
    return RS_EXIT_USAGE;
  }
  opts.from = from;
  opts.to = to;
  opts.plain_names = plain && !units;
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
  if (!info) {
    rs_cli_error("%s", error->message);
    return RS_EXIT_RUNTIME;
  }
  /* a terminal sees how far a long export got */
  gboolean progress = isatty(STDERR_FILENO) && info->frames > 20000;
  progress_ctx pc = {0};
  RsExportSummary sum;
  gboolean done = rs_export_csv(store, id, &opts, csv, progress ? show_progress : NULL, &pc, NULL,
                                &sum, &error);
  if (progress)
    fputs("\r\033[K", stderr);
  if (!done) {
    rs_cli_error("%s", error->message);
    if (!strcmp(csv, "-"))
      rs_cli_stdout_said(); /* that was the message */
    return RS_EXIT_RUNTIME;
  }
  if (sum.skipped_before_mag)
    rs_cli_error("note: %" G_GUINT64_FORMAT " IMU rows before the first magnetometer sample "
                 "were left out (use --kind imu for all of them)",
                 sum.skipped_before_mag);
  if (sum.skipped_overflow)
    rs_cli_error("note: %" G_GUINT64_FORMAT " overflowed magnetometer samples were skipped",
                 sum.skipped_overflow);
  if (strcmp(csv, "-"))
    fprintf(stderr, "wrote %" G_GUINT64_FORMAT " rows to %s\n", sum.rows, csv);
  return RS_EXIT_OK;
}
