/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Inertia from parts: a symmetric quadcopter against a hand computation,
 * plus and X alike, the parts file in SI and g/cm, and its refusals. */
#include <math.h>

#include "check.h"
#include "rs_af_inertia.h"
#include "rs_af_io.h"

/* The test quad: 50 g motors at 20 cm (3 cm high, 1.4 cm radius), 20 g
 * ESCs 2.5 x 4.5 cm at 10 cm, an 800 g hub 6 cm in radius and 4 cm high,
 * 30 g arms 0.8 cm in radius and 14 cm long (hub edge to motor). */
static rs_af_parts test_quad(rs_af_frame frame) {
  rs_af_parts p;
  memset(&p, 0, sizeof p);
  p.rotors = 4;
  p.frame = frame;
  p.motor.mass = 0.05;
  p.motor.distance = 0.2;
  p.motor.height = 0.03;
  p.motor.radius = 0.014;
  p.esc.mass = 0.02;
  p.esc.width = 0.025;
  p.esc.length = 0.045;
  p.esc.distance = 0.1;
  p.hub.mass = 0.8;
  p.hub.radius = 0.06;
  p.hub.height = 0.04;
  p.arm.mass = 0.03;
  p.arm.radius = 0.008;
  p.arm.length = 0.14;
  return p;
}

/* By hand, plus frame, arms on x (0°, 180°) and y (90°, 270°):
 * Jxx  motors 4 m(3r²+h²)/12 + 2 m d²       = 4.0248e-3
 *      ESCs   2 m a²/12 + 2 (m b²/12 + m ds²) = 4.088333e-4
 *      arms   2 (m r²/2) + 2 (m(3r²+L²)/12 + m (R + L/2)²) = 1.11488e-3
 *      hub    m(3R²+H²)/12                  = 8.266667e-4
 *      total                                = 6.37518e-3
 * Jzz  4 (m r²/2 + m d²) + 4 (m(a²+b²)/12 + m ds²)
 *      + 4 (m(3r²+L²)/12 + m (R+L/2)²) + m R²/2 = 1.2503187e-2
 * mass 4 (50 + 20 + 30) g + 800 g = 1.2 kg */
static void test_hand_computation(void) {
  rs_af_parts p = test_quad(RS_AF_FRAME_PLUS);
  rs_af_inertia in;
  rs_error err;
  CHECK(rs_af_inertia_compute(&p, &in, &err) == RS_AF_OK);
  CHECK_NEAR(in.mass, 1.2, 1e-12);
  CHECK_NEAR(in.motors.J[0], 4.0248e-3, 1e-12);
  CHECK_NEAR(in.escs.J[0], 4.0883333333e-4, 1e-12);
  CHECK_NEAR(in.arms.J[0], 1.11488e-3, 1e-12);
  CHECK_NEAR(in.hub.J[0], 8.2666666667e-4, 1e-12);
  CHECK_NEAR(in.J[0], 6.37518e-3, 1e-11);
  CHECK_NEAR(in.J[1], in.J[0], 1e-15); /* symmetric */
  CHECK_NEAR(in.J[2], 1.2503186667e-2, 1e-11);
  CHECK_NEAR(in.arm_length, 0.2, 0);
  /* the X frame is the same quad turned by 45°: the same inertia (seed 003) */
  rs_af_parts px = test_quad(RS_AF_FRAME_X);
  rs_af_inertia ix;
  CHECK(rs_af_inertia_compute(&px, &ix, &err) == RS_AF_OK);
  for (int a = 0; a < 3; a++)
    CHECK_NEAR(ix.J[a], in.J[a], 1e-15);
  /* a hexacopter stays symmetric too, and Jzz grows with the arms */
  p.rotors = 6;
  CHECK(rs_af_inertia_compute(&p, &in, &err) == RS_AF_OK);
  CHECK_NEAR(in.J[0], in.J[1], 1e-15);
  CHECK_NEAR(in.mass, 0.8 + 6 * 0.1, 1e-12);
  /* point masses only: Jzz = n m d², Jxx = n m d² / 2 */
  rs_af_parts q;
  memset(&q, 0, sizeof q);
  q.rotors = 4;
  q.motor.mass = 0.1;
  q.motor.distance = 0.25;
  q.hub.mass = 1e-9;
  CHECK(rs_af_inertia_compute(&q, &in, &err) == RS_AF_OK);
  CHECK_NEAR(in.J[2], 4 * 0.1 * 0.0625, 1e-15);
  CHECK_NEAR(in.J[0], 2 * 0.1 * 0.0625, 1e-15);
}

static void test_refusals(void) {
  rs_af_inertia in;
  rs_error err;
  rs_af_parts p = test_quad(RS_AF_FRAME_X);
  p.motor.mass = -1.0;
  CHECK(rs_af_inertia_compute(&p, &in, &err) == RS_AF_ERR_RANGE);
  CHECK_HAS(err.message, "motor mass");
  p = test_quad(RS_AF_FRAME_X);
  p.hub.radius = NAN;
  CHECK(rs_af_inertia_compute(&p, &in, &err) == RS_AF_ERR_RANGE);
  CHECK_HAS(err.message, "hub radius");
  p = test_quad(RS_AF_FRAME_X);
  p.rotors = 2;
  CHECK(rs_af_inertia_compute(&p, &in, &err) == RS_AF_ERR_RANGE);
  p = test_quad(RS_AF_FRAME_X);
  p.arm.length = 0.0;
  CHECK(rs_af_inertia_compute(&p, &in, &err) == RS_AF_ERR_RANGE);
  CHECK_HAS(err.message, "no length");
}

static const char *quad_g_cm =
    "{\"name\": \"test quad\", \"units\": \"g_cm\", \"frame\": \"plus\",\n"
    " \"motor\": {\"mass\": 50, \"distance\": 20, \"height\": 3, \"radius\": 1.4},\n"
    " \"esc\": {\"mass\": 20, \"width\": 2.5, \"length\": 4.5, \"distance\": 10},\n"
    " \"hub\": {\"mass\": 800, \"radius\": 6, \"height\": 4},\n"
    " \"arm\": {\"mass\": 30, \"radius\": 0.8, \"length\": 14},\n"
    " \"propulsion\": {\"T_m\": 0.05}}";

static rs_af_status parse(const char *text, rs_af_parts_file *pf, rs_error *err) {
  return rs_af_parts_parse(text, strlen(text), pf, err);
}

static void test_parts_file(void) {
  rs_af_parts_file pf;
  rs_error err;
  CHECK(parse(quad_g_cm, &pf, &err) == RS_AF_OK);
  CHECK_STR(pf.name, "test quad");
  CHECK(pf.parts.frame == RS_AF_FRAME_PLUS && pf.parts.rotors == 4);
  CHECK_NEAR(pf.parts.motor.distance, 0.2, 1e-15);
  CHECK_NEAR(pf.parts.esc.mass, 0.02, 1e-15);
  CHECK(pf.parts.esc.height == 0.0); /* optional, a flat ESC */
  CHECK_NEAR(pf.propulsion.value[RS_AF_P_T_M], 0.05, 0);
  CHECK(isnan(pf.propulsion.value[RS_AF_P_C_T]));
  rs_af_inertia in;
  CHECK(rs_af_inertia_compute(&pf.parts, &in, &err) == RS_AF_OK);
  CHECK_NEAR(in.J[0], 6.37518e-3, 1e-11);
  CHECK_NEAR(in.J[2], 1.2503186667e-2, 1e-11);

  /* the hub as what is left of the weighed total (the seed's advice) */
  const char *by_total =
      "{\"units\": \"si\", \"frame\": \"x\", \"total_mass\": 1.2,"
      " \"motor\": {\"mass\": 0.05, \"distance\": 0.2, \"height\": 0.03, \"radius\": 0.014},"
      " \"esc\": {\"mass\": 0.02, \"width\": 0.025, \"length\": 0.045, \"distance\": 0.1},"
      " \"hub\": {\"radius\": 0.06, \"height\": 0.04},"
      " \"arm\": {\"mass\": 0.03, \"radius\": 0.008, \"length\": 0.14}}";
  CHECK(parse(by_total, &pf, &err) == RS_AF_OK);
  CHECK_NEAR(pf.parts.hub.mass, 0.8, 1e-12);
  CHECK_STR(pf.name, "measured");
  CHECK(rs_af_inertia_compute(&pf.parts, &in, &err) == RS_AF_OK);
  CHECK_NEAR(in.J[0], 6.37518e-3, 1e-11);

  /* inches and ounces convert too */
  const char *imperial =
      "{\"units\": \"oz_in\", \"frame\": \"x\", \"motor\": {\"mass\": 2, \"distance\": 10, "
      "\"height\": 1, \"radius\": 0.5}, \"hub\": {\"mass\": 20, \"radius\": 2, \"height\": 1.5}}";
  CHECK(parse(imperial, &pf, &err) == RS_AF_OK);
  CHECK_NEAR(pf.parts.motor.mass, 2 * 0.028349523125, 1e-15);
  CHECK_NEAR(pf.parts.motor.distance, 0.254, 1e-15);
  CHECK(pf.parts.arm.mass == 0.0 && pf.parts.esc.mass == 0.0);
}

static void expect_parts_error(const char *text, const char *needle) {
  rs_af_parts_file pf;
  rs_error err;
  CHECK(parse(text, &pf, &err) != RS_AF_OK);
  CHECK_HAS(err.message, needle);
}

static void test_parts_refusals(void) {
  expect_parts_error("{\"units\": \"si\"", "not valid JSON");
  expect_parts_error("[1]", "one JSON object");
  expect_parts_error("{\"frame\": \"x\"}", "must say its units");
  expect_parts_error("{\"units\": \"mm\", \"frame\": \"x\"}", "\"mm\" is not one of");
  expect_parts_error("{\"units\": \"si\", \"frame\": \"h\"}", "\"frame\": \"x\" or \"plus\"");
  expect_parts_error("{\"units\": \"si\", \"frame\": \"x\", \"motors\": {}}",
                     "\"motors\" is not a known key");
  expect_parts_error("{\"units\": \"si\", \"frame\": \"x\", \"rotors\": 4.5}", "whole number");
  expect_parts_error("{\"units\": \"si\", \"frame\": \"x\", \"hub\": {}}", "no \"motor\" section");
  expect_parts_error("{\"units\": \"si\", \"frame\": \"x\", \"motor\": {\"mass\": 0.05, "
                     "\"distance\": 0.2, \"height\": 0.03}}",
                     "motor.radius");
  expect_parts_error("{\"units\": \"si\", \"frame\": \"x\", \"motor\": {\"mass\": \"50 g\", "
                     "\"distance\": 0.2, \"height\": 0.03, \"radius\": 0.01}}",
                     "motor.mass must be a number, not string");
  expect_parts_error("{\"units\": \"si\", \"frame\": \"x\", \"motor\": {\"mass\": 0.05, "
                     "\"distance\": 0.2, \"height\": 0.03, \"radius\": 0.01, \"diameter\": 1}}",
                     "motor: \"diameter\" is not a known key");
#define NO_HUB_MASS(extra)                                                                         \
  "{\"units\": \"g_cm\", \"frame\": \"x\", \"motor\": {\"mass\": 50, \"distance\": 20, "           \
  "\"height\": 3, \"radius\": 1}, \"hub\": {\"radius\": 6, \"height\": 4}" extra "}"
  expect_parts_error(NO_HUB_MASS(""), "give hub.mass, or total_mass");
  expect_parts_error(NO_HUB_MASS(", \"total_mass\": 150"), "total_mass 150 g is not more than");
  const char *both =
      "{\"units\": \"g_cm\", \"frame\": \"x\", \"total_mass\": 1500, \"motor\": {\"mass\": 50, "
      "\"distance\": 20, \"height\": 3, \"radius\": 1}, \"hub\": {\"mass\": 800, \"radius\": 6, "
      "\"height\": 4}}";
  expect_parts_error(both, "the parts add up to 1000 g but total_mass is 1500 g");
  char bad_prop[600];
  snprintf(bad_prop, sizeof bad_prop, "%s", quad_g_cm);
  memcpy(strstr(bad_prop, "\"T_m\""), "\"CT\" ", 5);
  expect_parts_error(bad_prop, "propulsion: \"CT\" is not a known key");
}

int main(void) {
  test_hand_computation();
  test_refusals();
  test_parts_file();
  test_parts_refusals();
  return 0;
}
