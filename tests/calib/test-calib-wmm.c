/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The World Magnetic Model's evaluation (calib/rs_wmm.h) against every row
 * of the reference values (tests/calib/data, from the team's shared data):
 * X, Y, Z, H, F within 0.05 nT and D, I within 0.005°: half the rounding
 * step of the values (0.1 nT, 0.01°), i.e. the same numbers once rounded. Also: the coefficient
 * file's parser refuses broken files with the line, the validity flags, decimal years, and location
 * text.
 *
 * Arguments: the coefficient file (the project's calib/data/WMM2025.COF) and
 * the reference CSV (the project's copy): nothing here needs ../shared.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../common/check.h"
#include "rs_csv.h"
#include "rs_wmm.h"

static char *slurp(const char *path, size_t *len) {
  FILE *f = fopen(path, "rb");
  CHECK(f);
  CHECK(fseek(f, 0, SEEK_END) == 0);
  long n = ftell(f);
  CHECK(n > 0);
  rewind(f);
  char *buf = malloc((size_t)n + 1);
  CHECK(buf);
  CHECK(fread(buf, 1, (size_t)n, f) == (size_t)n);
  buf[n] = '\0';
  fclose(f);
  *len = (size_t)n;
  return buf;
}

static void reference_values(const rs_wmm_model *m, const char *csv_path) {
  size_t len;
  char *text = slurp(csv_path, &len);
  const rs_csv_column cols[] = {
      {"decimal_year", RS_CSV_REQUIRED}, {"height_km", RS_CSV_REQUIRED},
      {"lat_deg", RS_CSV_REQUIRED},      {"lon_deg", RS_CSV_REQUIRED},
      {"x_nT", RS_CSV_REQUIRED},         {"y_nT", RS_CSV_REQUIRED},
      {"z_nT", RS_CSV_REQUIRED},         {"h_nT", RS_CSV_REQUIRED},
      {"f_nT", RS_CSV_REQUIRED},         {"incl_deg", RS_CSV_REQUIRED},
      {"decl_deg", RS_CSV_REQUIRED},
  };
  rs_csv_table t;
  rs_error e;
  if (!rs_csv_load_text(text, len, cols, 11, &t, &e)) {
    fprintf(stderr, "%s: %s\n", csv_path, e.message);
    exit(1);
  }
  CHECK(t.nrows == 135);
  double worst_nT = 0, worst_deg = 0;
  for (size_t i = 0; i < t.nrows; i++) {
    rs_geo_location w = {rs_csv_at(&t, i, 2), rs_csv_at(&t, i, 3), rs_csv_at(&t, i, 1) * 1000};
    rs_wmm_field f;
    CHECK(rs_wmm_evaluate(m, &w, rs_csv_at(&t, i, 0), &f));
    double got[5] = {f.north_uT, f.east_uT, f.down_uT, f.horizontal_uT, f.total_uT};
    for (int k = 0; k < 5; k++) {
      double d = fabs(got[k] * 1000 - rs_csv_at(&t, i, 4 + (size_t)k));
      worst_nT = fmax(worst_nT, d);
      if (!(d <= 0.0501)) {
        fprintf(stderr, "line %lu: %s = %.3f nT, reference %.1f\n", t.line[i], cols[4 + k].name,
                got[k] * 1000, rs_csv_at(&t, i, 4 + (size_t)k));
        exit(1);
      }
    }
    double di = fabs(f.inclination_deg - rs_csv_at(&t, i, 9));
    double dd = fabs(f.declination_deg - rs_csv_at(&t, i, 10));
    worst_deg = fmax(worst_deg, fmax(di, dd));
    if (!(di <= 0.00501) || !(dd <= 0.00501)) {
      fprintf(stderr, "line %lu: I = %.4f (reference %.2f), D = %.4f (reference %.2f)\n", t.line[i],
              f.inclination_deg, rs_csv_at(&t, i, 9), f.declination_deg, rs_csv_at(&t, i, 10));
      exit(1);
    }
    /* every reference date is inside 2025.0 .. 2030.0 */
    CHECK(!(f.flags & RS_WMM_DATE_OUTSIDE));
  }
  printf("%zu reference values: largest difference %.4f nT, %.5f deg\n", t.nrows, worst_nT,
         worst_deg);
  rs_csv_table_free(&t);
  free(text);
}

static void parse_errors(const char *good, size_t len) {
  rs_wmm_model m;
  rs_error err;
  CHECK(!rs_wmm_parse("", 0, &m, &err));
  CHECK_HAS(err.message, "empty");
  CHECK(!rs_wmm_parse("hello world\n", 12, &m, &err));
  CHECK_HAS(err.message, "line 1");
  /* a coefficient line missing: the last one (12 12) cut off */
  const char *cut = strstr(good, " 12 12");
  CHECK(cut);
  CHECK(!rs_wmm_parse(good, (size_t)(cut - good), &m, &err));
  CHECK_HAS(err.message, "degree 12 order 12 are missing");
  /* a number spoiled */
  char *bad = malloc(len + 1);
  CHECK(bad);
  memcpy(bad, good, len + 1);
  char *p = strstr(bad, "-29351.8");
  CHECK(p);
  p[3] = 'x';
  CHECK(!rs_wmm_parse(bad, len, &m, &err));
  CHECK_HAS(err.message, "line 2: field 3");
  CHECK(err.line == 2 && err.code == RS_ERR_SYNTAX);
  free(bad);
  /* a line twice */
  const char *second = strchr(good, '\n') + 1, *third = strchr(second, '\n') + 1;
  size_t hl = (size_t)(third - good), l2 = (size_t)(third - second);
  char *dup = malloc(len + l2 + 1);
  CHECK(dup);
  memcpy(dup, good, hl);
  memcpy(dup + hl, second, l2);
  memcpy(dup + hl + l2, third, len - hl + 1);
  CHECK(!rs_wmm_parse(dup, len + l2, &m, &err));
  CHECK_HAS(err.message, "line 3: the coefficients of degree 1 order 0 come twice");
  free(dup);
}

static void validity(const rs_wmm_model *m) {
  CHECK_STR(m->name, "WMM-2025");
  CHECK(m->degree == 12);
  CHECK_NEAR(m->valid_from, 2025.0, 0);
  CHECK_NEAR(m->valid_to, 2030.0, 0);
  rs_geo_location w = {51.5, -0.1, 0};
  rs_wmm_field f;
  char text[600];
  CHECK(rs_wmm_evaluate(m, &w, 2024.9, &f));
  CHECK(f.flags & RS_WMM_DATE_OUTSIDE);
  rs_wmm_flags_text(m, &f, text, sizeof text);
  CHECK_HAS(text, "outside WMM-2025's validity");
  CHECK(rs_wmm_evaluate(m, &w, 2030.01, &f));
  CHECK(f.flags & RS_WMM_DATE_OUTSIDE);
  CHECK(rs_wmm_evaluate(m, &w, 2030.0, &f));
  CHECK(!(f.flags & RS_WMM_DATE_OUTSIDE));
  rs_wmm_flags_text(m, &f, text, sizeof text);
  CHECK_STR(text, "");
  w.height_m = 900e3;
  CHECK(rs_wmm_evaluate(m, &w, 2026, &f));
  CHECK(f.flags & RS_WMM_HEIGHT_OUTSIDE);
  /* near the north magnetic pole (about 85.8° N, 139° E in 2025): weak H */
  rs_geo_location pole = {85.8, 139.3, 0};
  CHECK(rs_wmm_evaluate(m, &pole, 2025.5, &f));
  CHECK(f.flags & (RS_WMM_BLACKOUT | RS_WMM_NEAR_POLE));
  /* the geographic pole itself evaluates */
  rs_geo_location np = {90, 0, 0};
  CHECK(rs_wmm_evaluate(m, &np, 2025.5, &f));
  CHECK(isfinite(f.declination_deg) && f.total_uT > 50 && f.total_uT < 60);
  rs_geo_location nan_place = {NAN, 0, 0};
  CHECK(!rs_wmm_evaluate(m, &nan_place, 2025.5, &f));
}

static void dates_and_places(void) {
  CHECK_NEAR(rs_wmm_decimal_year(2025, 1, 1, 0), 2025.0, 1e-12);
  CHECK_NEAR(rs_wmm_decimal_year(2025, 7, 2, 0.5), 2025 + 182.5 / 365, 1e-12);
  CHECK_NEAR(rs_wmm_decimal_year(2028, 12, 31, 0), 2028 + 365.0 / 366, 1e-12);
  CHECK(isnan(rs_wmm_decimal_year(2025, 2, 29, 0)));
  CHECK(!isnan(rs_wmm_decimal_year(2028, 2, 29, 0)));
  CHECK(isnan(rs_wmm_decimal_year(2025, 13, 1, 0)));

  rs_geo_location w;
  rs_error err;
  char text[100];
  CHECK(rs_geo_location_parse("51.48,-0.01", &w, &err));
  CHECK_NEAR(w.lat_deg, 51.48, 0);
  CHECK_NEAR(w.lon_deg, -0.01, 0);
  CHECK_NEAR(w.height_m, 0, 0);
  CHECK(rs_geo_location_parse(" -33.9 , 151.2 , 45 ", &w, &err));
  CHECK_NEAR(w.height_m, 45, 0);
  CHECK(rs_geo_location_parse("10,240", &w, &err));
  CHECK_NEAR(w.lon_deg, -120, 1e-12);
  rs_geo_location_format(&w, text, sizeof text);
  CHECK_STR(text, "10.0000\xC2\xB0 N, 120.0000\xC2\xB0 W, 0 m");
  CHECK(!rs_geo_location_parse("91,0", &w, &err));
  CHECK_HAS(err.message, "latitude 91");
  CHECK(!rs_geo_location_parse("51.5", &w, &err));
  CHECK_HAS(err.message, "needs a latitude and a longitude");
  CHECK(!rs_geo_location_parse("51.5,", &w, &err));
  CHECK_HAS(err.message, "is not a location");
  CHECK(!rs_geo_location_parse("51,5,0,0", &w, &err));
  CHECK_HAS(err.message, "more than three");
  CHECK(!rs_geo_location_parse("51.5;0", &w, &err));
  CHECK(!rs_geo_location_parse("", &w, &err));
  CHECK_HAS(err.message, "latitude,longitude");
}

int main(int argc, char **argv) {
  CHECK(argc == 3);
  size_t len;
  char *cof = slurp(argv[1], &len);
  rs_wmm_model m;
  rs_error err;
  if (!rs_wmm_parse(cof, len, &m, &err)) {
    fprintf(stderr, "%s: %s\n", argv[1], err.message);
    return 1;
  }
  reference_values(&m, argv[2]);
  validity(&m);
  parse_errors(cof, len);
  dates_and_places();
  free(cof);
  return 0;
}
