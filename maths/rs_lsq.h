/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rs_lsq: small least-squares solvers, with the statistics a fit is judged
 * by (R², RMS residual, parameter standard errors from the residual
 * variance and the covariance of the estimate). Results first (rs_vec3.h).
 *
 * Linear: y ≈ A·p with A n×k (k ≤ RS_LSQ_MAX_PARAMS), solved by
 * Householder QR on column-scaled A, so a badly scaled design (duty in µs
 * squared beside a constant) stays accurate.
 *
 * Nonlinear: Levenberg–Marquardt with the caller's model and analytic
 * gradient, box bounds on the parameters (steps are projected into them),
 * the damped normal equations solved by Cholesky (rs_linalg.h).
 */
#pragma once

#include <stdbool.h>
#include <stddef.h>

#define RS_LSQ_MAX_PARAMS 10 /* RS_LA_MAX */

typedef struct {
  size_t n, k;                  /* points, parameters */
  double p[RS_LSQ_MAX_PARAMS];  /* estimate */
  double se[RS_LSQ_MAX_PARAMS]; /* standard errors (NaN when n == k) */
  double cov[RS_LSQ_MAX_PARAMS][RS_LSQ_MAX_PARAMS];
  double r2;           /* 1 - SS_res / SS_tot about the mean of y (NaN when y is constant) */
  double rms;          /* sqrt(SS_res / n) */
  double sigma;        /* sqrt(SS_res / (n - k)): residual standard deviation */
  unsigned iterations; /* nonlinear only */
  /* nonlinear only: largest / smallest eigenvalue of JᵀJ over the free
   * parameters at the estimate (∞ when it is singular) */
  double condition;
} rs_lsq;

typedef enum {
  RS_LSQ_OK = 0,
  RS_LSQ_TOO_FEW,    /* n <= k: nothing left to judge the fit by */
  RS_LSQ_SINGULAR,   /* the columns are (nearly) dependent */
  RS_LSQ_NOT_FINITE, /* a NaN or infinity in the input */
  RS_LSQ_NO_MEMORY,
  RS_LSQ_NO_CONVERGENCE
} rs_lsq_status;

/* Solve min |A p - y|² (A row-major, n rows of k). */
rs_lsq_status rs_lsq_linear(rs_lsq *out, const double *A, const double *y, size_t n, size_t k);

/* Straight line y = slope·x + intercept (p[0] slope, p[1] intercept). */
rs_lsq_status rs_lsq_line(rs_lsq *out, const double *x, const double *y, size_t n);
/* Through the origin in u: y = c·u (p[0] = c). */
rs_lsq_status rs_lsq_proportional(rs_lsq *out, const double *u, const double *y, size_t n);
/* Parabola y = a·x² + b·x + c (p[0] a, p[1] b, p[2] c). */
rs_lsq_status rs_lsq_quadratic(rs_lsq *out, const double *x, const double *y, size_t n);

/* Nonlinear model for point i: its value and its gradient d f / d p[0..k). */
typedef void (*rs_lsq_model)(void *ctx, const double *p, size_t i, double *f, double *grad);

typedef struct {
  double lo[RS_LSQ_MAX_PARAMS], hi[RS_LSQ_MAX_PARAMS]; /* bounds (use ±HUGE_VAL) */
  bool fixed[RS_LSQ_MAX_PARAMS];                       /* hold at the start value */
  unsigned max_iterations;                             /* 0: 200 */
} rs_lsq_nl_options;

/* Minimise Σ (y_i - f_i(p))² from start p0 (y NULL: all y_i = 0).
 * Standard errors for fixed parameters are 0. out->p is the start, or the
 * last estimate, whatever the status (the estimate so far when it did not
 * converge, or when only its covariance is singular). */
rs_lsq_status rs_lsq_nonlinear(rs_lsq *out, rs_lsq_model model, void *ctx, const double *y,
                               size_t n, size_t k, const double *p0, const rs_lsq_nl_options *opt);

const char *rs_lsq_status_phrase(rs_lsq_status st);
