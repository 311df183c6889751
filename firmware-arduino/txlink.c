/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "txlink.h"

void txlink_init(txlink *l) {
  txring_init(&l->ring);
  l->frames_sent = 0;
  l->dropped = 0;
  l->peak = 0;
}

txlink_result txlink_send(txlink *l, rs_msg *msg, uint8_t line_idle) {
  uint8_t frame[TXLINK_FRAME_MAX + 1u];
  uint8_t *p = frame + 1;
  msg->seq = (uint16_t)l->frames_sent;
  msg->restart = l->frames_sent < RS_RESTART_WINDOW;
  if (msg->type == RS_MSG_STATUS)
    msg->u.status.frames_sent = l->frames_sent;
#if RS_FW_PROTO == 1
  size_t n = rs_encode(msg, p, TXLINK_FRAME_MAX);
#else
  size_t n = rs_encode_v2(msg, p, TXLINK_FRAME_MAX);
#endif
  if (n == 0)
    return TXLINK_INVALID;
  if (line_idle) {
    *--p = 0;
    n++;
  }
  if (n > txring_free(&l->ring)) {
    l->dropped++;
    return TXLINK_DROPPED;
  }
  txring_write(&l->ring, p, (uint16_t)n);
  l->frames_sent++;
  uint8_t used = txring_used(&l->ring);
  if (used > l->peak)
    l->peak = used;
  return TXLINK_QUEUED;
}

uint8_t txlink_peak_pct(txlink *l, uint8_t reset) {
  uint8_t used = txring_used(&l->ring);
  uint16_t pct = (uint16_t)((l->peak > used ? l->peak : used) * 100u / (FW_TX_RING_SIZE - 1u));
  if (reset)
    l->peak = used;
  return (uint8_t)pct;
}
