/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * For the harnesses that feed the decoder: make the fuzzer's byte streams
 * reach past the frame checks. Random bytes almost never pass two length
 * codes and a CRC, so the bodies behind them would go untested; "repair"
 * rewrites each run between delimiters into a frame whose descriptor,
 * trailer and CRC match its COBS part, whatever that part holds.
 */
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "rs_wire_private.h"

/* Rewrite s[0..len) in place: every run between 0x00 bytes long enough to
 * be a frame gets the desc and trailer its COBS part needs. */
static inline void fuzz_repair_frames(uint8_t *s, size_t len) {
  size_t start = 0;
  for (size_t i = 0; i <= len; i++) {
    if (i < len && s[i] != 0)
      continue;
    size_t run = i - start;
    if (run >= RS_DESC_LEN + 4u + RS_TRAILER_LEN &&
        run - RS_DESC_LEN - RS_TRAILER_LEN <= RS_COBS_MAX) {
      uint8_t *f = s + start;
      size_t n = run - RS_DESC_LEN - RS_TRAILER_LEN;
      uint16_t desc = rs_hamming14_encode((uint16_t)(n | (RS_PROTO_VERSION << 8)));
      f[0] = (uint8_t)(0x80u | (desc & 0x7Fu));
      f[1] = (uint8_t)(0x80u | (desc >> 7));
      uint16_t crc = rs_crc16_update(RS_CRC16_INIT, f, RS_DESC_LEN + n);
      uint32_t t = crc | ((uint32_t)rs_hamming12_encode((uint8_t)n) << 16);
      for (unsigned k = 0; k < RS_TRAILER_LEN; k++)
        f[RS_DESC_LEN + n + k] = (uint8_t)(0x80u | ((t >> (7u * k)) & 0x7Fu));
    }
    start = i + 1;
  }
}
