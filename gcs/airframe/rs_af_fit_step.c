/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Motor time constant from throttle steps: each step's speed transient is
 * fitted by nonlinear least squares to a first-order response after a dead
 * time,
 *   ϖ(t) = ϖ0                                   for t < t_s + d
 *   ϖ(t) = ϖ0 + (ϖ1 - ϖ0)(1 - exp(-(t - t_s - d)/T_m))   after,
 * where t_s is the first sample logged at the new throttle. The dead time d
 * may be slightly negative (down to one sample interval): the command
 * changed somewhere between two log rows. The steps' T_m are combined by
 * inverse-variance weighting, with the standard error widened when the
 * steps disagree by more than their own errors.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rs_maths.h"
#include "rs_af_private.h"

#define PRE_WINDOW_S 0.5  /* level before the step used as its baseline */
#define POST_WINDOW_S 3.0 /* transient and settled speed after the step */

typedef struct {
  const double *t;
  double t_step;
} step_ctx;

/* p = ϖ0, ϖ1, T_m, d */
static void step_model(void *vctx, const double *p, size_t i, double *f, double *g) {
  const step_ctx *c = vctx;
  double u = c->t[i] - c->t_step - p[3];
  if (u <= 0.0) {
    *f = p[0];
    g[0] = 1.0;
    g[1] = g[2] = g[3] = 0.0;
    return;
  }
  double e = exp(-u / p[2]), dw = p[1] - p[0];
  *f = p[0] + dw * (1.0 - e);
  g[0] = e;
  g[1] = 1.0 - e;
  g[2] = -dw * e * u / (p[2] * p[2]);
  g[3] = -dw * e / p[2];
}

static double mean_of(const double *v, size_t a, size_t b) {
  double s = 0.0;
  for (size_t i = a; i < b; i++)
    s += v[i];
  return b > a ? s / (double)(b - a) : NAN;
}

/* First time (linearly interpolated) at which the response reaches frac
 * of the change, searching [a, b). */
static double crossing(const double *t, const double *w, size_t a, size_t b, double w0, double dw,
                       double frac) {
  double prev = 0.0;
  for (size_t i = a; i < b; i++) {
    double r = (w[i] - w0) / dw;
    if (r >= frac) {
      if (i == a)
        return t[i];
      double s = (frac - prev) / (r - prev);
      return t[i - 1] + s * (t[i] - t[i - 1]);
    }
    prev = r;
  }
  return NAN;
}

typedef struct {
  char reason[240]; /* why the last step was not used */
  size_t skipped;
} step_notes;

/* Fit the step into run j (from run j-1). Returns true with *sub filled. */
static bool fit_one(const rs_af_motor_log *log, const rs_af_level *lv, size_t j, double spin,
                    double wmax, bool fit_delay, rs_af_fit *sub, step_notes *notes) {
  const double *t = log->t, *w = log->omega;
  double ts = t[lv[j].begin];
  size_t pa = lv[j - 1].begin, pb = lv[j - 1].end; /* pre: [pa, pb) */
  while (pa < pb && t[pa] < ts - PRE_WINDOW_S)
    pa++;
  size_t qa = lv[j].begin, qb = lv[j].begin; /* post: [qa, qb) */
  while (qb < lv[j].end && t[qb] < ts + POST_WINDOW_S)
    qb++;
  size_t npre = pb - pa, npost = qb - qa;
  if (npre < 3 || npost < 8) {
    snprintf(notes->reason, sizeof notes->reason,
             "the step at t = %.4g s has %zu samples before and %zu after it; each side needs "
             "at least 3 and 8",
             ts, npre, npost);
    return false;
  }
  double dur = t[qb - 1] - ts;
  size_t tail = qa + (3 * npost) / 4; /* last quarter: the settled speed */
  double w0 = mean_of(w, pa, pb), w1 = mean_of(w, tail, qb);
  if (!(w0 > spin) || !(w1 > spin)) {
    snprintf(notes->reason, sizeof notes->reason,
             "the step at t = %.4g s starts or ends with the motor stopped (spin-up is not a "
             "first-order response); step between two turning speeds",
             ts);
    return false;
  }
  double var = 0.0;
  for (size_t i = pa; i < pb; i++)
    var += (w[i] - w0) * (w[i] - w0);
  double noise = sqrt(var / (double)(npre > 1 ? npre - 1 : 1));
  double dw = w1 - w0;
  if (!(fabs(dw) >= fmax(5.0 * noise, 0.01 * wmax))) {
    snprintf(notes->reason, sizeof notes->reason,
             "the speed does not follow the step at t = %.4g s (change %.3g rad/s against noise "
             "%.3g rad/s)",
             ts, dw, noise);
    return false;
  }
  /* sampling interval: median over the segment */
  size_t nseg = qb - pa;
  double *dts = malloc(nseg * sizeof *dts);
  if (!dts) {
    snprintf(notes->reason, sizeof notes->reason, "out of memory");
    return false;
  }
  for (size_t i = pa + 1; i < qb; i++)
    dts[i - pa - 1] = t[i] - t[i - 1];
  double dt = rs_af_median(dts, nseg - 1);
  free(dts);

  /* Start from the 10 % and 63 % crossings of a first-order response:
   * t_x = t_s + d + T ln(1/(1-x)). */
  double t10 = crossing(t, w, qa, qb, w0, dw, 0.1), t63 = crossing(t, w, qa, qb, w0, dw, 0.632);
  double T0 = (isfinite(t10) && isfinite(t63) && t63 > t10) ? (t63 - t10) / 0.895 : dur / 5.0;
  T0 = fmax(T0, dt / 2.0);
  double d_lo = -(ts - t[lv[j].begin - 1]), d_hi = fmin(0.5, dur / 2.0);
  double d0 = isfinite(t10) ? t10 - ts - 0.105 * T0 : 0.0;
  d0 = fmin(fmax(d0, d_lo), d_hi);

  rs_lsq_nl_options o = {0};
  for (int k = 0; k < 4; k++) {
    o.lo[k] = -HUGE_VAL;
    o.hi[k] = HUGE_VAL;
  }
  o.lo[2] = dt / 50.0;
  o.hi[2] = dur;
  o.lo[3] = d_lo;
  o.hi[3] = d_hi;
  o.fixed[3] = !fit_delay;
  double p0[4] = {w0, w1, T0, fit_delay ? d0 : 0.0};
  step_ctx ctx = {t + pa, ts};
  rs_lsq fit;
  rs_lsq_status st = rs_lsq_nonlinear(&fit, step_model, &ctx, w + pa, nseg, 4, p0, &o);
  if (st != RS_LSQ_OK) {
    snprintf(notes->reason, sizeof notes->reason, "the fit of the step at t = %.4g s failed: %s",
             ts, rs_lsq_status_phrase(st));
    return false;
  }
  double T = fit.p[2];
  if (T > dur / 3.0) {
    snprintf(notes->reason, sizeof notes->reason,
             "the step at t = %.4g s is held %.3g s, too short for the speed to settle (T_m about "
             "%.3g s); hold each level at least 5 T_m",
             ts, dur, T);
    return false;
  }
  if (T < dt / 2.0) {
    snprintf(notes->reason, sizeof notes->reason,
             "the speed settles within one sample after the step at t = %.4g s (T_m about %.3g s, "
             "samples every %.3g s): log the speed faster",
             ts, T, dt);
    return false;
  }
  double *x = malloc(nseg * sizeof *x), *y = malloc(nseg * sizeof *y);
  if (!x || !y) {
    free(x);
    free(y);
    snprintf(notes->reason, sizeof notes->reason, "out of memory");
    return false;
  }
  memcpy(x, t + pa, nseg * sizeof *x);
  memcpy(y, w + pa, nseg * sizeof *y);
  static const char *const names[5] = {"omega_0", "omega_1", "T_m", "delay", "t_step"};
  static const char *const units[5] = {"rad/s", "rad/s", "s", "s", "s"};
  memset(sub, 0, sizeof *sub);
  sub->kind = RS_AF_FIT_STEP;
  sub->curve = RS_AF_CURVE_STEP;
  sub->nparams = 5;
  for (int k = 0; k < 5; k++) {
    sub->name[k] = names[k];
    sub->unit[k] = units[k];
    sub->value[k] = k < 4 ? fit.p[k] : ts;
    sub->se[k] = k < 4 ? fit.se[k] : 0.0;
  }
  sub->r2 = fit.r2;
  sub->rms = fit.rms;
  sub->npoints = nseg;
  sub->levels = 2;
  sub->low = fmin(lv[j - 1].sigma, lv[j].sigma);
  sub->high = fmax(lv[j - 1].sigma, lv[j].sigma);
  sub->x = x;
  sub->y = y;
  sub->x_label = "t [s]";
  sub->y_label = "omega [rad/s]";
  return true;
}

/* Inverse-variance mean of parameter k over the sub-fits, widened by the
 * scatter (Birge ratio) when the steps disagree. */
static void combine(const rs_af_fit *sub, size_t n, int k, double *mean, double *se) {
  double sw = 0.0, swx = 0.0;
  for (size_t i = 0; i < n; i++) {
    double s = sub[i].se[k] > 0.0 ? sub[i].se[k] : 1e-12;
    sw += 1.0 / (s * s);
    swx += sub[i].value[k] / (s * s);
  }
  *mean = swx / sw;
  double chi2 = 0.0;
  for (size_t i = 0; i < n; i++) {
    double s = sub[i].se[k] > 0.0 ? sub[i].se[k] : 1e-12;
    chi2 += (sub[i].value[k] - *mean) * (sub[i].value[k] - *mean) / (s * s);
  }
  double birge = n > 1 ? sqrt(chi2 / (double)(n - 1)) : 1.0;
  *se = sqrt(1.0 / sw) * fmax(1.0, birge);
}

rs_af_status rs_af_fit_step(const rs_af_motor_log *log, const rs_af_motor_options *opt,
                            rs_af_fit *out, rs_error *err) {
  rs_af_resolved r;
  rs_af_resolve(opt, &r);
  rs_af_level *lv = NULL;
  size_t nlv = rs_af_levels(log, r.level_tol, &lv);
  if (nlv == 0)
    return rs_af_fail(err, RS_AF_ERR_NO_MEMORY, "out of memory");
  double wmax = rs_af_top_speed(log);
  double spin = RS_AF_SPIN_FRACTION * wmax;

  size_t candidates = 0;
  double biggest = 0.0;
  for (size_t j = 1; j < nlv; j++) {
    double d = fabs(lv[j].sigma - lv[j - 1].sigma);
    biggest = fmax(biggest, d);
    candidates += d >= r.min_step;
  }
  if (candidates == 0) {
    free(lv);
    if (nlv == 1)
      return rs_af_fail(err, RS_AF_ERR_NO_STEP,
                        "the throttle never changes (one level, %.4g): the step fit needs the "
                        "throttle held at one level, switched at once to another and held",
                        log->throttle[0]);
    return rs_af_fail(err, RS_AF_ERR_NO_STEP,
                      "no throttle step of at least %.3g (the largest change from one row to the "
                      "next is %.3g): switch the throttle at once between two levels at least "
                      "that far apart and hold each for a second or more",
                      r.min_step, biggest);
  }
  rs_af_fit *sub = calloc(candidates, sizeof *sub);
  if (!sub) {
    free(lv);
    return rs_af_fail(err, RS_AF_ERR_NO_MEMORY, "out of memory");
  }
  step_notes notes = {{0}, 0};
  size_t nsub = 0;
  for (size_t j = 1; j < nlv; j++) {
    if (fabs(lv[j].sigma - lv[j - 1].sigma) < r.min_step)
      continue;
    step_notes here = {{0}, 0};
    if (fit_one(log, lv, j, spin, wmax, opt->fit_delay, &sub[nsub], &here)) {
      nsub++;
    } else {
      if (notes.skipped++ == 0) /* keep the first reason: it is the first the user sees */
        memcpy(notes.reason, here.reason, sizeof notes.reason);
    }
  }
  free(lv);
  if (nsub == 0) {
    free(sub);
    bool silent = strstr(notes.reason, "does not follow") != NULL;
    return rs_af_fail(err, silent ? RS_AF_ERR_NO_RESPONSE : RS_AF_ERR_NO_STEP,
                      "%zu throttle step%s found, none usable; the first: %s", candidates,
                      candidates == 1 ? "" : "s", notes.reason);
  }

  out->kind = RS_AF_FIT_STEP;
  out->curve = RS_AF_CURVE_NONE;
  out->nparams = 2;
  out->name[0] = "T_m";
  out->unit[0] = "s";
  out->name[1] = "delay";
  out->unit[1] = "s";
  combine(sub, nsub, 2, &out->value[0], &out->se[0]);
  combine(sub, nsub, 3, &out->value[1], &out->se[1]);
  double ss_res = 0.0, ss_tot = 0.0;
  out->low = INFINITY;
  out->high = -INFINITY;
  for (size_t i = 0; i < nsub; i++) {
    const rs_af_fit *s = &sub[i];
    double m = mean_of(s->y, 0, s->npoints);
    for (size_t k = 0; k < s->npoints; k++) {
      double e = s->y[k] - rs_af_fit_eval(s, s->x[k]);
      ss_res += e * e;
      ss_tot += (s->y[k] - m) * (s->y[k] - m);
    }
    out->npoints += s->npoints;
    out->low = fmin(out->low, s->low);
    out->high = fmax(out->high, s->high);
  }
  out->r2 = ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : NAN;
  out->rms = sqrt(ss_res / (double)out->npoints);
  out->levels = nsub;
  if (notes.skipped)
    snprintf(out->note, sizeof out->note, "%zu of %zu steps left out; the first: %s", notes.skipped,
             candidates, notes.reason);
  out->nsub = nsub;
  out->sub = sub;
  out->x_label = "t [s]";
  out->y_label = "omega [rad/s]";
  return RS_AF_OK;
}
