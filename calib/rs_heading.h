/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Tilt-compensated compass heading from a calibrated magnetometer and the
 * accelerometer's specific force, both in the body frame (x forward,
 * y right, z down).
 *
 * Roll and pitch come from the specific force at rest, f = −g_body:
 *   roll  = atan2(−f_y, −f_z),   pitch = atan2(f_x, sqrt(f_y² + f_z²))
 * and the field is turned back to the horizontal plane, m_h = R_y(pitch)
 * R_x(roll) m (the seed's equation 6.43):
 *   X_h = m_x cos θ + (m_y sin φ + m_z cos φ) sin θ,   Y_h = m_y cos φ − m_z sin φ
 * The heading, clockwise from north seen from above, is atan2(−Y_h, X_h),
 * in 0..360°. This is exact for any roll and for pitch short of ±90°: it
 * holds in every quadrant and at any tilt below the gimbal lock, and is
 * flagged (not refused) above max_tilt_deg, where the accelerometer's noise
 * starts to dominate.
 *
 * True heading = magnetic + declination (east positive), 0..360°.
 */
#pragma once

#include <stdbool.h>
#include <stddef.h>

#include "rs_calib.h"

enum {
  RS_HEADING_TILT = 1u << 0,        /* tilt above max_tilt_deg */
  RS_HEADING_FIELD = 1u << 1,       /* field strength far from the calibration's */
  RS_HEADING_INCLINATION = 1u << 2, /* dip angle far from the calibration's */
  RS_HEADING_ACCEL = 1u << 3,       /* |f| far from 1 g: moving, tilt unreliable */
  RS_HEADING_LEVEL = 1u << 4,       /* no accelerometer: level assumed */
  RS_HEADING_VERTICAL = 1u << 5     /* hardly any horizontal field: heading undefined */
};

typedef struct {
  double declination_deg;           /* east positive; default 0 */
  double max_tilt_deg;              /* default 80 */
  double field_tolerance_pct;       /* default 15 */
  double inclination_tolerance_deg; /* default 10 */
  double accel_tolerance_pct;       /* default 10 */
  double gravity;                   /* |f| at rest in the accelerometer's unit (9.80665 for
                                       m/s², 1 for g); 0: unknown, that check is skipped */
} rs_heading_options;

void rs_heading_options_default(rs_heading_options *o);

typedef struct {
  double heading_deg;          /* true heading 0..360 (NAN when RS_HEADING_VERTICAL) */
  double magnetic_heading_deg; /* 0..360 */
  double roll_deg, pitch_deg;  /* from the accelerometer (0 when level assumed) */
  double tilt_deg;             /* angle between body z and down */
  double field_strength;       /* |m| in the calibration's unit */
  double inclination_deg;      /* dip of the field below horizontal (NAN when level assumed) */
  unsigned flags;              /* RS_HEADING_* */
} rs_heading;

/*
 * Heading of a calibrated reading m (body frame) with specific force f
 * (body frame, any unit; NULL: level assumed). expected_field and
 * expected_incl_deg come from the calibration (NAN: not checked).
 */
void rs_heading_compute(const double m[3], const double f[3], double expected_field,
                        double expected_incl_deg, const rs_heading_options *o, rs_heading *out);

/* The same from a raw body-frame reading and a magnetometer calibration
 * (applied first; its reference and inclination are the expectations). */
void rs_heading_from_raw(const rs_calib *mag, const double m_raw[3], const double f[3],
                         const rs_heading_options *o, rs_heading *out);

/* The specific force a still rig with attitude q measures (q rotates body
 * vectors into NED, Hamilton, scalar first): −g · Rᵀ(q) e_down. */
void rs_heading_force_of_attitude(const double q[4], double g, double f[3]);

/*
 * Which specific force the tilt compensation should use. While the rig
 * accelerates (carried, walked, swung) the accelerometer's direction is
 * off gravity by atan(a / g), and the heading with it; an attitude
 * estimator that averages the accelerometer in an inertial frame keeps
 * the tilt. out = f_meas while it agrees with f_est (the estimate's force,
 * NULL when there is none) within tol · g (both the direction and the
 * size), else f_est. Returns whether f_est was chosen.
 */
bool rs_heading_tilt_force(const double f_meas[3], const double *f_est, double g, double tol,
                           double out[3]);

/* The flags as words separated by ';' ("tilt;field"), "" for none. */
void rs_heading_flags_text(unsigned flags, char *out, size_t cap);

/* Wrap an angle in degrees into [0, 360). */
double rs_heading_wrap_deg(double deg);
