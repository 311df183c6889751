/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Bytes in, timed messages out: the streaming decoder, the rig clock and
 * restart detection in one place, shared by the live link, `import` and
 * re-decoding stored raw bytes. Plain C, no GLib, no I/O.
 */
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "rs-convert.h"

#ifdef __cplusplus
extern "C" {
#endif

/* One accepted frame with its session times. */
typedef struct {
  const rs_msg *msg;
  int64_t t_us;    /* session rig time of the message (its t_us unwrapped;
                      STATUS: from uptime; TEXT/ACK: the clock's newest) */
  int64_t host_us; /* session host time of reception */
  int restart;     /* the rig restarted just before this frame */
} rs_frame_event;

typedef void (*rs_frame_fn)(void *user_data, const rs_frame_event *f);

typedef struct {
  rs_decoder dec;
  uint8_t buf[RS_FRAME_INNER_MAX];
  rs_clock clock;
  uint32_t last_restarts; /* dec.c.restarts at the previous frame */
  int have_frame;
  int clock_restart; /* re-anchor the clock at the next timed frame */
} rs_ingest;

void rs_ingest_init(rs_ingest *in);

/*
 * Feed bytes received at host_us (session µs; pass -1 when there is no host
 * clock, as for an imported capture: host time then follows rig time).
 * fn is called once per accepted frame, in order. Counters are in in->dec.c.
 */
void rs_ingest_feed(rs_ingest *in, const uint8_t *data, size_t len, int64_t host_us, rs_frame_fn fn,
                    void *user_data);

/* A new link after a reconnection: drop the partial frame of the old one
 * so it is not glued to the new stream's first bytes. (A new stream that
 * starts mid-frame costs one integrity failure, as it would anyway.) The
 * sequence history is kept: frames the rig sent during the gap count as
 * lost. */
void rs_ingest_new_link(rs_ingest *in);

#ifdef __cplusplus
}
#endif
