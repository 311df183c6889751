/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Magnetometer-to-accelerometer alignment (rs_mag_align.h has the method). */
#include "rs_mag_align.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "rs_maths.h"

void rs_align_options_default(rs_align_options *o) {
  o->min_readings = 30;
  o->max_angle_deg = 10;
  o->accel_tolerance = 0.03;
}

/* unit field (turned by R when given) and unit down of reading i; false
 * when either is zero */
static bool unit_pair(const double m[3], const double f[3], const double (*R)[3], double u[3],
                      double d[3]) {
  double mm[3];
  if (R)
    rs_m3_mul_v(mm, R, m);
  else
    memcpy(mm, m, sizeof mm);
  double mn = rs_v3_norm(mm), fn = rs_v3_norm(f);
  if (!(mn > 0) || !(fn > 0))
    return false;
  for (int a = 0; a < 3; a++) {
    u[a] = mm[a] / mn;
    d[a] = -f[a] / fn;
  }
  return true;
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

bool rs_dip_statistics(const double (*m)[3], const double (*f)[3], size_t n,
                       const unsigned char *use, const double (*R)[3], rs_dip_stats *out) {
  memset(out, 0, sizeof *out);
  out->mean_deg = out->std_deg = out->p5_deg = out->p95_deg = NAN;
  double *dip = malloc((n ? n : 1) * sizeof *dip);
  if (!dip)
    return false;
  size_t k = 0;
  double s = 0;
  for (size_t i = 0; i < n; i++) {
    double u[3], d[3];
    if ((use && !use[i]) || !rs_v3_finite(m[i]) || !rs_v3_finite(f[i]) ||
        !unit_pair(m[i], f[i], R, u, d))
      continue;
    dip[k] = asin(fmax(-1, fmin(1, rs_v3_dot(u, d)))) / RS_DEG;
    s += dip[k++];
  }
  out->n = k;
  if (k) {
    double mu = s / (double)k, v = 0;
    for (size_t i = 0; i < k; i++)
      v += (dip[i] - mu) * (dip[i] - mu);
    qsort(dip, k, sizeof *dip, cmp_double);
    out->mean_deg = mu;
    out->std_deg = sqrt(v / (double)k);
    out->p5_deg = dip[(k - 1) * 5 / 100];
    out->p95_deg = dip[(k - 1) * 95 / 100];
  }
  free(dip);
  return true;
}

/* One Gauss-Newton solve of (r, s) about the current R over the readings
 * in keep; fills the residual of every kept reading. False when singular. */
static bool gn_step(const double (*m)[3], const double (*f)[3], size_t n, const unsigned char *keep,
                    double R[3][3], double *s_dip, double *res, double *cond) {
  double A[16] = {0}, b[4] = {0}, C[3][3] = {{0}};
  for (size_t i = 0; i < n; i++) {
    double u[3], d[3], c[3];
    if (!keep[i] || !unit_pair(m[i], f[i], R, u, d))
      continue;
    rs_v3_cross(c, u, d);
    double J[4] = {c[0], c[1], c[2], -1};
    double r = rs_v3_dot(u, d) - *s_dip;
    for (int p = 0; p < 4; p++) {
      b[p] -= J[p] * r;
      for (int q = 0; q < 4; q++)
        A[p * 4 + q] += J[p] * J[q];
    }
    for (int p = 0; p < 3; p++)
      for (int q = 0; q < 3; q++)
        C[p][q] += c[p] * c[q];
  }
  double w[3], v[3][3];
  if (!rs_m3_sym_eigen(w, v, C) || !(w[2] > 0))
    return false;
  *cond = fmax(0, w[0]) / w[2];
  double x[4];
  if (!rs_la_cholesky_solve(x, A, b, 4))
    return false;
  double dR[3][3], Rn[3][3];
  rs_m3_from_rotvec(dR, x);
  rs_m3_mul(Rn, dR, R);
  memcpy(R, Rn, sizeof Rn);
  *s_dip += x[3];
  for (size_t i = 0; i < n; i++) {
    double u[3], d[3];
    res[i] = keep[i] && unit_pair(m[i], f[i], R, u, d) ? rs_v3_dot(u, d) - *s_dip : NAN;
  }
  return true;
}

bool rs_mag_align_fit(const double (*m)[3], const double (*f)[3], size_t n,
                      const unsigned char *use, const rs_align_options *opts,
                      rs_mag_alignment *out) {
  rs_align_options o;
  if (opts)
    o = *opts;
  else
    rs_align_options_default(&o);
  memset(out, 0, sizeof *out);
  rs_m3_identity(out->rotation);
  out->status = RS_ALIGN_TOO_FEW;
  out->inclination_deg = NAN;
  unsigned char *keep = malloc(n ? n : 1);
  double *res = malloc((n ? n : 1) * sizeof *res), *tmp = malloc((n ? n : 1) * sizeof *tmp);
  if (!keep || !res || !tmp) {
    free(keep);
    free(res);
    free(tmp);
    rs_dip_statistics(m, f, 0, NULL, NULL, &out->before);
    out->after = out->before;
    return false;
  }
  /* still readings: |f| near the median */
  size_t k = 0;
  for (size_t i = 0; i < n; i++) {
    keep[i] = (!use || use[i]) && rs_v3_finite(m[i]) && rs_v3_finite(f[i]) && rs_v3_norm(m[i]) > 0;
    if (keep[i])
      tmp[k++] = rs_v3_norm(f[i]);
  }
  if (k) {
    qsort(tmp, k, sizeof *tmp, cmp_double);
    double g = tmp[k / 2];
    for (size_t i = 0; i < n; i++)
      if (keep[i] && !(fabs(rs_v3_norm(f[i]) / g - 1) <= o.accel_tolerance))
        keep[i] = 0;
  }
  rs_dip_statistics(m, f, n, keep, NULL, &out->before);
  out->after = out->before;
  out->used = out->before.n;
  bool ok = out->used >= o.min_readings && out->used >= 4;
  double R[3][3], s = sin(out->before.mean_deg * RS_DEG), cond = 0;
  rs_m3_identity(R);
  for (int pass = 0; ok && pass < 4; pass++) {
    for (int it = 0; ok && it < 8; it++)
      ok = gn_step(m, f, n, keep, R, &s, res, &cond);
    if (!ok)
      break;
    /* leave out the readings beyond a robust 4 sigma and fit again */
    k = 0;
    for (size_t i = 0; i < n; i++)
      if (keep[i])
        tmp[k++] = fabs(res[i]);
    qsort(tmp, k, sizeof *tmp, cmp_double);
    double limit = 4 * 1.4826 * tmp[k / 2];
    size_t dropped = 0;
    for (size_t i = 0; i < n; i++)
      if (keep[i] && fabs(res[i]) > limit) {
        keep[i] = 0;
        dropped++;
      }
    if (!dropped)
      break;
    size_t left = 0;
    for (size_t i = 0; i < n; i++)
      left += keep[i];
    if (left < o.min_readings || left < 4) {
      out->used = left;
      ok = false;
      out->status = RS_ALIGN_TOO_FEW;
      break;
    }
  }
  out->conditioning = cond;
  if (ok) {
    /* determined when the east-west direction took every orientation in
     * the body frame; a turn about one axis leaves one component free */
    if (cond < 0.02) {
      out->status = RS_ALIGN_UNDETERMINED;
    } else {
      rs_m3_to_rotvec(out->rotation_vector, (const double(*)[3])R);
      out->angle_deg = rs_v3_norm(out->rotation_vector) / RS_DEG;
      out->inclination_deg = asin(fmax(-1, fmin(1, s))) / RS_DEG;
      if (out->angle_deg > o.max_angle_deg) {
        out->status = RS_ALIGN_TOO_LARGE;
      } else {
        out->status = RS_ALIGN_OK;
        memcpy(out->rotation, R, sizeof R);
      }
    }
  }
  /* before and after over the same readings: those the fit kept */
  rs_dip_statistics(m, f, n, keep, NULL, &out->before);
  rs_dip_statistics(m, f, n, keep, (const double(*)[3])out->rotation, &out->after);
  out->used = out->before.n;
  free(keep);
  free(res);
  free(tmp);
  return out->status == RS_ALIGN_OK;
}
