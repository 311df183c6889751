/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Raw counts to SI: scale factors, axis mapping, range, the rig clock. */
#include <string.h>

#include "../common/check.h"
#include "rs-convert.h"

#define DEG (3.14159265358979323846 / 180.0)

static void scale_factors(void) {
  CHECK(rs_accel_lsb_per_g(0) == 16384 && rs_accel_lsb_per_g(1) == 8192);
  CHECK(rs_accel_lsb_per_g(2) == 4096 && rs_accel_lsb_per_g(3) == 2048);
  CHECK(rs_accel_lsb_per_g(4) == 0);
  CHECK(rs_gyro_lsb_per_dps(0) == 131 && rs_gyro_lsb_per_dps(1) == 65.5);
  CHECK(rs_gyro_lsb_per_dps(2) == 32.8 && rs_gyro_lsb_per_dps(3) == 16.4);
  CHECK(rs_gyro_lsb_per_dps(9) == 0);
  static const double hmc[8] = {1370, 1090, 820, 660, 440, 390, 330, 230};
  for (unsigned g = 0; g < 8; g++)
    CHECK(rs_mag_lsb_per_gauss(RS_MAG_CHIP_HMC5883L, g) == hmc[g]);
  CHECK(rs_mag_lsb_per_gauss(RS_MAG_CHIP_HMC5883L, 8) == 0);
  CHECK(rs_mag_lsb_per_gauss(RS_MAG_CHIP_QMC5883L, 0) == 12000);
  CHECK(rs_mag_lsb_per_gauss(RS_MAG_CHIP_QMC5883L, 1) == 3000);
  CHECK(rs_mag_lsb_per_gauss(RS_MAG_CHIP_QMC5883L, 2) == 0);
  CHECK(rs_mag_lsb_per_gauss(7, 0) == 0);
  CHECK_NEAR(rs_sound_speed(20.0), 343.42, 1e-9);
  CHECK_NEAR(rs_sound_speed(-10.0), 325.24, 1e-9);
}

/* The mapping is common's; check only that conversion applies it. */
static void axes(void) {
  rs_axes a;
  CHECK(rs_axes_parse("y,x,-z", &a, NULL));
  rs_imu_raw r = {.acc = {16384, 0, 0}, .gyr_sum = {0, 131, 0}, .period_us = 1000, .n = 1};
  rs_imu_sample s;
  rs_convert_imu(&r, &a, &s);
  CHECK_NEAR(s.f[1], RS_G0, 1e-12);
  CHECK_NEAR(s.f[0], 0, 1e-12);
  CHECK_NEAR(s.w[0], DEG, 1e-12);
  rs_mag_raw m = {.xyz = {0, 0, 1090}, .gain = 1};
  rs_mag_sample ms;
  rs_convert_mag(&m, &a, &ms);
  CHECK_NEAR(ms.b[2], -100.0, 1e-9);
}

static void imu(void) {
  rs_axes ax;
  rs_axes_default(&ax);
  rs_imu_raw r = {.acc = {0, 0, 16384},
                  .gyr_sum = {1310, 0, -1310},
                  .period_us = 5000,
                  .n = 10,
                  .accel_fs = 0,
                  .gyro_fs = 0};
  rs_imu_sample s;
  rs_convert_imu(&r, &ax, &s);
  /* chip z up, level: 1 g up on the chip is specific force -g along body z */
  CHECK_NEAR(s.f[0], 0, 1e-12);
  CHECK_NEAR(s.f[1], 0, 1e-12);
  CHECK_NEAR(s.f[2], -RS_G0, 1e-12);
  /* 10 samples of 131 LSB = 1 °/s each */
  CHECK_NEAR(s.w[0], 1 * DEG, 1e-12);
  CHECK_NEAR(s.w[2], 1 * DEG, 1e-12); /* chip -1 °/s about z up = +1 about z down */
  CHECK_NEAR(s.dt, 0.05, 1e-12);
  CHECK_NEAR(s.period, 0.005, 1e-12);
  CHECK_NEAR(s.dtheta[0], 0.05 * DEG, 1e-12);
  CHECK_NEAR(s.dtheta[2], 0.05 * DEG, 1e-12);
  CHECK(s.n == 10 && s.acc_raw[2] == 16384 && s.gyr_sum_raw[2] == -1310);

  r = (rs_imu_raw){.acc = {8192, -4096, 0},
                   .gyr_sum = {0, 2000 * 164, 0},
                   .period_us = 1000,
                   .n = 100,
                   .accel_fs = 2,
                   .gyro_fs = 3,
                   .held = 1};
  rs_convert_imu(&r, &ax, &s);
  CHECK_NEAR(s.f[0], 2 * RS_G0, 1e-12);
  CHECK_NEAR(s.f[1], 1 * RS_G0, 1e-12);
  CHECK_NEAR(s.w[1], -200 * DEG, 1e-9); /* 3280 LSB / 16.4 = 200 °/s, y flipped */
  CHECK(s.held == 1 && s.gyro_fs == 3);

  r.accel_fs = 7; /* unknown code: NAN, not a wrong number */
  rs_convert_imu(&r, &ax, &s);
  CHECK(isnan(s.f[0]) && !isnan(s.w[0]));
}

static void mag(void) {
  rs_axes ax;
  rs_axes_default(&ax);
  rs_mag_raw r = {
      .xyz = {1090, -545, 218}, .gain = 1, .chip = RS_MAG_CHIP_HMC5883L, .period_ms = 67};
  rs_mag_sample s;
  rs_convert_mag(&r, &ax, &s);
  CHECK_NEAR(s.b[0], 100.0, 1e-9);
  CHECK_NEAR(s.b[1], 50.0, 1e-9);
  CHECK_NEAR(s.b[2], -20.0, 1e-9);
  CHECK(!s.overflow && s.raw[1] == -545);
  CHECK_NEAR(s.period, 0.067, 1e-12);
  r.xyz[1] = RS_MAG_OVERFLOW;
  rs_convert_mag(&r, &ax, &s);
  CHECK(s.overflow);
  /* the HMC5883L frame flag alone does not condemn a good sample */
  r.xyz[1] = 5;
  r.frame_overflow = 1;
  rs_convert_mag(&r, &ax, &s);
  CHECK(!s.overflow);
  r = (rs_mag_raw){.xyz = {3000, 0, -6000}, .gain = 1, .chip = RS_MAG_CHIP_QMC5883L};
  rs_convert_mag(&r, &ax, &s);
  CHECK_NEAR(s.b[0], 100.0, 1e-9);
  CHECK_NEAR(s.b[2], 200.0, 1e-9);
  r.frame_overflow = 1;
  rs_convert_mag(&r, &ax, &s);
  CHECK(s.overflow);
}

static void range(void) {
  rs_range_raw r = {
      .echo_us = 5830, .temp_cC = 2000, .period_ms = 100, .flags = RS_RANGE_FLAG_TEMP_MEASURED};
  rs_range_sample s;
  rs_convert_range(&r, &s);
  CHECK_NEAR(s.sound_speed, 343.42, 1e-9);
  CHECK_NEAR(s.distance, 343.42 * 0.00583 / 2, 1e-12);
  CHECK_NEAR(s.echo, 0.00583, 1e-12);
  CHECK(s.temp_measured && !s.no_echo && !s.no_sensor);
  r.temp_cC = -1000;
  rs_convert_range(&r, &s);
  CHECK_NEAR(s.distance, 325.24 * 0.00583 / 2, 1e-12);
  r.echo_us = RS_RANGE_NO_ECHO;
  rs_convert_range(&r, &s);
  CHECK(s.no_echo && !s.no_sensor && isnan(s.distance) && s.echo == 0);
  r.echo_us = RS_RANGE_NO_SENSOR;
  rs_convert_range(&r, &s);
  CHECK(!s.no_echo && s.no_sensor && isnan(s.distance));
}

static void messages(void) {
  rs_axes ax;
  rs_axes_default(&ax);
  rs_msg m;
  memset(&m, 0, sizeof m);
  m.type = RS_MSG_IMU;
  m.seq = 42;
  m.u.imu.period_us = 5000;
  m.u.imu.n = 10;
  m.u.imu.count = 4;
  for (int b = 0; b < 4; b++)
    m.u.imu.block[b].acc[0] = (int16_t)(1000 * b);
  rs_sample out[8];
  CHECK(rs_msg_sample_count(&m) == 4);
  CHECK(rs_convert_msg(&m, 10.0, 10.2, &ax, out, 8) == 4);
  for (int b = 0; b < 4; b++) {
    CHECK(out[b].kind == RS_SAMPLE_IMU && out[b].seq == 42);
    CHECK_NEAR(out[b].t, 10.0 + 0.05 * b, 1e-12);
    CHECK(out[b].host_t == 10.2);
    CHECK_NEAR(out[b].u.imu.f[0], 1000.0 * b / 16384 * RS_G0, 1e-12);
  }
  CHECK(rs_convert_msg(&m, 0, 0, &ax, out, 2) == 2); /* cap respected */

  memset(&m, 0, sizeof m);
  m.type = RS_MSG_RANGE;
  m.u.range.count = 3;
  m.u.range.period_ms = 100;
  CHECK(rs_msg_element_offset_us(&m, 2) == 200000);
  CHECK(rs_convert_msg(&m, 1.0, 1.0, &ax, out, 8) == 3);
  CHECK(out[2].kind == RS_SAMPLE_RANGE && out[2].u.range.no_sensor);
  CHECK_NEAR(out[2].t, 1.2, 1e-12);

  memset(&m, 0, sizeof m);
  m.type = RS_MSG_TEXT;
  m.u.text.len = 5;
  memcpy(m.u.text.text, "hello world", 11); /* only len bytes count */
  CHECK(rs_convert_msg(&m, 0, 0, &ax, out, 8) == 1);
  CHECK(out[0].kind == RS_SAMPLE_TEXT && strcmp(out[0].u.text.text, "hello") == 0);

  memset(&m, 0, sizeof m);
  m.type = RS_MSG_ACK;
  CHECK(rs_msg_sample_count(&m) == 0);
}

static void clock_unwrap(void) {
  rs_clock c;
  rs_clock_init(&c);
  CHECK(rs_clock_now(&c, 77) == 77);
  /* first time maps to the host time */
  CHECK(rs_clock_map(&c, 0xFFFFF000u, 1000000, 0) == 1000000);
  /* across the 32-bit wrap: +8192 µs */
  CHECK(rs_clock_map(&c, 0x00001000u, 5, 0) == 1000000 + 8192);
  /* an older frame (another message type) maps before, without moving the clock */
  CHECK(rs_clock_map(&c, 0x00000000u, 5, 0) == 1000000 + 4096);
  CHECK(rs_clock_now(&c, 0) == 1000000 + 8192);
  /* a long run through several wraps, in 20 ms steps: exact */
  uint32_t raw = 0x00001000u;
  int64_t expect = 1000000 + 8192;
  for (int i = 0; i < 3 * 215000; i++) { /* 3 × 4300 s: three wraps */
    raw += 20000u;
    expect += 20000;
    if (rs_clock_map(&c, raw, 0, 0) != expect)
      CHECK(0);
  }
  /* a restart re-anchors on the host time */
  CHECK(rs_clock_map(&c, 1234, 99000000, 1) == 99000000);
  CHECK(rs_clock_map(&c, 2234, 0, 0) == 99001000);
}

static void names(void) {
  for (unsigned k = 0; k < RS_SAMPLE_KIND_COUNT; k++)
    CHECK(rs_sample_kind_from_name(rs_sample_kind_name(k)) == (int)k);
  for (unsigned k = 1; k <= RS_EVENT_KIND_MAX; k++)
    CHECK(rs_event_kind_from_name(rs_event_kind_name(k)) == (int)k);
  CHECK(strcmp(rs_sample_kind_name(99), "?") == 0);
  CHECK(rs_event_kind_from_name("nope") == -1);
}

int main(void) {
  scale_factors();
  axes();
  imu();
  mag();
  range();
  messages();
  clock_unwrap();
  names();
  return 0;
}
