/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Interrupt-driven TWI master at 400 kHz. One transfer at a time: write
 * wlen bytes, then (repeated start) read rlen bytes. Every transfer has a
 * deadline; one that misses it is aborted and the bus recovered (SCL
 * clocked up to 9 times until SDA is released, a STOP, the TWI re-enabled),
 * so a missing or hung sensor never stops the main loop.
 */
#ifndef TWI_H
#define TWI_H

#include <stdint.h>

typedef enum {
  TWI_IDLE = 0, /* no transfer; the last result was read */
  TWI_BUSY = 1,
  TWI_OK = 2,    /* finished; twi_finish() returns it and goes idle */
  TWI_NACK = 3,  /* address or data not acknowledged: device absent */
  TWI_FAULT = 4, /* bus error, arbitration lost, timeout */
} twi_status;

typedef struct {
  uint16_t errors;     /* failed transfers (NACK, fault, timeout) */
  uint16_t recoveries; /* bus recoveries */
  uint8_t hung;        /* a transfer timed out; no success since */
} twi_counters;
extern twi_counters twi_count;

void twi_init(void);

/* Start a transfer (buffers must stay valid until it ends). 0 when the bus
 * is busy or backing off after a failed recovery (nothing started). */
uint8_t twi_start(uint8_t addr, const uint8_t *w, uint8_t wlen, uint8_t *r, uint8_t rlen);

/* Check on the transfer: TWI_BUSY, or its result (then the driver is idle
 * again). Enforces the deadline; call from the main loop. */
twi_status twi_poll(void);

/* The deadline of the running transfer (to wake up for it). */
uint32_t twi_deadline(void);

/* Blocking forms, for booting and the rare reconfiguration: transfer with
 * the deadline, TWI_OK or the error. */
twi_status twi_xfer(uint8_t addr, const uint8_t *w, uint8_t wlen, uint8_t *r, uint8_t rlen);
twi_status twi_write_reg(uint8_t addr, uint8_t reg, uint8_t value);
/* (out of line: inlined, each of its seven callers got its own copy of
 * the register byte on the stack and of the call, ~170 B of flash) */
twi_status twi_read_regs(uint8_t addr, uint8_t reg, uint8_t *r, uint8_t n)
    __attribute__((noinline));

#endif
