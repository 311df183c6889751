/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Timer1, free running at prescaler 8 (0.5 us ticks, wraps every 32.77 ms),
 * is the rig's one time base: the us clock (overflows counted in software),
 * the IMU sample tick (compare A, exact multiples of the period), a wake-up
 * alarm for the main loop (compare B) and the HC-SR04 echo timing (input
 * capture on ICP1).
 */
#ifndef CLOCK_H
#define CLOCK_H

#include <stdint.h>

/* set by every interrupt that gives the main loop something to do */
extern volatile uint8_t clock_work;

/* Start the timer at 0 us; IMU tick i (1, 2, ...) comes at i * period_us.
 * Returns the time of the first. */
uint32_t clock_init(uint16_t period_us);

/* IMU ticks since clock_init (times the period: the uptime) */
uint32_t clock_imu_ticks(void);

/* us since clock_init, wrapping every 2^32 us */
uint32_t clock_us(void);
/* 0.5 us ticks, 32 bits (wraps every 35.8 min): for intervals */
uint32_t clock_ticks(void);

/* Wake the main loop d_us after now (d_us < 32 ms: the compare unit sees
 * 16 bits). */
void clock_wake_in(uint32_t now, uint32_t d_us);

/* Busy wait, with the watchdog fed: only while booting. */
void clock_delay_ms(uint16_t ms);

/* ---- HC-SR04 echo capture ------------------------------------------------ */
typedef enum { ECHO_IDLE, ECHO_WAIT_RISE, ECHO_WAIT_FALL, ECHO_DONE } echo_state;
typedef struct {
  volatile uint8_t state; /* echo_state */
  volatile uint32_t rise; /* ticks */
  volatile uint32_t fall;
} echo_capture;
extern echo_capture clock_echo;

/* arm the capture for a rising edge (call right after the trigger pulse) */
void clock_echo_arm(void);
/* stop capturing (a timeout) */
void clock_echo_disarm(void);

#endif
