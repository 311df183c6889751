/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "mag.h"

#include "clock.h"
#include "fw_proto.h"
#include "mpu6050.h"
#include "twi.h"

#define HMC_CRA 0x00u
#define HMC_CRB 0x01u
#define HMC_MODE 0x02u
#define HMC_DATA 0x03u
#define HMC_ID 0x0Au
#define HMC_AVG8 0x60u
#define HMC_BIAS_POS 0x01u
#define HMC_BIAS_NEG 0x02u
#define HMC_SETTLE_MS 150u /* two measurements at 15 Hz, and a margin */
#define HMC_SELFTEST_GAIN 5u
#define HMC_MODE_CONT 0x00u

#define QMC_DATA 0x00u
#define QMC_CTRL1 0x09u
#define QMC_CTRL2 0x0Au
#define QMC_SETRESET 0x0Bu
#define QMC_CHIP_ID 0x0Du
#define QMC_SOFT_RST 0x80u
#define QMC_OSR512 0x00u
#define QMC_MODE_CONT 0x01u

static const uint8_t hmc_data_reg = HMC_DATA;
static const uint8_t qmc_data_reg = QMC_DATA;

static uint8_t probe(uint8_t addr) { return twi_xfer(addr, 0, 0, 0, 0) == TWI_OK; }

/* One measurement: RDY stays set after a read until the next measurement
 * starts, so "new data" is a matter of time: wait two output intervals
 * (the first measurement after a change of CRA/CRB still has the old
 * setting), then read the six data bytes. */
static uint8_t hmc_measure(uint8_t cra, uint8_t crb, int16_t xyz[3]) {
  uint8_t b[6];
  if (twi_write_reg(HMC_ADDR, HMC_CRA, cra) != TWI_OK ||
      twi_write_reg(HMC_ADDR, HMC_CRB, crb) != TWI_OK ||
      twi_write_reg(HMC_ADDR, HMC_MODE, HMC_MODE_CONT) != TWI_OK)
    return 0;
  clock_delay_ms(HMC_SETTLE_MS);
  if (twi_read_regs(HMC_ADDR, HMC_DATA, b, 6) != TWI_OK)
    return 0;
  hmc_parse(b, xyz);
  return 1;
}

/* Datasheet self-test: the offset straps add ~1.1 Ga, read at gain 5, every
 * axis within 243..575. Done with both bias directions and half their
 * difference taken: that is the strap field alone whatever field the rig
 * sits in, and it checks the negative bias too. */
static void hmc_selftest(mag_info *info) {
  int16_t pos[3], neg[3];
  const uint8_t cra = HMC_AVG8 | (4u << 2); /* 8 samples, 15 Hz */
  info->selftest = 3;
  if (!hmc_measure(cra | HMC_BIAS_POS, HMC_SELFTEST_GAIN << 5, pos) ||
      !hmc_measure(cra | HMC_BIAS_NEG, HMC_SELFTEST_GAIN << 5, neg))
    return;
  for (uint8_t a = 0; a < 3; a++)
    info->selftest_xyz[a] = (int16_t)((pos[a] - neg[a]) / 2);
  info->selftest = hmc_selftest_ok(info->selftest_xyz) ? 1 : 2;
}

void mag_plan(mag_info *info, uint8_t period_ms) {
  if (info->chip == RS_MAG_CHIP_QMC5883L) {
    info->gain = QMC_GAIN;
    info->rate = qmc_odr_for_period(period_ms);
  } else {
    info->gain = HMC_GAIN;
    info->rate = hmc_rate_for_period(period_ms);
  }
}

uint8_t mag_configure(const mag_info *info) {
  if (info->chip == RS_MAG_CHIP_QMC5883L) {
    return twi_write_reg(QMC_ADDR, QMC_SETRESET, 0x01) == TWI_OK &&
           twi_write_reg(QMC_ADDR, QMC_CTRL1,
                         (uint8_t)(QMC_OSR512 | (QMC_GAIN << 4) | (info->rate << 2) |
                                   QMC_MODE_CONT)) == TWI_OK;
  }
  return twi_write_reg(HMC_ADDR, HMC_CRA, (uint8_t)(HMC_AVG8 | (info->rate << 2))) == TWI_OK &&
         twi_write_reg(HMC_ADDR, HMC_CRB, HMC_GAIN << 5) == TWI_OK &&
         twi_write_reg(HMC_ADDR, HMC_MODE, HMC_MODE_CONT) == TWI_OK;
}

static uint8_t qmc_detect(void) {
  uint8_t id = 0, ctrl1 = 0xFF;
  if (twi_write_reg(QMC_ADDR, QMC_CTRL2, QMC_SOFT_RST) != TWI_OK)
    return 0;
  clock_delay_ms(20);
  if (twi_read_regs(QMC_ADDR, QMC_CHIP_ID, &id, 1) != TWI_OK ||
      twi_read_regs(QMC_ADDR, QMC_CTRL1, &ctrl1, 1) != TWI_OK)
    return 0;
  return id == 0xFFu && ctrl1 == 0x00u;
}

void mag_boot(mag_info *info, uint8_t mpu, uint8_t period_ms) {
  uint8_t hmc_direct = 0, qmc_direct = 0, tested = 0;
  info->present = 0;
  info->bypass = 0;
  info->other_at_1e = 0;
  info->selftest = 0;
  info->chip = RS_MAG_CHIP_HMC5883L;
  info->gain = info->rate = 0;
  info->id[0] = info->id[1] = info->id[2] = 0;
  /* first with the bypass off, to learn whether the part needs it */
  if (mpu && mpu_bypass(0)) {
    tested = 1;
    hmc_direct = probe(HMC_ADDR);
    qmc_direct = probe(QMC_ADDR);
    mpu_bypass(1);
  }
  uint8_t hmc = probe(HMC_ADDR), qmc = probe(QMC_ADDR);
  if (hmc) {
    twi_read_regs(HMC_ADDR, HMC_ID, info->id, 3);
    if (info->id[0] == 'H' && info->id[1] == '4' && info->id[2] == '3') {
      info->present = 1;
      info->bypass = tested && !hmc_direct;
      hmc_selftest(info);
    } else {
      info->other_at_1e = 1;
    }
  }
  if (!info->present && qmc && qmc_detect()) {
    info->present = 1;
    info->chip = RS_MAG_CHIP_QMC5883L;
    info->bypass = tested && !qmc_direct;
    info->id[0] = 0xFFu;
  }
  if (!info->present)
    return;
  mag_plan(info, period_ms);
  if (!mag_configure(info)) {
    info->present = 0;
    return;
  }
  /* the first streamed sample: a real one, at the working gain (the
   * HMC5883L's last self-test gain is gone by then) */
  clock_delay_ms(HMC_SETTLE_MS);
}

uint8_t mag_start_read(const mag_info *info, uint8_t buf[7]) {
  if (info->chip == RS_MAG_CHIP_QMC5883L)
    return twi_start(QMC_ADDR, &qmc_data_reg, 1, buf, 7); /* data + status */
  return twi_start(HMC_ADDR, &hmc_data_reg, 1, buf, 6);
}

void mag_parse(const mag_info *info, const uint8_t buf[7], int16_t xyz[3], uint8_t *overflow) {
  if (info->chip == RS_MAG_CHIP_QMC5883L) {
    qmc_parse(buf, xyz);
    *overflow = (buf[6] & QMC_STATUS_OVL) != 0;
    return;
  }
  hmc_parse(buf, xyz);
  *overflow = hmc_overflowed(xyz);
}
