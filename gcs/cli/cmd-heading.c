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

int rs_cli_heading(int argc, char **argv) {
  g_autofree char *calib = NULL, *accel_calib = NULL, *input = NULL, *axes = NULL,
                  *accel_axes = NULL, *columns = NULL, *accel_unit = NULL, *location = NULL,
                  *date = NULL;
  double declination = NAN, max_tilt = 80;
  gboolean force = FALSE;
  GOptionEntry entries[] = {
      {"calib", 'c', 0, G_OPTION_ARG_FILENAME, &calib,
       "Magnetometer calibration (JSON from 'calibrate mag')", "C.json"},
      {"input", 'i', 0, G_OPTION_ARG_FILENAME, &input,
       "CSV with mx,my,mz and optionally t, ax,ay,az ('-': standard input)", "F.csv"},
      {"declination", 'd', 0, G_OPTION_ARG_DOUBLE, &declination,
       "Magnetic declination in degrees, east positive (true = magnetic + D; default: the "
       "World Magnetic Model's at --location)",
       "D"},
      {"location", 'l', 0, G_OPTION_ARG_STRING, &location,
       "Where the rig was, for the declination (default $RIGSCOPE_LOCATION)", "LAT,LON[,H]"},
      {"date", 0, 0, G_OPTION_ARG_STRING, &date,
       "When, for the declination: YYYY-MM-DD or a decimal year (default today)", "DATE"},
      {"axes", 0, 0, G_OPTION_ARG_STRING, &axes,
       "Sensor to body mapping of the magnetometer columns (default: the calibration's)", "SPEC"},
      {"accel-axes", 0, 0, G_OPTION_ARG_STRING, &accel_axes,
       "The accelerometer's mapping (default: --axes)", "SPEC"},
      {"accel-calib", 0, 0, G_OPTION_ARG_FILENAME, &accel_calib,
       "Accelerometer calibration to apply first (JSON from 'calibrate accel')", "A.json"},
      {"accel-unit", 0, 0, G_OPTION_ARG_STRING, &accel_unit,
       "g or m/s2: flags readings far from 1 g (moving) when known", "U"},
      {"columns", 0, 0, G_OPTION_ARG_STRING, &columns,
       "Other column names, e.g. mx=mag_x_gauss,ax=acc_x_g", "K=NAME,..."},
      {"max-tilt", 0, 0, G_OPTION_ARG_DOUBLE, &max_tilt,
       "Flag tilts above this many degrees (default 80)", "DEG"},
      {"force", 0, 0, G_OPTION_ARG_NONE, &force, "Use a calibration that was not accepted", NULL},
      {NULL}};
  gboolean ok = rs_cli_parse_options(
      &argc, &argv, "- compass heading of each CSV row", entries,
      "Prints CSV, one row per input row: t (when the input has it), heading_deg (true:\n"
      "magnetic + declination, from the World Magnetic Model at --location or\n"
      "$RIGSCOPE_LOCATION, or --declination; without either it stays magnetic and\n"
      "says so), magnetic_heading_deg, roll_deg, pitch_deg, tilt_deg,\n"
      "field_strength (the calibration's unit), inclination_deg, flags. Headings run\n"
      "clockwise from north, 0..360. Without ax,ay,az the rig is taken as level.\n"
      "flags: tilt (above --max-tilt), field (strength 15 % off the calibration's),\n"
      "inclination (10 deg off), accel (|a| 10 % off 1 g), level (no accelerometer),\n"
      "vertical (no horizontal field: no heading).");
  if (!ok)
    return RS_EXIT_USAGE;
  if (argc != 1 || !calib || !input) {
    rs_cli_error(
        "heading needs --calib C.json and --input F.csv (see 'rigscope-cli heading --help')");
    return RS_EXIT_USAGE;
  }
  if (!rs_cli_check_declination("--declination", declination) ||
      !rs_cli_check_range("--max-tilt", max_tilt, 0, 180, "degrees"))
    return RS_EXIT_USAGE;
  if (accel_unit && strcmp(accel_unit, "g") && strcmp(accel_unit, "m/s2")) {
    rs_cli_error("--accel-unit must be g or m/s2 (got '%s')", accel_unit);
    return RS_EXIT_USAGE;
  }
  g_autoptr(GError) error = NULL;
  rs_calib_columns cols;
  if (!rs_cli_columns_option(columns, &cols))
    return RS_EXIT_USAGE;
  rs_calib mag, acc;
  gboolean have_acc = FALSE;
  if (!rs_cli_read_calib(calib, RS_CALIB_MAG, &mag) ||
      (accel_calib && !(have_acc = rs_cli_read_calib(accel_calib, RS_CALIB_ACCEL, &acc))))
    return RS_EXIT_RUNTIME;
  const char *seen[3] = {NULL, NULL, NULL};
  int rc = rs_cli_calib_check(calib, &mag, force, seen);
  if (rc == RS_EXIT_OK && have_acc)
    rc = rs_cli_calib_check(accel_calib, &acc, force, seen);
  if (rc != RS_EXIT_OK)
    return rc;
  rs_axes m_ax, a_ax;
  if (!rs_cli_axes_option("--axes", axes, &mag.axes, &m_ax, &error) ||
      !rs_cli_axes_option("--accel-axes", accel_axes, have_acc && !axes ? &acc.axes : &m_ax, &a_ax,
                          &error)) {
    rs_cli_error("%s", error->message);
    return RS_EXIT_USAGE;
  }
  rs_calib_vectors v;
  ok = rs_cli_read_vectors(input, &cols, RS_CALIB_IN_MAG, RS_CALIB_IN_ACCEL, &m_ax, &a_ax, &a_ax,
                           &v, &error);
  if (!ok) {
    rs_cli_error("%s", error->message);
    return RS_EXIT_RUNTIME;
  }
  if (!v.a)
    rs_cli_error("note: %s has no accelerometer columns: the rig is taken as level", input);

  rs_heading_options ho;
  rs_heading_options_default(&ho);
  rs_cli_location loc;
  if (!rs_cli_location_get(location, &loc)) {
    rs_calib_vectors_free(&v);
    return RS_EXIT_USAGE;
  }
  double year = rs_cli_decimal_year(date);
  if (isnan(year)) {
    rs_cli_error("--date takes YYYY-MM-DD or a decimal year such as 2027.5, not '%s'", date);
    rs_calib_vectors_free(&v);
    return RS_EXIT_USAGE;
  }
  if (!isnan(declination)) {
    ho.declination_deg = declination;
  } else if (loc.have) {
    rs_wmm_field fld;
    if (!rs_cli_field_at(&loc, year, &fld)) {
      rs_calib_vectors_free(&v);
      return RS_EXIT_RUNTIME;
    }
    char what[200];
    rs_cli_field_describe(&loc, &fld, what, sizeof what);
    ho.declination_deg = fld.declination_deg;
    rs_cli_error("note: true north: declination %+.2f deg (%s)", fld.declination_deg, what);
  } else {
    ho.declination_deg = 0;
    rs_cli_error("note: no location: heading_deg is magnetic (give --location, "
                 "$RIGSCOPE_LOCATION or --declination for true north)");
  }
  ho.max_tilt_deg = max_tilt;
  if (have_acc && acc.reference > 0)
    ho.gravity = acc.reference;
  else if (accel_unit)
    ho.gravity = strcmp(accel_unit, "g") ? 9.80665 : 1.0;

  rs_strbuf b = RS_STRBUF_INIT;
  rs_csv_writer w;
  rs_csv_writer_init(&w, &b);
  const char *names[] = {"t",         "heading_deg", "magnetic_heading_deg", "roll_deg",
                         "pitch_deg", "tilt_deg",    "field_strength",       "inclination_deg",
                         "flags"};
  rs_csv_write_header(&w, v.t ? names : names + 1, v.t ? 9 : 8);
  for (size_t i = 0; i < v.n; i++) {
    double f[3];
    if (v.a) {
      if (have_acc)
        rs_calib_apply(&acc, v.a[i], f);
      else
        memcpy(f, v.a[i], sizeof f);
    }
    rs_heading h;
    rs_heading_from_raw(&mag, v.m[i], v.a ? f : NULL, &ho, &h);
    if (v.t)
      rs_csv_write_number(&w, v.t[i]);
    double row[7] = {h.heading_deg, h.magnetic_heading_deg, h.roll_deg,       h.pitch_deg,
                     h.tilt_deg,    h.field_strength,       h.inclination_deg};
    for (int k = 0; k < 7; k++)
      rs_csv_write_number(&w, row[k]);
    char flags[80];
    rs_heading_flags_text(h.flags, flags, sizeof flags);
    rs_csv_write_text(&w, flags);
    rs_csv_end_row(&w);
    if (b.len > 65536 || i + 1 == v.n) {
      fwrite(b.data, 1, b.len, stdout);
      rs_strbuf_clear(&b);
    }
  }
  rs_strbuf_free(&b);
  rs_calib_vectors_free(&v);
  if (fflush(stdout) != 0 || ferror(stdout)) {
    rs_cli_stdout_failed(errno);
    return RS_EXIT_RUNTIME;
  }
  return RS_EXIT_OK;
}
