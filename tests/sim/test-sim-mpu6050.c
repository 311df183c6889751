/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The MPU6050 register model against the datasheet. */
#include <string.h>

#include "sim-test.h"
#include "sim_mpu6050.h"

#define A SIM_MPU_ADDR

static sim_world_cfg world;
static sim_mpu6050 mpu;
static sim_i2c_bus bus;

static void setup(const sim_mpu6050_cfg *c) {
  sim_i2c_init(&bus);
  sim_mpu6050_init(&mpu, c, &world, 7);
  sim_i2c_attach(&bus, &mpu.dev);
}

static void quiet_cfg(sim_mpu6050_cfg *c) {
  sim_mpu6050_cfg_default(c);
  c->gyro_nd = c->accel_nd = 0;
}

static void read_sample(double t, int16_t v[7]) {
  uint8_t b[14];
  CHECK(i2c_rd(&bus, t, A, 0x3B, b, 14));
  for (int i = 0; i < 7; i++)
    v[i] = be16(b + 2 * i);
}

static void test_reset_and_sleep(void) {
  sim_mpu6050_cfg c;
  quiet_cfg(&c);
  setup(&c);
  uint8_t v;
  CHECK(i2c_rd(&bus, 0, A, 0x75, &v, 1));
  CHECK_EQ_INT(v, 0x68);
  CHECK(i2c_rd(&bus, 0, A, 0x6B, &v, 1));
  CHECK_EQ_INT(v, 0x40); /* resets asleep */
  /* asleep: nothing converted, the data registers stay zero */
  int16_t s[7];
  read_sample(0.5, s);
  for (int i = 0; i < 7; i++)
    CHECK_EQ_INT(s[i], 0);
  CHECK_EQ_INT(mpu.samples_latched, 0);
  /* WHO_AM_I is read-only */
  CHECK(i2c_wr1(&bus, 0.5, A, 0x75, 0x12));
  CHECK(i2c_rd(&bus, 0.5, A, 0x75, &v, 1));
  CHECK_EQ_INT(v, 0x68);
  /* an address nobody has is not acknowledged */
  CHECK(!sim_i2c_start(&bus, 0.5, 0x69 << 1));
  sim_i2c_stop(&bus, 0.5);
}

static void test_scales_and_level(void) {
  sim_mpu6050_cfg c;
  quiet_cfg(&c);
  setup(&c);
  CHECK(i2c_wr1(&bus, 0, A, 0x6B, 0x01)); /* wake, PLL on X gyro */
  CHECK(i2c_wr1(&bus, 0, A, 0x1A, 0x03)); /* DLPF 44/42 Hz */
  int16_t s[7];
  read_sample(0.5, s);
  /* level and still: +1 g on chip z (chip z up), bias added, 16384 LSB/g */
  CHECK_NEAR(s[0], 16384 * 0.025, 1);
  CHECK_NEAR(s[1], 16384 * -0.018, 1);
  CHECK_NEAR(s[2], 16384 * 1.035, 1);
  /* temperature raw = (T - 36.53) * 340 */
  CHECK_NEAR(s[3], (20.0 - 36.53) * 340, 1);
  /* gyro 131 LSB per deg/s */
  CHECK_NEAR(s[4], 131 * 1.3, 1);
  CHECK_NEAR(s[5], 131 * -0.8, 1);
  CHECK_NEAR(s[6], 131 * 0.45, 1);
  /* +-8 g and +-2000 deg/s: 4096 LSB/g, 16.4 LSB per deg/s */
  CHECK(i2c_wr1(&bus, 0.5, A, 0x1C, 2 << 3));
  CHECK(i2c_wr1(&bus, 0.5, A, 0x1B, 3 << 3));
  read_sample(0.6, s);
  CHECK_NEAR(s[2], 4096 * 1.035, 1);
  CHECK_NEAR(s[4], 16.4 * 1.3, 1);
  /* register pointer auto-increment across a burst: GYRO_CONFIG, ACCEL_CONFIG */
  uint8_t two[2];
  CHECK(i2c_rd(&bus, 0.6, A, 0x1B, two, 2));
  CHECK_EQ_INT(two[0], 3 << 3);
  CHECK_EQ_INT(two[1], 2 << 3);
}

static void test_sample_rate(void) {
  sim_mpu6050_cfg c;
  quiet_cfg(&c);
  setup(&c);
  CHECK(i2c_wr1(&bus, 0, A, 0x6B, 0x01));
  CHECK(i2c_wr1(&bus, 0, A, 0x1A, 0x03));
  CHECK(i2c_wr1(&bus, 0, A, 0x19, 4)); /* 1 kHz / 5 = 200 Hz */
  sim_mpu6050_advance(&mpu, 1.0);
  CHECK_NEAR(mpu.samples_latched, 200, 1);
  CHECK_NEAR(sim_mpu6050_output_hz(&mpu), 200, 1e-9);
  /* DLPF 0: the gyro runs at 8 kHz */
  CHECK(i2c_wr1(&bus, 1.0, A, 0x1A, 0x00));
  CHECK(i2c_wr1(&bus, 1.0, A, 0x19, 7));
  uint32_t n0 = mpu.samples_latched;
  sim_mpu6050_advance(&mpu, 2.0);
  CHECK_NEAR(mpu.samples_latched - n0, 1000, 1);
  /* DATA_RDY in INT_STATUS, cleared by reading it */
  uint8_t v;
  CHECK(i2c_rd(&bus, 2.0, A, 0x3A, &v, 1));
  CHECK_EQ_INT(v & 1, 1);
  CHECK(i2c_rd(&bus, 2.0, A, 0x3A, &v, 1));
  CHECK_EQ_INT(v & 1, 0);
  /* back to sleep: no more samples */
  CHECK(i2c_wr1(&bus, 2.0, A, 0x6B, 0x41));
  n0 = mpu.samples_latched;
  sim_mpu6050_advance(&mpu, 3.0);
  CHECK_EQ_INT(mpu.samples_latched, n0);
}

static void test_saturation_and_noise(void) {
  sim_mpu6050_cfg c;
  sim_mpu6050_cfg_default(&c);
  world.scenario = SIM_SCN_YAW_SWEEP;
  world.yaw_rate = 400 * RS_DEG; /* beyond +-250 deg/s */
  world.settle_s = 0;
  setup(&c);
  CHECK(i2c_wr1(&bus, 0, A, 0x6B, 0x01));
  CHECK(i2c_wr1(&bus, 0, A, 0x1A, 0x03));
  int16_t s[7];
  read_sample(5.0, s);
  /* the body yaw rate is about body z (down) = chip -z */
  CHECK_EQ_INT(s[6], -32768);
  /* noise: rms over many samples near the datasheet figure for the DLPF
   * (first order: density * sqrt(pi/2 * bandwidth)) */
  world.scenario = SIM_SCN_STATIC;
  double sum = 0, sum2 = 0;
  int n = 2000;
  for (int i = 0; i < n; i++) {
    read_sample(6.0 + i * 0.01, s);
    sum += s[0];
    sum2 += (double)s[0] * s[0];
  }
  double mean = sum / n, rms = sqrt(sum2 / n - mean * mean);
  double expect = 400e-6 * sqrt(RS_PI / 2 * 44) * 16384;
  CHECK_NEAR(rms, expect, 0.15 * expect);
  CHECK_NEAR(mean, 0.025 * 16384, 4 * expect / sqrt(n));
  world.yaw_rate = 30 * RS_DEG;
}

static void burst(sim_mpu6050 *m, double t0, double t1, uint8_t out[14]) {
  sim_i2c_bus b;
  sim_i2c_init(&b);
  sim_i2c_attach(&b, &m->dev);
  CHECK(sim_i2c_start(&b, t0, A << 1) && sim_i2c_write(&b, t0, 0x3B));
  CHECK(sim_i2c_start(&b, t0, A << 1 | 1));
  for (int i = 0; i < 14; i++)
    out[i] = sim_i2c_read(&b, t0 + (t1 - t0) * i / 13, i < 13);
  sim_i2c_stop(&b, t1);
}

static void test_burst_consistency(void) {
  sim_mpu6050_cfg c;
  quiet_cfg(&c);
  world.scenario = SIM_SCN_YAW_SWEEP;
  world.settle_s = 0;
  static sim_mpu6050 m1, m2, m3;
  sim_mpu6050 *ms[3] = {&m1, &m2, &m3};
  for (int k = 0; k < 3; k++) {
    sim_mpu6050_init(ms[k], &c, &world, 7);
    sim_i2c_bus b;
    sim_i2c_init(&b);
    sim_i2c_attach(&b, &ms[k]->dev);
    CHECK(i2c_wr1(&b, 0, A, 0x6B, 0x01));
    CHECK(i2c_wr1(&b, 0, A, 0x1A, 0x03));
  }
  /* a burst whose bytes are read over 0.2 s (many samples) still returns
   * the sample latched when it began, as the datasheet promises */
  uint8_t slow[14], fast[14], late[14];
  burst(&m1, 3.0, 3.2, slow);
  burst(&m2, 3.0, 3.0, fast);
  burst(&m3, 3.2, 3.2, late);
  CHECK(memcmp(slow, fast, 14) == 0);
  CHECK(be16(late + 12) != be16(fast + 12)); /* the rate did change meanwhile */
  world.scenario = SIM_SCN_STATIC;
}

static void test_bypass_and_reset(void) {
  sim_mpu6050_cfg c;
  quiet_cfg(&c);
  c.whoami = 0x71;
  setup(&c);
  uint8_t v;
  CHECK(i2c_rd(&bus, 0, A, 0x75, &v, 1));
  CHECK_EQ_INT(v, 0x71); /* the MPU-9250 clone's answer */
  CHECK(!sim_mpu6050_bypass(&mpu));
  CHECK(i2c_wr1(&bus, 0, A, 0x37, 0x02));
  CHECK(sim_mpu6050_bypass(&mpu));
  CHECK(i2c_wr1(&bus, 0, A, 0x6A, 0x20)); /* I2C master on: bypass off */
  CHECK(!sim_mpu6050_bypass(&mpu));
  CHECK(i2c_wr1(&bus, 0, A, 0x6A, 0x00));
  CHECK(sim_mpu6050_bypass(&mpu));
  /* DEVICE_RESET: everything back, asleep, bypass off */
  CHECK(i2c_wr1(&bus, 0, A, 0x6B, 0x80));
  CHECK(!sim_mpu6050_bypass(&mpu));
  CHECK(i2c_rd(&bus, 0, A, 0x6B, &v, 1));
  CHECK_EQ_INT(v, 0x40);
}

int main(void) {
  sim_world_cfg_default(&world);
  test_reset_and_sleep();
  test_scales_and_level();
  test_sample_rate();
  test_saturation_and_noise();
  test_burst_consistency();
  test_bypass_and_reset();
  return sim_test_done("test-sim-mpu6050");
}
