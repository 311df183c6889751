/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Seeded random numbers (xoshiro256** seeded through splitmix64), one
 * stream per part so a part's noise does not depend on what the others
 * drew: runs with the same --seed are identical.
 */
#ifndef SIM_RNG_H
#define SIM_RNG_H

#include <stdint.h>

typedef struct {
  uint64_t s[4];
  int have_spare;
  double spare;
} sim_rng;

/* stream: a small number naming the part (so parts get distinct streams) */
void sim_rng_seed(sim_rng *r, uint64_t seed, uint64_t stream);
uint64_t sim_rng_u64(sim_rng *r);
/* uniform in [0, 1) */
double sim_rng_uniform(sim_rng *r);
/* standard normal */
double sim_rng_gauss(sim_rng *r);
/* 1 with probability p */
int sim_rng_chance(sim_rng *r, double p);

#endif
