/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * libFuzzer harness for the readings `calibrate` fits (calib/): a sensor
 * CSV with calibrate's columns goes through the magnetometer collector
 * and fit, the accelerometer's six faces and the gyro's rest bias, as the
 * command does. Each fit either says why it could not be made or gives a
 * calibration with finite numbers that its own file format reads back.
 */
#include "fuzz-common.h"
#include "rs_accel.h"
#include "rs_calib_json.h"
#include "rs_csv.h"
#include "rs_gyro.h"
#include "rs_mag.h"

#define MAX_ROWS 600 /* the fits are O(n) or more: keep runs short */

static const rs_csv_column COLS[] = {{"t|t_s", 0},      {"mx|mx_uT", 0},    {"my|my_uT", 0},
                                     {"mz|mz_uT", 0},   {"ax|ax_m_s2", 0},  {"ay|ay_m_s2", 0},
                                     {"az|az_m_s2", 0}, {"gx|gx_rad_s", 0}, {"gy|gy_rad_s", 0},
                                     {"gz|gz_rad_s", 0}};

static void check_result(const rs_calib *c, bool fitted) {
  for (int i = 0; i < 3; i++) {
    FUZZ_CHECK(isfinite(c->offset[i]));
    for (int j = 0; j < 3; j++)
      FUZZ_CHECK(isfinite(c->matrix[i][j]));
  }
  if (!c->accepted)
    FUZZ_CHECK(c->reasons.n > 0); /* a refusal says why */
  if (!fitted)
    return;
  rs_strbuf b = RS_STRBUF_INIT;
  FUZZ_CHECK(rs_calib_to_json(c, &b, false));
  rs_calib back;
  rs_error err;
  bool ok = rs_calib_from_json(rs_strbuf_str(&b), b.len, &back, &err);
  if (!ok)
    fprintf(stderr, "written:\n%s\nread back: %s\n", rs_strbuf_str(&b), err.message);
  FUZZ_CHECK(ok);
  rs_strbuf_free(&b);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  char *text = fuzz_exact(data, size);
  rs_csv_table t;
  rs_error e;
  bool loaded = rs_csv_load_text(text, size, COLS, 10, &t, &e);
  free(text);
  if (!loaded) {
    FUZZ_CHECK(e.message[0] != '\0');
    rs_csv_table_free(&t);
    return 0;
  }
  size_t n = t.nrows < MAX_ROWS ? t.nrows : MAX_ROWS;
  static double m[MAX_ROWS][3], a[MAX_ROWS][3], g[MAX_ROWS][3];
  for (size_t i = 0; i < n; i++)
    for (int k = 0; k < 3; k++) {
      m[i][k] = rs_csv_at(&t, i, 1 + (size_t)k);
      a[i][k] = rs_csv_at(&t, i, 4 + (size_t)k);
      g[i][k] = rs_csv_at(&t, i, 7 + (size_t)k);
    }
  bool have_m = t.present[1] && t.present[2] && t.present[3];
  bool have_a = t.present[4] && t.present[5] && t.present[6];
  bool have_g = t.present[7] && t.present[8] && t.present[9];
  rs_csv_table_free(&t);
  if (have_m) {
    rs_mag_collector *col = rs_mag_collector_new(NULL);
    FUZZ_CHECK(col);
    for (size_t i = 0; i < n; i++)
      (void)rs_mag_collector_add(col, m[i], have_a ? a[i] : NULL);
    rs_mag_options o;
    rs_mag_options_default(&o);
    o.unit = "uT";
    rs_calib c;
    rs_mag_quality q;
    (void)rs_mag_collector_calibrate(col, &o, &c, &q);
    check_result(&c, q.fitted);
    FUZZ_CHECK(!q.accepted || q.fitted);
    rs_mag_collector_free(col);
  }
  if (have_a) {
    rs_accel6_config cfg;
    rs_accel6_config_default(&cfg);
    static rs_accel6 st;
    rs_accel6_init(&st, &cfg);
    for (size_t i = 0; i < n; i++)
      (void)rs_accel6_add(&st, a[i], have_g ? g[i] : NULL);
    rs_calib c;
    bool fitted = rs_accel6_fit(&st, &c);
    check_result(&c, fitted);
  }
  if (have_g) {
    rs_gyro_config cfg;
    rs_gyro_config_default(&cfg);
    rs_gyro_bias gb;
    rs_gyro_bias_init(&gb, &cfg);
    for (size_t i = 0; i < n; i++)
      (void)rs_gyro_bias_add(&gb, g[i], have_a ? a[i] : NULL);
    rs_calib c;
    bool fitted = rs_gyro_bias_fit(&gb, &c);
    check_result(&c, fitted);
  }
  return 0;
}
