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
  /* in 16 us units, busy * 1000 fits 32 bits for 68 s */
  uint32_t total = (now - l->since_us) >> 4;
  uint32_t busy = l->busy_us >> 4;
  uint16_t pm = 0;
  if (total)
    pm = busy >= total ? 1000u : (uint16_t)(busy * 1000u / total);
  *max_pass_us = l->max_pass_us;
  load_init(l, now);
  return pm;
}

void uptime_init(uptime *u, uint32_t now) {
  u->ms = 0;
  u->last_us = now;
  u->rem_us = 0;
}

uint32_t uptime_ms(uptime *u, uint32_t now) {
  uint32_t d = now - u->last_us + u->rem_us;
  u->last_us = now;
  u->ms += d / 1000u;
  u->rem_us = (uint16_t)(d % 1000u);
  return u->ms;
}

due_result periodic_due(uint32_t *next, uint32_t period_us, uint32_t now,
                        uint32_t *t_sample) {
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
