/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs_model_run.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "rs_json.h"
#include "rs_quat.h"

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
  for (size_t i = 0; i < in->n; i++) {
    const rs_est_sample *s = &in->s[i];
    double q[4], qm[4];
    rs_est_update(&e, s);
    bool started = rs_est_quat(&e, q);
    if (keep_q)
      rs_q_copy(res->q[i], q);
    if (!started || s->t - t0 < o->skip)
      continue;
    bool heading;
    if (rs_measured_attitude(s, q, qm, &heading))
      rs_residual_add(&meas, s->t, q, qm, heading);
    if (truth) {
      double qt[4], qe[4];
      if (truth_at(truth, s->t, o->truth_max_gap, &hint, qt)) {
        rs_q_mul(qe, decl, q);
        rs_residual_add(&tru, s->t, qe, qt, true);
      }
    }
  }
  rs_residual_summary_get(&meas, &res->vs_measured);
  res->has_truth = truth != NULL;
  if (truth)
    rs_residual_summary_get(&tru, &res->vs_truth);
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
