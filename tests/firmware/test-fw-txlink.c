/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The sending side: one sequence for all frames, restart flags, frames
 * queued whole or dropped whole, the idle-line 0x00, and what comes out of
 * the ring decodes to what went in. */
#include <string.h>

#include "fw-test.h"
#include "txlink.h"

static rs_decoder dec;
static uint8_t dec_buf[RS_FRAME_INNER_MAX];

/* drain the ring as the UART interrupt would, into the decoder */
static int drain(txlink *l, rs_msg *out, int max, unsigned *bytes) {
  uint8_t b;
  int got = 0;
  rs_msg m;
  while (txring_pop(&l->ring, &b)) {
    (*bytes)++;
    if (rs_decoder_push(&dec, b, &m) && got < max)
      out[got++] = m;
  }
  return got;
}

static void text_msg(rs_msg *m, uint8_t len) {
  memset(m, 0, sizeof *m);
  m->type = RS_MSG_TEXT;
  m->u.text.len = len;
  for (uint8_t i = 0; i < len; i++)
    m->u.text.text[i] = (char)('a' + i % 26);
}

static void test_sequence_and_restart(void) {
  txlink l;
  txlink_init(&l);
  rs_decoder_init(&dec, dec_buf, sizeof dec_buf);
  rs_msg m, out[4];
  unsigned bytes = 0;
  for (unsigned i = 0; i < 300; i++) {
    text_msg(&m, 5);
    CHECK_EQ(txlink_send(&l, &m, i == 0), TXLINK_QUEUED);
    CHECK_EQ(drain(&l, out, 4, &bytes), 1);
    CHECK_EQ(out[0].seq, i);
    CHECK_EQ(out[0].restart, i < RS_RESTART_WINDOW);
    CHECK_EQ(out[0].u.text.len, 5);
  }
  CHECK_EQ(l.frames_sent, 300);
  CHECK_EQ(dec.c.lost_frames, 0);
  CHECK_EQ(dec.c.integrity_failures, 0);
  /* one leading 0x00 (first frame) on top of the frames themselves */
  CHECK_EQ(bytes, 300u * RS_FRAME_SIZE(6) + 1u);
}

static void test_drop_whole(void) {
  txlink l;
  txlink_init(&l);
  rs_decoder_init(&dec, dec_buf, sizeof dec_buf);
  rs_msg m, out[8];
  unsigned bytes = 0;
  /* 76-byte frames: three fit in the 255 free bytes, the fourth does not */
  for (int i = 0; i < 3; i++) {
    text_msg(&m, RS_TEXT_MAX);
    CHECK_EQ(txlink_send(&l, &m, 0), TXLINK_QUEUED);
  }
  uint8_t used = txring_used(&l.ring);
  text_msg(&m, RS_TEXT_MAX);
  CHECK_EQ(txlink_send(&l, &m, 0), TXLINK_DROPPED);
  CHECK_EQ(txring_used(&l.ring), used); /* nothing of it went in */
  CHECK_EQ(l.dropped, 1);
  CHECK_EQ(l.frames_sent, 3);
  /* a small one still fits, with the next seq: a drop costs no number */
  text_msg(&m, 1);
  CHECK_EQ(txlink_send(&l, &m, 0), TXLINK_QUEUED);
  CHECK_EQ(txlink_peak_pct(&l, 1), (unsigned)txring_used(&l.ring) * 100u / 255u);
  int got = drain(&l, out, 8, &bytes);
  CHECK_EQ(got, 4);
  for (int i = 0; i < got; i++)
    CHECK_EQ(out[i].seq, i);
  CHECK_EQ(out[3].u.text.len, 1);
  CHECK_EQ(dec.c.lost_frames, 0);
  /* the period began with 241 bytes queued; the next one with none */
  CHECK_EQ(txlink_peak_pct(&l, 1), 241u * 100u / 255u);
  CHECK_EQ(txlink_peak_pct(&l, 1), 0);
}

static void test_status_frames_sent(void) {
  txlink l;
  txlink_init(&l);
  rs_decoder_init(&dec, dec_buf, sizeof dec_buf);
  rs_msg m, out[2];
  unsigned bytes = 0;
  for (int i = 0; i < 5; i++) {
    text_msg(&m, 3);
    txlink_send(&l, &m, 0);
    drain(&l, out, 2, &bytes);
  }
  memset(&m, 0, sizeof m);
  m.type = RS_MSG_STATUS;
  m.u.status.frames_sent = 999; /* overwritten: frames before this one */
  CHECK_EQ(txlink_send(&l, &m, 0), TXLINK_QUEUED);
  CHECK_EQ(drain(&l, out, 2, &bytes), 1);
  CHECK_EQ(out[0].type, RS_MSG_STATUS);
  CHECK_EQ(out[0].u.status.frames_sent, 5);
  CHECK_EQ(out[0].seq, 5);
}

static void test_idle_zero_and_garbage(void) {
  txlink l;
  txlink_init(&l);
  rs_decoder_init(&dec, dec_buf, sizeof dec_buf);
  rs_msg m, out[2];
  unsigned bytes = 0;
  /* noise the receiver picked up on the idle line, with no delimiter */
  static const uint8_t noise[] = {0x55, 0xAA, 0x13};
  rs_msg dummy;
  for (size_t i = 0; i < sizeof noise; i++)
    rs_decoder_push(&dec, noise[i], &dummy);
  text_msg(&m, 8);
  CHECK_EQ(txlink_send(&l, &m, 1), TXLINK_QUEUED);
  CHECK_EQ(l.ring.buf[0], 0); /* the leading delimiter */
  CHECK_EQ(drain(&l, out, 2, &bytes), 1);
  CHECK_EQ(out[0].u.text.len, 8);
  CHECK_EQ(bytes, RS_FRAME_SIZE(9) + 1u);
  CHECK_EQ(dec.c.integrity_failures, 1); /* the noise, on its own */
}

static void test_invalid(void) {
  txlink l;
  txlink_init(&l);
  rs_msg m;
  text_msg(&m, 0); /* an empty TEXT does not encode */
  CHECK_EQ(txlink_send(&l, &m, 1), TXLINK_INVALID);
  CHECK_EQ(l.frames_sent, 0);
  CHECK_EQ(l.dropped, 0);
  CHECK_EQ(txring_used(&l.ring), 0);
}

int main(void) {
  test_sequence_and_restart();
  test_drop_whole();
  test_status_frames_sent();
  test_idle_zero_and_garbage();
  test_invalid();
  return fw_test_done("fw-txlink");
}
