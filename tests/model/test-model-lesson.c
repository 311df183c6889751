/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Seed 000 (RflySim lesson 06): the hover throttles and the parameter
 * experiments, reproduced on the model. Where the lesson's own figure
 * disagrees with its formula (doubled c_T), the formula wins and the
 * lesson's figure is shown not to hover (docs/model.md).
 */
#include <string.h>

#include "model-check.h"
#include "rs_airframe.h"
#include "rs_flight.h"
#include "rs_maths.h"

/* Altitude change (m, up positive) after `seconds` at a fixed collective,
 * attitude held level by the controller. */
static double climb(const rs_airframe *af, double throttle, double seconds) {
  rs_flight f;
  CHECK(rs_flight_init(&f, af));
  rs_flight_set_manoeuvre(&f, RS_MANOEUVRE_MANUAL, NULL);
  rs_setpoint sp = {0};
  rs_setpoint_attitude(&sp, 0, 0, 0);
  sp.hold_altitude = false;
  sp.throttle = throttle;
  rs_flight_set_setpoint(&f, &sp);
  double z0 = f.mc.x.p[2];
  rs_flight_step(&f, seconds);
  return -(f.mc.x.p[2] - z0);
}

static void test_hover_numbers(void) {
  rs_airframe af;
  rs_airframe_default(&af);
  /* w* = sqrt(m g / (4 c_T)) = 557.14 rad/s (the lesson says "RPM"; it is rad/s) */
  CHECK_NEAR(rs_airframe_hover_speed(&af), 557.14, 0.01);
  CHECK_NEAR(rs_airframe_hover_throttle(&af), 0.6085, 5e-5);
  af.mass = 2.0;
  CHECK_NEAR(rs_airframe_hover_throttle(&af), 0.7032, 5e-5);
  /* doubled c_T: the formula gives 0.4663, not the lesson's 0.3042 (which
   * is half of 0.6085, as if throttle were proportional to thrust) */
  rs_airframe_default(&af);
  af.c_T *= 2;
  double s = rs_airframe_hover_throttle(&af);
  CHECK_NEAR(s, (sqrt(1.4 * 9.8 / (4 * 2.21e-5)) + 141.4) / 1148.0, 1e-12);
  CHECK_NEAR(s, 0.4663, 5e-5);
  CHECK(fabs(s - 0.3042) > 0.1);
}

static void test_altitude_experiments(void) {
  rs_airframe af;
  rs_airframe_default(&af);
  /* 1.4 kg at 0.6085 hovers; 2.0 kg at 0.6085 sinks, at 0.7032 hovers */
  CHECK(fabs(climb(&af, 0.6085, 5.0)) < 0.02);
  af.mass = 2.0;
  CHECK(climb(&af, 0.6085, 5.0) < -5.0);
  CHECK(fabs(climb(&af, 0.7032, 5.0)) < 0.02);
  /* doubled c_T at the old throttle climbs; the formula's throttle hovers;
   * the lesson's 0.3042 falls */
  rs_airframe_default(&af);
  af.c_T *= 2;
  CHECK(climb(&af, 0.6085, 5.0) > 20.0);
  CHECK(fabs(climb(&af, rs_airframe_hover_throttle(&af), 5.0)) < 0.02);
  CHECK(climb(&af, 0.3042, 5.0) < -20.0);
}

/* Time for the yaw rate to reach 90 % of the lesson's yaw-rate step. */
static double yaw_rise_time(const rs_airframe *af) {
  rs_flight f;
  CHECK(rs_flight_init(&f, af));
  rs_manoeuvre_params p;
  rs_manoeuvre_params_default(&p);
  rs_flight_set_manoeuvre(&f, RS_MANOEUVRE_YAW_RATE_STEP, &p);
  for (int i = 0; i < 5000; i++) {
    rs_flight_step(&f, 0.001);
    if (f.mc.x.w[2] >= 0.9 * p.yaw_rate)
      return f.mc.t;
  }
  return 1e9;
}

static void test_yaw_experiments(void) {
  rs_airframe af;
  rs_airframe_default(&af);
  double base = yaw_rise_time(&af);
  CHECK(base < 2.0);
  af.J[2] = 0.0732; /* Jzz doubled: slower */
  double slow = yaw_rise_time(&af);
  CHECK(slow > 1.3 * base);
  rs_airframe_default(&af);
  af.c_M = 3.558e-7; /* c_M doubled: faster */
  double fast = yaw_rise_time(&af);
  CHECK(fast < 0.8 * base);
}

/* The pitch response to pitch_d = 0.2 rad barely depends on the mass. */
static void test_pitch_vs_mass(void) {
  double th[2][40];
  for (int k = 0; k < 2; k++) {
    rs_airframe af;
    rs_airframe_default(&af);
    af.mass = k ? 2.0 : 1.4;
    rs_flight f;
    CHECK(rs_flight_init(&f, &af));
    rs_flight_set_manoeuvre(&f, RS_MANOEUVRE_MANUAL, NULL);
    rs_setpoint sp = {0};
    rs_setpoint_attitude(&sp, 0, 0.2, 0);
    sp.throttle = k ? 0.7032 : 0.6085;
    rs_flight_set_setpoint(&f, &sp);
    for (int i = 0; i < 40; i++) {
      rs_flight_step(&f, 0.05);
      rs_q_to_euler(NULL, &th[k][i], NULL, f.mc.x.q);
    }
    CHECK_NEAR(th[k][39], 0.2, 0.005);
  }
  for (int i = 0; i < 40; i++)
    CHECK(fabs(th[0][i] - th[1][i]) < 0.02);
}

/* The control-effectiveness matrices printed in the lesson. */
static void test_effectiveness(void) {
  rs_airframe af;
  rs_airframe_default(&af);
  double M[16], d = af.arm, cT = af.c_T, cM = af.c_M, h = sqrt(2.0) / 2.0;
  rs_airframe_matrix(&af, M);
  const double x_frame[16] = {cT,          cT,          cT,         cT,
                              -h * d * cT, h * d * cT,  h * d * cT, -h * d * cT,
                              h * d * cT,  -h * d * cT, h * d * cT, -h * d * cT,
                              cM,          cM,          -cM,        -cM};
  for (int i = 0; i < 16; i++)
    CHECK_NEAR(M[i], x_frame[i], 1e-15);
  CHECK(rs_airframe_layout(&af, RS_AIRFRAME_PLUS, 4, d));
  rs_airframe_matrix(&af, M);
  const double plus_frame[16] = {cT,     cT, cT,      cT, 0,  -d * cT, 0,  d * cT,
                                 d * cT, 0,  -d * cT, 0,  cM, -cM,     cM, -cM};
  for (int i = 0; i < 16; i++)
    CHECK_NEAR(M[i], plus_frame[i], 1e-15);
  /* n rotors: equal speeds give pure thrust; spins alternate */
  CHECK(rs_airframe_layout(&af, RS_AIRFRAME_X, 6, 0.3));
  double w[6] = {500, 500, 500, 500, 500, 500}, ft[4];
  rs_airframe_effectiveness(&af, w, ft);
  CHECK_NEAR(ft[0], 6 * cT * 250000, 1e-9);
  CHECK_NEAR(ft[1], 0, 1e-9);
  CHECK_NEAR(ft[2], 0, 1e-9);
  CHECK_NEAR(ft[3], 0, 1e-12);
  /* the function and the matrix agree for arbitrary speeds */
  double w2[6] = {400, 450, 500, 550, 600, 650}, M6[24];
  rs_airframe_matrix(&af, M6);
  rs_airframe_effectiveness(&af, w2, ft);
  for (int r = 0; r < 4; r++) {
    double s = 0;
    for (int i = 0; i < 6; i++)
      s += M6[r * 6 + i] * w2[i] * w2[i];
    CHECK_NEAR(ft[r], s, 1e-9 * (fabs(s) + 1));
  }
  CHECK(!rs_airframe_layout(&af, RS_AIRFRAME_X, 13, 0.3));
  CHECK(!rs_airframe_layout(&af, RS_AIRFRAME_CUSTOM, 4, 0.3));
}

/* The linearisation: dT/dsigma = 2 c_T w* C_R at hover. */
static void test_linearisation(void) {
  rs_airframe af;
  rs_airframe_default(&af);
  double s0 = rs_airframe_hover_throttle(&af), ds = 1e-5;
  double w1 = rs_airframe_rotor_speed(&af, s0 + ds), w0 = rs_airframe_rotor_speed(&af, s0 - ds);
  double dT = af.c_T * (w1 * w1 - w0 * w0) / (2 * ds);
  CHECK_NEAR(dT, 2 * af.c_T * rs_airframe_hover_speed(&af) * af.C_R, 1e-6);
  /* throttle clamps at the ends, speed never negative */
  CHECK_NEAR(rs_airframe_rotor_speed(&af, 2.0), af.C_R + af.w_b, 1e-12);
  CHECK_NEAR(rs_airframe_rotor_speed(&af, -1.0), 0.0, 0);
}

static void test_check(void) {
  rs_airframe af;
  rs_error err;
  rs_airframe_default(&af);
  CHECK(rs_airframe_check(&af, &err));
  af.mass = 20.0; /* too heavy for full throttle */
  CHECK(!rs_airframe_check(&af, &err) && strstr(err.message, "full throttle"));
  rs_airframe_default(&af);
  af.J[1] = 0;
  CHECK(!rs_airframe_check(&af, &err) && strstr(err.message, "inertia"));
}

int main(void) {
  test_hover_numbers();
  test_altitude_experiments();
  test_yaw_experiments();
  test_pitch_vs_mass();
  test_effectiveness();
  test_linearisation();
  test_check();
  CHECK_DONE();
}
