/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The offline estimator: the robust filter over a whole recording, as a
 * replay can afford and live use cannot.
 *
 * 1. Forward once to learn the gyro bias from all of the recording.
 * 2. Backward in time (the samples in reverse, rates negated), starting
 *    from that bias: its estimate at each sample has seen everything after.
 * 3. Forward again, starting from the bias the backward pass ended with
 *    (the bias at the start, learned from all the rest).
 * 4. Each sample's attitude is a weighted mean of the two directions'
 *    (along the shorter arc). A causal filter lags behind the truth where
 *    it averages; run backward it leads by as much, so their mean cancels
 *    the lag of the averaging and of the heading loop. The weights follow
 *    each direction's heading uncertainty, which grows with the time since
 *    the field last corrected it: through a magnetic disturbance the
 *    forward pass carries the heading from before it, the backward pass
 *    from after it, and the mean moves from one to the other as a drift
 *    would.
 *
 * Reversal: a rate sample is the body's rate over the interval before its
 * time (rs_est_robust.c), so backward the interval before a sample is the
 * one the next forward sample describes: each reversed sample carries the
 * next rate sample's rate (or block) negated, with that block's mean
 * specific force when the rate came as a block, and its own field.
 */
#include <stdlib.h>
#include <string.h>

#include "rs_estimator.h"
#include "rs_maths.h"

static bool has_rate(const rs_est_sample *s) {
  return (s->has_gyro && rs_v3_finite(s->gyro)) ||
         (s->has_dangle && rs_v3_finite(s->dangle) && s->dangle_dt > 0);
}

/* s reversed in time into r (same count): r[j] is s[n-1-j] at time -t */
static void reverse(const rs_est_sample *s, size_t n, rs_est_sample *r) {
  const rs_est_sample *next = NULL; /* the next forward sample with a rate */
  for (size_t k = n; k-- > 0;) {
    const rs_est_sample *f = &s[k];
    rs_est_sample *o = &r[n - 1 - k];
    memset(o, 0, sizeof *o);
    o->t = -f->t;
    o->has_mag = f->has_mag;
    rs_v3_copy(o->mag, f->mag);
    o->has_accel = f->has_accel;
    rs_v3_copy(o->accel, f->accel);
    if (has_rate(f) && next) {
      if (next->has_dangle && next->dangle_dt > 0) {
        o->has_dangle = true;
        rs_v3_scale(o->dangle, next->dangle, -1.0);
        o->dangle_dt = next->dangle_dt;
        o->has_accel = next->has_accel;
        rs_v3_copy(o->accel, next->accel);
      } else {
        o->has_gyro = true;
        rs_v3_scale(o->gyro, next->gyro, -1.0);
      }
    } else if (has_rate(f)) {
      /* the last rate sample: nothing after it, only its own rate held */
      if (f->has_gyro) {
        o->has_gyro = true;
        rs_v3_scale(o->gyro, f->gyro, -1.0);
      } else {
        o->has_dangle = true;
        rs_v3_scale(o->dangle, f->dangle, -1.0);
        o->dangle_dt = f->dangle_dt;
      }
    }
    if (has_rate(f))
      next = f;
  }
}

typedef struct {
  rs_est_progress_fn fn;
  void *user;
  int pass; /* 0, 1, 2 of three */
} progress;

/* One causal pass; q[i], ok[i] and the heading's uncertainty per sample, or only
 * the end state. False when stopped. */
static bool pass(const rs_est_sample *s, size_t n, const rs_est_params *p, const double *bias,
                 const double *P, double (*q)[4], bool *ok, double *sigma, rs_est *e,
                 progress *pr) {
  rs_est_init(e, RS_EST_ROBUST, p);
  if (bias)
    rs_est_robust_seed_bias(&e->u.r, bias, P);
  for (size_t i = 0; i < n; i++) {
    if (pr->fn && (i & 0xffff) == 0 &&
        !pr->fn(pr->user, ((double)pr->pass + (double)i / (double)n) / 3.0))
      return false;
    rs_est_update(e, &s[i]);
    if (q) {
      bool started = rs_est_quat(e, q[i]);
      ok[i] = started;
      sigma[i] = e->u.r.heading_sigma;
    }
  }
  pr->pass++;
  return true;
}

bool rs_est_offline(const rs_est_sample *s, size_t n, const rs_est_params *p, double (*q)[4],
                    bool *started) {
  return rs_est_offline_progress(s, n, p, q, started, NULL, NULL);
}

bool rs_est_offline_progress(const rs_est_sample *s, size_t n, const rs_est_params *p,
                             double (*q)[4], bool *started, rs_est_progress_fn fn, void *user) {
  progress pr = {fn, user, 0};
  rs_est_sample *rev = malloc((n ? n : 1) * sizeof *rev);
  double(*qb)[4] = malloc((n ? n : 1) * sizeof *qb);
  bool *okf = malloc((n ? n : 1) * sizeof *okf);
  bool *okb = malloc((n ? n : 1) * sizeof *okb);
  double *sigf = malloc((n ? n : 1) * sizeof *sigf);
  double *sigb = malloc((n ? n : 1) * sizeof *sigb);
  if (!rev || !qb || !okf || !okb || !sigf || !sigb) {
    free(sigf);
    free(sigb);
    free(rev);
    free(qb);
    free(okf);
    free(okb);
    return false;
  }
  rs_est_params pp;
  if (p)
    pp = *p;
  else
    rs_est_params_default(&pp);
  rs_est e;
  reverse(s, n, rev);
  bool going = pass(s, n, &pp, NULL, NULL, NULL, NULL, NULL, &e, &pr);
  /* reversed, the gyro reads the negated rate plus the negated bias */
  double bias[3], P[9];
  rs_v3_scale(bias, e.u.r.bias, -1.0);
  memcpy(P, e.u.r.P, sizeof P);
  going = going && pass(rev, n, &pp, bias, P, qb, okb, sigb, &e, &pr);
  rs_v3_scale(bias, e.u.r.bias, -1.0);
  memcpy(P, e.u.r.P, sizeof P);
  going = going && pass(s, n, &pp, bias, P, q, okf, sigf, &e, &pr);
  for (size_t i = 0; going && i < n; i++) {
    const double *b = qb[n - 1 - i];
    bool fb = okb[n - 1 - i];
    if (okf[i] && fb) {
      /* weighed by each direction's heading uncertainty */
      double sf = sigf[i], sb = sigb[n - 1 - i];
      double m[4];
      rs_q_slerp(m, q[i], b, sf * sf / (sf * sf + sb * sb));
      rs_q_copy(q[i], m);
    } else if (fb) {
      rs_q_copy(q[i], b);
    }
    if (q[i][0] < 0)
      for (int k = 0; k < 4; k++)
        q[i][k] = -q[i][k];
    if (started)
      started[i] = okf[i] || fb;
  }
  free(rev);
  free(qb);
  free(okf);
  free(okb);
  free(sigf);
  free(sigb);
  return going;
}
