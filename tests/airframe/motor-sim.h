/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Test helper: a simulated motor test rig. A throttle schedule (levels held
 * for given times) drives a first-order rotor with a dead time,
 *   ϖ̇ = (ϖ_ss(σ(t - delay)) - ϖ) / T_m,
 * integrated exactly on a fine grid; the rig logs t, the commanded
 * throttle, the speed, thrust and torque at rate_hz with Gaussian noise.
 */
#pragma once

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "rs_af_motor.h"

typedef struct {
  /* steady speed: C_R σ + ϖ_b (0 when that is negative or σ is 0), or when
   * quad is set, quad[0] u² + quad[1] u + quad[2] of the raw throttle u */
  double C_R, omega_b;
  bool use_quad;
  double quad[3];
  rs_af_throttle_unit unit; /* of the logged raw throttle */
  double c_T, c_M;          /* thrust c_T ϖ², torque c_M ϖ² */
  bool thrust_quad;         /* thrust = tq[0] u² + tq[1] u + tq[2] (times (ϖ/ϖ_ss)²) */
  double tq[3];
  double T_m, delay; /* s */
  double rate_hz;
  double noise_omega, noise_thrust, noise_torque; /* standard deviations */
  double clip_omega;                              /* > 0: the speed sensor reads at most this */
  double clip_thrust;                             /* > 0: the thrust sensor reads at most this */
  double sat_omega;                               /* > 0: the motor cannot turn faster than this */
  unsigned long long seed;
} sim_motor;

typedef struct {
  double sigma, hold_s;
} sim_segment;

typedef struct {
  size_t n;
  double *t, *sigma, *raw, *omega, *thrust, *torque;
} sim_log;

/* The seed lesson's propulsor (000_…) with 004's motor time constant. */
static inline sim_motor sim_lesson(void) {
  sim_motor m;
  memset(&m, 0, sizeof m);
  m.C_R = 1148.0;
  m.omega_b = -141.4;
  m.c_T = 1.105e-5;
  m.c_M = 1.779e-7;
  m.T_m = 0.062;
  m.delay = 0.0;
  m.rate_hz = 100.0;
  m.unit = RS_AF_THROTTLE_FRACTION;
  m.noise_omega = 3.0;    /* rad/s, an optical tachometer's jitter */
  m.noise_thrust = 0.05;  /* N, about 5 g on the scale */
  m.noise_torque = 0.001; /* N m */
  m.seed = 1;
  return m;
}

static inline double sim_raw(const sim_motor *m, double sigma) {
  return rs_af_throttle_from_fraction(sigma, m->unit);
}

static inline double sim_steady(const sim_motor *m, double sigma) {
  if (sigma <= 0.0)
    return 0.0;
  double w;
  if (m->use_quad) {
    double u = sim_raw(m, sigma);
    w = (m->quad[0] * u + m->quad[1]) * u + m->quad[2];
  } else {
    w = m->C_R * sigma + m->omega_b;
  }
  if (m->sat_omega > 0.0 && w > m->sat_omega)
    w = m->sat_omega;
  return w > 0.0 ? w : 0.0;
}

static inline void sim_free(sim_log *l) {
  free(l->t);
  free(l->sigma);
  free(l->raw);
  free(l->omega);
  free(l->thrust);
  free(l->torque);
  memset(l, 0, sizeof *l);
}

/* The command at time tau (before the log: the first level). */
static inline double sim_cmd(const sim_segment *seg, size_t nseg, double tau) {
  double acc = 0.0, c = seg[0].sigma;
  if (tau < 0.0)
    return c;
  for (size_t s = 0; s < nseg; s++) {
    c = seg[s].sigma;
    acc += seg[s].hold_s;
    if (tau < acc - 1e-9)
      break;
  }
  return c;
}

/* Run the schedule. */
static inline sim_log sim_run(const sim_motor *m, const sim_segment *seg, size_t nseg) {
  double total = 0.0;
  for (size_t s = 0; s < nseg; s++)
    total += seg[s].hold_s;
  double dt = 1.0 / m->rate_hz;
  size_t n = (size_t)floor(total * m->rate_hz + 1e-9);
  sim_log l;
  l.n = n;
  l.t = calloc(n, sizeof(double));
  l.sigma = calloc(n, sizeof(double));
  l.raw = calloc(n, sizeof(double));
  l.omega = calloc(n, sizeof(double));
  l.thrust = calloc(n, sizeof(double));
  l.torque = calloc(n, sizeof(double));
  CHECK(l.t && l.sigma && l.raw && l.omega && l.thrust && l.torque);
  test_rng rng = {m->seed};
  const int sub = 50; /* fine steps per sample */
  double h = dt / sub, w = sim_steady(m, seg[0].sigma);
  for (size_t i = 0; i < n; i++) {
    double t = (double)i * dt;
    if (i > 0)
      for (int k = 0; k < sub; k++) { /* exact update over each fine step */
        double tm = t - dt + (k + 0.5) * h;
        double target = sim_steady(m, sim_cmd(seg, nseg, tm - m->delay));
        w = target + (w - target) * exp(-h / m->T_m);
      }
    double sig = sim_cmd(seg, nseg, t);
    double ss = sim_steady(m, sig);
    l.t[i] = t;
    l.sigma[i] = sig;
    l.raw[i] = sim_raw(m, sig);
    double wm = w + m->noise_omega * test_normal(&rng);
    if (wm < 0.0)
      wm = 0.0;
    if (m->clip_omega > 0.0 && wm > m->clip_omega)
      wm = m->clip_omega;
    l.omega[i] = wm;
    double T;
    if (m->thrust_quad) {
      double u = l.raw[i];
      double Tss = (m->tq[0] * u + m->tq[1]) * u + m->tq[2];
      T = ss > 0.0 ? Tss * (w / ss) * (w / ss) : 0.0;
    } else {
      T = m->c_T * w * w;
    }
    T += m->noise_thrust * test_normal(&rng);
    if (m->clip_thrust > 0.0 && T > m->clip_thrust)
      T = m->clip_thrust;
    l.thrust[i] = T;
    l.torque[i] = m->c_M * w * w + m->noise_torque * test_normal(&rng);
  }
  return l;
}

/* The log as the library takes it. */
static inline rs_af_motor_log sim_as_log(const sim_log *l, const sim_motor *m) {
  rs_af_motor_log g;
  memset(&g, 0, sizeof g);
  g.n = l->n;
  g.t = l->t;
  g.throttle = l->sigma;
  g.omega = l->omega;
  g.thrust = l->thrust;
  g.torque = l->torque;
  g.throttle_raw = l->raw;
  g.raw_unit = m->unit;
  return g;
}

/* A staircase 0.2, 0.3 ... 0.9 held 2 s each after 1 s at rest, then steps
 * 0.4 <-> 0.6 held 1 s each: the lesson's motor test. */
static inline size_t sim_lesson_schedule(sim_segment *seg, size_t cap) {
  size_t n = 0;
  seg[n++] = (sim_segment){0.0, 1.0};
  for (int k = 2; k <= 9 && n < cap; k++)
    seg[n++] = (sim_segment){k / 10.0, 2.0};
  for (int k = 0; k < 6 && n < cap; k++)
    seg[n++] = (sim_segment){k % 2 ? 0.6 : 0.4, 1.0};
  return n;
}
