/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "sonar.h"

#include <avr/io.h>
#include <util/atomic.h>
#include <util/delay.h>

#include "board.h"
#include "clock.h"
#include "fw_config.h"
#include "sensor_math.h"

/* times here are Timer1 ticks (0.5 us), the capture's own unit */
#define RISE_TIMEOUT_TICKS (2u * FW_SONAR_RISE_TIMEOUT_US)
#define ECHO_TIMEOUT_TICKS (2u * FW_SONAR_ECHO_TIMEOUT_US)

static uint32_t trig_ticks;
static uint8_t active;

void sonar_init(void) {
  DDRB |= (uint8_t)(1u << BOARD_TRIG_BIT);
  PORTB &= (uint8_t) ~((1u << BOARD_TRIG_BIT) | (1u << BOARD_ECHO_BIT)); /* no pull-up on ECHO */
  DDRB &= (uint8_t) ~(1u << BOARD_ECHO_BIT);
  active = 0;
}

void sonar_trigger(void) {
  PORTB |= (uint8_t)(1u << BOARD_TRIG_BIT);
  _delay_us(11); /* >= 10 us */
  PORTB &= (uint8_t) ~(1u << BOARD_TRIG_BIT);
  /* the echo rises only after the 8-cycle burst (~200 us): arming after
   * the pulse misses nothing */
  clock_echo_arm();
  trig_ticks = clock_ticks();
  active = 1;
}

uint8_t sonar_active(void) { return active; }

uint8_t sonar_poll(uint16_t *echo_us) {
  if (!active)
    return 0;
  uint32_t now, rise, fall;
  uint8_t st;
  /* one snapshot: a rise captured after "now" was read would look 35 min
   * old */
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    st = clock_echo.state;
    rise = clock_echo.rise;
    fall = clock_echo.fall;
    now = clock_ticks();
  }
  /* the rise must come within RISE_TIMEOUT of the trigger, the fall
   * within ECHO_TIMEOUT of the rise */
  if (st == ECHO_WAIT_RISE && (int32_t)(now - trig_ticks) < (int32_t)RISE_TIMEOUT_TICKS)
    return 0;
  if (st == ECHO_WAIT_FALL && (int32_t)(now - rise) < (int32_t)ECHO_TIMEOUT_TICKS)
    return 0;
  clock_echo_disarm();
  active = 0;
  *echo_us = sonar_echo_field(st != ECHO_WAIT_RISE, st == ECHO_DONE, (fall - rise) >> 1,
                              FW_SONAR_ECHO_TIMEOUT_US);
  return 1;
}
