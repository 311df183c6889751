/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The wizard's collector: thinning, capacity, live coverage, calibrating. */
#include <stdio.h>
#include <stdlib.h>

#include "mag-sim.h"
#include "rs_mag.h"

int main(void) {
  test_rng r = {77};
  sim_world w;
  sim_world_random(&w, &r, 2.0, 0.2, 0.1, 0);
  rs_mag_collect_config cfg = {0.5, 5000, 100};
  rs_mag_collector *c = rs_mag_collector_new(&cfg);
  CHECK(c);
  CHECK(rs_mag_collector_grid(c)->n == 100);

  /* holding still: one reading kept, the rest are near-duplicates */
  double R[3][3], m[3], f[3];
  sim_rot(0.3, 0.1, -0.2, R);
  sim_world quiet = w;
  quiet.mag_noise = 0;
  for (int i = 0; i < 100; i++) {
    sim_read(&quiet, &r, R, m, f);
    rs_mag_add_status st = rs_mag_collector_add(c, m, f);
    CHECK(i == 0 ? st == RS_MAG_ADDED : st == RS_MAG_DUPLICATE);
  }
  CHECK(rs_mag_collector_count(c) == 1 && rs_mag_collector_duplicates(c) == 99);
  /* with the sensor's noise, hardly any more (the noise is 0.15 µT per axis) */
  for (int i = 0; i < 100; i++) {
    sim_read(&w, &r, R, m, f);
    rs_mag_collector_add(c, m, f);
  }
  CHECK(rs_mag_collector_count(c) <= 6);
  CHECK(rs_mag_collector_coverage(c, NULL, NULL) == 0); /* no centre yet */

  /* turning through every direction: coverage grows to full */
  double last = 0;
  for (int i = 0; i < 6000; i++) {
    sim_random_rot(&r, R);
    sim_read(&w, &r, R, m, f);
    rs_mag_collector_add(c, m, f);
    if (i % 1000 == 999) {
      double cov = rs_mag_collector_coverage(c, NULL, NULL);
      CHECK(cov >= last);
      last = cov;
    }
  }
  unsigned counts[RS_SPHERE_MAX_REGIONS];
  double centre[3];
  double cov = rs_mag_collector_coverage(c, counts, centre);
  CHECK(cov >= 90);
  /* the live centre is a sphere fit: near the hard iron (soft iron biases it a little) */
  for (int a = 0; a < 3; a++)
    CHECK_NEAR(centre[a], w.b[a], 3);
  size_t n = rs_mag_collector_count(c), sum = 0;
  for (int k = 0; k < 100; k++)
    sum += counts[k];
  CHECK(sum == n && n == 5000); /* capacity reached */
  CHECK(rs_mag_collector_offered(c) == 6200);
  /* no two kept readings are closer than the separation */
  const double(*s)[3] = rs_mag_collector_samples(c);
  for (size_t i = 0; i < n; i += 7)
    for (size_t j = i + 1; j < n; j++) {
      double d0 = s[i][0] - s[j][0], d1 = s[i][1] - s[j][1], d2 = s[i][2] - s[j][2];
      CHECK(d0 * d0 + d1 * d1 + d2 * d2 >= 0.25);
    }
  CHECK(rs_mag_collector_add(c, (double[3]){1e3, 1e3, 1e3}, NULL) == RS_MAG_FULL);
  CHECK(rs_mag_collector_add(c, (double[3]){NAN, 0, 0}, NULL) == RS_MAG_REJECTED);
  CHECK(rs_mag_collector_accel(c) != NULL);

  rs_calib cal;
  rs_mag_quality q;
  rs_mag_options o;
  rs_mag_options_default(&o);
  o.unit = "uT";
  CHECK(rs_mag_collector_calibrate(c, &o, &cal, &q));
  CHECK(q.samples == 5000 && isfinite(q.inclination_deg));
  CHECK_NEAR(q.inclination_deg, w.incl_deg, 0.5);

  /* starting again forgets everything; the automatic separation is 1 % */
  rs_mag_collector_reset(c);
  CHECK(rs_mag_collector_count(c) == 0 && rs_mag_collector_offered(c) == 0);
  rs_mag_collector_free(c);
  c = rs_mag_collector_new(NULL);
  CHECK(c);
  double first[3] = {30, 40, 0};
  CHECK(rs_mag_collector_add(c, first, NULL) == RS_MAG_ADDED);
  CHECK_NEAR(rs_mag_collector_separation(c), 0.5, 1e-12);
  CHECK(rs_mag_collector_add(c, (double[3]){30.4, 40, 0}, NULL) == RS_MAG_DUPLICATE);
  CHECK(rs_mag_collector_add(c, (double[3]){30.6, 40, 0}, NULL) == RS_MAG_ADDED);
  CHECK(rs_mag_collector_accel(c) == NULL);
  rs_mag_collector_free(c);
  /* "keep everything" (--no-thin: a separation of 1e-300, whose square is
   * 0): every reading kept, repeats too, readings far out (1e300) handled.
   * The cell numbers once overflowed int64 here (undefined behaviour that
   * put every reading in one hash bucket) */
  rs_mag_collect_config all = {1e-300, 20000, 100};
  c = rs_mag_collector_new(&all);
  CHECK(c);
  for (int i = 0; i < 12000; i++) {
    sim_random_rot(&r, R);
    sim_read(&w, &r, R, m, f);
    CHECK(rs_mag_collector_add(c, m, f) == RS_MAG_ADDED);
  }
  CHECK(rs_mag_collector_add(c, rs_mag_collector_samples(c)[5], NULL) == RS_MAG_ADDED);
  double far[3] = {1e300, -1e300, 1e300};
  CHECK(rs_mag_collector_add(c, far, NULL) == RS_MAG_ADDED);
  CHECK(rs_mag_collector_add(c, far, NULL) == RS_MAG_ADDED);
  CHECK(rs_mag_collector_count(c) == 12003 && rs_mag_collector_duplicates(c) == 0);
  rs_mag_collector_free(c);
  /* the finest separation that still squares to a number: repeats dropped,
   * a reading 1e-9 away kept */
  rs_mag_collect_config fine = {1e-150, 20000, 100};
  c = rs_mag_collector_new(&fine);
  CHECK(c);
  for (int i = 0; i < 2000; i++) {
    sim_random_rot(&r, R);
    sim_read(&w, &r, R, m, f);
    rs_mag_collector_add(c, m, f);
  }
  const double(*k)[3] = rs_mag_collector_samples(c);
  size_t kept = rs_mag_collector_count(c);
  CHECK(kept + rs_mag_collector_duplicates(c) == 2000 && kept > 1900);
  CHECK(rs_mag_collector_add(c, k[0], NULL) == RS_MAG_DUPLICATE);
  CHECK(rs_mag_collector_add(c, k[kept / 2], NULL) == RS_MAG_DUPLICATE);
  double moved[3] = {k[7][0] + 1e-9, k[7][1], k[7][2]};
  CHECK(rs_mag_collector_add(c, moved, NULL) == RS_MAG_ADDED);
  rs_mag_collector_free(c);
  /* a large separation next to readings beyond 2^52 cells still finds them */
  rs_mag_collect_config coarse = {1.0, 100, 100};
  c = rs_mag_collector_new(&coarse);
  CHECK(c);
  CHECK(rs_mag_collector_add(c, (double[3]){1e20, 0, 0}, NULL) == RS_MAG_ADDED);
  CHECK(rs_mag_collector_add(c, (double[3]){1e20, 0.5, 0}, NULL) == RS_MAG_DUPLICATE);
  CHECK(rs_mag_collector_add(c, (double[3]){1e20, 2, 0}, NULL) == RS_MAG_ADDED);
  rs_mag_collector_free(c);

  rs_mag_collect_config bad = {-1, 10, 100};
  CHECK(rs_mag_collector_new(&bad) == NULL);
  printf("collect: all checks passed\n");
  return 0;
}
