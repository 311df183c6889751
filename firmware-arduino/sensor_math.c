/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "sensor_math.h"

#include "fw_config.h"
#include "fw_proto.h"

mpu_kind mpu_whoami_kind(uint8_t whoami) {
  if (whoami == 0x68u)
    return MPU_KIND_GENUINE;
  if (whoami == 0x70u || whoami == 0x71u)
    return MPU_KIND_CLONE;
  return MPU_KIND_NONE;
}

static int16_t be16(const uint8_t *p) { return (int16_t)(uint16_t)((p[0] << 8) | p[1]); }
static int16_t le16(const uint8_t *p) { return (int16_t)(uint16_t)((p[1] << 8) | p[0]); }

void mpu_parse_burst(const uint8_t b[MPU_BURST_LEN], int16_t raw[7]) {
  for (uint8_t i = 0; i < 7; i++)
    raw[i] = be16(b + 2 * i);
}

int16_t mpu_temp_cC(int16_t raw) {
  /* raw * 100 / 340 = raw * 5 / 17; |raw| <= 32768 keeps this in int32 */
  int32_t x = (int32_t)raw * 5;
  x = x >= 0 ? (x + 8) / 17 : (x - 8) / 17;
  return (int16_t)(x + 3653);
}

void hmc_parse(const uint8_t b[6], int16_t xyz[3]) {
  xyz[0] = be16(b);     /* X */
  xyz[1] = be16(b + 4); /* Y comes last on the wire */
  xyz[2] = be16(b + 2); /* Z */
}

uint8_t hmc_overflowed(const int16_t xyz[3]) {
  for (uint8_t a = 0; a < 3; a++)
    if (xyz[a] == RS_MAG_OVERFLOW)
      return 1;
  return 0;
}

uint8_t hmc_selftest_ok(const int16_t xyz[3]) {
  for (uint8_t a = 0; a < 3; a++)
    if (xyz[a] < HMC_SELFTEST_MIN || xyz[a] > HMC_SELFTEST_MAX)
      return 0;
  return 1;
}

uint8_t hmc_rate_for_period(uint8_t period_ms) {
  /* output intervals of rate codes 0..6 in 0.1 ms: 0.75 .. 75 Hz. The chip
   * runs on its own clock: measuring at least twice per read keeps every
   * read fresh (at the read period itself the two clocks' drift would
   * repeat a sample every few seconds). */
  static const uint16_t interval_100us[7] = {13333, 6667, 3333, 1333, 667, 333, 133};
  for (uint8_t code = 0; code < 7; code++)
    if ((uint32_t)interval_100us[code] * 2u <= (uint32_t)period_ms * 10u)
      return code;
  return 6;
}

void qmc_parse(const uint8_t b[6], int16_t xyz[3]) {
  for (uint8_t a = 0; a < 3; a++)
    xyz[a] = le16(b + 2 * a);
}

uint8_t qmc_odr_for_period(uint8_t period_ms) {
  if (period_ms >= 200)
    return 0; /* 10 Hz */
  if (period_ms >= 40)
    return 1; /* 50 Hz */
  if (period_ms >= 20)
    return 2; /* 100 Hz */
  return 3;   /* 200 Hz */
}

uint32_t timer_capture_ticks(uint32_t ovf, uint8_t tov_pending, uint16_t tcnt, uint16_t icr) {
  /* a flagged wrap belongs to the timer value when that value is small */
  if (tov_pending && tcnt < 0x8000u)
    ovf++;
  uint32_t now = ovf << 16 | tcnt;
  return now - (uint16_t)(tcnt - icr);
}

uint16_t sonar_echo_field(uint8_t rose, uint8_t fell, uint32_t width_us, uint32_t timeout_us) {
  if (!rose)
    return RS_RANGE_NO_SENSOR;
  if (!fell || width_us + FW_SONAR_NO_ECHO_MARGIN_US >= timeout_us || width_us >= RS_RANGE_NO_ECHO)
    return RS_RANGE_NO_ECHO;
  return width_us ? (uint16_t)width_us : 1u; /* 0 means "no sensor" */
}
