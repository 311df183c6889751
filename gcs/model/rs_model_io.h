/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The model's text formats (no I/O: text in, text out), on common/'s CSV
 * reader and writer.
 *
 * Input CSV, columns by header name in any order, others ignored:
 *   t                                s, required
 *   gx,gy,gz                         rad/s            \ one of the two,
 *   dtheta_x,dtheta_y,dtheta_z, dt   rad over the dt  / or both (then the
 *                                    seconds before t   delta angle is used)
 *   ax,ay,az                         m/s^2 specific force, required
 *   mx,my,mz                         µT, optional; empty fields = no
 *                                    magnetometer sample on that row
 * Also read: BROAD's names (t_s, gyr_x_rad_s, acc_x_m_s2, mag_x_uT) and the
 * session export's (t_s, gx_rad_s, ax_m_s2, mx_uT, and its block delta
 * angle dthx_rad.., dt_s over the dt_s seconds *after* t). The axis
 * mapping (rs_axes, "x,-y,-z" style) is applied to every vector.
 *
 * Truth CSV: t | t_s, qw,qx,qy,qz | opt_qw,..., optional movement (rows
 * with movement != 1 are not scored, as BROAD does). "nan" or empty
 * quaternion fields mark rows without truth. The quaternion rotates body
 * vectors into NED, or into ENU with truth_enu (BROAD's convention).
 *
 * Output CSV: t,qw,qx,qy,qz,roll_deg,pitch_deg,yaw_deg.
 */
#pragma once

#include <stdbool.h>
#include <stddef.h>

#include "rs_axes.h"
#include "rs_calib.h"
#include "rs_error.h"
#include "rs_estimator.h"
#include "rs_strbuf.h"
#include "rs_synth.h"

typedef struct {
  size_t n;
  rs_est_sample *s;
  unsigned long *line; /* input line of each sample set */
  bool has_gyro, has_dangle, has_mag;
  size_t n_mag; /* rows with a magnetometer sample */
} rs_model_input;

typedef struct {
  size_t n;
  double *t;
  double (*q)[4]; /* body -> NED; non-finite where the row has no truth */
  double *mask;   /* movement column, or NULL when absent */
} rs_model_truth;

/* Parse an input CSV. axes NULL: identity. On failure returns false with
 * err filled (its line, and a sentence that names the line and column and
 * says what to fix); out is then empty. Free with rs_model_input_free
 * either way. */
bool rs_model_input_parse(const char *text, size_t len, const rs_axes *axes, rs_model_input *out,
                          rs_error *err);
void rs_model_input_free(rs_model_input *in);

/* The same for a truth CSV (t, qw..qz); messages start "truth". */
bool rs_model_truth_parse(const char *text, size_t len, bool truth_enu, rs_model_truth *out,
                          rs_error *err);
void rs_model_truth_free(rs_model_truth *tr);

/* Apply a calibration (calib/: mag, accel or gyro; offset and matrix in
 * the body frame the input is in) to every vector of its kind, delta
 * angles included. */
void rs_model_input_calibrate(rs_model_input *in, const rs_calib *c);

/* Build an input from sample sets (a recorded session): append, then sort
 * by time (stable) once all are in. False when out of memory. */
bool rs_model_input_append(rs_model_input *in, const rs_est_sample *s);
void rs_model_input_sort(rs_model_input *in);

/* Write sample sets as an input CSV (t,gx,gy,gz,ax,ay,az,mx,my,mz; empty
 * mx,my,mz on rows without a field sample) and a truth series as a truth
 * CSV (t,qw,qx,qy,qz). */
void rs_model_samples_csv(rs_strbuf *out, const rs_est_sample *s, size_t n);
void rs_model_truth_csv(rs_strbuf *out, const rs_truth_sample *tr, size_t n);

/* Output CSV: the header, and one row per estimate. */
void rs_model_output_header(rs_strbuf *out);
void rs_model_output_row(rs_strbuf *out, double t, const double q[4]);
