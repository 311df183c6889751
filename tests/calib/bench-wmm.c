/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The World Magnetic Model's cost: one evaluation (a place, a height, a
 * date: the whole degree-12 synthesis) at random places, goal <= 20 µs.
 * A benchmark, not a test: it prints figures and fails only when the
 * model cannot be read or an evaluation fails.
 * Argument: the coefficient file.
 */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "../common/check.h"
#include "rs_wmm.h"

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + (double)ts.tv_nsec / 1e9;
}

static int cmp(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

int main(int argc, char **argv) {
  CHECK(argc == 2);
  FILE *f = fopen(argv[1], "rb");
  CHECK(f);
  static char text[1 << 16];
  size_t len = fread(text, 1, sizeof text - 1, f);
  fclose(f);
  rs_wmm_model m;
  rs_error err;
  CHECK(rs_wmm_parse(text, len, &m, &err));

  enum { places = 1000, runs = 21 };
  static rs_geo_location w[places];
  static double year[places];
  test_rng r = {7};
  for (int i = 0; i < places; i++) {
    w[i].lat_deg = 180 * test_uniform(&r) - 90;
    w[i].lon_deg = 360 * test_uniform(&r) - 180;
    w[i].height_m = 10000 * test_uniform(&r);
    year[i] = 2025 + 5 * test_uniform(&r);
  }
  double per[runs], sink = 0;
  for (int k = 0; k < runs; k++) {
    double t0 = now_s();
    for (int i = 0; i < places; i++) {
      rs_wmm_field out;
      CHECK(rs_wmm_evaluate(&m, &w[i], year[i], &out));
      sink += out.declination_deg;
    }
    per[k] = (now_s() - t0) / places * 1e6;
  }
  qsort(per, runs, sizeof *per, cmp);
  printf("%s, degree %d: one evaluation %.2f us median of %d runs of %d places (best %.2f us; "
         "goal <= 20 us)\n",
         m.name, m.degree, per[runs / 2], runs, places, per[0]);
  return isfinite(sink) ? 0 : 1;
}
