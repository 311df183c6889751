/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * gen-capture: a raw byte capture of the rig's link at its default rates,
 * as long as asked (a day in a few seconds, where rig-sim takes a day),
 * for `rigscope-cli import` and the day-long session benchmark.
 * Usage: gen-capture [--hours H] [--drop-every K] [--seed S] OUT.bin
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gen-capture.h"

int main(int argc, char **argv) {
  gen_capture_opts o = {.seconds = 3600, .t0_us = 123456, .seed = 1};
  const char *out = NULL;
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--hours") && i + 1 < argc)
      o.seconds = strtod(argv[++i], NULL) * 3600;
    else if (!strcmp(argv[i], "--drop-every") && i + 1 < argc)
      o.drop_every = (unsigned)strtoul(argv[++i], NULL, 10);
    else if (!strcmp(argv[i], "--seed") && i + 1 < argc)
      o.seed = (uint32_t)strtoul(argv[++i], NULL, 10);
    else if (argv[i][0] != '-' && !out)
      out = argv[i];
    else {
      fprintf(stderr, "usage: gen-capture [--hours H] [--drop-every K] [--seed S] OUT.bin\n");
      return 2;
    }
  }
  if (!out || !(o.seconds > 0)) {
    fprintf(stderr, "gen-capture: name the capture file to write, and a positive --hours\n");
    return 2;
  }
  FILE *f = fopen(out, "wb");
  if (!f) {
    perror(out);
    return 1;
  }
  gen_capture_stats st;
  int rc = gen_capture_write(f, &o, &st);
  if (fclose(f) != 0 || rc != 0) {
    fprintf(stderr, "gen-capture: could not write %s: is the disk full?\n", out);
    return 1;
  }
  printf("%s: %.2f h, %llu frames (%llu left out), %.1f MB\n", out, o.seconds / 3600,
         (unsigned long long)st.written, (unsigned long long)st.dropped, st.bytes / 1e6);
  return 0;
}
