/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "sched.h"

void load_init(load_meter *l, uint32_t now) {
  l->since_us = now;
  l->busy_us = 0;
  l->max_pass_us = 0;
}

void load_pass(load_meter *l, uint32_t t0, uint32_t t1) {
  uint32_t d = t1 - t0;
  l->busy_us += d;
  if (d > l->max_pass_us)
    l->max_pass_us = d > 0xFFFFu ? 0xFFFFu : (uint16_t)d;
}

uint16_t load_take(load_meter *l, uint32_t now, uint16_t *max_pass_us) {
  /* one division: busy over total in ms */
  uint32_t total_ms = (now - l->since_us) / 1000u;
  uint16_t pm = 0;
  if (total_ms)
    pm = l->busy_us >= total_ms * 1000u ? 1000u : (uint16_t)(l->busy_us / total_ms);
  *max_pass_us = l->max_pass_us;
  load_init(l, now);
  return pm;
}

due_result periodic_due(uint32_t *next, uint32_t period_us, uint32_t now, uint32_t *t_sample) {
  if (!time_reached(now, *next))
    return DUE_NOT;
  *t_sample = *next;
  *next += period_us;
  if (!time_reached(now, *next))
    return DUE_ON_TIME;
  *t_sample = now;
  *next = now + period_us;
  return DUE_LATE;
}
