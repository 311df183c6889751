/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The frame layer's error-detecting codes.
 *
 * CRC-16/MCRF4XX (polynomial 0x1021 reflected, init 0xFFFF): reflected so
 * that its bit order matches the UART's least-significant-bit-first order,
 * which keeps a burst on the wire a burst for the CRC. 0x1021 has the
 * factor (x + 1), so it detects every odd number of flipped bits, and its
 * Hamming distance is 4 far beyond our 2 KB frames.
 *
 * Hamming(14,10) and Hamming(12,8), detection only (distance 3): every
 * syndrome column is a distinct non-zero 4-bit value, so one or two flipped
 * bits always leave a non-zero syndrome.
 */
#include "rs_wire.h"

uint16_t rs_crc16_update(uint16_t crc, const uint8_t *p, size_t n) {
  while (n--) {
    crc ^= *p++;
    for (uint8_t i = 0; i < 8; i++)
      crc = (crc & 1u) ? (uint16_t)((crc >> 1) ^ 0x8408u) : (uint16_t)(crc >> 1);
  }
  return crc;
}

/* syndrome columns of the data bits; parity bits sit at 1, 2, 4, 8 */
static const uint8_t data_col[10] = {3, 5, 6, 7, 9, 10, 11, 12, 13, 14};

static uint8_t syndrome(uint16_t data, uint8_t nbits) {
  uint8_t s = 0;
  for (uint8_t i = 0; i < nbits; i++)
    if (data & (1u << i))
      s ^= data_col[i];
  return s;
}

/* codeword: bits 0..k-1 data, then 4 parity bits */
uint16_t rs_hamming14_encode(uint16_t info10) {
  info10 &= 0x3FFu;
  return (uint16_t)(info10 | ((uint16_t)syndrome(info10, 10) << 10));
}

int rs_hamming14_check(uint16_t code14, uint16_t *info10) {
  uint16_t info = code14 & 0x3FFu;
  if (code14 >> 14)
    return 0;
  if (syndrome(info, 10) != (uint8_t)(code14 >> 10))
    return 0;
  *info10 = info;
  return 1;
}

uint16_t rs_hamming12_encode(uint8_t info8) {
  return (uint16_t)(info8 | ((uint16_t)syndrome(info8, 8) << 8));
}

int rs_hamming12_check(uint16_t code12, uint8_t *info8) {
  uint8_t info = (uint8_t)code12;
  if (code12 >> 12)
    return 0;
  if (syndrome(info, 8) != (uint8_t)(code12 >> 8))
    return 0;
  *info8 = info;
  return 1;
}
