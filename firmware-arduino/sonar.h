/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * HC-SR04: a 10 us trigger on TRIG (PB1), the echo pulse timed by Timer1
 * input capture on ICP1 (PB0). Never waits for the echo: sonar_poll tells
 * when a measurement is over (the edges are timed by the capture unit, so
 * noticing a timeout late does not change the result).
 */
#ifndef SONAR_H
#define SONAR_H

#include <stdint.h>

void sonar_init(void);

/* Trigger a measurement now (the previous one must be over). */
void sonar_trigger(void);

/* 1 while a measurement runs */
uint8_t sonar_active(void);

/* 1 when the measurement is over: *echo_us is the RANGE echo field. */
uint8_t sonar_poll(uint16_t *echo_us);

#endif
