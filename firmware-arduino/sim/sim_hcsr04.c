/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "sim_hcsr04.h"

#include <string.h>

void sim_hcsr04_init(sim_hcsr04 *s, const sim_world_cfg *world) {
  memset(s, 0, sizeof *s);
  s->world = world;
  s->connected = 1;
  s->echo_delay_s = 460e-6; /* the 8-cycle 40 kHz burst and the module's set-up */
  s->no_target_s = 0.038;
  s->busy_until = -1;
}

double sim_hcsr04_sound_speed(double temp_c) { return 331.3 + 0.606 * temp_c; }

int sim_hcsr04_trig(sim_hcsr04 *s, double t, int level, double *rise, double *fall) {
  level = level != 0;
  if (level == s->trig)
    return 0; /* pin IRQs repeat on every port write: only edges count */
  s->trig = level;
  if (level) {
    s->trig_rise_t = t;
    return 0;
  }
  if (t - s->trig_rise_t < 10e-6 - 1e-9) {
    s->short_pulses++;
    return 0;
  }
  if (t < s->busy_until) {
    s->ignored++;
    return 0;
  }
  s->triggers++;
  if (!s->connected) {
    s->last_range_m = -1;
    s->last_width_s = 0;
    return 0;
  }
  sim_truth tr;
  sim_world_truth(s->world, t, &tr);
  double width;
  double d = tr.range_m;
  if (d < 0 || d > SIM_HCSR04_MAX_M) {
    width = s->no_target_s;
    s->last_range_m = -1;
    s->no_echo++;
  } else {
    if (d < SIM_HCSR04_MIN_M)
      d = SIM_HCSR04_MIN_M;
    width = 2 * d / sim_hcsr04_sound_speed(s->world->air_temp_c);
    s->last_range_m = d;
  }
  s->last_width_s = width;
  *rise = t + s->echo_delay_s;
  *fall = *rise + width;
  s->busy_until = *fall;
  return 1;
}
