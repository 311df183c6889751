/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Uplink commands: the ACK for each, the link-budget check of SET_RATES. */
#include <string.h>

#include "cmd.h"
#include "fw-test.h"

static rs_msg cmd_msg(uint8_t id, uint16_t seq) {
  rs_msg m;
  memset(&m, 0, sizeof m);
  m.type = RS_MSG_CMD;
  m.seq = seq;
  m.u.cmd.cmd = id;
  return m;
}

static void test_ping(void) {
  rs_msg c = cmd_msg(RS_CMD_PING, 41), a;
  rs_rates r;
  c.u.cmd.token = 0xCAFEF00Du;
  CHECK_EQ(cmd_handle(&c, 5000, 9600, &a, &r), 0);
  CHECK_EQ(a.type, RS_MSG_ACK);
  CHECK_EQ(a.u.ack.cmd_seq, 41);
  CHECK_EQ(a.u.ack.cmd, RS_CMD_PING);
  CHECK_EQ(a.u.ack.result, RS_ACK_OK);
  CHECK_EQ(a.u.ack.token, 0xCAFEF00Du);
  /* answering in place: the command and the ACK share a message */
  CHECK_EQ(cmd_handle(&c, 5000, 9600, &c, &r), 0);
  CHECK_EQ(c.u.ack.cmd_seq, 41);
  CHECK_EQ(c.u.ack.cmd, RS_CMD_PING);
  CHECK_EQ(c.u.ack.token, 0xCAFEF00Du);
}

static void test_set_rates(void) {
  rs_msg c = cmd_msg(RS_CMD_SET_RATES, 3), a;
  rs_rates got, def;
  rs_rates_default(&def);
  memset(&got, 0, sizeof got);
  c.u.cmd.rates = def;
  CHECK_EQ(cmd_handle(&c, RS_IMU_PERIOD_US_DEFAULT, 9600, &a, &got), CMD_DO_SET_RATES);
  CHECK_EQ(a.u.ack.result, RS_ACK_OK);
  CHECK(memcmp(&got, &def, sizeof got) == 0);

  /* every IMU block in its own frame at 200 Hz: far beyond 960 B/s */
  memset(&got, 0, sizeof got);
  c.u.cmd.rates.imu_n = 1;
  c.u.cmd.rates.imu_k = 1;
  CHECK_EQ(cmd_handle(&c, RS_IMU_PERIOD_US_DEFAULT, 9600, &a, &got), 0);
  CHECK_EQ(a.u.ack.result, RS_ACK_OVER_BUDGET);
  CHECK_EQ(got.imu_n, 0); /* not applied */

  c.u.cmd.rates = def;
  c.u.cmd.rates.range_period_ms = 40; /* below the HC-SR04's 60 ms cycle */
  CHECK_EQ(cmd_handle(&c, RS_IMU_PERIOD_US_DEFAULT, 9600, &a, &got), 0);
  CHECK_EQ(a.u.ack.result, RS_ACK_BAD_ARGS);

  c.u.cmd.rates = def;
  c.u.cmd.rates.status_period_ds = 0;
  CHECK_EQ(cmd_handle(&c, RS_IMU_PERIOD_US_DEFAULT, 9600, &a, &got), 0);
  CHECK_EQ(a.u.ack.result, RS_ACK_BAD_ARGS);

  /* a setting over budget at 9600 that fits at 19200 */
  c.u.cmd.rates = def;
  c.u.cmd.rates.imu_n = 5;
  c.u.cmd.rates.imu_k = 4;
  CHECK_EQ(cmd_handle(&c, RS_IMU_PERIOD_US_DEFAULT, 9600, &a, &got), 0);
  CHECK_EQ(a.u.ack.result, RS_ACK_OVER_BUDGET);
  CHECK_EQ(cmd_handle(&c, RS_IMU_PERIOD_US_DEFAULT, 19200, &a, &got), CMD_DO_SET_RATES);
  CHECK_EQ(a.u.ack.result, RS_ACK_OK);
}

static void test_other(void) {
  rs_msg c = cmd_msg(RS_CMD_RESET_COUNTERS, 9), a;
  rs_rates r;
  CHECK_EQ(cmd_handle(&c, 5000, 9600, &a, &r), CMD_DO_RESET_COUNTERS);
  CHECK_EQ(a.u.ack.result, RS_ACK_OK);
  c = cmd_msg(RS_CMD_IDENTIFY, 10);
  CHECK_EQ(cmd_handle(&c, 5000, 9600, &a, &r), CMD_DO_IDENTIFY);
  CHECK_EQ(a.u.ack.cmd_seq, 10);
  c = cmd_msg(77, 11);
  CHECK_EQ(cmd_handle(&c, 5000, 9600, &a, &r), 0);
  CHECK_EQ(a.u.ack.result, RS_ACK_UNKNOWN);
  CHECK_EQ(a.u.ack.cmd, 77);
  /* every ACK encodes */
  uint8_t wire[RS_FRAME_MAX];
  CHECK(rs_encode(&a, wire, sizeof wire) == RS_FRAME_SIZE(RS_ACK_LEN));
}

int main(void) {
  test_ping();
  test_set_rates();
  test_other();
  return fw_test_done("fw-cmd");
}
