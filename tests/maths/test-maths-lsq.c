/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The least-squares solvers: exact recovery, textbook standard errors,
 * conditioning, the nonlinear solver with bounds and fixed parameters. */
#include <math.h>
#include <stdio.h>

#include "../common/check.h"
#include "rs_maths.h"

static void test_line_exact_and_se(void) {
  /* y = 3x - 2 with residuals +e, -e alternating: slope and intercept
   * exact, and the textbook standard errors
   *   se(slope) = s / sqrt(Sxx), se(icpt) = s sqrt(1/n + mean² / Sxx) */
  enum { N = 10 };
  double x[N], y[N], e = 0.5;
  for (int i = 0; i < N; i++) {
    x[i] = i;
    y[i] = 3.0 * i - 2.0 + (i % 2 ? e : -e);
  }
  rs_lsq f;
  CHECK(rs_lsq_line(&f, x, y, N) == RS_LSQ_OK);
  double mx = 4.5, sxx = 0.0, ss = 0.0;
  for (int i = 0; i < N; i++)
    sxx += (x[i] - mx) * (x[i] - mx);
  for (int i = 0; i < N; i++) {
    double r = y[i] - (f.p[0] * x[i] + f.p[1]);
    ss += r * r;
  }
  double s = sqrt(ss / (N - 2));
  CHECK_NEAR(f.se[0], s / sqrt(sxx), 1e-12);
  CHECK_NEAR(f.se[1], s * sqrt(1.0 / N + mx * mx / sxx), 1e-12);
  CHECK_NEAR(f.rms, sqrt(ss / N), 1e-12);
  CHECK(f.r2 > 0.99 && f.r2 < 1.0);
  /* alternating residuals tilt the line slightly, but only by
   * e * cov(x, ±1) / Sxx */
  CHECK_NEAR(f.p[0], 3.0, 0.1);
  CHECK_NEAR(f.p[1], -2.0, 0.5);
}

static void test_quadratic_badly_scaled(void) {
  /* seed 004's duty→speed curve in µs: columns 10^6, 10^3, 1 apart */
  enum { N = 21 };
  double x[N], y[N];
  for (int i = 0; i < N; i++) {
    x[i] = 1000.0 + 50.0 * i;
    y[i] = -0.00023 * x[i] * x[i] + 1.5 * x[i] - 1200.0;
  }
  rs_lsq f;
  CHECK(rs_lsq_quadratic(&f, x, y, N) == RS_LSQ_OK);
  CHECK_NEAR(f.p[0], -0.00023, 1e-12);
  CHECK_NEAR(f.p[1], 1.5, 1e-8);
  CHECK_NEAR(f.p[2], -1200.0, 1e-5);
  CHECK(f.rms < 1e-8);
}

static void test_proportional(void) {
  enum { N = 6 };
  double u[N] = {1, 2, 3, 4, 5, 6}, y[N];
  for (int i = 0; i < N; i++)
    y[i] = 2.5 * u[i];
  y[2] += 0.3; /* one outlier moves c by 0.3 u_3 / Σu² */
  rs_lsq f;
  CHECK(rs_lsq_proportional(&f, u, y, N) == RS_LSQ_OK);
  CHECK_NEAR(f.p[0], 2.5 + 0.3 * 3.0 / 91.0, 1e-12);
}

static void test_refusals(void) {
  double x[3] = {1, 1, 1}, y[3] = {1, 2, 3};
  rs_lsq f;
  CHECK(rs_lsq_line(&f, x, y, 3) == RS_LSQ_SINGULAR); /* one x value */
  CHECK(rs_lsq_line(&f, x, y, 2) == RS_LSQ_TOO_FEW);
  double xn[3] = {1, NAN, 3};
  CHECK(rs_lsq_line(&f, xn, y, 3) == RS_LSQ_NOT_FINITE);
}

/* y = a + b exp(-t / c) */
typedef struct {
  const double *t;
} exp_ctx;
static void exp_model(void *vctx, const double *p, size_t i, double *f, double *g) {
  const exp_ctx *c = vctx;
  double e = exp(-c->t[i] / p[2]);
  *f = p[0] + p[1] * e;
  g[0] = 1.0;
  g[1] = e;
  g[2] = p[1] * e * c->t[i] / (p[2] * p[2]);
}

static void test_nonlinear(void) {
  enum { N = 200 };
  double t[N], y[N];
  test_rng rng = {7};
  for (int i = 0; i < N; i++) {
    t[i] = 0.01 * i;
    y[i] = 5.0 - 3.0 * exp(-t[i] / 0.3) + 0.01 * test_normal(&rng);
  }
  exp_ctx ctx = {t};
  rs_lsq_nl_options o = {0};
  for (int k = 0; k < 3; k++) {
    o.lo[k] = -HUGE_VAL;
    o.hi[k] = HUGE_VAL;
  }
  o.lo[2] = 0.01;
  double p0[3] = {4.0, -1.0, 1.0};
  rs_lsq f;
  CHECK(rs_lsq_nonlinear(&f, exp_model, &ctx, y, N, 3, p0, &o) == RS_LSQ_OK);
  CHECK_NEAR(f.p[0], 5.0, 4 * f.se[0] + 1e-3);
  CHECK_NEAR(f.p[1], -3.0, 4 * f.se[1] + 1e-3);
  CHECK_NEAR(f.p[2], 0.3, 4 * f.se[2] + 1e-3);
  CHECK(f.se[2] > 0.0 && f.se[2] < 0.01);
  CHECK_NEAR(f.sigma, 0.01, 0.002); /* the noise we put in */

  /* a fixed parameter stays put and has no error */
  o.fixed[0] = true;
  double p1[3] = {5.0, -1.0, 1.0};
  CHECK(rs_lsq_nonlinear(&f, exp_model, &ctx, y, N, 3, p1, &o) == RS_LSQ_OK);
  CHECK(f.p[0] == 5.0 && f.se[0] == 0.0);
  CHECK_NEAR(f.p[2], 0.3, 0.01);

  /* the normal matrix's conditioning comes along, finite and > 1 */
  CHECK(f.condition > 1 && isfinite(f.condition));

  /* a bound holds: the time constant cannot go below 0.5 */
  o.fixed[0] = false;
  o.lo[2] = 0.5;
  CHECK(rs_lsq_nonlinear(&f, exp_model, &ctx, y, N, 3, p0, &o) == RS_LSQ_OK);
  CHECK(f.p[2] >= 0.5);
}

/* Residuals as the model's value against zero (y NULL): the distance of
 * points on a circle from a centre (p[0], p[1]) less the radius p[2]. */
typedef struct {
  const double (*xy)[2];
} circle_ctx;
static void circle_model(void *vctx, const double *p, size_t i, double *f, double *g) {
  const circle_ctx *c = vctx;
  double dx = c->xy[i][0] - p[0], dy = c->xy[i][1] - p[1], d = hypot(dx, dy);
  *f = d - p[2];
  g[0] = -dx / d;
  g[1] = -dy / d;
  g[2] = -1;
}

static void test_nonlinear_zero_targets(void) {
  enum { N = 40 };
  double xy[N][2];
  for (int i = 0; i < N; i++) {
    double a = 0.15 * i; /* most of a turn */
    xy[i][0] = 2.0 + 3.0 * cos(a);
    xy[i][1] = -1.0 + 3.0 * sin(a);
  }
  circle_ctx ctx = {(const double(*)[2])xy};
  rs_lsq_nl_options o = {0};
  for (int k = 0; k < 3; k++) {
    o.lo[k] = -HUGE_VAL;
    o.hi[k] = HUGE_VAL;
  }
  double p0[3] = {0, 0, 1};
  rs_lsq f;
  CHECK(rs_lsq_nonlinear(&f, circle_model, &ctx, NULL, N, 3, p0, &o) == RS_LSQ_OK);
  CHECK_NEAR(f.p[0], 2.0, 1e-9);
  CHECK_NEAR(f.p[1], -1.0, 1e-9);
  CHECK_NEAR(f.p[2], 3.0, 1e-9);
  CHECK(f.rms < 1e-9);
  CHECK(isnan(f.r2)); /* no y to measure it against */
  /* too few iterations: the estimate so far, and the status says so */
  o.max_iterations = 1;
  CHECK(rs_lsq_nonlinear(&f, circle_model, &ctx, NULL, N, 3, p0, &o) == RS_LSQ_NO_CONVERGENCE);
  CHECK(f.iterations == 1 && f.p[2] != 1.0);
}

int main(void) {
  test_line_exact_and_se();
  test_quadratic_badly_scaled();
  test_proportional();
  test_refusals();
  test_nonlinear();
  test_nonlinear_zero_targets();
  printf("lsq: all checks passed\n");
  return 0;
}
