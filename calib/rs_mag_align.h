/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Magnetometer-to-accelerometer alignment. The two sensors sit on different
 * chips (a GY-87 carries an MPU6050 and an HMC5883L) whose axes are not
 * exactly parallel, and an ellipsoid fit's symmetric soft-iron matrix
 * cannot turn the field either; what is left shows as a dip (the angle of
 * the field below the horizontal the accelerometer gives) that changes with
 * the rig's orientation, where one place on Earth has one dip.
 *
 * The fit: calibrated fields m_i and specific forces f_i read together at
 * rest; down is d_i = −f_i / |f_i|. Find the small rotation R and the dip I
 * that make (R m̂_i) · d_i = sin I for every i, by Gauss-Newton on the
 * rotation vector r (R = exp([r]×)) and s = sin I: to first order
 * (R m̂) · d = m̂ · d + r · (m̂ × d), linear in (r, s). Readings far off the
 * fit (beyond a robust 4 σ: the rig moved) are left out and the fit
 * repeated. The rotation is determined when the vectors m̂ × d (the
 * magnetic east-west direction in the body frame) point every way, i.e.
 * when the rig was turned through many orientations, which a magnetometer
 * calibration does anyway.
 *
 * m_aligned = R · m_cal is in the accelerometer's frame; rs_calib keeps R as
 * `alignment` and rs_calib_apply applies it with the rest of the
 * magnetometer calibration.
 */
#pragma once

#include <stdbool.h>
#include <stddef.h>

typedef enum {
  RS_ALIGN_OK = 0,
  RS_ALIGN_TOO_FEW,      /* fewer than min_readings still readings */
  RS_ALIGN_UNDETERMINED, /* the orientations do not pin the rotation down */
  RS_ALIGN_TOO_LARGE     /* the rotation found is beyond max_angle_deg */
} rs_align_status;

typedef struct {
  size_t min_readings;    /* default 30 */
  double max_angle_deg;   /* larger rotations are refused (an axis mapping is off); default 10 */
  double accel_tolerance; /* readings with |f| off the median by more than this share are
                             left out (moving); default 0.03 */
} rs_align_options;

void rs_align_options_default(rs_align_options *o);

/* The spread of the dip over a set of readings, degrees. */
typedef struct {
  size_t n;
  double mean_deg, std_deg, p5_deg, p95_deg;
} rs_dip_stats;

typedef struct {
  rs_align_status status;
  double rotation[3][3];      /* m_aligned = rotation · m_cal; identity unless OK */
  double rotation_vector[3];  /* rad, body axes */
  double angle_deg;           /* |rotation_vector| */
  double inclination_deg;     /* the dip fitted */
  rs_dip_stats before, after; /* over the readings used, without and with the rotation */
  size_t used;                /* readings the fit kept */
  double conditioning;        /* smallest / largest eigenvalue of Σ (m̂ × d)(m̂ × d)ᵀ */
} rs_mag_alignment;

/*
 * Fit from n calibrated fields m[n][3] and specific forces f[n][3] (body
 * frame, any units; non-finite rows and use[i] == 0 are skipped, use may
 * be NULL). o NULL: the defaults. Returns out->status == RS_ALIGN_OK; when
 * it is not, out->rotation is the identity and out->before still describes
 * the dip. Allocates O(n) scratch; false also when out of memory (status
 * TOO_FEW).
 */
bool rs_mag_align_fit(const double (*m)[3], const double (*f)[3], size_t n,
                      const unsigned char *use, const rs_align_options *o, rs_mag_alignment *out);

/* The dip of each reading (R m) against −f, with R NULL for none: its
 * mean, standard deviation and 5th / 95th percentiles over the rows kept
 * (use may be NULL). Allocates O(n). */
bool rs_dip_statistics(const double (*m)[3], const double (*f)[3], size_t n,
                       const unsigned char *use, const double (*rotation)[3], rs_dip_stats *out);
