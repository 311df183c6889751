/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * HC-SR04 timing model. A trigger pulse of at least 10 µs starts a
 * measurement on its falling edge: after echo_delay the echo pin rises and
 * stays high for the round trip 2 d / c (c = 331.3 + 0.606 T m/s), or for
 * no_target (38 ms) when nothing is in range (beyond 4 m, or the target is
 * outside the beam). A trigger during a measurement is ignored. The model
 * only computes times; the board drives the pin.
 */
#ifndef SIM_HCSR04_H
#define SIM_HCSR04_H

#include <stdint.h>

#include "sim_world.h"

#define SIM_HCSR04_MAX_M 4.0
#define SIM_HCSR04_MIN_M 0.02

typedef struct {
  const sim_world_cfg *world;
  int connected;       /* 0: the echo never rises */
  double echo_delay_s; /* trigger fall to echo rise */
  double no_target_s;  /* echo width when nothing answers */
  int trig;
  double trig_rise_t;
  double busy_until;
  double last_width_s; /* of the last measurement started */
  double last_range_m; /* truth behind it, < 0: no echo */
  uint32_t triggers, ignored, short_pulses, no_echo;
} sim_hcsr04;

void sim_hcsr04_init(sim_hcsr04 *s, const sim_world_cfg *world);
double sim_hcsr04_sound_speed(double temp_c);
/*
 * The trigger pin is now level at time t. Returns 1 when this started a
 * measurement: the echo rises at *rise and falls at *fall (absolute s).
 */
int sim_hcsr04_trig(sim_hcsr04 *s, double t, int level, double *rise, double *fall);

#endif
