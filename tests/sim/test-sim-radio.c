/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The APC-220 link model: throughput, buffer overflow, loss, bit errors,
 * dropouts, half duplex -- and that its frame accounting agrees exactly
 * with a decoder on the far side.
 */
#include <string.h>

#include "rs_proto.h"
#include "sim-test.h"
#include "sim_radio.h"

static sim_radio radio;

/* a frame of about len bytes (a TEXT message) */
static size_t make_frame(uint16_t seq, int len, uint8_t *out) {
  rs_msg m;
  memset(&m, 0, sizeof m);
  m.type = RS_MSG_TEXT;
  m.seq = seq;
  m.restart = seq < RS_RESTART_WINDOW;
  m.u.text.level = RS_TEXT_INFO;
  if (len < 13 || len - 12 > (int)RS_TEXT_MAX)
    abort(); /* a test set-up error */
  m.u.text.len = (uint8_t)(len - 12);
  for (int i = 0; i < m.u.text.len; i++)
    m.u.text.text[i] = (char)('a' + (seq + i) % 26);
  return rs_encode(&m, out, RS_FRAME_MAX);
}

typedef struct {
  rs_decoder dec;
  uint8_t buf[RS_FRAME_INNER_MAX];
  uint64_t bytes;
} far_end;

static void drain(far_end *f, int dir, double t) {
  uint8_t b[256];
  int n;
  rs_msg m;
  while ((n = sim_radio_output(&radio, dir, t, b, sizeof b)) > 0) {
    f->bytes += (uint64_t)n;
    for (int i = 0; i < n; i++)
      rs_decoder_push(&f->dec, b[i], &m);
  }
}

/*
 * Send frames of frame_len bytes, every period s (0: back to back), for
 * duration s at the UART's pace, and decode what comes out.
 */
static int lead_zero; /* each frame preceded by a 0x00, as the rig does on an idle line */

static void run(const sim_radio_cfg *cfg, int frame_len, double period, double duration,
                far_end *f) {
  sim_radio_init(&radio, cfg, 42);
  memset(f, 0, sizeof *f);
  rs_decoder_init(&f->dec, f->buf, sizeof f->buf);
  double bt = 10.0 / cfg->uart_bps, t = 0, next = 0;
  uint16_t seq = 0;
  uint8_t fr[RS_FRAME_MAX + 1];
  int frames = period > 0 ? (int)floor(duration / period + 0.5) : 1 << 30;
  for (int k = 0; k < frames && t < duration; k++) {
    if (t < next)
      t = next;
    size_t n = make_frame(seq++, frame_len, fr + 1) + 1;
    fr[0] = 0;
    for (size_t i = lead_zero ? 0 : 1; i < n; i++) {
      sim_radio_input(&radio, SIM_RADIO_DOWN, t, fr[i]);
      t += bt;
      drain(f, SIM_RADIO_DOWN, t);
    }
    next = period > 0 ? (k + 1) * period : t;
  }
  sim_radio_advance(&radio, duration + 5);
  drain(f, SIM_RADIO_DOWN, duration + 5);
}

static void check_accounting(const far_end *f, const sim_radio_stats *s) {
  CHECK_EQ_INT(f->dec.c.frames_ok, s->frames_intact);
  CHECK_EQ_INT(f->dec.c.frames_ok + f->dec.c.lost_frames, s->frames_span);
  CHECK_EQ_INT(s->frames_intact + s->frames_damaged, s->frames_in);
  CHECK_EQ_INT(f->bytes, s->delivered);
}

static void test_clean(void) {
  sim_radio_cfg c;
  sim_radio_cfg_default(&c);
  far_end f;
  /* 40-byte frames 10 times a second: well under the capacity */
  run(&c, 40, 0.1, 20, &f);
  const sim_radio_stats *s = &radio.d[SIM_RADIO_DOWN].st;
  CHECK_EQ_INT(s->frames_in, 200);
  CHECK_EQ_INT(s->frames_intact, 200);
  CHECK_EQ_INT(s->overflow + s->lost + s->corrupted + s->dropout_bytes, 0);
  CHECK_EQ_INT(s->delivered, s->uart_in);
  check_accounting(&f, s);
  /* an idle UART closes a packet: one packet per frame */
  CHECK_EQ_INT(s->packets, 200);
  CHECK_NEAR(sim_radio_capacity(&c), 64 / (72 * 10 / 9600.0 + 0.001), 1e-9);
}

static void test_overflow(void) {
  sim_radio_cfg c;
  sim_radio_cfg_default(&c);
  far_end f;
  /* back to back at the full UART rate: more than the air carries, the
   * 256-byte buffer fills and drops bytes */
  run(&c, 60, 0, 30, &f);
  const sim_radio_stats *s = &radio.d[SIM_RADIO_DOWN].st;
  CHECK(s->overflow > 0);
  CHECK_EQ_INT(s->peak_fill, 256);
  /* what got through is what the air can carry */
  CHECK_NEAR(s->air_bytes / 30.0, sim_radio_capacity(&c), 0.03 * sim_radio_capacity(&c));
  CHECK(s->frames_damaged > 0 && s->frames_intact > 0);
  check_accounting(&f, s);
  /* a smaller buffer overflows sooner, a faster air rate not at all */
  c.air_bps = 19200;
  run(&c, 60, 0, 10, &f);
  CHECK_EQ_INT(radio.d[SIM_RADIO_DOWN].st.overflow, 0);
  check_accounting(&f, &radio.d[SIM_RADIO_DOWN].st);
}

static void test_loss_and_errors(void) {
  sim_radio_cfg c;
  sim_radio_cfg_default(&c);
  c.byte_loss = 0.002;
  c.ber = 1e-4;
  far_end f;
  run(&c, 45, 0.08, 60, &f);
  const sim_radio_stats *s = &radio.d[SIM_RADIO_DOWN].st;
  double n = (double)s->air_bytes;
  CHECK_NEAR(s->lost, 0.002 * n, 5 * sqrt(0.002 * n));
  CHECK_NEAR(s->flipped_bits, 8e-4 * n, 5 * sqrt(8e-4 * n));
  CHECK(s->frames_damaged > 0);
  check_accounting(&f, s);
  CHECK(f.dec.c.integrity_failures > 0);
  /* the same seed gives the same losses */
  uint64_t lost = s->lost, flips = s->flipped_bits;
  run(&c, 45, 0.08, 60, &f);
  CHECK_EQ_INT(radio.d[SIM_RADIO_DOWN].st.lost, lost);
  CHECK_EQ_INT(radio.d[SIM_RADIO_DOWN].st.flipped_bits, flips);
}

/* heavy losses with idle delimiters: a lost delimiter, a 0x00 later on
 * still ends the frame, and the accounting must follow */
static void test_idle_delimiters(void) {
  sim_radio_cfg c;
  sim_radio_cfg_default(&c);
  c.byte_loss = 0.03;
  c.ber = 5e-4;
  far_end f;
  lead_zero = 1;
  for (int len = 20; len <= 74; len += 27) { /* TEXT frames: up to 76 bytes */
    run(&c, len, 0, 40, &f);                 /* back to back: overflow too */
    const sim_radio_stats *s = &radio.d[SIM_RADIO_DOWN].st;
    CHECK(s->overflow > 0 && s->lost > 0 && s->corrupted > 0);
    check_accounting(&f, s);
    run(&c, len, 0.06, 40, &f);
    check_accounting(&f, &radio.d[SIM_RADIO_DOWN].st);
  }
  lead_zero = 0;
}

static void test_dropouts(void) {
  sim_radio_cfg c;
  sim_radio_cfg_default(&c);
  c.dropout_every_s = 5;
  c.dropout_len_s = 0.5;
  CHECK(sim_radio_cfg_check(&c) == NULL);
  CHECK(sim_radio_in_dropout(&c, 5.2));
  CHECK(!sim_radio_in_dropout(&c, 5.6));
  CHECK(!sim_radio_in_dropout(&c, 4.9));
  far_end f;
  run(&c, 40, 0.1, 30, &f);
  const sim_radio_stats *s = &radio.d[SIM_RADIO_DOWN].st;
  /* five dropouts of 0.5 s at 10 frames/s: about 5 frames each */
  CHECK(s->dropout_packets >= 25 && s->dropout_packets <= 35);
  CHECK_EQ_INT(s->lost + s->corrupted + s->overflow, 0);
  check_accounting(&f, s);
  c.dropout_len_s = 0;
  CHECK(sim_radio_cfg_check(&c) != NULL);
}

static void test_half_duplex(void) {
  sim_radio_cfg c;
  sim_radio_cfg_default(&c);
  sim_radio_init(&radio, &c, 1);
  /* both ends send 64 bytes at once: the packets go one after the other */
  for (int i = 0; i < 64; i++) {
    sim_radio_input(&radio, SIM_RADIO_DOWN, 0, 0x55);
    sim_radio_input(&radio, SIM_RADIO_UP, 0, 0xAA);
  }
  double air = 72 * 10 / 9600.0;
  uint8_t b[128];
  sim_radio_advance(&radio, air + 0.0005);
  int down = sim_radio_output(&radio, SIM_RADIO_DOWN, air + 0.01, b, sizeof b);
  int up = sim_radio_output(&radio, SIM_RADIO_UP, air + 0.01, b, sizeof b);
  CHECK_EQ_INT(down + up, 9); /* one packet landed, its bytes leaving the UART */
  sim_radio_advance(&radio, 2 * air + 0.001 + 0.1);
  up += sim_radio_output(&radio, SIM_RADIO_UP, 1, b, sizeof b);
  down += sim_radio_output(&radio, SIM_RADIO_DOWN, 1, b, sizeof b);
  CHECK_EQ_INT(up, 64);
  CHECK_EQ_INT(down, 64);
  CHECK(radio.d[0].st.packets == 1 && radio.d[1].st.packets == 1);
}

int main(void) {
  test_clean();
  test_overflow();
  test_loss_and_errors();
  test_idle_delimiters();
  test_dropouts();
  test_half_duplex();
  return sim_test_done("test-sim-radio");
}
