/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Assertions for the model tests: count failures, print where and why. */
#pragma once

#include <math.h>
#include <stdio.h>

static int model_failures;

#define CHECK(cond)                                                                                \
  do {                                                                                             \
    if (!(cond)) {                                                                                 \
      fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond);                     \
      model_failures++;                                                                            \
    }                                                                                              \
  } while (0)

/* |a - b| <= tol, printing both values when it fails */
#define CHECK_NEAR(a, b, tol)                                                                      \
  do {                                                                                             \
    double a_ = (a), b_ = (b);                                                                     \
    if (!(fabs(a_ - b_) <= (tol))) {                                                               \
      fprintf(stderr, "%s:%d: %s = %.9g, expected %s = %.9g (tolerance %g)\n", __FILE__, __LINE__, \
              #a, a_, #b, b_, (double)(tol));                                                      \
      model_failures++;                                                                            \
    }                                                                                              \
  } while (0)

#define CHECK_DONE()                                                                               \
  do {                                                                                             \
    if (model_failures)                                                                            \
      fprintf(stderr, "%d check(s) failed\n", model_failures);                                     \
    return model_failures ? 1 : 0;                                                                 \
  } while (0)
