/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The default (robust) filter never diverges and recovers from transients,
 * on synthetic data with known truth (gcs/model's sensor model):
 *   - 30 s of pure translation, accelerations up to 2 g, no rotation;
 *   - a start 120 deg off (the first sample set lies);
 *   - a magnet near the rig for 20 s, then removed: fixed to the body (on
 *     the rig) and fixed in the room (the rig turning next to it);
 *   - a 2 s gap in the samples while the rig tumbles;
 *   - a gyro bias ramping while at rest and while moving: estimated in both.
 * Each with the error bound during the transient and the time to recover
 * asserted; the figures are printed.
 */
#include <stdlib.h>
#include <string.h>

#include "model-check.h"
#include "rs_compare.h"
#include "rs_estimator.h"
#include "rs_maths.h"
#include "rs_synth.h"

#define RATE 100.0

typedef struct {
  double t;
  double total, heading, inclination; /* deg */
} err_at;

/* Run the robust filter; errors against the truth at every sample. */
static err_at *run(const rs_est_sample *s, const rs_truth_sample *tr, size_t n, rs_est *e) {
  err_at *out = calloc(n ? n : 1, sizeof *out);
  rs_est_init(e, RS_EST_ROBUST, NULL);
  for (size_t i = 0; i < n && out; i++) {
    double q[4], tot, head, inc;
    rs_est_update(e, &s[i]);
    rs_est_quat(e, q);
    rs_attitude_error_split(q, tr[i].q, &tot, &head, &inc);
    out[i] = (err_at){s[i].t, tot / RS_DEG, head / RS_DEG, inc / RS_DEG};
  }
  return out;
}

/* Largest error of one kind (0 total, 1 heading, 2 inclination) in [t0, t1). */
static double worst(const err_at *e, size_t n, int kind, double t0, double t1) {
  double w = 0;
  for (size_t i = 0; i < n; i++) {
    if (e[i].t < t0 || e[i].t >= t1)
      continue;
    double v = kind == 0 ? e[i].total : kind == 1 ? e[i].heading : e[i].inclination;
    if (v > w)
      w = v;
  }
  return w;
}

/* Seconds after t0 until the error stays below bound to the end of the
 * run (INFINITY if it never does). */
static double recovery(const err_at *e, size_t n, int kind, double t0, double bound) {
  double last_bad = t0;
  for (size_t i = 0; i < n; i++) {
    if (e[i].t < t0)
      continue;
    double v = kind == 0 ? e[i].total : kind == 1 ? e[i].heading : e[i].inclination;
    if (!(v < bound))
      last_bad = e[i].t;
  }
  return n && last_bad >= e[n - 1].t ? INFINITY : last_bad - t0;
}

/* A sensor sample set of a rig at attitude q with specific force f (body),
 * rate w (body) and the earth field; no noise beyond the model's. */
static void reading(rs_sensor_model *m, double t, const double q[4], const double w[3],
                    const double f[3], rs_est_sample *out) {
  rs_truth_sample x = {.t = t};
  rs_q_copy(x.q, q);
  rs_v3_copy(x.w, w);
  rs_v3_copy(x.f, f);
  rs_sensor_read(m, &x, out);
}

/* 10 s still, 30 s of translation (three tones, up to 2 g in all), 20 s
 * still; attitude constant (tilted 20 deg, heading 40 deg). */
static void test_translation(void) {
  rs_sensor_params sp;
  rs_sensor_params_default(&sp);
  sp.rate = RATE;
  rs_sensor_model m;
  rs_sensor_init(&m, &sp);
  size_t n = (size_t)(60 * RATE);
  rs_est_sample *s = calloc(n, sizeof *s);
  rs_truth_sample *tr = calloc(n, sizeof *tr);
  double q[4];
  rs_q_from_euler(q, 20 * RS_DEG, -10 * RS_DEG, 40 * RS_DEG);
  const double w0[3] = {0, 0, 0};
  double peak = 0;
  for (size_t i = 0; i < n; i++) {
    double t = (double)i / RATE, a[3] = {0, 0, 0};
    if (t >= 10 && t < 40) {
      /* tones at 1.3, 2.1 and 3.7 Hz on each axis, peaks adding to 2 g */
      static const double f[3] = {1.3, 2.1, 3.7}, amp[3] = {0.9, 0.7, 0.4};
      for (int k = 0; k < 3; k++)
        for (int j = 0; j < 3; j++)
          a[k] += amp[j] * sp.g * sin(2 * RS_PI * f[j] * (t - 10) + 1.7 * k + j);
      /* whole cycles only: the velocity starts and ends at rest */
      double fade = fmin(1.0, fmin(t - 10, 40 - t));
      rs_v3_scale(a, a, fade);
    }
    peak = fmax(peak, rs_v3_norm(a));
    /* specific force = acceleration - gravity, in the body frame */
    double fn[3] = {a[0], a[1], a[2] - sp.g}, fb[3];
    rs_q_rotate_inv(fb, q, fn);
    reading(&m, t, q, w0, fb, &s[i]);
    tr[i].t = t;
    rs_q_copy(tr[i].q, q);
  }
  rs_est e;
  err_at *er = run(s, tr, n, &e);
  double during = worst(er, n, 2, 10, 40), after = recovery(er, n, 2, 40, 0.5);
  double head = worst(er, n, 1, 10, 60);
  printf("translation, %.1f g peak, no rotation: inclination <= %.2f deg while translating, "
         "back within 0.5 deg %.1f s after; heading <= %.2f deg\n",
         peak / sp.g, during, after, head);
  CHECK(peak > 1.9 * sp.g);
  CHECK(during < 2.0);
  CHECK(after < 5.0);
  CHECK(head < 1.0);
  free(er);
  free(s);
  free(tr);
}

/* The first sample set lies by 120 deg (a glitch at power-up); the rig
 * then holds still or tumbles. */
static void test_start_off(void) {
  for (int motion = 0; motion < 2; motion++) {
    rs_sensor_params sp;
    rs_sensor_params_default(&sp);
    sp.rate = RATE;
    size_t cap = (size_t)(60 * RATE) + 10;
    rs_est_sample *s = calloc(cap, sizeof *s);
    rs_truth_sample *tr = calloc(cap, sizeof *tr);
    size_t n =
        rs_synth_run(motion ? RS_MOTION_TUMBLE : RS_MOTION_STILL, &sp, NULL, 60.0, s, tr, cap);
    double off[4], wrong[4];
    const double axis[3] = {0.6, -0.3, 0.74};
    double ax[3];
    rs_v3_copy(ax, axis);
    rs_v3_normalize(ax);
    rs_q_from_axis_angle(off, ax, 120 * RS_DEG);
    rs_q_mul(wrong, tr[0].q, off);
    /* the lie: what a rig at `wrong` would read */
    rs_est_sample lie = s[0];
    const double down[3] = {0, 0, -sp.g};
    rs_q_rotate_inv(lie.accel, wrong, down);
    rs_q_rotate_inv(lie.mag, wrong, sp.field);
    lie.has_mag = true;
    s[0] = lie;
    rs_est e;
    err_at *er = run(s, tr, n, &e);
    /* a tumbling rig's error is up to a degree or two anyway (the hand
     * tumble's accelerations, its bias learned on the way) */
    double b_inc = motion ? 2.0 : 1.0, b_tot = motion ? 3.0 : 2.0;
    double first = er[0].total;
    double rec_inc = recovery(er, n, 2, 0, b_inc), rec_tot = recovery(er, n, 0, 0, b_tot);
    printf("start 120 deg off (%s): first estimate %.1f deg off; inclination within %.0f deg "
           "after %.2f s, total within %.0f deg after %.2f s\n",
           motion ? "tumbling" : "still", first, b_inc, rec_inc, b_tot, rec_tot);
    CHECK(first > 100.0);
    CHECK(rec_inc < (motion ? 15.0 : 3.0));
    CHECK(rec_tot < (motion ? 20.0 : 5.0));
    free(er);
    free(s);
    free(tr);
  }
}

/* A magnet for 20 s: on the rig (the synthetic sensor's body-frame
 * disturbance, the rig tumbling), or in the room (an earth-frame field
 * added, the rig turning beside it). The tilt is never touched, the
 * heading stays within bounds, and all is right soon after it goes. */
static void test_magnet(void) {
  for (int fixed_in_room = 0; fixed_in_room < 2; fixed_in_room++) {
    rs_sensor_params sp;
    rs_sensor_params_default(&sp);
    sp.rate = RATE;
    size_t cap = (size_t)(90 * RATE) + 10;
    rs_est_sample *s = calloc(cap, sizeof *s);
    rs_truth_sample *tr = calloc(cap, sizeof *tr);
    size_t n = rs_synth_run(RS_MOTION_TUMBLE, &sp, NULL, 90.0, s, tr, cap);
    rs_est e;
    err_at *clean = run(s, tr, n, &e);
    const double t0 = 40, t1 = 60;
    const double d[3] = {25, -15, 10}; /* µT, about half the field */
    for (size_t i = 0; i < n; i++) {
      if (!s[i].has_mag || s[i].t < t0 || s[i].t >= t1)
        continue;
      double db[3];
      if (fixed_in_room)
        rs_q_rotate_inv(db, tr[i].q, d);
      else
        rs_v3_copy(db, d);
      rs_v3_add(s[i].mag, s[i].mag, db);
    }
    err_at *er = run(s, tr, n, &e);
    double inc_clean = worst(clean, n, 2, 20, 90), inc = worst(er, n, 2, 20, 90);
    double head = worst(er, n, 1, t0, t1 + 1), after = recovery(er, n, 1, t1, 1.0);
    printf("magnet %s for 20 s: heading <= %.2f deg meanwhile, within 1 deg %.1f s after; "
           "inclination <= %.2f deg (%.2f without the magnet)\n",
           fixed_in_room ? "in the room" : "on the rig", head, after, inc, inc_clean);
    CHECK(inc < inc_clean + 0.2);
    CHECK(head < 3.0);
    CHECK(after < 10.0);
    free(clean);
    free(er);
    free(s);
    free(tr);
  }
}

/* No samples for 2 s while the rig tumbles. */
static void test_gap(void) {
  rs_sensor_params sp;
  rs_sensor_params_default(&sp);
  sp.rate = RATE;
  size_t cap = (size_t)(60 * RATE) + 10;
  rs_est_sample *s = calloc(cap, sizeof *s);
  rs_truth_sample *tr = calloc(cap, sizeof *tr);
  size_t n = rs_synth_run(RS_MOTION_TUMBLE, &sp, NULL, 60.0, s, tr, cap);
  size_t m = 0;
  for (size_t i = 0; i < n; i++) {
    if (s[i].t > 30.0 && s[i].t < 32.0)
      continue;
    s[m] = s[i];
    tr[m++] = tr[i];
  }
  rs_est e;
  err_at *er = run(s, tr, m, &e);
  double before = worst(er, m, 0, 20, 30), after = recovery(er, m, 0, 32, 2.0);
  double later = worst(er, m, 0, 45, 60);
  printf("2 s gap while tumbling: %.2f deg before it, within 2 deg %.2f s after it, "
         "%.2f deg at most from 13 s on\n",
         before, after, later);
  CHECK(before < 3.0);
  CHECK(after < 10.0);
  CHECK(later < 3.0);
  free(er);
  free(s);
  free(tr);
}

/* The gyro bias ramps by 0.6 deg/s over the run; at rest the bias must
 * follow it and the attitude not drift, and while tumbling too. */
static void test_bias_ramp(void) {
  for (int moving = 0; moving < 2; moving++) {
    rs_sensor_params sp;
    rs_sensor_params_default(&sp);
    sp.rate = RATE;
    rs_v3_set(sp.gyro_bias, 0, 0, 0);
    sp.gyro_bias_walk = 0;
    const double seconds = 300.0;
    size_t cap = (size_t)(seconds * RATE) + 10;
    rs_est_sample *s = calloc(cap, sizeof *s);
    rs_truth_sample *tr = calloc(cap, sizeof *tr);
    size_t n =
        rs_synth_run(moving ? RS_MOTION_TUMBLE : RS_MOTION_STILL, &sp, NULL, seconds, s, tr, cap);
    const double ramp[3] = {0.6 * RS_DEG, -0.4 * RS_DEG, 0.5 * RS_DEG}; /* per run */
    for (size_t i = 0; i < n; i++)
      if (s[i].has_gyro)
        rs_v3_axpy(s[i].gyro, s[i].t / seconds, ramp);
    rs_est e;
    rs_est_init(&e, RS_EST_ROBUST, NULL);
    double worst_b = 0, worst_e = 0;
    for (size_t i = 0; i < n; i++) {
      double q[4], b[3], tot, head, inc;
      rs_est_update(&e, &s[i]);
      rs_est_quat(&e, q);
      if (s[i].t < 60)
        continue;
      rs_est_bias(&e, b);
      for (int k = 0; k < 3; k++)
        worst_b = fmax(worst_b, fabs(b[k] - ramp[k] * s[i].t / seconds) / RS_DEG);
      rs_attitude_error_split(q, tr[i].q, &tot, &head, &inc);
      worst_e = fmax(worst_e, tot / RS_DEG);
    }
    printf("bias ramp of 0.6 deg/s over %.0f s %s: bias within %.3f deg/s of it, attitude "
           "within %.2f deg (from 60 s)\n",
           seconds, moving ? "while tumbling" : "at rest", worst_b, worst_e);
    CHECK(worst_b < (moving ? 0.25 : 0.03));
    CHECK(worst_e < (moving ? 2.5 : 0.5));
    free(s);
    free(tr);
  }
}

int main(void) {
  test_translation();
  test_start_off();
  test_magnet();
  test_gap();
  test_bias_ramp();
  CHECK_DONE();
}
