/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Link budget arithmetic, in integers so the firmware can check a rate
 * change before accepting it. docs/protocol.md has the resulting table.
 */
#include "rs_wire.h"

void rs_rates_default(rs_rates *r) {
  r->imu_n = 10;          /* 20 blocks/s from 200 Hz sampling */
  r->imu_k = 4;           /* 5 IMU frames/s */
  r->mag_period_ms = 67;  /* ~15 Hz, the HMC5883L's default rate */
  r->mag_k = 3;
  r->range_period_ms = 100;
  r->range_k = 2;
  r->status_period_ds = 10;
}

uint32_t rs_rates_dbytes_per_s(const rs_rates *r, uint16_t imu_period_us) {
  uint32_t db = 0;
  if (r->imu_k && r->imu_n && imu_period_us) {
    uint32_t frame = RS_FRAME_SIZE(RS_IMU_HEAD_LEN + (uint32_t)r->imu_k * RS_IMU_BLOCK_LEN);
    db += frame * UINT32_C(10000000) / ((uint32_t)imu_period_us * r->imu_n * r->imu_k);
  }
  if (r->mag_period_ms && r->mag_k) {
    uint32_t frame = RS_FRAME_SIZE(RS_MAG_HEAD_LEN + (uint32_t)r->mag_k * RS_MAG_SAMPLE_LEN);
    db += frame * UINT32_C(10000) / ((uint32_t)r->mag_period_ms * r->mag_k);
  }
  if (r->range_period_ms && r->range_k) {
    uint32_t frame = RS_FRAME_SIZE(RS_RANGE_HEAD_LEN + (uint32_t)r->range_k * RS_RANGE_SAMPLE_LEN);
    db += frame * UINT32_C(10000) / ((uint32_t)r->range_period_ms * r->range_k);
  }
  if (r->status_period_ds)
    db += (uint32_t)RS_FRAME_SIZE(RS_STATUS_LEN) * UINT32_C(100) / r->status_period_ds;
  return db;
}

uint32_t rs_rates_load_pm(const rs_rates *r, uint16_t imu_period_us, uint32_t baud) {
  if (baud == 0)
    return UINT32_MAX;
  return rs_rates_dbytes_per_s(r, imu_period_us) * UINT32_C(1000) / baud;
}

uint8_t rs_rates_check(const rs_rates *r, uint16_t imu_period_us, uint32_t baud,
                       uint32_t max_load_pm) {
  if (r->imu_k > RS_IMU_BLOCKS_MAX || (r->imu_k && r->imu_n == 0))
    return RS_ACK_BAD_ARGS;
  if (r->mag_period_ms && (r->mag_period_ms < 13 || r->mag_k < 1 ||
                           r->mag_k > RS_MAG_SAMPLES_MAX))
    return RS_ACK_BAD_ARGS;
  if (r->range_period_ms && (r->range_period_ms < 60 || r->range_k < 1 ||
                             r->range_k > RS_RANGE_SAMPLES_MAX))
    return RS_ACK_BAD_ARGS;
  if (r->status_period_ds == 0)
    return RS_ACK_BAD_ARGS;
  /* imu_n is at most 255, so a block's gyro sum (n * 32768) fits 24 bits */
  if (rs_rates_load_pm(r, imu_period_us, baud) > max_load_pm)
    return RS_ACK_OVER_BUDGET;
  return RS_ACK_OK;
}
