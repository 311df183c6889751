/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Time arithmetic of the main loop: wrap-safe deadlines on the 32-bit us
 * clock (it wraps every 71.6 min) and the CPU load meter.
 * Pure logic.
 */
#ifndef SCHED_H
#define SCHED_H

#include <stdint.h>

/* 1 when now is at or past due (valid while they are < 35 min apart) */
static inline uint8_t time_reached(uint32_t now, uint32_t due) { return (int32_t)(now - due) >= 0; }

/* the earlier of two deadlines, seen from now */
static inline uint32_t time_earlier(uint32_t now, uint32_t a, uint32_t b) {
  return (a - now) <= (b - now) ? a : b;
}

typedef enum {
  DUE_NOT = 0,
  DUE_ON_TIME = 1, /* *t_sample: the nominal time, the grid goes on */
  DUE_LATE = 2     /* more than a period late: the grid restarts at now */
} due_result;

/* A periodic job on a fixed grid: *next is its next time. When due, *next
 * moves one period on and *t_sample gets the time this run stands for. */
/* (out of line: its three callers in the main loop would each get a copy
 * of its 32-bit compares, ~130 B of flash) */
due_result periodic_due(uint32_t *next, uint32_t period_us, uint32_t now, uint32_t *t_sample)
    __attribute__((noinline));

typedef struct {
  uint32_t since_us; /* start of the measured period */
  uint32_t busy_us;  /* main-loop time spent working in it */
  uint16_t max_pass_us;
} load_meter;

void load_init(load_meter *l, uint32_t now);
/* one main-loop pass from t0 to t1 */
void load_pass(load_meter *l, uint32_t t0, uint32_t t1);
/* busy over total since the last take, per mille (periods of 1 ms to
 * 71 min, 0.1 % steps from 1 s on); *max_pass_us gets the longest pass;
 * starts a new period at now */
uint16_t load_take(load_meter *l, uint32_t now, uint16_t *max_pass_us);

#endif
