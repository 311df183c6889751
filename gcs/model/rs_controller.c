/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs_controller.h"

#include <math.h>
#include <string.h>

#include "rs_maths.h"

void rs_ctrl_gains_default(rs_ctrl_gains *g) {
  memset(g, 0, sizeof *g);
  /* On the lesson's airframe one unit of roll differential gives about
   * 450 rad/s^2 and one unit of yaw differential about 25 rad/s^2, behind
   * a 62 ms motor lag: rate loops cross over near 9 and 3 rad/s. */
  for (int k = 0; k < 2; k++) {
    g->kp_att[k] = 4.0;
    g->kp_rate[k] = 0.02;
    g->ki_rate[k] = 0.01;
    g->kd_rate[k] = 0.0008;
    g->rate_max[k] = 3.0;
  }
  g->kp_att[2] = 2.0;
  g->kp_rate[2] = 0.12;
  g->ki_rate[2] = 0.05;
  g->kd_rate[2] = 0.0;
  g->rate_max[2] = 1.5;
  g->i_max = 0.1;
  g->kp_alt = 0.1;
  g->kd_alt = 0.07;
  g->ki_alt = 0.02;
}

void rs_ctrl_init(rs_ctrl *c, const rs_airframe *af, const rs_ctrl_gains *g) {
  memset(c, 0, sizeof *c);
  if (g)
    c->g = *g;
  else
    rs_ctrl_gains_default(&c->g);
  c->n = af->n_rotors;
  c->hover_throttle = rs_airframe_hover_throttle(af);
  c->hover_speed = rs_airframe_hover_speed(af);
  c->C_R = af->C_R;
  c->w_b = af->w_b;
  c->throttle_min = af->throttle_min;
  c->throttle_max = af->throttle_max;
  /* the sign pattern of the effectiveness matrix, scaled so the largest
   * entry of each axis is 1 */
  double big[3] = {0, 0, 0};
  for (int i = 0; i < c->n; i++) {
    const rs_rotor *r = &af->rotor[i];
    c->mix[i][0] = -r->arm * sin(r->angle);
    c->mix[i][1] = r->arm * cos(r->angle);
    c->mix[i][2] = r->spin;
    for (int k = 0; k < 3; k++)
      if (fabs(c->mix[i][k]) > big[k])
        big[k] = fabs(c->mix[i][k]);
  }
  for (int i = 0; i < c->n; i++)
    for (int k = 0; k < 3; k++)
      c->mix[i][k] = big[k] > 0 ? c->mix[i][k] / big[k] : 0.0;
}

void rs_setpoint_attitude(rs_setpoint *sp, double roll, double pitch, double yaw) {
  sp->mode = RS_SP_ATTITUDE;
  rs_q_from_euler(sp->q, roll, pitch, yaw);
}

static double clamp(double v, double lo, double hi) { return v < lo ? lo : v > hi ? hi : v; }

void rs_ctrl_update(rs_ctrl *c, const rs_setpoint *sp, const rs_mc_state *x, double dt,
                    double throttle[]) {
  double rate_sp[3];
  if (sp->mode == RS_SP_ATTITUDE) {
    /* body-frame error rotation taking the attitude onto the setpoint */
    double qi[4], e[4], r[3];
    rs_q_conj(qi, x->q);
    rs_q_mul(e, qi, sp->q);
    rs_q_to_rotvec(r, e);
    for (int k = 0; k < 3; k++)
      rate_sp[k] = clamp(c->g.kp_att[k] * r[k], -c->g.rate_max[k], c->g.rate_max[k]);
  } else {
    rs_v3_copy(rate_sp, sp->rate);
  }
  double u[3];
  for (int k = 0; k < 3; k++) {
    double err = rate_sp[k] - x->w[k];
    double d = c->have_prev && dt > 0 ? (err - c->rate_err_prev[k]) / dt : 0.0;
    c->integ[k] = clamp(c->integ[k] + c->g.ki_rate[k] * err * dt, -c->g.i_max, c->g.i_max);
    u[k] = c->g.kp_rate[k] * err + c->integ[k] + c->g.kd_rate[k] * d;
    c->rate_err_prev[k] = err;
  }
  c->have_prev = true;
  double coll;
  if (sp->hold_altitude) {
    double ez = x->p[2] - sp->z; /* positive: below the setpoint */
    c->alt_integ = clamp(c->alt_integ + c->g.ki_alt * ez * dt, -0.2, 0.2);
    /* tilt takes thrust off the vertical: the feed-forward asks for
     * 1/cos(tilt) of the weight (up to 60 deg), through the propulsor's
     * affine throttle-to-speed map and the square law */
    double R[3][3];
    rs_q_to_dcm(R, x->q);
    double cz = R[2][2] > 0.5 ? R[2][2] : 0.5;
    double ff = (c->hover_speed / sqrt(cz) - c->w_b) / c->C_R;
    coll = ff + c->g.kp_alt * ez + c->g.kd_alt * x->v[2] + c->alt_integ;
  } else {
    coll = sp->throttle;
  }
  for (int i = 0; i < c->n; i++) {
    double s = coll;
    for (int k = 0; k < 3; k++)
      s += c->mix[i][k] * u[k];
    throttle[i] = clamp(s, c->throttle_min, c->throttle_max);
  }
}
