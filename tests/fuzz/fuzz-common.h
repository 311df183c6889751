/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Helpers shared by the libFuzzer harnesses: a check that aborts (the
 * fuzzer then keeps the input as a crash), a hash of the input to pick
 * chunk sizes and options without spending input bytes on them, and
 * NUL-terminated copies of the input.
 */
#pragma once

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define FUZZ_CHECK(cond)                                                                           \
  do {                                                                                             \
    if (!(cond)) {                                                                                 \
      fprintf(stderr, "%s:%d: property failed: %s\n", __FILE__, __LINE__, #cond);                  \
      abort();                                                                                     \
    }                                                                                              \
  } while (0)

/* FNV-1a of the input: a stable choice per input */
static inline uint32_t fuzz_hash(const uint8_t *data, size_t size) {
  uint32_t h = 2166136261u;
  for (size_t i = 0; i < size; i++)
    h = (h ^ data[i]) * 16777619u;
  return h;
}

/* the next value of a small PRNG seeded from the hash */
static inline uint32_t fuzz_next(uint32_t *s) {
  *s = *s * 1103515245u + 12345u;
  return *s >> 8;
}

/* A NUL-terminated copy (free it): parsers get text with a terminator
 * they must not rely on, and ASan sees reads past len as the copy's end. */
static inline char *fuzz_text(const uint8_t *data, size_t size) {
  char *t = malloc(size + 1);
  if (!t)
    abort();
  if (size)
    memcpy(t, data, size);
  t[size] = '\0';
  return t;
}

/* Exactly size bytes, no terminator: a read past the end is an ASan error. */
static inline char *fuzz_exact(const uint8_t *data, size_t size) {
  char *t = malloc(size ? size : 1);
  if (!t)
    abort();
  if (size)
    memcpy(t, data, size);
  return t;
}

/* Two doubles equal as values, NaN equal to NaN. */
static inline int fuzz_same(double a, double b) { return (isnan(a) && isnan(b)) || a == b; }
