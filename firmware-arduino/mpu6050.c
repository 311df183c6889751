/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "mpu6050.h"

#include "clock.h"

#define REG_SMPLRT_DIV 0x19u
#define REG_CONFIG 0x1Au
#define REG_GYRO_CONFIG 0x1Bu
#define REG_ACCEL_CONFIG 0x1Cu
#define REG_INT_PIN_CFG 0x37u
#define REG_ACCEL_XOUT_H 0x3Bu
#define REG_TEMP_OUT_H 0x41u
#define REG_USER_CTRL 0x6Au
#define REG_PWR_MGMT_1 0x6Bu
#define REG_WHO_AM_I 0x75u

#define PWR_RESET 0x80u
#define PWR_CLK_PLL_XGYRO 0x01u
#define INT_PIN_BYPASS_EN 0x02u

static const uint8_t burst_reg = REG_ACCEL_XOUT_H;

uint8_t mpu_configure(void) {
  /* SMPLRT_DIV 0: with the DLPF on the output registers update at 1 kHz,
   * so a 200 Hz read on the rig's own clock is never more than 1 ms old
   * and never repeats a sample (the two clocks drift apart) */
  static const uint8_t seq[][2] = {
      {REG_PWR_MGMT_1, PWR_CLK_PLL_XGYRO},
      {REG_SMPLRT_DIV, 0},
      {REG_CONFIG, MPU_DLPF},
      {REG_GYRO_CONFIG, MPU_GYRO_FS << 3},
      {REG_ACCEL_CONFIG, MPU_ACCEL_FS << 3},
  };
  for (uint8_t i = 0; i < sizeof seq / sizeof seq[0]; i++)
    if (twi_write_reg(MPU_ADDR, seq[i][0], seq[i][1]) != TWI_OK)
      return 0;
  return 1;
}

void mpu_boot(mpu_info *info) {
  uint8_t id = 0;
  info->whoami = 0;
  info->kind = MPU_KIND_NONE;
  /* the part needs ~30 ms from power-up: one more try after 50 ms */
  if (twi_read_regs(MPU_ADDR, REG_WHO_AM_I, &id, 1) != TWI_OK) {
    clock_delay_ms(50);
    if (twi_read_regs(MPU_ADDR, REG_WHO_AM_I, &id, 1) != TWI_OK)
      return;
  }
  info->whoami = id; /* what answered, even an unknown part */
  info->kind = mpu_whoami_kind(id);
  if (info->kind == MPU_KIND_NONE)
    return;
  twi_write_reg(MPU_ADDR, REG_PWR_MGMT_1, PWR_RESET);
  clock_delay_ms(100);
  if (!mpu_configure())
    info->kind = MPU_KIND_NONE;
}

uint8_t mpu_bypass(uint8_t on) {
  return twi_write_reg(MPU_ADDR, REG_USER_CTRL, 0) == TWI_OK &&
         twi_write_reg(MPU_ADDR, REG_INT_PIN_CFG, on ? INT_PIN_BYPASS_EN : 0) == TWI_OK;
}

uint8_t mpu_start_read(uint8_t buf[MPU_BURST_LEN]) {
  return twi_start(MPU_ADDR, &burst_reg, 1, buf, MPU_BURST_LEN);
}

uint8_t mpu_read_temp(int16_t *temp_cC) {
  uint8_t b[2];
  if (twi_read_regs(MPU_ADDR, REG_TEMP_OUT_H, b, 2) != TWI_OK)
    return 0;
  *temp_cC = mpu_temp_cC((int16_t)(uint16_t)((b[0] << 8) | b[1]));
  return 1;
}
