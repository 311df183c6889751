/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The streaming decoder: bytes in, whole messages and counters out. */
#include <string.h>

#include "rs_wire_private.h"

void rs_decoder_init(rs_decoder *d, uint8_t *buf, uint16_t cap) {
  uint8_t *z = (uint8_t *)d;
  for (size_t i = 0; i < sizeof *d; i++)
    z[i] = 0;
  d->buf = buf;
  d->cap = cap;
}

void rs_decoder_reset_seq(rs_decoder *d) {
  d->have_seq = 0;
  d->hist_n = 0;
#ifndef RS_PROTO_RX_CMD_ONLY
  d->pos_known = d->up_known = d->waiting = 0;
#endif
}

/*
 * Sequence accounting (docs/protocol.md, "Sequence numbers", has the rules
 * with their reasons):
 *  - a frame equal (seq and CRC) to one of the last RS_SEQ_HISTORY frames
 *    is a repeat: dropped;
 *  - a RESTART frame after an unflagged one, or not above the last, starts
 *    a new run, whose frames before it (its seq) were lost;
 *  - a step forward of fewer than RS_RESTART_WINDOW frames is a loss of the
 *    frames between, counted at once;
 *  - a longer step, or one backwards, may be a sender that restarted with
 *    all its RESTART frames lost: it waits for the next STATUS, whose
 *    frames_sent and uptime tell (or is judged by seq alone if another
 *    such step, a RESTART frame or the end of the stream comes first).
 * Nothing before the first frame is counted: the receiver was not
 * listening. restarts counts new runs after the first frame.
 */

#ifndef RS_PROTO_RX_CMD_ONLY

/* Counters saturate: a hostile STATUS cannot wrap them back past what a
 * receiver already showed. */
static void add_lost(rs_decoder *d, uint32_t n) {
  d->c.lost_frames = n > UINT32_MAX - d->c.lost_frames ? UINT32_MAX : d->c.lost_frames + n;
}

static int is_repeat(const rs_decoder *d, uint16_t seq, uint16_t crc) {
  for (uint8_t i = 0; i < d->hist_n; i++)
    if (d->hist_seq[i] == seq && d->hist_crc[i] == crc)
      return 1;
  return 0;
}

static void remember(rs_decoder *d, uint16_t seq, uint16_t crc) {
  d->hist_seq[d->hist_at] = seq;
  d->hist_crc[d->hist_at] = crc;
  d->hist_at = (uint8_t)((d->hist_at + 1u) % RS_SEQ_HISTORY);
  if (d->hist_n < RS_SEQ_HISTORY)
    d->hist_n++;
}

/* frames the waiting step leaves out if it is a gap in one run */
static uint16_t waiting_gap(const rs_decoder *d) {
  return (uint16_t)(d->gap_to - d->gap_from - 1u);
}

/* Judge the waiting step by seq alone: forward by at most half the
 * counter (32767 frames lost), a gap; else the sender restarted and gap_to
 * is its position. */
static void settle_by_seq(rs_decoder *d) {
  if (!d->waiting)
    return;
  d->waiting = 0;
  uint16_t g = waiting_gap(d);
  if (g < 0x8000u) {
    add_lost(d, g);
  } else {
    d->c.restarts++;
    add_lost(d, d->gap_to);
  }
  d->pos_known = d->up_known = 0;
}

/* A STATUS: frames_sent is this frame's number since the sender's boot. */
static void account_status(rs_decoder *d, const rs_status *st, uint16_t seq) {
  if ((uint16_t)st->frames_sent != seq)
    return; /* not a sender that keeps the rule: tells nothing */
  if (d->waiting) {
    uint16_t since = (uint16_t)(seq - d->gap_to);
    if (st->frames_sent < since) {
      settle_by_seq(d);
    } else {
      d->waiting = 0;
      uint32_t p0 = st->frames_sent - since; /* number of the frame after the step */
      uint16_t g = waiting_gap(d);
      uint32_t from = d->gap_pos_known ? d->gap_pos : d->gap_from;
      if ((d->gap_up_known && st->uptime_ms < d->gap_up) ||
          (uint64_t)p0 < (uint64_t)from + 1u + g) {
        d->c.restarts++;
        add_lost(d, p0);
      } else {
        add_lost(d, d->gap_pos_known ? p0 - from - 1u : g);
      }
    }
  } else if (d->pos_known) {
    if ((d->up_known && st->uptime_ms < d->up_ms) || st->frames_sent < d->pos)
      d->c.restarts++; /* a restart that kept the sequence seamless */
    else if (st->frames_sent > d->pos)
      add_lost(d, st->frames_sent - d->pos); /* whole wraps of seq */
  }
  d->pos = st->frames_sent;
  d->pos_known = 1;
  d->up_ms = st->uptime_ms;
  d->up_known = 1;
}

#endif /* !RS_PROTO_RX_CMD_ONLY */

#ifdef RS_PROTO_RX_CMD_ONLY

/* The rig counts no losses on its uplink (STATUS reports the frames it
 * accepted and rejected): it only drops a repeat of the last command. */
static int account_seq(rs_decoder *d, const rs_msg *m, uint16_t crc) {
  if (d->have_seq && d->hist_seq[0] == m->seq && d->hist_crc[0] == crc) {
    d->c.duplicates++;
    return 0;
  }
  d->hist_seq[0] = m->seq;
  d->hist_crc[0] = crc;
  d->have_seq = 1;
  return 1;
}

#else

/* Returns 0 when the frame is a repeat to drop. */
static int account_seq(rs_decoder *d, const rs_msg *m, uint16_t crc) {
  if (d->have_seq && is_repeat(d, m->seq, crc)) {
    d->c.duplicates++;
    return 0;
  }
  remember(d, m->seq, crc);
  uint16_t step = (uint16_t)(m->seq - d->last_seq);
  if (!d->have_seq) {
    d->have_seq = 1;
    d->pos = m->seq;
    d->pos_known = m->restart;
    d->up_known = 0;
  } else if (m->restart && (!d->last_restart || step == 0 || step >= 0x8000u)) {
    settle_by_seq(d);
    d->pos = m->seq;
    d->pos_known = 1;
    d->up_known = 0;
    d->c.restarts++;
    add_lost(d, m->seq);
  } else if (step >= 1u && step <= RS_RESTART_WINDOW) {
    add_lost(d, step - 1u);
    d->pos += step;
  } else {
    settle_by_seq(d);
    d->waiting = 1;
    d->gap_from = d->last_seq;
    d->gap_to = m->seq;
    d->gap_pos_known = d->pos_known;
    d->gap_pos = d->pos;
    d->gap_up_known = d->up_known;
    d->gap_up = d->up_ms;
    d->pos_known = 0;
  }
  d->last_seq = m->seq;
  d->last_restart = m->restart;
  if (m->type == RS_MSG_STATUS)
    account_status(d, &m->u.status, m->seq);
  return 1;
}

#endif /* RS_PROTO_RX_CMD_ONLY */

void rs_decoder_settle(rs_decoder *d) {
#ifndef RS_PROTO_RX_CMD_ONLY
  settle_by_seq(d);
#else
  (void)d;
#endif
}

uint32_t rs_decoder_lost_waiting(const rs_decoder *d) {
#ifndef RS_PROTO_RX_CMD_ONLY
  if (d->waiting && waiting_gap(d) < 0x8000u)
    return waiting_gap(d);
#else
  (void)d;
#endif
  return 0;
}

/* out of line: four 32-bit counters, from two places (the rig's flash) */
RS_NOINLINE static void reject(rs_decoder *d, rs_frame_result r, uint16_t nbytes) {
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
  /* the CRC, from the trailer (decoding in place leaves it alone) */
  const uint8_t *t = d->buf + n - RS_TRAILER_LEN;
  uint16_t crc = (uint16_t)((t[0] & 0x7Fu) | ((uint16_t)(t[1] & 0x7Fu) << 7) |
                            ((uint16_t)(t[2] & 0x03u) << 14));
  if (!account_seq(d, msg, crc)) {
    d->c.bytes_discarded += n;
    return 0;
  }
  d->c.frames_ok++;
  d->c.per_type[msg->type]++;
  return 1;
}

/*
 * Same result as pushing byte by byte, but copies runs up to the next
 * delimiter at once (memchr and memcpy): the ground station imports
 * hours of logs through here.
 */
size_t rs_decoder_feed(rs_decoder *d, const uint8_t *data, size_t len, rs_msg *msg, int *got) {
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
