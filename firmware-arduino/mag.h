/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The magnetometer: an HMC5883L at 0x1E, wired directly or behind the
 * MPU6050's bypass (GY-87), or a QMC5883L clone at 0x0D (GY-271 boards)
 * read with its own register map instead of as garbage.
 */
#ifndef MAG_H
#define MAG_H

#include <stdint.h>

#include "sensor_math.h"

/* the HMC5883L's working gain: +-1.3 Ga, 1090 LSB/G (Earth's field is
 * 0.25..0.65 G); the QMC5883L's: +-2 G */
#define HMC_GAIN 1u
#define QMC_GAIN 0u

typedef struct {
  uint8_t present;         /* 1: a magnetometer is streaming */
  uint8_t chip;            /* rs_mag_chip */
  uint8_t bypass;          /* answered only with the MPU6050 bypass on */
  uint8_t id[3];           /* HMC ID registers, or QMC chip id in id[0] */
  uint8_t other_at_1e;     /* something at 0x1E that is not an HMC5883L */
  uint8_t selftest;        /* 0 not run, 1 passed, 2 failed, 3 no data */
  int16_t selftest_xyz[3]; /* strap field: (positive - negative bias) / 2 */
  uint8_t gain, rate;      /* codes as in rs_mag */
} mag_info;

/* Boot: find the part (mpu: an MPU6050 is there, try its bypass), run the
 * HMC5883L self-test, start continuous measurement for period_ms. Blocks
 * up to ~500 ms. */
void mag_boot(mag_info *info, uint8_t mpu, uint8_t period_ms);

/* Choose gain and output rate for a sampling period (no I/O). */
void mag_plan(mag_info *info, uint8_t period_ms);

/* Write the chosen set-up (boot, a new rate, or again after a bus
 * recovery). Blocks < 1 ms. 1 on success. */
uint8_t mag_configure(const mag_info *info);

/* Start reading one sample into buf (7 bytes). */
uint8_t mag_start_read(const mag_info *info, uint8_t buf[7]);

/* The sample in chip axes X, Y, Z; *overflow: the part flagged one. */
void mag_parse(const mag_info *info, const uint8_t buf[7], int16_t xyz[3], uint8_t *overflow);

#endif
