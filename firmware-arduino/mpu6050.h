/* SPDX-License-Identifier: GPL-3.0-or-later */
/* MPU6050 at 0x68 (and its 0x70/0x71 clones): set-up and the burst read. */
#ifndef MPU6050_H
#define MPU6050_H

#include <stdint.h>

#include "sensor_math.h"
#include "twi.h"

/* the rig's settings: +-4 g, +-500 deg/s, DLPF 44 Hz (below the 100 Hz
 * Nyquist limit of 200 Hz sampling) */
#define MPU_ACCEL_FS 1u /* RS_ACCEL_FS_4G */
#define MPU_GYRO_FS 1u  /* RS_GYRO_FS_500 */
#define MPU_DLPF 3u

typedef struct {
  uint8_t whoami; /* 0 when nothing answered */
  uint8_t kind;   /* mpu_kind */
} mpu_info;

/* Boot: WHO_AM_I, reset (100 ms), wake on the gyro PLL, ranges, filter,
 * rate. Blocks ~110 ms. */
void mpu_boot(mpu_info *info);

/* The register set-up again without the reset, after a bus recovery (the
 * part may have lost power). Blocks < 1 ms. 1 on success. */
uint8_t mpu_configure(void);

/* Bypass on the MPU's auxiliary I2C: on = the bus beyond it (a GY-87's
 * HMC5883L) joins the main bus. Master mode off either way. */
uint8_t mpu_bypass(uint8_t on);

/* One blocking read of the die temperature (boot), in 0.01 degC; 1 on
 * success. */
uint8_t mpu_read_temp(int16_t *temp_cC);

/* Start the 14-byte burst from 0x3B into buf (twi_poll tells when it ends). */
uint8_t mpu_start_read(uint8_t buf[MPU_BURST_LEN]);

#endif
