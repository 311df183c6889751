/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rs_af_lsq: small least-squares solvers for the airframe fits, with the
 * statistics a fit is judged by (R², RMS residual, parameter standard
 * errors from the residual variance and the covariance of the estimate).
 *
 * Linear: y ≈ A·p with A n×k (k ≤ RS_AF_LSQ_MAX_PARAMS), solved by
 * Householder QR on column-scaled A, so a badly scaled design (duty in µs
 * squared beside a constant) stays accurate.
 *
 * Nonlinear: Levenberg–Marquardt with the caller's model and analytic
 * gradient, box bounds on the parameters (steps are projected into them).
 */
#pragma once

#include <stdbool.h>
#include <stddef.h>

#define RS_AF_LSQ_MAX_PARAMS 6

typedef struct {
  size_t n, k;                                  /* points, parameters */
  double p[RS_AF_LSQ_MAX_PARAMS];               /* estimate */
  double se[RS_AF_LSQ_MAX_PARAMS];              /* standard errors (NaN when n == k) */
  double cov[RS_AF_LSQ_MAX_PARAMS][RS_AF_LSQ_MAX_PARAMS];
  double r2;       /* 1 - SS_res / SS_tot about the mean of y (NaN when y is constant) */
  double rms;      /* sqrt(SS_res / n) */
  double sigma;    /* sqrt(SS_res / (n - k)): residual standard deviation */
  unsigned iterations; /* nonlinear only */
} rs_af_lsq;

typedef enum {
  RS_AF_LSQ_OK = 0,
  RS_AF_LSQ_TOO_FEW,    /* n <= k: nothing left to judge the fit by */
  RS_AF_LSQ_SINGULAR,   /* the columns are (nearly) dependent */
  RS_AF_LSQ_NOT_FINITE, /* a NaN or infinity in the input */
  RS_AF_LSQ_NO_MEMORY,
  RS_AF_LSQ_NO_CONVERGENCE
} rs_af_lsq_status;

/* Solve min |A p - y|² (A row-major, n rows of k). */
rs_af_lsq_status rs_af_lsq_linear(const double *A, const double *y, size_t n, size_t k,
                                  rs_af_lsq *out);

/* Straight line y = slope·x + intercept (p[0] slope, p[1] intercept). */
rs_af_lsq_status rs_af_lsq_line(const double *x, const double *y, size_t n, rs_af_lsq *out);
/* Through the origin in u: y = c·u (p[0] = c). */
rs_af_lsq_status rs_af_lsq_proportional(const double *u, const double *y, size_t n,
                                        rs_af_lsq *out);
/* Parabola y = a·x² + b·x + c (p[0] a, p[1] b, p[2] c). */
rs_af_lsq_status rs_af_lsq_quadratic(const double *x, const double *y, size_t n, rs_af_lsq *out);

/* Nonlinear model for point i: its value and its gradient d f / d p[0..k). */
typedef void (*rs_af_lsq_model)(void *ctx, const double *p, size_t i, double *f, double *grad);

typedef struct {
  double lo[RS_AF_LSQ_MAX_PARAMS], hi[RS_AF_LSQ_MAX_PARAMS]; /* bounds (use ±HUGE_VAL) */
  bool fixed[RS_AF_LSQ_MAX_PARAMS];  /* hold at the start value */
  unsigned max_iterations;           /* 0: 200 */
} rs_af_lsq_nl_options;

/* Minimise Σ (y_i - f_i(p))² from start p0. Standard errors for fixed
 * parameters are 0. */
rs_af_lsq_status rs_af_lsq_nonlinear(rs_af_lsq_model model, void *ctx, const double *y, size_t n,
                                     size_t k, const double *p0, const rs_af_lsq_nl_options *opt,
                                     rs_af_lsq *out);

const char *rs_af_lsq_status_phrase(rs_af_lsq_status st);
