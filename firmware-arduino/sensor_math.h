/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The sensors' byte layouts and figures (datasheets), as pure functions so
 * the host tests check them: no AVR registers, no I/O.
 */
#ifndef SENSOR_MATH_H
#define SENSOR_MATH_H

#include <stdint.h>

/* ---- MPU6050 ---------------------------------------------------------- */
#define MPU_ADDR 0x68u
#define MPU_BURST_LEN 14u /* 0x3B..0x48: accel, temperature, gyro */

typedef enum {
  MPU_KIND_NONE = 0,    /* WHO_AM_I is not one we know */
  MPU_KIND_GENUINE = 1, /* 0x68 */
  MPU_KIND_CLONE = 2    /* 0x70 (MPU-6500) or 0x71 (MPU-9250): same map */
} mpu_kind;
mpu_kind mpu_whoami_kind(uint8_t whoami);

/* 14 big-endian bytes to AX AY AZ TEMP GX GY GZ (imu_block order) */
void mpu_parse_burst(const uint8_t b[MPU_BURST_LEN], int16_t raw[7]);

/* die temperature in 0.01 degC: raw / 340 + 36.53 degC, rounded */
int16_t mpu_temp_cC(int16_t raw);

/* ---- HMC5883L --------------------------------------------------------- */
#define HMC_ADDR 0x1Eu
#define HMC_SELFTEST_MIN 243 /* at gain 5, positive bias (datasheet) */
#define HMC_SELFTEST_MAX 575

/* data registers 0x03..0x08 are X, Z, Y (MSB first): out is X, Y, Z */
void hmc_parse(const uint8_t b[6], int16_t xyz[3]);
/* 1 when an axis reads the overflow value -4096 */
uint8_t hmc_overflowed(const int16_t xyz[3]);
/* 1 when every axis is inside the self-test limits */
uint8_t hmc_selftest_ok(const int16_t xyz[3]);
/* CRA rate code (0..6) of the slowest output rate that measures at least
 * twice every period_ms (so each read is a new measurement) */
uint8_t hmc_rate_for_period(uint8_t period_ms);

/* ---- QMC5883L clone ----------------------------------------------------- */
#define QMC_ADDR 0x0Du
#define QMC_STATUS_OVL 0x02u
/* data registers 0x00..0x05 are X, Y, Z, LSB first */
void qmc_parse(const uint8_t b[6], int16_t xyz[3]);
/* CTRL1 ODR code (0..3: 10/50/100/200 Hz), same rule as hmc_rate_for_period */
uint8_t qmc_odr_for_period(uint8_t period_ms);

/* ---- HC-SR04 -------------------------------------------------------------- */
/*
 * The 32-bit Timer1 tick time of an input capture, worked out from a read
 * of the timer made after it in the capture's interrupt: ovf is the
 * overflow count, tov_pending whether an overflow is flagged but not yet
 * counted (read after tcnt), tcnt the timer then, icr the capture. The
 * capture is placed before "now" rather than given the overflow count of
 * its own: the overflow interrupt may have counted a wrap that came after
 * the edge (an edge 1 us before a wrap read as 32.8 ms late). Valid while
 * the interrupt runs within one timer period (32.8 ms) of the edge.
 */
uint32_t timer_capture_ticks(uint32_t ovf, uint8_t tov_pending, uint16_t tcnt, uint16_t icr);

/*
 * The echo field for a measurement. rose/fell: edges seen; width_us: the
 * pulse when both were; timeout_us: the no-echo limit. A pulse that ended
 * within FW_SONAR_NO_ECHO_MARGIN_US of the limit is the sensor's own
 * no-target pulse (38 ms, about as long as the limit): whether its fall is
 * seen before the limit runs out is a matter of the loop's timing.
 */
uint16_t sonar_echo_field(uint8_t rose, uint8_t fell, uint32_t width_us, uint32_t timeout_us);

#endif
