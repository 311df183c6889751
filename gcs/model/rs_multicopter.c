/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs_multicopter.h"

#include <math.h>
#include <string.h>

#include "rs_maths.h"

/* The state as one vector for the integrator. */
enum { X_P = 0, X_V = 3, X_Q = 6, X_W = 10, X_R = 13, X_MAX = 13 + RS_ROTORS_MAX };

static void pack(double *y, const rs_mc_state *s, int n) {
  memcpy(y + X_P, s->p, sizeof s->p);
  memcpy(y + X_V, s->v, sizeof s->v);
  memcpy(y + X_Q, s->q, sizeof s->q);
  memcpy(y + X_W, s->w, sizeof s->w);
  memcpy(y + X_R, s->rotor, n * sizeof(double));
}

static void unpack(rs_mc_state *s, const double *y, int n) {
  memcpy(s->p, y + X_P, sizeof s->p);
  memcpy(s->v, y + X_V, sizeof s->v);
  memcpy(s->q, y + X_Q, sizeof s->q);
  memcpy(s->w, y + X_W, sizeof s->w);
  memcpy(s->rotor, y + X_R, n * sizeof(double));
}

/* dy/dt for throttles sigma; acc_out (NED) and sf_out (body) if given. */
static void derivative(const rs_airframe *af, const double *sigma, const double *y, double *dy,
                       double *acc_out, double *sf_out) {
  int n = af->n_rotors;
  const double *q = y + X_Q, *w = y + X_W, *v = y + X_V;
  double wr[RS_ROTORS_MAX], wr_dot[RS_ROTORS_MAX];
  double spin_sum = 0.0, reaction = 0.0;
  for (int i = 0; i < n; i++) {
    wr[i] = y[X_R + i] > 0 ? y[X_R + i] : 0.0;
    wr_dot[i] = (rs_airframe_rotor_speed(af, sigma[i]) - y[X_R + i]) / af->T_m;
    spin_sum += af->rotor[i].spin * wr[i];
    reaction += af->rotor[i].spin * af->J_RP * wr_dot[i];
  }
  double ft[4];
  rs_airframe_effectiveness(af, wr, ft);
  /* rotation */
  double Jw[3] = {af->J[0] * w[0], af->J[1] * w[1], af->J[2] * w[2]};
  double wxJw[3];
  rs_v3_cross(wxJw, w, Jw);
  const double e3[3] = {0, 0, 1};
  double gyro[3];
  rs_v3_cross(gyro, w, e3);
  rs_v3_scale(gyro, gyro, af->J_RP * spin_sum);
  double M[3] = {ft[1], ft[2], ft[3] + reaction};
  for (int k = 0; k < 3; k++)
    dy[X_W + k] = (M[k] + gyro[k] - wxJw[k] - af->drag_moment * w[k]) / af->J[k];
  rs_q_derivative(dy + X_Q, q, w);
  /* translation */
  const double thrust_b[3] = {0, 0, -ft[0] / af->mass};
  double thrust_n[3];
  rs_q_rotate(thrust_n, q, thrust_b);
  double a[3];
  for (int k = 0; k < 3; k++)
    a[k] = thrust_n[k] - af->drag * v[k] / af->mass;
  if (sf_out)
    rs_q_rotate_inv(sf_out, q, a); /* specific force: all but gravity */
  a[2] += af->g;
  if (acc_out)
    rs_v3_copy(acc_out, a);
  for (int k = 0; k < 3; k++) {
    dy[X_P + k] = v[k];
    dy[X_V + k] = a[k];
  }
  for (int i = 0; i < n; i++)
    dy[X_R + i] = wr_dot[i];
}

void rs_mc_init(rs_multicopter *mc, const rs_airframe *af) {
  memset(mc, 0, sizeof *mc);
  mc->af = *af;
  rs_q_identity(mc->x.q);
  double w = rs_airframe_hover_speed(af);
  for (int i = 0; i < af->n_rotors; i++)
    mc->x.rotor[i] = w;
  rs_mc_set_throttle_all(mc, rs_airframe_hover_throttle(af));
  mc->max_step = 0.001;
  mc->ground_z = 0.0;
  rs_v3_set(mc->specific_force, 0, 0, -af->g);
}

void rs_mc_set_throttle_all(rs_multicopter *mc, double sigma) {
  for (int i = 0; i < mc->af.n_rotors; i++)
    mc->throttle[i] = sigma;
}

void rs_mc_set_throttle(rs_multicopter *mc, const double sigma[]) {
  for (int i = 0; i < mc->af.n_rotors; i++)
    mc->throttle[i] = sigma[i];
}

/* Resting on the ground: no fall through it, no rotation while the thrust
 * is below the weight. */
static void ground_contact(rs_multicopter *mc) {
  if (!mc->ground)
    return;
  rs_mc_state *s = &mc->x;
  if (s->p[2] >= mc->ground_z && s->v[2] >= 0.0) {
    s->p[2] = mc->ground_z;
    rs_v3_set(s->v, 0, 0, 0);
    rs_v3_set(s->w, 0, 0, 0);
    mc->on_ground = true;
  } else {
    mc->on_ground = false;
  }
}

static void rk4_step(rs_multicopter *mc, double h) {
  int n = mc->af.n_rotors, dim = X_R + n;
  double y[X_MAX], k1[X_MAX], k2[X_MAX], k3[X_MAX], k4[X_MAX], tmp[X_MAX];
  pack(y, &mc->x, n);
  derivative(&mc->af, mc->throttle, y, k1, NULL, NULL);
  for (int i = 0; i < dim; i++)
    tmp[i] = y[i] + 0.5 * h * k1[i];
  derivative(&mc->af, mc->throttle, tmp, k2, NULL, NULL);
  for (int i = 0; i < dim; i++)
    tmp[i] = y[i] + 0.5 * h * k2[i];
  derivative(&mc->af, mc->throttle, tmp, k3, NULL, NULL);
  for (int i = 0; i < dim; i++)
    tmp[i] = y[i] + h * k3[i];
  derivative(&mc->af, mc->throttle, tmp, k4, NULL, NULL);
  for (int i = 0; i < dim; i++)
    y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  rs_q_normalize(y + X_Q);
  unpack(&mc->x, y, n);
  mc->t += h;
  ground_contact(mc);
}

void rs_mc_step(rs_multicopter *mc, double dt) {
  if (!(dt > 0))
    return;
  double hmax = mc->max_step > 0 ? mc->max_step : 0.001;
  int steps = (int)ceil(dt / hmax - 1e-9);
  if (steps < 1)
    steps = 1;
  double h = dt / steps;
  for (int i = 0; i < steps; i++)
    rk4_step(mc, h);
  /* what the accelerometer reads at the end of the step */
  double y[X_MAX], dy[X_MAX];
  pack(y, &mc->x, mc->af.n_rotors);
  derivative(&mc->af, mc->throttle, y, dy, mc->acc, mc->specific_force);
  if (mc->on_ground) {
    /* the ground carries the weight the thrust does not */
    const double up[3] = {0, 0, -mc->af.g};
    rs_q_rotate_inv(mc->specific_force, mc->x.q, up);
    rs_v3_set(mc->acc, 0, 0, 0);
  }
}
