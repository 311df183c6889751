/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rs_af internals shared by the fit files. */
#pragma once

#include <stddef.h>

#include "rs_af_motor.h"

/* A run of consecutive samples [begin, end) at one throttle level. */
typedef struct {
  size_t begin, end;
  double sigma; /* throttle of the run (its first sample) */
} rs_af_level;

/* Split the log into throttle runs (a new run starts where the throttle
 * leaves the first sample's value by more than tol). Returns the count and
 * *out (malloc'ed), or 0 when out of memory. */
size_t rs_af_levels(const rs_af_motor_log *log, double tol, rs_af_level **out);

/* Distinct throttle values among v[0..n) with a tolerance of tol. */
size_t rs_af_distinct(const double *v, size_t n, double tol);

/* Median of v[0..n) (v is reordered). */
double rs_af_median(double *v, size_t n);

/* Fill err with a status and a printf-style message; returns the status. */
rs_af_status rs_af_fail(rs_error *err, rs_af_status st, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* The text reader's error e as err with status st (its line, column and
 * field kept), the message after "what: " when what is not NULL. */
rs_af_status rs_af_fail_text(rs_error *err, rs_af_status st, const rs_error *e, const char *what);

/* The input line of sample i for messages ("line 12" or "sample 12"). */
void rs_af_where(const rs_af_motor_log *log, size_t i, char *buf, size_t cap);

/* Speeds below this fraction of the log's largest count as "motor stopped". */
#define RS_AF_SPIN_FRACTION 0.02
/* The largest speed in the log. */
double rs_af_top_speed(const rs_af_motor_log *log);

/* Options with their NaN defaults resolved. */
typedef struct {
  double settle_s, level_tol, min_step;
} rs_af_resolved;
void rs_af_resolve(const rs_af_motor_options *o, rs_af_resolved *r);

rs_af_status rs_af_fit_steady(const rs_af_motor_log *log, rs_af_fit_kind kind,
                              const rs_af_motor_options *opt, rs_af_fit *out, rs_error *err);
rs_af_status rs_af_fit_step(const rs_af_motor_log *log, const rs_af_motor_options *opt,
                            rs_af_fit *out, rs_error *err);
