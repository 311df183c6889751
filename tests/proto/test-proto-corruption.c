/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The decoder on a corrupted stream. The guarantee under test: every error
 * of up to 3 flipped bits, and every burst of up to 16 bits, inside a frame
 * (its delimiter included) is rejected; each frame is then either decoded
 * exactly or counted lost, and nothing corrupted is ever accepted. Drops,
 * insertions and garbage are checked the same way at scale (there the
 * guarantee is statistical), and the false-accept rate on random garbage
 * is measured and printed. Every check runs on version 1 and version 2
 * frames (version 2's IMU and MAG with a rig's smooth motion, so their
 * frames are the sizes a rig sends).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "proto-gen.h"

/* ---- a fixture: frames A B C E; errors go into B and its delimiter ---- */

typedef struct {
  rs_msg msg[4];
  uint8_t bytes[4 * RS_FRAME_MAX];
  size_t off[5]; /* frame i occupies [off[i], off[i+1]) */
  rs_decoder after_a;
  uint8_t after_a_buf[RS_FRAME_INNER_MAX];
} fixture;

static uint8_t work_buf[RS_FRAME_INNER_MAX];

/* A message of the type (0: any) as a rig of that version sends it, framed
 * at out; *m is what a receiver decodes from it. Returns the frame's length. */
static size_t gen_frame(gen_rng *r, rs_msg *m, uint8_t type, uint16_t seq, uint8_t version,
                        uint8_t *out, size_t cap) {
  gen_msg(r, m, type, seq);
  if (version == RS_PROTO_V2 && (m->type == RS_MSG_IMU || m->type == RS_MSG_MAG))
    gen_msg_smooth(r, m, m->type, seq, 150);
  size_t n = rs_encode_v(m, version, out, cap);
  CHECK(n > 0 && rs_frame_decode(out, n - 1, m) == RS_FRAME_OK);
  return n;
}

static void fixture_make(fixture *fx, gen_rng *r, uint8_t type_b, uint8_t version) {
  size_t len = 0;
  for (int i = 0; i < 4; i++) {
    fx->off[i] = len;
    len += gen_frame(r, &fx->msg[i], i == 1 ? type_b : 0, (uint16_t)(2000 + i), version,
                     fx->bytes + len, sizeof fx->bytes - len);
  }
  fx->off[4] = len;
  rs_decoder_init(&fx->after_a, fx->after_a_buf, sizeof fx->after_a_buf);
  rs_msg d;
  for (size_t i = 0; i < fx->off[1]; i++)
    rs_decoder_push(&fx->after_a, fx->bytes[i], &d);
  CHECK(fx->after_a.c.frames_ok == 1);
}

typedef struct {
  uint64_t trials, b_rejected, c_lost;
} tally;

/* Feed B C E with B's bits in flip[] (bit positions relative to B) flipped. */
static void trial(const fixture *fx, const uint32_t *flip, int nflip, tally *t) {
  uint8_t s[3 * RS_FRAME_MAX];
  size_t n = fx->off[4] - fx->off[1];
  memcpy(s, fx->bytes + fx->off[1], n);
  for (int i = 0; i < nflip; i++)
    s[flip[i] >> 3] ^= (uint8_t)(1u << (flip[i] & 7));
  rs_decoder d = fx->after_a;
  d.buf = work_buf;
  memcpy(work_buf, fx->after_a_buf, d.len);
  int seen[4] = {1, 0, 0, 0};
  for (size_t i = 0; i < n; i++) {
    rs_msg m;
    if (rs_decoder_push(&d, s[i], &m)) {
      int k = (int)m.seq - 2000;
      if (k < 1 || k > 3 || seen[k] || !msg_equal(&m, &fx->msg[k])) {
        fprintf(stderr, "accepted a corrupted frame: %d flips at", nflip);
        for (int j = 0; j < nflip; j++)
          fprintf(stderr, " %u", flip[j]);
        fprintf(stderr, "\n");
        exit(1);
      }
      seen[k] = 1;
    }
  }
  /* E is never touched, so it always arrives and reveals the gaps */
  CHECK(seen[3]);
  int missing = !seen[1] + !seen[2];
  CHECK(d.c.lost_frames == (uint32_t)missing);
  CHECK(d.c.frames_ok == (uint32_t)(4 - missing));
  t->trials++;
  t->b_rejected += !seen[1];
  t->c_lost += !seen[2];
}

/* the B frame's count of elements, if small: a short frame for 3 flips */
static void shorten(fixture *fx, gen_rng *r, uint8_t version) {
  for (int tries = 0; tries < 1000; tries++) {
    fixture_make(fx, r, fx->msg[1].type, version);
    const rs_msg *b = &fx->msg[1];
    if ((b->type == RS_MSG_IMU && b->u.imu.count == 2) ||
        (b->type == RS_MSG_MAG && b->u.mag.count == 2))
      return;
  }
  CHECK(!"no short frame");
}

static void exhaustive_flips(gen_rng *r, uint8_t type, int max_flips, uint8_t version) {
  static fixture fx;
  fixture_make(&fx, r, type, version);
  if (max_flips == 3 && (type == RS_MSG_IMU || type == RS_MSG_MAG))
    shorten(&fx, r, version);
  uint32_t bits = (uint32_t)(fx.off[2] - fx.off[1]) * 8u; /* B with its delimiter */
  tally t = {0};
  uint32_t f[3];
  for (f[0] = 0; f[0] < bits; f[0]++) {
    trial(&fx, f, 1, &t);
    if (max_flips < 2)
      continue;
    for (f[1] = f[0] + 1; f[1] < bits; f[1]++) {
      trial(&fx, f, 2, &t);
      if (max_flips < 3)
        continue;
      for (f[2] = f[1] + 1; f[2] < bits; f[2]++)
        trial(&fx, f, 3, &t);
    }
  }
  CHECK(t.b_rejected == t.trials); /* every error pattern was caught */
  printf("  v%u type %u, %u-bit frame, all patterns of 1..%d flips: %llu trials, all rejected, "
         "next frame lost too in %llu (delimiter hit)\n",
         version, type, bits, max_flips, (unsigned long long)t.trials,
         (unsigned long long)t.c_lost);
}

static void exhaustive_bursts(gen_rng *r, uint8_t type, uint8_t version) {
  static fixture fx;
  fixture_make(&fx, r, type, version);
  uint32_t bits = (uint32_t)(fx.off[2] - fx.off[1]) * 8u;
  tally t = {0};
  for (uint32_t len = 2; len <= 16; len++) {
    uint32_t interior = len - 2;
    uint32_t patterns = interior <= 10 ? (1u << interior) : 256u;
    for (uint32_t start = 0; start + len <= bits; start++) {
      for (uint32_t p = 0; p < patterns; p++) {
        uint32_t mask = interior <= 10 ? p : gen_below(r, 1u << interior);
        uint32_t f[16];
        int nf = 0;
        f[nf++] = start;
        for (uint32_t b = 0; b < interior; b++)
          if (mask & (1u << b))
            f[nf++] = start + 1 + b;
        f[nf++] = start + len - 1;
        trial(&fx, f, nf, &t);
      }
    }
  }
  CHECK(t.b_rejected == t.trials);
  printf("  v%u type %u, %u-bit frame, bursts of 2..16 bits at every position: %llu trials, all "
         "rejected\n",
         version, type, bits, (unsigned long long)t.trials);
}

/* ---- at scale: a long stream with every kind of damage ----------------- */

enum { DMG_NONE, DMG_FLIPS, DMG_BURST, DMG_DROP, DMG_INSERT, DMG_GARBAGE_BEFORE };

static void stream_at_scale(gen_rng *r) {
  const uint32_t nframes = 60000;
  rs_msg *sent = malloc(sizeof(rs_msg) * nframes);
  uint8_t *dmg = malloc(nframes);
  uint8_t *seen = calloc(nframes, 1);
  size_t cap = (size_t)nframes * (RS_FRAME_MAX + 40);
  uint8_t *s = malloc(cap);
  CHECK(sent && dmg && seen && s);
  size_t len = 0;
  uint32_t kinds[6] = {0}, v2 = 0;
  for (uint32_t i = 0; i < nframes; i++) {
    uint8_t f[RS_FRAME_MAX + 8];
    uint8_t version = (uint8_t)(gen_below(r, 2) ? RS_PROTO_V2 : RS_PROTO_V1);
    v2 += version == RS_PROTO_V2;
    size_t n = gen_frame(r, &sent[i], 0, (uint16_t)i, version, f, sizeof f);
    /* the first and last frames arrive: losses are counted between them */
    uint8_t kind = (uint8_t)(i == 0 || i + 1 == nframes ? DMG_NONE : gen_below(r, 6));
    if (kind == DMG_GARBAGE_BEFORE) {
      /* garbage after the previous delimiter, then a delimiter of its own
       * half of the time: the frame survives only in that case */
      uint32_t g = 1 + gen_below(r, 30);
      for (uint32_t k = 0; k < g; k++)
        s[len++] = (uint8_t)gen_u32(r);
      if (gen_below(r, 2))
        s[len++] = 0;
    }
    if (kind == DMG_FLIPS) {
      uint32_t nf = 1 + gen_below(r, 3), used[3];
      for (uint32_t k = 0; k < nf; k++) {
        uint32_t b;
        int again;
        do { /* distinct bits: two flips of one bit would cancel */
          b = gen_below(r, (uint32_t)n * 8);
          again = 0;
          for (uint32_t j = 0; j < k; j++)
            again |= used[j] == b;
        } while (again);
        used[k] = b;
        f[b >> 3] ^= (uint8_t)(1u << (b & 7));
      }
    } else if (kind == DMG_BURST) {
      uint32_t bl = 2 + gen_below(r, 15);
      uint32_t st = gen_below(r, (uint32_t)n * 8 - bl + 1);
      f[st >> 3] ^= (uint8_t)(1u << (st & 7));
      uint32_t e = st + bl - 1;
      f[e >> 3] ^= (uint8_t)(1u << (e & 7));
      for (uint32_t b = st + 1; b < e; b++)
        if (gen_below(r, 2))
          f[b >> 3] ^= (uint8_t)(1u << (b & 7));
    } else if (kind == DMG_DROP) {
      uint32_t at = gen_below(r, (uint32_t)n);
      memmove(f + at, f + at + 1, n - at - 1);
      n--;
    } else if (kind == DMG_INSERT) {
      uint32_t at = gen_below(r, (uint32_t)n);
      memmove(f + at + 1, f + at, n - at);
      f[at] = (uint8_t)(1 + gen_below(r, 255)); /* a 0x00 at an edge would be harmless */
      n++;
    }
    memcpy(s + len, f, n);
    len += n;
    dmg[i] = kind;
    kinds[kind]++;
  }
  rs_decoder d;
  static uint8_t dbuf[RS_FRAME_INNER_MAX];
  rs_decoder_init(&d, dbuf, sizeof dbuf);
  size_t at = 0;
  uint32_t got_n = 0, statistical_bad = 0;
  uint32_t survived[6] = {0};
  while (at < len) {
    size_t chunk = 1 + gen_below(r, 700);
    if (chunk > len - at)
      chunk = len - at;
    size_t pos = 0;
    while (pos < chunk) {
      rs_msg m;
      int got;
      pos += rs_decoder_feed(&d, s + at + pos, chunk - pos, &m, &got);
      if (!got)
        continue;
      CHECK(m.seq < nframes && !seen[m.seq]);
      if (!msg_equal(&m, &sent[m.seq])) {
        /* only allowed (and still never expected) outside the guarantee */
        CHECK(dmg[m.seq] == DMG_DROP || dmg[m.seq] == DMG_INSERT);
        statistical_bad++;
      }
      seen[m.seq] = 1;
      survived[dmg[m.seq]]++;
      got_n++;
    }
    at += chunk;
  }
  CHECK(statistical_bad == 0);
  CHECK(survived[DMG_FLIPS] == 0 && survived[DMG_BURST] == 0);
  CHECK(survived[DMG_DROP] == 0 && survived[DMG_INSERT] == 0);
  CHECK(survived[DMG_NONE] > 0 && survived[DMG_GARBAGE_BEFORE] > 0);
  CHECK(d.c.frames_ok == got_n);
  CHECK(d.c.frames_ok + d.c.lost_frames == nframes); /* exact accounting */
  CHECK(d.c.bytes_in == len);
  printf("  stream of %u frames (%u of them version 2), %zu bytes, random chunks: %u decoded "
         "exactly, %u counted lost, 0 accepted corrupted\n",
         nframes, v2, len, d.c.frames_ok, d.c.lost_frames);
  printf("    damage: none %u, flips %u, bursts %u, drops %u, insertions %u, garbage before %u "
         "(%u of those survived behind a delimiter)\n",
         kinds[0], kinds[1], kinds[2], kinds[3], kinds[4], kinds[5], survived[DMG_GARBAGE_BEFORE]);
  printf("    decoder: integrity failures %u, resyncs %u, bytes discarded %u\n",
         d.c.integrity_failures, d.c.resyncs, d.c.bytes_discarded);
  free(sent);
  free(dmg);
  free(seen);
  free(s);
}

/* ---- false accepts on garbage ------------------------------------------- */

static void garbage(gen_rng *r) {
  /* 1: plain random bytes */
  rs_decoder d;
  static uint8_t dbuf[RS_FRAME_INNER_MAX];
  rs_decoder_init(&d, dbuf, sizeof dbuf);
  const uint32_t mb = 32;
  uint32_t candidates = 0;
  for (uint32_t i = 0; i < mb * 1024u * 1024u; i++) {
    rs_msg m;
    uint8_t b = (uint8_t)gen_next(r);
    if (b == 0)
      candidates++;
    rs_decoder_push(&d, b, &m);
  }
  CHECK(d.c.frames_ok == 0);
  printf("  random garbage: %u MiB, %u candidate frames, %u accepted (false-accept rate %.3g per "
         "candidate; 95%% bound %.2g)\n",
         mb, candidates, d.c.frames_ok, (double)d.c.frames_ok / candidates, 3.0 / candidates);

  /* 2: garbage that already passes the framing codes (right length, valid
   * desc and trailer, random content and CRC): what the CRC alone stops */
  uint32_t tries = 4000000, accepted = 0, crc_passed = 0;
  for (uint32_t t = 0; t < tries; t++) {
    uint8_t body[RS_BODY_MAX];
    size_t blen = 3 + gen_below(r, 60);
    for (size_t i = 0; i < blen; i++)
      body[i] = (uint8_t)gen_next(r);
    uint8_t f[RS_FRAME_MAX];
    size_t n = rs_frame_encode(body, blen, f, sizeof f);
    /* scramble the CRC bits only, keeping markers and the length code */
    uint32_t c = gen_u32(r);
    f[n - 5] = (uint8_t)(0x80u | (c & 0x7Fu));
    f[n - 4] = (uint8_t)(0x80u | ((c >> 7) & 0x7Fu));
    f[n - 3] = (uint8_t)((f[n - 3] & 0xFCu) | ((c >> 14) & 3u));
    rs_msg m;
    rs_frame_result res = rs_frame_decode(f, n - 1, &m);
    if (res != RS_FRAME_CRC)
      crc_passed++;
    if (res == RS_FRAME_OK)
      accepted++;
  }
  double rate = (double)crc_passed / tries;
  printf("  framed garbage with random CRC: %u of %u passed the CRC (%.3g; 2^-16 = %.3g), "
         "%u decoded as messages\n",
         crc_passed, tries, rate, 1.0 / 65536, accepted);
  /* the CRC should behave like a 16-bit random check */
  CHECK(rate > 0.5 / 65536 && rate < 2.0 / 65536);
}

int main(void) {
  gen_rng r = {2026};
  for (uint8_t v = RS_PROTO_V1; v <= RS_PROTO_V2; v++) {
    printf("exhaustive bit flips, version %u:\n", v);
    for (uint8_t type = 1; type < RS_MSG_TYPE_COUNT; type++)
      exhaustive_flips(&r, type, 2, v);
    exhaustive_flips(&r, RS_MSG_ACK, 3, v);
    exhaustive_flips(&r, RS_MSG_CMD, 3, v);
    if (v == RS_PROTO_V2) /* its own payload, in a short frame */
      exhaustive_flips(&r, RS_MSG_MAG, 3, v);
    printf("exhaustive bursts, version %u:\n", v);
    exhaustive_bursts(&r, RS_MSG_MAG, v);
    exhaustive_bursts(&r, RS_MSG_RANGE, v);
    if (v == RS_PROTO_V2)
      exhaustive_bursts(&r, RS_MSG_IMU, v);
  }
  printf("damaged stream:\n");
  stream_at_scale(&r);
  printf("garbage:\n");
  garbage(&r);
  printf("corruption: ok\n");
  return 0;
}
