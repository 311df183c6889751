/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rs_af_motor: propulsion parameters from a motor-test log, as the seed's
 * data analyser computes them (003_…), in the seed lesson's model (000_…):
 *
 *   steady speed   ϖ = C_R σ + ϖ_b           (σ throttle 0..1, ϖ rad/s)
 *   thrust         T = c_T ϖ²                (N)
 *   torque         M = c_M ϖ²                (N·m)
 *   dynamics       ϖ = (C_R σ + ϖ_b) / (T_m s + 1)
 *
 * plus, on request, the quadratic duty curves of 004_… (speed and thrust
 * as a·u² + b·u + c of the throttle u in the log's own unit, e.g. µs).
 *
 * The log is a time series: the throttle held at levels (plateaus) and
 * stepped between them. Steady fits use the samples of each plateau after
 * a settling time, inside a throttle window [low, high]; the step fit uses
 * the transient after each throttle step. Every fit reports R², the RMS
 * residual, the standard errors of its parameters, the window and the
 * number of throttle levels and points it used, and keeps its data points
 * so a plot can draw them under the fitted curve (rs_af_fit_eval).
 *
 * Bad or insufficient data is refused with an rs_error (its code an
 * rs_af_status) that says what is wrong and what to do. Pure functions: no I/O, heap only for
 * results.
 */
#pragma once

#include <stdbool.h>
#include <stddef.h>

#include "rs_error.h"

/* ---- the log ------------------------------------------------------------ */

/* The throttle unit of the input (converted to σ in 0..1 for the fits). */
typedef enum {
  RS_AF_THROTTLE_AUTO = 0, /* detect from the largest value (rs_af_throttle_detect) */
  RS_AF_THROTTLE_FRACTION, /* 0..1 */
  RS_AF_THROTTLE_PERCENT,  /* 0..100 */
  RS_AF_THROTTLE_US        /* ESC pulse 1000..2000 µs */
} rs_af_throttle_unit;

/* One motor-test log in SI units, arrays of n samples. thrust and torque
 * may be NULL when not measured. line[i] (optional) is the input line of
 * sample i, used in error messages. */
typedef struct {
  size_t n;
  const double *t;            /* s, increasing */
  const double *throttle;     /* σ, 0..1 */
  const double *omega;        /* rad/s */
  const double *thrust;       /* N, or NULL */
  const double *torque;       /* N·m, or NULL */
  const double *throttle_raw; /* the throttle as logged (for the duty curves), or NULL */
  rs_af_throttle_unit raw_unit;
  const unsigned long *line; /* or NULL */
} rs_af_motor_log;

/* ---- errors ------------------------------------------------------------- */

/* The codes of the rs_error an airframe function fills (and returns):
 * rs_error.h's where they mean the same, the airframe's own above. */
typedef enum {
  RS_AF_OK = RS_ERR_NONE,
  RS_AF_ERR_MISSING = RS_ERR_MISSING, /* a column the fit needs is absent */
  RS_AF_ERR_NO_MEMORY = RS_ERR_NO_MEMORY,
  RS_AF_ERR_NOT_FINITE = RS_ERR_LIBRARY, /* NaN or infinity in the data */
  RS_AF_ERR_TIME,                        /* time not increasing */
  RS_AF_ERR_RANGE,                       /* a value outside its physical range */
  RS_AF_ERR_TOO_FEW,                     /* too few usable points */
  RS_AF_ERR_ONE_LEVEL,                   /* fewer distinct throttle levels than the fit needs */
  RS_AF_ERR_SATURATED,                   /* the output stops rising with the input, or is clipped */
  RS_AF_ERR_NO_STEP,                     /* no usable throttle step */
  RS_AF_ERR_NO_RESPONSE,                 /* the speed does not follow the throttle step */
  RS_AF_ERR_BAD_FIT,                     /* the solver failed or the result is unphysical */
  RS_AF_ERR_OPTION                       /* an option out of range, or a file not in its format */
} rs_af_status;

/* ---- options ------------------------------------------------------------ */

typedef struct {
  double low, high; /* throttle window (σ); NaN: lowest non-zero / highest level in the log */
  double settle_s;  /* seconds after each throttle change left out of steady fits; NaN: 0.5 */
  double level_tol; /* throttle change (σ) still counted as the same level; NaN: 0.002 */
  bool quadratic;   /* add the 004 duty curves (speed and thrust vs raw throttle) */
  double min_step;  /* smallest throttle step (σ) the step fit uses; NaN: 0.05 */
  bool fit_delay;   /* fit a dead time before the first-order response (default true) */
} rs_af_motor_options;

/* Defaults as documented above. */
void rs_af_motor_options_init(rs_af_motor_options *o);

/* ---- results ------------------------------------------------------------ */

typedef enum {
  RS_AF_FIT_SPEED,      /* ϖ vs σ: C_R, ϖ_b */
  RS_AF_FIT_THRUST,     /* T vs ϖ: c_T */
  RS_AF_FIT_TORQUE,     /* M vs ϖ: c_M */
  RS_AF_FIT_STEP,       /* T_m (and dead time) from the steps; sub-fits per step */
  RS_AF_FIT_SPEED_DUTY, /* ϖ vs raw throttle: quadratic (004) */
  RS_AF_FIT_THRUST_DUTY /* T vs raw throttle: quadratic (004) */
} rs_af_fit_kind;
#define RS_AF_FIT_KINDS 6

/* The curve a fit's parameters describe, y = f(x). */
typedef enum {
  RS_AF_CURVE_LINE,      /* y = p0 x + p1 */
  RS_AF_CURVE_SQUARE,    /* y = p0 x² */
  RS_AF_CURVE_QUADRATIC, /* y = p0 x² + p1 x + p2 */
  RS_AF_CURVE_STEP, /* y = p0 before x = p4 + p3, then p0 + (p1 - p0)(1 - e^{-(x - p4 - p3)/p2}) */
  RS_AF_CURVE_NONE  /* summary only (the step kind's top level) */
} rs_af_curve;

#define RS_AF_MAX_PARAMS 5

typedef struct rs_af_fit rs_af_fit;
struct rs_af_fit {
  rs_af_fit_kind kind;
  rs_af_curve curve;
  size_t nparams;
  const char *name[RS_AF_MAX_PARAMS]; /* "C_R", "omega_b", "c_T", ... (JSON keys) */
  const char *unit[RS_AF_MAX_PARAMS]; /* "rad/s", "N/(rad/s)^2", ... */
  double value[RS_AF_MAX_PARAMS];
  double se[RS_AF_MAX_PARAMS]; /* standard errors */
  /* goodness of fit */
  double r2, rms;   /* rms in the unit of y */
  size_t npoints;   /* points fitted (sum over steps for the step kind) */
  size_t levels;    /* distinct throttle levels used (steps for the step kind) */
  double low, high; /* the throttle window used (σ) */
  /* the data as fitted, for plots: x[i], y[i] in the units below */
  double *x, *y;
  const char *x_label, *y_label; /* "throttle", "omega [rad/s]", ... */
  char note[320];                /* what was left out and why ("" when nothing) */
  /* step kind: one sub-fit per step (curve STEP, params omega_0, omega_1,
   * T_m, delay, t_step) */
  size_t nsub;
  rs_af_fit *sub;
};

/* y of the fitted curve at x. */
double rs_af_fit_eval(const rs_af_fit *f, double x);
/* Parameter by name, or NaN (and se NaN) when the fit has no such one. */
double rs_af_fit_param(const rs_af_fit *f, const char *name, double *se);
/* Free what a fit owns (points and sub-fits); the struct itself is the caller's. */
void rs_af_fit_clear(rs_af_fit *f);
const char *rs_af_fit_kind_name(rs_af_fit_kind k); /* "speed", "thrust", ... */
bool rs_af_fit_kind_parse(const char *s, rs_af_fit_kind *out);

/* ---- the fits ----------------------------------------------------------- */

/* Check the log as a whole: finite values, increasing time, throttle in
 * 0..1, speeds not negative. */
rs_af_status rs_af_motor_check(const rs_af_motor_log *log, rs_error *err);

/* One fit of the given kind; on failure out is left empty (nothing to
 * clear) and err says why. */
rs_af_status rs_af_motor_fit(const rs_af_motor_log *log, rs_af_fit_kind kind,
                             const rs_af_motor_options *opt, rs_af_fit *out, rs_error *err);

/* Several fits over one log. */
typedef struct {
  rs_af_fit_kind kind;
  rs_af_status status; /* RS_AF_OK: fit holds the result; otherwise reason says why not */
  bool skipped;        /* not asked for, and the log is not made for it (no usable step) */
  rs_af_fit fit;
  char reason[400];
} rs_af_fit_run;

/* Run the fits of kinds[0..nkinds) (each at most once), or with nkinds 0
 * every fit the log supports: speed; thrust and torque when measured; step
 * when the throttle steps by at least the minimum step; with
 * opt->quadratic the duty curves (thrust_duty when thrust is measured).
 * In that automatic choice, a step fit that finds no usable step is
 * marked skipped rather than counted as a failure. runs must hold
 * RS_AF_FIT_KINDS entries; returns how many were run. */
size_t rs_af_motor_fit_many(const rs_af_motor_log *log, const rs_af_fit_kind *kinds, size_t nkinds,
                            const rs_af_motor_options *opt, rs_af_fit_run *runs);
void rs_af_fit_runs_clear(rs_af_fit_run *runs, size_t n);

/* Whether the throttle changes by at least the minimum step between two
 * consecutive levels somewhere in the log. */
bool rs_af_motor_has_step(const rs_af_motor_log *log, const rs_af_motor_options *opt);

/* The unit of a throttle column whose largest value is max: fraction up to
 * 1, percent up to 100, µs from 800 to 2500; AUTO when none fits. */
rs_af_throttle_unit rs_af_throttle_detect(double max);
/* Raw throttle in unit u to σ (µs: (u - 1000) / 1000). */
double rs_af_throttle_to_fraction(double raw, rs_af_throttle_unit u);
/* The opposite. */
double rs_af_throttle_from_fraction(double sigma, rs_af_throttle_unit u);
/* A throttle difference in unit u (a step, a tolerance) as a fraction. */
double rs_af_throttle_span_to_fraction(double span, rs_af_throttle_unit u);
const char *rs_af_throttle_unit_name(rs_af_throttle_unit u); /* "fraction", "percent", "us" */
bool rs_af_throttle_unit_parse(const char *s, rs_af_throttle_unit *out); /* also "%", "auto" */
