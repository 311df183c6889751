/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Magnetometer fits: min/max, sphere, ellipsoid (rs_mag.h has the contract). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "rs_maths.h"
#include "rs_mag.h"

const char *rs_mag_method_name(rs_mag_method m) {
  switch (m) {
  case RS_MAG_MINMAX: return "minmax";
  case RS_MAG_SPHERE: return "sphere";
  case RS_MAG_ELLIPSOID: return "ellipsoid";
  }
  return "ellipsoid";
}

bool rs_mag_method_parse(const char *name, rs_mag_method *out) {
  for (int k = 0; k < 3; k++)
    if (name && !strcmp(name, rs_mag_method_name((rs_mag_method)k))) {
      *out = (rs_mag_method)k;
      return true;
    }
  return false;
}

static void fit_identity(rs_mag_fit *f) {
  memset(f, 0, sizeof *f);
  rs_m3_identity(f->matrix);
  f->field_strength = NAN;
  f->residual_rms_pct = NAN;
  f->axis_ratio = NAN;
  f->condition = NAN;
}

static bool used(const unsigned char *use, size_t i) { return !use || use[i]; }

/* Count used samples; false when one of them is not finite. */
static bool count_used(const double (*m)[3], size_t n, const unsigned char *use, size_t *count) {
  size_t k = 0;
  for (size_t i = 0; i < n; i++) {
    if (!used(use, i))
      continue;
    if (!isfinite(m[i][0]) || !isfinite(m[i][1]) || !isfinite(m[i][2]))
      return false;
    k++;
  }
  *count = k;
  return true;
}

/* Residual RMS in % and the matrix's axis ratio, for a finished fit. */
static void finish(const double (*m)[3], size_t n, const unsigned char *use, rs_mag_fit *f) {
  double s = 0;
  size_t k = 0;
  for (size_t i = 0; i < n; i++) {
    if (!used(use, i))
      continue;
    double d[3] = {m[i][0] - f->offset[0], m[i][1] - f->offset[1], m[i][2] - f->offset[2]}, c[3];
    rs_m3_mul_v(c, f->matrix, d);
    double r = rs_v3_norm(c) / f->field_strength - 1;
    s += r * r;
    k++;
  }
  f->residual_rms_pct = k ? 100 * sqrt(s / (double)k) : NAN;
  double w[3], v[3][3];
  if (rs_m3_sym_eigen(w, v, f->matrix) && w[0] > 0)
    f->axis_ratio = w[2] / w[0];
  else
    f->axis_ratio = INFINITY;
}

rs_mag_fit_status rs_mag_fit_minmax(const double (*m)[3], size_t n, const unsigned char *use,
                                    rs_mag_fit *out) {
  fit_identity(out);
  size_t k;
  if (!count_used(m, n, use, &k))
    return RS_MAG_FIT_INVALID;
  if (k < 6)
    return RS_MAG_FIT_TOO_FEW;
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (size_t i = 0; i < n; i++) {
    if (!used(use, i))
      continue;
    for (int a = 0; a < 3; a++) {
      lo[a] = fmin(lo[a], m[i][a]);
      hi[a] = fmax(hi[a], m[i][a]);
    }
  }
  double half[3], mean = 0;
  for (int a = 0; a < 3; a++) {
    half[a] = 0.5 * (hi[a] - lo[a]);
    mean += half[a] / 3;
  }
  if (!(half[0] > 0 && half[1] > 0 && half[2] > 0))
    return RS_MAG_FIT_NOT_ELLIPSOID;
  for (int a = 0; a < 3; a++) {
    out->offset[a] = 0.5 * (hi[a] + lo[a]);
    out->matrix[a][a] = mean / half[a];
  }
  out->field_strength = mean;
  finish(m, n, use, out);
  return RS_MAG_FIT_OK;
}

/* Centre and scale for conditioning: mean, and RMS distance from it. */
static bool normalisation(const double (*m)[3], size_t n, const unsigned char *use, double mu[3],
                          double *scale) {
  double s[3] = {0, 0, 0};
  size_t k = 0;
  for (size_t i = 0; i < n; i++)
    if (used(use, i)) {
      for (int a = 0; a < 3; a++)
        s[a] += m[i][a];
      k++;
    }
  for (int a = 0; a < 3; a++)
    mu[a] = s[a] / (double)k;
  double q = 0;
  for (size_t i = 0; i < n; i++)
    if (used(use, i))
      for (int a = 0; a < 3; a++)
        q += (m[i][a] - mu[a]) * (m[i][a] - mu[a]);
  *scale = sqrt(q / (double)k);
  return *scale > 0 && isfinite(*scale);
}

/* Largest / smallest eigenvalue of a symmetric n x n matrix. */
static double condition_of(const double *h, size_t n) {
  double w[RS_LA_MAX], v[RS_LA_MAX * RS_LA_MAX];
  if (!rs_la_sym_eigen(w, v, h, n) || !(w[0] > 0))
    return INFINITY;
  return w[n - 1] / w[0];
}

rs_mag_fit_status rs_mag_fit_sphere(const double (*m)[3], size_t n, const unsigned char *use,
                                    rs_mag_fit *out) {
  fit_identity(out);
  size_t k;
  if (!count_used(m, n, use, &k))
    return RS_MAG_FIT_INVALID;
  if (k < 8)
    return RS_MAG_FIT_TOO_FEW;
  double mu[3], sc;
  if (!normalisation(m, n, use, mu, &sc))
    return RS_MAG_FIT_NOT_ELLIPSOID;
  /* |x|^2 = 2 c.x + d, linear in (c, d) */
  double a[16] = {0}, b[4] = {0}, p[4];
  for (size_t i = 0; i < n; i++) {
    if (!used(use, i))
      continue;
    double x[3] = {(m[i][0] - mu[0]) / sc, (m[i][1] - mu[1]) / sc, (m[i][2] - mu[2]) / sc};
    double row[4] = {2 * x[0], 2 * x[1], 2 * x[2], 1}, t = rs_v3_dot(x, x);
    for (int r = 0; r < 4; r++) {
      b[r] += row[r] * t;
      for (int c = 0; c < 4; c++)
        a[r * 4 + c] += row[r] * row[c];
    }
  }
  if (!rs_la_cholesky_solve(p, a, b, 4))
    return RS_MAG_FIT_NOT_ELLIPSOID;
  double c[3] = {p[0], p[1], p[2]}, r2 = p[3] + rs_v3_dot(c, c);
  if (!(r2 > 0))
    return RS_MAG_FIT_NOT_ELLIPSOID;
  double R = sqrt(r2);
  /* Gauss-Newton on the geometric residual |x - c| - R */
  double h[16];
  int it;
  for (it = 0; it < 30; it++) {
    double g[4] = {0}, dp[4];
    memset(h, 0, sizeof h);
    for (size_t i = 0; i < n; i++) {
      if (!used(use, i))
        continue;
      double u[3] = {(m[i][0] - mu[0]) / sc - c[0], (m[i][1] - mu[1]) / sc - c[1],
                     (m[i][2] - mu[2]) / sc - c[2]};
      double d = rs_v3_norm(u);
      if (!(d > 0))
        continue;
      double j[4] = {-u[0] / d, -u[1] / d, -u[2] / d, -1}, res = d - R;
      for (int r = 0; r < 4; r++) {
        g[r] += j[r] * res;
        for (int q = 0; q < 4; q++)
          h[r * 4 + q] += j[r] * j[q];
      }
    }
    double ng[4] = {-g[0], -g[1], -g[2], -g[3]};
    if (!rs_la_cholesky_solve(dp, h, ng, 4))
      return RS_MAG_FIT_NOT_ELLIPSOID;
    for (int a3 = 0; a3 < 3; a3++)
      c[a3] += dp[a3];
    R += dp[3];
    if (fabs(dp[0]) + fabs(dp[1]) + fabs(dp[2]) + fabs(dp[3]) < 1e-12)
      break;
  }
  if (!(R > 0))
    return RS_MAG_FIT_NOT_ELLIPSOID;
  for (int a3 = 0; a3 < 3; a3++)
    out->offset[a3] = mu[a3] + sc * c[a3];
  out->field_strength = R * sc;
  out->condition = condition_of(h, 4);
  out->iterations = it + 1;
  finish(m, n, use, out);
  return RS_MAG_FIT_OK;
}

/* ---- ellipsoid --------------------------------------------------------------- */

/* parameters: centre c[3], then the symmetric M as m00 m11 m22 m01 m02 m12 */
#define NP 9

static void unpack(const double p[NP], double c[3], double M[3][3]) {
  c[0] = p[0];
  c[1] = p[1];
  c[2] = p[2];
  M[0][0] = p[3];
  M[1][1] = p[4];
  M[2][2] = p[5];
  M[0][1] = M[1][0] = p[6];
  M[0][2] = M[2][0] = p[7];
  M[1][2] = M[2][1] = p[8];
}

typedef struct {
  const double (*m)[3];
  size_t n;
  const unsigned char *use;
  double mu[3], sc;
} ell_data;

/* rs_lsq_model: the residual |M (x - c)| - 1 of normalised sample i and its
 * gradient; a sample not used counts as 0. */
static void ell_model(void *ctx, const double *p, size_t i, double *f, double *j) {
  const ell_data *d = ctx;
  *f = 0;
  if (d->use && !d->use[i])
    return;
  double c[3], M[3][3];
  unpack(p, c, M);
  const double inv = 1 / d->sc;
  double u[3] = {(d->m[i][0] - d->mu[0]) * inv - c[0], (d->m[i][1] - d->mu[1]) * inv - c[1],
                 (d->m[i][2] - d->mu[2]) * inv - c[2]};
  double w[3] = {M[0][0] * u[0] + M[0][1] * u[1] + M[0][2] * u[2],
                 M[1][0] * u[0] + M[1][1] * u[1] + M[1][2] * u[2],
                 M[2][0] * u[0] + M[2][1] * u[1] + M[2][2] * u[2]};
  double nw = sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  *f = nw - 1;
  if (!(nw > 0))
    return;
  double in = 1 / nw;
  /* d|w|/dc = -M w / |w| (M symmetric) */
  j[0] = -(M[0][0] * w[0] + M[0][1] * w[1] + M[0][2] * w[2]) * in;
  j[1] = -(M[1][0] * w[0] + M[1][1] * w[1] + M[1][2] * w[2]) * in;
  j[2] = -(M[2][0] * w[0] + M[2][1] * w[1] + M[2][2] * w[2]) * in;
  /* d|w|/dM_jk = (w_j u_k + w_k u_j) / |w|, once on the diagonal */
  j[3] = w[0] * u[0] * in;
  j[4] = w[1] * u[1] * in;
  j[5] = w[2] * u[2] * in;
  j[6] = (w[0] * u[1] + w[1] * u[0]) * in;
  j[7] = (w[0] * u[2] + w[2] * u[0]) * in;
  j[8] = (w[1] * u[2] + w[2] * u[1]) * in;
}

/* The algebraic start: the quadric x'Ax + 2b'x + j = 0 closest to the data
 * in the algebraic sense (smallest eigenvector of the scatter matrix). On
 * success p holds the centre and sqrt of the normalised shape matrix. */
static bool ell_algebraic(const ell_data *d, double p[NP]) {
  double s[100] = {0};
  const double inv = 1 / d->sc;
  for (size_t i = 0; i < d->n; i++) {
    if (d->use && !d->use[i])
      continue;
    double x = (d->m[i][0] - d->mu[0]) * inv, y = (d->m[i][1] - d->mu[1]) * inv,
           z = (d->m[i][2] - d->mu[2]) * inv;
    double row[10] = {x * x, y * y, z * z, 2 * x * y, 2 * x * z, 2 * y * z, 2 * x, 2 * y, 2 * z, 1};
    for (int a = 0; a < 10; a++)
      for (int b = a; b < 10; b++)
        s[a * 10 + b] += row[a] * row[b];
  }
  for (int a = 0; a < 10; a++)
    for (int b = 0; b < a; b++)
      s[a * 10 + b] = s[b * 10 + a];
  double w[10], v[100];
  rs_la_sym_eigen(w, v, s, 10);
  double q[10];
  for (int a = 0; a < 10; a++)
    q[a] = v[a * 10 + 0];
  double A[3][3] = {{q[0], q[3], q[4]}, {q[3], q[1], q[5]}, {q[4], q[5], q[2]}};
  double b[3] = {q[6], q[7], q[8]}, Ai[3][3], c[3];
  if (!rs_m3_inverse(Ai, A))
    return false;
  rs_m3_mul_v(c, Ai, b);
  for (int a = 0; a < 3; a++)
    c[a] = -c[a];
  /* (x - c)' A (x - c) = c'Ac - j */
  double Ac[3];
  rs_m3_mul_v(Ac, A, c);
  double k = rs_v3_dot(c, Ac) - q[9];
  if (!(fabs(k) > 0))
    return false;
  double Q[3][3];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      Q[i][j] = A[i][j] / k;
  double ew[3], ev[3][3];
  if (!rs_m3_sym_eigen(ew, ev, Q) || !(ew[0] > 0))
    return false; /* a hyperboloid or worse: not an ellipsoid */
  double M[3][3];
  rs_m3_sym_sqrt(M, Q);
  p[0] = c[0];
  p[1] = c[1];
  p[2] = c[2];
  p[3] = M[0][0];
  p[4] = M[1][1];
  p[5] = M[2][2];
  p[6] = M[0][1];
  p[7] = M[0][2];
  p[8] = M[1][2];
  return true;
}

rs_mag_fit_status rs_mag_fit_ellipsoid(const double (*m)[3], size_t n, const unsigned char *use,
                                       rs_mag_fit *out) {
  fit_identity(out);
  size_t k;
  if (!count_used(m, n, use, &k))
    return RS_MAG_FIT_INVALID;
  if (k < 12)
    return RS_MAG_FIT_TOO_FEW;
  ell_data d = {m, n, use, {0, 0, 0}, 1};
  if (!normalisation(m, n, use, d.mu, &d.sc))
    return RS_MAG_FIT_NOT_ELLIPSOID;
  double p[NP];
  if (!ell_algebraic(&d, p)) {
    /* start from the sphere instead; LM decides whether an ellipsoid fits */
    rs_mag_fit sph;
    if (rs_mag_fit_sphere(m, n, use, &sph) != RS_MAG_FIT_OK)
      return RS_MAG_FIT_NOT_ELLIPSOID;
    double r = sph.field_strength / d.sc;
    for (int a = 0; a < 3; a++)
      p[a] = (sph.offset[a] - d.mu[a]) / d.sc;
    p[3] = p[4] = p[5] = 1 / r;
    p[6] = p[7] = p[8] = 0;
  }
  /* Levenberg-Marquardt on the geometric residuals; an estimate that has
   * not converged in 100 steps, or whose covariance is singular, is still
   * the best one found (the quality gates judge it) */
  rs_lsq_nl_options o = {.max_iterations = 100};
  for (int i = 0; i < NP; i++) {
    o.lo[i] = -HUGE_VAL;
    o.hi[i] = HUGE_VAL;
  }
  rs_lsq lm;
  rs_lsq_status st = rs_lsq_nonlinear(&lm, ell_model, &d, NULL, n, NP, p, &o);
  if (st != RS_LSQ_OK && st != RS_LSQ_NO_CONVERGENCE && st != RS_LSQ_SINGULAR)
    return RS_MAG_FIT_NOT_ELLIPSOID;
  memcpy(p, lm.p, sizeof p);
  double c[3], M[3][3];
  unpack(p, c, M);
  /* |M u| depends on M only through M'M: take the positive definite root,
   * so a sign flip of an eigenvalue (a mirror) can never reach the output */
  double MM[3][3], Mp[3][3];
  rs_m3_mul(MM, M, M);
  if (!rs_m3_sym_sqrt(Mp, MM))
    return RS_MAG_FIT_NOT_ELLIPSOID;
  double ew[3], ev[3][3];
  if (!rs_m3_sym_eigen(ew, ev, Mp) || !(ew[0] > 1e-9 * ew[2]))
    return RS_MAG_FIT_NOT_ELLIPSOID;
  /* back to input units: M_raw = Mp / sc; scale to det = 1 */
  double det = rs_m3_det(Mp) / (d.sc * d.sc * d.sc);
  double F = 1 / cbrt(det);
  for (int i = 0; i < 3; i++) {
    out->offset[i] = d.mu[i] + d.sc * c[i];
    for (int j = 0; j < 3; j++)
      out->matrix[i][j] = Mp[i][j] / d.sc * F; /* Mp is exactly symmetric */
  }
  out->field_strength = F;
  out->condition = lm.condition;
  out->iterations = (int)lm.iterations;
  finish(m, n, use, out);
  return RS_MAG_FIT_OK;
}

rs_mag_fit_status rs_mag_fit_method(rs_mag_method method, const double (*m)[3], size_t n,
                                    const unsigned char *use, rs_mag_fit *out) {
  switch (method) {
  case RS_MAG_MINMAX: return rs_mag_fit_minmax(m, n, use, out);
  case RS_MAG_SPHERE: return rs_mag_fit_sphere(m, n, use, out);
  case RS_MAG_ELLIPSOID: return rs_mag_fit_ellipsoid(m, n, use, out);
  }
  return rs_mag_fit_ellipsoid(m, n, use, out);
}
