/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The equal-area sphere grid: equal areas, lookups, outlines. */
#include <math.h>
#include <stdio.h>

#include "../common/check.h"
#include "rs_sphere_grid.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

int main(void) {
  static const size_t sizes[] = {1, 2, 3, 4, 7, 10, 20, 50, 100, 137, 500, 1024};
  test_rng r = {5};
  for (size_t s = 0; s < sizeof sizes / sizeof *sizes; s++) {
    size_t n = sizes[s];
    rs_sphere_grid g;
    CHECK(rs_sphere_grid_init(&g, n));
    CHECK(g.n == n);
    size_t total = 0;
    for (size_t k = 0; k < g.ncollars; k++) {
      CHECK(g.first[k] == total);
      total += g.count[k];
      /* each zone's area shared by its regions is exactly 4 pi / n */
      double area = 2 * M_PI * (g.z_top[k] - g.z_top[k + 1]) / (double)g.count[k];
      CHECK_NEAR(area, 4 * M_PI / (double)n, 1e-12);
    }
    CHECK(total == n);
    for (size_t k = 0; k < n; k++) {
      rs_sphere_region reg;
      rs_sphere_grid_region(&g, k, &reg);
      CHECK_NEAR(rs_sphere_grid_find(&g, reg.centre), k, 0);
      CHECK(reg.colat0 < reg.colat1 && reg.lon0 < reg.lon1);
      /* outline area equals the region area */
      double a = (cos(reg.colat0) - cos(reg.colat1)) * (reg.lon1 - reg.lon0);
      CHECK_NEAR(a, 4 * M_PI / (double)n, 1e-9);
    }
    if (n >= 20) {
      /* regions are roughly square: no sliver caps or collars */
      for (size_t k = 1; k + 1 < g.ncollars; k++) {
        double h = acos(g.z_top[k + 1]) - acos(g.z_top[k]);
        double mid = 0.5 * (acos(g.z_top[k + 1]) + acos(g.z_top[k]));
        double w = 2 * M_PI * sin(mid) / (double)g.count[k];
        CHECK(w / h > 0.5 && w / h < 2);
      }
    }
    /* uniform directions fill every region about equally */
    if (n == 100) {
      unsigned cnt[100] = {0};
      const int draws = 200000;
      for (int i = 0; i < draws; i++) {
        double d[3] = {test_normal(&r), test_normal(&r), test_normal(&r)};
        cnt[rs_sphere_grid_find(&g, d)]++;
      }
      for (size_t k = 0; k < n; k++)
        CHECK(fabs(cnt[k] - draws / 100.0) < 5 * sqrt(draws / 100.0)); /* 5 sigma */
      double zero[3] = {0, 0, 0}, up[3] = {0, 0, 1}, down[3] = {0, 0, -1};
      CHECK(rs_sphere_grid_find(&g, zero) == 0);
      CHECK(rs_sphere_grid_find(&g, up) == 0 && rs_sphere_grid_find(&g, down) == n - 1);
    }
  }
  rs_sphere_grid g;
  CHECK(!rs_sphere_grid_init(&g, 0) && !rs_sphere_grid_init(&g, RS_SPHERE_MAX_REGIONS + 1));
  printf("grid: all checks passed\n");
  return 0;
}
