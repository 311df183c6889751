/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "imu_block.h"

int16_t imu_block_round_div(int32_t sum, uint8_t n) {
  int32_t half = n / 2;
  int32_t q = sum >= 0 ? (sum + half) / n : (sum - half) / n;
  return (int16_t)q;
}

static void clear_block(imu_block *b) {
  for (uint8_t i = 0; i < IMU_RAW_COUNT; i++)
    b->sum[i] = 0;
  b->in_block = 0;
}

void imu_block_init(imu_block *b, uint32_t t_us, uint16_t period_us, uint8_t n, uint8_t k,
                    uint8_t accel_fs, uint8_t gyro_fs, uint8_t dlpf) {
  rs_imu *m = &b->msg.u.imu;
  b->msg.type = RS_MSG_IMU;
  m->period_us = period_us;
  m->n = n;
  m->accel_fs = accel_fs;
  m->gyro_fs = gyro_fs;
  m->dlpf = dlpf;
  m->held = 0;
  m->count = 0;
  m->t_us = t_us;
  b->k = k;
  b->next_t_us = t_us;
  for (uint8_t i = 0; i < IMU_RAW_COUNT; i++)
    b->last[i] = 0;
  clear_block(b);
}

uint8_t imu_block_add(imu_block *b, const int16_t *raw) {
  rs_imu *m = &b->msg.u.imu;
  if (raw) {
    for (uint8_t i = 0; i < IMU_RAW_COUNT; i++)
      b->last[i] = raw[i];
  } else {
    m->held = 1;
  }
  if (b->in_block == 0 && m->count == 0)
    m->t_us = b->next_t_us;
  for (uint8_t i = 0; i < IMU_RAW_COUNT; i++)
    b->sum[i] += b->last[i];
  b->next_t_us += m->period_us;
  if (++b->in_block < m->n)
    return 0;
  rs_imu_block *blk = &m->block[m->count++];
  for (uint8_t a = 0; a < 3; a++) {
    blk->acc[a] = imu_block_round_div(b->sum[IMU_AX + a], m->n);
    blk->gyr_sum[a] = b->sum[IMU_GX + a];
  }
  clear_block(b);
  return m->count >= b->k;
}

void imu_block_next_frame(imu_block *b) {
  b->msg.u.imu.count = 0;
  b->msg.u.imu.held = 0;
  b->msg.u.imu.t_us = b->next_t_us;
}

void imu_block_set_rates(imu_block *b, uint8_t n, uint8_t k) {
  b->msg.u.imu.n = n;
  b->k = k;
}
