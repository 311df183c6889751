/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The frame layer's building blocks: CRC, Hamming codes, COBS. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "proto-gen.h"
#include "rs_wire_private.h"

static void test_crc(void) {
  /* CRC-16/MCRF4XX check value from the CRC catalogue */
  const uint8_t v[] = "123456789";
  CHECK(rs_crc16_update(RS_CRC16_INIT, v, 9) == 0x6F91);
  /* chunked equals whole */
  uint16_t c = rs_crc16_update(RS_CRC16_INIT, v, 4);
  CHECK(rs_crc16_update(c, v + 4, 5) == 0x6F91);
  /* the host's table equals the bit-by-bit definition (the AVR's) */
  gen_rng r = {9};
  for (int t = 0; t < 2000; t++) {
    uint8_t buf[64];
    size_t n = gen_below(&r, sizeof buf);
    for (size_t i = 0; i < n; i++)
      buf[i] = (uint8_t)gen_u32(&r);
    uint16_t bits = RS_CRC16_INIT;
    for (size_t i = 0; i < n; i++) {
      bits ^= buf[i];
      for (int k = 0; k < 8; k++)
        bits = (bits & 1u) ? (uint16_t)((bits >> 1) ^ 0x8408u) : (uint16_t)(bits >> 1);
    }
    CHECK(rs_crc16_update(RS_CRC16_INIT, buf, n) == bits);
  }
}

static int popcount(uint32_t x) {
  int n = 0;
  for (; x; x &= x - 1)
    n++;
  return n;
}

static void test_hamming(void) {
  /* every codeword round-trips; every 1- and 2-bit error is detected */
  for (uint16_t info = 0; info < 1024; info++) {
    uint16_t c = rs_hamming14_encode(info), back = 0xFFFF;
    CHECK(rs_hamming14_check(c, &back) && back == info);
    for (int i = 0; i < 14; i++)
      for (int j = i; j < 14; j++) {
        uint16_t e = (uint16_t)(c ^ (1u << i) ^ (i == j ? 0u : 1u << j));
        CHECK(!rs_hamming14_check(e, &back));
      }
  }
  for (unsigned info = 0; info < 256; info++) {
    uint16_t c = rs_hamming12_encode((uint8_t)info);
    uint8_t back = 0;
    CHECK(rs_hamming12_check(c, &back) && back == info);
    for (int i = 0; i < 12; i++)
      for (int j = i; j < 12; j++) {
        uint16_t e = (uint16_t)(c ^ (1u << i) ^ (i == j ? 0u : 1u << j));
        CHECK(!rs_hamming12_check(e, &back));
      }
  }
  /* minimum distance is exactly 3 (the code is not stronger than claimed) */
  int dmin = 99;
  for (uint16_t a = 0; a < 1024; a++)
    for (uint16_t b = (uint16_t)(a + 1); b < 1024; b++) {
      int d = popcount((uint32_t)(rs_hamming14_encode(a) ^ rs_hamming14_encode(b)));
      if (d < dmin)
        dmin = d;
    }
  CHECK(dmin == 3);
}

static void cobs_vector(const uint8_t *in, size_t n, const uint8_t *want, size_t wn) {
  uint8_t out[600], back[600];
  size_t got = rs_cobs_encode(in, n, out);
  CHECK(got == wn && memcmp(out, want, wn) == 0);
  int ok = 0;
  size_t bn = rs_cobs_decode(out, got, back, &ok);
  CHECK(ok && bn == n && memcmp(back, in, n) == 0);
}

static void test_cobs(void) {
  cobs_vector((const uint8_t *)"", 0, (const uint8_t[]){0x01}, 1);
  cobs_vector((const uint8_t[]){0x00}, 1, (const uint8_t[]){0x01, 0x01}, 2);
  cobs_vector((const uint8_t[]){0x00, 0x00}, 2, (const uint8_t[]){0x01, 0x01, 0x01}, 3);
  cobs_vector((const uint8_t[]){0x11, 0x22, 0x00, 0x33}, 4,
              (const uint8_t[]){0x03, 0x11, 0x22, 0x02, 0x33}, 5);
  cobs_vector((const uint8_t[]){0x11, 0x00, 0x00, 0x00}, 4,
              (const uint8_t[]){0x02, 0x11, 0x01, 0x01, 0x01}, 5);
  uint8_t in[300], want[302];
  for (int i = 0; i < 254; i++)
    in[i] = (uint8_t)(i + 1);
  want[0] = 0xFF;
  memcpy(want + 1, in, 254);
  cobs_vector(in, 254, want, 255);
  in[254] = 0xFF;
  want[255] = 0x02;
  want[256] = 0xFF;
  cobs_vector(in, 255, want, 257);

  /* random round trips; no zero in any output */
  gen_rng r = {42};
  for (int t = 0; t < 20000; t++) {
    size_t n = gen_below(&r, 600);
    uint8_t buf[600], enc[610], dec[610];
    for (size_t i = 0; i < n; i++)
      buf[i] = gen_below(&r, 4) ? (uint8_t)gen_u32(&r) : 0;
    size_t en = rs_cobs_encode(buf, n, enc);
    CHECK(en <= n + 1 + n / 254 + 1);
    if (n < 254)
      CHECK(en == n + 1);
    for (size_t i = 0; i < en; i++)
      CHECK(enc[i] != 0);
    int ok = 0;
    size_t dn = rs_cobs_decode(enc, en, dec, &ok);
    CHECK(ok && dn == n && memcmp(dec, buf, n) == 0);
  }
  /* broken structure is refused */
  int ok = 1;
  rs_cobs_decode((const uint8_t[]){0x05, 0x11}, 2, (uint8_t[8]){0}, &ok);
  CHECK(!ok);
  rs_cobs_decode((const uint8_t[]){0x02, 0x00}, 2, (uint8_t[8]){0}, &ok);
  CHECK(!ok);
}

int main(void) {
  test_crc();
  test_hamming();
  test_cobs();
  printf("codes: ok\n");
  return 0;
}
