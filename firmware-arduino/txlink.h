/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The rig's sending side: one sequence counter for every frame, frames
 * encoded with proto and queued whole or not at all.
 */
#ifndef TXLINK_H
#define TXLINK_H

#include <stdint.h>

#include "fw_config.h"
#include "fw_proto.h"
#include "txring.h"

/* the largest frame the rig sends: an IMU frame of RS_IMU_BLOCKS_MAX blocks
 * in version 1; in version 2, the largest of that IMU frame (the encoder
 * keeps every channel within its cap) and a TEXT of RS_TEXT_MAX bytes */
#if RS_FW_PROTO == 1
#define TXLINK_FRAME_MAX RS_FRAME_SIZE(RS_IMU_HEAD_LEN + RS_IMU_BLOCKS_MAX * RS_IMU_BLOCK_LEN)
#else
#define TXLINK_V2_IMU_MAX                                                                          \
  RS_FRAME_SIZE(RS_IMU_HEAD_LEN + RS_IMU_BLOCK_LEN + 1u + RS_V2_IMU_CHANNELS +                     \
                ((RS_IMU_BLOCKS_MAX - 1u) * 3u * (RS_V2_ACC_BITS_MAX + RS_V2_GYR_BITS_MAX) + 7u) / \
                    8u)
#define TXLINK_TEXT_MAX RS_FRAME_SIZE(1u + RS_TEXT_MAX)
#define TXLINK_FRAME_MAX (TXLINK_V2_IMU_MAX > TXLINK_TEXT_MAX ? TXLINK_V2_IMU_MAX : TXLINK_TEXT_MAX)
#endif

typedef struct {
  txring ring;
  uint32_t frames_sent; /* frames queued since boot; seq is its low 16 bits */
  uint16_t dropped;     /* frames that did not fit (STATUS.tx_dropped) */
  uint8_t peak;         /* highest ring fill since txlink_take_peak */
} txlink;

typedef enum {
  TXLINK_QUEUED = 0,
  TXLINK_DROPPED = 1, /* ring too full: counted in dropped */
  TXLINK_INVALID = 2  /* the message does not encode: a firmware bug */
} txlink_result;

void txlink_init(txlink *l);

/*
 * Encode msg (its seq and restart are set here) and queue it. line_idle:
 * the UART has been idle since its last byte; a 0x00 then goes first, so
 * whatever noise the receiver collected on the idle line ends as a
 * separate (rejected) candidate instead of spoiling this frame.
 * For STATUS, frames_sent is filled in here too (frames before this one).
 */
txlink_result txlink_send(txlink *l, rs_msg *msg, uint8_t line_idle);

/* Ring peak fill in percent since the last reset; reset: start again from
 * the current fill. */
uint8_t txlink_peak_pct(txlink *l, uint8_t reset);

#endif
