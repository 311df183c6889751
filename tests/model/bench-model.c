/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Estimator throughput: one hour of 100 Hz data (gyro, accelerometer, 75 Hz
 * magnetometer; a hand-held tumble) through every estimator, timed.
 * Goal: all of them together in at most 1 s of CPU time, and the offline
 * estimator over the whole hour in at most 3 s. A benchmark: it prints the
 * figures and fails only if an estimator produces nonsense.
 */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "rs_estimator.h"
#include "rs_maths.h"
#include "rs_synth.h"

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts); /* CPU time: a busy machine does not count */
  return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

int main(void) {
  const double seconds = 3600.0;
  rs_sensor_params p;
  rs_sensor_params_default(&p);
  size_t cap = (size_t)(seconds * p.rate) + 10;
  rs_est_sample *s = malloc(cap * sizeof *s);
  if (!s)
    return 1;
  double t0 = now_s();
  size_t n = rs_synth_run(RS_MOTION_TUMBLE, &p, NULL, seconds, s, NULL, cap);
  printf("generated %zu sample sets (%.0f s at %.0f Hz) in %.2f s\n", n, seconds, p.rate,
         now_s() - t0);
  double total = 0;
  int bad = 0;
  for (int k = 0; k < RS_EST_COUNT; k++) {
    if (k == RS_EST_OFFLINE)
      continue; /* sample by sample it is the robust filter: timed whole below */
    rs_est e;
    rs_est_init(&e, (rs_est_kind)k, NULL);
    double q[4], acc = 0;
    t0 = now_s();
    for (size_t i = 0; i < n; i++) {
      rs_est_update(&e, &s[i]);
      rs_est_quat(&e, q);
      acc += q[0];
    }
    double dt = now_s() - t0;
    total += dt;
    if (!(acc == acc) || !rs_q_finite(q) || e.updates != n)
      bad++;
    printf("  %-10s %.3f s  (%.0f ns per sample set)\n", rs_est_name((rs_est_kind)k), dt,
           dt / (double)n * 1e9);
  }
  printf("all estimators: %.3f s for one hour of data (goal <= 1 s: %s)\n", total,
         total <= 1.0 ? "met" : "NOT met");
  double(*q)[4] = malloc(n * sizeof *q);
  t0 = now_s();
  if (!q || !rs_est_offline(s, n, NULL, q, NULL))
    bad++;
  printf("  %-10s %.3f s for the whole hour (goal <= 3 s)\n", "offline", now_s() - t0);
  free(q);
  free(s);
  return bad ? 1 : 0;
}
