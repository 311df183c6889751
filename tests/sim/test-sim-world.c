/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Truth motion and HC-SR04 timing: the physics the parts measure. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "rs_airframe.h"
#include "rs_strbuf.h"
#include "sim-test.h"
#include "sim_flight.h"
#include "sim_hcsr04.h"
#include "sim_world.h"

/* the body rates must be the derivative of the attitude: q' = q (0, w) / 2 */
static void check_rates(const sim_world_cfg *c, double t0, double t1, double tol) {
  double h = 1e-4, worst = 0;
  for (double t = t0; t < t1; t += 0.37) {
    sim_truth a, b, m;
    sim_world_truth(c, t - h, &a);
    sim_world_truth(c, t + h, &b);
    sim_world_truth(c, t, &m);
    /* the rotation from a to b, in body axes: conj(a) * b */
    double ca[4], d[4];
    rs_q_conj(ca, a.q);
    rs_q_mul(d, ca, b.q);
    rs_q_make_positive(d);
    double w[3] = {d[1] * 2 / (2 * h), d[2] * 2 / (2 * h), d[3] * 2 / (2 * h)};
    for (int i = 0; i < 3; i++) {
      double e = fabs(w[i] - m.rate[i]);
      if (e > worst)
        worst = e;
    }
  }
  CHECK(worst < tol); /* rad/s */
}

static void test_scenarios(void) {
  sim_world_cfg c;
  sim_world_cfg_default(&c);
  sim_truth tr;
  /* static and level: specific force -g on body z, i.e. (0,0,-9.8) */
  sim_world_truth(&c, 5, &tr);
  CHECK_NEAR(tr.f_body[2], -SIM_G, 1e-9);
  CHECK_NEAR(tr.rate[0] + tr.rate[1] + tr.rate[2], 0, 1e-12);
  /* the field in body axes, level and north: (H cos D, H sin D, Z) */
  CHECK_NEAR(tr.mag_body[0], 48 * cos(64 * RS_DEG) * cos(2 * RS_DEG), 1e-9);
  CHECK_NEAR(tr.mag_body[2], 48 * sin(64 * RS_DEG), 1e-9);
  CHECK_NEAR(tr.range_m, 1.2, 1e-12);

  c.scenario = SIM_SCN_YAW_SWEEP;
  check_rates(&c, 0, 60, 1e-4);
  /* yaw angle = integral of the rate: 40 s of sweeping at 30 deg/s mean */
  sim_truth a, b;
  sim_world_truth(&c, 0, &a);
  double yaw = 0, prev = 0, r, p, y;
  int n = 40000;
  for (int i = 1; i <= n; i++) {
    sim_world_truth(&c, 42.0 * i / n, &b);
    rs_q_to_euler(&r, &p, &y, b.q);
    double dy = y - prev;
    while (dy > RS_PI)
      dy -= 2 * RS_PI;
    while (dy < -RS_PI)
      dy += 2 * RS_PI;
    yaw += dy;
    prev = y;
  }
  /* integrate the rate the same way for comparison */
  double integ = 0;
  for (int i = 0; i < n; i++) {
    sim_world_truth(&c, 42.0 * (i + 0.5) / n, &b);
    integ += b.rate[2] * 42.0 / n;
  }
  CHECK_NEAR(yaw, integ, 1e-4);
  CHECK(yaw > 2 * 2 * RS_PI); /* more than two full turns */
  sim_world_truth(&c, 20, &b);
  CHECK_NEAR(b.f_body[2], -SIM_G, 1e-9); /* still level */

  c.scenario = SIM_SCN_TUMBLE;
  check_rates(&c, 0, 120, 1e-4);
  /* every direction: the body down axis visits all 26 directions of a
   * cube's faces, edges and corners within 30 degrees */
  int seen[27] = {0};
  for (double t = 2; t < 240; t += 0.05) {
    sim_world_truth(&c, t, &tr);
    double g[3] = {-tr.f_body[0] / SIM_G, -tr.f_body[1] / SIM_G, -tr.f_body[2] / SIM_G};
    for (int k = 0; k < 27; k++) {
      double d[3] = {k % 3 - 1, (k / 3) % 3 - 1, k / 9 - 1};
      double nd = rs_v3_norm(d);
      if (nd == 0)
        continue;
      if (rs_v3_dot(d, g) / nd > cos(30 * RS_DEG))
        seen[k] = 1;
    }
    CHECK_NEAR(rs_v3_norm(tr.f_body), SIM_G, 1e-9);
    CHECK_NEAR(rs_v3_norm(tr.mag_body), 48, 1e-9);
  }
  int count = 0;
  for (int k = 0; k < 27; k++)
    count += seen[k];
  CHECK_EQ_INT(count, 26);
  CHECK(sim_scenario_parse("tumble") == SIM_SCN_TUMBLE);
  CHECK(sim_scenario_parse("nope") < 0);
}

static void test_distortion(void) {
  sim_world_cfg c;
  sim_world_cfg_default(&c);
  sim_truth tr;
  sim_world_truth(&c, 1, &tr);
  double e[3];
  rs_m3_mul_v(e, c.soft_iron, tr.mag_body);
  for (int i = 0; i < 3; i++)
    CHECK_NEAR(tr.mag_meas[i], e[i] + c.hard_iron[i], 1e-12);
  double chip[3];
  sim_body_to_chip(tr.f_body, chip);
  CHECK_NEAR(chip[2], SIM_G, 1e-9); /* chip z up reads +1 g */
}

static void test_sonar(void) {
  sim_world_cfg c;
  sim_world_cfg_default(&c);
  sim_hcsr04 s;
  sim_hcsr04_init(&s, &c);
  double rise, fall;
  /* a 10 µs pulse starts a measurement on its falling edge */
  CHECK(!sim_hcsr04_trig(&s, 1.0, 1, &rise, &fall));
  CHECK(sim_hcsr04_trig(&s, 1.0 + 12e-6, 0, &rise, &fall));
  double c20 = 331.3 + 0.606 * 20;
  CHECK_NEAR(fall - rise, 2 * 1.2 / c20, 1e-12);
  CHECK_NEAR(rise, 1.0 + 12e-6 + 460e-6, 1e-12);
  /* a trigger during the measurement is ignored */
  sim_hcsr04_trig(&s, 1.001, 1, &rise, &fall);
  CHECK(!sim_hcsr04_trig(&s, 1.00102, 0, &rise, &fall));
  CHECK_EQ_INT(s.ignored, 1);
  /* too short a pulse is not a trigger */
  sim_hcsr04_trig(&s, 2.0, 1, &rise, &fall);
  CHECK(!sim_hcsr04_trig(&s, 2.0 + 5e-6, 0, &rise, &fall));
  CHECK_EQ_INT(s.short_pulses, 1);
  /* the same level again is no edge */
  CHECK(!sim_hcsr04_trig(&s, 2.1, 0, &rise, &fall));
  /* beyond 4 m: the 38 ms no-target pulse */
  c.range_dist_m = 5;
  sim_hcsr04_trig(&s, 3.0, 1, &rise, &fall);
  CHECK(sim_hcsr04_trig(&s, 3.0 + 11e-6, 0, &rise, &fall));
  CHECK_NEAR(fall - rise, 0.038, 1e-12);
  /* tilted beyond the beam: no echo either */
  c.range_dist_m = 1;
  c.roll0 = 30 * RS_DEG;
  sim_hcsr04_trig(&s, 4.0, 1, &rise, &fall);
  CHECK(sim_hcsr04_trig(&s, 4.0 + 11e-6, 0, &rise, &fall));
  CHECK_NEAR(fall - rise, 0.038, 1e-12);
  /* within the beam the slant range counts; hotter air, faster sound */
  c.roll0 = 10 * RS_DEG;
  c.air_temp_c = 35;
  sim_hcsr04_trig(&s, 5.0, 1, &rise, &fall);
  CHECK(sim_hcsr04_trig(&s, 5.0 + 11e-6, 0, &rise, &fall));
  CHECK_NEAR(fall - rise, 2 * (1 / cos(10 * RS_DEG)) / (331.3 + 0.606 * 35), 1e-9);
  /* disconnected: nothing at all */
  s.connected = 0;
  sim_hcsr04_trig(&s, 6.0, 1, &rise, &fall);
  CHECK(!sim_hcsr04_trig(&s, 6.0 + 11e-6, 0, &rise, &fall));
}

static void test_flight(void) {
  sim_world_cfg c;
  sim_world_cfg_default(&c);
  c.scenario = SIM_SCN_FLIGHT;
  c.flight = sim_flight_new(1.5, NULL);
  CHECK(c.flight != NULL);
  if (!c.flight)
    return;
  /* hovering level at first: -g along body z, the floor 1.5 m below */
  sim_truth tr;
  sim_world_truth(&c, 1.0, &tr);
  CHECK_NEAR(tr.f_body[2], -9.8, 0.05);
  CHECK_NEAR(tr.range_m, 1.5, 0.01);
  /* rates and attitude agree (1 ms model steps, interpolated) */
  check_rates(&c, 5, 30, 2e-3);
  /* the attitude steps do tilt it; the range follows the slant */
  double max_roll = 0;
  for (double t = 5; t < 30; t += 0.01) {
    sim_world_truth(&c, t, &tr);
    double r, p, y;
    rs_q_to_euler(&r, &p, &y, tr.q);
    if (fabs(r) > max_roll)
      max_roll = fabs(r);
    if (tr.range_m > 0) {
      double down[3] = {0, 0, 1}, u[3];
      rs_q_rotate(u, tr.q, down);
      CHECK(tr.range_m >= 1.3 / u[2] && tr.range_m <= 1.7 / u[2]);
    }
  }
  CHECK(max_roll > 5 * RS_DEG);
  /* a part asking a little in the past gets the same answer again */
  sim_truth a, b;
  sim_world_truth(&c, 29.5, &a);
  sim_world_truth(&c, 31.0, &b);
  sim_world_truth(&c, 29.5, &b);
  CHECK_NEAR(a.rate[0], b.rate[0], 1e-12);
  CHECK_NEAR(a.q[1], b.q[1], 1e-12);
  sim_flight_free(c.flight);
}

/* An airframe file (what `rigscope-cli airframe` writes) flies too; a bad
 * one is refused with its reason. */
static void test_flight_airframe(void) {
  rs_airframe af;
  rs_airframe_default(&af);
  af.mass = 2.0; /* heavier: the controller must hold altitude all the same */
  rs_strbuf js = RS_STRBUF_INIT;
  CHECK(rs_airframe_to_json(&af, &js));
  char path[] = "/tmp/rs-airframe-XXXXXX";
  int fd = mkstemp(path);
  CHECK(fd >= 0);
  FILE *f = fdopen(fd, "w");
  fputs(rs_strbuf_str(&js), f);
  fclose(f);
  rs_strbuf_free(&js);
  char err[400];
  CHECK(sim_flight_check_airframe(path, err, sizeof err) == 0);
  sim_world_cfg c;
  sim_world_cfg_default(&c);
  c.scenario = SIM_SCN_FLIGHT;
  c.flight = sim_flight_new(1.5, path);
  CHECK(c.flight != NULL);
  if (c.flight) {
    sim_truth tr;
    for (double t = 1; t < 20; t += 0.5) {
      sim_world_truth(&c, t, &tr);
      CHECK(tr.range_m > 1.0 && tr.range_m < 2.5);
    }
    sim_flight_free(c.flight);
  }
  f = fopen(path, "w");
  fputs("{\"mass\": -1}", f);
  fclose(f);
  CHECK(sim_flight_check_airframe(path, err, sizeof err) != 0);
  CHECK(strstr(err, path) != NULL);
  CHECK(sim_flight_check_airframe("/nonexistent/af.json", err, sizeof err) != 0);
  remove(path);
}

int main(void) {
  test_scenarios();
  test_flight();
  test_flight_airframe();
  test_distortion();
  test_sonar();
  return sim_test_done("test-sim-world");
}
