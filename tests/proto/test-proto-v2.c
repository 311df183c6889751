/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Version 2's IMU and MAG coding (docs/protocol.md, section 7): exact while
 * every channel's differences fit its cap, coarsened within the stated
 * bounds beyond (the gyro sums' running total too), never larger than
 * rs_v2_frame_size_max, the overflow mark always exact; every value the
 * decoder refuses; version 1 and 2 frames in one stream; the budget.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "proto-gen.h"
#include "rs_wire_private.h"

static int32_t limit_of(unsigned w) { return w ? (1 << (w - 1)) - 1 : 0; }

/* the channels' code bytes (width | shift << 4) the encoder chose for m */
static void codes_of(const rs_msg *m, uint8_t code[RS_V2_IMU_CHANNELS]) {
  uint8_t p[RS_PAYLOAD_MAX];
  rs_v1_put_payload(p, m, 1);
  rs_v2_put(p, m);
  size_t at = m->type == RS_MSG_IMU ? RS_IMU_HEAD_LEN + RS_IMU_BLOCK_LEN
                                    : RS_MAG_HEAD_LEN + RS_MAG_SAMPLE_LEN;
  int nc = m->type == RS_MSG_IMU ? 6 : 3,
      k = m->type == RS_MSG_IMU ? m->u.imu.count : m->u.mag.count;
  CHECK(p[at] == k - 1);
  for (int c = 0; c < nc; c++)
    code[c] = k >= 2 ? p[at + 1 + c] : 0;
}

static size_t enc2(const rs_msg *m, uint8_t *f) {
  size_t n = rs_encode_v(m, RS_PROTO_V2, f, RS_FRAME_MAX);
  CHECK(n > 0 && f[n - 1] == 0);
  CHECK(rs_frame_version(f, n - 1) == RS_PROTO_V2);
  return n;
}

static void dec(const uint8_t *f, size_t n, rs_msg *d) {
  rs_frame_result r = rs_frame_decode(f, n - 1, d);
  if (r != RS_FRAME_OK) {
    fprintf(stderr, "refused: %s\n", rs_frame_result_name(r));
    exit(1);
  }
}

static int count_of(const rs_msg *m) {
  return m->type == RS_MSG_IMU ? m->u.imu.count : m->u.mag.count;
}

static int32_t val(const rs_msg *m, int c, int i) {
  if (m->type == RS_MSG_MAG)
    return m->u.mag.xyz[i][c];
  return c < 3 ? m->u.imu.block[i].acc[c] : m->u.imu.block[i].gyr_sum[c - 3];
}

static unsigned cap_of(const rs_msg *m, int c) {
  return m->type == RS_MSG_MAG ? RS_V2_MAG_BITS_MAX
         : c < 3               ? RS_V2_ACC_BITS_MAX
                               : RS_V2_GYR_BITS_MAX;
}

/* Smooth motion, every difference within the caps: carried exactly. */
static void exact_while_it_fits(void) {
  gen_rng r = {41};
  uint64_t v1_bytes = 0, v2_bytes = 0;
  for (int i = 0; i < 40000; i++) {
    uint8_t type = i % 2 ? RS_MSG_MAG : RS_MSG_IMU;
    rs_msg m, d;
    /* the smallest cap's limit (MAG: one less, the overflow mark is nudged off) */
    gen_msg_smooth(&r, &m, type, (uint16_t)i,
                   type == RS_MSG_IMU ? limit_of(RS_V2_ACC_BITS_MAX)
                                      : limit_of(RS_V2_MAG_BITS_MAX) - 1);
    uint8_t f[RS_FRAME_MAX], g[RS_FRAME_MAX];
    size_t n = enc2(&m, f);
    dec(f, n, &d);
    CHECK(msg_equal(&m, &d));
    CHECK(n <= rs_v2_frame_size_max(type, (uint8_t)count_of(&m)));
    uint8_t code[RS_V2_IMU_CHANNELS];
    codes_of(&m, code);
    for (int c = 0; c < (type == RS_MSG_IMU ? 6 : 3); c++)
      CHECK((code[c] >> 4) == 0); /* no shift anywhere */
    v2_bytes += n;
    v1_bytes += rs_encode(&m, g, sizeof g);
  }
  printf("  smooth IMU and MAG, differences up to the caps: 40000 frames exact, %.1f %% of "
         "version 1's bytes\n",
         100.0 * (double)v2_bytes / (double)v1_bytes);
}

/* The width is the smallest that holds every difference; one past the cap
 * is the first coarsened. */
static void widths_at_the_edges(void) {
  for (int c = 0; c < 9; c++) {
    uint8_t type = c < 6 ? RS_MSG_IMU : RS_MSG_MAG;
    int ch = c < 6 ? c : c - 6;
    for (int32_t d = -2100; d <= 2100; d++) {
      rs_msg m;
      memset(&m, 0, sizeof m);
      m.type = type;
      if (type == RS_MSG_IMU)
        m.u.imu.n = 10, m.u.imu.count = 3;
      else
        m.u.mag.count = 3;
      /* values 0, d, 0 on one channel: differences d and -d */
      if (type == RS_MSG_MAG)
        m.u.mag.xyz[1][ch] = (int16_t)d;
      else if (ch < 3)
        m.u.imu.block[1].acc[ch] = (int16_t)d;
      else
        m.u.imu.block[1].gyr_sum[ch - 3] = d;
      if (type == RS_MSG_MAG && d == RS_MAG_OVERFLOW)
        continue;
      uint8_t code[RS_V2_IMU_CHANNELS];
      codes_of(&m, code);
      unsigned w = code[ch] & 15u, s = code[ch] >> 4, cap = cap_of(&m, ch);
      int32_t ad = d < 0 ? -d : d;
      unsigned want = 0;
      while (limit_of(want) < ad)
        want++;
      if (want <= cap) {
        CHECK(w == want && s == 0);
      } else {
        CHECK(w == cap && s >= 1);
        /* the smallest shift with two steps of headroom */
        CHECK(ad <= (limit_of(cap) - 2) * (1 << s));
        CHECK(ad > (limit_of(cap) - 2) * (1 << (s - 1)));
      }
      uint8_t f[RS_FRAME_MAX];
      rs_msg back;
      dec(f, enc2(&m, f), &back);
      int32_t err = val(&back, ch, 1) - d;
      CHECK(err <= (s ? 1 << (s - 1) : 0) && -err <= (s ? 1 << (s - 1) : 0));
    }
  }
  printf(
      "  widths: smallest exact width up to the cap, then the smallest shift, on every channel\n");
}

/*
 * Any values at all (random over the whole range, so most channels are
 * coarsened): each value within 2^(s-1) of the truth (the gyro sums
 * within 2^s, their running total within 2^(s-1)), the overflow mark
 * exact, never larger than rs_v2_frame_size_max, which a frame of every
 * channel at its cap meets exactly.
 */
static void bounded_when_coarsened(void) {
  gen_rng r = {43};
  uint32_t frames = 0, coarsened = 0, at_max = 0, escapes = 0;
  int shift_seen[16] = {0};
  for (int i = 0; i < 60000; i++) {
    uint8_t type = i % 2 ? RS_MSG_MAG : RS_MSG_IMU;
    rs_msg m, d;
    if (i % 3 == 0)
      gen_msg(&r, &m, type, (uint16_t)i);
    else /* large steps: a few bits past the caps */
      gen_msg_smooth(&r, &m, type, (uint16_t)i, 1 << (9 + gen_below(&r, 8)));
    if (type == RS_MSG_MAG && i % 5 == 0) /* overflow marks here and there */
      for (int k = 0; k < m.u.mag.count; k++)
        if (gen_below(&r, 3) == 0)
          m.u.mag.xyz[k][gen_below(&r, 3)] = RS_MAG_OVERFLOW;
    uint8_t f[RS_FRAME_MAX];
    size_t n = enc2(&m, f);
    dec(f, n, &d);
    int k = count_of(&m), nc = type == RS_MSG_IMU ? 6 : 3;
    CHECK(count_of(&d) == k);
    size_t max = rs_v2_frame_size_max(type, (uint8_t)k);
    CHECK(n <= max);
    uint8_t code[RS_V2_IMU_CHANNELS];
    codes_of(&m, code);
    int all_cap = k >= 2;
    for (int c = 0; c < nc; c++) {
      unsigned s = code[c] >> 4;
      all_cap &= (code[c] & 15u) == cap_of(&m, c);
      coarsened += s > 0;
      shift_seen[s]++;
      int32_t half = s ? 1 << (s - 1) : 0, total = 0;
      CHECK(val(&d, c, 0) == val(&m, c, 0)); /* element 0 is exact */
      for (int j = 1; j < k; j++) {
        int32_t x = val(&m, c, j), y = val(&d, c, j), e = x - y;
        if (type == RS_MSG_MAG && x == RS_MAG_OVERFLOW) {
          CHECK(y == RS_MAG_OVERFLOW);
          escapes++;
          continue;
        }
        if (type == RS_MSG_IMU && c >= 3) {
          total += e;
          CHECK(e <= 2 * half && -e <= 2 * half);
          CHECK(total <= half && -total <= half);
        } else {
          CHECK(e <= half && -e <= half);
        }
      }
    }
    if (all_cap) {
      CHECK(n == max);
      at_max++;
    }
    frames++;
  }
  printf("  any values: %u frames, %u channels coarsened (shifts", frames, coarsened);
  for (int s = 1; s < 16; s++)
    if (shift_seen[s])
      printf(" %d:%d", s, shift_seen[s]);
  printf("), all within 2^(s-1); %u overflow marks exact; %u frames at the size bound\n", escapes,
         at_max);
}

/* An HMC5883L's readings are -2048..2047: coarsened values never land on
 * its overflow mark, whatever the jumps. */
static void hmc_never_fakes_an_overflow(void) {
  gen_rng r = {47};
  uint32_t coarse = 0;
  for (int i = 0; i < 100000; i++) {
    rs_msg m, d;
    gen_msg(&r, &m, RS_MSG_MAG, (uint16_t)i);
    m.u.mag.chip = RS_MAG_CHIP_HMC5883L;
    m.u.mag.gain = (uint8_t)gen_below(&r, 8);
    for (int k = 0; k < m.u.mag.count; k++)
      for (int a = 0; a < 3; a++)
        m.u.mag.xyz[k][a] = gen_below(&r, 8) == 0 ? RS_MAG_OVERFLOW
                                                  : (int16_t)((int32_t)gen_below(&r, 4096) - 2048);
    uint8_t f[RS_FRAME_MAX];
    dec(f, enc2(&m, f), &d);
    for (int k = 0; k < m.u.mag.count; k++)
      for (int a = 0; a < 3; a++)
        CHECK((d.u.mag.xyz[k][a] == RS_MAG_OVERFLOW) == (m.u.mag.xyz[k][a] == RS_MAG_OVERFLOW));
    uint8_t code[RS_V2_IMU_CHANNELS];
    codes_of(&m, code);
    for (int a = 0; a < 3; a++) {
      CHECK((code[a] >> 4) <= 5);
      coarse += (code[a] >> 4) > 0;
    }
  }
  printf("  HMC5883L readings with overflow marks: 100000 frames (%u channels coarsened), every "
         "mark and only the marks read back as overflows\n",
         coarse);
}

/* ---- refusals ---------------------------------------------------------- */

/* a version 2 frame of this body (type, seq, payload) with codes and CRC right */
static rs_frame_result refuse(const uint8_t *body, size_t len) {
  uint8_t f[RS_FRAME_MAX];
  size_t n = rs_frame_encode_v(body, len, RS_PROTO_V2, f, sizeof f);
  CHECK(n > 0);
  rs_msg d;
  return rs_frame_decode(f, n - 1, &d);
}

/* the body of m in version 2 */
static size_t body_of(const rs_msg *m, uint8_t *body) {
  body[0] = m->type;
  body[1] = (uint8_t)m->seq;
  body[2] = (uint8_t)(m->seq >> 8);
  rs_v1_put_payload(body + 3, m, 1);
  return 3 + rs_v2_put(body + 3, m);
}

static void refusals(void) {
  gen_rng r = {53};
  rs_msg m;
  static uint8_t b[RS_BODY_MAX + 8];
  /* an IMU frame of 3 blocks: count byte at 3 + 23, codes after it */
  gen_msg_smooth(&r, &m, RS_MSG_IMU, 9, 100);
  m.u.imu.count = 3;
  size_t n = body_of(&m, b), cnt = 3 + RS_IMU_HEAD_LEN + RS_IMU_BLOCK_LEN;
  CHECK(refuse(b, n) == RS_FRAME_OK);
  CHECK(b[cnt] == 2);
  uint8_t keep = b[cnt];
  b[cnt] |= 0x08; /* a spare bit of the count byte */
  CHECK(refuse(b, n) == RS_FRAME_PAYLOAD);
  b[cnt] = keep;
  /* a width past the cap (acc 9, gyro 11), the length to match it */
  for (int c = 0; c < 6; c++) {
    uint8_t save[RS_BODY_MAX + 8];
    memcpy(save, b, sizeof save);
    unsigned cap = c < 3 ? RS_V2_ACC_BITS_MAX : RS_V2_GYR_BITS_MAX;
    for (unsigned w = cap; w <= cap + 1; w++) {
      b[cnt + 1 + c] = (uint8_t)w; /* no shift */
      size_t bits = 0;
      for (int k = 0; k < 6; k++)
        bits += b[cnt + 1 + k] & 15u;
      size_t len = cnt + 1 + 6 + (2 * bits + 7) / 8;
      memset(b + cnt + 7, 0, sizeof b - cnt - 7); /* differences all 0 */
      CHECK(refuse(b, len) == (w == cap ? RS_FRAME_OK : RS_FRAME_PAYLOAD));
    }
    memcpy(b, save, sizeof save);
  }
  CHECK(refuse(b, n) == RS_FRAME_OK);
  /* one byte more or less */
  b[n] = 0;
  CHECK(refuse(b, n + 1) == RS_FRAME_PAYLOAD);
  CHECK(refuse(b, n - 1) == RS_FRAME_PAYLOAD);
  /* no count byte at all (version 1's layout of one block in a version 2 frame) */
  CHECK(refuse(b, cnt) == RS_FRAME_PAYLOAD);
  /* n = 0 as in version 1 */
  b[3 + 6] = 0;
  CHECK(refuse(b, n) == RS_FRAME_PAYLOAD);

  /* padding bits must be zero: a frame whose differences end inside a byte */
  memset(&m, 0, sizeof m);
  m.type = RS_MSG_MAG;
  m.u.mag.count = 2;
  m.u.mag.xyz[1][0] = 1; /* widths 2, 0, 0: 2 bits, 6 of padding */
  n = body_of(&m, b);
  CHECK(refuse(b, n) == RS_FRAME_OK);
  b[n - 1] |= 0x80;
  CHECK(refuse(b, n) == RS_FRAME_PAYLOAD);
  b[n - 1] &= 0x7F;
  /* the escape code is MAG's: the same code in an IMU channel is refused */
  memset(&m, 0, sizeof m);
  m.type = RS_MSG_IMU;
  m.u.imu.n = 1;
  m.u.imu.count = 2;
  m.u.imu.block[1].acc[0] = 1; /* acc x width 2, code +1 = 01 */
  n = body_of(&m, b);
  CHECK(refuse(b, n) == RS_FRAME_OK);
  b[n - 1] = 0x02; /* code 10: the most negative, the escape */
  CHECK(refuse(b, n) == RS_FRAME_PAYLOAD);
  /* the same in a MAG channel: the overflow mark */
  memset(&m, 0, sizeof m);
  m.type = RS_MSG_MAG;
  m.u.mag.count = 2;
  m.u.mag.xyz[1][0] = RS_MAG_OVERFLOW;
  n = body_of(&m, b);
  CHECK(refuse(b, n) == RS_FRAME_OK);
  CHECK(b[n - 4] == 1 && b[n - 3] == 0 && b[n - 2] == 0); /* x one bit wide, y and z none */
  CHECK(b[n - 1] == 1); /* the one-bit code 1 (-1, the most negative): the mark */
  /* a QMC5883L gain code of 2 is refused as in version 1 */
  memset(&m, 0, sizeof m);
  m.type = RS_MSG_MAG;
  m.u.mag.count = 2;
  m.u.mag.chip = RS_MAG_CHIP_QMC5883L;
  n = body_of(&m, b);
  CHECK(refuse(b, n) == RS_FRAME_OK);
  b[3 + 5] |= 2;
  CHECK(refuse(b, n) == RS_FRAME_PAYLOAD);
  printf("  refused: spare count bits, widths past the caps, lengths, padding, IMU escapes, "
         "version 1's value rules\n");
}

/* ---- both versions in one stream ---------------------------------------- */

static void mixed_stream(void) {
  gen_rng r = {59};
  static uint8_t s[4000 * RS_FRAME_MAX];
  static rs_msg sent[4000];
  size_t len = 0;
  uint32_t lost = 0, n = 0;
  for (uint32_t i = 0; i < 4000; i++) {
    if (i % 97 == 50) { /* a frame never sent: counted lost */
      lost++;
      continue;
    }
    rs_msg m;
    gen_msg_smooth(&r, &m, i % 3 ? RS_MSG_IMU : RS_MSG_MAG, (uint16_t)i, 300);
    if (i % 7 == 0)
      gen_msg(&r, &m, 0, (uint16_t)i);
    uint8_t v = (uint8_t)(i % 2 ? RS_PROTO_V2 : RS_PROTO_V1);
    size_t k = rs_encode_v(&m, v, s + len, sizeof s - len);
    CHECK(k > 0);
    rs_frame_decode(s + len, k - 1, &sent[n++]);
    len += k;
  }
  rs_decoder d;
  static uint8_t buf[RS_FRAME_INNER_MAX];
  rs_decoder_init(&d, buf, sizeof buf);
  uint32_t got_n = 0;
  for (size_t at = 0; at < len;) {
    rs_msg m;
    int got;
    at += rs_decoder_feed(&d, s + at, len - at, &m, &got);
    if (got) {
      CHECK(got_n < n && msg_equal(&m, &sent[got_n]));
      got_n++;
    }
  }
  CHECK(got_n == n && d.c.frames_ok == n && d.c.lost_frames == lost && d.c.integrity_failures == 0);
  printf("  versions 1 and 2 alternating in one stream: %u frames decoded, %u counted lost\n", n,
         lost);
}

/* ---- the golden frame and the budget ------------------------------------- */

static void golden_frame(void) {
  static const uint8_t frame[] = {
#include "golden-v2.inc"
  };
  rs_msg d;
  CHECK(rs_frame_version(frame, sizeof frame - 1) == RS_PROTO_V2);
  CHECK(rs_frame_decode(frame, sizeof frame - 1, &d) == RS_FRAME_OK);
  CHECK(d.type == RS_MSG_IMU && d.seq == 514 && d.u.imu.count == 4 && d.u.imu.n == 5);
  static const int16_t acc[4][3] = {
      {120, -340, 8190}, {131, -352, 8187}, {125, -349, 8201}, {117, -337, 8196}};
  static const int32_t gyr[4][3] = {
      {-655, 12, 3275}, {-640, 9, 3340}, {-610, 15, 3411}, {-598, 11, 3466}};
  for (int i = 0; i < 4; i++)
    for (int a = 0; a < 3; a++)
      CHECK(d.u.imu.block[i].acc[a] == acc[i][a] && d.u.imu.block[i].gyr_sum[a] == gyr[i][a]);
}

static void budget(void) {
  /* 40 blocks and 40 magnetometer samples a second, 8 to a frame, STATUS
   * every 5 s, at the largest frames */
  rs_rates nine = {.imu_n = 5, .imu_k = 8, .mag_period_ms = 25, .mag_k = 8, .status_period_ds = 50};
  size_t imu = rs_v2_frame_size_max(RS_MSG_IMU, 8), mag = rs_v2_frame_size_max(RS_MSG_MAG, 8);
  CHECK(imu == 11 + 23 + 1 + 6 + (7 * 60 + 7) / 8 && imu == 94);
  CHECK(mag == 11 + 12 + 1 + 3 + (7 * 27 + 7) / 8 && mag == 51);
  CHECK(rs_v2_frame_size_max(RS_MSG_IMU, 1) == 11 + 23 + 1);
  CHECK(rs_v2_frame_size_max(RS_MSG_MAG, 1) == 11 + 12 + 1);
  CHECK(rs_v2_frame_size_max(RS_MSG_IMU, 9) == 0 && rs_v2_frame_size_max(RS_MSG_RANGE, 1) == 0);
  uint32_t d2 = rs_rates_dbytes_per_s_v(&nine, 5000, RS_PROTO_V2);
  CHECK(d2 == 94 * 10000000u / 200000u + 51 * 10000u / 200u + 60 * 100u / 50u);
  CHECK(rs_rates_check_v(&nine, 5000, 9600, RS_LINK_MAX_LOAD_PM, RS_PROTO_V2) == RS_ACK_OK);
  CHECK(rs_rates_check_v(&nine, 5000, 9600, RS_LINK_MAX_LOAD_PM, RS_PROTO_V1) ==
        RS_ACK_OVER_BUDGET);
  CHECK(rs_rates_dbytes_per_s_v(&nine, 5000, RS_PROTO_V1) == rs_rates_dbytes_per_s(&nine, 5000));
  rs_rates def;
  rs_rates_default(&def);
  CHECK(rs_rates_dbytes_per_s(&def, 5000) == 7441);
  printf("  budget: 40 + 40 nine-axis samples a second fit 80 %% of 9600 bps in version 2 (%u "
         "per mille), not in version 1 (%u)\n",
         rs_rates_load_pm_v(&nine, 5000, 9600, RS_PROTO_V2),
         rs_rates_load_pm_v(&nine, 5000, 9600, RS_PROTO_V1));
}

int main(void) {
  printf("version 2:\n");
  exact_while_it_fits();
  widths_at_the_edges();
  bounded_when_coarsened();
  hmc_never_fakes_an_overflow();
  refusals();
  mixed_stream();
  golden_frame();
  budget();
  printf("v2: ok\n");
  return 0;
}
