/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Test helper: write a generated capture of the rig's link (tests/core's
 * gen-capture) to a file, for the command-line tests to import.
 * usage: cli-capture OUT.bin [SECONDS] */
#include <stdio.h>
#include <stdlib.h>

#include "../core/gen-capture.h"

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: cli-capture OUT.bin [SECONDS]\n");
    return 2;
  }
  FILE *f = fopen(argv[1], "wb");
  if (!f) {
    perror(argv[1]);
    return 1;
  }
  gen_capture_opts o = {.seconds = argc > 2 ? atof(argv[2]) : 5.0, .t0_us = 1000, .seed = 1};
  gen_capture_stats st;
  int rc = gen_capture_write(f, &o, &st);
  return fclose(f) != 0 || rc != 0;
}
