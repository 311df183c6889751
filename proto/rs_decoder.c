/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The streaming decoder: bytes in, whole messages and counters out. */
#include <string.h>

#include "rs_wire.h"

void rs_decoder_init(rs_decoder *d, uint8_t *buf, uint16_t cap) {
  uint8_t *z = (uint8_t *)d;
  for (size_t i = 0; i < sizeof *d; i++)
    z[i] = 0;
  d->buf = buf;
  d->cap = cap;
}

void rs_decoder_reset_seq(rs_decoder *d) { d->have_seq = 0; }

/*
 * Sequence accounting. A sender flags its frames while its counter is
 * below RS_RESTART_WINDOW after a reset; a flagged frame after an unflagged
 * one, or one whose seq went backwards, starts a new run, and the frames
 * of that run before it (its seq) were lost. Losses before the first frame
 * ever received are not counted: the receiver was not listening.
 */
static void account_seq(rs_decoder *d, const rs_msg *m) {
  if (!d->have_seq) {
    d->have_seq = 1;
    if (m->restart)
      d->c.restarts++;
  } else if (m->restart && (!d->last_restart || m->seq <= d->last_seq)) {
    d->c.restarts++;
    d->c.lost_frames += m->seq;
  } else {
    uint16_t gap = (uint16_t)(m->seq - d->last_seq - 1u);
    /* a step backwards without a restart flag is not a loss of ~65000
     * frames: treat it as a new run */
    if (gap < 0x8000u)
      d->c.lost_frames += gap;
  }
  d->last_seq = m->seq;
  d->last_restart = m->restart;
}

static void reject(rs_decoder *d, rs_frame_result r, uint16_t nbytes) {
  d->c.integrity_failures++;
  d->c.by_result[r]++;
  d->c.bytes_discarded += nbytes;
  d->c.resyncs++;
}

int rs_decoder_push(rs_decoder *d, uint8_t byte, rs_msg *msg) {
  d->c.bytes_in++;
  if (byte != 0) {
    if (d->overflow) {
      d->c.bytes_discarded++;
    } else if (d->len >= d->cap) {
      /* longer than any frame this decoder can hold: skip to the next
       * delimiter */
      reject(d, RS_FRAME_LENGTH, (uint16_t)(d->len + 1u));
      d->overflow = 1;
      d->len = 0;
    } else {
      d->buf[d->len++] = byte;
    }
    return 0;
  }
  if (d->overflow) {
    d->overflow = 0;
    return 0;
  }
  uint16_t n = d->len;
  d->len = 0;
  if (n == 0)
    return 0;
  rs_frame_result r = rs_frame_decode_inplace(d->buf, n, msg);
  if (r != RS_FRAME_OK) {
    reject(d, r, n);
    return 0;
  }
  d->c.frames_ok++;
  d->c.per_type[msg->type]++;
  account_seq(d, msg);
  return 1;
}

/*
 * Same result as pushing byte by byte, but copies runs up to the next
 * delimiter at once (memchr and memcpy): the ground station imports
 * hours of logs through here.
 */
size_t rs_decoder_feed(rs_decoder *d, const uint8_t *data, size_t len,
                       rs_msg *msg, int *got) {
  *got = 0;
  size_t i = 0;
  while (i < len) {
    const uint8_t *z = memchr(data + i, 0, len - i);
    size_t run = z ? (size_t)(z - (data + i)) : len - i;
    if (d->overflow) {
      d->c.bytes_in += (uint32_t)run;
      d->c.bytes_discarded += (uint32_t)run;
      i += run;
    } else {
      size_t room = d->cap - d->len;
      size_t take = run < room ? run : room;
      memcpy(d->buf + d->len, data + i, take);
      d->len = (uint16_t)(d->len + take);
      d->c.bytes_in += (uint32_t)take;
      i += take;
      if (take < run) {
        /* the byte that does not fit starts the overflow, as in push (a
         * non-zero byte never completes a message) */
        (void)rs_decoder_push(d, data[i++], msg);
        continue;
      }
    }
    if (!z)
      break;
    /* the delimiter */
    if (rs_decoder_push(d, data[i++], msg)) {
      *got = 1;
      return i;
    }
  }
  return len;
}
