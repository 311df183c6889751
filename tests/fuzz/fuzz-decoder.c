/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * libFuzzer harness for the streaming decoder. Three modes, picked by the
 * first byte:
 *   0 mod 4: the rest is a raw byte stream, fed in chunks whose sizes come
 *         from the input; every message accepted must re-encode and decode
 *         to itself, and the counters must add up;
 *   2 mod 4: the same after every frame's codes were repaired
 *         (fuzz-frames.h), so that any body reaches the payload decoders;
 *   odd:  the rest seeds three valid frames and lists up to 3 bit flips
 *         inside the middle frame; the decoder must never accept that
 *         frame altered (the guarantee of docs/protocol.md).
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz-frames.h"
#include "proto-gen.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static uint8_t dbuf[RS_FRAME_INNER_MAX];

static void raw_mode(const uint8_t *data, size_t size) {
  rs_decoder d;
  rs_decoder_init(&d, dbuf, sizeof dbuf);
  size_t at = 0;
  uint32_t got_n = 0, lost = 0, restarts = 0;
  unsigned chunk_seed = size ? data[0] : 1;
  while (at < size) {
    size_t chunk = 1 + (chunk_seed = chunk_seed * 33u + 7u) % 97u;
    if (chunk > size - at)
      chunk = size - at;
    size_t pos = 0;
    while (pos < chunk) {
      rs_msg m, again;
      int got;
      pos += rs_decoder_feed(&d, data + at + pos, chunk - pos, &m, &got);
      /* what a receiver has shown never goes back */
      if (d.c.lost_frames < lost || d.c.restarts < restarts)
        abort();
      lost = d.c.lost_frames;
      restarts = d.c.restarts;
      if (!got)
        continue;
      got_n++;
      /* a command this build does not know decodes (so the rig can say
       * "unknown") without its arguments: it cannot be sent again */
      if (m.type == RS_MSG_CMD && (m.u.cmd.cmd < RS_CMD_PING || m.u.cmd.cmd > RS_CMD_IDENTIFY))
        continue;
      uint8_t f[RS_FRAME_MAX];
      size_t n = rs_encode(&m, f, sizeof f);
      if (n == 0 || rs_frame_decode(f, n - 1, &again) != RS_FRAME_OK || !msg_equal(&m, &again))
        abort();
    }
    at += chunk;
  }
  if (d.c.bytes_in != size || d.c.frames_ok != got_n)
    abort();
  /* the end settles a waiting step: nothing waits, nothing goes back */
  rs_decoder_settle(&d);
  if (rs_decoder_lost_waiting(&d) != 0 || d.c.lost_frames < lost || d.c.restarts < restarts)
    abort();
  if (d.c.bytes_discarded > size)
    abort();
}

static void flip_mode(const uint8_t *data, size_t size) {
  if (size < 9)
    return;
  uint64_t seed = 0;
  memcpy(&seed, data + 1, 8);
  gen_rng r = {seed};
  rs_msg msg[3];
  uint8_t s[3 * RS_FRAME_MAX];
  size_t off[4], len = 0;
  for (int i = 0; i < 3; i++) {
    gen_msg(&r, &msg[i], 0, (uint16_t)(500 + i));
    off[i] = len;
    len += rs_encode(&msg[i], s + len, sizeof s - len);
  }
  off[3] = len;
  uint32_t bits = (uint32_t)(off[2] - off[1]) * 8u; /* frame 1 and its delimiter */
  size_t nflip = (size - 9) / 2;
  if (nflip > 3)
    nflip = 3;
  uint32_t used[3];
  for (size_t i = 0; i < nflip; i++) {
    uint32_t b = (uint32_t)(data[9 + 2 * i] | (data[10 + 2 * i] << 8)) % bits;
    for (size_t j = 0; j < i; j++)
      if (used[j] == b)
        return; /* two flips of one bit cancel: not an error pattern */
    used[i] = b;
    s[off[1] + (b >> 3)] ^= (uint8_t)(1u << (b & 7));
  }
  rs_decoder d;
  rs_decoder_init(&d, dbuf, sizeof dbuf);
  for (size_t i = 0; i < len; i++) {
    rs_msg m;
    if (rs_decoder_push(&d, s[i], &m)) {
      int k = m.seq - 500;
      if (k < 0 || k > 2 || !msg_equal(&m, &msg[k]))
        abort(); /* accepted something that was not sent */
      if (k == 1 && nflip > 0)
        abort(); /* accepted the damaged frame */
    }
  }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  if (size == 0)
    return 0;
  if (data[0] & 1) {
    flip_mode(data, size);
  } else if (data[0] & 2) {
    uint8_t *fixed = malloc(size);
    if (!fixed)
      abort();
    memcpy(fixed, data + 1, size - 1);
    fuzz_repair_frames(fixed, size - 1);
    raw_mode(fixed, size - 1);
    free(fixed);
  } else {
    raw_mode(data + 1, size - 1);
  }
  return 0;
}
