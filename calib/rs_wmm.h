/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The Earth's main magnetic field from the World Magnetic Model (WMM2025 and
 * any later model in the same coefficient layout): declination, inclination
 * and intensity for a place and a date.
 *
 * The model is a spherical harmonic expansion of the geomagnetic potential,
 * degree and order 12, with Gauss coefficients g, h [nT] at the epoch and
 * their secular variation ġ, ḣ [nT/year]; at a decimal year t the
 * coefficients are g + (t − epoch) ġ. The place is geodetic (latitude,
 * longitude, height above the WGS84 ellipsoid); it is turned into geocentric
 * spherical coordinates, the field is summed there with Schmidt
 * semi-normalised associated Legendre functions, and the result is rotated
 * back to the geodetic north / east / down frame (NOAA's WMM2025 technical
 * report, "Equations for computing the magnetic field").
 *
 * Pure: the caller reads the coefficient file (NOAA's WMM.COF text) and
 * hands its text to rs_wmm_parse; nothing here touches files.
 */
#pragma once

#include <stdbool.h>
#include <stddef.h>

#include "rs_error.h"

#define RS_WMM_MAX_DEGREE 12

typedef struct {
  char name[32];               /* "WMM-2025" */
  double epoch;                /* decimal year, 2025.0 */
  double valid_from, valid_to; /* epoch .. epoch + 5 */
  int degree;                  /* highest degree in the file (12) */
  /* [n][m], n = 1..degree, m = 0..n; nT and nT/year */
  double g[RS_WMM_MAX_DEGREE + 1][RS_WMM_MAX_DEGREE + 1];
  double h[RS_WMM_MAX_DEGREE + 1][RS_WMM_MAX_DEGREE + 1];
  double gdot[RS_WMM_MAX_DEGREE + 1][RS_WMM_MAX_DEGREE + 1];
  double hdot[RS_WMM_MAX_DEGREE + 1][RS_WMM_MAX_DEGREE + 1];
} rs_wmm_model;

/*
 * Read a coefficient file's text: a header line "epoch name date", lines
 * "n m g h ġ ḣ", and the end marker (a line of 9s, or the end of the text).
 * Every coefficient from degree 1 to the highest one given must be there
 * once. False with err filled otherwise (its line set, and the message
 * starting "line 7: ", when about one line).
 */
bool rs_wmm_parse(const char *text, size_t len, rs_wmm_model *m, rs_error *err);

/* Where: geodetic latitude (north positive) and longitude (east positive) in
 * degrees, height above the WGS84 ellipsoid in metres. */
typedef struct {
  double lat_deg, lon_deg, height_m;
} rs_geo_location;

/* The valid heights of the WMM: 1 km below to 850 km above the ellipsoid. */
#define RS_WMM_MIN_HEIGHT_M (-1000.0)
#define RS_WMM_MAX_HEIGHT_M 850000.0

enum {
  RS_WMM_DATE_OUTSIDE = 1u << 0,   /* the date is outside the model's validity */
  RS_WMM_HEIGHT_OUTSIDE = 1u << 1, /* the height is outside −1 .. 850 km */
  RS_WMM_NEAR_POLE = 1u << 2,      /* horizontal field below 6000 nT: declination
                                      unreliable (NOAA's caution zone) */
  RS_WMM_BLACKOUT = 1u << 3        /* below 2000 nT: compass headings meaningless */
};

typedef struct {
  double north_uT, east_uT, down_uT; /* X, Y, Z in the geodetic frame */
  double horizontal_uT, total_uT;    /* H, F */
  double declination_deg;            /* D, east of true north positive */
  double inclination_deg;            /* I, dip below horizontal positive */
  double decimal_year;               /* the date evaluated */
  unsigned flags;                    /* RS_WMM_* */
} rs_wmm_field;

/*
 * The field at a place and decimal year. Outside the model's dates or
 * heights it still evaluates (the secular variation extrapolated) and sets
 * the flag: the caller warns. Latitudes are clamped to ±90; at the poles
 * themselves the declination is that of the meridian given by lon_deg.
 * False (out untouched) for non-finite input.
 */
bool rs_wmm_evaluate(const rs_wmm_model *m, const rs_geo_location *where, double decimal_year,
                     rs_wmm_field *out);

/* Decimal year of a calendar date (Gregorian): year + (day of year − 1) /
 * days in the year, as NOAA counts it; the time of day as a fraction of
 * that day (0 at 00:00). NAN for an impossible date (month 13, 30 Feb). */
double rs_wmm_decimal_year(int year, int month, int day, double day_fraction);

/* The warnings of flags as sentences for the user, joined with "; " into
 * out ("" when none): what is off and what it means. */
void rs_wmm_flags_text(const rs_wmm_model *m, const rs_wmm_field *f, char *out, size_t cap);

/* Parse a location "φ,λ[,h]" (degrees, degrees, metres; spaces allowed):
 * false with err filled for anything else, a latitude beyond ±90 or a
 * longitude beyond ±360. */
bool rs_geo_location_parse(const char *text, rs_geo_location *out, rs_error *err);
/* "51.5000° N, 0.1000° W, 12 m" */
void rs_geo_location_format(const rs_geo_location *where, char *out, size_t cap);
