/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Bad or insufficient motor-test data is refused, each time with a
 * reason that names the problem and what to do. */
#include <math.h>

#include "check.h"
#include "motor-sim.h"
#include "rs_af_motor.h"

static rs_error expect_fail(const rs_af_motor_log *log, rs_af_fit_kind kind,
                            const rs_af_motor_options *o, rs_af_status want) {
  rs_af_fit f;
  rs_error err;
  rs_af_status st = rs_af_motor_fit(log, kind, o, &f, &err);
  if (st != want)
    fprintf(stderr, "%s: status %d, wanted %d: %s\n", rs_af_fit_kind_name(kind), (int)st, (int)want,
            st ? err.message : "(fit accepted)");
  CHECK(st == want);
  CHECK(err.code == (int)want);
  if (getenv("RS_TEST_VERBOSE"))
    fprintf(stderr, "%-6s refused: %s\n", rs_af_fit_kind_name(kind), err.message);
  CHECK(f.x == NULL && f.sub == NULL && f.nparams == 0); /* nothing half-made */
  return err;
}

static sim_log lesson_log(sim_motor *m) {
  *m = sim_lesson();
  sim_segment seg[32];
  size_t nseg = sim_lesson_schedule(seg, 32);
  return sim_run(m, seg, nseg);
}

static void test_not_finite_and_time(void) {
  sim_motor m;
  sim_log l = lesson_log(&m);
  rs_af_motor_log log = sim_as_log(&l, &m);
  unsigned long *lines = calloc(l.n, sizeof *lines);
  for (size_t i = 0; i < l.n; i++)
    lines[i] = i + 2; /* a header on line 1 */
  log.line = lines;
  l.omega[300] = NAN;
  rs_error e = expect_fail(&log, RS_AF_FIT_SPEED, NULL, RS_AF_ERR_NOT_FINITE);
  CHECK_HAS(e.message, "line 302");
  CHECK_HAS(e.message, "speed");
  l.omega[300] = 100.0;
  l.thrust[10] = INFINITY; /* checked even for the speed fit: the whole log must be sound */
  e = expect_fail(&log, RS_AF_FIT_SPEED, NULL, RS_AF_ERR_NOT_FINITE);
  CHECK_HAS(e.message, "thrust");
  l.thrust[10] = 0.0;
  l.t[500] = l.t[499];
  e = expect_fail(&log, RS_AF_FIT_SPEED, NULL, RS_AF_ERR_TIME);
  CHECK_HAS(e.message, "line 502");
  l.t[500] = l.t[499] + 0.01;
  l.sigma[50] = 1.5;
  e = expect_fail(&log, RS_AF_FIT_SPEED, NULL, RS_AF_ERR_RANGE);
  CHECK_HAS(e.message, "throttle unit");
  l.sigma[50] = 0.0;
  l.omega[60] = -5.0;
  expect_fail(&log, RS_AF_FIT_SPEED, NULL, RS_AF_ERR_RANGE);
  free(lines);
  sim_free(&l);
  rs_af_motor_log empty = {0};
  expect_fail(&empty, RS_AF_FIT_SPEED, NULL, RS_AF_ERR_TOO_FEW);
}

static void test_one_level_and_few_points(void) {
  sim_motor m = sim_lesson();
  sim_segment one[] = {{0.5, 5.0}};
  sim_log l = sim_run(&m, one, 1);
  rs_af_motor_log log = sim_as_log(&l, &m);
  rs_error e = expect_fail(&log, RS_AF_FIT_SPEED, NULL, RS_AF_ERR_ONE_LEVEL);
  CHECK_HAS(e.message, "only 1 throttle level");
  CHECK_HAS(e.message, "at least 2");
  expect_fail(&log, RS_AF_FIT_THRUST, NULL, RS_AF_ERR_ONE_LEVEL);
  e = expect_fail(&log, RS_AF_FIT_STEP, NULL, RS_AF_ERR_NO_STEP);
  CHECK_HAS(e.message, "never changes");
  sim_free(&l);

  /* two levels: a line, but not the quadratic duty curve */
  sim_segment two[] = {{0.4, 2.0}, {0.6, 2.0}};
  l = sim_run(&m, two, 2);
  log = sim_as_log(&l, &m);
  e = expect_fail(&log, RS_AF_FIT_SPEED_DUTY, NULL, RS_AF_ERR_ONE_LEVEL);
  CHECK_HAS(e.message, "at least 3");
  /* a window that holds one of them */
  rs_af_motor_options o;
  rs_af_motor_options_init(&o);
  o.low = 0.5;
  o.high = 0.7;
  expect_fail(&log, RS_AF_FIT_SPEED, &o, RS_AF_ERR_ONE_LEVEL);
  /* a window that holds none */
  o.low = 0.7;
  o.high = 0.9;
  e = expect_fail(&log, RS_AF_FIT_SPEED, &o, RS_AF_ERR_TOO_FEW);
  CHECK_HAS(e.message, "window");
  /* low above high */
  o.low = 0.9;
  o.high = 0.7;
  expect_fail(&log, RS_AF_FIT_SPEED, &o, RS_AF_ERR_OPTION);
  /* levels held shorter than the settling time */
  rs_af_motor_options_init(&o);
  o.settle_s = 5.0;
  e = expect_fail(&log, RS_AF_FIT_SPEED, &o, RS_AF_ERR_TOO_FEW);
  CHECK_HAS(e.message, "settling time");
  sim_free(&l);

  /* levels held so briefly that only a few samples settle */
  m.rate_hz = 10.0;
  sim_segment brief[] = {{0.4, 0.7}, {0.6, 0.7}};
  l = sim_run(&m, brief, 2);
  log = sim_as_log(&l, &m);
  e = expect_fail(&log, RS_AF_FIT_SPEED, NULL, RS_AF_ERR_TOO_FEW);
  CHECK_HAS(e.message, "steady samples");
  sim_free(&l);
}

static void test_saturation(void) {
  /* the motor tops out at 700 rad/s: throttle above ~0.73 adds nothing */
  sim_motor m;
  sim_log l;
  m = sim_lesson();
  m.sat_omega = 700.0;
  sim_segment seg[32];
  size_t nseg = sim_lesson_schedule(seg, 32);
  l = sim_run(&m, seg, nseg);
  rs_af_motor_log log = sim_as_log(&l, &m);
  rs_error e = expect_fail(&log, RS_AF_FIT_SPEED, NULL, RS_AF_ERR_SATURATED);
  CHECK_HAS(e.message, "stops rising");
  CHECK_HAS(e.message, "high cut-off");
  /* below the saturation the fit is fine */
  rs_af_motor_options o;
  rs_af_motor_options_init(&o);
  o.high = 0.7;
  rs_af_fit f;
  rs_error err;
  CHECK(rs_af_motor_fit(&log, RS_AF_FIT_SPEED, &o, &f, &err) == RS_AF_OK);
  CHECK_NEAR(f.value[0], m.C_R, 0.01 * m.C_R);
  rs_af_fit_clear(&f);
  sim_free(&l);

  /* the thrust sensor clips at 6 N: readings pinned at 6 on several levels */
  m = sim_lesson();
  m.clip_thrust = 6.0;
  l = sim_run(&m, seg, nseg);
  log = sim_as_log(&l, &m);
  e = expect_fail(&log, RS_AF_FIT_THRUST, NULL, RS_AF_ERR_SATURATED);
  CHECK_HAS(e.message, "clips");
  sim_free(&l);
}

static void test_missing_and_sign(void) {
  sim_motor m;
  sim_log l = lesson_log(&m);
  rs_af_motor_log log = sim_as_log(&l, &m);
  log.thrust = NULL;
  rs_error e = expect_fail(&log, RS_AF_FIT_THRUST, NULL, RS_AF_ERR_MISSING);
  CHECK_HAS(e.message, "no thrust column");
  log.torque = NULL;
  expect_fail(&log, RS_AF_FIT_TORQUE, NULL, RS_AF_ERR_MISSING);
  /* a torque rig read from the other side: negative readings */
  log = sim_as_log(&l, &m);
  for (size_t i = 0; i < l.n; i++)
    l.torque[i] = -l.torque[i];
  e = expect_fail(&log, RS_AF_FIT_TORQUE, NULL, RS_AF_ERR_BAD_FIT);
  CHECK_HAS(e.message, "negate");
  /* throttle and speed from different tests: speed falling with throttle */
  for (size_t i = 0; i < l.n; i++)
    if (l.sigma[i] > 0.0)
      l.omega[i] = fmax(0.0, 1200.0 - 1000.0 * l.sigma[i]);
  expect_fail(&log, RS_AF_FIT_SPEED, NULL, RS_AF_ERR_BAD_FIT);
  sim_free(&l);
}

static void test_step_refusals(void) {
  sim_motor m = sim_lesson();
  rs_af_motor_options o;
  rs_af_motor_options_init(&o);
  /* a slow ramp in 1 % steps: no step of 5 % */
  sim_segment ramp[40];
  for (int k = 0; k < 40; k++)
    ramp[k] = (sim_segment){0.3 + 0.01 * k, 0.25};
  sim_log l = sim_run(&m, ramp, 40);
  rs_af_motor_log log = sim_as_log(&l, &m);
  rs_error e = expect_fail(&log, RS_AF_FIT_STEP, &o, RS_AF_ERR_NO_STEP);
  CHECK_HAS(e.message, "no throttle step");
  sim_free(&l);

  /* a step held for 0.1 s: the speed has not settled */
  sim_segment brief[] = {{0.4, 1.0}, {0.7, 0.1}, {0.4, 0.02}};
  l = sim_run(&m, brief, 3);
  log = sim_as_log(&l, &m);
  e = expect_fail(&log, RS_AF_FIT_STEP, &o, RS_AF_ERR_NO_STEP);
  CHECK_HAS(e.message, "none usable");
  sim_free(&l);

  /* the throttle steps but the speed stays (the ESC is not armed) */
  sim_segment steps[] = {{0.4, 1.0}, {0.7, 1.0}};
  l = sim_run(&m, steps, 2);
  log = sim_as_log(&l, &m);
  for (size_t i = 0; i < l.n; i++)
    l.omega[i] = 400.0 + m.noise_omega * sin(0.7 * (double)i);
  e = expect_fail(&log, RS_AF_FIT_STEP, &o, RS_AF_ERR_NO_RESPONSE);
  CHECK_HAS(e.message, "does not follow");
  sim_free(&l);

  /* a step from rest: spin-up is not the first-order response */
  sim_segment from_rest[] = {{0.0, 1.0}, {0.5, 1.0}};
  l = sim_run(&m, from_rest, 2);
  log = sim_as_log(&l, &m);
  e = expect_fail(&log, RS_AF_FIT_STEP, &o, RS_AF_ERR_NO_STEP);
  CHECK_HAS(e.message, "motor stopped");
  sim_free(&l);

  /* a motor faster than the log: T_m 2 ms sampled at 20 Hz */
  m.T_m = 0.002;
  m.rate_hz = 20.0;
  l = sim_run(&m, steps, 2);
  log = sim_as_log(&l, &m);
  e = expect_fail(&log, RS_AF_FIT_STEP, &o, RS_AF_ERR_NO_STEP);
  CHECK_HAS(e.message, "log the speed faster");
  sim_free(&l);

  /* chosen automatically, a step fit without a usable step is skipped, not failed */
  m = sim_lesson();
  sim_segment steady[] = {{0.4, 2.0}, {0.6, 0.05}, {0.5, 2.0}};
  l = sim_run(&m, steady, 3);
  log = sim_as_log(&l, &m);
  rs_af_fit_run runs[RS_AF_FIT_KINDS];
  size_t n = rs_af_motor_fit_many(&log, NULL, 0, NULL, runs);
  CHECK(n == 4 && runs[3].kind == RS_AF_FIT_STEP && runs[3].skipped && runs[3].status != RS_AF_OK);
  CHECK(runs[0].status == RS_AF_OK && !runs[0].skipped);
  rs_af_fit_runs_clear(runs, n);
  rs_af_fit_kind step = RS_AF_FIT_STEP;
  n = rs_af_motor_fit_many(&log, &step, 1, NULL, runs);
  CHECK(n == 1 && !runs[0].skipped && runs[0].status == RS_AF_ERR_NO_STEP);
  rs_af_fit_runs_clear(runs, n);
  sim_free(&l);

  /* options out of range */
  m = sim_lesson();
  l = sim_run(&m, steps, 2);
  log = sim_as_log(&l, &m);
  o.min_step = 0.0;
  expect_fail(&log, RS_AF_FIT_STEP, &o, RS_AF_ERR_OPTION);
  rs_af_motor_options_init(&o);
  o.settle_s = -1.0;
  expect_fail(&log, RS_AF_FIT_SPEED, &o, RS_AF_ERR_OPTION);
  sim_free(&l);
}

int main(void) {
  test_not_finite_and_time();
  test_one_level_and_few_points();
  test_saturation();
  test_missing_and_sign();
  test_step_refusals();
  return 0;
}
