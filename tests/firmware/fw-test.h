/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A tiny check macro for the firmware's host tests: counts failures. */
#ifndef FW_TEST_H
#define FW_TEST_H

#include <stdio.h>

static int fw_test_failures;

#define CHECK(cond)                                                                                \
  do {                                                                                             \
    if (!(cond)) {                                                                                 \
      fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond);                     \
      fw_test_failures++;                                                                          \
    }                                                                                              \
  } while (0)

#define CHECK_EQ(a, b)                                                                             \
  do {                                                                                             \
    long long va_ = (long long)(a), vb_ = (long long)(b);                                          \
    if (va_ != vb_) {                                                                              \
      fprintf(stderr, "%s:%d: %s == %lld, expected %s == %lld\n", __FILE__, __LINE__, #a, va_, #b, \
              vb_);                                                                                \
      fw_test_failures++;                                                                          \
    }                                                                                              \
  } while (0)

static inline int fw_test_done(const char *name) {
  if (fw_test_failures)
    fprintf(stderr, "%s: %d check(s) failed\n", name, fw_test_failures);
  else
    printf("%s: all checks passed\n", name);
  return fw_test_failures ? 1 : 0;
}

#endif
