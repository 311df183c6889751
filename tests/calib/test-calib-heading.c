/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tilt-compensated heading: exact in every quadrant and at every tilt up
 * to 80 degrees, true heading, and the flags. */
#include <stdio.h>

#include "mag-sim.h"
#include "rs_heading.h"

static double angle_diff(double a, double b) {
  double d = fmod(a - b + 540, 360) - 180;
  return fabs(d);
}

int main(void) {
  sim_world w = {48, 60, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {0, 0, 0}, 0, 0, 0};
  test_rng r = {9};
  rs_heading_options o;
  rs_heading_options_default(&o);
  o.gravity = SIM_G;
  double worst = 0;
  for (int yaw = 0; yaw < 360; yaw += 5)
    for (int pitch = -80; pitch <= 80; pitch += 20)
      for (int roll = -80; roll <= 80; roll += 20) {
        double R[3][3], m[3], f[3];
        sim_rot(deg2rad(yaw), deg2rad(pitch), deg2rad(roll), R);
        sim_read(&w, &r, R, m, f);
        rs_heading h;
        rs_heading_compute(m, f, 48, 60, &o, &h);
        worst = fmax(worst, angle_diff(h.heading_deg, yaw));
        CHECK(h.heading_deg >= 0 && h.heading_deg < 360);
        CHECK_NEAR(h.roll_deg, roll, 1e-9);
        CHECK_NEAR(h.pitch_deg, pitch, 1e-9);
        CHECK_NEAR(h.inclination_deg, 60, 1e-9);
        CHECK_NEAR(h.field_strength, 48, 1e-9);
        double tilt = acos(cos(deg2rad(pitch)) * cos(deg2rad(roll))) * 180 / M_PI;
        CHECK_NEAR(h.tilt_deg, tilt, 1e-6);
        CHECK(h.flags == (tilt > 80 ? RS_HEADING_TILT : 0u));
      }
  CHECK(worst < 1e-9);

  /* upside down (roll 180) and the quadrant boundaries */
  double R[3][3], m[3], f[3];
  rs_heading h;
  for (int yaw = 0; yaw < 360; yaw += 90) {
    sim_rot(deg2rad(yaw), 0, M_PI, R);
    sim_read(&w, &r, R, m, f);
    rs_heading_compute(m, f, 48, 60, &o, &h);
    CHECK(angle_diff(h.heading_deg, yaw) < 1e-9 && (h.flags & RS_HEADING_TILT));
  }
  /* east is 90: clockwise from north */
  sim_rot(deg2rad(90), 0, 0, R);
  sim_read(&w, &r, R, m, f);
  rs_heading_compute(m, f, 48, NAN, &o, &h);
  CHECK_NEAR(h.heading_deg, 90, 1e-9);
  /* true heading adds the declination (east positive), wrapping */
  o.declination_deg = -95.5;
  rs_heading_compute(m, f, 48, NAN, &o, &h);
  CHECK_NEAR(h.magnetic_heading_deg, 90, 1e-9);
  CHECK_NEAR(h.heading_deg, 354.5, 1e-9);
  o.declination_deg = 0;

  /* a disturbed field: stronger, or dipping differently */
  double strong[3] = {m[0] * 1.2, m[1] * 1.2, m[2] * 1.2};
  rs_heading_compute(strong, f, 48, 60, &o, &h);
  CHECK(h.flags == RS_HEADING_FIELD);
  rs_heading_compute(m, f, 48, 45, &o, &h);
  CHECK(h.flags == RS_HEADING_INCLINATION);
  /* accelerating: |f| far from 1 g */
  double shove[3] = {f[0] + 6, f[1], f[2]};
  rs_heading_compute(m, shove, 48, NAN, &o, &h);
  CHECK(h.flags & RS_HEADING_ACCEL);
  /* no accelerometer: level assumed, said so */
  sim_rot(deg2rad(200), 0, 0, R);
  sim_read(&w, &r, R, m, f);
  rs_heading_compute(m, NULL, 48, 60, &o, &h);
  CHECK(h.flags == RS_HEADING_LEVEL && isnan(h.inclination_deg));
  CHECK_NEAR(h.heading_deg, 200, 1e-9);
  /* straight down the field: no heading */
  double down[3] = {0, 0, 48}, level[3] = {0, 0, -SIM_G};
  rs_heading_compute(down, level, 48, NAN, &o, &h);
  CHECK((h.flags & RS_HEADING_VERTICAL) && isnan(h.heading_deg));
  char text[64];
  rs_heading_flags_text(RS_HEADING_TILT | RS_HEADING_FIELD | RS_HEADING_LEVEL, text, sizeof text);
  CHECK_STR(text, "tilt;field;level");
  rs_heading_flags_text(0, text, sizeof text);
  CHECK_STR(text, "");
  CHECK(rs_heading_wrap_deg(-1e-18) == 0 && rs_heading_wrap_deg(720.5) == 0.5);

  /* from raw through a calibration */
  rs_calib cal;
  rs_calib_init(&cal, RS_CALIB_MAG);
  cal.offset[0] = 10;
  cal.matrix[1][1] = 0.5;
  cal.reference = 48;
  sim_rot(deg2rad(33), deg2rad(20), deg2rad(-15), R);
  sim_read(&w, &r, R, m, f);
  double raw[3] = {m[0] + 10, m[1] * 2, m[2]};
  rs_heading_from_raw(&cal, raw, f, &o, &h);
  CHECK_NEAR(h.heading_deg, 33, 1e-9);
  CHECK(h.flags == 0);
  printf("heading: all checks passed\n");
  return 0;
}
