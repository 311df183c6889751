/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs_model_run.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "rs_json.h"
#include "rs_maths.h"

void rs_model_run_opts_default(rs_model_run_opts *o) {
  memset(o, 0, sizeof *o);
  rs_est_params_default(&o->params);
  o->truth_max_gap = 0.1;
}

void rs_model_result_free(rs_model_result *res) {
  free(res->q);
  memset(res, 0, sizeof *res);
}

/* The truth at t, and whether it is scored (BROAD: movement == 1 on both
 * samples around t). */
static bool truth_at(const rs_model_truth *tr, double t, double gap, size_t *hint, double q[4]) {
  if (!rs_series_at(tr->t, (const double(*)[4])tr->q, tr->n, t, gap, hint, q))
    return false;
  if (tr->mask) {
    size_t i = *hint;
    if (tr->mask[i] != 1.0 || (i + 1 < tr->n && tr->t[i] != t && tr->mask[i + 1] != 1.0))
      return false;
  }
  return true;
}

bool rs_model_run(const rs_model_input *in, const rs_model_truth *truth, rs_est_kind kind,
                  const rs_model_run_opts *o, bool keep_q, rs_model_result *res) {
  memset(res, 0, sizeof *res);
  res->kind = kind;
  res->n = in->n;
  if (keep_q) {
    res->q = malloc(in->n * sizeof *res->q);
    if (!res->q)
      return false;
  }
  /* the offline estimator sees the whole recording first */
  double(*qoff)[4] = NULL;
  bool *qok = NULL;
  if (kind == RS_EST_OFFLINE) {
    qoff = malloc((in->n ? in->n : 1) * sizeof *qoff);
    qok = malloc((in->n ? in->n : 1) * sizeof *qok);
    if (!qoff || !qok ||
        !rs_est_offline_progress(in->s, in->n, &o->params, qoff, qok, o->progress,
                                 o->progress_user)) {
      res->cancelled = qoff && qok;
      free(qoff);
      free(qok);
      free(res->q);
      res->q = NULL;
      return false;
    }
  }
  rs_est e;
  rs_est_init(&e, kind, &o->params);
  rs_residual meas, tru;
  rs_residual_reset(&meas);
  rs_residual_reset(&tru);
  double decl[4];
  const double up[3] = {0, 0, 1};
  rs_q_from_axis_angle(decl, up, o->declination);
  size_t hint = 0;
  double t0 = in->n ? in->s[0].t : 0;
  double held[3] = {0, 0, 0}, t_held = 0;
  bool fresh = false; /* a field sample has come on its own */
  for (size_t i = 0; i < in->n; i++) {
    const rs_est_sample *s = &in->s[i];
    double q[4], qm[4];
    if (o->progress && !qoff && (i & 0xffff) == 0 &&
        !o->progress(o->progress_user, (double)i / (double)in->n)) {
      res->cancelled = true;
      free(res->q);
      res->q = NULL;
      return false;
    }
    bool started;
    if (qoff) {
      rs_q_copy(q, qoff[i]);
      started = qok[i];
    } else {
      rs_est_update(&e, s);
      started = rs_est_quat(&e, q);
    }
    if (keep_q)
      rs_q_copy(res->q[i], q);
    /* the measured attitude: a field that came on its own counts with the
     * next accelerometer sample (the held field, as accmag shows it) */
    if (s->has_mag && !s->has_accel) {
      rs_v3_copy(held, s->mag);
      t_held = s->t;
      fresh = true;
    }
    if (!started || s->t - t0 < o->skip || !(s->has_accel || s->has_gyro || s->has_dangle))
      continue; /* a field sample on its own is scored with the next sample set */
    rs_est_sample sm = *s;
    if (!sm.has_mag && sm.has_accel && fresh && fabs(sm.t - t_held) <= RS_EST_MAG_HOLD) {
      sm.has_mag = true;
      rs_v3_copy(sm.mag, held);
    }
    bool heading;
    if (rs_measured_attitude(&sm, q, qm, &heading))
      rs_residual_add(&meas, s->t, q, qm, heading);
    if (truth) {
      double qt[4], qe[4];
      if (truth_at(truth, s->t + o->truth_shift, o->truth_max_gap, &hint, qt)) {
        rs_q_mul(qe, decl, q);
        rs_residual_add(&tru, s->t, qe, qt, true);
      }
    }
  }
  rs_residual_summary_get(&meas, &res->vs_measured);
  res->has_truth = truth != NULL;
  if (truth)
    rs_residual_summary_get(&tru, &res->vs_truth);
  if (qoff) {
    /* the forward pass's restarts and bias stand for the estimator's */
    for (size_t i = 0; i < in->n; i++)
      rs_est_update(&e, &in->s[i]);
  }
  free(qoff);
  free(qok);
  res->restarts = e.restarts;
  rs_est_bias(&e, res->bias);
  return true;
}

static void summary(rs_json_writer *w, const rs_residual_summary *s) {
  static const char *const axis[3] = {"roll", "pitch", "yaw"};
  rs_json_begin_object(w);
  rs_json_key(w, "samples");
  rs_json_write_int(w, (int64_t)s->n_total);
  for (int k = 0; k < 3; k++) {
    rs_json_key(w, axis[k]);
    rs_json_begin_object(w);
    rs_json_key(w, "samples");
    rs_json_write_int(w, (int64_t)s->n[k]);
    rs_json_key(w, "rms_deg");
    rs_json_write_number(w, s->rms_deg[k]);
    rs_json_key(w, "max_deg");
    rs_json_write_number(w, s->max_deg[k]);
    rs_json_key(w, "drift_deg_per_min");
    rs_json_write_number(w, s->drift_deg_min[k]);
    rs_json_end_object(w);
  }
  rs_json_key(w, "total_rms_deg");
  rs_json_write_number(w, s->total_rms_deg);
  rs_json_key(w, "total_max_deg");
  rs_json_write_number(w, s->total_max_deg);
  rs_json_key(w, "heading_rms_deg");
  rs_json_write_number(w, s->heading_rms_deg);
  rs_json_key(w, "inclination_rms_deg");
  rs_json_write_number(w, s->inclination_rms_deg);
  rs_json_end_object(w);
}

bool rs_model_report_json(rs_strbuf *out, const char *input_name, const rs_model_input *in,
                          const rs_model_result *res, size_t n) {
  rs_json_writer w;
  rs_json_writer_init(&w, out, true);
  rs_json_begin_object(&w);
  if (input_name) {
    rs_json_key(&w, "input");
    rs_json_write_string(&w, input_name);
  }
  rs_json_key(&w, "samples");
  rs_json_write_int(&w, (int64_t)in->n);
  rs_json_key(&w, "magnetometer_samples");
  rs_json_write_int(&w, (int64_t)in->n_mag);
  if (in->n) {
    rs_json_key(&w, "duration_s");
    rs_json_write_number(&w, in->s[in->n - 1].t - in->s[0].t);
  }
  rs_json_key(&w, "filters");
  rs_json_begin_array(&w);
  for (size_t i = 0; i < n; i++) {
    rs_json_begin_object(&w);
    rs_json_key(&w, "filter");
    rs_json_write_string(&w, rs_est_name(res[i].kind));
    rs_json_key(&w, "vs_measured");
    summary(&w, &res[i].vs_measured);
    if (res[i].has_truth) {
      rs_json_key(&w, "vs_truth");
      summary(&w, &res[i].vs_truth);
    }
    rs_json_key(&w, "gyro_bias_deg_s");
    double b[3];
    rs_v3_scale(b, res[i].bias, 1.0 / RS_DEG);
    rs_json_write_numbers(&w, b, 3);
    rs_json_key(&w, "restarts");
    rs_json_write_int(&w, (int64_t)res[i].restarts);
    rs_json_end_object(&w);
  }
  rs_json_end_array(&w);
  rs_json_end_object(&w);
  return rs_json_writer_finish(&w);
}

/* ---- time alignment ------------------------------------------------------ */

/* Body rates implied by the truth, at the midpoints of its samples. */
typedef struct {
  double *t;
  double (*w)[3];
  size_t n;
} rate_series;

static bool truth_rates(const rs_model_truth *tr, rate_series *rs) {
  rs->t = malloc(tr->n * sizeof *rs->t);
  rs->w = malloc(tr->n * sizeof *rs->w);
  rs->n = 0;
  if (!rs->t || !rs->w)
    return false;
  for (size_t i = 0; i + 1 < tr->n; i++) {
    double dt = tr->t[i + 1] - tr->t[i];
    if (!(dt > 0) || dt > 0.2 || !rs_q_finite(tr->q[i]) || !rs_q_finite(tr->q[i + 1]))
      continue;
    double qi[4], d[4], r[3];
    rs_q_conj(qi, tr->q[i]);
    rs_q_mul(d, qi, tr->q[i + 1]);
    rs_q_to_rotvec(r, d);
    rs->t[rs->n] = 0.5 * (tr->t[i] + tr->t[i + 1]);
    rs_v3_scale(rs->w[rs->n], r, 1.0 / dt);
    rs->n++;
  }
  return true;
}

/* Mean squared rate difference for one shift; also the count used. */
static double align_cost(const double *ts, const double (*ws)[3], size_t ns, const rate_series *rs,
                         double shift, size_t *used) {
  double sum = 0;
  size_t n = 0, j = 0;
  for (size_t i = 0; i < ns; i++) {
    double t = ts[i] + shift;
    while (j + 1 < rs->n && rs->t[j + 1] <= t)
      j++;
    if (j + 1 >= rs->n || rs->t[j] > t)
      continue;
    double u = (t - rs->t[j]) / (rs->t[j + 1] - rs->t[j]);
    double e2 = 0;
    for (int k = 0; k < 3; k++) {
      double w = rs->w[j][k] + u * (rs->w[j + 1][k] - rs->w[j][k]);
      double d = ws[i][k] - w;
      e2 += d * d;
    }
    sum += e2;
    n++;
  }
  *used = n;
  return n ? sum / (double)n : INFINITY;
}

bool rs_model_truth_align(const rs_model_input *in, const rs_model_truth *truth, double max_shift,
                          double *shift) {
  *shift = 0;
  rate_series rs;
  bool ok = false;
  double *ts = malloc(in->n * sizeof *ts);
  double(*ws)[3] = malloc(in->n * sizeof *ws);
  if (!truth_rates(truth, &rs) || !ts || !ws)
    goto out;
  /* the gyro, as mean rates over each sample set's interval, at its middle */
  size_t ns = 0;
  for (size_t i = 0; i < in->n; i++) {
    const rs_est_sample *s = &in->s[i];
    if (s->has_dangle && s->dangle_dt > 0) {
      ts[ns] = s->t - 0.5 * s->dangle_dt;
      rs_v3_scale(ws[ns], s->dangle, 1.0 / s->dangle_dt);
      ns++;
    } else if (s->has_gyro) {
      ts[ns] = s->t;
      rs_v3_copy(ws[ns], s->gyro);
      ns++;
    }
  }
  if (ns < 50 || rs.n < 50)
    goto out;
  /* the gyro's own variance: alignment needs rotation to see */
  double mean[3] = {0, 0, 0}, var = 0;
  for (size_t i = 0; i < ns; i++)
    rs_v3_add(mean, mean, ws[i]);
  rs_v3_scale(mean, mean, 1.0 / (double)ns);
  for (size_t i = 0; i < ns; i++) {
    double d[3];
    rs_v3_sub(d, ws[i], mean);
    var += rs_v3_dot(d, d);
  }
  var /= (double)ns;
  double best = INFINITY, best_shift = 0;
  size_t used;
  for (double sh = -max_shift; sh <= max_shift + 1e-9; sh += 0.01) {
    double c = align_cost(ts, (const double(*)[3])ws, ns, &rs, sh, &used);
    if (used >= ns / 4 && c < best) {
      best = c;
      best_shift = sh;
    }
  }
  if (!isfinite(best))
    goto out;
  double fine = best_shift;
  for (double sh = best_shift - 0.01; sh <= best_shift + 0.01 + 1e-12; sh += 0.001) {
    double c = align_cost(ts, (const double(*)[3])ws, ns, &rs, sh, &used);
    if (used >= ns / 4 && c <= best) {
      best = c;
      fine = sh;
    }
  }
  /* a match must explain most of the rotation */
  ok = var > 1e-4 && best < 0.25 * var;
  *shift = fine;
out:
  free(ts);
  free(ws);
  free(rs.t);
  free(rs.w);
  return ok;
}
