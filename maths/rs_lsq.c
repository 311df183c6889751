/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs_lsq.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "rs_linalg.h"

#define K RS_LSQ_MAX_PARAMS
_Static_assert(K <= RS_LA_MAX, "the normal equations are solved by rs_linalg");

const char *rs_lsq_status_phrase(rs_lsq_status st) {
  switch (st) {
  case RS_LSQ_OK: return "ok";
  case RS_LSQ_TOO_FEW: return "too few points for the number of parameters";
  case RS_LSQ_SINGULAR: return "the data do not determine the parameters (dependent columns)";
  case RS_LSQ_NOT_FINITE: return "a value is NaN or infinite";
  case RS_LSQ_NO_MEMORY: return "out of memory";
  case RS_LSQ_NO_CONVERGENCE: return "the fit did not converge";
  }
  return "unknown status";
}

/* R², RMS and sigma from the residual sum of squares and y. */
static void finish_stats(rs_lsq *out, const double *y, double ss_res, size_t kfree) {
  double mean = 0.0, ss_tot = 0.0;
  for (size_t i = 0; y && i < out->n; i++)
    mean += y[i];
  mean /= (double)out->n;
  for (size_t i = 0; y && i < out->n; i++)
    ss_tot += (y[i] - mean) * (y[i] - mean);
  out->r2 = ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : NAN;
  out->rms = sqrt(ss_res / (double)out->n);
  out->sigma = out->n > kfree ? sqrt(ss_res / (double)(out->n - kfree)) : NAN;
  for (size_t j = 0; j < out->k; j++) {
    for (size_t l = 0; l < out->k; l++)
      out->cov[j][l] *= out->sigma * out->sigma;
    out->se[j] = sqrt(out->cov[j][j]);
  }
}

rs_lsq_status rs_lsq_linear(rs_lsq *out, const double *A, const double *y, size_t n, size_t k) {
  memset(out, 0, sizeof *out);
  out->n = n;
  out->k = k;
  if (k == 0 || k > K)
    return RS_LSQ_SINGULAR;
  if (n <= k)
    return RS_LSQ_TOO_FEW;
  for (size_t i = 0; i < n * k; i++)
    if (!isfinite(A[i]))
      return RS_LSQ_NOT_FINITE;
  for (size_t i = 0; i < n; i++)
    if (!isfinite(y[i]))
      return RS_LSQ_NOT_FINITE;

  double *M = malloc(n * k * sizeof *M), *b = malloc(n * sizeof *b);
  if (!M || !b) {
    free(M);
    free(b);
    return RS_LSQ_NO_MEMORY;
  }
  memcpy(M, A, n * k * sizeof *M);
  memcpy(b, y, n * sizeof *b);

  /* Scale columns to unit norm: the conditioning then depends on the
   * angles between columns only, not on their units. */
  double scale[K];
  rs_lsq_status st = RS_LSQ_OK;
  for (size_t j = 0; j < k && st == RS_LSQ_OK; j++) {
    double s = 0.0;
    for (size_t i = 0; i < n; i++)
      s += M[i * k + j] * M[i * k + j];
    scale[j] = sqrt(s);
    if (!(scale[j] > 0.0))
      st = RS_LSQ_SINGULAR;
    else
      for (size_t i = 0; i < n; i++)
        M[i * k + j] /= scale[j];
  }

  /* Householder QR: M becomes R in its top k rows, b becomes Q^T b. */
  for (size_t j = 0; j < k && st == RS_LSQ_OK; j++) {
    double norm = 0.0;
    for (size_t i = j; i < n; i++)
      norm += M[i * k + j] * M[i * k + j];
    norm = sqrt(norm);
    if (!(norm > 1e-12)) {
      st = RS_LSQ_SINGULAR;
      break;
    }
    double alpha = M[j * k + j] > 0.0 ? -norm : norm;
    double v0 = M[j * k + j] - alpha; /* v = (v0, M[j+1.., j]) */
    double vtv = v0 * v0 + norm * norm - M[j * k + j] * M[j * k + j];
    M[j * k + j] = alpha;
    if (vtv > 0.0) {
      for (size_t c = j + 1; c < k; c++) {
        double s = v0 * M[j * k + c];
        for (size_t i = j + 1; i < n; i++)
          s += M[i * k + j] * M[i * k + c];
        s *= 2.0 / vtv;
        M[j * k + c] -= s * v0;
        for (size_t i = j + 1; i < n; i++)
          M[i * k + c] -= s * M[i * k + j];
      }
      double s = v0 * b[j];
      for (size_t i = j + 1; i < n; i++)
        s += M[i * k + j] * b[i];
      s *= 2.0 / vtv;
      b[j] -= s * v0;
      for (size_t i = j + 1; i < n; i++)
        b[i] -= s * M[i * k + j];
    }
  }

  if (st == RS_LSQ_OK) {
    double rmax = 0.0;
    for (size_t j = 0; j < k; j++)
      rmax = fmax(rmax, fabs(M[j * k + j]));
    for (size_t j = 0; j < k; j++)
      if (!(fabs(M[j * k + j]) > 1e-10 * rmax))
        st = RS_LSQ_SINGULAR;
  }
  if (st == RS_LSQ_OK) {
    double z[K], Ri[K][K] = {{0}};
    for (size_t jj = k; jj-- > 0;) { /* back substitution R z = b */
      double s = b[jj];
      for (size_t c = jj + 1; c < k; c++)
        s -= M[jj * k + c] * z[c];
      z[jj] = s / M[jj * k + jj];
    }
    for (size_t j = 0; j < k; j++) /* Ri = R^-1, upper triangular */
      for (size_t ii = j + 1; ii-- > 0;) {
        double s = ii == j ? 1.0 : 0.0;
        for (size_t c = ii + 1; c <= j; c++)
          s -= M[ii * k + c] * Ri[c][j];
        Ri[ii][j] = s / M[ii * k + ii];
      }
    for (size_t j = 0; j < k; j++) {
      out->p[j] = z[j] / scale[j];
      for (size_t l = 0; l < k; l++) { /* (R^T R)^-1 = Ri Ri^T, unscaled */
        double s = 0.0;
        for (size_t c = (j > l ? j : l); c < k; c++)
          s += Ri[j][c] * Ri[l][c];
        out->cov[j][l] = s / (scale[j] * scale[l]);
      }
    }
    double ss = 0.0; /* residuals from the original data */
    for (size_t i = 0; i < n; i++) {
      double f = 0.0;
      for (size_t j = 0; j < k; j++)
        f += A[i * k + j] * out->p[j];
      ss += (y[i] - f) * (y[i] - f);
    }
    finish_stats(out, y, ss, k);
  }
  free(M);
  free(b);
  return st;
}

/* Build a design matrix of `k` columns from x by `fill` and solve. */
static rs_lsq_status design_solve(rs_lsq *out, const double *x, const double *y, size_t n, size_t k,
                                  void (*fill)(double x, double *row)) {
  if (n <= k) {
    memset(out, 0, sizeof *out);
    out->n = n;
    out->k = k;
    return RS_LSQ_TOO_FEW;
  }
  double *A = malloc(n * k * sizeof *A);
  if (!A)
    return RS_LSQ_NO_MEMORY;
  for (size_t i = 0; i < n; i++)
    fill(x[i], A + i * k);
  rs_lsq_status st = rs_lsq_linear(out, A, y, n, k);
  free(A);
  return st;
}

static void fill_line(double x, double *row) {
  row[0] = x;
  row[1] = 1.0;
}
static void fill_prop(double x, double *row) { row[0] = x; }
static void fill_quad(double x, double *row) {
  row[0] = x * x;
  row[1] = x;
  row[2] = 1.0;
}

rs_lsq_status rs_lsq_line(rs_lsq *out, const double *x, const double *y, size_t n) {
  return design_solve(out, x, y, n, 2, fill_line);
}
rs_lsq_status rs_lsq_proportional(rs_lsq *out, const double *u, const double *y, size_t n) {
  return design_solve(out, u, y, n, 1, fill_prop);
}
rs_lsq_status rs_lsq_quadratic(rs_lsq *out, const double *x, const double *y, size_t n) {
  return design_solve(out, x, y, n, 3, fill_quad);
}

/* ---- Levenberg–Marquardt -------------------------------------------------- */

static double clampd(double v, double lo, double hi) { return v < lo ? lo : v > hi ? hi : v; }

/* Sum of squares at p, and (when jtj) the normal equations over the free
 * parameters idx[0..m): jtj m×m row-major, jtr m. */
static bool evaluate(rs_lsq_model model, void *ctx, const double *y, size_t n, size_t k,
                     const double *p, const size_t *idx, size_t m, double *ss, double *jtj,
                     double *jtr) {
  double f, g[K];
  *ss = 0.0;
  if (jtj) {
    memset(jtj, 0, sizeof(double) * m * m);
    memset(jtr, 0, sizeof(double) * m);
  }
  for (size_t i = 0; i < n; i++) {
    for (size_t j = 0; j < k; j++)
      g[j] = 0.0;
    model(ctx, p, i, &f, g);
    double r = (y ? y[i] : 0.0) - f;
    if (!isfinite(r))
      return false;
    *ss += r * r;
    if (jtj)
      for (size_t a = 0; a < m; a++) {
        jtr[a] += g[idx[a]] * r;
        for (size_t b = 0; b <= a; b++)
          jtj[a * m + b] += g[idx[a]] * g[idx[b]];
      }
  }
  if (jtj)
    for (size_t a = 0; a < m; a++)
      for (size_t b = a + 1; b < m; b++)
        jtj[a * m + b] = jtj[b * m + a];
  return true;
}

/* Largest / smallest eigenvalue of the m×m normal matrix. */
static double condition_of(const double *jtj, size_t m) {
  double w[K], v[K * K];
  if (!rs_la_sym_eigen(w, v, jtj, m) || !(w[0] > 0))
    return INFINITY;
  return w[m - 1] / w[0];
}

rs_lsq_status rs_lsq_nonlinear(rs_lsq *out, rs_lsq_model model, void *ctx, const double *y,
                               size_t n, size_t k, const double *p0, const rs_lsq_nl_options *opt) {
  memset(out, 0, sizeof *out);
  out->n = n;
  out->k = k;
  out->condition = INFINITY;
  if (k == 0 || k > K)
    return RS_LSQ_SINGULAR;
  size_t idx[K], m = 0;
  double p[K];
  for (size_t j = 0; j < k; j++) {
    p[j] = clampd(p0[j], opt->lo[j], opt->hi[j]);
    if (!opt->fixed[j])
      idx[m++] = j;
  }
  memcpy(out->p, p, sizeof(double) * k);
  if (m == 0)
    return RS_LSQ_SINGULAR;
  if (n <= m)
    return RS_LSQ_TOO_FEW;
  for (size_t i = 0; y && i < n; i++)
    if (!isfinite(y[i]))
      return RS_LSQ_NOT_FINITE;

  unsigned max_it = opt->max_iterations ? opt->max_iterations : 200;
  double ss, jtj[K * K], jtr[K], lambda = 1e-3;
  if (!evaluate(model, ctx, y, n, k, p, idx, m, &ss, jtj, jtr))
    return RS_LSQ_NOT_FINITE;
  bool converged = false;
  unsigned it;
  for (it = 0; it < max_it && !converged; it++) {
    double dmax = 0.0;
    for (size_t a = 0; a < m; a++)
      dmax = fmax(dmax, jtj[a * m + a]);
    if (!(dmax > 0.0))
      return RS_LSQ_SINGULAR;
    bool improved = false;
    while (!improved) {
      double aug[K * K], d[K], pn[K];
      memcpy(aug, jtj, sizeof(double) * m * m);
      for (size_t a = 0; a < m; a++)
        aug[a * m + a] += lambda * fmax(jtj[a * m + a], 1e-12 * dmax);
      if (!rs_la_cholesky_solve(d, aug, jtr, m)) {
        lambda *= 10.0;
        if (lambda > 1e16)
          break;
        continue;
      }
      memcpy(pn, p, sizeof pn);
      double rel = 0.0;
      for (size_t a = 0; a < m; a++) {
        size_t j = idx[a];
        pn[j] = clampd(p[j] + d[a], opt->lo[j], opt->hi[j]);
        rel = fmax(rel, fabs(pn[j] - p[j]) / (fabs(p[j]) + 1e-12));
      }
      double ssn;
      if (evaluate(model, ctx, y, n, k, pn, idx, m, &ssn, NULL, NULL) && ssn <= ss) {
        /* converged when the step no longer changes anything that matters */
        if (rel < 1e-10 || ss - ssn <= 1e-14 * ss)
          converged = true;
        memcpy(p, pn, sizeof p);
        ss = ssn;
        lambda = fmax(lambda / 10.0, 1e-12);
        improved = true;
      } else {
        lambda *= 10.0;
        if (lambda > 1e16 || rel < 1e-14)
          break;
      }
    }
    if (!improved) /* no downhill step left: a minimum within the bounds */
      converged = true;
    memcpy(out->p, p, sizeof(double) * k);
    if (!evaluate(model, ctx, y, n, k, p, idx, m, &ss, jtj, jtr))
      return RS_LSQ_NOT_FINITE;
  }
  out->iterations = it;
  out->condition = condition_of(jtj, m);
  if (!converged)
    return RS_LSQ_NO_CONVERGENCE;

  double inv[K * K];
  if (!rs_la_spd_inverse(inv, jtj, m))
    return RS_LSQ_SINGULAR;
  /* statistics over the free parameters; fixed ones keep zero covariance */
  for (size_t a = 0; a < m; a++)
    for (size_t b = 0; b < m; b++)
      out->cov[idx[a]][idx[b]] = inv[a * m + b];
  finish_stats(out, y, ss, m);
  return RS_LSQ_OK;
}
