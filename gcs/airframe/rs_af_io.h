/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rs_af_io: the airframe tools' text formats (no I/O: text in, text out).
 *
 *  - motor-test CSV → rs_af_motor_log, columns by header name (any order,
 *    others ignored):
 *      t          s                     required
 *      throttle   0..1, %, or µs        required (unit detected or given)
 *      rpm | omega  rev/min | rad/s     exactly one
 *      thrust | thrust_g    N | scale grams (× b/h of a lever rig)   optional
 *      torque | torque_g    N m | scale grams (× the lever arm L)    optional
 *  - the fits as JSON (rs_af_fits_write / rs_af_fits_read), the file
 *    `rigscope-cli airframe --fit` combines;
 *  - the parts file (JSON, SI or g/cm or oz/in) → rs_af_parts.
 */
#pragma once

#include <stdbool.h>
#include <stddef.h>

#include "rs_af_inertia.h"
#include "rs_af_motor.h"
#include "rs_strbuf.h"

#define RS_AF_G0 9.80665 /* m/s², standard gravity: grams-force to newtons */

/* ---- motor-test CSV ----------------------------------------------------- */

typedef struct {
  rs_af_throttle_unit throttle_unit; /* AUTO: detect from the largest value */
  double thrust_b, thrust_h; /* thrust lever rig (seed 003): T = F b / h; NaN: F read directly */
  double torque_arm;         /* m, torque rig lever L: M = F L; required with torque_g */
} rs_af_csv_options;

void rs_af_csv_options_init(rs_af_csv_options *o);

/* A log read from CSV: owns its arrays; log points into them. */
typedef struct {
  rs_af_motor_log log;
  double *store; /* all columns in one block */
  unsigned long *lines;
  const char *speed_column;          /* "rpm" or "omega" */
  const char *thrust_column;         /* "thrust", "thrust_g" or NULL */
  const char *torque_column;         /* "torque", "torque_g" or NULL */
  rs_af_throttle_unit throttle_unit; /* as used (detected or given) */
} rs_af_motor_data;

/* Parse the CSV text. On failure returns non-zero with err filled (the
 * CSV reader's line-numbered message, or what is missing); out is then
 * empty. Free with rs_af_motor_data_free either way. */
rs_af_status rs_af_motor_csv_parse(const char *text, size_t len, const rs_af_csv_options *opt,
                                   rs_af_motor_data *out, rs_error *err);
void rs_af_motor_data_free(rs_af_motor_data *d);

/* ---- fits JSON ---------------------------------------------------------- */

/* One entry of a fits file: a fit, or the reason it failed. */
typedef struct {
  rs_af_fit_kind kind;
  const rs_af_fit *fit; /* NULL when it failed */
  const char *reason;   /* the failure's message when fit is NULL */
} rs_af_fit_entry;

typedef struct {
  const char *source; /* the input's name, or NULL */
  rs_af_throttle_unit throttle_unit;
  bool points; /* also write each fit's data points */
} rs_af_fits_meta;

/* Write the fits as one JSON document. */
bool rs_af_fits_write(rs_strbuf *out, const rs_af_fit_entry *e, size_t n,
                      const rs_af_fits_meta *meta);

/* The propulsion parameters (what an airframe needs from motor tests). */
typedef enum {
  RS_AF_P_C_R,
  RS_AF_P_OMEGA_B,
  RS_AF_P_C_T,
  RS_AF_P_C_M,
  RS_AF_P_T_M,
  RS_AF_P_J_RP
} rs_af_param;
#define RS_AF_PARAMS 6
typedef struct {
  double value[RS_AF_PARAMS]; /* NaN when not known */
  double se[RS_AF_PARAMS];    /* NaN when not known */
} rs_af_propulsion;
void rs_af_propulsion_init(rs_af_propulsion *p);
const char *rs_af_param_name(rs_af_param p); /* "C_R", "omega_b", "c_T", "c_M", "T_m", "J_RP" */
const char *rs_af_param_unit(rs_af_param p);

/* Read a fits file and set the parameters it holds in *p. A parameter
 * already set in *p (from an earlier file) is an error naming it. */
rs_af_status rs_af_fits_read(const char *text, size_t len, rs_af_propulsion *p, rs_error *err);

/* ---- parts JSON --------------------------------------------------------- */

typedef struct {
  char name[64];
  rs_af_parts parts;
  rs_af_propulsion propulsion; /* the file's optional "propulsion" values */
  double total_mass;           /* kg as weighed ready to fly, NaN when not given */
} rs_af_parts_file;

/* Parse a parts file; lengths and masses converted to SI. */
rs_af_status rs_af_parts_parse(const char *text, size_t len, rs_af_parts_file *out, rs_error *err);
