/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Byte ring between the main loop (the only writer) and the UART interrupt
 * (the only reader). One-byte indices are read and written atomically on
 * the AVR, so neither side needs to mask interrupts. No AVR registers here:
 * the host tests use the same code.
 */
#ifndef TXRING_H
#define TXRING_H

#include <stdint.h>

#include "fw_config.h"

#if FW_TX_RING_SIZE != 256u
#error "txring uses free-running 8-bit indices: the ring must be 256 bytes"
#endif

typedef struct {
  volatile uint8_t head; /* next byte to write (main loop) */
  volatile uint8_t tail; /* next byte to send (interrupt) */
  uint8_t buf[FW_TX_RING_SIZE];
} txring;

static inline void txring_init(txring *r) { r->head = r->tail = 0; }

/* Bytes waiting. One slot stays free so that full and empty differ. */
static inline uint8_t txring_used(const txring *r) { return (uint8_t)(r->head - r->tail); }
static inline uint8_t txring_free(const txring *r) {
  return (uint8_t)(FW_TX_RING_SIZE - 1u - txring_used(r));
}

/* Main loop side: the caller has checked txring_free. The index is
 * published once, after the bytes, so the reader never sees a half frame. */
static inline void txring_write(txring *r, const uint8_t *p, uint16_t n) {
  uint8_t h = r->head;
  for (uint16_t i = 0; i < n; i++)
    r->buf[h++] = p[i];
  r->head = h;
}

/* Interrupt side: 1 and *b when a byte was waiting. */
static inline uint8_t txring_pop(txring *r, uint8_t *b) {
  uint8_t t = r->tail;
  if (t == r->head)
    return 0;
  *b = r->buf[t];
  r->tail = (uint8_t)(t + 1u);
  return 1;
}

#endif
