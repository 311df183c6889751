/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Small helpers for the emulated-board tests. */
#ifndef SIM_TEST_H
#define SIM_TEST_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "sim_i2c.h"

static int sim_test_failures __attribute__((unused));

#define CHECK(cond)                                                                                \
  do {                                                                                             \
    if (!(cond)) {                                                                                 \
      fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond);                     \
      sim_test_failures++;                                                                         \
    }                                                                                              \
  } while (0)

#define CHECK_NEAR(a, b, tol)                                                                      \
  do {                                                                                             \
    double a_ = (a), b_ = (b), t_ = (tol);                                                         \
    if (!(fabs(a_ - b_) <= t_)) {                                                                  \
      fprintf(stderr, "%s:%d: %s = %.9g, expected %s = %.9g within %.3g\n", __FILE__, __LINE__,    \
              #a, a_, #b, b_, t_);                                                                 \
      sim_test_failures++;                                                                         \
    }                                                                                              \
  } while (0)

#define CHECK_EQ_INT(a, b)                                                                         \
  do {                                                                                             \
    long long a_ = (long long)(a), b_ = (long long)(b);                                            \
    if (a_ != b_) {                                                                                \
      fprintf(stderr, "%s:%d: %s = %lld, expected %s = %lld\n", __FILE__, __LINE__, #a, a_, #b,    \
              b_);                                                                                 \
      sim_test_failures++;                                                                         \
    }                                                                                              \
  } while (0)

static inline int sim_test_done(const char *name) {
  if (sim_test_failures) {
    fprintf(stderr, "%s: %d checks failed\n", name, sim_test_failures);
    return 1;
  }
  printf("%s: all checks passed\n", name);
  return 0;
}

/* register write: SLA+W, register, values, STOP; 1 when all acknowledged */
static inline int i2c_wr(sim_i2c_bus *b, double t, uint8_t addr, uint8_t reg, const uint8_t *v,
                         int n) {
  int ok = sim_i2c_start(b, t, (uint8_t)(addr << 1));
  ok = ok && sim_i2c_write(b, t, reg);
  for (int i = 0; ok && i < n; i++)
    ok = sim_i2c_write(b, t, v[i]);
  sim_i2c_stop(b, t);
  return ok;
}

static inline int i2c_wr1(sim_i2c_bus *b, double t, uint8_t addr, uint8_t reg, uint8_t v) {
  return i2c_wr(b, t, addr, reg, &v, 1);
}

/* register read: SLA+W, register, repeated START, SLA+R, n bytes, STOP */
static inline int i2c_rd(sim_i2c_bus *b, double t, uint8_t addr, uint8_t reg, uint8_t *out, int n) {
  int ok = sim_i2c_start(b, t, (uint8_t)(addr << 1)) && sim_i2c_write(b, t, reg) &&
           sim_i2c_start(b, t, (uint8_t)(addr << 1 | 1));
  for (int i = 0; ok && i < n; i++)
    out[i] = sim_i2c_read(b, t, i + 1 < n);
  sim_i2c_stop(b, t);
  return ok;
}

static inline int16_t be16(const uint8_t *p) { return (int16_t)(uint16_t)(p[0] << 8 | p[1]); }
static inline int16_t le16(const uint8_t *p) { return (int16_t)(uint16_t)(p[1] << 8 | p[0]); }

#endif
