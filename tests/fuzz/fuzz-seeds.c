/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Seed corpora for the fuzz targets, from what the tests feed the same
 * readers: their inline examples, and the generators the tests use
 * (tests/airframe/motor-sim.h for motor logs, tests/core/gen-capture.c
 * for captures, the writers' own output for calibrations and airframes).
 *   fuzz-seeds csv|json|calib|calib-readings|airframe|motor-log|import|library DIR
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gen-capture.h"
#include "motor-sim.h"
#include "rs_af_io.h"
#include "rs_airframe.h"
#include "rs_calib_json.h"
#include "rs_csv.h"
#include "rs_json.h"

static const char *out_dir, *target;
static int count;

static void put(const void *data, size_t len) {
  char path[4096];
  snprintf(path, sizeof path, "%s/%s-%03d", out_dir, target, count++);
  FILE *f = fopen(path, "wb");
  if (!f || fwrite(data, 1, len, f) != len || fclose(f) != 0) {
    perror(path);
    exit(1);
  }
}

static void put_text(const char *s) { put(s, strlen(s)); }

static void put_buf(rs_strbuf *b) {
  put(rs_strbuf_str(b), b->len);
  rs_strbuf_free(b);
}

/* ---- text tables ---- */

static const char *const CSV[] = {
    /* tests/common/test-csv.c */
    "# recorded by hand\n\nextra,mz,my,mx\na,3,2,1\n  # a comment between rows\nb, -6.5 ,5e-1,  "
    "4\n",
    "mx,my,mz\r\n1,2,3\r\n4,5,6\r\n",
    "name,mx,my,mz\n\"a,b\",1,2,3\n\"say \"\"hi\"\"\",4,5,6\n",
    "a,b,c,d,e\n1,2,x,,5\n-1e-300,+7,\"q\",3,\n",
    "a,bb,c,e\n1,2,3,4\n",
    /* tests/calib: calib-gen's columns */
    "t,mx,my,mz,ax,ay,az,gx,gy,gz\n"
    "0.0000,21.4,-3.2,40.1,0.01,0.02,9.81,0.001,-0.002,0.0005\n"
    "0.0500,22.0,-2.8,39.7,0.03,-0.01,9.80,0.002,-0.001,0.0003\n"
    "0.1000,-18.3,10.5,41.2,0.02,0.00,9.79,0.000,0.001,-0.0004\n",
    /* the session export's names (units in the header) */
    "t_s,ax_m_s2,ay_m_s2,az_m_s2,gx_rad_s,gy_rad_s,gz_rad_s,mx_uT,my_uT,mz_uT,dthx_rad,dthy_rad,"
    "dthz_rad,dt_s\n"
    "0.05,0.1,0.2,-9.8,0.01,0,0,20,-4,38,0.0005,0,0,0.05\n"
    "0.10,0.1,0.2,-9.8,0.01,0,0,,,,0.0005,0,0,0.05\n",
    /* gcs/model input with delta angles, and a truth */
    "t,dtheta_x,dtheta_y,dtheta_z,dt,ax,ay,az,mx,my,mz\n"
    "0.01,0.001,0,0,0.01,0,0,-9.81,20,0,40\n0.02,0.001,0,0,0.01,0,0,-9.81,,,\n",
    "t,qw,qx,qy,qz,movement\n0,1,0,0,0,1\n0.01,0.9999,0.01,0,0,1\n0.02,nan,nan,nan,nan,0\n",
    "t_s,gyr_x_rad_s,gyr_y_rad_s,gyr_z_rad_s,acc_x_m_s2,acc_y_m_s2,acc_z_m_s2,mag_x_uT,"
    "mag_y_uT,mag_z_uT\n0,0,0,0,0,0,9.8,20,0,-40\n",
    /* fit motor's columns */
    "t,throttle,rpm,thrust_g,torque_g\n0,0,0,-2.3,0.2\n0.01,50,6000,300,12\n",
};

static void seeds_csv(void) {
  for (size_t i = 0; i < sizeof CSV / sizeof *CSV; i++)
    put_text(CSV[i]);
}

/* ---- sensor readings for calibrate, as tests/calib/calib-gen makes them ---- */

static void reading(rs_strbuf *b, double t, const double m[3], const double f[3],
                    const double w[3]) {
  rs_strbuf_printf(b, "%.4f,%.3f,%.3f,%.3f,%.4f,%.4f,%.4f,%.5f,%.5f,%.5f\n", t, m[0], m[1], m[2],
                   f[0], f[1], f[2], w[0], w[1], w[2]);
}

static void seeds_readings(void) {
  const char *head = "t,mx,my,mz,ax,ay,az,gx,gy,gz\n";
  const double zero[3] = {0, 0, 0};
  /* magnetometer: a distorted field turned through every direction */
  rs_strbuf b = RS_STRBUF_INIT;
  rs_strbuf_puts(&b, head);
  uint32_t s = 99;
  for (int i = 0; i < 300; i++) {
    double u = (s = s * 1664525u + 1013904223u) / 4294967296.0 * 2 - 1;
    double ph = (s = s * 1664525u + 1013904223u) / 4294967296.0 * 2 * M_PI;
    double r = sqrt(1 - u * u), d[3] = {r * cos(ph), r * sin(ph), u};
    double m[3] = {12 + 47 * d[0] + 3 * d[1], -7 + 44 * d[1], 30 + 51 * d[2]};
    double f[3] = {9.81 * d[2], 0.3, -9.81 * d[0]};
    reading(&b, i * 0.0133, m, f, zero);
  }
  put_buf(&b);
  /* accelerometer: six still faces, each put down first */
  rs_strbuf_puts(&b, head);
  double t = 0;
  for (int face = 0; face < 6; face++)
    for (int i = 0; i < 120; i++, t += 0.01) {
      double f[3] = {0.3, -0.4, 0.6}, w[3] = {0.01, 0.01, 0.01};
      f[face / 2] += (face % 2 ? 9.81 : -9.81) * 1.02;
      if (i < 20)
        f[0] += 1.5 * sin(i), w[1] = 0.5;
      reading(&b, t, zero, f, w);
    }
  put_buf(&b);
  /* gyro at rest */
  rs_strbuf_puts(&b, head);
  for (int i = 0; i < 300; i++) {
    double f[3] = {0.02, -0.03, -9.81}, w[3] = {0.021 + 0.0005 * sin(i), -0.034, 0.008};
    reading(&b, i * 0.01, zero, f, w);
  }
  put_buf(&b);
}

/* ---- JSON ---- */

static const char *const JSON[] = {
    /* tests/common/test-json.c's kinds of values */
    "{\"a\": [1, 2.5, -3e-7, true, false, null], \"b\": {\"c\": \"d\\n\\u00e9\\ud83d\\ude00\"}}",
    "[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[0]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]",
    "  \"just a string with \\\"quotes\\\" and \\\\ and \\/\"  ",
    "[1e308, -1e-308, 0, -0, 0.1, 123456789012345678901234567890, 5e-324]",
    "{\"\": {}, \"x\": [], \"y\": [{}], \"\\u0000\": 1}",
};

static void seeds_json(void) {
  for (size_t i = 0; i < sizeof JSON / sizeof *JSON; i++)
    put_text(JSON[i]);
}

/* ---- calibrations: what calibrate writes ---- */

static void seeds_calib(void) {
  for (int k = 0; k < 3; k++) {
    rs_calib c;
    rs_calib_init(&c, (rs_calib_kind)k);
    strcpy(c.method, k == 0 ? "ellipsoid" : k == 1 ? "six-face" : "rest");
    strcpy(c.unit, k == 0 ? "uT" : k == 1 ? "m/s2" : "rad/s");
    c.offset[0] = 12.5;
    c.offset[1] = -3.25;
    c.offset[2] = 40.0;
    c.matrix[0][1] = c.matrix[1][0] = 0.02;
    c.matrix[2][2] = 1.05;
    c.reference = k == 0 ? 48.2 : k == 1 ? 9.80665 : 0;
    c.inclination_deg = k == 0 ? 64.5 : NAN;
    c.residual_rms_pct = 0.8;
    c.coverage_pct = 83;
    c.samples = 1200;
    c.outliers = 3;
    c.accepted = k != 1;
    if (k == 1)
      rs_calib_text_add(&c.reasons, "the %s face is missing", "z down");
    rs_calib_text_add(&c.notes, "fitted on %d readings", 1200);
    for (int pretty = 0; pretty < 2; pretty++) {
      rs_strbuf b = RS_STRBUF_INIT;
      rs_calib_to_json(&c, &b, pretty);
      put_buf(&b);
    }
  }
  /* tests/calib/test-calib-json.c: a hand-written minimal file */
  put_text("{\"format\": \"rigscope-calibration\", \"version\": 1, \"kind\": \"mag\", "
           "\"offset\": [1, 2, 3], \"matrix\": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "
           "\"field_strength\": 50, \"axes\": \"x,-y,-z\"}");
}

/* ---- airframe files ---- */

static sim_log motor_log(int variant) {
  sim_motor m = sim_lesson();
  m.seed = 5;
  sim_segment seg[40];
  size_t n = sim_lesson_schedule(seg, 40);
  if (variant == 1)
    m.unit = RS_AF_THROTTLE_PERCENT;
  if (variant == 2) {
    m.unit = RS_AF_THROTTLE_US;
    m.use_quad = true;
    m.quad[0] = -0.00023;
    m.quad[1] = 1.5;
    m.quad[2] = -1200.0;
    n = 0;
    seg[n++] = (sim_segment){0.0, 1.0};
    for (int d = 1200; d <= 2000; d += 200)
      seg[n++] = (sim_segment){(d - 1000) / 1000.0, 1.0};
  }
  m.rate_hz = 25; /* a few hundred rows: small seeds */
  return sim_run(&m, seg, n);
}

static void seeds_airframe(void) {
  rs_airframe af;
  rs_airframe_default(&af);
  rs_strbuf b = RS_STRBUF_INIT;
  rs_airframe_to_json(&af, &b);
  put_buf(&b);
  /* tests/airframe/af-testdata.c parts, and one in SI with propulsion */
  put_text("{\n  \"name\": \"test quad\",\n  \"units\": \"g_cm\",\n  \"frame\": \"x\",\n"
           "  \"rotors\": 4,\n"
           "  \"motor\": {\"mass\": 50, \"distance\": 20, \"height\": 3, \"radius\": 1.4},\n"
           "  \"esc\": {\"mass\": 20, \"width\": 2.5, \"length\": 4.5, \"distance\": 10},\n"
           "  \"hub\": {\"radius\": 6, \"height\": 4},\n"
           "  \"arm\": {\"mass\": 30, \"radius\": 0.8, \"length\": 14},\n"
           "  \"total_mass\": 1200\n}\n");
  put_text("{\"name\": \"si\", \"units\": \"si\", \"frame\": \"plus\", \"rotors\": 4,"
           " \"motor\": {\"mass\": 0.05, \"distance\": 0.2, \"height\": 0.03, \"radius\": 0.014},"
           " \"esc\": {\"mass\": 0.02, \"width\": 0.025, \"length\": 0.045, \"distance\": 0.1},"
           " \"hub\": {\"radius\": 0.06, \"height\": 0.04},"
           " \"arm\": {\"mass\": 0.03, \"radius\": 0.008, \"length\": 0.14},"
           " \"propulsion\": {\"C_R\": 1148, \"omega_b\": -141.4, \"c_T\": 1.105e-5}}");
  /* a fits file as fit motor writes it */
  sim_motor m = sim_lesson();
  sim_log l = motor_log(0);
  rs_af_motor_log log = sim_as_log(&l, &m);
  rs_af_motor_options o;
  rs_af_motor_options_init(&o);
  static rs_af_fit_run runs[RS_AF_FIT_KINDS];
  size_t n = rs_af_motor_fit_many(&log, NULL, 0, &o, runs);
  rs_af_fit_entry e[RS_AF_FIT_KINDS];
  size_t ne = 0;
  for (size_t i = 0; i < n; i++)
    if (!runs[i].skipped)
      e[ne++] = (rs_af_fit_entry){runs[i].kind, runs[i].status == RS_AF_OK ? &runs[i].fit : NULL,
                                  runs[i].reason};
  rs_af_fits_meta meta = {"lesson.csv", RS_AF_THROTTLE_FRACTION, false};
  rs_strbuf f = RS_STRBUF_INIT;
  rs_af_fits_write(&f, e, ne, &meta);
  put_buf(&f);
  rs_af_fit_runs_clear(runs, n);
  sim_free(&l);
}

/* ---- motor-test logs, as af-testdata writes them ---- */

static void seeds_motor(void) {
  static const char *const names[3][5] = {{"t", "throttle", "omega", "thrust", "torque"},
                                          {"t", "throttle", "rpm", "thrust_g", "torque_g"},
                                          {"t", "throttle", "omega", "thrust", NULL}};
  for (int v = 0; v < 3; v++) {
    sim_log l = motor_log(v);
    size_t nc = v == 2 ? 4 : 5;
    rs_strbuf b = RS_STRBUF_INIT;
    rs_csv_writer w;
    rs_csv_writer_init(&w, &b);
    w.digits = 6;
    rs_csv_write_header(&w, names[v], nc);
    for (size_t i = 0; i < l.n; i++) {
      double rpm = l.omega[i] * 60.0 / (2.0 * M_PI);
      double row[5] = {l.t[i], l.raw[i], v == 1 ? rpm : l.omega[i],
                       v == 1 ? l.thrust[i] / (1e-3 * RS_AF_G0) * 2.0 : l.thrust[i],
                       v == 1 ? l.torque[i] / (1e-3 * RS_AF_G0 * 0.05) : l.torque[i]};
      rs_csv_write_row(&w, row, nc);
    }
    put_buf(&b);
    sim_free(&l);
  }
}

/* ---- captures, as tests/core generates them ---- */

static void capture(double seconds, unsigned drop_every, uint32_t t0, uint32_t seed, FILE *f) {
  gen_capture_opts o = {.seconds = seconds, .drop_every = drop_every, .t0_us = t0, .seed = seed};
  gen_capture_stats st;
  if (gen_capture_write(f, &o, &st) != 0)
    exit(1);
}

static void seeds_import(void) {
  for (int k = 0; k < 4; k++) {
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    capture(k == 0 ? 1.0 : 0.6, k == 1 ? 5u : 0u, k == 2 ? 4294000000u : 1000u, (uint32_t)k + 1, f);
    if (k == 3) /* the rig restarted: a second boot follows */
      capture(0.6, 0, 1000, 9, f);
    fclose(f);
    put(buf, len);
    free(buf);
  }
}

/* ---- edit programs for fuzz-library (its input format): one per kind
 * of edit, on the first tables ---- */

static void seeds_library(void) {
  static const unsigned char progs[][16] = {
      {0, 0, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8},       /* set a cell (an int64) */
      {3, 1, 0, 1, 2, 9},                            /* a small int */
      {5, 2, 1, 2},                                  /* delete a row */
      {6, 3, 0, 3, 4, 200, 'x', 'y'},                /* copy a row */
      {7, 0, 0, 4},                                  /* drop a table */
      {0, 0, 0, 5, 1},                               /* user_version 1 */
      {0, 0, 0, 6, 1, 7},                            /* a foreign application id */
      {2, 3, 0, 7},                                  /* drop a column */
      {4, 1, 0, 8},                                  /* rename a column */
      {1, 0, 0, 9, 0, 1, 2, 0, 0, 3, 'a', 'b', 'c'}, /* schema text, then a cell */
      {0, 0, 0, 10, 100, 0, 0, 0x55},                /* a byte of the file */
      {9, 0, 0, 11},                                 /* extra table, view, trigger */
  };
  for (size_t i = 0; i < sizeof progs / sizeof *progs; i++) {
    size_t n = sizeof progs[i];
    while (n > 0 && progs[i][n - 1] == 0)
      n--;
    put(progs[i], n ? n : 1);
  }
  /* a sweep: for every column of every table (indices wrap over the
   * schema's), its first 12 rows set to the 12 edge values of its type */
  for (unsigned t = 0; t < 12; t++)
    for (unsigned c = 0; c < 14; c++) {
      unsigned char p[12 * 6];
      for (unsigned k = 0; k < 12; k++) {
        unsigned char op[6] = {(unsigned char)t, (unsigned char)c, (unsigned char)k, 0, 2,
                               (unsigned char)k};
        memcpy(p + 6 * k, op, 6);
      }
      put(p, sizeof p);
    }
}

int main(int argc, char **argv) {
  if (argc != 3) {
    fprintf(stderr,
            "usage: %s csv|json|calib|calib-readings|airframe|motor-log|import|library DIR\n",
            argv[0]);
    return 2;
  }
  out_dir = argv[2];
  const char *what = target = argv[1];
  if (!strcmp(what, "csv"))
    seeds_csv();
  else if (!strcmp(what, "json"))
    seeds_json();
  else if (!strcmp(what, "calib"))
    seeds_calib();
  else if (!strcmp(what, "calib-readings"))
    seeds_readings();
  else if (!strcmp(what, "airframe"))
    seeds_airframe();
  else if (!strcmp(what, "motor-log"))
    seeds_motor();
  else if (!strcmp(what, "import"))
    seeds_import();
  else if (!strcmp(what, "library"))
    seeds_library();
  else {
    fprintf(stderr, "fuzz-seeds: unknown target %s\n", what);
    return 2;
  }
  return 0;
}
