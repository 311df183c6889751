/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * A harness that crashes on its seed, for the test that run-fuzz.sh turns
 * a crash into a failure (libFuzzer's own exit status, 77, reads as
 * "skipped" to meson: a crashing fuzz target once passed as SKIP).
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  if (size >= 5 && memcmp(data, "crash", 5) == 0)
    abort();
  return 0;
}
