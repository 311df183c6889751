/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The HMC5883L and QMC5883L register models against their datasheets. */
#include <string.h>

#include "sim-test.h"
#include "sim_hmc5883l.h"
#include "sim_qmc5883l.h"

#define H SIM_HMC_ADDR

static sim_world_cfg world;
static sim_hmc5883l hmc;
static sim_i2c_bus bus;

static void setup(double noise) {
  sim_mag_cfg c = {.noise_ut = noise};
  sim_i2c_init(&bus);
  sim_hmc5883l_init(&hmc, &c, &world, 3);
  sim_i2c_attach(&bus, &hmc.dev);
}

/* the field the chip sees, chip axes, gauss */
static void chip_field(double t, double g[3]) {
  sim_truth tr;
  sim_world_truth(&world, t, &tr);
  double c[3];
  sim_body_to_chip(tr.mag_meas, c);
  for (int i = 0; i < 3; i++)
    g[i] = c[i] / 100.0;
}

static void read_xyz(double t, int16_t xyz[3]) {
  uint8_t b[6];
  CHECK(i2c_rd(&bus, t, H, 0x03, b, 6));
  xyz[0] = be16(b);     /* X */
  xyz[2] = be16(b + 2); /* Z comes second */
  xyz[1] = be16(b + 4); /* then Y */
}

static void test_identity_and_defaults(void) {
  setup(0);
  uint8_t v[13];
  CHECK(i2c_rd(&bus, 0, H, 0x00, v, 13));
  CHECK_EQ_INT(v[0], 0x10);
  CHECK_EQ_INT(v[1], 0x20);
  CHECK_EQ_INT(v[2], 0x01);
  CHECK(i2c_rd(&bus, 0, H, 0x0A, v + 10, 3));
  CHECK(memcmp(v + 10, "H43", 3) == 0);
  /* the pointer runs 3..8 and then back to 3 */
  uint8_t w[8];
  CHECK(i2c_rd(&bus, 0, H, 0x03, w, 8));
  CHECK_EQ_INT(hmc.ptr, 0x05);
  /* and from 12 back to 0 */
  CHECK(i2c_rd(&bus, 0, H, 0x0C, w, 2));
  CHECK_EQ_INT(w[0], '3');
  CHECK_EQ_INT(w[1], 0x10);
}

static void test_continuous_and_order(void) {
  setup(0);
  CHECK(i2c_wr1(&bus, 0, H, 0x00, 0x10)); /* 1 average, 15 Hz, normal */
  CHECK(i2c_wr1(&bus, 0, H, 0x01, 0x20)); /* gain 1: 1090 LSB/Ga (unchanged) */
  CHECK(i2c_wr1(&bus, 0, H, 0x02, 0x00)); /* continuous */
  uint8_t st;
  CHECK(i2c_rd(&bus, 0.003, H, 0x09, &st, 1));
  CHECK_EQ_INT(st & 1, 0); /* first result after ~6 ms */
  CHECK(i2c_rd(&bus, 0.007, H, 0x09, &st, 1));
  CHECK_EQ_INT(st & 1, 1);
  int16_t xyz[3];
  read_xyz(0.007, xyz);
  double g[3];
  chip_field(0.006, g);
  for (int i = 0; i < 3; i++)
    CHECK_NEAR(xyz[i], g[i] * 1090, 0.5001);
  CHECK(i2c_rd(&bus, 0.007, H, 0x09, &st, 1));
  CHECK_EQ_INT(st & 1, 0); /* all six read: RDY clear */
  /* 15 Hz: about 15 measurements a second */
  uint32_t m0 = hmc.measurements;
  sim_hmc5883l_advance(&hmc, 1.006);
  CHECK_EQ_INT(hmc.measurements - m0, 15);
  /* chip z up at level: the downward field component reads negative */
  CHECK(xyz[2] < 0);
}

static void test_gain_change_and_overflow(void) {
  setup(0);
  CHECK(i2c_wr1(&bus, 0, H, 0x02, 0x00));
  double t = 0.007;
  int16_t xyz[3];
  read_xyz(t, xyz);
  int16_t x_g1 = xyz[0];
  /* new gain 5 (390 LSB/Ga): the next measurement still uses gain 1, the
   * second one the new gain */
  CHECK(i2c_wr1(&bus, t, H, 0x01, 0xA0));
  double p = 1 / 15.0;
  read_xyz(0.006 + p + 0.001, xyz);
  CHECK_NEAR(xyz[0], x_g1, 1);
  read_xyz(0.006 + 2 * p + 0.001, xyz);
  double g[3];
  chip_field(0.006 + 2 * p, g);
  CHECK_NEAR(xyz[0], g[0] * 390, 0.5001);
  /* a field beyond the range reads -4096 on that axis */
  world.field_ut = 300;                   /* 3 Ga */
  CHECK(i2c_wr1(&bus, t, H, 0x01, 0x00)); /* gain 0: +-0.88 Ga */
  read_xyz(0.006 + 5 * p + 0.001, xyz);
  CHECK_EQ_INT(xyz[2], -4096);
  CHECK(hmc.overflows > 0);
  world.field_ut = 48;
}

static void test_lock(void) {
  setup(0);
  world.scenario = SIM_SCN_YAW_SWEEP;
  world.settle_s = 0;
  CHECK(i2c_wr1(&bus, 0, H, 0x00, 0x14)); /* 30 Hz */
  CHECK(i2c_wr1(&bus, 0, H, 0x02, 0x00));
  uint8_t a[2], b[4], st;
  CHECK(i2c_rd(&bus, 0.5, H, 0x03, a, 2)); /* X only: locked */
  CHECK(i2c_rd(&bus, 0.5, H, 0x09, &st, 1));
  CHECK_EQ_INT(st & 2, 2);
  uint32_t l0 = hmc.latched;
  sim_hmc5883l_advance(&hmc, 0.8); /* ~9 measurements, none latched */
  CHECK_EQ_INT(hmc.latched, l0);
  CHECK(i2c_rd(&bus, 0.8, H, 0x05, b, 4)); /* the rest: unlocked */
  CHECK(i2c_rd(&bus, 0.8, H, 0x09, &st, 1));
  CHECK_EQ_INT(st & 2, 0);
  sim_hmc5883l_advance(&hmc, 0.9);
  CHECK(hmc.latched > l0);
  world.scenario = SIM_SCN_STATIC;
}

static void test_self_test(void) {
  /* the datasheet's procedure: CRA 0x71, CRB 0xA0, continuous, read. The
   * chip subtracts the ambient field itself: a strong one changes nothing */
  world.field_ut = 65;
  world.roll0 = 0.7;
  setup(0);
  CHECK(i2c_wr1(&bus, 0, H, 0x00, 0x71));
  CHECK(i2c_wr1(&bus, 0, H, 0x01, 0xA0));
  CHECK(i2c_wr1(&bus, 0, H, 0x02, 0x00));
  int16_t xyz[3];
  /* the first two measurements may still use the old gain */
  read_xyz(0.2, xyz);
  CHECK_EQ_INT(xyz[0], 452);
  CHECK_EQ_INT(xyz[1], 452);
  CHECK_EQ_INT(xyz[2], 421);
  CHECK(i2c_wr1(&bus, 0.2, H, 0x00, 0x72)); /* negative bias */
  read_xyz(0.4, xyz);
  CHECK_EQ_INT(xyz[0], -452);
  CHECK_EQ_INT(xyz[2], -421);
  /* back to normal: the ambient field again */
  CHECK(i2c_wr1(&bus, 0.4, H, 0x00, 0x70));
  read_xyz(0.8, xyz);
  double g[3];
  chip_field(0.8, g);
  CHECK_NEAR(xyz[0], g[0] * 390, 0.5001);
  world.field_ut = 48;
  world.roll0 = 0;
}

static void test_single_and_noise(void) {
  setup(0.2);
  CHECK(i2c_wr1(&bus, 0, H, 0x02, 0x01)); /* single */
  sim_hmc5883l_advance(&hmc, 1.0);
  CHECK_EQ_INT(hmc.measurements, 1);        /* one, then idle */
  CHECK(i2c_wr1(&bus, 1.0, H, 0x02, 0x03)); /* idle */
  sim_hmc5883l_advance(&hmc, 2.0);
  CHECK_EQ_INT(hmc.measurements, 1);
  /* noise: 2 mG rms per axis at 1 average, 8 averages divide by sqrt(8) */
  CHECK(i2c_wr1(&bus, 2.0, H, 0x00, 0x14)); /* 1 avg, 30 Hz */
  CHECK(i2c_wr1(&bus, 2.0, H, 0x01, 0x00)); /* 1370 LSB/Ga */
  CHECK(i2c_wr1(&bus, 2.0, H, 0x02, 0x00));
  double s = 0, s2 = 0;
  int n = 600;
  int16_t xyz[3];
  for (int i = 0; i < n; i++) {
    read_xyz(2.2 + i / 30.0, xyz);
    s += xyz[1];
    s2 += (double)xyz[1] * xyz[1];
  }
  double mean = s / n, rms = sqrt(s2 / n - mean * mean);
  CHECK_NEAR(rms, 0.002 * 1370, 0.6); /* 2.74 LSB, quantisation adds a little */
}

static void test_qmc(void) {
  static sim_qmc5883l q;
  sim_mag_cfg c = {.noise_ut = 0};
  sim_i2c_init(&bus);
  sim_qmc5883l_init(&q, &c, &world, 4);
  sim_i2c_attach(&bus, &q.dev);
  uint8_t v;
  CHECK(!sim_i2c_start(&bus, 0, H << 1)); /* nothing at 0x1E */
  sim_i2c_stop(&bus, 0);
  CHECK(i2c_wr1(&bus, 0, SIM_QMC_ADDR, 0x0A, 0x80)); /* soft reset */
  CHECK(i2c_rd(&bus, 0.02, SIM_QMC_ADDR, 0x0D, &v, 1));
  CHECK_EQ_INT(v, 0xFF);
  CHECK(i2c_rd(&bus, 0.02, SIM_QMC_ADDR, 0x09, &v, 1));
  CHECK_EQ_INT(v, 0x00);
  CHECK(i2c_wr1(&bus, 0.02, SIM_QMC_ADDR, 0x0B, 0x01));
  CHECK(i2c_wr1(&bus, 0.02, SIM_QMC_ADDR, 0x09, 0x1D)); /* 8 G, 200 Hz, continuous */
  uint8_t st;
  CHECK(i2c_rd(&bus, 0.1, SIM_QMC_ADDR, 0x06, &st, 1));
  CHECK_EQ_INT(st & 1, 1);
  uint8_t b[6];
  CHECK(i2c_rd(&bus, 0.1, SIM_QMC_ADDR, 0x00, b, 6));
  double g[3];
  chip_field(0.1, g);
  CHECK_NEAR(le16(b), g[0] * 3000, 30); /* the last sample, within 5 ms */
  CHECK_NEAR(le16(b + 4), g[2] * 3000, 30);
  CHECK(i2c_rd(&bus, 0.1, SIM_QMC_ADDR, 0x06, &st, 1));
  CHECK_EQ_INT(st & 1, 0); /* DRDY cleared by reading the data */
}

int main(void) {
  sim_world_cfg_default(&world);
  test_identity_and_defaults();
  test_continuous_and_order();
  test_gain_change_and_overflow();
  test_lock();
  test_self_test();
  test_single_and_noise();
  test_qmc();
  return sim_test_done("test-sim-mag");
}
