/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The rig's wiring on the Arduino Uno (ATmega328P at 16 MHz). The emulated
 * board (sim/) wires its parts to the same pins.
 *
 *   I2C SDA     PC4  A4   MPU6050 0x68, HMC5883L 0x1E (or QMC5883L 0x0D)
 *   I2C SCL     PC5  A5
 *   HC-SR04 TRIG PB1 D9
 *   HC-SR04 ECHO PB0 D8   ICP1, Timer1 input capture; no pull-up
 *   UART RX/TX  PD0/PD1 D0/D1  APC-220 TXD/RXD, RS_BAUD 8N1
 *   LED         PB5  D13
 */
#ifndef BOARD_H
#define BOARD_H

#include <avr/io.h>

#define BOARD_SDA_BIT PC4
#define BOARD_SCL_BIT PC5
#define BOARD_TRIG_BIT PB1
#define BOARD_ECHO_BIT PB0
#define BOARD_LED_BIT PB5

static inline void board_led(uint8_t on) {
  if (on)
    PORTB |= (uint8_t)(1u << BOARD_LED_BIT);
  else
    PORTB &= (uint8_t) ~(1u << BOARD_LED_BIT);
}
static inline void board_led_toggle(void) { PINB = (uint8_t)(1u << BOARD_LED_BIT); }

#endif
