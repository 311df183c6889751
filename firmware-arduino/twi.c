/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "twi.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/wdt.h>
#include <util/atomic.h>
#include <util/delay.h>
#include <util/twi.h>

#include "board.h"
#include "clock.h"
#include "fw_config.h"
#include "sched.h"

#define TWI_HZ 400000UL
#define TWCR_RUN ((uint8_t)((1u << TWINT) | (1u << TWEN) | (1u << TWIE)))
#define TWCR_STOP ((uint8_t)((1u << TWINT) | (1u << TWEN) | (1u << TWSTO)))
#define TWCR_START ((uint8_t)(TWCR_RUN | (1u << TWSTA)))

twi_counters twi_count;

static volatile uint8_t state; /* twi_status */
static uint8_t sla;            /* 7-bit address << 1 */
static const uint8_t *wbuf;
static uint8_t *rbuf;
static uint8_t wlen, rlen;
static volatile uint8_t widx, ridx;
static uint32_t started_us, timeout_us;
static uint32_t backoff_until;
static uint8_t backoff;

static void finish(uint8_t result, uint8_t twcr) {
  TWCR = twcr;
  state = result;
  clock_work = 1;
}

ISR(TWI_vect) {
  switch (TW_STATUS) {
  case TW_START:
  case TW_REP_START:
    /* write phase first; read once every byte is written */
    TWDR = (widx >= wlen && rlen) ? (uint8_t)(sla | TW_READ) : sla;
    TWCR = TWCR_RUN;
    break;
  case TW_MT_SLA_ACK:
  case TW_MT_DATA_ACK:
    if (widx < wlen) {
      TWDR = wbuf[widx++];
      TWCR = TWCR_RUN;
    } else if (rlen) {
      TWCR = TWCR_START; /* repeated start for the read */
    } else {
      finish(TWI_OK, TWCR_STOP);
    }
    break;
  case TW_MR_DATA_ACK: /* a byte in; then, as after the address, ask for the next */
    rbuf[ridx++] = TWDR;
    /* fall through */
  case TW_MR_SLA_ACK:
    /* acknowledge every byte but the last */
    TWCR = (uint8_t)(TWCR_RUN | ((uint8_t)(ridx + 1u) < rlen ? (1u << TWEA) : 0u));
    break;
  case TW_MR_DATA_NACK:
    rbuf[ridx++] = TWDR;
    finish(TWI_OK, TWCR_STOP);
    break;
  case TW_MT_SLA_NACK:
  case TW_MT_DATA_NACK:
  case TW_MR_SLA_NACK: finish(TWI_NACK, TWCR_STOP); break;
  case TW_MT_ARB_LOST: /* == TW_MR_ARB_LOST: let the bus go */
    finish(TWI_FAULT, (uint8_t)((1u << TWINT) | (1u << TWEN)));
    break;
  default: /* TW_BUS_ERROR and anything unexpected */ finish(TWI_FAULT, TWCR_STOP); break;
  }
}

void twi_init(void) {
  TWCR = 0;
  /* internal pull-ups on too; the sensor boards carry their own */
  DDRC &= (uint8_t) ~((1u << BOARD_SDA_BIT) | (1u << BOARD_SCL_BIT));
  PORTC |= (uint8_t)((1u << BOARD_SDA_BIT) | (1u << BOARD_SCL_BIT));
  TWSR = 0; /* prescaler 1 */
  TWBR = (uint8_t)((F_CPU / TWI_HZ - 16u) / 2u);
  TWCR = (uint8_t)(1u << TWEN);
  state = TWI_IDLE;
}

/* Open-drain by hand: a line is low (output 0) or released (input with
 * pull-up); the bits are the SDA/SCL masks of the lines to hold low. */
#define SDA_MASK ((uint8_t)(1u << BOARD_SDA_BIT))
#define SCL_MASK ((uint8_t)(1u << BOARD_SCL_BIT))
static void lines(uint8_t low) {
  uint8_t both = SDA_MASK | SCL_MASK;
  DDRC &= (uint8_t) ~(both & ~low); /* release first, so nothing drives high */
  PORTC = (uint8_t)((PORTC & ~low) | (both & ~low));
  DDRC |= low;
  _delay_us(5); /* ~100 kHz */
}

/* A slave stuck in the middle of a byte holds SDA low: clock it out (at
 * most 9 clocks), then a STOP, then the TWI back on. */
static void recover(void) {
  TWCR = 0; /* pins back to the port */
  lines(0);
  for (uint8_t i = 0; i < 9 && !(PINC & SDA_MASK); i++) {
    lines(SCL_MASK);
    lines(0);
    for (uint8_t w = 0; w < 50 && !(PINC & SCL_MASK); w++)
      _delay_us(2); /* clock stretching, bounded */
  }
  /* STOP: SDA rises while SCL is high */
  lines(SCL_MASK);
  lines(SCL_MASK | SDA_MASK);
  lines(SDA_MASK);
  lines(0);
  twi_count.hung = 1; /* until a transfer succeeds again */
  twi_count.recoveries++;
  twi_init();
  if ((PINC & (SDA_MASK | SCL_MASK)) != (SDA_MASK | SCL_MASK)) {
    backoff = 1; /* a line is still held low: give the bus a rest */
    backoff_until = clock_us() + FW_TWI_BACKOFF_US;
  }
}

uint8_t twi_start(uint8_t addr, const uint8_t *w, uint8_t n_w, uint8_t *r, uint8_t n_r) {
  if (state != TWI_IDLE)
    return 0;
  uint32_t now = clock_us();
  if (backoff) {
    if (!time_reached(now, backoff_until))
      return 0;
    backoff = 0;
  }
  /* a STOP still going out: it takes a few us */
  for (uint8_t i = 0; i < 100 && (TWCR & (1u << TWSTO)); i++)
    _delay_us(1);
  sla = (uint8_t)(addr << 1);
  wbuf = w;
  rbuf = r;
  wlen = n_w;
  rlen = n_r;
  widx = ridx = 0;
  started_us = now;
  timeout_us = FW_TWI_TIMEOUT_BASE_US + (uint32_t)FW_TWI_TIMEOUT_PER_BYTE_US * (n_w + n_r + 2u);
  state = TWI_BUSY;
  TWCR = TWCR_START;
  return 1;
}

uint32_t twi_deadline(void) { return started_us + timeout_us; }

twi_status twi_poll(void) {
  uint8_t s = state;
  if (s == TWI_BUSY) {
    if (!time_reached(clock_us(), twi_deadline()))
      return TWI_BUSY;
    uint8_t timed_out = 0;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
      if (state == TWI_BUSY) {
        TWCR = 0; /* stop the interrupt from touching the buffers */
        state = TWI_FAULT;
        timed_out = 1;
      }
    }
    if (timed_out)
      recover();
    s = TWI_FAULT;
  }
  if (s == TWI_IDLE)
    return TWI_IDLE;
  if (s != TWI_OK)
    twi_count.errors++;
  else
    twi_count.hung = 0;
  state = TWI_IDLE;
  return (twi_status)s;
}

twi_status twi_xfer(uint8_t addr, const uint8_t *w, uint8_t n_w, uint8_t *r, uint8_t n_r) {
  if (!twi_start(addr, w, n_w, r, n_r))
    return TWI_FAULT;
  twi_status s;
  while ((s = twi_poll()) == TWI_BUSY)
    wdt_reset();
  return s;
}

twi_status twi_write_reg(uint8_t addr, uint8_t reg, uint8_t value) {
  uint8_t b[2] = {reg, value};
  return twi_xfer(addr, b, 2, 0, 0);
}

twi_status twi_read_regs(uint8_t addr, uint8_t reg, uint8_t *r, uint8_t n) {
  return twi_xfer(addr, &reg, 1, r, n);
}
