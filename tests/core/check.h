/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Minimal checks for the plain-C core tests (no GLib). */
#pragma once

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#define CHECK(cond)                                                                    \
  do {                                                                                 \
    if (!(cond)) {                                                                     \
      fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond);         \
      exit(1);                                                                         \
    }                                                                                  \
  } while (0)

#define CHECK_NEAR(a, b, tol)                                                          \
  do {                                                                                 \
    double a_ = (a), b_ = (b);                                                         \
    if (!(fabs(a_ - b_) <= (tol))) {                                                   \
      fprintf(stderr, "%s:%d: %s = %.9g, expected %s = %.9g (±%g)\n", __FILE__,       \
              __LINE__, #a, a_, #b, b_, (double)(tol));                                \
      exit(1);                                                                         \
    }                                                                                  \
  } while (0)
