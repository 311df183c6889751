/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs_flight.h"

#include <math.h>
#include <string.h>

#include "rs_maths.h"

void rs_manoeuvre_params_default(rs_manoeuvre_params *p) {
  p->step = 10.0 * RS_DEG;
  p->yaw_step = 45.0 * RS_DEG;
  p->hold = 3.0;
  p->doublet = 0.5;
  p->settle = 5.0;
  p->yaw_rate = 0.5;
  p->altitude = 10.0;
  p->throttle = 0.0;
}

static void remember(rs_flight *f) {
  rs_flight_past *p = &f->past[f->past_head];
  const rs_multicopter *mc = &f->mc;
  p->t = mc->t;
  rs_q_copy(p->q, mc->x.q);
  rs_v3_copy(p->w, mc->x.w);
  rs_v3_copy(p->f, mc->specific_force);
  rs_v3_copy(p->p, mc->x.p);
  rs_v3_copy(p->v, mc->x.v);
  f->past_head = (f->past_head + 1) % RS_FLIGHT_HISTORY;
  if (f->past_count < RS_FLIGHT_HISTORY)
    f->past_count++;
}

bool rs_flight_init(rs_flight *f, const rs_airframe *af) {
  rs_airframe def;
  memset(f, 0, sizeof *f);
  if (!af) {
    rs_airframe_default(&def);
    af = &def;
  }
  if (!rs_airframe_check(af, NULL))
    return false;
  rs_mc_init(&f->mc, af);
  rs_ctrl_init(&f->ctrl, af, NULL);
  f->ctrl_period = 0.002;
  rs_manoeuvre_params_default(&f->mp);
  f->mc.x.p[2] = -f->mp.altitude;
  rs_flight_set_manoeuvre(f, RS_MANOEUVRE_HOVER, NULL);
  remember(f);
  return true;
}

void rs_flight_set_manoeuvre(rs_flight *f, rs_manoeuvre m, const rs_manoeuvre_params *p) {
  if (p)
    f->mp = *p;
  f->man = m;
  f->t_man = 0.0;
  rs_q_to_euler(NULL, NULL, &f->yaw0, f->mc.x.q);
  f->yaw_sp = f->yaw0;
  f->p_hold[0] = f->mc.x.p[0];
  f->p_hold[1] = f->mc.x.p[1];
  if (m != RS_MANOEUVRE_MANUAL) {
    f->sp.hold_altitude = true;
    f->sp.z = f->mc.x.p[2];
    rs_setpoint_attitude(&f->sp, 0, 0, f->yaw0);
  }
}

void rs_flight_set_setpoint(rs_flight *f, const rs_setpoint *sp) { f->sp = *sp; }

/* The attitude-step sequence, one entry per `hold` seconds: roll, pitch
 * and yaw in units of the step sizes. A roll or pitch entry is flown as a
 * doublet (the step, then its opposite for as long, then level) so the
 * vehicle does not run away; yaw steps are plain steps. */
static const signed char sequence[][3] = {
    {0, 0, 0}, {1, 0, 0},  {0, 0, 0},  {0, 1, 0}, {0, 0, 0}, {0, 0, 1}, {0, 0, 0},  {-1, 0, 0},
    {0, 0, 0}, {0, -1, 0}, {0, 0, -1}, {0, 0, 0}, {1, 1, 0}, {0, 0, 0}, {-1, 1, 1}, {0, 0, 0},
};

/* Tilt that holds the position the manoeuvre started at (a PD on position
 * and velocity, in the heading frame), so steps come back to a hover. */
static void position_hold(const rs_flight *f, double yaw, double *roll, double *pitch) {
  const rs_mc_state *x = &f->mc.x;
  double a[2];
  for (int k = 0; k < 2; k++)
    a[k] = -0.6 * (x->p[k] - f->p_hold[k]) - 1.2 * x->v[k];
  double c = cos(yaw), s = sin(yaw);
  double fwd = c * a[0] + s * a[1], right = -s * a[0] + c * a[1];
  double g = f->mc.af.g, lim = 20.0 * RS_DEG;
  *pitch = -atan(fwd / g);
  *roll = atan(right / g);
  *pitch = *pitch > lim ? lim : *pitch < -lim ? -lim : *pitch;
  *roll = *roll > lim ? lim : *roll < -lim ? -lim : *roll;
}

static void manoeuvre_setpoint(rs_flight *f) {
  const rs_manoeuvre_params *p = &f->mp;
  switch (f->man) {
  case RS_MANOEUVRE_HOVER:
  case RS_MANOEUVRE_ATTITUDE_STEPS: {
    double roll = 0, pitch = 0, yaw = f->yaw_sp;
    if (f->man == RS_MANOEUVRE_ATTITUDE_STEPS && p->hold > 0 && f->t_man >= p->settle) {
      double tm = f->t_man - p->settle;
      size_t n = sizeof sequence / sizeof sequence[0];
      size_t i = (size_t)(tm / p->hold) % n;
      double in = tm - floor(tm / p->hold) * p->hold; /* time into the entry */
      double sign = in < p->doublet ? 1.0 : in < 2.0 * p->doublet ? -1.0 : 0.0;
      roll = sign * sequence[i][0] * p->step;
      pitch = sign * sequence[i][1] * p->step;
      yaw = f->yaw0 + sequence[i][2] * p->yaw_step;
    }
    double hr, hp;
    position_hold(f, yaw, &hr, &hp);
    rs_setpoint_attitude(&f->sp, roll + hr, pitch + hp, yaw);
    break;
  }
  case RS_MANOEUVRE_YAW_RATE_STEP:
    f->sp.mode = RS_SP_RATE;
    rs_v3_set(f->sp.rate, 0, 0, p->yaw_rate);
    f->sp.hold_altitude = false;
    f->sp.throttle = p->throttle > 0 ? p->throttle : f->ctrl.hover_throttle;
    break;
  case RS_MANOEUVRE_MANUAL: break;
  }
}

void rs_flight_step(rs_flight *f, double dt) {
  while (dt > 1e-12) {
    if (f->ctrl_phase <= 1e-12) {
      double th[RS_ROTORS_MAX];
      manoeuvre_setpoint(f);
      rs_ctrl_update(&f->ctrl, &f->sp, &f->mc.x, f->ctrl_period, th);
      rs_mc_set_throttle(&f->mc, th);
    }
    double h = f->ctrl_period - f->ctrl_phase;
    if (h > dt)
      h = dt;
    rs_mc_step(&f->mc, h);
    f->ctrl_phase += h;
    f->t_man += h;
    dt -= h;
    if (f->ctrl_phase >= f->ctrl_period - 1e-12) {
      f->ctrl_phase = 0.0;
      remember(f);
    }
  }
}

void rs_flight_truth_get(const rs_flight *f, rs_flight_truth *tr) {
  const rs_multicopter *mc = &f->mc;
  memset(tr, 0, sizeof *tr);
  tr->t = mc->t;
  rs_q_copy(tr->q, mc->x.q);
  rs_q_to_euler(&tr->roll, &tr->pitch, &tr->yaw, tr->q);
  rs_v3_copy(tr->w, mc->x.w);
  rs_v3_copy(tr->specific_force, mc->specific_force);
  rs_v3_copy(tr->p, mc->x.p);
  rs_v3_copy(tr->v, mc->x.v);
  rs_v3_copy(tr->acc, mc->acc);
  tr->n_rotors = mc->af.n_rotors;
  for (int i = 0; i < mc->af.n_rotors; i++) {
    tr->throttle[i] = mc->throttle[i];
    tr->rotor[i] = mc->x.rotor[i];
  }
}

static void fill_from_past(const rs_flight_past *a, const rs_flight_past *b, double t,
                           rs_flight_truth *tr) {
  double u = b->t > a->t ? (t - a->t) / (b->t - a->t) : 0.0;
  memset(tr, 0, sizeof *tr);
  tr->t = t;
  rs_q_slerp(tr->q, a->q, b->q, u);
  for (int k = 0; k < 3; k++) {
    tr->w[k] = a->w[k] + u * (b->w[k] - a->w[k]);
    tr->specific_force[k] = a->f[k] + u * (b->f[k] - a->f[k]);
    tr->p[k] = a->p[k] + u * (b->p[k] - a->p[k]);
    tr->v[k] = a->v[k] + u * (b->v[k] - a->v[k]);
  }
  rs_q_to_euler(&tr->roll, &tr->pitch, &tr->yaw, tr->q);
}

bool rs_flight_truth_at(rs_flight *f, double t, rs_flight_truth *tr) {
  if (t >= f->mc.t) {
    if (t > f->mc.t)
      rs_flight_step(f, t - f->mc.t);
    rs_flight_truth_get(f, tr);
    return true;
  }
  /* the present as the newest instant, then the ring backwards */
  rs_flight_past now;
  now.t = f->mc.t;
  rs_q_copy(now.q, f->mc.x.q);
  rs_v3_copy(now.w, f->mc.x.w);
  rs_v3_copy(now.f, f->mc.specific_force);
  rs_v3_copy(now.p, f->mc.x.p);
  rs_v3_copy(now.v, f->mc.x.v);
  const rs_flight_past *later = &now;
  for (unsigned i = 0; i < f->past_count; i++) {
    const rs_flight_past *p =
        &f->past[(f->past_head + RS_FLIGHT_HISTORY - 1 - i) % RS_FLIGHT_HISTORY];
    if (p->t <= t) {
      fill_from_past(p, later, t, tr);
      return true;
    }
    later = p;
  }
  fill_from_past(later, later, later->t, tr);
  return false;
}
