/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Accuracy against truth on emulated motions: the emulated board's own
 * `tumble` motion (firmware-arduino/sim's world model, its field with
 * declination) and the multicopter model's `flight` (the motion rig-sim's
 * flight scenario flies), read by an MPU6050-like sensor model (noise,
 * bias, bias walk, 75 Hz magnetometer), also with lost frames and jittered
 * timestamps. Goal: roll and pitch RMS <= 1 deg, yaw <= 2 deg.
 */
#include <stdlib.h>
#include <string.h>

#include "model-check.h"
#include "rs_compare.h"
#include "rs_estimator.h"
#include "rs_maths.h"
#include "rs_synth.h"
#include "sim_world.h"

#define RATE 100.0

/* rig-sim's tumble truth, read by our sensor model. */
static size_t rig_tumble(double seconds, const rs_sensor_params *p, rs_est_sample *s,
                         rs_truth_sample *tr, double *decl) {
  sim_world_cfg c;
  sim_world_cfg_default(&c);
  c.scenario = SIM_SCN_TUMBLE;
  *decl = c.decl;
  rs_sensor_model m;
  rs_sensor_params sp = *p;
  double b_ned[3];
  sim_world_field_ned(&c, b_ned);
  rs_v3_copy(sp.field, b_ned);
  rs_sensor_init(&m, &sp);
  size_t n = 0;
  unsigned long long jr = 99;
  for (size_t k = 0; k < (size_t)(seconds * RATE); k++) {
    double t = k / RATE;
    if (p->jitter > 0 && k > 0)
      t += p->jitter * (2.0 * rs_synth_uniform(&jr) - 1.0);
    sim_truth st;
    sim_world_truth(&c, t, &st);
    rs_truth_sample x = {.t = t, .q = {st.q[0], st.q[1], st.q[2], st.q[3]}};
    rs_v3_copy(x.w, st.rate);
    rs_v3_copy(x.f, st.f_body);
    if (!rs_sensor_read(&m, &x, &s[n]))
      continue;
    tr[n++] = x;
  }
  return n;
}

static void score(const rs_est_sample *s, const rs_truth_sample *tr, size_t n, double decl,
                  double skip, rs_residual_summary *out) {
  rs_est e;
  rs_est_init(&e, RS_EST_ROBUST, NULL);
  rs_residual r;
  rs_residual_reset(&r);
  double dq[4];
  const double z[3] = {0, 0, 1};
  rs_q_from_axis_angle(dq, z, decl); /* magnetic north -> true north */
  for (size_t i = 0; i < n; i++) {
    double q[4], qt[4];
    rs_est_update(&e, &s[i]);
    rs_est_quat(&e, q);
    rs_q_mul(qt, dq, q);
    if (s[i].t >= skip)
      rs_residual_add(&r, s[i].t, qt, tr[i].q, true);
  }
  rs_residual_summary_get(&r, out);
}

static void report(const char *what, const rs_residual_summary *r) {
  printf("%-34s roll %.3f pitch %.3f yaw %.3f deg RMS (max %.2f %.2f %.2f)\n", what, r->rms_deg[0],
         r->rms_deg[1], r->rms_deg[2], r->max_deg[0], r->max_deg[1], r->max_deg[2]);
  CHECK(r->n_total > 1000);
  CHECK(r->rms_deg[0] <= 1.0);
  CHECK(r->rms_deg[1] <= 1.0);
  CHECK(r->rms_deg[2] <= 2.0);
}

int main(void) {
  const double seconds = 300.0;
  size_t cap = (size_t)(seconds * RATE) + 10;
  rs_est_sample *s = calloc(cap, sizeof *s);
  rs_truth_sample *tr = calloc(cap, sizeof *tr);
  rs_sensor_params p;
  rs_sensor_params_default(&p);
  p.rate = RATE;
  rs_residual_summary r;
  double decl;
  char what[80];
  for (int rough = 0; rough < 2; rough++) {
    p.drop = rough ? 0.2 : 0.0;
    p.jitter = rough ? 0.003 : 0.0;
    const char *tag = rough ? ", 20% lost, jitter" : "";
    size_t n = rig_tumble(seconds, &p, s, tr, &decl);
    score(s, tr, n, decl, 10.0, &r);
    snprintf(what, sizeof what, "rig-sim tumble%s:", tag);
    report(what, &r);
    n = rs_synth_run(RS_MOTION_FLIGHT, &p, NULL, seconds, s, tr, cap);
    score(s, tr, n, 0.0, 10.0, &r);
    snprintf(what, sizeof what, "model flight%s:", tag);
    report(what, &r);
    for (unsigned long seed = 1; seed <= 3; seed++) {
      p.seed = seed;
      n = rs_synth_run(RS_MOTION_TUMBLE, &p, NULL, seconds, s, tr, cap);
      score(s, tr, n, 0.0, 10.0, &r);
      snprintf(what, sizeof what, "hand tumble, seed %lu%s:", seed, tag);
      report(what, &r);
    }
    p.seed = 1;
  }
  free(s);
  free(tr);
  CHECK_DONE();
}
