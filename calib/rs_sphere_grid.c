/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs_sphere_grid.h"

#include <math.h>
#include <string.h>

#include "rs_angle.h"

bool rs_sphere_grid_init(rs_sphere_grid *g, size_t n) {
  memset(g, 0, sizeof *g);
  if (n < 1 || n > RS_SPHERE_MAX_REGIONS)
    return false;
  g->n = n;
  g->z_top[0] = 1;
  if (n == 1) {
    g->ncollars = 1;
    g->count[0] = 1;
    g->z_top[1] = -1;
    return true;
  }
  if (n == 2) {
    g->ncollars = 2;
    g->count[0] = g->count[1] = 1;
    g->first[1] = 1;
    g->z_top[1] = 0;
    g->z_top[2] = -1;
    return true;
  }
  double area = 4 * RS_PI / (double)n;
  double cap = acos(1 - 2.0 / (double)n); /* colatitude of the polar cap */
  double ideal = sqrt(area);              /* side of an ideal square region */
  size_t collars = (size_t)fmax(1, round((RS_PI - 2 * cap) / ideal));
  if (collars + 2 > RS_SPHERE_MAX_COLLARS)
    return false;
  double fit = (RS_PI - 2 * cap) / (double)collars;
  /* regions per collar: the ideal (fractional) count, rounded with the
   * rounding error carried to the next collar so the total stays n */
  size_t counts[RS_SPHERE_MAX_COLLARS];
  double carry = 0;
  size_t total = 2;
  for (size_t i = 0; i < collars; i++) {
    double a0 = 2 * RS_PI * (1 - cos(cap + (double)i * fit));
    double a1 = 2 * RS_PI * (1 - cos(cap + (double)(i + 1) * fit));
    double want = (a1 - a0) / area + carry;
    double m = round(want);
    if (m < 1)
      m = 1;
    carry = want - m;
    counts[i] = (size_t)m;
    total += counts[i];
  }
  if (total != n) /* cannot happen with the carry, but never build a wrong grid */
    return false;
  g->ncollars = collars + 2;
  g->count[0] = 1;
  size_t cum = 1;
  for (size_t i = 0; i < collars; i++) {
    g->first[i + 1] = cum;
    g->count[i + 1] = counts[i];
    /* boundary so that everything above holds exactly cum regions' area */
    g->z_top[i + 1] = 1 - 2.0 * (double)cum / (double)n;
    cum += counts[i];
  }
  g->first[collars + 1] = cum;
  g->count[collars + 1] = 1;
  g->z_top[collars + 1] = 1 - 2.0 * (double)cum / (double)n;
  g->z_top[collars + 2] = -1;
  return true;
}

size_t rs_sphere_grid_find(const rs_sphere_grid *g, const double d[3]) {
  double r = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (!(r > 0))
    return 0;
  double z = d[2] / r;
  size_t k = 0;
  while (k + 1 < g->ncollars && z < g->z_top[k + 1])
    k++;
  size_t m = g->count[k];
  if (m == 1)
    return g->first[k];
  double lon = atan2(d[1], d[0]);
  if (lon < 0)
    lon += 2 * RS_PI;
  size_t j = (size_t)(lon / (2 * RS_PI) * (double)m);
  if (j >= m)
    j = m - 1;
  return g->first[k] + j;
}

void rs_sphere_grid_region(const rs_sphere_grid *g, size_t k, rs_sphere_region *out) {
  memset(out, 0, sizeof *out);
  if (k >= g->n)
    return;
  size_t c = 0;
  while (c + 1 < g->ncollars && g->first[c + 1] <= k)
    c++;
  double zt = g->z_top[c], zb = g->z_top[c + 1];
  out->colat0 = acos(fmin(1, fmax(-1, zt)));
  out->colat1 = acos(fmin(1, fmax(-1, zb)));
  size_t m = g->count[c], j = k - g->first[c];
  out->lon0 = 2 * RS_PI * (double)j / (double)m;
  out->lon1 = 2 * RS_PI * (double)(j + 1) / (double)m;
  /* centre: the middle of the region in z (equal area above and below) and
   * in longitude; the caps' centres are the poles */
  double zc = 0.5 * (zt + zb);
  if (m == 1 && c == 0)
    zc = 1;
  else if (m == 1 && c + 1 == g->ncollars)
    zc = -1;
  double lc = m == 1 ? 0 : 0.5 * (out->lon0 + out->lon1);
  double s = sqrt(fmax(0, 1 - zc * zc));
  out->centre[0] = s * cos(lc);
  out->centre[1] = s * sin(lc);
  out->centre[2] = zc;
}
