/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Test helpers for the plain C libraries: assertions that say where. */
#pragma once

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define CHECK(cond)                                                                                \
  do {                                                                                             \
    if (!(cond)) {                                                                                 \
      fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond);                     \
      exit(1);                                                                                     \
    }                                                                                              \
  } while (0)

#define CHECK_NEAR(a, b, tol)                                                                      \
  do {                                                                                             \
    double a_ = (a), b_ = (b);                                                                     \
    if (!(fabs(a_ - b_) <= (tol))) {                                                               \
      fprintf(stderr, "%s:%d: check failed: %s = %.12g, %s = %.12g (tolerance %g)\n", __FILE__,    \
              __LINE__, #a, a_, #b, b_, (double)(tol));                                            \
      exit(1);                                                                                     \
    }                                                                                              \
  } while (0)

/* haystack contains needle */
#define CHECK_HAS(haystack, needle)                                                                \
  do {                                                                                             \
    const char *h_ = (haystack), *n_ = (needle);                                                   \
    if (!strstr(h_, n_)) {                                                                         \
      fprintf(stderr, "%s:%d: check failed: \"%s\" does not contain \"%s\"\n", __FILE__, __LINE__, \
              h_, n_);                                                                             \
      exit(1);                                                                                     \
    }                                                                                              \
  } while (0)

#define CHECK_STR(a, b)                                                                            \
  do {                                                                                             \
    const char *a_ = (a), *b_ = (b);                                                               \
    if (strcmp(a_, b_)) {                                                                          \
      fprintf(stderr, "%s:%d: check failed:\n  got      \"%s\"\n  expected \"%s\"\n", __FILE__,    \
              __LINE__, a_, b_);                                                                   \
      exit(1);                                                                                     \
    }                                                                                              \
  } while (0)

/* splitmix64: a small seeded generator for reproducible test data */
typedef struct {
  unsigned long long s;
} test_rng;
static inline unsigned long long test_next(test_rng *r) {
  unsigned long long z = (r->s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
/* uniform in [0, 1) */
static inline double test_uniform(test_rng *r) { return (double)(test_next(r) >> 11) * 0x1.0p-53; }
/* standard normal (Box-Muller) */
static inline double test_normal(test_rng *r) {
  double u = test_uniform(r), v = test_uniform(r);
  if (u < 1e-300)
    u = 1e-300;
  return sqrt(-2.0 * log(u)) * cos(6.283185307179586 * v);
}
