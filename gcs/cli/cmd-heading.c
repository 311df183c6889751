/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rigscope-cli heading: tilt-compensated compass heading for every row of a
 * CSV file, with a magnetometer calibration (the maths is calib/'s; this
 * reads, applies and prints CSV).
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "calib-input.h"
#include "cli-location.h"
#include "cli.h"
#include "rs_csv.h"
#include "rs_heading.h"

typedef struct {
  char *calib, *accel_calib, *input, *axes, *accel_axes, *columns, *accel_unit, *location, *date;
  double declination, max_tilt;
  gboolean force;
} opts;

static void opts_clear(opts *o) {
  g_free(o->calib);
  g_free(o->accel_calib);
  g_free(o->input);
  g_free(o->axes);
  g_free(o->accel_axes);
  g_free(o->columns);
  g_free(o->accel_unit);
  g_free(o->location);
  g_free(o->date);
}

static gboolean parse_options(int *argc, char ***argv, opts *o) {
  GOptionEntry entries[] = {
      {"calib", 'c', 0, G_OPTION_ARG_FILENAME, &o->calib,
       "Magnetometer calibration (JSON from 'calibrate mag')", "C.json"},
      {"input", 'i', 0, G_OPTION_ARG_FILENAME, &o->input,
       "CSV with mx,my,mz and optionally t, ax,ay,az ('-': standard input)", "F.csv"},
      {"declination", 'd', 0, G_OPTION_ARG_DOUBLE, &o->declination,
       "Magnetic declination in degrees, east positive (true = magnetic + D; default: the "
       "World Magnetic Model's at --location)",
       "D"},
      {"location", 'l', 0, G_OPTION_ARG_STRING, &o->location,
       "Where the rig was, for the declination (default $RIGSCOPE_LOCATION)", "LAT,LON[,H]"},
      {"date", 0, 0, G_OPTION_ARG_STRING, &o->date,
       "When, for the declination: YYYY-MM-DD or a decimal year (default today)", "DATE"},
      {"axes", 0, 0, G_OPTION_ARG_STRING, &o->axes,
       "Sensor to body mapping of the magnetometer columns (default: the calibration's)", "SPEC"},
      {"accel-axes", 0, 0, G_OPTION_ARG_STRING, &o->accel_axes,
       "The accelerometer's mapping (default: --axes)", "SPEC"},
      {"accel-calib", 0, 0, G_OPTION_ARG_FILENAME, &o->accel_calib,
       "Accelerometer calibration to apply first (JSON from 'calibrate accel')", "A.json"},
      {"accel-unit", 0, 0, G_OPTION_ARG_STRING, &o->accel_unit,
       "g or m/s2: flags readings far from 1 g (moving) when known", "U"},
      {"columns", 0, 0, G_OPTION_ARG_STRING, &o->columns,
       "Other column names, e.g. mx=mag_x_gauss,ax=acc_x_g", "K=NAME,..."},
      {"max-tilt", 0, 0, G_OPTION_ARG_DOUBLE, &o->max_tilt,
       "Flag tilts above this many degrees (default 80)", "DEG"},
      {"force", 0, 0, G_OPTION_ARG_NONE, &o->force, "Use a calibration that was not accepted",
       NULL},
      {NULL}};
  return rs_cli_parse_options(
      argc, argv, "- compass heading of each CSV row", entries,
      "Prints CSV, one row per input row: t (when the input has it), heading_deg (true:\n"
      "magnetic + declination, from the World Magnetic Model at --location or\n"
      "$RIGSCOPE_LOCATION, or --declination; without either it stays magnetic and\n"
      "says so), magnetic_heading_deg, roll_deg, pitch_deg, tilt_deg,\n"
      "field_strength (the calibration's unit), inclination_deg, flags. Headings run\n"
      "clockwise from north, 0..360. Without ax,ay,az the rig is taken as level.\n"
      "flags: tilt (above --max-tilt), field (strength 15 % off the calibration's),\n"
      "inclination (10 deg off), accel (|a| 10 % off 1 g), level (no accelerometer),\n"
      "vertical (no horizontal field: no heading).");
}

/* The options checked, and the column names parsed. */
static int check_options(const opts *o, rs_calib_columns *cols) {
  if (!rs_cli_check_declination("--declination", o->declination) ||
      !rs_cli_check_range("--max-tilt", o->max_tilt, 0, 180, "degrees"))
    return RS_EXIT_USAGE;
  if (o->accel_unit && strcmp(o->accel_unit, "g") && strcmp(o->accel_unit, "m/s2")) {
    rs_cli_error("--accel-unit must be g or m/s2 (got '%s')", o->accel_unit);
    return RS_EXIT_USAGE;
  }
  return rs_cli_columns_option(o->columns, cols) ? RS_EXIT_OK : RS_EXIT_USAGE;
}

/* The calibrations: the magnetometer's, and the accelerometer's when given
 * (*have_acc); each accepted unless --force. */
static int read_calibs(const opts *o, rs_calib *mag, rs_calib *acc, gboolean *have_acc) {
  *have_acc = FALSE;
  if (!rs_cli_read_calib(o->calib, RS_CALIB_MAG, mag) ||
      (o->accel_calib && !(*have_acc = rs_cli_read_calib(o->accel_calib, RS_CALIB_ACCEL, acc))))
    return RS_EXIT_RUNTIME;
  const char *seen[3] = {NULL, NULL, NULL};
  int rc = rs_cli_calib_check(o->calib, mag, o->force, seen);
  if (rc == RS_EXIT_OK && *have_acc)
    rc = rs_cli_calib_check(o->accel_calib, acc, o->force, seen);
  return rc;
}

/* The CSV's readings in the body frame: through --axes, else the
 * calibration's mapping (the accelerometer's own when it has one). */
static int read_readings(const opts *o, const rs_calib_columns *cols, const rs_calib *mag,
                         const rs_calib *acc, gboolean have_acc, rs_calib_vectors *v) {
  g_autoptr(GError) error = NULL;
  rs_axes m_ax, a_ax;
  if (!rs_cli_axes_option("--axes", o->axes, &mag->axes, &m_ax, &error) ||
      !rs_cli_axes_option("--accel-axes", o->accel_axes, have_acc && !o->axes ? &acc->axes : &m_ax,
                          &a_ax, &error)) {
    rs_cli_error("%s", error->message);
    return RS_EXIT_USAGE;
  }
  if (!rs_cli_read_vectors(o->input, cols, RS_CALIB_IN_MAG, RS_CALIB_IN_ACCEL, &m_ax, &a_ax, &a_ax,
                           v, &error)) {
    rs_cli_error("%s", error->message);
    return RS_EXIT_RUNTIME;
  }
  if (!v->a)
    rs_cli_error("note: %s has no accelerometer columns: the rig is taken as level", o->input);
  return RS_EXIT_OK;
}

/* The declination: --declination, else the World Magnetic Model's at the
 * location (true north), else 0 (magnetic north, said so). */
static int declination(const opts *o, rs_heading_options *ho) {
  rs_cli_location loc;
  if (!rs_cli_location_get(o->location, &loc))
    return RS_EXIT_USAGE;
  double year = rs_cli_decimal_year(o->date);
  if (isnan(year)) {
    rs_cli_error("--date takes YYYY-MM-DD or a decimal year such as 2027.5, not '%s'", o->date);
    return RS_EXIT_USAGE;
  }
  if (!isnan(o->declination)) {
    ho->declination_deg = o->declination;
  } else if (loc.have) {
    rs_wmm_field fld;
    if (!rs_cli_field_at(&loc, year, &fld))
      return RS_EXIT_RUNTIME;
    char what[200];
    rs_cli_field_describe(&loc, &fld, what, sizeof what);
    ho->declination_deg = fld.declination_deg;
    rs_cli_error("note: true north: declination %+.2f deg (%s)", fld.declination_deg, what);
  } else {
    ho->declination_deg = 0;
    rs_cli_error("note: no location: heading_deg is magnetic (give --location, "
                 "$RIGSCOPE_LOCATION or --declination for true north)");
  }
  return RS_EXIT_OK;
}

/* 1 g in the accelerometer's unit, for the accel flag: the calibration's,
 * else --accel-unit's; left unknown without either. */
static void gravity(const opts *o, const rs_calib *acc, gboolean have_acc, rs_heading_options *ho) {
  if (have_acc && acc->reference > 0)
    ho->gravity = acc->reference;
  else if (o->accel_unit)
    ho->gravity = strcmp(o->accel_unit, "g") ? 9.80665 : 1.0;
}

/* One CSV row per reading on standard output, written in blocks. */
static int write_headings(const rs_calib_vectors *v, const rs_calib *mag, const rs_calib *acc,
                          gboolean have_acc, const rs_heading_options *ho) {
  rs_strbuf b = RS_STRBUF_INIT;
  rs_csv_writer w;
  rs_csv_writer_init(&w, &b);
  const char *names[] = {"t",         "heading_deg", "magnetic_heading_deg", "roll_deg",
                         "pitch_deg", "tilt_deg",    "field_strength",       "inclination_deg",
                         "flags"};
  rs_csv_write_header(&w, v->t ? names : names + 1, v->t ? 9 : 8);
  for (size_t i = 0; i < v->n; i++) {
    double f[3];
    if (v->a) {
      if (have_acc)
        rs_calib_apply(acc, v->a[i], f);
      else
        memcpy(f, v->a[i], sizeof f);
    }
    rs_heading h;
    rs_heading_from_raw(mag, v->m[i], v->a ? f : NULL, ho, &h);
    if (v->t)
      rs_csv_write_number(&w, v->t[i]);
    double row[7] = {h.heading_deg, h.magnetic_heading_deg, h.roll_deg,       h.pitch_deg,
                     h.tilt_deg,    h.field_strength,       h.inclination_deg};
    for (int k = 0; k < 7; k++)
      rs_csv_write_number(&w, row[k]);
    char flags[80];
    rs_heading_flags_text(h.flags, flags, sizeof flags);
    rs_csv_write_text(&w, flags);
    rs_csv_end_row(&w);
    if (b.len > 65536 || i + 1 == v->n) {
      fwrite(b.data, 1, b.len, stdout);
      rs_strbuf_clear(&b);
    }
  }
  rs_strbuf_free(&b);
  if (fflush(stdout) != 0 || ferror(stdout)) {
    rs_cli_stdout_failed(errno);
    return RS_EXIT_RUNTIME;
  }
  return RS_EXIT_OK;
}

/* Read, set up and write; the options are checked. */
static int headings(const opts *o, const rs_calib_columns *cols) {
  rs_calib mag, acc;
  gboolean have_acc;
  rs_calib_vectors v = {0};
  rs_heading_options ho;
  rs_heading_options_default(&ho);
  ho.max_tilt_deg = o->max_tilt;
  int rc = read_calibs(o, &mag, &acc, &have_acc);
  if (rc == RS_EXIT_OK)
    rc = read_readings(o, cols, &mag, &acc, have_acc, &v);
  if (rc == RS_EXIT_OK)
    rc = declination(o, &ho);
  if (rc == RS_EXIT_OK) {
    gravity(o, &acc, have_acc, &ho);
    rc = write_headings(&v, &mag, &acc, have_acc, &ho);
  }
  rs_calib_vectors_free(&v);
  return rc;
}

int rs_cli_heading(int argc, char **argv) {
  opts o = {.declination = NAN, .max_tilt = 80};
  rs_calib_columns cols;
  int rc;
  if (!parse_options(&argc, &argv, &o)) {
    rc = RS_EXIT_USAGE;
  } else if (argc != 1 || !o.calib || !o.input) {
    rs_cli_error(
        "heading needs --calib C.json and --input F.csv (see 'rigscope-cli heading --help')");
    rc = RS_EXIT_USAGE;
  } else if ((rc = check_options(&o, &cols)) == RS_EXIT_OK) {
    rc = headings(&o, &cols);
  }
  opts_clear(&o);
  return rc;
}
