/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Writes a seed corpus for fuzz-decoder: valid streams, so the fuzzer
 * starts from frames that pass the checks. Usage: fuzz-seed-corpus DIR */
#include <stdio.h>
#include <stdlib.h>

#include "proto-gen.h"

int main(int argc, char **argv) {
  if (argc != 2) {
    fprintf(stderr, "usage: %s DIR\n", argv[0]);
    return 2;
  }
  gen_rng r = {17};
  for (int f = 0; f < 32; f++) {
    char path[4096];
    snprintf(path, sizeof path, "%s/seed-%02d", argv[1], f);
    FILE *out = fopen(path, "wb");
    if (!out) {
      perror(path);
      return 1;
    }
    uint8_t mode = (uint8_t)(f % 4 == 3 ? 1 : f % 4 == 2 ? 2 : 0);
    fputc(mode, out);
    if (mode == 1) {
      for (int i = 0; i < 14; i++)
        fputc((int)gen_below(&r, 256), out);
    } else {
      int n = 1 + (int)gen_below(&r, 5);
      for (int i = 0; i < n; i++) {
        rs_msg m;
        uint8_t buf[RS_FRAME_MAX];
        gen_msg(&r, &m, 0, (uint16_t)(i + f * 10));
        size_t len = rs_encode(&m, buf, sizeof buf);
        fwrite(buf, 1, len, out);
      }
    }
    fclose(out);
  }
  return 0;
}
