/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs_synth.h"

#include <math.h>
#include <string.h>

#include "rs_maths.h"

double rs_synth_uniform(unsigned long long *s) {
  /* xorshift64*: small, fast, good enough for noise */
  unsigned long long x = *s ? *s : 0x9E3779B97F4A7C15ull;
  x ^= x >> 12;
  x ^= x << 25;
  x ^= x >> 27;
  *s = x;
  return ((x * 0x2545F4914F6CDD1Dull) >> 11) * (1.0 / 9007199254740992.0);
}

double rs_synth_normal(unsigned long long *s) {
  double u1 = rs_synth_uniform(s), u2 = rs_synth_uniform(s);
  if (u1 < 1e-300)
    u1 = 1e-300;
  return sqrt(-2.0 * log(u1)) * cos(2.0 * RS_PI * u2);
}

void rs_sensor_params_default(rs_sensor_params *p) {
  memset(p, 0, sizeof *p);
  p->rate = 100.0;
  p->mag_rate = 75.0;
  p->gyro_noise = 0.005 * RS_DEG;
  rs_v3_set(p->gyro_bias, 0.5 * RS_DEG, -0.3 * RS_DEG, 0.2 * RS_DEG);
  p->gyro_bias_walk = 2e-5;
  p->acc_noise = 400e-6 * 9.80665;
  rs_v3_set(p->acc_bias, 0.02, -0.015, 0.03);
  p->mag_noise = 0.3;
  double dip = 65.0 * RS_DEG;
  rs_v3_set(p->field, 48.0 * cos(dip), 0.0, 48.0 * sin(dip));
  p->disturb_t0 = p->disturb_t1 = -1.0;
  p->g = 9.80665;
  p->seed = 1;
}

bool rs_motion_kind_parse(const char *name, rs_motion_kind *out) {
  if (!strcmp(name, "flight"))
    *out = RS_MOTION_FLIGHT;
  else if (!strcmp(name, "tumble"))
    *out = RS_MOTION_TUMBLE;
  else if (!strcmp(name, "still"))
    *out = RS_MOTION_STILL;
  else
    return false;
  return true;
}

bool rs_motion_init(rs_motion *m, rs_motion_kind kind, unsigned long seed) {
  return rs_motion_init_airframe(m, kind, seed, NULL);
}

bool rs_motion_init_airframe(rs_motion *m, rs_motion_kind kind, unsigned long seed,
                             const rs_airframe *af) {
  memset(m, 0, sizeof *m);
  m->kind = kind;
  m->dt_max = 0.001;
  m->g = 9.80665;
  rs_q_identity(m->q);
  if (kind == RS_MOTION_FLIGHT) {
    if (!rs_flight_init(&m->flight, af))
      return false;
    m->g = m->flight.mc.af.g;
    rs_flight_set_manoeuvre(&m->flight, RS_MANOEUVRE_ATTITUDE_STEPS, NULL);
    return true;
  }
  unsigned long long rng = seed * 0x9E3779B97F4A7C15ull + 1;
  for (int k = 0; k < 3; k++) {
    for (int j = 0; j < 3; j++) {
      m->amp[k][j] = 0.3 + 1.0 * rs_synth_uniform(&rng);    /* rad/s */
      m->freq[k][j] = 0.05 + 0.45 * rs_synth_uniform(&rng); /* Hz */
      m->phase[k][j] = 2.0 * RS_PI * rs_synth_uniform(&rng);
    }
    for (int j = 0; j < 2; j++) {
      m->tamp[k][j] = 0.02 + 0.06 * rs_synth_uniform(&rng); /* m */
      m->tfreq[k][j] = 0.3 + 0.9 * rs_synth_uniform(&rng);  /* Hz */
      m->tphase[k][j] = 2.0 * RS_PI * rs_synth_uniform(&rng);
    }
  }
  return true;
}

static void tumble_rate(const rs_motion *m, double t, double w[3]) {
  for (int k = 0; k < 3; k++) {
    w[k] = 0;
    for (int j = 0; j < 3; j++)
      w[k] += m->amp[k][j] * sin(2.0 * RS_PI * m->freq[k][j] * t + m->phase[k][j]);
  }
}

static void tumble_acc(const rs_motion *m, double t, double a[3]) {
  for (int k = 0; k < 3; k++) {
    a[k] = 0;
    for (int j = 0; j < 2; j++) {
      double om = 2.0 * RS_PI * m->tfreq[k][j];
      a[k] -= om * om * m->tamp[k][j] * sin(om * t + m->tphase[k][j]);
    }
  }
}

void rs_motion_advance(rs_motion *m, double t, rs_truth_sample *out) {
  if (m->kind == RS_MOTION_FLIGHT) {
    double dt = t - m->flight.mc.t;
    if (dt > 0)
      rs_flight_step(&m->flight, dt);
    rs_flight_truth tr;
    rs_flight_truth_get(&m->flight, &tr);
    out->t = t;
    rs_q_copy(out->q, tr.q);
    rs_v3_copy(out->w, tr.w);
    rs_v3_copy(out->f, tr.specific_force);
    return;
  }
  if (m->kind == RS_MOTION_TUMBLE) {
    /* midpoint-rate exponential steps: the truth is the integral of the
     * very rates the gyro will report, to far below the sensors' noise */
    while (m->t < t) {
      double h = t - m->t < m->dt_max ? t - m->t : m->dt_max;
      double w[3], r[3], dq[4];
      tumble_rate(m, m->t + 0.5 * h, w);
      rs_v3_scale(r, w, h);
      rs_q_from_rotvec(dq, r);
      rs_q_mul(m->q, m->q, dq);
      rs_q_normalize(m->q);
      m->t += h;
    }
    tumble_rate(m, t, out->w);
  } else {
    rs_v3_set(out->w, 0, 0, 0);
  }
  double a[3] = {0, 0, 0};
  if (m->kind == RS_MOTION_TUMBLE)
    tumble_acc(m, t, a);
  a[2] -= m->g; /* specific force: acceleration minus gravity */
  out->t = t;
  rs_q_copy(out->q, m->q);
  rs_q_rotate_inv(out->f, m->q, a);
}

void rs_sensor_init(rs_sensor_model *s, const rs_sensor_params *p) {
  memset(s, 0, sizeof *s);
  s->p = *p;
  s->rng = p->seed * 0xD1B54A32D192ED03ull + 7;
  rs_v3_copy(s->bias, p->gyro_bias);
}

bool rs_sensor_read(rs_sensor_model *s, const rs_truth_sample *tr, rs_est_sample *out) {
  const rs_sensor_params *p = &s->p;
  double dt = s->have_prev ? tr->t - s->t_prev_sample : 1.0 / p->rate;
  if (dt < 0)
    dt = 0;
  s->t_prev_sample = tr->t;
  s->have_prev = true;
  double sg = p->gyro_noise * sqrt(p->rate), sa = p->acc_noise * sqrt(p->rate);
  for (int k = 0; k < 3; k++)
    s->bias[k] += p->gyro_bias_walk * sqrt(dt) * rs_synth_normal(&s->rng);
  memset(out, 0, sizeof *out);
  out->t = tr->t;
  out->has_gyro = out->has_accel = true;
  for (int k = 0; k < 3; k++) {
    out->gyro[k] = tr->w[k] + s->bias[k] + sg * rs_synth_normal(&s->rng);
    out->accel[k] = tr->f[k] + p->acc_bias[k] + sa * rs_synth_normal(&s->rng);
  }
  if (p->mag_rate > 0 && tr->t >= s->t_next_mag) {
    double m[3];
    rs_q_rotate_inv(m, tr->q, p->field);
    if (tr->t >= p->disturb_t0 && tr->t < p->disturb_t1)
      rs_v3_add(m, m, p->disturb);
    for (int k = 0; k < 3; k++)
      out->mag[k] = m[k] + p->mag_noise * rs_synth_normal(&s->rng);
    out->has_mag = true;
    s->t_next_mag += 1.0 / p->mag_rate;
    if (s->t_next_mag < tr->t)
      s->t_next_mag = tr->t + 1.0 / p->mag_rate;
  }
  return !(p->drop > 0 && rs_synth_uniform(&s->rng) < p->drop);
}

size_t rs_synth_run(rs_motion_kind kind, const rs_sensor_params *p, const rs_airframe *af,
                    double seconds, rs_est_sample *samples, rs_truth_sample *truth, size_t n) {
  rs_motion m;
  rs_sensor_model s;
  if (!rs_motion_init_airframe(&m, kind, p->seed, af))
    return 0;
  rs_sensor_init(&s, p);
  unsigned long long jr = p->seed * 0xA24BAED4963EE407ull + 3;
  size_t out = 0;
  double period = 1.0 / p->rate;
  for (size_t k = 0; out < n; k++) {
    double t = k * period;
    if (p->jitter > 0 && k > 0)
      t += p->jitter * (2.0 * rs_synth_uniform(&jr) - 1.0);
    if (t > seconds)
      break;
    rs_truth_sample tr;
    rs_motion_advance(&m, t, &tr);
    rs_est_sample smp;
    if (!rs_sensor_read(&s, &tr, &smp))
      continue;
    samples[out] = smp;
    if (truth)
      truth[out] = tr;
    out++;
  }
  return out;
}
