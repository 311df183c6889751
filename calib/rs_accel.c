/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Accelerometer six-position calibration (rs_accel.h has the contract). */
#include "rs_accel.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "rs_maths.h"

#define STD_GRAVITY 9.80665

static const char *const FACE_NAME[RS_FACE_COUNT] = {
    "nose down", "nose up", "right side down", "left side down", "level (top up)", "upside down"};
static const char *const FACE_HOW[RS_FACE_COUNT] = {
    "stand the rig on its nose (front pointing down) and keep it still",
    "stand the rig on its tail (front pointing up) and keep it still",
    "lay the rig on its right side and keep it still",
    "lay the rig on its left side and keep it still",
    "set the rig down level, top up, and keep it still",
    "set the rig down upside down and keep it still"};

const char *rs_face_name(rs_face f) { return f < RS_FACE_COUNT ? FACE_NAME[f] : "none"; }
const char *rs_face_instruction(rs_face f) { return f < RS_FACE_COUNT ? FACE_HOW[f] : ""; }

void rs_accel6_config_default(rs_accel6_config *c) {
  memset(c, 0, sizeof *c);
  c->unit = "m/s2";
  c->samples_per_face = 100;
  c->window = 20;
  c->face_tolerance_deg = 25;
  c->gyro_tolerance = 0.02;
}

void rs_accel6_init(rs_accel6 *c, const rs_accel6_config *cfg) {
  memset(c, 0, sizeof *c);
  if (cfg)
    c->cfg = *cfg;
  else
    rs_accel6_config_default(&c->cfg);
  rs_accel6_config d;
  rs_accel6_config_default(&d);
  if (!c->cfg.samples_per_face)
    c->cfg.samples_per_face = d.samples_per_face;
  if (!c->cfg.window)
    c->cfg.window = d.window;
  if (!(c->cfg.face_tolerance_deg > 0))
    c->cfg.face_tolerance_deg = d.face_tolerance_deg;
  if (!(c->cfg.gyro_tolerance > 0))
    c->cfg.gyro_tolerance = d.gyro_tolerance;
  c->g = c->cfg.gravity > 0                           ? c->cfg.gravity
         : (c->cfg.unit && !strcmp(c->cfg.unit, "g")) ? 1.0
                                                      : STD_GRAVITY;
  c->tol = c->cfg.still_tolerance > 0 ? c->cfg.still_tolerance : 0.015 * c->g;
  rs_still_init(&c->acc, c->cfg.window);
  rs_still_init(&c->gyr, c->cfg.window);
}

static int detect_face(const double f[3], double tol_deg) {
  double n = rs_v3_norm(f);
  if (!(n > 0))
    return -1;
  int axis = 0;
  for (int a = 1; a < 3; a++)
    if (fabs(f[a]) > fabs(f[axis]))
      axis = a;
  if (fabs(f[axis]) / n < cos(tol_deg * RS_DEG))
    return -1;
  return 2 * axis + (f[axis] > 0 ? 1 : 0);
}

double rs_accel6_progress(const rs_accel6 *c, rs_face f) {
  if (f >= RS_FACE_COUNT)
    return 0;
  double p = (double)c->count[f] / (double)c->cfg.samples_per_face;
  return p > 1 ? 1 : p;
}

rs_accel6_status rs_accel6_add(rs_accel6 *c, const double f[3], const double w[3]) {
  rs_accel6_status st = {-1, false, false, 0, false};
  if (isfinite(f[0]) && isfinite(f[1]) && isfinite(f[2])) {
    rs_still_add(&c->acc, f);
    if (w && isfinite(w[0]) && isfinite(w[1]) && isfinite(w[2])) {
      rs_still_add(&c->gyr, w);
      c->have_gyro = true;
    }
    st.face = detect_face(f, c->cfg.face_tolerance_deg);
    st.still = rs_still_is_still(&c->acc, c->tol) &&
               (!c->have_gyro || rs_still_is_still(&c->gyr, c->cfg.gyro_tolerance));
    if (st.still && st.face >= 0 && c->count[st.face] < c->cfg.samples_per_face) {
      for (int a = 0; a < 3; a++) {
        c->sum[st.face][a] += f[a];
        c->sumsq[st.face][a] += f[a] * f[a];
      }
      c->count[st.face]++;
      st.counted = true;
    }
    if (st.face >= 0)
      st.progress = rs_accel6_progress(c, (rs_face)st.face);
  }
  st.complete = true;
  for (int k = 0; k < RS_FACE_COUNT; k++)
    st.complete &= c->count[k] >= c->cfg.samples_per_face;
  return st;
}

/* Gauss-Newton on |diag(s)(mu_k − o)| − g over n positions from the start
 * in o, s. */
static bool solve_from(const double (*mu)[3], size_t n, double g, double o[3], double s[3]) {
  for (int it = 0; it < 50; it++) {
    double h[36] = {0}, grad[6] = {0}, step[6];
    for (size_t k = 0; k < n; k++) {
      double d[3], wv[3];
      for (int a = 0; a < 3; a++) {
        d[a] = mu[k][a] - o[a];
        wv[a] = s[a] * d[a];
      }
      double nn = rs_v3_norm(wv);
      if (!(nn > 0))
        return false;
      double r = nn - g, j[6];
      for (int a = 0; a < 3; a++) {
        j[a] = -s[a] * wv[a] / nn;
        j[3 + a] = d[a] * wv[a] / nn;
      }
      for (int p = 0; p < 6; p++) {
        grad[p] -= j[p] * r;
        for (int q = 0; q < 6; q++)
          h[p * 6 + q] += j[p] * j[q];
      }
    }
    if (!rs_la_cholesky_solve(step, h, grad, 6))
      return false;
    double size = 0;
    for (int a = 0; a < 3; a++) {
      o[a] += step[a];
      s[a] += step[3 + a];
      size += fabs(step[a]) / g + fabs(step[3 + a]);
    }
    if (size < 1e-14)
      break;
  }
  return isfinite(o[0] + o[1] + o[2] + s[0] + s[1] + s[2]) && s[0] > 0 && s[1] > 0 && s[2] > 0;
}

bool rs_accel6_solve(const double mu[RS_FACE_COUNT][3], double g, double o[3], double s[3]) {
  /* start: per axis, the faces with that axis down (−g) and up (+g) */
  for (int a = 0; a < 3; a++) {
    double lo = mu[2 * a][a], hi = mu[2 * a + 1][a];
    if (!(hi - lo > 0))
      return false;
    o[a] = 0.5 * (hi + lo);
    s[a] = 2 * g / (hi - lo);
  }
  return solve_from(mu, RS_FACE_COUNT, g, o, s);
}

bool rs_accel_solve_poses(const double (*f)[3], size_t n, double g, double o[3], double s[3]) {
  if (n < 6)
    return false;
  /* start: each axis's extremes are about ±g */
  for (int a = 0; a < 3; a++) {
    double lo = INFINITY, hi = -INFINITY;
    for (size_t k = 0; k < n; k++) {
      lo = fmin(lo, f[k][a]);
      hi = fmax(hi, f[k][a]);
    }
    if (!(hi - lo > g))
      return false; /* the axis never turned up and down */
    o[a] = 0.5 * (hi + lo);
    s[a] = 2 * g / (hi - lo);
  }
  return solve_from(f, n, g, o, s);
}

bool rs_accel6_fit(const rs_accel6 *c, rs_calib *out) {
  rs_calib_init(out, RS_CALIB_ACCEL);
  snprintf(out->method, sizeof out->method, "six-face");
  snprintf(out->unit, sizeof out->unit, "%s", c->cfg.unit ? c->cfg.unit : "");
  out->reference = c->g;
  rs_calib_text *why = &out->reasons;
  char missing[200] = "";
  size_t o = 0, nmissing = 0;
  for (int k = 0; k < RS_FACE_COUNT; k++) {
    if (c->count[k] >= c->cfg.samples_per_face)
      continue;
    int w = snprintf(missing + o, sizeof missing - o, "%s%s (%.0f %%)", o ? ", " : "", FACE_NAME[k],
                     100 * rs_accel6_progress(c, (rs_face)k));
    if (w > 0 && (size_t)w < sizeof missing - o)
      o += (size_t)w;
    nmissing++;
  }
  if (nmissing) {
    rs_calib_text_add(why,
                      "%zu of the six faces are missing or incomplete: %s; hold the rig "
                      "still on each of them in turn (on a table, not by hand)",
                      nmissing, missing);
    return false;
  }
  double mu[RS_FACE_COUNT][3], noise[3] = {0, 0, 0};
  size_t total = 0;
  for (int k = 0; k < RS_FACE_COUNT; k++) {
    double n = (double)c->count[k];
    total += c->count[k];
    for (int a = 0; a < 3; a++) {
      mu[k][a] = c->sum[k][a] / n;
      double var = fmax(0, c->sumsq[k][a] / n - mu[k][a] * mu[k][a]);
      noise[a] += var / RS_FACE_COUNT;
      if (sqrt(var) > c->tol)
        rs_calib_text_add(why,
                          "the rig moved while on the face \"%s\" (spread %.3g, at most "
                          "%.3g): %s",
                          FACE_NAME[k], sqrt(var), c->tol, FACE_HOW[k]);
    }
  }
  double off[3], sc[3];
  if (!rs_accel6_solve((const double(*)[3])mu, c->g, off, sc)) {
    rs_calib_text_add(why,
                      "the six faces do not determine an offset and scale (two faces read "
                      "alike?): %s, and so on for each face",
                      FACE_HOW[RS_FACE_LEVEL]);
    return false;
  }
  for (int a = 0; a < 3; a++) {
    out->offset[a] = off[a];
    out->matrix[a][a] = sc[a];
    out->noise_rms[a] = sqrt(noise[a]);
  }
  out->samples = total;
  out->residual_rms_pct = 0;
  double r2 = 0;
  for (int k = 0; k < RS_FACE_COUNT; k++) {
    double cal[3];
    rs_calib_apply(out, mu[k], cal);
    double r = rs_v3_norm(cal) / c->g - 1;
    r2 += r * r;
  }
  out->residual_rms_pct = 100 * sqrt(r2 / RS_FACE_COUNT);
  static const char AX[3] = {'x', 'y', 'z'};
  for (int a = 0; a < 3; a++) {
    if (fabs(sc[a] - 1) > 0.10)
      rs_calib_text_add(why,
                        "the %c axis reads %.0f %% %s than it should: check the unit of "
                        "the readings (g or m/s\xC2\xB2) and the sensor's range setting",
                        AX[a], 100 * fabs(1 / sc[a] - 1), sc[a] < 1 ? "more" : "less");
    if (fabs(off[a]) > 0.15 * c->g)
      rs_calib_text_add(why,
                        "the %c axis is offset by %.2f g, far beyond an MPU6050's (at most "
                        "about 0.08 g): check that the rig was still and flat on each face",
                        AX[a], off[a] / c->g);
  }
  out->accepted = why->n == 0;
  return out->accepted;
}
