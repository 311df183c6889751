/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * MPU6050 register model (I2C 0x68). Resets asleep (PWR_MGMT_1 0x40);
 * once awake it samples the truth at its internal rate (1 kHz, 8 kHz for
 * the gyro when DLPF_CFG is 0 or 7), adds bias and white noise at the
 * datasheet densities, low-passes (first order at the DLPF bandwidth),
 * and latches a sample into the output registers every SMPLRT_DIV+1
 * internal samples. A burst read from 0x3B sees one consistent sample
 * (the latch is frozen for the length of a read transfer). Values
 * saturate at the selected range; the accelerometer converts at 1 kHz
 * whatever the gyro's rate. The bypass state (INT_PIN_CFG bit 1
 * with USER_CTRL I2C_MST_EN clear) decides whether an auxiliary-bus
 * magnetometer is reachable.
 */
#ifndef SIM_MPU6050_H
#define SIM_MPU6050_H

#include <stdint.h>

#include "sim_i2c.h"
#include "sim_rng.h"
#include "sim_world.h"

#define SIM_MPU_ADDR 0x68
#define SIM_MPU_REG_SMPLRT_DIV 0x19
#define SIM_MPU_REG_CONFIG 0x1A
#define SIM_MPU_REG_GYRO_CONFIG 0x1B
#define SIM_MPU_REG_ACCEL_CONFIG 0x1C
#define SIM_MPU_REG_INT_PIN_CFG 0x37
#define SIM_MPU_REG_INT_ENABLE 0x38
#define SIM_MPU_REG_INT_STATUS 0x3A
#define SIM_MPU_REG_ACCEL_XOUT_H 0x3B
#define SIM_MPU_REG_SIGNAL_PATH_RESET 0x68
#define SIM_MPU_REG_USER_CTRL 0x6A
#define SIM_MPU_REG_PWR_MGMT_1 0x6B
#define SIM_MPU_REG_WHO_AM_I 0x75

typedef struct {
  uint8_t whoami;           /* 0x68; 0x70/0x71 for the MPU-6500/9250 clones */
  double gyro_bias[3];      /* rad/s, chip axes */
  double accel_bias[3];     /* m/s^2, chip axes */
  double gyro_nd;           /* noise density, rad/s/sqrt(Hz) */
  double accel_nd;          /* m/s^2/sqrt(Hz) */
  double die_temp_offset_c; /* die temperature above the air's */
} sim_mpu6050_cfg;

typedef struct {
  sim_mpu6050_cfg cfg;
  const sim_world_cfg *world;
  sim_rng rng;
  sim_i2c_dev dev;
  uint8_t reg[128];
  uint8_t ptr;
  int have_ptr;  /* the first byte written in this transfer is set */
  int reading;   /* inside a read transfer: the latch is frozen */
  double t_last; /* time of the last internal sample */
  uint64_t tick; /* internal samples since wake-up */
  int filt_init;
  double fa[3], fg[3]; /* low-pass state, chip axes, SI */
  uint8_t latch[14];   /* the output registers 0x3B..0x48 */
  int pending_latch;   /* a sample arrived while a read was running */
  uint8_t pend[14];
  uint32_t samples_latched;
} sim_mpu6050;

void sim_mpu6050_cfg_default(sim_mpu6050_cfg *c);
void sim_mpu6050_init(sim_mpu6050 *m, const sim_mpu6050_cfg *cfg, const sim_world_cfg *world,
                      uint64_t seed);
/* power-on / DEVICE_RESET state */
void sim_mpu6050_reset(sim_mpu6050 *m);
/* bring the sampling up to time t */
void sim_mpu6050_advance(sim_mpu6050 *m, double t);
/* the auxiliary bus is joined to the main one */
int sim_mpu6050_bypass(const sim_mpu6050 *m);
/* LSB per g / per rad/s at the configured ranges */
double sim_mpu6050_accel_lsb_per_ms2(const sim_mpu6050 *m);
double sim_mpu6050_gyro_lsb_per_rads(const sim_mpu6050 *m);
/* internal sample rate and output data rate, Hz */
double sim_mpu6050_internal_hz(const sim_mpu6050 *m);
double sim_mpu6050_output_hz(const sim_mpu6050 *m);

#endif
