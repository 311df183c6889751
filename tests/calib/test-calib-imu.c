/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Accelerometer six-face calibration and gyro bias at rest, step by step as
 * a wizard drives them. */
#include <stdio.h>
#include <string.h>

#include "mag-sim.h"
#include "rs_accel.h"
#include "rs_gyro.h"

/* a sensor with offset o and gain k per axis: raw = k * f + o */
static const double OFF[3] = {0.35, -0.5, 0.7}, GAIN[3] = {1.02, 0.97, 1.04};

static void face_reading(test_rng *r, int face, double tilt_deg, double raw[3]) {
  /* specific force of the face, tilted a little about another axis */
  double f[3] = {0, 0, 0};
  int axis = face / 2;
  f[axis] = face % 2 ? SIM_G : -SIM_G;
  int other = (axis + 1) % 3;
  double t = deg2rad(tilt_deg);
  double a = f[axis];
  f[axis] = a * cos(t);
  f[other] = a * sin(t);
  for (int i = 0; i < 3; i++)
    raw[i] = GAIN[i] * f[i] + OFF[i] + 0.004 * SIM_G * test_normal(r);
}

static void test_accel(void) {
  test_rng r = {31};
  rs_accel6 c;
  rs_accel6_init(&c, NULL);
  double raw[3];
  rs_accel6_status st;
  /* moving (large swings): nothing counts */
  for (int i = 0; i < 200; i++) {
    face_reading(&r, RS_FACE_LEVEL, 0, raw);
    raw[0] += (i % 2 ? 1 : -1) * 0.5;
    st = rs_accel6_add(&c, raw, NULL);
    CHECK(!st.counted);
  }
  CHECK(st.face == RS_FACE_LEVEL && !st.still && rs_accel6_progress(&c, RS_FACE_LEVEL) == 0);
  /* between faces: no face */
  double between[3] = {-SIM_G * 0.7, 0, -SIM_G * 0.7};
  st = rs_accel6_add(&c, between, NULL);
  CHECK(st.face == -1);
  rs_calib cal;
  CHECK(!rs_accel6_fit(&c, &cal));
  CHECK_HAS(cal.reasons.text[0], "6 of the six faces are missing");
  /* five faces, held still, each a few degrees off */
  for (int face = 0; face < 5; face++) {
    for (int i = 0; i < 150; i++) {
      face_reading(&r, face, 4, raw);
      st = rs_accel6_add(&c, raw, NULL);
      CHECK(st.face == face);
    }
    CHECK(st.still && st.progress == 1 && rs_accel6_progress(&c, (rs_face)face) == 1);
  }
  CHECK(!st.complete && !rs_accel6_fit(&c, &cal));
  CHECK_HAS(cal.reasons.text[0], "upside down (0 %)");
  for (int i = 0; i < 150; i++) {
    face_reading(&r, RS_FACE_UPSIDE_DOWN, 3, raw);
    st = rs_accel6_add(&c, raw, (double[3]){0.001, -0.002, 0.0});
  }
  CHECK(st.complete);
  CHECK(rs_accel6_fit(&c, &cal));
  CHECK(cal.kind == RS_CALIB_ACCEL && !strcmp(cal.method, "six-face") && cal.samples == 600);
  for (int a = 0; a < 3; a++) {
    CHECK_NEAR(cal.offset[a], OFF[a], 0.01);
    CHECK_NEAR(cal.matrix[a][a], 1 / GAIN[a], 0.002);
    CHECK(cal.noise_rms[a] < 0.06);
  }
  /* calibrated, each face reads 1 g */
  double cal_f[3];
  face_reading(&r, RS_FACE_NOSE_UP, 0, raw);
  rs_calib_apply(&cal, raw, cal_f);
  CHECK_NEAR(cal_f[0], SIM_G, 0.15);

  /* the exact solve on ideal face means */
  double mu[6][3], o[3], s[3];
  for (int face = 0; face < 6; face++) {
    double f[3] = {0, 0, 0};
    f[face / 2] = face % 2 ? 1 : -1;
    for (int i = 0; i < 3; i++)
      mu[face][i] = GAIN[i] * f[i] + OFF[i] / SIM_G;
  }
  CHECK(rs_accel6_solve((const double(*)[3])mu, 1, o, s));
  for (int a = 0; a < 3; a++) {
    CHECK_NEAR(o[a], OFF[a] / SIM_G, 1e-12);
    CHECK_NEAR(s[a], 1 / GAIN[a], 1e-12);
  }

  /* a wrong unit shows as a scale far from 1 */
  rs_accel6_config cfg;
  rs_accel6_config_default(&cfg);
  cfg.unit = "g"; /* but the readings are in m/s² */
  cfg.still_tolerance = 0.1;
  rs_accel6_init(&c, &cfg);
  for (int face = 0; face < 6; face++)
    for (int i = 0; i < 150; i++) {
      face_reading(&r, face, 0, raw);
      rs_accel6_add(&c, raw, NULL);
    }
  CHECK(!rs_accel6_fit(&c, &cal));
  CHECK_HAS(cal.reasons.text[0], "check the unit of the readings");
  CHECK(strcmp(rs_face_name(RS_FACE_LEVEL), "level (top up)") == 0);
  CHECK_HAS(rs_face_instruction(RS_FACE_NOSE_DOWN), "nose");
}

static void test_gyro(void) {
  test_rng r = {32};
  const double bias[3] = {0.08, -0.03, 0.011};
  rs_gyro_bias g;
  rs_gyro_bias_init(&g, NULL);
  rs_gyro_status st;
  double w[3], f[3] = {0, 0, -SIM_G};
  /* picked up and turned: not counted */
  for (int i = 0; i < 100; i++) {
    for (int a = 0; a < 3; a++)
      w[a] = bias[a] + 0.5 * sin(0.1 * i + a);
    st = rs_gyro_bias_add(&g, w, f);
    CHECK(!st.counted);
  }
  rs_calib cal;
  CHECK(!rs_gyro_bias_fit(&g, &cal));
  CHECK_HAS(cal.reasons.text[0], "do not touch it");
  /* still on the table, but the accelerometer shows a shove: not counted */
  for (int i = 0; i < 40; i++) {
    for (int a = 0; a < 3; a++)
      w[a] = bias[a] + 0.001 * test_normal(&r);
    double shoved[3] = {f[0] + (i % 2 ? 0.5 : -0.5), f[1], f[2]};
    st = rs_gyro_bias_add(&g, w, shoved);
    CHECK(!st.counted);
  }
  for (int i = 0; i < 400; i++) {
    for (int a = 0; a < 3; a++)
      w[a] = bias[a] + 0.001 * test_normal(&r);
    double fa[3] = {f[0] + 0.04 * test_normal(&r), f[1] + 0.04 * test_normal(&r),
                    f[2] + 0.04 * test_normal(&r)};
    st = rs_gyro_bias_add(&g, w, fa);
  }
  CHECK(st.complete && st.progress == 1);
  CHECK(rs_gyro_bias_fit(&g, &cal));
  CHECK(cal.samples == 200 && cal.kind == RS_CALIB_GYRO);
  for (int a = 0; a < 3; a++) {
    CHECK_NEAR(cal.offset[a], bias[a], 0.0005);
    CHECK_NEAR(cal.noise_rms[a], 0.001, 0.0003);
  }
  /* in °/s the default tolerance follows the unit; a 30 °/s offset is noted */
  rs_gyro_config cfg;
  rs_gyro_config_default(&cfg);
  cfg.unit = "dps";
  rs_gyro_bias_init(&g, &cfg);
  for (int i = 0; i < 300; i++) {
    double wd[3] = {30 + 0.05 * test_normal(&r), 0.05 * test_normal(&r), 0};
    rs_gyro_bias_add(&g, wd, NULL);
  }
  CHECK(rs_gyro_bias_fit(&g, &cal));
  CHECK(cal.notes.n == 1);
  CHECK_HAS(cal.notes.text[0], "check the unit");
}

/* offset and scale from rests in random orientations (no faces) */
static void test_accel_poses(void) {
  test_rng r = {77};
  enum { n = 400 };
  static double raw[n][3];
  for (size_t i = 0; i < n; i++) {
    double R[3][3], g_ned[3] = {0, 0, -SIM_G}, f[3];
    sim_random_rot(&r, R);
    sim_transpose_mul(R, g_ned, f);
    for (int a = 0; a < 3; a++)
      raw[i][a] = GAIN[a] * f[a] + OFF[a] + SIM_ACC_NOISE * test_normal(&r);
  }
  double o[3], s[3];
  CHECK(rs_accel_solve_poses((const double(*)[3])raw, n, SIM_G, o, s));
  for (int a = 0; a < 3; a++) {
    CHECK_NEAR(o[a], OFF[a], 0.01);
    CHECK_NEAR(s[a], 1 / GAIN[a], 0.002);
  }
  /* rests with one axis never down: refused */
  for (size_t i = 0; i < n; i++)
    raw[i][0] = fabs(raw[i][0]) * 0.1;
  CHECK(!rs_accel_solve_poses((const double(*)[3])raw, n, SIM_G, o, s));
  CHECK(!rs_accel_solve_poses((const double(*)[3])raw, 3, SIM_G, o, s));
}

int main(void) {
  test_accel();
  test_accel_poses();
  test_gyro();
  printf("imu: all checks passed\n");
  return 0;
}
