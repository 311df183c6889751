/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "clock.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/wdt.h>
#include <util/atomic.h>

#include "board.h"
#include "sensor_math.h"

volatile uint8_t clock_work;
static volatile uint32_t imu_ticks;
echo_capture clock_echo;

static volatile uint32_t ovf_count; /* timer wraps since clock_init */
static uint16_t tick_period;        /* IMU period in ticks */

ISR(TIMER1_OVF_vect) { ovf_count++; }

ISR(TIMER1_COMPA_vect) {
  OCR1A += tick_period;
  imu_ticks++;
  clock_work = 1;
}

ISR(TIMER1_COMPB_vect) { clock_work = 1; }

/* The overflow count that goes with a timer value read at the same moment:
 * an overflow may be pending (TOV1 set, interrupt not yet run), and it
 * belongs to the value when the value is small (it wrapped just before). */
static inline uint32_t ovf_for(uint16_t t) {
  uint32_t o = ovf_count;
  if ((TIFR1 & (1u << TOV1)) && t < 0x8000u)
    o++;
  return o;
}

ISR(TIMER1_CAPT_vect) {
  uint16_t icr = ICR1;
  uint16_t tcnt = TCNT1;
  uint8_t tov = (TIFR1 & (1u << TOV1)) != 0; /* after TCNT1: see timer_capture_ticks */
  uint32_t t = timer_capture_ticks(ovf_count, tov, tcnt, icr);
  if (clock_echo.state == ECHO_WAIT_RISE) {
    clock_echo.rise = t;
    clock_echo.state = ECHO_WAIT_FALL;
    TCCR1B &= (uint8_t) ~(1u << ICES1); /* now the falling edge */
    TIFR1 = (uint8_t)(1u << ICF1);      /* the edge change may set ICF1 */
  } else if (clock_echo.state == ECHO_WAIT_FALL) {
    clock_echo.fall = t;
    clock_echo.state = ECHO_DONE;
    TIMSK1 &= (uint8_t) ~(1u << ICIE1);
    clock_work = 1;
  }
}

uint32_t clock_ticks(void) {
  uint32_t r;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    uint16_t t = TCNT1;
    r = (ovf_for(t) << 16) | t;
  }
  return r;
}

uint32_t clock_us(void) {
  uint32_t r;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    uint16_t t = TCNT1;
    uint32_t o = ovf_for(t);
    /* 65536 ticks are exactly 2^15 us: us = o << 15 | t >> 1, built from
     * byte moves and one shift (no barrel shifter on the AVR) */
    r = ((uint32_t)(uint16_t)o << 16 | t) >> 1;
    if (o & 0x10000UL)
      r |= 0x80000000UL;
  }
  return r;
}

uint32_t clock_init(uint16_t period_us) {
  tick_period = (uint16_t)(period_us * 2u);
  TCCR1A = 0;
  TCCR1B = 0;
  TCNT1 = 0;
  ovf_count = 0;
  imu_ticks = 0;
  clock_echo.state = ECHO_IDLE;
  OCR1A = tick_period;
  TIFR1 = 0xFF; /* clear all pending flags */
  TIMSK1 = (uint8_t)((1u << TOIE1) | (1u << OCIE1A));
  TCCR1B = (uint8_t)(1u << CS11); /* normal mode, clk/8 */
  return period_us;
}

uint32_t clock_imu_ticks(void) {
  uint32_t n;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { n = imu_ticks; }
  return n;
}

void clock_wake_in(uint32_t now, uint32_t d_us) {
  if (d_us < 20u) {
    clock_work = 1; /* too close to arm in time: no sleeping */
    return;
  }
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    OCR1B = (uint16_t)((now + d_us) << 1);
    TIFR1 = (uint8_t)(1u << OCF1B);
    TIMSK1 |= (uint8_t)(1u << OCIE1B);
  }
}

void clock_delay_ms(uint16_t ms) {
  uint32_t t0 = clock_us();
  while (clock_us() - t0 < (uint32_t)ms * 1000u)
    wdt_reset();
}

void clock_echo_arm(void) {
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    clock_echo.state = ECHO_WAIT_RISE;
    TCCR1B |= (uint8_t)(1u << ICES1);
    TIFR1 = (uint8_t)(1u << ICF1);
    TIMSK1 |= (uint8_t)(1u << ICIE1);
  }
}

void clock_echo_disarm(void) {
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    TIMSK1 &= (uint8_t) ~(1u << ICIE1);
    clock_echo.state = ECHO_IDLE;
  }
}
