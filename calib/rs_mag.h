/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Magnetometer calibration: hard iron (offset) and soft iron (matrix), with
 * quality gates that say in words what to do when the data is not good
 * enough.
 *
 * Model: a reading is m_raw = A · m_earth + offset + noise, where A (soft
 * iron and the sensor's own scale errors) is symmetric. The calibration is
 * m_cal = matrix · (m_raw − offset), with |m_cal| = field strength in every
 * orientation.
 *
 * Methods:
 *  - minmax: the seed's method and the baseline: offset = (min + max) / 2
 *    per axis, matrix = diag(mean half-range / half-range of the axis).
 *    (The seed's text repeats the offset formula for the half-ranges; the
 *    half-range (max − min) / 2 is what it means.)
 *  - sphere: offset and radius (matrix = identity), linear least squares
 *    refined by Gauss-Newton on |m − offset| − R.
 *  - ellipsoid: offset and a full symmetric matrix. An algebraic quadric fit
 *    (the smallest eigenvector of the 10x10 scatter matrix, on centred and
 *    scaled data) starts Levenberg-Marquardt on |M (m − c)| − 1; the result
 *    is scaled to det(matrix) = 1, so the field strength is the geometric
 *    mean of the ellipsoid's semi-axes and the matrix keeps volumes.
 *
 * Samples are arrays of [3] doubles in the body frame, any one unit.
 * Everything here is pure: no I/O, no globals; the collector and the fits
 * allocate with malloc and say so.
 */
#pragma once

#include <stdbool.h>
#include <stddef.h>

#include "rs_calib.h"
#include "rs_mag_align.h"
#include "rs_sphere_grid.h"

typedef enum { RS_MAG_MINMAX = 0, RS_MAG_SPHERE = 1, RS_MAG_ELLIPSOID = 2 } rs_mag_method;

const char *rs_mag_method_name(rs_mag_method m); /* "minmax", "sphere", "ellipsoid" */
bool rs_mag_method_parse(const char *name, rs_mag_method *out);

/* Factor from a magnetic unit to µT ("uT"/"µT"/"microtesla", "nT", "mT",
 * "T", "gauss"/"G", "mG"/"milligauss"); NAN when the unit is unknown or
 * empty (raw counts, say), and the field-strength gate is then skipped. */
double rs_mag_unit_to_uT(const char *unit);

/* ---- fits ------------------------------------------------------------------ */

typedef enum {
  RS_MAG_FIT_OK = 0,
  RS_MAG_FIT_TOO_FEW,       /* fewer samples than the method's unknowns allow */
  RS_MAG_FIT_INVALID,       /* a non-finite sample */
  RS_MAG_FIT_NOT_ELLIPSOID, /* the data describe no ellipsoid (planar, one-sided...) */
  RS_MAG_FIT_NO_MEMORY
} rs_mag_fit_status;

typedef struct {
  double offset[3];
  double matrix[3][3];     /* m_cal = matrix (m_raw − offset) */
  double field_strength;   /* |m_cal| the fit aims at, input units */
  double residual_rms_pct; /* RMS (|m_cal| − F) / F over the samples used, % */
  double axis_ratio;       /* largest / smallest eigenvalue of the matrix */
  double condition;        /* normal matrix condition at the solution (NAN: minmax) */
  int iterations;          /* LM / Gauss-Newton iterations */
} rs_mag_fit;

/* Fit n samples m[n][3]; use[i] == 0 leaves sample i out (use may be NULL).
 * On failure *out is left with an identity calibration. */
rs_mag_fit_status rs_mag_fit_minmax(const double (*m)[3], size_t n, const unsigned char *use,
                                    rs_mag_fit *out);
rs_mag_fit_status rs_mag_fit_sphere(const double (*m)[3], size_t n, const unsigned char *use,
                                    rs_mag_fit *out);
rs_mag_fit_status rs_mag_fit_ellipsoid(const double (*m)[3], size_t n, const unsigned char *use,
                                       rs_mag_fit *out);
rs_mag_fit_status rs_mag_fit_method(rs_mag_method method, const double (*m)[3], size_t n,
                                    const unsigned char *use, rs_mag_fit *out);

/* ---- calibrating with quality gates ---------------------------------------- */

typedef struct {
  rs_mag_method method;    /* default RS_MAG_ELLIPSOID */
  const char *unit;        /* input unit for the field gate (NULL: unknown, gate skipped) */
  size_t min_samples;      /* default 100 */
  double min_planarity;    /* smallest / largest spread of the samples, default 0.05 */
  double max_residual_pct; /* default 2 */
  double min_coverage_pct; /* default 70 */
  double max_wobble_pct;   /* default 1 */
  double max_axis_ratio;   /* default 3 */
  double max_condition;    /* default 1e5 */
  double max_outlier_pct;  /* default 5 */
  double field_min_uT;     /* default 20 (the Earth's field is about 22..67 µT) */
  double field_max_uT;     /* default 70 */
  size_t regions;          /* coverage regions, default 100 */
  bool reject_outliers;    /* drop readings that do not fit and refit; default true */
  /* with accelerometer data: fit the magnetometer-to-accelerometer
   * rotation (rs_mag_align.h) and put it in the calibration. Default
   * false: only readings of a calibrated accelerometer tell the rotation
   * apart from the accelerometer's own offset and scale errors (which it
   * would otherwise absorb, turning the heading by degrees) */
  bool align;
  rs_align_options align_options;
  /* the Earth's field where the rig is (the World Magnetic Model's, from
   * rs_wmm.h), NAN when the place is unknown: then the field must lie in
   * field_min_uT .. field_max_uT; when known, the fit's field and the
   * measured dip must agree with these within the tolerances. A dip whose
   * spread exceeds max_dip_spread_deg is noted (not a gate: a rig turned by
   * hand accelerates, which says little about the magnetometer) */
  double earth_field_uT;
  double earth_inclination_deg;
  double earth_field_tolerance_pct; /* default 5 */
  double earth_dip_tolerance_deg;   /* default 2 */
  double max_dip_spread_deg;        /* default 3 */
} rs_mag_options;

void rs_mag_options_default(rs_mag_options *o);

/* The gates; a bit set in rs_mag_quality.failed for each one that failed. */
enum {
  RS_MAG_GATE_SAMPLES = 1u << 0,      /* too few distinct readings */
  RS_MAG_GATE_PLANAR = 1u << 1,       /* turned about one axis only */
  RS_MAG_GATE_SHAPE = 1u << 2,        /* no ellipsoid fits the data */
  RS_MAG_GATE_CONDITION = 1u << 3,    /* the fit is poorly determined */
  RS_MAG_GATE_COVERAGE = 1u << 4,     /* directions missing */
  RS_MAG_GATE_RESIDUAL = 1u << 5,     /* readings scattered about the ellipsoid */
  RS_MAG_GATE_FIELD_HIGH = 1u << 6,   /* stronger than the Earth's field */
  RS_MAG_GATE_FIELD_LOW = 1u << 7,    /* weaker than the Earth's field */
  RS_MAG_GATE_WOBBLE = 1u << 8,       /* the centre is not pinned down */
  RS_MAG_GATE_AXIS_RATIO = 1u << 9,   /* implausibly strong distortion */
  RS_MAG_GATE_OUTLIERS = 1u << 10,    /* many readings did not fit */
  RS_MAG_GATE_EARTH_FIELD = 1u << 11, /* the field is not the Earth's here */
  RS_MAG_GATE_EARTH_DIP = 1u << 12    /* the dip is not the Earth's here */
};

typedef struct {
  size_t samples; /* given */
  size_t used;    /* fitted (samples − outliers) */
  size_t outliers;
  double planarity; /* smallest / largest eigenvalue of the sample covariance */
  double residual_rms_pct;
  double field_strength;    /* input units */
  double field_strength_uT; /* NAN when the unit is unknown */
  double coverage_pct;
  size_t regions, covered;
  unsigned region_count[RS_SPHERE_MAX_REGIONS]; /* readings per region (calibrated directions) */
  double wobble_pct;
  double axis_ratio;
  double condition;
  double inclination_deg;            /* mean dip of the field when accelerometer data was given
                                        (with the alignment, when one was fitted) */
  double inclination_std_deg;        /* its spread */
  double inclination_std_before_deg; /* the spread over the same readings without it */
  rs_mag_alignment alignment;        /* the alignment fit (status says whether it applies) */
  double earth_field_uT;             /* the options' (NAN: no location) */
  double earth_inclination_deg;
  double field_error_pct; /* (field − Earth's) / Earth's, %; NAN without both */
  double dip_error_deg;   /* measured dip − Earth's; NAN without both */
  bool fitted;            /* a calibration was produced */
  bool accepted;          /* fitted and no gate failed */
  unsigned failed;        /* RS_MAG_GATE_* */
} rs_mag_quality;

/*
 * Fit n readings m[n][3] with o->method and judge the result. accel may
 * give the specific force [n][3] (any unit) measured with each reading, for
 * the field's inclination; NULL otherwise. Fills out (reasons and notes
 * included; out->accepted == q->accepted) and q (may be NULL).
 *
 * Degenerate data (too few readings, one plane, no ellipsoid) is never
 * fitted: out then holds an identity calibration, q->fitted is false and
 * the reasons say what to do. Returns q->accepted. Allocates O(n) scratch.
 */
bool rs_mag_calibrate(const double (*m)[3], size_t n, const double (*accel)[3],
                      const rs_mag_options *o, rs_calib *out, rs_mag_quality *q);
/* The same, the dip and the alignment measured on other readings: na
 * fields am[na][3] with their specific forces af[na][3] (raw, as m), e.g.
 * every reading of a calibration where m holds the thinned ones. na == 0:
 * m and accel as rs_mag_calibrate. */
bool rs_mag_calibrate_streams(const double (*m)[3], size_t n, const double (*accel)[3],
                              const double (*am)[3], const double (*af)[3], size_t na,
                              const rs_mag_options *o, rs_calib *out, rs_mag_quality *q);

/* The user's hint for a coverage gap: which side of the rig should point
 * along the field, e.g. "nose (9 regions), top (4 regions)". Directions
 * are grouped by the body axis closest to each empty region. */
void rs_mag_gap_hint(const rs_sphere_grid *g, const unsigned *region_count, char *out, size_t cap);

/* Each magnetometer reading (times t_mag[nm]) with the specific force at
 * its time: linear between the accelerometer readings (times t_acc[na],
 * increasing) on either side, NAN when there is none within max_gap seconds
 * on both sides. The sensors run on their own clocks; the latest reading
 * alone lags a turning rig by up to a period, which shows as dip. */
void rs_mag_pair_accel(const double *t_mag, size_t nm, const double *t_acc, const double (*acc)[3],
                       size_t na, double max_gap, double (*out)[3]);

/* ---- collecting readings for a wizard -------------------------------------- */

typedef struct {
  double min_separation; /* input units; 0: 1 % of the first reading's magnitude */
  size_t capacity;       /* readings kept at most (default 20000) */
  size_t regions;        /* coverage regions (default 100) */
} rs_mag_collect_config;

typedef enum {
  RS_MAG_ADDED = 0, /* kept */
  RS_MAG_DUPLICATE, /* closer than min_separation to a kept reading: dropped */
  RS_MAG_FULL,      /* capacity reached: dropped */
  RS_MAG_REJECTED   /* not finite: dropped */
} rs_mag_add_status;

typedef struct rs_mag_collector rs_mag_collector;

/* cfg NULL: the defaults. NULL when out of memory or cfg is invalid. */
rs_mag_collector *rs_mag_collector_new(const rs_mag_collect_config *cfg);
void rs_mag_collector_free(rs_mag_collector *c);
/* Forget every reading (start again). */
void rs_mag_collector_reset(rs_mag_collector *c);

/* Offer one reading (body frame); accel (specific force, NULL if none) is
 * kept with it for the inclination. */
rs_mag_add_status rs_mag_collector_add(rs_mag_collector *c, const double m[3],
                                       const double accel[3]);

size_t rs_mag_collector_count(const rs_mag_collector *c);
/* Offered readings in total, and how many were dropped as duplicates. */
size_t rs_mag_collector_offered(const rs_mag_collector *c);
size_t rs_mag_collector_duplicates(const rs_mag_collector *c);
/* The kept readings [count][3] (and their accel, NULL when none had one);
 * valid until the next add or reset. */
const double (*rs_mag_collector_samples(const rs_mag_collector *c))[3];
const double (*rs_mag_collector_accel(const rs_mag_collector *c))[3];
/* The separation in use (after the automatic choice). */
double rs_mag_collector_separation(const rs_mag_collector *c);

/* The coverage grid (region outlines for drawing). */
const rs_sphere_grid *rs_mag_collector_grid(const rs_mag_collector *c);

/* Live coverage: directions of the readings from the current centre
 * estimate (a sphere fit, updated in O(1) per reading). counts[regions]
 * receives the readings per region (may be NULL). Returns the covered
 * share in %, 0 before there is a centre (fewer than 10 readings). */
double rs_mag_collector_coverage(const rs_mag_collector *c, unsigned *counts, double centre[3]);

/* Calibrate from the kept readings: rs_mag_calibrate with their accel. */
bool rs_mag_collector_calibrate(const rs_mag_collector *c, const rs_mag_options *o, rs_calib *out,
                                rs_mag_quality *q);
