/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs_compare.h"

#include <math.h>
#include <string.h>

#include "rs_maths.h"

void rs_attitude_residual(const double q_est[4], const double q_ref[4], double e[3]) {
  double ri[4], eq[4], r[3], yaw;
  rs_q_conj(ri, q_ref);
  rs_q_mul(eq, q_est, ri);
  rs_q_to_rotvec(r, eq);
  rs_q_to_euler(NULL, NULL, &yaw, q_ref);
  /* into the heading frame: forward, right, down */
  double c = cos(yaw), s = sin(yaw);
  e[0] = c * r[0] + s * r[1];
  e[1] = -s * r[0] + c * r[1];
  e[2] = r[2];
}

void rs_attitude_error_split(const double q_est[4], const double q_ref[4], double *total,
                             double *heading, double *inclination) {
  double ri[4], e[4];
  rs_q_conj(ri, q_ref);
  rs_q_mul(e, q_est, ri);
  rs_q_normalize(e);
  double w = fabs(e[0]);
  if (w > 1)
    w = 1;
  if (total)
    *total = 2.0 * acos(w);
  if (heading)
    *heading = 2.0 * atan(fabs(e[3] / e[0]));
  if (inclination) {
    double c = sqrt(e[0] * e[0] + e[3] * e[3]);
    *inclination = 2.0 * acos(c > 1 ? 1 : c);
  }
}

void rs_residual_reset(rs_residual *r) { memset(r, 0, sizeof *r); }

void rs_residual_add(rs_residual *r, double t, const double q_est[4], const double q_ref[4],
                     bool heading_valid) {
  if (!rs_q_finite(q_est) || !rs_q_finite(q_ref) || !isfinite(t))
    return;
  double e[3];
  rs_attitude_residual(q_est, q_ref, e);
  if (!r->t0_set) {
    r->t0 = t;
    r->t0_set = true;
  }
  double tt = t - r->t0;
  for (int k = 0; k < 3; k++) {
    if (k == 2 && !heading_valid)
      continue;
    /* Unwrapped for the drift fit: each residual is taken in the turn
     * nearest a smoothed copy (1 s), so a residual passing through
     * +-180 deg keeps counting while the noise of a rough reference (the
     * measured attitude) cannot fake a wrap. */
    double u = e[k];
    if (r->have_prev[k]) {
      u = r->smooth[k] + rs_wrap_pi(e[k] - r->smooth[k]);
      double a = 1.0 - exp(-fmax(t - r->t_prev, 0.0) / 1.0);
      r->smooth[k] += a * (u - r->smooth[k]);
    } else {
      r->smooth[k] = u;
    }
    r->have_prev[k] = true;
    r->n[k]++;
    r->sum2[k] += e[k] * e[k];
    if (fabs(e[k]) > r->max[k])
      r->max[k] = fabs(e[k]);
    r->st[k] += tt;
    r->stt[k] += tt * tt;
    r->sy[k] += u;
    r->sty[k] += tt * u;
  }
  r->t_prev = t;
  double tot, head, inc;
  rs_attitude_error_split(q_est, q_ref, &tot, &head, &inc);
  r->n_total++;
  r->tot2 += tot * tot;
  r->head2 += head * head;
  r->inc2 += inc * inc;
  if (tot > r->totmax)
    r->totmax = tot;
}

void rs_residual_summary_get(const rs_residual *r, rs_residual_summary *s) {
  memset(s, 0, sizeof *s);
  const double deg = 1.0 / RS_DEG;
  for (int k = 0; k < 3; k++) {
    s->n[k] = r->n[k];
    if (!r->n[k]) {
      s->rms_deg[k] = s->max_deg[k] = s->drift_deg_min[k] = NAN;
      continue;
    }
    double n = (double)r->n[k];
    s->rms_deg[k] = sqrt(r->sum2[k] / n) * deg;
    s->max_deg[k] = r->max[k] * deg;
    double den = n * r->stt[k] - r->st[k] * r->st[k];
    s->drift_deg_min[k] = den > 0 ? (n * r->sty[k] - r->st[k] * r->sy[k]) / den * deg * 60.0 : 0.0;
  }
  s->n_total = r->n_total;
  if (r->n_total) {
    double n = (double)r->n_total;
    s->total_rms_deg = sqrt(r->tot2 / n) * deg;
    s->total_max_deg = r->totmax * deg;
    s->heading_rms_deg = sqrt(r->head2 / n) * deg;
    s->inclination_rms_deg = sqrt(r->inc2 / n) * deg;
  } else {
    s->total_rms_deg = s->total_max_deg = s->heading_rms_deg = s->inclination_rms_deg = NAN;
  }
}

static const double ned_enu[4] = {0.0, 0.70710678118654752, 0.70710678118654752, 0.0};

void rs_q_ned_to_enu(double out[4], const double q_ned[4]) { rs_q_mul(out, ned_enu, q_ned); }

void rs_q_enu_to_ned(double out[4], const double q_enu[4]) {
  /* the frame change is a half turn, its own inverse up to sign */
  double c[4];
  rs_q_conj(c, ned_enu);
  rs_q_mul(out, c, q_enu);
}

bool rs_measured_attitude(const rs_est_sample *s, const double heading_from[4], double q[4],
                          bool *heading_valid) {
  if (!s->has_accel || !rs_v3_finite(s->accel))
    return false;
  bool mag = s->has_mag && rs_v3_finite(s->mag) && rs_v3_norm(s->mag) > 0;
  if (!rs_accmag_quat(q, s->accel, mag ? s->mag : NULL))
    return false;
  if (!mag) {
    double r, p, y = 0.0;
    rs_q_to_euler(&r, &p, NULL, q);
    if (heading_from)
      rs_q_to_euler(NULL, NULL, &y, heading_from);
    rs_q_from_euler(q, r, p, y);
  }
  if (heading_valid)
    *heading_valid = mag;
  return true;
}

bool rs_series_at(const double *t, const double (*q)[4], size_t n, double at, double max_gap,
                  size_t *hint, double out[4]) {
  if (n == 0 || !(at >= t[0]) || !(at <= t[n - 1]))
    return false;
  size_t i = hint && *hint < n ? *hint : 0;
  if (t[i] > at)
    i = 0;
  /* walk forward from the hint (calls come in time order), else bisect */
  size_t steps = 0;
  while (i + 1 < n && t[i + 1] <= at && steps < 16) {
    i++;
    steps++;
  }
  if (i + 1 < n && t[i + 1] <= at) {
    size_t lo = i, hi = n - 1;
    while (hi - lo > 1) {
      size_t mid = lo + (hi - lo) / 2;
      if (t[mid] <= at)
        lo = mid;
      else
        hi = mid;
    }
    i = lo;
  }
  if (hint)
    *hint = i;
  if (!rs_q_finite(q[i]))
    return false;
  if (i + 1 >= n || t[i] == at) {
    rs_q_copy(out, q[i]);
    return true;
  }
  double gap = t[i + 1] - t[i];
  if (gap > max_gap || !rs_q_finite(q[i + 1]))
    return false;
  rs_q_slerp(out, q[i], q[i + 1], (at - t[i]) / gap);
  return true;
}
