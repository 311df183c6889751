/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The estimators' contract and behaviour on synthetic data: conventions,
 * strapdown exactness (rates and delta angles, with gaps), the accelerometer
 * and magnetometer fix, convergence of the complementary filters, and the
 * robust filter's bias learning, rest detection, rejection of magnetic
 * disturbances and accelerations, and tolerance of lost frames and
 * irregular timestamps.
 */
#include <stdlib.h>
#include <string.h>

#include "model-check.h"
#include "rs_compare.h"
#include "rs_estimator.h"
#include "rs_model_run.h"
#include "rs_maths.h"
#include "rs_synth.h"

static double angle_between(const double a[4], const double b[4]) {
  double bi[4], e[4];
  rs_q_conj(bi, b);
  rs_q_mul(e, a, bi);
  return rs_q_angle(e);
}

/* The ideal sensors of attitude q at rest. */
static void still_sample(rs_est_sample *s, double t, const double q[4]) {
  const double up[3] = {0, 0, -9.80665}, field[3] = {20.3, 0, 43.5};
  memset(s, 0, sizeof *s);
  s->t = t;
  s->has_gyro = s->has_accel = s->has_mag = true;
  rs_q_rotate_inv(s->accel, q, up);
  rs_q_rotate_inv(s->mag, q, field);
}

static void test_names(void) {
  rs_est_kind parsed;
  for (int k = 0; k < RS_EST_COUNT; k++)
    CHECK(rs_est_kind_parse(rs_est_name((rs_est_kind)k), &parsed) && (int)parsed == k);
  CHECK(rs_est_kind_parse("best", &parsed) && parsed == RS_EST_ROBUST);
  parsed = RS_EST_MAHONY;
  CHECK(!rs_est_kind_parse("kalman", &parsed) && parsed == RS_EST_MAHONY); /* untouched */
  CHECK(!rs_est_kind_parse(NULL, &parsed));
}

static void test_accmag(void) {
  unsigned seed = 3;
  for (int n = 0; n < 500; n++) {
    seed = seed * 1103515245u + 12345u;
    double roll = ((seed >> 8) % 3600 / 10.0 - 180) * RS_DEG;
    seed = seed * 1103515245u + 12345u;
    double pitch = ((seed >> 8) % 1700 / 10.0 - 85) * RS_DEG;
    seed = seed * 1103515245u + 12345u;
    double yaw = ((seed >> 8) % 3600 / 10.0 - 180) * RS_DEG;
    double q[4], e[4];
    rs_est_sample s;
    rs_q_from_euler(q, roll, pitch, yaw);
    still_sample(&s, 0, q);
    CHECK(rs_accmag_quat(e, s.accel, s.mag));
    CHECK(angle_between(e, q) < 1e-9);
    /* without a field: the same roll and pitch, yaw zero */
    CHECK(rs_accmag_quat(e, s.accel, NULL));
    double r2, p2, y2;
    rs_q_to_euler(&r2, &p2, &y2, e);
    CHECK_NEAR(rs_wrap_pi(r2 - roll), 0, 1e-9);
    CHECK_NEAR(p2, pitch, 1e-9);
    CHECK_NEAR(y2, 0, 1e-12);
  }
  double q[4];
  const double zero[3] = {0, 0, 0}, nan3[3] = {NAN, 0, 0};
  CHECK(!rs_accmag_quat(q, zero, NULL));
  CHECK(!rs_accmag_quat(q, nan3, NULL));
}

/* Every estimator, started on still data at a known attitude, reports it. */
static void test_all_start_right(void) {
  double q[4];
  rs_q_from_euler(q, 20 * RS_DEG, -35 * RS_DEG, 130 * RS_DEG);
  for (int k = 0; k < RS_EST_COUNT; k++) {
    rs_est e;
    rs_est_init(&e, (rs_est_kind)k, NULL);
    double out[4];
    CHECK(!rs_est_quat(&e, out)); /* not started */
    for (int i = 0; i < 500; i++) {
      rs_est_sample s;
      still_sample(&s, i * 0.01, q);
      CHECK(rs_est_update(&e, &s));
    }
    CHECK(rs_est_quat(&e, out));
    /* Madgwick's normalised gradient step keeps moving by beta dt around
     * the minimum */
    double tol = k == RS_EST_MADGWICK ? 2.0 * e.p.madgwick_beta * 0.01 : 1e-6;
    if (angle_between(out, q) >= tol)
      fprintf(stderr, "%s: %.3g deg off\n", rs_est_name((rs_est_kind)k),
              angle_between(out, q) / RS_DEG);
    CHECK(angle_between(out, q) < tol);
  }
}

/* Madgwick's objective in his paper's notation (q = q1..q4 scalar first,
 * earth frame z up and x north, the rotation's diagonal written 1 - 2(...)):
 * f_g for gravity and f_b for the field reference (bx, 0, bz). */
static void paper_objective(const double q[4], const double a[3], const double m[3], double bx,
                            double bz, double f[6]) {
  double q1 = q[0], q2 = q[1], q3 = q[2], q4 = q[3];
  f[0] = 2 * (q2 * q4 - q1 * q3) - a[0];
  f[1] = 2 * (q1 * q2 + q3 * q4) - a[1];
  f[2] = 2 * (0.5 - q2 * q2 - q3 * q3) - a[2];
  f[3] = 2 * bx * (0.5 - q3 * q3 - q4 * q4) + 2 * bz * (q2 * q4 - q1 * q3) - m[0];
  f[4] = 2 * bx * (q2 * q3 - q1 * q4) + 2 * bz * (q1 * q2 + q3 * q4) - m[1];
  f[5] = 2 * bx * (q1 * q3 + q2 * q4) + 2 * bz * (0.5 - q2 * q2 - q3 * q3) - m[2];
}

/* One Madgwick step equals the paper's q + (1/2 q w - beta J^T f / |J^T f|) dt
 * with J taken numerically from the paper's f, in the paper's frame, and the
 * x-io variant the same with the field reference halved. */
static void test_madgwick_is_the_papers(void) {
  double q_ned[4];
  rs_q_from_euler(q_ned, 25 * RS_DEG, -40 * RS_DEG, 110 * RS_DEG);
  const double w[3] = {0.4, -0.3, 0.2}, dt = 0.01;
  /* sensors of a nearby attitude, so the error is not zero */
  double q_true[4];
  rs_q_from_euler(q_true, 31 * RS_DEG, -36 * RS_DEG, 118 * RS_DEG);
  rs_est_sample s;
  still_sample(&s, 0, q_true);
  for (int xio = 0; xio < 2; xio++) {
    rs_est_params p;
    rs_est_params_default(&p);
    p.madgwick_xio = xio;
    rs_est_simple st = {0};
    rs_q_copy(st.q, q_ned);
    rs_est_madgwick_step(&st, &p, w, s.accel, s.mag, dt);

    const double half_turn[4] = {0, 1, 0, 0}; /* NED -> north, west, up */
    double q[4], a[3], m[3], h[3];
    rs_q_mul(q, half_turn, q_ned);
    rs_v3_copy(a, s.accel);
    rs_v3_normalize(a);
    rs_v3_copy(m, s.mag);
    rs_v3_normalize(m);
    rs_q_rotate(h, q, m);
    double scale = xio ? 0.5 : 1.0;
    double bx = scale * sqrt(h[0] * h[0] + h[1] * h[1]), bz = scale * h[2];
    double f[6], grad[4] = {0, 0, 0, 0};
    paper_objective(q, a, m, bx, bz, f);
    for (int j = 0; j < 4; j++) {
      double qp[4], qm[4], fp[6], fm[6];
      rs_q_copy(qp, q);
      rs_q_copy(qm, q);
      qp[j] += 1e-6;
      qm[j] -= 1e-6;
      paper_objective(qp, a, m, bx, bz, fp);
      paper_objective(qm, a, m, bx, bz, fm);
      for (int i = 0; i < 6; i++)
        grad[j] += (fp[i] - fm[i]) / 2e-6 * f[i];
    }
    double n = rs_q_norm(grad), qdot[4], back[4], want[4];
    rs_q_derivative(qdot, q, w);
    for (int j = 0; j < 4; j++)
      q[j] += (qdot[j] - p.madgwick_beta * grad[j] / n) * dt;
    rs_q_normalize(q);
    rs_q_conj(back, half_turn);
    rs_q_mul(want, back, q);
    CHECK(angle_between(st.q, want) < 1e-8);
  }
}

/* A start without a field sample: roll and pitch at once, the heading from
 * the first field sample (in the sample set or on its own), for every
 * filter that keeps its own estimate. */
static void test_heading_from_first_field(void) {
  double q[4];
  rs_q_from_euler(q, -15 * RS_DEG, 25 * RS_DEG, 130 * RS_DEG);
  static const rs_est_kind kinds[] = {RS_EST_STRAPDOWN, RS_EST_MAHONY, RS_EST_MADGWICK};
  for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++) {
    for (int own_set = 0; own_set < 2; own_set++) {
      rs_est e;
      rs_est_init(&e, kinds[k], NULL);
      double out[4], tol = kinds[k] == RS_EST_MADGWICK ? 2.0 * e.p.madgwick_beta * 0.01 : 1e-6;
      for (int i = 0; i < 400; i++) {
        rs_est_sample s;
        still_sample(&s, i * 0.01, q);
        bool field = i >= 200;
        if (field && own_set) {
          /* the field sample in a set of its own, just before */
          rs_est_sample m = s;
          m.t -= 0.004;
          m.has_gyro = m.has_accel = false;
          CHECK(rs_est_update(&e, &m));
        }
        s.has_mag = field && !own_set;
        CHECK(rs_est_update(&e, &s));
        CHECK(rs_est_quat(&e, out));
        double roll, pitch, yaw;
        rs_q_to_euler(&roll, &pitch, &yaw, out);
        if (i == 199) { /* tilt known, heading not yet */
          CHECK_NEAR(roll, -15 * RS_DEG, tol);
          CHECK_NEAR(pitch, 25 * RS_DEG, tol);
          CHECK_NEAR(yaw, 0, tol);
        }
      }
      if (angle_between(out, q) >= tol)
        fprintf(stderr, "%s (field %s): %.3g deg off\n", rs_est_name(kinds[k]),
                own_set ? "on its own" : "in the set", angle_between(out, q) / RS_DEG);
      CHECK(angle_between(out, q) < tol);
    }
  }
}

static void test_bad_samples(void) {
  rs_est e;
  rs_est_init(&e, RS_EST_ROBUST, NULL);
  rs_est_sample s = {0};
  s.t = NAN;
  s.has_accel = true;
  s.accel[2] = -9.8;
  CHECK(!rs_est_update(&e, &s)); /* no time */
  s.t = 0;
  s.has_accel = false;
  CHECK(!rs_est_update(&e, &s)); /* nothing in it */
  s.has_accel = true;
  s.accel[0] = NAN;
  s.has_gyro = false;
  CHECK(!rs_est_update(&e, &s));
}

/* Strapdown: exact for a constant rate from rates, from delta angles, and
 * across lost frames. */
static void test_strapdown(void) {
  const double w[3] = {0.3, -0.2, 0.5};
  for (int mode = 0; mode < 3; mode++) {
    rs_est e;
    rs_est_init(&e, RS_EST_STRAPDOWN, NULL);
    double q0[4];
    rs_q_identity(q0);
    double t_last = 0;
    for (int i = 0; i <= 1000; i++) {
      double t = i * 0.01;
      if (mode == 2 && i % 7 == 3)
        continue; /* a lost frame: the next block says how long it covered */
      rs_est_sample s;
      still_sample(&s, t, q0); /* only the first one's accel/mag matter */
      if (mode == 0) {
        rs_v3_copy(s.gyro, w);
      } else {
        s.has_gyro = false;
        s.has_dangle = true;
        s.dangle_dt = i == 0 ? 0.01 : t - t_last;
        rs_v3_scale(s.dangle, w, s.dangle_dt);
      }
      t_last = t;
      rs_est_update(&e, &s);
    }
    double q[4], r[3], qe[4];
    rs_est_quat(&e, q);
    rs_v3_scale(r, w, 10.0);
    rs_q_from_rotvec(qe, r);
    CHECK(angle_between(q, qe) < 1e-9);
  }
}

/* Run an estimator over synthetic data, scoring after `skip` seconds. */
static void score(rs_est_kind k, const rs_est_params *p, const rs_est_sample *s,
                  const rs_truth_sample *tr, size_t n, double skip, rs_residual_summary *out) {
  rs_est e;
  rs_est_init(&e, k, p);
  rs_residual r;
  rs_residual_reset(&r);
  for (size_t i = 0; i < n; i++) {
    double q[4];
    rs_est_update(&e, &s[i]);
    rs_est_quat(&e, q);
    if (s[i].t >= skip)
      rs_residual_add(&r, s[i].t, q, tr[i].q, true);
  }
  rs_residual_summary_get(&r, out);
}

static void test_convergence(void) {
  /* Mahony and Madgwick pull a wrong start back to the truth */
  rs_sensor_params sp;
  rs_sensor_params_default(&sp);
  size_t cap = 3100;
  rs_est_sample *s = calloc(cap, sizeof *s);
  rs_truth_sample *tr = calloc(cap, sizeof *tr);
  size_t n = rs_synth_run(RS_MOTION_STILL, &sp, NULL, 30.0, s, tr, cap);
  CHECK(n > 2900);
  /* the first sample lies: turned 90 deg in yaw, 30 deg in roll */
  double wrong[4];
  rs_q_from_euler(wrong, 30 * RS_DEG, 0, 90 * RS_DEG);
  still_sample(&s[0], 0, wrong);
  for (int k = RS_EST_MAHONY; k <= RS_EST_ROBUST; k++) {
    rs_residual_summary r;
    score((rs_est_kind)k, NULL, s, tr, n, 25.0, &r);
    /* Mahony's heading pull is weak at the TAGP gains: halfway is enough */
    double tol = k == RS_EST_MAHONY ? 45.0 : 1.0;
    if (r.total_max_deg >= tol)
      fprintf(stderr, "%s: %.3g deg after 25 s\n", rs_est_name((rs_est_kind)k), r.total_max_deg);
    CHECK(r.total_max_deg < tol);
  }
  /* strapdown keeps the lie */
  rs_residual_summary r;
  score(RS_EST_STRAPDOWN, NULL, s, tr, n, 25.0, &r);
  CHECK(r.total_rms_deg > 80.0);
  free(s);
  free(tr);
}

/* A still rig with a 1 deg/s gyro bias: the robust filter finds it at rest
 * and holds the attitude; strapdown drifts by the bias. */
static void test_bias_at_rest(void) {
  rs_sensor_params sp;
  rs_sensor_params_default(&sp);
  rs_v3_set(sp.gyro_bias, 1.0 * RS_DEG, -0.8 * RS_DEG, 0.6 * RS_DEG);
  size_t cap = 12100;
  rs_est_sample *s = calloc(cap, sizeof *s);
  rs_truth_sample *tr = calloc(cap, sizeof *tr);
  size_t n = rs_synth_run(RS_MOTION_STILL, &sp, NULL, 120.0, s, tr, cap);
  rs_est e;
  rs_est_init(&e, RS_EST_ROBUST, NULL);
  for (size_t i = 0; i < n; i++)
    rs_est_update(&e, &s[i]);
  double b[3];
  rs_est_bias(&e, b);
  CHECK(rs_est_at_rest(&e));
  for (int k = 0; k < 3; k++)
    CHECK_NEAR(b[k], sp.gyro_bias[k], 0.03 * RS_DEG);
  rs_residual_summary r;
  score(RS_EST_ROBUST, NULL, s, tr, n, 25.0, &r); /* learning takes ~15 s */
  if (r.total_max_deg >= 0.5)
    fprintf(stderr, "robust at rest with bias: %.3g deg max (r %.3g p %.3g y %.3g)\n",
            r.total_max_deg, r.max_deg[0], r.max_deg[1], r.max_deg[2]);
  CHECK(r.total_max_deg < 0.5);
  score(RS_EST_STRAPDOWN, NULL, s, tr, n, 10.0, &r);
  CHECK(r.total_max_deg > 50.0);
  free(s);
  free(tr);
}

/* A magnet next to the rig for 20 s: the robust filter ignores the field
 * while it is off; Madgwick and Mahony follow it. */
static void test_magnetic_disturbance(void) {
  rs_sensor_params sp;
  rs_sensor_params_default(&sp);
  sp.disturb_t0 = 40;
  sp.disturb_t1 = 60;
  rs_v3_set(sp.disturb, 20, 10, -5);
  size_t cap = 12100;
  rs_est_sample *s = calloc(cap, sizeof *s);
  rs_truth_sample *tr = calloc(cap, sizeof *tr);
  size_t n = rs_synth_run(RS_MOTION_FLIGHT, &sp, NULL, 120.0, s, tr, cap);
  rs_residual_summary rob, mad, mah;
  score(RS_EST_ROBUST, NULL, s, tr, n, 20.0, &rob);
  score(RS_EST_MADGWICK, NULL, s, tr, n, 20.0, &mad);
  score(RS_EST_MAHONY, NULL, s, tr, n, 20.0, &mah);
  CHECK(rob.max_deg[2] < 2.0);
  CHECK(mad.max_deg[2] > 10.0);
  CHECK(mah.max_deg[2] > 5.0);
  free(s);
  free(tr);
}

/* Accelerations: the hand-held tumble moves the rig by several m/s^2.
 * The robust filter's inclination stays within a degree; the
 * accelerometer alone does not. */
static void test_acceleration_rejection(void) {
  rs_sensor_params sp;
  rs_sensor_params_default(&sp);
  rs_v3_set(sp.gyro_bias, 0, 0, 0);
  size_t cap = 12100;
  rs_est_sample *s = calloc(cap, sizeof *s);
  rs_truth_sample *tr = calloc(cap, sizeof *tr);
  size_t n = rs_synth_run(RS_MOTION_TUMBLE, &sp, NULL, 120.0, s, tr, cap);
  rs_residual_summary rob, acc;
  score(RS_EST_ROBUST, NULL, s, tr, n, 10.0, &rob);
  score(RS_EST_ACCMAG, NULL, s, tr, n, 10.0, &acc);
  CHECK(rob.inclination_rms_deg < 0.6);
  CHECK(rob.max_deg[0] < 2.0 && rob.max_deg[1] < 2.0);
  CHECK(acc.inclination_rms_deg > 5.0);
  free(s);
  free(tr);
}

/* Lost frames (25 %) and jittered timestamps change little; duplicates and
 * backward timestamps are harmless; a long gap restarts the estimate. */
static void test_timing_robustness(void) {
  rs_sensor_params sp;
  rs_sensor_params_default(&sp);
  size_t cap = 18100;
  rs_est_sample *s = calloc(cap, sizeof *s);
  rs_truth_sample *tr = calloc(cap, sizeof *tr);
  size_t n = rs_synth_run(RS_MOTION_FLIGHT, &sp, NULL, 180.0, s, tr, cap);
  rs_residual_summary clean, rough;
  score(RS_EST_ROBUST, NULL, s, tr, n, 20.0, &clean);
  sp.drop = 0.25;
  sp.jitter = 0.004;
  n = rs_synth_run(RS_MOTION_FLIGHT, &sp, NULL, 180.0, s, tr, cap);
  CHECK(n < 0.8 * 18000);
  score(RS_EST_ROBUST, NULL, s, tr, n, 20.0, &rough);
  for (int k = 0; k < 3; k++)
    CHECK(rough.rms_deg[k] < clean.rms_deg[k] + 0.25);
  CHECK(rough.total_rms_deg < 1.0);
  /* duplicates and a step back in time */
  rs_est e;
  rs_est_init(&e, RS_EST_ROBUST, NULL);
  double q[4], q2[4];
  for (size_t i = 0; i < 3000; i++)
    rs_est_update(&e, &s[i]);
  rs_est_quat(&e, q);
  rs_est_sample back = s[2990];
  rs_est_update(&e, &back);
  rs_est_update(&e, &s[2999]);
  rs_est_quat(&e, q2);
  CHECK(angle_between(q, q2) < 1e-12);
  /* a 10 s hole: restarted, and right again soon after */
  unsigned long before = e.restarts;
  for (size_t i = 4000; i < 6000; i++)
    rs_est_update(&e, &s[i]);
  CHECK(e.restarts == before + 1);
  rs_est_quat(&e, q);
  CHECK(angle_between(q, tr[5999].q) < 2.0 * RS_DEG);
  free(s);
  free(tr);
}

/* Residual bookkeeping: a known constant offset and a known drift. */
static void test_residuals(void) {
  rs_residual r;
  rs_residual_reset(&r);
  for (int i = 0; i <= 600; i++) {
    double t = i * 0.1, ref[4], est[4];
    rs_q_from_euler(ref, 0.1 * sin(t), 0.05, 1.0 + 0.01 * t);
    /* the estimate: roll +1 deg, yaw drifting 2 deg/min */
    double off[4], tilt[4];
    const double z[3] = {0, 0, 1};
    rs_q_from_axis_angle(off, z, 2.0 * RS_DEG * t / 60.0);
    rs_q_mul(est, off, ref);
    double fwd[3], yaw;
    rs_q_to_euler(NULL, NULL, &yaw, ref);
    rs_v3_set(fwd, cos(yaw), sin(yaw), 0);
    rs_q_from_axis_angle(tilt, fwd, 1.0 * RS_DEG);
    rs_q_mul(est, tilt, est);
    rs_residual_add(&r, t, est, ref, true);
  }
  rs_residual_summary s;
  rs_residual_summary_get(&r, &s);
  CHECK_NEAR(s.rms_deg[0], 1.0, 0.01);
  CHECK(s.rms_deg[1] < 0.02);
  CHECK_NEAR(s.drift_deg_min[2], 2.0, 0.01);
  CHECK_NEAR(s.drift_deg_min[0], 0.0, 0.01);
  CHECK_NEAR(s.max_deg[2], 2.0, 0.02);
  /* ENU <-> NED: identity in NED is x north -> y in ENU */
  double qn[4], qe[4], v[3], back[4];
  const double x[3] = {1, 0, 0};
  rs_q_identity(qn);
  rs_q_ned_to_enu(qe, qn);
  rs_q_rotate(v, qe, x);
  CHECK_NEAR(v[1], 1.0, 1e-12);
  rs_q_enu_to_ned(back, qe);
  CHECK(angle_between(back, qn) < 1e-12);
}

static bool stop_at_second(void *user, double fraction) {
  int *calls = user;
  (void)fraction;
  return ++*calls < 2;
}

static bool count_calls(void *user, double fraction) {
  int *calls = user;
  CHECK(fraction >= 0.0 && fraction <= 1.0);
  ++*calls;
  return true;
}

/* The run path's progress: reported, and a stop honoured, for the causal
 * and the offline estimator alike; with progress the numbers are the same. */
static void test_run_progress(void) {
  rs_sensor_params sp;
  rs_sensor_params_default(&sp);
  rs_model_input in = {0};
  size_t cap = (size_t)(1500 * sp.rate) + 10;
  in.s = calloc(cap, sizeof *in.s);
  in.n = rs_synth_run(RS_MOTION_TUMBLE, &sp, NULL, 1500.0, in.s, NULL, cap);
  CHECK(in.n > 0x20000);
  const rs_est_kind kinds[2] = {RS_EST_ROBUST, RS_EST_OFFLINE};
  for (int k = 0; k < 2; k++) {
    rs_model_run_opts o;
    rs_model_run_opts_default(&o);
    rs_model_result plain, with, stopped;
    CHECK(rs_model_run(&in, NULL, kinds[k], &o, false, &plain));
    int calls = 0;
    o.progress = count_calls;
    o.progress_user = &calls;
    CHECK(rs_model_run(&in, NULL, kinds[k], &o, false, &with));
    CHECK(calls >= 2);
    CHECK(!with.cancelled);
    CHECK(with.vs_measured.total_rms_deg == plain.vs_measured.total_rms_deg);
    calls = 0;
    o.progress = stop_at_second;
    CHECK(!rs_model_run(&in, NULL, kinds[k], &o, true, &stopped));
    CHECK(stopped.cancelled);
    CHECK(stopped.q == NULL);
    rs_model_result_free(&plain);
    rs_model_result_free(&with);
    rs_model_result_free(&stopped);
  }
  free(in.s);
}

int main(void) {
  test_names();
  test_accmag();
  test_all_start_right();
  test_madgwick_is_the_papers();
  test_heading_from_first_field();
  test_bad_samples();
  test_strapdown();
  test_convergence();
  test_bias_at_rest();
  test_magnetic_disturbance();
  test_acceleration_rejection();
  test_timing_robustness();
  test_residuals();
  test_run_progress();
  CHECK_DONE();
}
