/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rigscope-cli field: the Earth's magnetic field at a place and a date from
 * the World Magnetic Model (calib/rs_wmm.h evaluates it; the core finds the
 * coefficient file): declination, inclination, intensities and the north /
 * east / down components.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli-location.h"
#include "cli.h"
#include "rs-field-model.h"
#include "rs_json.h"

static void print_text(const rs_wmm_model *m, const rs_geo_location *w, const char *date,
                       const rs_wmm_field *f) {
  char where[100];
  rs_geo_location_format(w, where, sizeof where);
  printf("%s at %s on %s (%.3f)\n", m->name, where, date, f->decimal_year);
  printf("declination        %8.2f deg (%s of true north)\n", f->declination_deg,
         f->declination_deg < 0 ? "west" : "east");
  printf("inclination        %8.2f deg (%s)\n", f->inclination_deg,
         f->inclination_deg < 0 ? "up: southern magnetic hemisphere" : "down");
  printf("total intensity    %8.1f nT\n", f->total_uT * 1000);
  printf("horizontal         %8.1f nT\n", f->horizontal_uT * 1000);
  printf("north (X)          %8.1f nT\n", f->north_uT * 1000);
  printf("east (Y)           %8.1f nT\n", f->east_uT * 1000);
  printf("down (Z)           %8.1f nT\n", f->down_uT * 1000);
}

static void print_json(const rs_wmm_model *m, const rs_geo_location *w, const char *date,
                       const rs_wmm_field *f, const char *warnings) {
  rs_strbuf b = RS_STRBUF_INIT;
  rs_json_writer j;
  rs_json_writer_init(&j, &b, true);
  rs_json_begin_object(&j);
  rs_json_key(&j, "model");
  rs_json_write_string(&j, m->name);
  rs_json_key(&j, "lat_deg");
  rs_json_write_number(&j, w->lat_deg);
  rs_json_key(&j, "lon_deg");
  rs_json_write_number(&j, w->lon_deg);
  rs_json_key(&j, "height_m");
  rs_json_write_number(&j, w->height_m);
  rs_json_key(&j, "date");
  rs_json_write_string(&j, date);
  rs_json_key(&j, "decimal_year");
  rs_json_write_number(&j, f->decimal_year);
  const struct {
    const char *k;
    double v;
  } v[] = {
      {"declination_deg", f->declination_deg}, {"inclination_deg", f->inclination_deg},
      {"total_nT", f->total_uT * 1000},        {"horizontal_nT", f->horizontal_uT * 1000},
      {"north_nT", f->north_uT * 1000},        {"east_nT", f->east_uT * 1000},
      {"down_nT", f->down_uT * 1000},
  };
  for (size_t i = 0; i < G_N_ELEMENTS(v); i++) {
    rs_json_key(&j, v[i].k);
    rs_json_write_number(&j, v[i].v);
  }
  rs_json_key(&j, "valid");
  rs_json_write_bool(&j, !(f->flags & (RS_WMM_DATE_OUTSIDE | RS_WMM_HEIGHT_OUTSIDE)));
  rs_json_key(&j, "warnings");
  rs_json_begin_array(&j);
  if (*warnings)
    rs_json_write_string(&j, warnings);
  rs_json_end_array(&j);
  rs_json_end_object(&j);
  rs_json_writer_finish(&j);
  rs_cli_print_json(&b);
}

int rs_cli_field(int argc, char **argv) {
  g_autofree char *date = NULL, *location = NULL;
  double lat = NAN, lon = NAN, height = NAN;
  gboolean json = FALSE;
  GOptionEntry entries[] = {
      {"lat", 0, 0, G_OPTION_ARG_DOUBLE, &lat, "Geodetic latitude, degrees north", "DEG"},
      {"lon", 0, 0, G_OPTION_ARG_DOUBLE, &lon, "Longitude, degrees east", "DEG"},
      {"height-m", 0, 0, G_OPTION_ARG_DOUBLE, &height,
       "Height above the WGS84 ellipsoid in metres (default 0)", "H"},
      {"location", 'l', 0, G_OPTION_ARG_STRING, &location,
       "The place as lat,lon[,h] instead of --lat/--lon (default: $RIGSCOPE_LOCATION)",
       "LAT,LON[,H]"},
      {"date", 'd', 0, G_OPTION_ARG_STRING, &date,
       "YYYY-MM-DD or a decimal year such as 2027.5 (default: today, UTC)", "DATE"},
      {"json", 'j', 0, G_OPTION_ARG_NONE, &json, "Print JSON", NULL},
      {NULL}};
  gboolean ok = rs_cli_parse_options(
      &argc, &argv, "- the Earth's magnetic field at a place (World Magnetic Model)", entries,
      "Prints the declination (east of true north positive), the inclination (dip,\n"
      "down positive), the total and horizontal intensity and the north, east and\n"
      "down components in nT, from the World Magnetic Model (WMM2025: valid\n"
      "2025.0 to 2030.0; outside that, or above 850 km, it warns and extrapolates).\n"
      "The model's file: $RIGSCOPE_WMM, else the installed share/rigscope/WMM2025.COF.\n"
      "Exit status: 0 done (also with a warning), 1 no model file, 2 usage error.");
  if (!ok)
    return RS_EXIT_USAGE;
  if (!rs_cli_no_arguments(argc, argv))
    return RS_EXIT_USAGE;
  if (location && (!isnan(lat) || !isnan(lon))) {
    rs_cli_error("give either --location or --lat and --lon, not both");
    return RS_EXIT_USAGE;
  }
  g_autoptr(GError) error = NULL;
  rs_geo_location w = {lat, lon, isnan(height) ? 0 : height};
  if (isnan(lat) != isnan(lon)) {
    rs_cli_error("field needs both --lat and --lon (see 'rigscope-cli field --help')");
    return RS_EXIT_USAGE;
  }
  if (isnan(lat)) {
    gboolean have;
    if (!rs_field_location_default(location, &w, &have, &error)) {
      rs_cli_error("%s", error->message);
      return RS_EXIT_USAGE;
    }
    if (!have) {
      rs_cli_error("field needs a place: --lat and --lon, --location, or $RIGSCOPE_LOCATION "
                   "(see 'rigscope-cli field --help')");
      return RS_EXIT_USAGE;
    }
    if (!isnan(height))
      w.height_m = height;
  } else if (fabs(lat) > 90 || fabs(lon) > 360 || !isfinite(w.height_m)) {
    rs_cli_error("--lat is -90..90 and --lon -180..180 (or 0..360) degrees");
    return RS_EXIT_USAGE;
  }
  char date_text[32];
  double year;
  if (date) {
    year = rs_cli_decimal_year(date);
    if (isnan(year)) {
      rs_cli_error("--date takes YYYY-MM-DD or a decimal year such as 2027.5, not '%s'", date);
      return RS_EXIT_USAGE;
    }
    g_strlcpy(date_text, date, sizeof date_text);
  } else {
    g_autoptr(GDateTime) now = g_date_time_new_now_utc();
    g_autofree char *d = g_date_time_format(now, "%Y-%m-%d");
    g_strlcpy(date_text, d, sizeof date_text);
    year = rs_cli_decimal_year(NULL);
  }
  const rs_wmm_model *m = rs_field_model_get(&error);
  if (!m) {
    rs_cli_error("%s", error->message);
    return RS_EXIT_RUNTIME;
  }
  rs_wmm_field f;
  if (!rs_wmm_evaluate(m, &w, year, &f)) {
    rs_cli_error("the place or the date is not a number");
    return RS_EXIT_USAGE;
  }
  char warnings[800];
  rs_wmm_flags_text(m, &f, warnings, sizeof warnings);
  if (*warnings)
    rs_cli_error("warning: %s", warnings);
  if (json)
    print_json(m, &w, date_text, &f, warnings);
  else
    print_text(m, &w, date_text, &f);
  return RS_EXIT_OK;
}
