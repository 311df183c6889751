/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Every message type survives encode → frame → streaming decode. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "proto-gen.h"

static void explicit_imu(void) {
  rs_msg m;
  memset(&m, 0, sizeof m);
  m.type = RS_MSG_IMU;
  m.seq = 0x1234;
  rs_imu *x = &m.u.imu;
  x->t_us = 0xDEADBEEF;
  x->period_us = 5000;
  x->n = 10;
  x->accel_fs = RS_ACCEL_FS_8G;
  x->gyro_fs = RS_GYRO_FS_1000;
  x->dlpf = 3;
  x->held = 1;
  x->count = 2;
  x->block[0].acc[0] = -16384;
  x->block[0].acc[2] = 32767;
  x->block[0].gyr_sum[0] = -8388608;
  x->block[0].gyr_sum[1] = 8388607;
  x->block[1].gyr_sum[2] = -1;
  uint8_t f[RS_FRAME_MAX];
  size_t n = rs_encode(&m, f, sizeof f);
  CHECK(n == RS_FRAME_SIZE(RS_IMU_HEAD_LEN + 2 * RS_IMU_BLOCK_LEN));
  CHECK(f[n - 1] == 0);
  rs_msg d;
  CHECK(rs_frame_decode(f, n - 1, &d) == RS_FRAME_OK);
  CHECK(d.type == RS_MSG_IMU && d.seq == 0x1234 && !d.restart);
  CHECK(d.u.imu.t_us == 0xDEADBEEF && d.u.imu.period_us == 5000 && d.u.imu.n == 10);
  CHECK(d.u.imu.accel_fs == RS_ACCEL_FS_8G && d.u.imu.gyro_fs == RS_GYRO_FS_1000);
  CHECK(d.u.imu.dlpf == 3 && d.u.imu.held == 1 && d.u.imu.count == 2);
  CHECK(d.u.imu.block[0].acc[0] == -16384 && d.u.imu.block[0].acc[2] == 32767);
  CHECK(d.u.imu.block[0].gyr_sum[0] == -8388608 && d.u.imu.block[0].gyr_sum[1] == 8388607);
  CHECK(d.u.imu.block[1].gyr_sum[2] == -1 && d.u.imu.block[1].acc[1] == 0);
}

static void explicit_others(void) {
  rs_msg m, d;
  uint8_t f[RS_FRAME_MAX];
  memset(&m, 0, sizeof m);
  m.type = RS_MSG_MAG;
  m.restart = 1;
  m.seq = 7;
  m.u.mag.count = 1;
  m.u.mag.gain = 5;
  m.u.mag.rate = 4;
  m.u.mag.overflow = 1;
  m.u.mag.xyz[0][0] = RS_MAG_OVERFLOW;
  m.u.mag.xyz[0][1] = 452;
  m.u.mag.xyz[0][2] = -421;
  size_t n = rs_encode(&m, f, sizeof f);
  CHECK(n && rs_frame_decode(f, n - 1, &d) == RS_FRAME_OK);
  CHECK(d.restart == 1 && d.seq == 7 && d.u.mag.gain == 5 && d.u.mag.rate == 4);
  CHECK(d.u.mag.overflow == 1 && d.u.mag.chip == RS_MAG_CHIP_HMC5883L);
  CHECK(d.u.mag.xyz[0][0] == -4096 && d.u.mag.xyz[0][1] == 452 && d.u.mag.xyz[0][2] == -421);

  memset(&m, 0, sizeof m);
  m.type = RS_MSG_CMD;
  m.u.cmd.cmd = RS_CMD_SET_RATES;
  rs_rates_default(&m.u.cmd.rates);
  n = rs_encode(&m, f, sizeof f);
  CHECK(n == RS_FRAME_SIZE(8));
  CHECK(rs_frame_decode(f, n - 1, &d) == RS_FRAME_OK);
  CHECK(d.u.cmd.cmd == RS_CMD_SET_RATES && d.u.cmd.rates.imu_n == 10 &&
        d.u.cmd.rates.mag_period_ms == 67 && d.u.cmd.rates.status_period_ds == 10);

  memset(&m, 0, sizeof m);
  m.type = RS_MSG_ACK;
  m.u.ack.cmd_seq = 99;
  m.u.ack.cmd = RS_CMD_PING;
  m.u.ack.token = 0xA5A5F00Du;
  n = rs_encode(&m, f, sizeof f);
  CHECK(n && rs_frame_decode(f, n - 1, &d) == RS_FRAME_OK);
  CHECK(d.u.ack.cmd_seq == 99 && d.u.ack.token == 0xA5A5F00Du && d.u.ack.result == RS_ACK_OK);

  /* an unknown command still decodes, so the rig can answer "unknown" */
  memset(&m, 0, sizeof m);
  uint8_t body[] = {RS_MSG_CMD, 1, 0, 200, 1, 2};
  n = rs_frame_encode(body, sizeof body, f, sizeof f);
  CHECK(n && rs_frame_decode(f, n - 1, &d) == RS_FRAME_OK && d.u.cmd.cmd == 200);
}

static void invalid_messages(void) {
  rs_msg m;
  uint8_t f[RS_FRAME_MAX];
  gen_rng r = {1};
  gen_msg(&r, &m, RS_MSG_IMU, 1);
  m.u.imu.count = 0;
  CHECK(rs_encode(&m, f, sizeof f) == 0);
  m.u.imu.count = RS_IMU_BLOCKS_MAX + 1;
  CHECK(rs_encode(&m, f, sizeof f) == 0);
  m.u.imu.count = 1;
  m.u.imu.block[0].gyr_sum[1] = 1 << 23;
  CHECK(rs_encode(&m, f, sizeof f) == 0);
  m.u.imu.block[0].gyr_sum[1] = 0;
  CHECK(rs_encode(&m, f, sizeof f) != 0);
  CHECK(rs_encode(&m, f, RS_FRAME_SIZE(RS_IMU_HEAD_LEN + RS_IMU_BLOCK_LEN) - 1) == 0);
  CHECK(rs_encode(&m, f, RS_FRAME_SIZE(RS_IMU_HEAD_LEN + RS_IMU_BLOCK_LEN)) != 0);
  gen_msg(&r, &m, RS_MSG_TEXT, 1);
  m.u.text.len = 0;
  CHECK(rs_encode(&m, f, sizeof f) == 0);
  m.u.text.len = RS_TEXT_MAX + 1;
  CHECK(rs_encode(&m, f, sizeof f) == 0);
  m.type = 9;
  CHECK(rs_encode(&m, f, sizeof f) == 0);
  /* a body of the wrong length for its type is refused after the checks */
  uint8_t body[] = {RS_MSG_STATUS, 0, 0, 1, 2, 3};
  size_t n = rs_frame_encode(body, sizeof body, f, sizeof f);
  CHECK(n && rs_frame_decode(f, n - 1, &m) == RS_FRAME_PAYLOAD);
  uint8_t body2[] = {0x0E, 0, 0, 1};
  n = rs_frame_encode(body2, sizeof body2, f, sizeof f);
  CHECK(n && rs_frame_decode(f, n - 1, &m) == RS_FRAME_TYPE);
}

static void random_roundtrips(void) {
  gen_rng r = {7};
  rs_decoder dec;
  static uint8_t dbuf[RS_FRAME_INNER_MAX];
  rs_decoder_init(&dec, dbuf, sizeof dbuf);
  uint32_t sent = 0;
  for (uint8_t type = 1; type < RS_MSG_TYPE_COUNT; type++) {
    for (int i = 0; i < 3000; i++) {
      rs_msg m, d;
      gen_msg(&r, &m, type, (uint16_t)(1000 + sent));
      uint8_t f[RS_FRAME_MAX];
      size_t n = rs_encode(&m, f, sizeof f);
      CHECK(n == RS_FRAME_SIZE(rs_payload_len(&m)));
      for (size_t k = 0; k + 1 < n; k++)
        CHECK(f[k] != 0);
      CHECK(f[n - 1] == 0);
      /* feed in random chunks */
      size_t at = 0;
      int got = 0;
      while (at < n) {
        size_t chunk = 1 + gen_below(&r, 40);
        if (chunk > n - at)
          chunk = n - at;
        size_t used = rs_decoder_feed(&dec, f + at, chunk, &d, &got);
        at += used;
        if (got)
          break;
      }
      CHECK(got && at == n);
      CHECK(d.type == type && d.seq == m.seq && msg_equal(&m, &d));
      sent++;
    }
  }
  CHECK(dec.c.frames_ok == sent && dec.c.integrity_failures == 0 && dec.c.lost_frames == 0);
  CHECK(dec.c.bytes_discarded == 0);
}

/* A stream split into two chunks at every offset decodes the same. */
static void split_everywhere(void) {
  gen_rng r = {11};
  static uint8_t stream[50 * RS_FRAME_MAX];
  rs_msg sent[50];
  size_t len = 0;
  for (int i = 0; i < 50; i++) {
    gen_msg(&r, &sent[i], 0, (uint16_t)(300 + i));
    len += rs_encode(&sent[i], stream + len, sizeof stream - len);
  }
  for (size_t split = 0; split <= len; split++) {
    rs_decoder dec;
    static uint8_t dbuf[RS_FRAME_INNER_MAX];
    rs_decoder_init(&dec, dbuf, sizeof dbuf);
    int k = 0;
    const uint8_t *parts[2] = {stream, stream + split};
    size_t plen[2] = {split, len - split};
    for (int p = 0; p < 2; p++) {
      size_t at = 0;
      while (at < plen[p]) {
        rs_msg d;
        int got;
        at += rs_decoder_feed(&dec, parts[p] + at, plen[p] - at, &d, &got);
        if (got) {
          CHECK(k < 50 && msg_equal(&d, &sent[k]));
          k++;
        }
      }
    }
    CHECK(k == 50 && dec.c.frames_ok == 50 && dec.c.bytes_in == len);
  }
}

static void push_frame(rs_decoder *dec, const rs_msg *m, int *got_out) {
  uint8_t f[RS_FRAME_MAX];
  size_t n = rs_encode(m, f, sizeof f);
  rs_msg d;
  int got = 0;
  for (size_t i = 0; i < n; i++)
    if (rs_decoder_push(dec, f[i], &d))
      got = 1;
  *got_out = got;
}

static void sequence_accounting(void) {
  gen_rng r = {3};
  rs_decoder dec;
  static uint8_t dbuf[RS_FRAME_INNER_MAX];
  rs_decoder_init(&dec, dbuf, sizeof dbuf);
  rs_msg m;
  int got;
  uint32_t expect_lost = 0;
  /* boot A: frames 0..999, every 7th lost */
  for (uint32_t s = 0; s < 1000; s++) {
    if (s % 7 == 3) {
      expect_lost++;
      continue;
    }
    gen_msg(&r, &m, 0, (uint16_t)s);
    push_frame(&dec, &m, &got);
    CHECK(got);
  }
  /* the first frame's RESTART is the boot the receiver saw start, not a
   * restart it saw happen */
  CHECK(dec.c.lost_frames == expect_lost && dec.c.restarts == 0);
  /* boot B: the first 5 frames lost, then through a 16-bit wrap */
  for (uint32_t s = 5; s < 70000; s++) {
    if (s % 1000 == 17) {
      expect_lost++;
      continue;
    }
    gen_msg(&r, &m, RS_MSG_ACK, (uint16_t)s);
    m.restart = s < RS_RESTART_WINDOW;
    push_frame(&dec, &m, &got);
    CHECK(got);
  }
  expect_lost += 5;
  CHECK(dec.c.lost_frames == expect_lost && dec.c.restarts == 1);
  /* boot C right after, within B's restart window is impossible here;
   * a boot whose frame 0 was lost but frame 1 arrived */
  gen_msg(&r, &m, RS_MSG_ACK, 1);
  push_frame(&dec, &m, &got);
  CHECK(got && dec.c.restarts == 2 && dec.c.lost_frames == expect_lost + 1);
  /* a new link forgets history */
  rs_decoder_reset_seq(&dec);
  gen_msg(&r, &m, RS_MSG_ACK, 40000);
  m.restart = 0;
  push_frame(&dec, &m, &got);
  CHECK(got && dec.c.lost_frames == expect_lost + 1);
}

/* A frame captured from v1: old logs must keep decoding to the same values. */
static void golden_frame(void) {
  static const uint8_t frame[] = {
#include "golden-v1.inc"
  };
  rs_msg d;
  CHECK(rs_frame_decode(frame, sizeof frame - 1, &d) == RS_FRAME_OK);
  CHECK(d.type == RS_MSG_IMU && d.seq == 513 && d.restart == 0);
  CHECK(d.u.imu.t_us == 123456789u && d.u.imu.period_us == 5000 && d.u.imu.n == 10);
  CHECK(d.u.imu.accel_fs == RS_ACCEL_FS_2G && d.u.imu.gyro_fs == RS_GYRO_FS_250);
  CHECK(d.u.imu.dlpf == 3 && d.u.imu.count == 1);
  CHECK(d.u.imu.block[0].acc[0] == 120 && d.u.imu.block[0].acc[1] == -340 &&
        d.u.imu.block[0].acc[2] == 16390);
  CHECK(d.u.imu.block[0].gyr_sum[0] == -1310 && d.u.imu.block[0].gyr_sum[1] == 0 &&
        d.u.imu.block[0].gyr_sum[2] == 655360);
}

/* feed() (runs copied at once) and push() (byte by byte) agree exactly on
 * damaged streams, small buffers included. */
static void feed_equals_push(void) {
  gen_rng r = {21};
  static uint8_t s[200000];
  for (int round = 0; round < 40; round++) {
    size_t len = 0;
    while (len + 2 * RS_FRAME_MAX < sizeof s) {
      rs_msg m;
      gen_msg(&r, &m, 0, (uint16_t)len);
      size_t n = rs_encode(&m, s + len, sizeof s - len);
      for (int k = (int)gen_below(&r, 3); k > 0; k--) /* damage */
        s[len + gen_below(&r, (uint32_t)n)] ^= (uint8_t)(1u << gen_below(&r, 8));
      len += n;
      if (gen_below(&r, 8) == 0) /* garbage, sometimes long */
        for (uint32_t g = gen_below(&r, 600); g > 0; g--)
          s[len++] = (uint8_t)gen_u32(&r);
    }
    uint16_t cap = round % 2 ? RS_FRAME_INNER_MAX : 32;
    static uint8_t ba[RS_FRAME_INNER_MAX], bb[RS_FRAME_INNER_MAX];
    rs_decoder a, b;
    rs_decoder_init(&a, ba, cap);
    rs_decoder_init(&b, bb, cap);
    uint32_t na = 0, nb = 0;
    uint64_t ha = 0, hb = 0;
    size_t at = 0;
    while (at < len) {
      size_t chunk = 1 + gen_below(&r, 900);
      if (chunk > len - at)
        chunk = len - at;
      size_t pos = 0;
      while (pos < chunk) {
        rs_msg m;
        int got;
        pos += rs_decoder_feed(&a, s + at + pos, chunk - pos, &m, &got);
        if (got)
          ha = ha * 31 + m.seq + 7 * m.type, na++;
      }
      at += chunk;
    }
    for (size_t i = 0; i < len; i++) {
      rs_msg m;
      if (rs_decoder_push(&b, s[i], &m))
        hb = hb * 31 + m.seq + 7 * m.type, nb++;
    }
    CHECK(na == nb && ha == hb);
    CHECK(memcmp(&a.c, &b.c, sizeof a.c) == 0);
    CHECK(a.len == b.len && a.overflow == b.overflow);
    CHECK(a.c.bytes_in == len);
  }
}

int main(void) {
  feed_equals_push();
  explicit_imu();
  explicit_others();
  invalid_messages();
  random_roundtrips();
  split_everywhere();
  sequence_accounting();
  golden_frame();
  printf("roundtrip: ok\n");
  return 0;
}
