/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The motor-test CSV reader (columns by name, units, rig levers, errors
 * with line numbers) and the fits file (write, read back, refusals). */
#include <math.h>

#include "check.h"
#include "motor-sim.h"
#include "rs_af_io.h"
#include "rs_csv.h"

static rs_af_status parse(const char *csv, const rs_af_csv_options *o, rs_af_motor_data *d,
                          rs_error *err) {
  return rs_af_motor_csv_parse(csv, strlen(csv), o, d, err);
}

static void test_columns_and_units(void) {
  rs_af_motor_data d;
  rs_error err;
  /* extra columns in any order, rpm, percent throttle, thrust in N */
  const char *csv = "# motor test, 2 rows\n"
                    "rpm,volts,throttle,t,thrust\n"
                    "6000,11.1,40,0.00,3.5\n"
                    "6600,11.0,45,0.01,4.0\n";
  CHECK(parse(csv, NULL, &d, &err) == RS_AF_OK);
  CHECK(d.log.n == 2 && d.throttle_unit == RS_AF_THROTTLE_PERCENT);
  CHECK_NEAR(d.log.throttle[0], 0.40, 1e-15);
  CHECK_NEAR(d.log.throttle_raw[1], 45.0, 0);
  CHECK_NEAR(d.log.omega[0], 6000.0 * 2.0 * M_PI / 60.0, 1e-9);
  CHECK_NEAR(d.log.thrust[1], 4.0, 0);
  CHECK(d.log.torque == NULL && d.torque_column == NULL);
  CHECK_STR(d.speed_column, "rpm");
  CHECK(d.log.line[0] == 3 && d.log.line[1] == 4);
  rs_af_motor_data_free(&d);

  /* µs throttle, omega, scale grams on the seed's lever rigs */
  csv = "t,throttle,omega,thrust_g,torque_g\n"
        "0,1500,500,200,30\n";
  rs_af_csv_options o;
  rs_af_csv_options_init(&o);
  o.thrust_b = 0.10;
  o.thrust_h = 0.20;   /* T = F b / h */
  o.torque_arm = 0.05; /* M = F L */
  CHECK(parse(csv, &o, &d, &err) == RS_AF_OK);
  CHECK(d.throttle_unit == RS_AF_THROTTLE_US);
  CHECK_NEAR(d.log.throttle[0], 0.5, 1e-15);
  CHECK_NEAR(d.log.thrust[0], 0.200 * 9.80665 * 0.5, 1e-12);
  CHECK_NEAR(d.log.torque[0], 0.030 * 9.80665 * 0.05, 1e-12);
  rs_af_motor_data_free(&d);

  /* a throttle unit given beats detection: 0.8 % is not 80 % */
  csv = "t,throttle,omega\n0,0.5,300\n0.01,0.8,400\n";
  o.throttle_unit = RS_AF_THROTTLE_PERCENT;
  o.thrust_b = o.thrust_h = NAN;
  CHECK(parse(csv, &o, &d, &err) == RS_AF_OK);
  CHECK_NEAR(d.log.throttle[1], 0.008, 1e-15);
  rs_af_motor_data_free(&d);
}

static void expect_csv_error(const char *csv, const rs_af_csv_options *o, const char *needle) {
  rs_af_motor_data d;
  rs_error err;
  CHECK(parse(csv, o, &d, &err) != RS_AF_OK);
  CHECK(d.log.n == 0 && d.store == NULL);
  CHECK_HAS(err.message, needle);
  rs_af_motor_data_free(&d);
}

static void test_csv_refusals(void) {
  expect_csv_error("t,rpm\n0,100\n", NULL, "throttle");
  expect_csv_error("t,throttle,volts\n0,0.5,11\n", NULL, "rpm [rev/min] or omega");
  expect_csv_error("t,throttle,volts\n0,0.5,11\n", NULL, "t, throttle, volts");
  expect_csv_error("t,throttle,rpm,omega\n0,0.5,1,2\n", NULL, "both rpm and omega");
  expect_csv_error("t,throttle,rpm\n0,0.5,100\n0.01,abc,100\n", NULL, "line 3");
  expect_csv_error("t,throttle,rpm\n0,0.5,100\n0.01,nan,100\n", NULL, "line 3");
  expect_csv_error("t,throttle,rpm\n0,0.5,100\n0.01,0.5\n", NULL, "line 3");
  expect_csv_error("t,throttle,rpm\n", NULL, "no rows");
  expect_csv_error("t,throttle,rpm\n0,400,100\n", NULL, "cannot tell the throttle unit");
  expect_csv_error("t,throttle,rpm,torque_g\n0,0.5,100,3\n", NULL, "lever arm L");
  rs_af_csv_options o;
  rs_af_csv_options_init(&o);
  o.thrust_b = 0.1;
  o.thrust_h = 0.2;
  expect_csv_error("t,throttle,rpm,thrust\n0,0.5,100,3\n", &o, "name the column thrust_g");
  o.thrust_h = NAN;
  expect_csv_error("t,throttle,rpm,thrust_g\n0,0.5,100,3\n", &o, "both b and h");
}

/* the lesson's log through CSV text: the same fit as from the arrays */
static void test_csv_to_fit(void) {
  sim_motor m = sim_lesson();
  m.unit = RS_AF_THROTTLE_PERCENT;
  sim_segment seg[32];
  size_t nseg = sim_lesson_schedule(seg, 32);
  sim_log l = sim_run(&m, seg, nseg);
  rs_strbuf b = RS_STRBUF_INIT;
  rs_csv_writer w;
  rs_csv_writer_init(&w, &b);
  const char *names[] = {"t", "throttle", "rpm", "thrust_g", "torque"};
  rs_csv_write_header(&w, names, 5);
  for (size_t i = 0; i < l.n; i++) {
    double row[5] = {l.t[i], l.raw[i], l.omega[i] * 60.0 / (2.0 * M_PI), l.thrust[i] / 9.80665e-3,
                     l.torque[i]};
    rs_csv_write_row(&w, row, 5);
  }
  rs_af_motor_data d;
  rs_error err;
  CHECK(rs_af_motor_csv_parse(b.data, b.len, NULL, &d, &err) == RS_AF_OK);
  CHECK(d.throttle_unit == RS_AF_THROTTLE_PERCENT);
  rs_af_fit f;
  double se;
  CHECK(rs_af_motor_fit(&d.log, RS_AF_FIT_SPEED, NULL, &f, &err) == RS_AF_OK);
  CHECK_NEAR(rs_af_fit_param(&f, "C_R", &se), m.C_R, 4 * se);
  rs_af_fit_clear(&f);
  CHECK(rs_af_motor_fit(&d.log, RS_AF_FIT_THRUST, NULL, &f, &err) == RS_AF_OK);
  CHECK_NEAR(rs_af_fit_param(&f, "c_T", &se), m.c_T, 4 * se);
  rs_af_fit_clear(&f);

  /* messages speak the log's unit: a window in percent */
  rs_af_motor_options o;
  rs_af_motor_options_init(&o);
  o.low = 0.95;
  o.high = 0.99;
  CHECK(rs_af_motor_fit(&d.log, RS_AF_FIT_SPEED, &o, &f, &err) != RS_AF_OK);
  CHECK_HAS(err.message, "95 %..99 %");
  rs_af_motor_data_free(&d);
  rs_strbuf_free(&b);
  sim_free(&l);
}

static void test_fits_file(void) {
  sim_motor m = sim_lesson();
  sim_segment seg[32];
  size_t nseg = sim_lesson_schedule(seg, 32);
  sim_log l = sim_run(&m, seg, nseg);
  rs_af_motor_log log = sim_as_log(&l, &m);
  rs_af_fit fits[4];
  rs_af_fit_entry e[5];
  rs_error err;
  const rs_af_fit_kind kinds[4] = {RS_AF_FIT_SPEED, RS_AF_FIT_THRUST, RS_AF_FIT_TORQUE,
                                   RS_AF_FIT_STEP};
  for (int k = 0; k < 4; k++) {
    CHECK(rs_af_motor_fit(&log, kinds[k], NULL, &fits[k], &err) == RS_AF_OK);
    e[k] = (rs_af_fit_entry){kinds[k], &fits[k], NULL};
  }
  e[4] = (rs_af_fit_entry){RS_AF_FIT_SPEED_DUTY, NULL, "only 2 levels"};
  rs_strbuf b = RS_STRBUF_INIT;
  rs_af_fits_meta meta = {"lesson.csv", RS_AF_THROTTLE_FRACTION, true};
  CHECK(rs_af_fits_write(&b, e, 5, &meta));
  CHECK_HAS(b.data, "\"format\": \"rigscope-motor-fits\"");
  CHECK_HAS(b.data, "\"speed_duty\": \"only 2 levels\"");
  CHECK_HAS(b.data, "\"data\": [");
  CHECK_HAS(b.data, "\"steps\": [");

  rs_af_propulsion p;
  rs_af_propulsion_init(&p);
  CHECK(rs_af_fits_read(b.data, b.len, &p, &err) == RS_AF_OK);
  /* numbers survive the file exactly */
  CHECK(p.value[RS_AF_P_C_R] == fits[0].value[0] && p.se[RS_AF_P_C_R] == fits[0].se[0]);
  CHECK(p.value[RS_AF_P_OMEGA_B] == fits[0].value[1]);
  CHECK(p.value[RS_AF_P_C_T] == fits[1].value[0]);
  CHECK(p.value[RS_AF_P_C_M] == fits[2].value[0]);
  CHECK(p.value[RS_AF_P_T_M] == fits[3].value[0]);
  CHECK(isnan(p.value[RS_AF_P_J_RP]));
  /* the same parameters from a second file: refused */
  CHECK(rs_af_fits_read(b.data, b.len, &p, &err) == RS_AF_ERR_OPTION);
  CHECK_HAS(err.message, "given twice");

  /* other files */
  rs_af_propulsion_init(&p);
  const char *other = "{\"format\": \"something\", \"version\": 1}";
  CHECK(rs_af_fits_read(other, strlen(other), &p, &err) != RS_AF_OK);
  CHECK_HAS(err.message, "fit motor --json");
  const char *empty = "{\"format\": \"rigscope-motor-fits\", \"version\": 1, \"fits\": {}, "
                      "\"failed\": {\"speed\": \"x\"}}";
  CHECK(rs_af_fits_read(empty, strlen(empty), &p, &err) == RS_AF_ERR_MISSING);
  const char *v2 = "{\"format\": \"rigscope-motor-fits\", \"version\": 2, \"fits\": {}}";
  CHECK(rs_af_fits_read(v2, strlen(v2), &p, &err) != RS_AF_OK);
  CHECK_HAS(err.message, "version 2");
  CHECK(rs_af_fits_read("{", 1, &p, &err) != RS_AF_OK);

  for (int k = 0; k < 4; k++)
    rs_af_fit_clear(&fits[k]);
  rs_strbuf_free(&b);
  sim_free(&l);
}

int main(void) {
  test_columns_and_units();
  test_csv_refusals();
  test_csv_to_fit();
  test_fits_file();
  return 0;
}
