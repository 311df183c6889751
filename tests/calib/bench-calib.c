/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Calibration figures: the time of a fit of 10 000 readings for each method
 * (goal for the ellipsoid: <= 10 ms), of a whole calibration with its
 * quality gates, and of collecting 2 000 000 readings with every one kept
 * (`calibrate mag --no-thin`; goal <= 2 s). A benchmark, not a test: it
 * prints figures and fails only when a fit fails.
 */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "mag-sim.h"
#include "rs_mag.h"

static double now_ms(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec / 1e6;
}

/* CPU time of this thread [ms]: the machine is shared, and wall time
 * swings with what others run. */
static double cpu_ms(void) {
  struct timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec / 1e6;
}

static int cmp(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

int main(void) {
  const size_t n = 10000;
  const int runs = 21;
  test_rng r = {99};
  sim_world w;
  sim_world_random(&w, &r, 2.0, 0.3, 0.15, 1);
  double(*m)[3] = malloc(n * sizeof *m);
  CHECK(m);
  for (size_t i = 0; i < n; i++) {
    double R[3][3];
    sim_random_rot(&r, R);
    sim_read(&w, &r, R, m[i], NULL);
  }
  printf("%zu readings, %d runs each: median and best time\n", n, runs);
  for (int method = 0; method < 3; method++) {
    double t[21];
    for (int k = 0; k < runs; k++) {
      rs_mag_fit f;
      double t0 = now_ms();
      CHECK(rs_mag_fit_method((rs_mag_method)method, (const double(*)[3])m, n, NULL, &f) ==
            RS_MAG_FIT_OK);
      t[k] = now_ms() - t0;
    }
    qsort(t, runs, sizeof *t, cmp);
    printf("  fit %-10s %7.2f ms  (best %.2f ms)\n", rs_mag_method_name((rs_mag_method)method),
           t[runs / 2], t[0]);
  }
  double t[21];
  for (int k = 0; k < runs; k++) {
    rs_calib c;
    rs_mag_quality q;
    double t0 = now_ms();
    rs_mag_calibrate((const double(*)[3])m, n, NULL, NULL, &c, &q);
    t[k] = now_ms() - t0;
    CHECK(q.fitted);
  }
  qsort(t, runs, sizeof *t, cmp);
  printf("  calibrate (ellipsoid, outlier passes, wobble, coverage) %7.2f ms  (best %.2f ms)\n",
         t[runs / 2], t[0]);
  free(m);

  /* collecting: 2 M readings turning through every direction, kept as
   * `calibrate mag --no-thin` keeps them (separation 1e-300, capacity n),
   * then with the wizard's automatic thinning */
  const size_t big = 2000000;
  double(*bm)[3] = malloc(big * sizeof *bm);
  CHECK(bm);
  for (size_t i = 0; i < big; i++) {
    double R[3][3];
    sim_random_rot(&r, R);
    sim_read(&w, &r, R, bm[i], NULL);
  }
  static const struct {
    double sep;
    const char *what;
  } runs_sep[] = {{1e-300, "every one kept (1e-300):"},
                  {1e-150, "repeats dropped (1e-150):"},
                  {0, "automatic thinning:"}};
  for (int k = 0; k < 3; k++) {
    rs_mag_collect_config cfg = {runs_sep[k].sep, big, 100};
    rs_mag_collector *col = rs_mag_collector_new(&cfg);
    CHECK(col);
    double t0 = now_ms(), c0 = cpu_ms();
    for (size_t i = 0; i < big; i++)
      rs_mag_collector_add(col, bm[i], NULL);
    double ms = cpu_ms() - c0, wall = now_ms() - t0;
    printf("  collect %zu readings, %-24s %6.0f ms CPU (%.0f ms wall), %zu kept%s\n", big,
           runs_sep[k].what, ms, wall, rs_mag_collector_count(col),
           k == 0 ? "  (--no-thin; goal <= 2000 ms)" : "");
    rs_mag_collector_free(col);
  }
  free(bm);
  return 0;
}
