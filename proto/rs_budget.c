/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Link budget arithmetic, in integers so the firmware can check a rate
 * change before accepting it. docs/protocol.md has the resulting table.
 */
#include "rs_wire_private.h"

void rs_rates_default(rs_rates *r) {
  r->imu_n = 10;         /* 20 blocks/s from 200 Hz sampling */
  r->imu_k = 4;          /* 5 IMU frames/s */
  r->mag_period_ms = 67; /* ~15 Hz, the HMC5883L's default rate */
  r->mag_k = 3;
  r->range_period_ms = 100;
  r->range_k = 2;
  r->status_period_ds = 10;
}

uint32_t rs_rates_dbytes_per_s(const rs_rates *r, uint16_t imu_period_us) {
  return rs_rates_dbytes_per_s_v(r, imu_period_us, RS_PROTO_V1);
}

/* one stream's tenths of bytes per second: frame bytes every per/scale s */
RS_NOINLINE static uint32_t term(uint32_t frame, uint32_t scale, uint32_t per) {
  return per ? frame * scale / per : 0u;
}

/* Version 2 counts IMU and MAG frames at their largest (every channel at
 * its cap): what the sender never exceeds, whatever the motion. */
uint32_t rs_rates_dbytes_per_s_v(const rs_rates *r, uint16_t imu_period_us, uint8_t version) {
  uint8_t v2 = version == RS_PROTO_V2;
  uint8_t ik = r->imu_k, mk = r->mag_k, rk = r->range_k;
  uint32_t imu = v2 && ik <= RS_IMU_BLOCKS_MAX
                     ? (uint32_t)rs_v2_frame_size_max(RS_MSG_IMU, ik)
                     : RS_FRAME_SIZE(RS_IMU_HEAD_LEN + (uint32_t)ik * RS_IMU_BLOCK_LEN);
  uint32_t mag = v2 && mk <= RS_MAG_SAMPLES_MAX
                     ? (uint32_t)rs_v2_frame_size_max(RS_MSG_MAG, mk)
                     : RS_FRAME_SIZE(RS_MAG_HEAD_LEN + (uint32_t)mk * RS_MAG_SAMPLE_LEN);
  return term(imu, UINT32_C(10000000), (uint32_t)imu_period_us * r->imu_n * ik) +
         term(mag, UINT32_C(10000), (uint32_t)r->mag_period_ms * mk) +
         term(RS_FRAME_SIZE(RS_RANGE_HEAD_LEN + (uint32_t)rk * RS_RANGE_SAMPLE_LEN),
              UINT32_C(10000), (uint32_t)r->range_period_ms * rk) +
         term(RS_FRAME_SIZE(RS_STATUS_LEN), 100u, r->status_period_ds);
}

uint32_t rs_rates_load_pm(const rs_rates *r, uint16_t imu_period_us, uint32_t baud) {
  return rs_rates_load_pm_v(r, imu_period_us, baud, RS_PROTO_V1);
}

uint32_t rs_rates_load_pm_v(const rs_rates *r, uint16_t imu_period_us, uint32_t baud,
                            uint8_t version) {
  if (baud == 0)
    return UINT32_MAX;
  return rs_rates_dbytes_per_s_v(r, imu_period_us, version) * UINT32_C(1000) / baud;
}

uint8_t rs_rates_check(const rs_rates *r, uint16_t imu_period_us, uint32_t baud,
                       uint32_t max_load_pm) {
  return rs_rates_check_v(r, imu_period_us, baud, max_load_pm, RS_PROTO_V1);
}

uint8_t rs_rates_check_v(const rs_rates *r, uint16_t imu_period_us, uint32_t baud,
                         uint32_t max_load_pm, uint8_t version) {
  if (r->imu_k > RS_IMU_BLOCKS_MAX || (r->imu_k && r->imu_n == 0))
    return RS_ACK_BAD_ARGS;
  if (r->mag_period_ms && (r->mag_period_ms < 13 || r->mag_k < 1 || r->mag_k > RS_MAG_SAMPLES_MAX))
    return RS_ACK_BAD_ARGS;
  if (r->range_period_ms &&
      (r->range_period_ms < 60 || r->range_k < 1 || r->range_k > RS_RANGE_SAMPLES_MAX))
    return RS_ACK_BAD_ARGS;
  if (r->status_period_ds == 0)
    return RS_ACK_BAD_ARGS;
  /* imu_n is at most 255, so a block's gyro sum (n * 32768) fits 24 bits */
  if (rs_rates_load_pm_v(r, imu_period_us, baud, version) > max_load_pm)
    return RS_ACK_OVER_BUDGET;
  return RS_ACK_OK;
}
