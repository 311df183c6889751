/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Raw counts to SI units: pure functions, no GLib, no state except what the
 * caller passes. The store keeps raw counts and converts on read with these,
 * so a session can be re-read with another axis mapping.
 */
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "rs-sample.h"
#include "rs_axes.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- scale factors --------------------------------------------------------- */

/* MPU6050 accelerometer: LSB per g for a range code 0..3 (16384, 8192,
 * 4096, 2048); 0 for an unknown code. */
double rs_accel_lsb_per_g(unsigned accel_fs);
/* MPU6050 gyro: LSB per °/s for a range code 0..3 (131, 65.5, 32.8, 16.4);
 * 0 for an unknown code. */
double rs_gyro_lsb_per_dps(unsigned gyro_fs);
/* Magnetometer: LSB per gauss (1 G = 100 µT) of a gain code for a chip.
 * HMC5883L codes 0..7: 1370, 1090, 820, 660, 440, 390, 330, 230.
 * QMC5883L codes 0..1: 12000 (±2 G), 3000 (±8 G). 0 when unknown. */
double rs_mag_lsb_per_gauss(unsigned chip, unsigned gain);
/* Speed of sound in air [m/s] at temp_c [°C]: 331.3 + 0.606 · T. */
double rs_sound_speed(double temp_c);

/* ---- axis mapping ----------------------------------------------------------- */

/* rs_axes comes from common/rs_axes.h: body[i] = sign_i · chip[axis_i],
 * written "x,-y,-z" (RS_AXES_DEFAULT: chip x forward, chip z up). The same
 * mapping applies to the accelerometer, the gyro and the magnetometer,
 * whose chip axes the firmware already aligned (MAG's X, Z, Y registers are
 * reordered to X, Y, Z). */

/* ---- one element, raw to SI ---------------------------------------------- */

/* The raw fields of one IMU block (as stored). */
typedef struct {
  int16_t acc[3];
  int32_t gyr_sum[3];
  uint16_t period_us;
  uint8_t n, accel_fs, gyro_fs, dlpf, held;
} rs_imu_raw;

typedef struct {
  int16_t xyz[3];
  uint8_t period_ms, gain, rate, chip;
  uint8_t frame_overflow; /* the frame's overflow flag */
} rs_mag_raw;

typedef struct {
  uint16_t echo_us;
  uint8_t period_ms;
  int16_t temp_cC;
  uint8_t flags; /* RS_RANGE_FLAG_* */
} rs_range_raw;

/* Each fills *out (the kind-specific part of a sample). Unknown range or
 * gain codes give NAN values (the data is kept raw). */
void rs_convert_imu(const rs_imu_raw *raw, const rs_axes *axes, rs_imu_sample *out);
void rs_convert_mag(const rs_mag_raw *raw, const rs_axes *axes, rs_mag_sample *out);
void rs_convert_range(const rs_range_raw *raw, rs_range_sample *out);

/* ---- whole messages ---------------------------------------------------------- */

/* Elements a message splits into: IMU blocks, MAG or RANGE samples, else 1
 * (STATUS, TEXT), 0 for CMD/ACK (they are not samples). */
size_t rs_msg_sample_count(const rs_msg *m);

/* Rig-time offset [µs] of element i of a message from the message's t_us:
 * i · n · period for IMU, i · period_ms · 1000 for MAG and RANGE. */
int64_t rs_msg_element_offset_us(const rs_msg *m, size_t i);

/* The raw fields of element i of an IMU, MAG or RANGE message. */
void rs_msg_imu_raw(const rs_msg *m, size_t i, rs_imu_raw *out);
void rs_msg_mag_raw(const rs_msg *m, size_t i, rs_mag_raw *out);
void rs_msg_range_raw(const rs_msg *m, size_t i, rs_range_raw *out);

/*
 * Convert a whole message into up to cap samples (rs_msg_sample_count()
 * of them). t0 and host_t are the session times [s] of the message's
 * t_us (for STATUS and TEXT, which carry no rig time, the caller's best
 * estimate) and of its reception. Returns the number written.
 */
size_t rs_convert_msg(const rs_msg *m, double t0, double host_t, const rs_axes *axes,
                      rs_sample *out, size_t cap);

/* ---- rig clock ------------------------------------------------------------------ */

/*
 * Unwraps the rig's 32-bit µs clock (it wraps every 71.6 min) into session
 * time. The first time seen maps to the host time given with it; later
 * ones follow the rig clock (a step back of less than 35 min is a frame
 * older than the last one, not a wrap). After a rig restart (the caller
 * says so) the clock is re-anchored on the host time again.
 */
typedef struct {
  int have;
  uint32_t last_raw; /* newest raw time seen */
  int64_t last_us;   /* its session time */
} rs_clock;

void rs_clock_init(rs_clock *c);
/* Session time [µs] of raw rig time raw_us received at host_us (session
 * µs). restart: the rig restarted just before this frame. */
int64_t rs_clock_map(rs_clock *c, uint32_t raw_us, int64_t host_us, int restart);
/* The newest session time seen (host_us when nothing yet). */
int64_t rs_clock_now(const rs_clock *c, int64_t host_us);

#ifdef __cplusplus
}
#endif
