/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The classic estimators, written for NED and a body-to-earth quaternion:
 * strapdown integration, Mahony's explicit complementary filter and
 * Madgwick's gradient-descent filter (the references of the comparison).
 */
#include <math.h>

#include "rs_estimator.h"
#include "rs_maths.h"

/* q <- q Exp(w dt): exact for a rate constant over the step. */
void rs_est_strapdown_step(rs_est_simple *s, const double w[3], double dt) {
  double r[3], dq[4];
  rs_v3_scale(r, w, dt);
  rs_q_from_rotvec(dq, r);
  rs_q_mul(s->q, s->q, dq);
  rs_q_normalize(s->q);
}

/* Unit vector of v, or false when v is zero. */
static bool unit(double out[3], const double v[3]) {
  rs_v3_copy(out, v);
  return rs_v3_normalize(out) > 0.0;
}

/* The earth-frame reference of the field under the current estimate: its
 * horizontal magnitude along north, its vertical part kept (Madgwick's and
 * Mahony's way of ignoring declination and local inclination). */
static void field_reference(double ref[3], const double q[4], const double m_unit[3]) {
  double h[3];
  rs_q_rotate(h, q, m_unit);
  rs_v3_set(ref, sqrt(h[0] * h[0] + h[1] * h[1]), 0.0, h[2]);
}

void rs_est_mahony_step(rs_est_simple *s, const rs_est_params *p, const double w[3],
                        const double *acc, const double *mag, double dt) {
  double e[3] = {0, 0, 0}, a[3], m[3], v[3], c[3];
  const double up_force[3] = {0, 0, -1}; /* specific force at rest, NED */
  if (acc && unit(a, acc)) {
    rs_q_rotate_inv(v, s->q, up_force); /* expected direction in the body */
    rs_v3_cross(c, a, v);
    rs_v3_add(e, e, c);
    if (mag && unit(m, mag)) {
      double ref[3];
      field_reference(ref, s->q, m);
      rs_q_rotate_inv(v, s->q, ref);
      rs_v3_cross(c, m, v);
      rs_v3_add(e, e, c);
    }
    if (p->mahony_ki > 0)
      rs_v3_axpy(s->bias, p->mahony_ki * dt, e);
  }
  double wc[3];
  rs_v3_copy(wc, w);
  rs_v3_axpy(wc, p->mahony_kp, e);
  rs_v3_add(wc, wc, s->bias);
  rs_est_strapdown_step(s, wc, dt);
}

/*
 * Madgwick's filter as his report and paper give it (S. Madgwick, "An
 * efficient orientation filter for inertial and inertial/magnetic sensor
 * arrays", 2010; Madgwick, Harrison, Vaidyanathan, ICORR 2011), where three
 * details decide the result (docs/model.md, "Madgwick reproduced"):
 *
 * - The frame. The paper works in an earth frame with z up and x along the
 *   field's horizontal part (north, west, up): gravity reference (0, 0, 1),
 *   field reference (b_x, 0, b_z). Its Jacobian is not frame-neutral (next
 *   point), so the step runs in that frame: q_nwu = (0, 1, 0, 0) q_ned, a
 *   half turn about north.
 * - The Jacobian. The objective is f = q* d q - s (d the earth reference, s
 *   the normalised measurement), with the rotation's diagonal terms written
 *   1 - 2(...) as is valid on unit quaternions. Its J^T f is the plain
 *   gradient of |f|^2 / 2 over R^4, -2 d q f, minus 2 (d . f) q. The extra
 *   term lies along q, so the step it adds is removed by the normalisation,
 *   but it changes |grad|, which sets how far the normalised step goes.
 * - The rate. q_omega,t = q_t-1 + 1/2 q_t-1 (0, w_t) dt with the rate of the
 *   current sample (the caller passes it, not the trapezoid).
 *
 * The field reference is (sqrt(h_x^2 + h_y^2), 0, h_z) of h = q m q* under
 * the estimate before the step (the paper's magnetic distortion
 * compensation). The x-io code that BROAD ran keeps half of it (its "_2bx"
 * holds b_x): madgwick_xio reproduces that, and with it BROAD's published
 * figures to the third digit. Neither has the paper's gyro-bias term (zeta).
 */
static void paper_gradient(double grad[4], const double q[4], const double d[3],
                           const double s_unit[3]) {
  double f[3], dq[4], t[4];
  rs_q_rotate_inv(f, q, d);
  rs_v3_sub(f, f, s_unit);
  const double dp[4] = {0, d[0], d[1], d[2]}, fp[4] = {0, f[0], f[1], f[2]};
  rs_q_mul(dq, dp, q);
  rs_q_mul(t, dq, fp);
  double along_q = 2.0 * rs_v3_dot(d, f);
  for (int i = 0; i < 4; i++)
    grad[i] -= 2.0 * t[i] + along_q * q[i];
}

void rs_est_madgwick_step(rs_est_simple *s, const rs_est_params *p, const double w[3],
                          const double *acc, const double *mag, double dt) {
  static const double ned_to_nwu[4] = {0, 1, 0, 0};
  double q[4], qdot[4], a[3], m[3];
  rs_q_mul(q, ned_to_nwu, s->q);
  rs_q_derivative(qdot, q, w);
  if (acc && unit(a, acc)) {
    double grad[4] = {0, 0, 0, 0};
    const double up[3] = {0, 0, 1}; /* specific force at rest, z up */
    paper_gradient(grad, q, up, a);
    if (mag && unit(m, mag)) {
      double ref[3];
      field_reference(ref, q, m);
      if (p->madgwick_xio)
        rs_v3_scale(ref, ref, 0.5);
      paper_gradient(grad, q, ref, m);
    }
    double n = rs_q_norm(grad);
    if (n > 0)
      for (int i = 0; i < 4; i++)
        qdot[i] -= p->madgwick_beta * grad[i] / n;
  }
  for (int i = 0; i < 4; i++)
    q[i] += qdot[i] * dt;
  rs_q_normalize(q);
  /* back to NED: the half turn is its own inverse up to sign */
  double back[4];
  rs_q_conj(back, ned_to_nwu);
  rs_q_mul(s->q, back, q);
}
