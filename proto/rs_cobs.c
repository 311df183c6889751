/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Consistent Overhead Byte Stuffing (Cheshire and Baker, 1999). */
#include "rs_wire_private.h"

size_t rs_cobs_encode(const uint8_t *in, size_t len, uint8_t *out) {
  size_t code_at = 0, o = 1;
  uint8_t code = 1;
  for (size_t i = 0; i < len; i++) {
    if (in[i] == 0) {
      out[code_at] = code;
      code_at = o++;
      code = 1;
      continue;
    }
    out[o++] = in[i];
    if (++code == 0xFF) {
      /* a full block implies no zero; end here if the input does */
      out[code_at] = code;
      if (i + 1u == len)
        return o;
      code_at = o++;
      code = 1;
    }
  }
  out[code_at] = code;
  return o;
}

/*
 * Strict decoding: a zero byte, or a block that runs past the end, is a
 * broken frame (not something to guess around).
 */
size_t rs_cobs_decode(const uint8_t *in, size_t len, uint8_t *out, int *ok) {
  size_t i = 0, o = 0;
  *ok = 0;
  while (i < len) {
    uint8_t code = in[i++];
    if (code == 0 || i + code - 1u > len)
      return 0;
    for (uint8_t k = 1; k < code; k++) {
      if (in[i] == 0)
        return 0;
      out[o++] = in[i++];
    }
    if (code != 0xFF && i < len)
      out[o++] = 0;
  }
  *ok = 1;
  return o;
}
