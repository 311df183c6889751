/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Private: the payload layouts on the wire, as structs of byte arrays (no
 * padding on any compiler), pinned by static asserts so that a change that
 * moves a field fails to compile. Little-endian throughout.
 */
#ifndef RS_WIRE_PRIVATE_H
#define RS_WIRE_PRIVATE_H

#include <stddef.h>
#include <stdint.h>

#include "rs_proto.h"

/* Kept out of line where inlining costs the rig's flash more than calls */
#if defined(__GNUC__)
#define RS_NOINLINE __attribute__((noinline))
#else
#define RS_NOINLINE
#endif

#define RS_STATIC_ASSERT(cond, name) typedef char rs_static_assert_##name[(cond) ? 1 : -1]

typedef struct {
  uint8_t type; /* bits 0-3 rs_msg_type, bit 7 RS_TYPE_FLAG_RESTART */
  uint8_t seq[2];
} rs_wire_body_head;

typedef struct {
  uint8_t t_us[4];
  uint8_t period_us[2];
  uint8_t n;
  uint8_t cfg; /* bits 0-1 accel FS, 2-3 gyro FS, 4-6 DLPF, 7 held */
} rs_wire_imu_head;

typedef struct {
  uint8_t acc[3][2];
  uint8_t gyr_sum[3][3]; /* signed 24-bit */
} rs_wire_imu_block;

typedef struct {
  uint8_t t_us[4];
  uint8_t period_ms;
  uint8_t cfg; /* bits 0-2 gain, 3-5 rate, 6 overflow, 7 chip (1 = QMC) */
} rs_wire_mag_head;

typedef struct {
  uint8_t xyz[3][2];
} rs_wire_mag_sample;

typedef struct {
  uint8_t t_us[4];
  uint8_t period_ms;
  uint8_t temp_cC[2];
  uint8_t flags;
} rs_wire_range_head;

typedef struct {
  uint8_t imu_n, imu_k, mag_period_ms, mag_k, range_period_ms, range_k, status_period_ds;
} rs_wire_rates;

typedef struct {
  uint8_t uptime_ms[4];
  uint8_t frames_sent[4];
  uint8_t fw[3];
  uint8_t sensors;
  uint8_t mpu_whoami;
  uint8_t mag_id;
  uint8_t imu_cfg; /* bits 0-1 accel FS, 2-3 gyro FS, 4-6 DLPF */
  uint8_t mag_cfg; /* bits 0-2 gain, 3-5 rate */
  uint8_t imu_period_us[2];
  rs_wire_rates rates;
  uint8_t tx_dropped[2];
  uint8_t twi_errors[2];
  uint8_t twi_recoveries[2];
  uint8_t imu_held[2];
  uint8_t mag_overflows[2];
  uint8_t range_timeouts[2];
  uint8_t rx_frames[2];
  uint8_t rx_bad[2];
  uint8_t cpu_load_pm[2];
  uint8_t reset_cause;
  uint8_t mpu_temp_cC[2];
  uint8_t max_loop_us[2];
  uint8_t ring_peak;
} rs_wire_status;

typedef struct {
  uint8_t cmd_seq[2];
  uint8_t cmd;
  uint8_t result;
  uint8_t token[4];
} rs_wire_ack;

RS_STATIC_ASSERT(sizeof(rs_wire_body_head) == RS_BODY_HEAD_LEN, body_head);
RS_STATIC_ASSERT(sizeof(rs_wire_imu_head) == RS_IMU_HEAD_LEN, imu_head);
RS_STATIC_ASSERT(sizeof(rs_wire_imu_block) == RS_IMU_BLOCK_LEN, imu_block);
RS_STATIC_ASSERT(offsetof(rs_wire_imu_block, gyr_sum) == 6, imu_block_gyr);
RS_STATIC_ASSERT(sizeof(rs_wire_mag_head) == RS_MAG_HEAD_LEN, mag_head);
RS_STATIC_ASSERT(sizeof(rs_wire_mag_sample) == RS_MAG_SAMPLE_LEN, mag_sample);
RS_STATIC_ASSERT(sizeof(rs_wire_range_head) == RS_RANGE_HEAD_LEN, range_head);
RS_STATIC_ASSERT(sizeof(rs_wire_rates) == 7, rates);
RS_STATIC_ASSERT(sizeof(rs_wire_status) == RS_STATUS_LEN, status);
RS_STATIC_ASSERT(offsetof(rs_wire_status, rates) == 18, status_rates);
RS_STATIC_ASSERT(offsetof(rs_wire_status, cpu_load_pm) == 41, status_cpu);
RS_STATIC_ASSERT(sizeof(rs_wire_ack) == RS_ACK_LEN, ack);
RS_STATIC_ASSERT(RS_FRAME_OVERHEAD == 11, overhead);
RS_STATIC_ASSERT(RS_FRAME_SIZE(RS_IMU_HEAD_LEN + 8 * RS_IMU_BLOCK_LEN) <= RS_FRAME_MAX, imu_fits);
/* a version 2 IMU frame of 8 blocks, every channel at its widest (16 bits
 * for an int16, 24 for an int24: more than any difference needs), fits */
RS_STATIC_ASSERT(RS_FRAME_SIZE(RS_IMU_HEAD_LEN + RS_IMU_BLOCK_LEN + 1 + RS_V2_IMU_CHANNELS +
                               7 * (3 * 2 + 3 * 3)) <= RS_FRAME_MAX,
                 imu_v2_fits);
/* the width field (4 bits) holds every cap */
RS_STATIC_ASSERT(RS_V2_GYR_BITS_MAX <= 15 && RS_V2_ACC_BITS_MAX <= 15 && RS_V2_MAG_BITS_MAX <= 15,
                 v2_caps);

/* little-endian field access */
static inline void rs_put16(uint8_t *p, uint16_t v) {
  p[0] = (uint8_t)v;
  p[1] = (uint8_t)(v >> 8);
}
static inline void rs_put32(uint8_t *p, uint32_t v) {
  p[0] = (uint8_t)v;
  p[1] = (uint8_t)(v >> 8);
  p[2] = (uint8_t)(v >> 16);
  p[3] = (uint8_t)(v >> 24);
}
static inline void rs_put24(uint8_t *p, int32_t v) {
  uint32_t u = (uint32_t)v;
  p[0] = (uint8_t)u;
  p[1] = (uint8_t)(u >> 8);
  p[2] = (uint8_t)(u >> 16);
}
static inline uint16_t rs_get16(const uint8_t *p) {
  return (uint16_t)(p[0] | ((uint16_t)p[1] << 8));
}
static inline uint32_t rs_get32(const uint8_t *p) {
  return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24);
}
static inline int32_t rs_get24s(const uint8_t *p) {
  uint32_t u = (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16);
  if (u & 0x800000ul)
    u |= 0xFF000000ul;
  return (int32_t)u;
}

/* codes used by the frame layer (rs_codes.c) */
uint16_t rs_crc16_update(uint16_t crc, const uint8_t *p, size_t n);
#define RS_CRC16_INIT 0xFFFFu
uint16_t rs_hamming14_encode(uint16_t info10);
int rs_hamming14_check(uint16_t code14, uint16_t *info10);
uint16_t rs_hamming12_encode(uint8_t info8);
int rs_hamming12_check(uint16_t code12, uint8_t *info8);

/* COBS (rs_cobs.c): out must hold len + 1 + len/254 bytes */
size_t rs_cobs_encode(const uint8_t *in, size_t len, uint8_t *out);
/* strict: 0 on a broken structure; out must hold len bytes */
size_t rs_cobs_decode(const uint8_t *in, size_t len, uint8_t *out, int *ok);

/* rs_frame.c: as rs_frame_decode, but overwrites frame (no copy) */
rs_frame_result rs_frame_decode_inplace(uint8_t *frame, size_t len, rs_msg *msg);
/* rs_msg.c: a body of the given version; version 1 payloads (any type;
 * get: IMU or MAG by msg->type) */
rs_frame_result rs_body_decode(const uint8_t *body, size_t len, uint8_t version, rs_msg *msg);
/* first_only: an IMU or MAG message's payload of its first element alone */
void rs_v1_put_payload(uint8_t *p, const rs_msg *msg, uint8_t first_only);
rs_frame_result rs_v1_get_payload(const uint8_t *p, size_t len, rs_msg *msg);
/* rs_msg_v2.c: version 2 IMU and MAG payloads. put: at p, where the first
 * element is already (rs_v1_put_payload, first_only), with room for the
 * largest payload (rs_v2_frame_size_max - RS_FRAME_OVERHEAD bytes);
 * returns the length. get: msg->type set. */
size_t rs_v2_put(uint8_t *p, const rs_msg *msg);
rs_frame_result rs_v2_get(const uint8_t *p, size_t len, rs_msg *msg);

#endif /* RS_WIRE_PRIVATE_H */
