/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Test helpers: a seeded PRNG and random valid messages of every type. */
#ifndef PROTO_GEN_H
#define PROTO_GEN_H

#include <stdint.h>
#include <string.h>

#include "rs_proto.h"

typedef struct {
  uint64_t s;
} gen_rng;

static inline uint64_t gen_next(gen_rng *r) {
  /* splitmix64 */
  uint64_t z = (r->s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
static inline uint32_t gen_u32(gen_rng *r) { return (uint32_t)(gen_next(r) >> 32); }
static inline uint32_t gen_below(gen_rng *r, uint32_t n) {
  return (uint32_t)(((gen_next(r) >> 32) * n) >> 32);
}
static inline int16_t gen_i16(gen_rng *r) { return (int16_t)gen_u32(r); }

/* A random valid message of the given type (0: any type). */
static inline void gen_msg(gen_rng *r, rs_msg *m, uint8_t type, uint16_t seq) {
  memset(m, 0, sizeof *m);
  if (type == 0)
    type = (uint8_t)(1 + gen_below(r, RS_MSG_TYPE_COUNT - 1));
  m->type = type;
  m->seq = seq;
  m->restart = seq < RS_RESTART_WINDOW;
  switch (type) {
  case RS_MSG_IMU: {
    rs_imu *x = &m->u.imu;
    x->t_us = gen_u32(r);
    x->period_us = (uint16_t)(1000 + gen_below(r, 9000));
    x->n = (uint8_t)(1 + gen_below(r, 255));
    x->accel_fs = (uint8_t)gen_below(r, 4);
    x->gyro_fs = (uint8_t)gen_below(r, 4);
    x->dlpf = (uint8_t)gen_below(r, 8);
    x->held = (uint8_t)gen_below(r, 2);
    x->count = (uint8_t)(1 + gen_below(r, RS_IMU_BLOCKS_MAX));
    for (int b = 0; b < x->count; b++)
      for (int a = 0; a < 3; a++) {
        x->block[b].acc[a] = gen_i16(r);
        x->block[b].gyr_sum[a] = (int32_t)gen_below(r, 1u << 24) - (1 << 23);
      }
    break;
  }
  case RS_MSG_MAG: {
    rs_mag *x = &m->u.mag;
    x->t_us = gen_u32(r);
    x->period_ms = (uint8_t)gen_u32(r);
    x->chip = (uint8_t)gen_below(r, 2);
    x->gain = (uint8_t)gen_below(r, x->chip == RS_MAG_CHIP_QMC5883L ? 2 : 8);
    x->rate = (uint8_t)gen_below(r, 8);
    x->overflow = (uint8_t)gen_below(r, 2);
    x->count = (uint8_t)(1 + gen_below(r, RS_MAG_SAMPLES_MAX));
    for (int i = 0; i < x->count; i++)
      for (int a = 0; a < 3; a++)
        x->xyz[i][a] = gen_i16(r);
    break;
  }
  case RS_MSG_RANGE: {
    rs_range *x = &m->u.range;
    x->t_us = gen_u32(r);
    x->period_ms = (uint8_t)gen_u32(r);
    x->temp_cC = gen_i16(r);
    x->flags = (uint8_t)gen_u32(r);
    x->count = (uint8_t)(1 + gen_below(r, RS_RANGE_SAMPLES_MAX));
    for (int i = 0; i < x->count; i++)
      x->echo_us[i] = (uint16_t)gen_u32(r);
    break;
  }
  case RS_MSG_STATUS: {
    rs_status *x = &m->u.status;
    x->uptime_ms = gen_u32(r);
    x->frames_sent = gen_u32(r);
    x->fw_major = (uint8_t)gen_u32(r);
    x->fw_minor = (uint8_t)gen_u32(r);
    x->fw_patch = (uint8_t)gen_u32(r);
    x->sensors = (uint8_t)gen_u32(r);
    x->mpu_whoami = (uint8_t)gen_u32(r);
    x->mag_id = (uint8_t)gen_u32(r);
    x->accel_fs = (uint8_t)gen_below(r, 4);
    x->gyro_fs = (uint8_t)gen_below(r, 4);
    x->dlpf = (uint8_t)gen_below(r, 8);
    x->mag_gain = (uint8_t)gen_below(r, 8);
    x->mag_rate = (uint8_t)gen_below(r, 8);
    x->imu_period_us = (uint16_t)gen_u32(r);
    x->rates.imu_n = (uint8_t)gen_u32(r);
    x->rates.imu_k = (uint8_t)gen_u32(r);
    x->rates.mag_period_ms = (uint8_t)gen_u32(r);
    x->rates.mag_k = (uint8_t)gen_u32(r);
    x->rates.range_period_ms = (uint8_t)gen_u32(r);
    x->rates.range_k = (uint8_t)gen_u32(r);
    x->rates.status_period_ds = (uint8_t)gen_u32(r);
    x->tx_dropped = (uint16_t)gen_u32(r);
    x->twi_errors = (uint16_t)gen_u32(r);
    x->twi_recoveries = (uint16_t)gen_u32(r);
    x->imu_held = (uint16_t)gen_u32(r);
    x->mag_overflows = (uint16_t)gen_u32(r);
    x->range_timeouts = (uint16_t)gen_u32(r);
    x->rx_frames = (uint16_t)gen_u32(r);
    x->rx_bad = (uint16_t)gen_u32(r);
    x->cpu_load_pm = (uint16_t)gen_u32(r);
    x->reset_cause = (uint8_t)gen_u32(r);
    x->mpu_temp_cC = gen_i16(r);
    x->max_loop_us = (uint16_t)gen_u32(r);
    x->ring_peak = (uint8_t)gen_u32(r);
    break;
  }
  case RS_MSG_TEXT: {
    rs_text *x = &m->u.text;
    x->level = (uint8_t)gen_below(r, 3);
    x->len = (uint8_t)(1 + gen_below(r, RS_TEXT_MAX));
    for (int i = 0; i < x->len; i++)
      x->text[i] = (char)(32 + gen_below(r, 95));
    break;
  }
  case RS_MSG_CMD: {
    rs_cmd *x = &m->u.cmd;
    x->cmd = (uint8_t)(1 + gen_below(r, 4));
    if (x->cmd == RS_CMD_PING)
      x->token = gen_u32(r);
    if (x->cmd == RS_CMD_SET_RATES) {
      x->rates.imu_n = (uint8_t)gen_u32(r);
      x->rates.imu_k = (uint8_t)gen_u32(r);
      x->rates.mag_period_ms = (uint8_t)gen_u32(r);
      x->rates.mag_k = (uint8_t)gen_u32(r);
      x->rates.range_period_ms = (uint8_t)gen_u32(r);
      x->rates.range_k = (uint8_t)gen_u32(r);
      x->rates.status_period_ds = (uint8_t)gen_u32(r);
    }
    break;
  }
  case RS_MSG_ACK: {
    rs_ack *x = &m->u.ack;
    x->cmd_seq = (uint16_t)gen_u32(r);
    x->cmd = (uint8_t)gen_u32(r);
    x->result = (uint8_t)gen_u32(r);
    x->token = gen_u32(r);
    break;
  }
  default: break;
  }
}

/* An IMU or MAG message whose elements move like a rig's: each channel a
 * random walk in steps of at most +-step (so version 2 carries it exactly
 * while step fits the channel's cap), from a random start. */
static inline void gen_msg_smooth(gen_rng *r, rs_msg *m, uint8_t type, uint16_t seq, int32_t step) {
  gen_msg(r, m, type, seq);
  for (int a = 0; a < (type == RS_MSG_IMU ? 6 : 3); a++) {
    int32_t lo = type == RS_MSG_IMU && a >= 3 ? -(1 << 23) : -32768;
    int32_t hi = -lo - 1;
    int32_t v = lo / 2 + (int32_t)gen_below(r, (uint32_t)hi);
    int count = type == RS_MSG_IMU ? m->u.imu.count : m->u.mag.count;
    for (int i = 0; i < count; i++) {
      if (i)
        v += (int32_t)gen_below(r, 2u * (uint32_t)step + 1u) - step;
      v = v < lo ? lo : v > hi ? hi : v;
      if (type == RS_MSG_IMU && a < 3)
        m->u.imu.block[i].acc[a] = (int16_t)v;
      else if (type == RS_MSG_IMU)
        m->u.imu.block[i].gyr_sum[a - 3] = v;
      else
        m->u.mag.xyz[i][a] = (int16_t)(v == RS_MAG_OVERFLOW ? v + 1 : v);
    }
  }
}

/* Two messages are equal when they encode to the same bytes. */
static inline int msg_equal(const rs_msg *a, const rs_msg *b) {
  uint8_t fa[RS_FRAME_MAX], fb[RS_FRAME_MAX];
  size_t na = rs_encode(a, fa, sizeof fa), nb = rs_encode(b, fb, sizeof fb);
  return na != 0 && na == nb && memcmp(fa, fb, na) == 0;
}

#define CHECK(cond)                                                                                \
  do {                                                                                             \
    if (!(cond)) {                                                                                 \
      fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond);                     \
      exit(1);                                                                                     \
    }                                                                                              \
  } while (0)

#endif
