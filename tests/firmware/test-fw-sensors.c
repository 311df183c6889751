/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Sensor byte layouts and figures (datasheets), MAG/RANGE batching, TEXT
 * formatting and the main loop's time arithmetic. */
#include <string.h>

#include "batch.h"
#include "fw-test.h"
#include "sched.h"
#include "sensor_math.h"
#include "textbuf.h"

static void test_mpu(void) {
  CHECK_EQ(mpu_whoami_kind(0x68), MPU_KIND_GENUINE);
  CHECK_EQ(mpu_whoami_kind(0x70), MPU_KIND_CLONE);
  CHECK_EQ(mpu_whoami_kind(0x71), MPU_KIND_CLONE);
  CHECK_EQ(mpu_whoami_kind(0x00), MPU_KIND_NONE);
  CHECK_EQ(mpu_whoami_kind(0x98), MPU_KIND_NONE);
  /* 36.53 degC + raw / 340 */
  CHECK_EQ(mpu_temp_cC(0), 3653);
  CHECK_EQ(mpu_temp_cC(-521), 3500);
  CHECK_EQ(mpu_temp_cC(-5620), 2000);
  CHECK_EQ(mpu_temp_cC(340), 3753);
  CHECK_EQ(mpu_temp_cC(-32768), 3653 - 9638);
  const uint8_t b[14] = {0x12, 0x34, 0xFF, 0xFE, 0x80, 0x00, 0xEE,
                         0x0C, 0x7F, 0xFF, 0x00, 0x01, 0xFF, 0x00};
  int16_t raw[7];
  mpu_parse_burst(b, raw);
  CHECK_EQ(raw[0], 0x1234);
  CHECK_EQ(raw[1], -2);
  CHECK_EQ(raw[2], -32768);
  CHECK_EQ(raw[3], (int16_t)0xEE0C);
  CHECK_EQ(raw[4], 32767);
  CHECK_EQ(raw[5], 1);
  CHECK_EQ(raw[6], -256);
}

static void test_hmc(void) {
  /* registers X, Z, Y, big-endian */
  const uint8_t b[6] = {0x01, 0xC4, 0xF0, 0x00, 0x01, 0xA5};
  int16_t xyz[3];
  hmc_parse(b, xyz);
  CHECK_EQ(xyz[0], 452);
  CHECK_EQ(xyz[1], 421);
  CHECK_EQ(xyz[2], -4096); /* the overflow value, on Z */
  CHECK(hmc_overflowed(xyz));
  xyz[2] = -4095;
  CHECK(!hmc_overflowed(xyz));
  int16_t ok[3] = {243, 575, 400}, low[3] = {242, 400, 400}, high[3] = {400, 400, 576};
  CHECK(hmc_selftest_ok(ok));
  CHECK(!hmc_selftest_ok(low));
  CHECK(!hmc_selftest_ok(high));
  /* the chip measures at least twice per read */
  CHECK_EQ(hmc_rate_for_period(67), 5);  /* read at 15 Hz: measure at 30 Hz */
  CHECK_EQ(hmc_rate_for_period(66), 6);  /* 30 Hz would be 1.98 per read */
  CHECK_EQ(hmc_rate_for_period(33), 6);  /* 75 Hz */
  CHECK_EQ(hmc_rate_for_period(13), 6);  /* 75 Hz, the fastest */
  CHECK_EQ(hmc_rate_for_period(134), 4); /* 7.5 Hz reads: 15 Hz */
  CHECK_EQ(hmc_rate_for_period(100), 5);
  CHECK_EQ(hmc_rate_for_period(255), 4); /* ~4 Hz reads: 15 Hz */
  const uint8_t q[6] = {0x10, 0x00, 0xFF, 0xFF, 0x00, 0x80};
  qmc_parse(q, xyz);
  CHECK_EQ(xyz[0], 16);
  CHECK_EQ(xyz[1], -1);
  CHECK_EQ(xyz[2], -32768);
  CHECK_EQ(qmc_odr_for_period(67), 1);
  CHECK_EQ(qmc_odr_for_period(200), 0);
  CHECK_EQ(qmc_odr_for_period(100), 1);
  CHECK_EQ(qmc_odr_for_period(25), 2);
  CHECK_EQ(qmc_odr_for_period(13), 3);
}

static void test_sonar_field(void) {
  CHECK_EQ(sonar_echo_field(0, 0, 0, 38000), RS_RANGE_NO_SENSOR);
  CHECK_EQ(sonar_echo_field(1, 0, 0, 38000), RS_RANGE_NO_ECHO);
  CHECK_EQ(sonar_echo_field(1, 1, 38000, 38000), RS_RANGE_NO_ECHO);
  CHECK_EQ(sonar_echo_field(1, 1, 37999, 38000), RS_RANGE_NO_ECHO); /* the no-target pulse */
  CHECK_EQ(sonar_echo_field(1, 1, 37500, 38000), RS_RANGE_NO_ECHO);
  CHECK_EQ(sonar_echo_field(1, 1, 37499, 38000), 37499);
  CHECK_EQ(sonar_echo_field(1, 1, 5800, 38000), 5800);
  CHECK_EQ(sonar_echo_field(1, 1, 0, 38000), 1); /* never "no sensor" */
}

static void test_capture_time(void) {
  /* an edge 2 ticks before wrap 7, read 16 ticks after the wrap */
  uint32_t want = (6ul << 16) | 0xFFFEu;
  CHECK_EQ(timer_capture_ticks(7, 0, 0x0010, 0xFFFE), want); /* the overflow ISR ran first */
  CHECK_EQ(timer_capture_ticks(6, 1, 0x0010, 0xFFFE), want); /* the wrap still flagged */
  CHECK_EQ(timer_capture_ticks(6, 0, 0xFFFF, 0xFFFE), want); /* read before the wrap */
  CHECK_EQ(timer_capture_ticks(6, 1, 0xFFFF, 0xFFFE), want); /* flagged after the read */
  /* an edge just after the wrap, the wrap flagged or counted */
  CHECK_EQ(timer_capture_ticks(6, 1, 0x0040, 0x0003), (7ul << 16) | 3u);
  CHECK_EQ(timer_capture_ticks(7, 0, 0x0040, 0x0003), (7ul << 16) | 3u);
  /* no wrap near: the capture's own time */
  CHECK_EQ(timer_capture_ticks(3, 0, 0x5000, 0x4F00), (3ul << 16) | 0x4F00u);
  /* the width of an echo across a wrap */
  uint32_t rise = timer_capture_ticks(7, 0, 0x0010, 0xFFFE);
  uint32_t fall = timer_capture_ticks(7, 0, 0x36C0, 0x36B0);
  CHECK_EQ(fall - rise, 0x36B2u);
}

static void test_batches(void) {
  mag_batch mb;
  int16_t s[3] = {1, 2, 3}, o[3] = {5, RS_MAG_OVERFLOW, 6};
  mag_batch_init(&mb, 67, 3, RS_MAG_CHIP_HMC5883L, 1, 4);
  CHECK_EQ(mag_batch_add(&mb, 1000, s), 0);
  CHECK_EQ(mag_batch_add(&mb, 68000, o), 0);
  CHECK_EQ(mag_batch_add(&mb, 135000, s), 1);
  CHECK_EQ(mb.m.t_us, 1000);
  CHECK_EQ(mb.m.overflow, 0); /* the caller flags it (the part knows) */
  CHECK_EQ(mb.m.xyz[1][1], RS_MAG_OVERFLOW);
  rs_msg m;
  m.type = RS_MSG_MAG;
  m.u.mag = mb.m;
  uint8_t wire[RS_FRAME_MAX];
  CHECK(rs_encode(&m, wire, sizeof wire) == RS_FRAME_SIZE(RS_MAG_HEAD_LEN + 3 * RS_MAG_SAMPLE_LEN));
  mb.m.overflow = 1;
  mag_batch_clear(&mb);
  CHECK_EQ(mb.m.count, 0);
  CHECK_EQ(mb.m.overflow, 0);
  CHECK_EQ(mag_batch_add(&mb, 5, s), 0);
  CHECK_EQ(mb.m.t_us, 5); /* a new frame starts at its first sample */

  range_batch rb;
  range_batch_init(&rb, 100, 2);
  CHECK_EQ(range_batch_add(&rb, 7, 5800, 2512, 1), 0);
  CHECK_EQ(range_batch_add(&rb, 100007, RS_RANGE_NO_ECHO, 2513, 1), 1);
  CHECK_EQ(rb.r.t_us, 7);
  CHECK_EQ(rb.r.temp_cC, 2513);
  CHECK_EQ(rb.r.flags, RS_RANGE_FLAG_TEMP_MEASURED);
  CHECK_EQ(rb.r.echo_us[1], RS_RANGE_NO_ECHO);
  range_batch_clear(&rb);
  CHECK_EQ(range_batch_add(&rb, 9, 0, 2000, 0), 0);
  CHECK_EQ(rb.r.flags, 0);
}

static void test_text(void) {
  rs_msg m;
  text_start(&m, RS_TEXT_WARN);
  text_str(&m, FW_STR("id "));
  text_hex8(&m, 0x7A);
  text_char(&m, ' ');
  text_dec(&m, -32768);
  text_char(&m, ' ');
  text_dec(&m, 0);
  text_char(&m, ' ');
  text_dec(&m, 19200);
  CHECK_EQ(m.u.text.level, RS_TEXT_WARN);
  CHECK_EQ(m.u.text.len, strlen("id 0x7a -32768 0 19200"));
  CHECK(memcmp(m.u.text.text, "id 0x7a -32768 0 19200", m.u.text.len) == 0);
  for (int i = 0; i < 30; i++)
    text_str(&m, FW_STR("abc"));
  CHECK_EQ(m.u.text.len, RS_TEXT_MAX); /* truncated, never overrun */
}

static void test_time(void) {
  CHECK(time_reached(100, 100));
  CHECK(!time_reached(99, 100));
  CHECK(time_reached(5, 0xFFFFFFF0u)); /* across the wrap */
  CHECK(!time_reached(0xFFFFFFF0u, 5));
  CHECK_EQ(time_earlier(0xFFFFFF00u, 10, 0xFFFFFFF0u), 0xFFFFFFF0u);
  uint32_t next = 1000, t = 0;
  CHECK_EQ(periodic_due(&next, 500, 999, &t), DUE_NOT);
  CHECK_EQ(periodic_due(&next, 500, 1200, &t), DUE_ON_TIME);
  CHECK_EQ(t, 1000); /* the grid time, not when it ran */
  CHECK_EQ(next, 1500);
  CHECK_EQ(periodic_due(&next, 500, 2600, &t), DUE_LATE);
  CHECK_EQ(t, 2600);
  CHECK_EQ(next, 3100);

  load_meter l;
  uint16_t max;
  load_init(&l, 0);
  load_pass(&l, 100, 300);
  load_pass(&l, 1000, 1600);
  CHECK_EQ(load_take(&l, 8000, &max), 100); /* 800 of 8000 us */
  CHECK_EQ(max, 600);
  load_pass(&l, 9000, 9000);
  CHECK_EQ(load_take(&l, 2008000, &max), 0);
  CHECK_EQ(max, 0);
  load_pass(&l, 2008000, 2008000 + 25000000u); /* longer than the period */
  CHECK_EQ(load_take(&l, 2008000 + 20000000u, &max), 1000);
  CHECK_EQ(max, 0xFFFF);
}

int main(void) {
  test_mpu();
  test_hmc();
  test_sonar_field();
  test_capture_time();
  test_batches();
  test_text();
  test_time();
  return fw_test_done("fw-sensors");
}
