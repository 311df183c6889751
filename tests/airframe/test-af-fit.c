/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The motor fits recover known parameters from simulated rig logs with
 * noise: the seed lesson's propulsor, the throttle window, the dead time,
 * seed 004's quadratic duty curves in µs. */
#include <math.h>

#include "check.h"
#include "motor-sim.h"
#include "rs_af_motor.h"

/* |got - want| within k standard errors and within rel of want */
#define CHECK_RECOVERED(got, se, want, k, rel)                                                     \
  do {                                                                                             \
    CHECK_NEAR((got), (want), (k) * (se) + 1e-300);                                                \
    CHECK_NEAR((got), (want), (rel)*fabs(want));                                                   \
  } while (0)

static void fit_ok(const rs_af_motor_log *log, rs_af_fit_kind kind, const rs_af_motor_options *o,
                   rs_af_fit *f) {
  rs_error err;
  rs_af_status st = rs_af_motor_fit(log, kind, o, f, &err);
  if (st != RS_AF_OK)
    fprintf(stderr, "%s fit: %s\n", rs_af_fit_kind_name(kind), err.message);
  CHECK(st == RS_AF_OK);
}

static void test_lesson(void) {
  sim_motor m = sim_lesson();
  sim_segment seg[32];
  size_t nseg = sim_lesson_schedule(seg, 32);
  sim_log l = sim_run(&m, seg, nseg);
  rs_af_motor_log log = sim_as_log(&l, &m);
  rs_af_motor_options o;
  rs_af_motor_options_init(&o);
  rs_af_fit f;
  double se;

  fit_ok(&log, RS_AF_FIT_SPEED, &o, &f);
  CHECK_RECOVERED(rs_af_fit_param(&f, "C_R", &se), se, m.C_R, 4, 0.005);
  CHECK(se > 0.0);
  CHECK_RECOVERED(rs_af_fit_param(&f, "omega_b", &se), se, m.omega_b, 4, 0.03);
  CHECK(f.levels == 8);           /* 0.2 .. 0.9, revisits merged */
  CHECK_NEAR(f.low, 0.2, 1e-12);  /* default window: lowest non-zero */
  CHECK_NEAR(f.high, 0.9, 1e-12); /* ... to highest */
  CHECK(f.r2 > 0.999);
  CHECK_NEAR(f.rms, m.noise_omega, 0.5); /* residuals are the noise */
  CHECK(f.npoints > 1000 && f.x && f.y);
  /* the settling time is honoured: no point from the first 0.5 s of a level */
  for (size_t i = 0; i < f.npoints; i++)
    CHECK(fabs(f.y[i] - rs_af_fit_eval(&f, f.x[i])) < 6.0 * m.noise_omega);
  rs_af_fit_clear(&f);
  CHECK(f.x == NULL && f.nparams == 0);

  fit_ok(&log, RS_AF_FIT_THRUST, &o, &f);
  CHECK_RECOVERED(rs_af_fit_param(&f, "c_T", &se), se, m.c_T, 4, 0.005);
  CHECK(f.curve == RS_AF_CURVE_SQUARE);
  CHECK_NEAR(rs_af_fit_eval(&f, 500.0), f.value[0] * 250000.0, 1e-12);
  rs_af_fit_clear(&f);

  fit_ok(&log, RS_AF_FIT_TORQUE, &o, &f);
  CHECK_RECOVERED(rs_af_fit_param(&f, "c_M", &se), se, m.c_M, 4, 0.01);
  rs_af_fit_clear(&f);

  fit_ok(&log, RS_AF_FIT_STEP, &o, &f);
  /* the staircase's seven 0.1 steps, 0.9 -> 0.4 and the five 0.4 <-> 0.6
   * steps qualify; 0 -> 0.2 starts from rest (spin-up) and does not */
  CHECK(f.nsub == 7 + 1 + 5 && f.levels == f.nsub);
  CHECK_RECOVERED(rs_af_fit_param(&f, "T_m", &se), se, m.T_m, 4, 0.03);
  CHECK(fabs(rs_af_fit_param(&f, "delay", NULL)) < 0.005);
  for (size_t k = 0; k < f.nsub; k++) {
    const rs_af_fit *s = &f.sub[k];
    CHECK(s->curve == RS_AF_CURVE_STEP && s->npoints > 50);
    CHECK_NEAR(s->value[2], m.T_m, 5 * s->se[2] + 0.002);
    /* the fitted curve runs through the data */
    CHECK(s->rms < 1.5 * m.noise_omega);
  }
  rs_af_fit_clear(&f);
  sim_free(&l);
}

static void test_window(void) {
  /* a motor whose speed bends over above 0.7: fitting 0.3..0.6 only gives
   * the line of that range (the analyser's cut-offs) */
  sim_motor m = sim_lesson();
  m.use_quad = true;
  m.quad[0] = -400.0; /* ϖ = -400 σ² + 1500 σ - 200 */
  m.quad[1] = 1500.0;
  m.quad[2] = -200.0;
  sim_segment seg[32];
  size_t nseg = sim_lesson_schedule(seg, 32) - 6; /* the staircase only: equal weights */
  sim_log l = sim_run(&m, seg, nseg);
  rs_af_motor_log log = sim_as_log(&l, &m);
  rs_af_motor_options o;
  rs_af_motor_options_init(&o);
  o.low = 0.3;
  o.high = 0.6;
  rs_af_fit f;
  fit_ok(&log, RS_AF_FIT_SPEED, &o, &f);
  CHECK(f.low == 0.3 && f.high == 0.6 && f.levels == 4);
  for (size_t i = 0; i < f.npoints; i++)
    CHECK(f.x[i] >= 0.3 - 1e-9 && f.x[i] <= 0.6 + 1e-9);
  /* chord of the parabola over 0.3..0.6 (least squares over 4 equally
   * weighted levels, symmetric about 0.45): slope = 1500 - 800 * 0.45 */
  CHECK_NEAR(f.value[0], 1140.0, 3.0);
  rs_af_fit_clear(&f);

  /* the whole range wants the quadratic: it recovers the parabola in σ */
  rs_af_motor_options_init(&o);
  fit_ok(&log, RS_AF_FIT_SPEED_DUTY, &o, &f);
  CHECK(f.curve == RS_AF_CURVE_QUADRATIC && f.nparams == 3);
  CHECK_NEAR(f.value[0], -400.0, 20.0);
  CHECK_NEAR(f.value[1], 1500.0, 20.0);
  CHECK_NEAR(f.value[2], -200.0, 5.0);
  rs_af_fit_clear(&f);
  sim_free(&l);
}

static void test_delay(void) {
  /* 15 ms dead time (an ESC's update and the log's latency) at 200 Hz */
  sim_motor m = sim_lesson();
  m.delay = 0.015;
  m.rate_hz = 200.0;
  sim_segment seg[] = {{0.4, 1.0}, {0.7, 1.0}, {0.4, 1.0}, {0.7, 1.0}};
  sim_log l = sim_run(&m, seg, 4);
  rs_af_motor_log log = sim_as_log(&l, &m);
  rs_af_motor_options o;
  rs_af_motor_options_init(&o);
  rs_af_fit f;
  double se;
  fit_ok(&log, RS_AF_FIT_STEP, &o, &f);
  CHECK(f.nsub == 3);
  CHECK_RECOVERED(rs_af_fit_param(&f, "T_m", &se), se, m.T_m, 4, 0.03);
  CHECK_RECOVERED(rs_af_fit_param(&f, "delay", &se), se, m.delay, 4, 0.15);
  rs_af_fit_clear(&f);

  /* without the dead time in the model, T_m soaks it up and the fit is worse */
  o.fit_delay = false;
  fit_ok(&log, RS_AF_FIT_STEP, &o, &f);
  CHECK(rs_af_fit_param(&f, "T_m", NULL) > m.T_m + 0.005);
  CHECK(rs_af_fit_param(&f, "delay", NULL) == 0.0);
  rs_af_fit_clear(&f);
  sim_free(&l);
}

static void test_duty_curves_004(void) {
  /* seed 004's identified curves, throttle logged as ESC pulse in µs:
   *   ϖ = -0.00023 d² + 1.5 d - 1200, T = 5.86e-6 d² + 0.0027 d - 10 */
  sim_motor m = sim_lesson();
  m.unit = RS_AF_THROTTLE_US;
  m.use_quad = true;
  m.quad[0] = -0.00023;
  m.quad[1] = 1.5;
  m.quad[2] = -1200.0;
  m.thrust_quad = true;
  m.tq[0] = 5.86e-6;
  m.tq[1] = 0.0027;
  m.tq[2] = -10.0;
  m.noise_omega = 2.0;
  m.noise_thrust = 0.03;
  sim_segment seg[16];
  size_t n = 0;
  seg[n++] = (sim_segment){0.0, 1.0};
  for (int d = 1200; d <= 2000; d += 100)
    seg[n++] = (sim_segment){(d - 1000) / 1000.0, 2.0};
  sim_log l = sim_run(&m, seg, n);
  rs_af_motor_log log = sim_as_log(&l, &m);
  rs_af_motor_options o;
  rs_af_motor_options_init(&o);
  o.quadratic = true;
  rs_af_fit f;
  fit_ok(&log, RS_AF_FIT_SPEED_DUTY, &o, &f);
  CHECK_RECOVERED(f.value[0], f.se[0], -0.00023, 4, 0.02);
  CHECK_RECOVERED(f.value[1], f.se[1], 1.5, 4, 0.02);
  CHECK_RECOVERED(f.value[2], f.se[2], -1200.0, 4, 0.02);
  CHECK(f.x[0] >= 1200.0 && f.x[0] <= 2000.0); /* plotted in µs, as logged */
  CHECK_NEAR(rs_af_fit_eval(&f, 1500.0), -0.00023 * 2.25e6 + 1.5 * 1500 - 1200, 1.0);
  rs_af_fit_clear(&f);
  fit_ok(&log, RS_AF_FIT_THRUST_DUTY, &o, &f);
  CHECK_RECOVERED(f.value[0], f.se[0], 5.86e-6, 4, 0.03);
  CHECK_RECOVERED(f.value[1], f.se[1], 0.0027, 4, 0.15);
  CHECK_RECOVERED(f.value[2], f.se[2], -10.0, 4, 0.05);
  rs_af_fit_clear(&f);
  sim_free(&l);
}

static void test_units(void) {
  CHECK(rs_af_throttle_detect(0.9) == RS_AF_THROTTLE_FRACTION);
  CHECK(rs_af_throttle_detect(1.0) == RS_AF_THROTTLE_FRACTION);
  CHECK(rs_af_throttle_detect(60.0) == RS_AF_THROTTLE_PERCENT);
  CHECK(rs_af_throttle_detect(1900.0) == RS_AF_THROTTLE_US);
  CHECK(rs_af_throttle_detect(400.0) == RS_AF_THROTTLE_AUTO);
  CHECK(rs_af_throttle_detect(NAN) == RS_AF_THROTTLE_AUTO);
  CHECK_NEAR(rs_af_throttle_to_fraction(1500.0, RS_AF_THROTTLE_US), 0.5, 1e-15);
  CHECK_NEAR(rs_af_throttle_to_fraction(60.85, RS_AF_THROTTLE_PERCENT), 0.6085, 1e-15);
  CHECK_NEAR(rs_af_throttle_from_fraction(0.25, RS_AF_THROTTLE_US), 1250.0, 1e-12);
  rs_af_fit_kind k;
  CHECK(rs_af_fit_kind_parse("torque", &k) && k == RS_AF_FIT_TORQUE);
  CHECK(!rs_af_fit_kind_parse("Torque", &k));
  CHECK_STR(rs_af_fit_kind_name(RS_AF_FIT_STEP), "step");
}

int main(void) {
  test_units();
  test_lesson();
  test_window();
  test_delay();
  test_duty_curves_004();
  return 0;
}
