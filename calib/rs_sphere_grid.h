/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * An equal-area partition of the unit sphere into N regions, for tracking
 * which directions a calibration has seen and for drawing that live.
 *
 * Layout (the recursive zonal equal-area partition of Leopardi, 2006, for
 * the 2-sphere): a cap of one region around +z, then collars of regions
 * between circles of constant z, then a cap around -z. Every region has the
 * area 4*pi/N exactly; collar counts are chosen so regions are about as
 * tall as they are wide. Region 0 is the +z cap, the last one the -z cap;
 * within a collar regions run in longitude from +x towards +y.
 *
 * The grid lives in whatever frame the caller's directions are in; the
 * calibration uses the body frame (x forward, y right, z down), so region 0
 * is "field pointing at the rig's underside".
 */
#pragma once

#include <stdbool.h>
#include <stddef.h>

#define RS_SPHERE_MAX_REGIONS 1024
#define RS_SPHERE_MAX_COLLARS 64

typedef struct {
  size_t n;        /* regions */
  size_t ncollars; /* zones, caps included */
  /* zone k spans z from z_top[k] down to z_top[k + 1] (z_top[0] = 1,
   * z_top[ncollars] = -1), with count[k] regions starting at first[k] */
  double z_top[RS_SPHERE_MAX_COLLARS + 1];
  size_t count[RS_SPHERE_MAX_COLLARS];
  size_t first[RS_SPHERE_MAX_COLLARS];
} rs_sphere_grid;

/* One region's outline, for drawing: colatitude (from +z) and longitude
 * (from +x towards +y) ranges in radians, and its centre direction. */
typedef struct {
  double colat0, colat1; /* 0 <= colat0 < colat1 <= pi */
  double lon0, lon1;     /* 0 <= lon0 < lon1 <= 2 pi; caps span 0..2 pi */
  double centre[3];      /* unit vector */
} rs_sphere_region;

/* Build the grid of n regions (1..RS_SPHERE_MAX_REGIONS); false otherwise. */
bool rs_sphere_grid_init(rs_sphere_grid *g, size_t n);
/* The region holding direction d (need not be unit length; the zero vector
 * gives region 0). */
size_t rs_sphere_grid_find(const rs_sphere_grid *g, const double d[3]);
/* Region k's outline and centre. */
void rs_sphere_grid_region(const rs_sphere_grid *g, size_t k, rs_sphere_region *out);
