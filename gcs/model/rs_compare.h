/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Comparing attitudes: per-axis residuals of an estimate against a
 * reference (the truth of an emulated or benchmark run, or the attitude
 * measured by the accelerometer and magnetometer alone), and the BROAD
 * benchmark's error measures.
 *
 * Per-axis residuals: the error rotation e = q_est q_ref* (earth frame) as
 * a rotation vector, turned into the reference's heading frame: its
 * components about the forward, right and down axes are the roll, pitch
 * and yaw residuals. Near level they equal the Euler-angle differences;
 * unlike those they stay meaningful at any attitude. Drift is the slope of
 * a straight line fitted through each residual over time.
 */
#pragma once

#include <stdbool.h>
#include <stddef.h>

#include "rs_estimator.h"

typedef struct {
  size_t n[3];
  double sum2[3], max[3];
  double st[3], stt[3], sy[3], sty[3]; /* drift regression sums */
  double smooth[3];                    /* unwrapping reference */
  double t_prev;
  bool have_prev[3];
  double t0;
  bool t0_set;
  size_t n_total;
  double tot2, totmax, head2, inc2;
} rs_residual;

typedef struct {
  size_t n[3];             /* samples per axis (yaw needs a heading) */
  double rms_deg[3];       /* roll, pitch, yaw */
  double max_deg[3];       /* largest |residual| */
  double drift_deg_min[3]; /* fitted slope, deg per minute */
  size_t n_total;
  double total_rms_deg; /* rotation angle of the error */
  double total_max_deg;
  double heading_rms_deg; /* BROAD's split of the error */
  double inclination_rms_deg;
} rs_residual_summary;

/* e[3] = the roll, pitch and yaw residuals (rad) of q_est against q_ref. */
void rs_attitude_residual(const double q_est[4], const double q_ref[4], double e[3]);
/* BROAD's measures of e = q_est q_ref* (rad): total 2 acos|w|, heading
 * 2 atan|z/w|, inclination 2 acos sqrt(w^2 + z^2). */
void rs_attitude_error_split(const double q_est[4], const double q_ref[4], double *total,
                             double *heading, double *inclination);

void rs_residual_reset(rs_residual *r);
/* Add one comparison at time t; with heading_valid false the yaw residual
 * is not counted (a reference without a heading). */
void rs_residual_add(rs_residual *r, double t, const double q_est[4], const double q_ref[4],
                     bool heading_valid);
void rs_residual_summary_get(const rs_residual *r, rs_residual_summary *s);

/* ENU (x east, y north, z up) <-> NED for body -> earth quaternions: the
 * earth frames differ by [0, 1/sqrt2, 1/sqrt2, 0] (BROAD's README). */
void rs_q_ned_to_enu(double out[4], const double q_ned[4]);
void rs_q_enu_to_ned(double out[4], const double q_enu[4]);

/* The attitude measured by one sample set: roll and pitch from the
 * accelerometer, heading from the magnetometer, or, without one, the
 * heading of `heading_from` (then *heading_valid is false). False without
 * an accelerometer. */
bool rs_measured_attitude(const rs_est_sample *s, const double heading_from[4], double q[4],
                          bool *heading_valid);

/* A reference series (times ascending): the attitude at t by spherical
 * interpolation between the samples around it. False outside the series,
 * across a gap longer than max_gap, or at a non-finite sample. */
bool rs_series_at(const double *t, const double (*q)[4], size_t n, double at, double max_gap,
                  size_t *hint, double out[4]);
