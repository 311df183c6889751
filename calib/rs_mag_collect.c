/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Collecting magnetometer readings for a wizard: thinning and live coverage
 * (rs_mag.h has the contract). */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "rs_maths.h"
#include "rs_mag.h"

struct rs_mag_collector {
  rs_mag_collect_config cfg;
  double sep;  /* 0 until the first reading when automatic */
  double side; /* of the hash cells: at least sep, never so small that the
                * cell numbers leave the range doubles count exactly */
  double (*m)[3];
  double (*f)[3];
  size_t n, cap, offered, dups;
  bool any_accel;
  /* thinning: readings hashed by the cell they fall in */
  size_t nbuckets;
  int32_t *head, *next; /* capacity is at most 2^26 */
  bool hashed;          /* false when nothing can be closer than sep (sep^2 is 0) */
  /* running sphere fit |x|^2 = 2 c.x + d, in coordinates about the first
   * reading (keeps the sums well scaled) */
  double origin[3];
  double ata[16], atb[4];
  rs_sphere_grid grid;
  /* every reading offered with an accelerometer reading, duplicates too:
   * the alignment needs a turn's way back as much as its way out (a kept
   * reading of the way out makes the way back's duplicates; the sensors'
   * relative delay then no longer cancels) */
  double (*am)[3], (*af)[3];
  size_t an, acap;
};

#define ALIGN_MAX 100000

rs_mag_collector *rs_mag_collector_new(const rs_mag_collect_config *cfg) {
  rs_mag_collect_config c = {0, 20000, 100};
  if (cfg) {
    c = *cfg;
    if (c.capacity == 0)
      c.capacity = 20000;
    if (c.regions == 0)
      c.regions = 100;
  }
  if (!(c.min_separation >= 0) || c.capacity > (size_t)1 << 26)
    return NULL;
  rs_mag_collector *k = calloc(1, sizeof *k);
  if (!k)
    return NULL;
  k->cfg = c;
  if (!rs_sphere_grid_init(&k->grid, c.regions)) {
    free(k);
    return NULL;
  }
  k->nbuckets = 1024;
  while (k->nbuckets < 2 * c.capacity)
    k->nbuckets *= 2;
  k->head = malloc(k->nbuckets * sizeof *k->head);
  if (!k->head) {
    free(k);
    return NULL;
  }
  rs_mag_collector_reset(k);
  return k;
}

void rs_mag_collector_free(rs_mag_collector *c) {
  if (!c)
    return;
  free(c->m);
  free(c->f);
  free(c->am);
  free(c->af);
  free(c->next);
  free(c->head);
  free(c);
}

void rs_mag_collector_reset(rs_mag_collector *c) {
  c->n = c->offered = c->dups = 0;
  c->an = 0;
  c->any_accel = false;
  c->sep = c->cfg.min_separation;
  for (size_t i = 0; i < c->nbuckets; i++)
    c->head[i] = -1;
  memset(c->ata, 0, sizeof c->ata);
  memset(c->atb, 0, sizeof c->atb);
}

static size_t bucket(const rs_mag_collector *c, int64_t ix, int64_t iy, int64_t iz) {
  uint64_t h = (uint64_t)ix * 0x9E3779B97F4A7C15ull ^ (uint64_t)iy * 0xC2B2AE3D27D4EB4Full ^
               (uint64_t)iz * 0x165667B19E3779F9ull;
  h ^= h >> 29;
  return (size_t)(h & (c->nbuckets - 1));
}

/* Cells are numbered within +-2^52 (beyond, a double no longer tells
 * neighbouring cells apart, and a conversion out of int64's range is
 * undefined): far readings share the outermost cells, which stays correct
 * because a neighbour search always looks one cell further. */
#define CELL_MAX 4503599627370496.0 /* 2^52 */

static int64_t cell(double v, double side) {
  double q = floor(v / side);
  if (!(q > -CELL_MAX))
    q = -CELL_MAX;
  else if (q > CELL_MAX)
    q = CELL_MAX;
  return (int64_t)q;
}

/* The cell side for readings about the first one: sep, but no finer than
 * 2^-40 of its magnitude (a tiny sep such as 1e-300, "keep everything",
 * would otherwise put every reading in the same outermost cell). */
static double cell_side(double sep, const double first[3]) {
  double floor_side = ldexp(fmax(rs_v3_norm(first), 1e-12), -40);
  return fmax(sep, floor_side);
}

/* Which neighbouring cells along one axis can hold a reading closer than
 * sep to v: [lo, hi] within -1..1. Only those near v's cell walls are
 * looked at (one cell when the cells are much larger than sep); a small
 * margin covers the rounding of the division. */
static void reach(double v, double side, double sep, int *lo, int *hi) {
  double q = v / side, fl = floor(q);
  if (!(fabs(fl) < CELL_MAX)) {
    *lo = -1;
    *hi = 1;
    return;
  }
  double margin = sep * (1 + 1e-9) + side * 1e-9;
  *lo = (q - fl) * side <= margin ? -1 : 0;
  *hi = (fl + 1 - q) * side <= margin ? 1 : 0;
}

static bool near_kept(const rs_mag_collector *c, const double m[3]) {
  int64_t ix = cell(m[0], c->side), iy = cell(m[1], c->side), iz = cell(m[2], c->side);
  int lo[3], hi[3];
  for (int a = 0; a < 3; a++)
    reach(m[a], c->side, c->sep, &lo[a], &hi[a]);
  double s2 = c->sep * c->sep;
  for (int dx = lo[0]; dx <= hi[0]; dx++)
    for (int dy = lo[1]; dy <= hi[1]; dy++)
      for (int dz = lo[2]; dz <= hi[2]; dz++)
        for (int32_t i = c->head[bucket(c, ix + dx, iy + dy, iz + dz)]; i >= 0; i = c->next[i]) {
          double a = m[0] - c->m[i][0], b = m[1] - c->m[i][1], d = m[2] - c->m[i][2];
          if (a * a + b * b + d * d < s2)
            return true;
        }
  return false;
}

static bool grow(rs_mag_collector *c) {
  size_t cap = c->cap ? c->cap * 2 : 1024;
  if (cap > c->cfg.capacity)
    cap = c->cfg.capacity;
  double(*m)[3] = realloc(c->m, cap * sizeof *m);
  if (!m)
    return false;
  c->m = m;
  double(*f)[3] = realloc(c->f, cap * sizeof *f);
  if (!f)
    return false;
  c->f = f;
  int32_t *nx = realloc(c->next, cap * sizeof *nx);
  if (!nx)
    return false;
  c->next = nx;
  c->cap = cap;
  return true;
}

rs_mag_add_status rs_mag_collector_add(rs_mag_collector *c, const double m[3],
                                       const double accel[3]) {
  c->offered++;
  if (!isfinite(m[0]) || !isfinite(m[1]) || !isfinite(m[2]))
    return RS_MAG_REJECTED;
  if (c->n == 0) {
    if (c->sep <= 0)
      c->sep = fmax(0.01 * rs_v3_norm(m), 1e-12);
    memcpy(c->origin, m, sizeof c->origin);
    c->side = cell_side(c->sep, m);
    c->hashed = c->sep * c->sep > 0;
  }
  bool has_accel = accel && isfinite(accel[0]) && isfinite(accel[1]) && isfinite(accel[2]);
  if (has_accel && c->an < ALIGN_MAX) {
    if (c->an == c->acap) {
      size_t cap = c->acap ? 2 * c->acap : 1024;
      double(*am)[3] = realloc(c->am, cap * sizeof *am);
      if (am)
        c->am = am;
      double(*af)[3] = am ? realloc(c->af, cap * sizeof *af) : NULL;
      if (af) {
        c->af = af;
        c->acap = cap;
      }
    }
    if (c->an < c->acap) {
      memcpy(c->am[c->an], m, sizeof c->am[0]);
      memcpy(c->af[c->an], accel, sizeof c->af[0]);
      c->an++;
    }
  }
  if (c->n && c->hashed && near_kept(c, m)) {
    c->dups++;
    return RS_MAG_DUPLICATE;
  }
  if (c->n >= c->cfg.capacity)
    return RS_MAG_FULL;
  if (c->n == c->cap && !grow(c))
    return RS_MAG_FULL;
  size_t i = c->n++;
  memcpy(c->m[i], m, sizeof c->m[i]);
  for (int a = 0; a < 3; a++)
    c->f[i][a] = has_accel ? accel[a] : NAN;
  c->any_accel |= has_accel;
  if (c->hashed) {
    size_t b = bucket(c, cell(m[0], c->side), cell(m[1], c->side), cell(m[2], c->side));
    c->next[i] = c->head[b];
    c->head[b] = (int32_t)i;
  }
  double x[3] = {m[0] - c->origin[0], m[1] - c->origin[1], m[2] - c->origin[2]};
  double row[4] = {2 * x[0], 2 * x[1], 2 * x[2], 1}, t = rs_v3_dot(x, x);
  for (int r = 0; r < 4; r++) {
    c->atb[r] += row[r] * t;
    for (int q = 0; q < 4; q++)
      c->ata[r * 4 + q] += row[r] * row[q];
  }
  return RS_MAG_ADDED;
}

size_t rs_mag_collector_count(const rs_mag_collector *c) { return c->n; }
size_t rs_mag_collector_offered(const rs_mag_collector *c) { return c->offered; }
size_t rs_mag_collector_duplicates(const rs_mag_collector *c) { return c->dups; }
double rs_mag_collector_separation(const rs_mag_collector *c) { return c->sep; }
const rs_sphere_grid *rs_mag_collector_grid(const rs_mag_collector *c) { return &c->grid; }

const double (*rs_mag_collector_samples(const rs_mag_collector *c))[3] {
  return (const double(*)[3])c->m;
}

const double (*rs_mag_collector_accel(const rs_mag_collector *c))[3] {
  return c->any_accel ? (const double(*)[3])c->f : NULL;
}

double rs_mag_collector_coverage(const rs_mag_collector *c, unsigned *counts, double centre[3]) {
  if (counts)
    memset(counts, 0, c->grid.n * sizeof *counts);
  double p[4];
  if (c->n < 10 || !rs_la_cholesky_solve(p, c->ata, c->atb, 4)) {
    if (centre)
      centre[0] = centre[1] = centre[2] = NAN;
    return 0;
  }
  double ctr[3] = {c->origin[0] + p[0], c->origin[1] + p[1], c->origin[2] + p[2]};
  if (centre)
    memcpy(centre, ctr, sizeof ctr);
  unsigned local[RS_SPHERE_MAX_REGIONS];
  unsigned *cnt = counts ? counts : local;
  if (!counts)
    memset(local, 0, sizeof local);
  for (size_t i = 0; i < c->n; i++) {
    double d[3] = {c->m[i][0] - ctr[0], c->m[i][1] - ctr[1], c->m[i][2] - ctr[2]};
    cnt[rs_sphere_grid_find(&c->grid, d)]++;
  }
  size_t covered = 0;
  for (size_t k = 0; k < c->grid.n; k++)
    covered += cnt[k] > 0;
  return 100.0 * (double)covered / (double)c->grid.n;
}

bool rs_mag_collector_calibrate(const rs_mag_collector *c, const rs_mag_options *o, rs_calib *out,
                                rs_mag_quality *q) {
  rs_mag_options opt;
  if (o)
    opt = *o;
  else
    rs_mag_options_default(&opt);
  if (opt.regions == 0)
    opt.regions = c->grid.n;
  /* the ellipsoid from the kept readings, the dip and the alignment from
   * every one with an accelerometer reading */
  return rs_mag_calibrate_streams(rs_mag_collector_samples(c), c->n, rs_mag_collector_accel(c),
                                  (const double(*)[3])c->am, (const double(*)[3])c->af, c->an, &opt,
                                  out, q);
}

void rs_mag_pair_accel(const double *t_mag, size_t nm, const double *t_acc, const double (*acc)[3],
                       size_t na, double max_gap, double (*out)[3]) {
  size_t j = 0;
  for (size_t i = 0; i < nm; i++) {
    double t = t_mag[i];
    while (j + 1 < na && t_acc[j + 1] <= t)
      j++;
    for (int k = 0; k < 3; k++)
      out[i][k] = NAN;
    if (na == 0 || !(t >= t_acc[j]) || j + 1 >= na)
      continue;
    double t0 = t_acc[j], t1 = t_acc[j + 1];
    if (!(t - t0 <= max_gap) || !(t1 - t <= max_gap) || !(t1 > t0))
      continue;
    double u = (t - t0) / (t1 - t0);
    for (int k = 0; k < 3; k++)
      out[i][k] = acc[j][k] + u * (acc[j + 1][k] - acc[j][k]);
  }
}
