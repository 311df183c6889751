/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * IMU samples into blocks and blocks into frames. A block of n samples
 * carries the accelerometer average and the plain sum of the raw gyro
 * samples (times the sample period that is the delta angle). Frames are
 * contiguous: each frame's t_us is the time of its first sample, and the
 * next frame starts exactly where the last one ended. Pure logic.
 */
#ifndef IMU_BLOCK_H
#define IMU_BLOCK_H

#include <stdint.h>

#include "fw_proto.h"

/* one MPU6050 burst from 0x3B, converted to host order */
enum { IMU_AX, IMU_AY, IMU_AZ, IMU_TEMP, IMU_GX, IMU_GY, IMU_GZ, IMU_RAW_COUNT };

typedef struct {
  rs_msg msg;                  /* the IMU frame being filled (msg.u.imu) */
  int32_t sum[IMU_RAW_COUNT];  /* current block (the temperature's unused) */
  uint8_t in_block;            /* samples in the current block */
  uint8_t k;                   /* blocks per frame */
  int16_t last[IMU_RAW_COUNT]; /* the sample a failed read repeats */
  uint32_t next_t_us;          /* time of the next sample */
} imu_block;

/* Start at sample time t_us with n samples per block, k blocks per frame
 * (n >= 1, 1 <= k <= RS_IMU_BLOCKS_MAX). The held sample starts as zeros. */
void imu_block_init(imu_block *b, uint32_t t_us, uint16_t period_us, uint8_t n, uint8_t k,
                    uint8_t accel_fs, uint8_t gyro_fs, uint8_t dlpf);

/*
 * Add the next sample (raw == NULL: the read failed, repeat the last one and
 * mark the frame held). Returns 1 when b->msg holds a complete frame: send
 * it, then call imu_block_next_frame.
 */
uint8_t imu_block_add(imu_block *b, const int16_t *raw);

/* 1 between blocks: the time to change n/k or to flush. */
static inline uint8_t imu_block_at_boundary(const imu_block *b) { return b->in_block == 0; }

/* Blocks in the frame so far (a partial frame can be sent at a boundary). */
static inline uint8_t imu_block_count(const imu_block *b) { return b->msg.u.imu.count; }

/* After the frame was sent (or dropped): an empty frame starting at the next
 * sample. */
void imu_block_next_frame(imu_block *b);

/* At a boundary, with the frame empty: new samples per block and blocks
 * per frame. */
void imu_block_set_rates(imu_block *b, uint8_t n, uint8_t k);

/* Average of sum over n, rounded to nearest, halves away from zero. */
int16_t imu_block_round_div(int32_t sum, uint8_t n);

#endif
