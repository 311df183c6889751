/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * A magnetometer calibration checked against the Earth's field where the
 * rig is (calib/rs_mag.h's earth_* options, the World Magnetic Model's
 * values in practice): the field within 5 % and the dip within 2° pass;
 * a sensor reading 8 % strong, a place with another dip, are refused with
 * the reason; without a place the range and the dip's spread are what is
 * checked, and the dip's spread noted. And the compass's tilt while the rig accelerates
 * (rs_heading_tilt_force).
 */
#include <stdio.h>
#include <string.h>

#include "mag-sim.h"
#include "rs_heading.h"
#include "rs_mag.h"

#define N 3000

static double m[N][3], f[N][3];

static void readings(sim_world *w, test_rng *r, double gain) {
  for (size_t i = 0; i < N; i++) {
    double R[3][3];
    sim_random_rot(r, R);
    sim_read(w, r, R, m[i], f[i]);
    for (int k = 0; k < 3; k++)
      m[i][k] *= gain;
  }
}

static bool has_reason(const rs_calib *c, const char *needle) {
  for (size_t i = 0; i < c->reasons.n; i++)
    if (strstr(c->reasons.text[i], needle))
      return true;
  return false;
}

static void against_the_earth(void) {
  test_rng r = {31};
  sim_world w;
  sim_world_random(&w, &r, 0.3, 0.05, 0.02, 0); /* 48 µT, dip 60° */
  readings(&w, &r, 1.0);
  rs_mag_options o;
  rs_mag_options_default(&o);
  o.unit = "uT";
  o.earth_field_uT = 48.9; /* the model's, 1.9 % off the rig's own */
  o.earth_inclination_deg = 59.2;
  rs_calib c;
  rs_mag_quality q;
  CHECK(rs_mag_calibrate((const double(*)[3])m, N, (const double(*)[3])f, &o, &c, &q));
  CHECK_NEAR(q.field_error_pct, 100 * (48.0 / 48.9 - 1), 0.3);
  CHECK_NEAR(q.dip_error_deg, 0.8, 0.1);
  CHECK_NEAR(q.earth_field_uT, 48.9, 0);

  /* the field 8 % above the Earth's (a gain setting off) */
  o.earth_field_uT = 48.0 / 1.08;
  CHECK(!rs_mag_calibrate((const double(*)[3])m, N, (const double(*)[3])f, &o, &c, &q));
  CHECK(q.failed == RS_MAG_GATE_EARTH_FIELD);
  for (size_t i = 0; i < c.reasons.n; i++)
    printf("reason: %s\n", c.reasons.text[i]);
  CHECK(has_reason(&c, "% above the Earth's here"));
  CHECK_NEAR(q.field_error_pct, 8, 0.3);
  CHECK(has_reason(&c, "gain"));
  /* and below: steel shields it */
  o.earth_field_uT = 52;
  CHECK(!rs_mag_calibrate((const double(*)[3])m, N, (const double(*)[3])f, &o, &c, &q));
  CHECK(has_reason(&c, "below the Earth's here") && has_reason(&c, "steel"));
  /* within the range gate's 20..70 µT all the same: the model decides */
  CHECK(!(q.failed & (RS_MAG_GATE_FIELD_HIGH | RS_MAG_GATE_FIELD_LOW)));

  /* a dip 3° off the Earth's: a disturbance, or the accelerometer */
  o.earth_field_uT = 48;
  o.earth_inclination_deg = 63;
  CHECK(!rs_mag_calibrate((const double(*)[3])m, N, (const double(*)[3])f, &o, &c, &q));
  CHECK(q.failed == RS_MAG_GATE_EARTH_DIP);
  CHECK(has_reason(&c, "the dip between the calibrated field and gravity is 60.0"));
  CHECK(has_reason(&c, "the Earth's here is 63.0"));
  /* no accelerometer: the dip is not checked */
  CHECK(rs_mag_calibrate((const double(*)[3])m, N, NULL, &o, &c, &q));
  CHECK(isnan(q.dip_error_deg));

  /* the tolerances are options */
  o.earth_dip_tolerance_deg = 4;
  CHECK(rs_mag_calibrate((const double(*)[3])m, N, (const double(*)[3])f, &o, &c, &q));
}

static void without_a_place(void) {
  test_rng r = {32};
  sim_world w;
  sim_world_random(&w, &r, 0.3, 0.05, 0.02, 0);
  readings(&w, &r, 1.0);
  rs_mag_options o;
  rs_mag_options_default(&o);
  o.unit = "uT";
  rs_calib c;
  rs_mag_quality q;
  CHECK(rs_mag_calibrate((const double(*)[3])m, N, (const double(*)[3])f, &o, &c, &q));
  CHECK(isnan(q.earth_field_uT) && isnan(q.field_error_pct));
  CHECK(q.inclination_std_deg < 0.5);
  /* the range still applies */
  readings(&w, &r, 1.6); /* 77 µT */
  CHECK(!rs_mag_calibrate((const double(*)[3])m, N, (const double(*)[3])f, &o, &c, &q));
  CHECK(q.failed & RS_MAG_GATE_FIELD_HIGH);
  /* a dip that changes with the orientation: the accelerometer's readings
   * tilted by up to 10° at random (a rig swung while calibrating) */
  readings(&w, &r, 1.0);
  for (size_t i = 0; i < N; i++) {
    /* turned by a (up to 10°) towards a random direction across it */
    double a = deg2rad(10 * test_uniform(&r)), v[3], fn = 0, vf = 0, un = 0;
    for (int k = 0; k < 3; k++) {
      v[k] = test_normal(&r);
      fn += f[i][k] * f[i][k];
    }
    fn = sqrt(fn);
    for (int k = 0; k < 3; k++)
      vf += v[k] * f[i][k] / fn;
    for (int k = 0; k < 3; k++) {
      v[k] -= vf * f[i][k] / fn;
      un += v[k] * v[k];
    }
    un = sqrt(un);
    for (int k = 0; k < 3; k++)
      f[i][k] = cos(a) * f[i][k] + sin(a) * fn * v[k] / un;
  }
  CHECK(rs_mag_calibrate((const double(*)[3])m, N, (const double(*)[3])f, &o, &c, &q));
  bool noted = false;
  for (size_t i = 0; i < c.notes.n; i++)
    noted |= strstr(c.notes.text[i], "the dip changes by") != NULL;
  CHECK(noted && q.inclination_std_deg > 3);
  printf("dip spread with the accelerometer swung by up to 10 deg: %.2f deg\n",
         q.inclination_std_deg);
}

/* the heading of a level rig at 30° carried with a forward acceleration */
static void tilt_while_accelerating(void) {
  double R[3][3];
  sim_rot(deg2rad(30), 0, 0, R);
  double I = deg2rad(64), mn[3] = {48 * cos(I), 0, 48 * sin(I)}, mb[3];
  sim_transpose_mul(R, mn, mb);
  double f_still[3] = {0, 0, -SIM_G}, f_acc[3] = {2.5, 0, -SIM_G}; /* 0.25 g forward */
  double q[4] = {cos(deg2rad(15)), 0, 0, sin(deg2rad(15))};        /* the estimate: level, 30° */
  double fe[3], tilt[3];
  rs_heading_force_of_attitude(q, SIM_G, fe);
  for (int k = 0; k < 3; k++)
    CHECK_NEAR(fe[k], f_still[k], 1e-12);
  /* a tilted estimate: pitched up 10° */
  double qp[4] = {cos(deg2rad(5)), 0, sin(deg2rad(5)), 0}, fp[3];
  rs_heading_force_of_attitude(qp, SIM_G, fp);
  CHECK_NEAR(fp[0], SIM_G * sin(deg2rad(10)), 1e-12);
  CHECK_NEAR(fp[2], -SIM_G * cos(deg2rad(10)), 1e-12);

  rs_heading h_acc, h_est;
  CHECK(!rs_heading_tilt_force(f_still, fe, SIM_G, 0.03, tilt)); /* at rest: the accelerometer */
  CHECK(rs_heading_tilt_force(f_acc, fe, SIM_G, 0.03, tilt));    /* accelerating: the estimate */
  CHECK_NEAR(tilt[0], 0, 1e-12);
  CHECK(!rs_heading_tilt_force(f_acc, NULL, SIM_G, 0.03, tilt)); /* no estimate yet */
  CHECK_NEAR(tilt[0], 2.5, 0);
  rs_heading_compute(mb, f_acc, NAN, NAN, NULL, &h_acc);
  rs_heading_tilt_force(f_acc, fe, SIM_G, 0.03, tilt);
  rs_heading_compute(mb, tilt, NAN, NAN, NULL, &h_est);
  printf("level rig at 30 deg, 0.25 g forward: heading %.2f deg from the accelerometer's tilt, "
         "%.2f deg from the estimate's\n",
         h_acc.magnetic_heading_deg, h_est.magnetic_heading_deg);
  CHECK_NEAR(h_est.magnetic_heading_deg, 30, 1e-9);
  CHECK(fabs(h_acc.magnetic_heading_deg - 30) > 3);
}

int main(void) {
  against_the_earth();
  without_a_place();
  tilt_while_accelerating();
  return 0;
}
