/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Quaternion toolkit: conventions (Hamilton, scalar first, body -> NED),
 * Euler Z-Y-X, rotation vectors, DCM round trips. */
#include <stdlib.h>

#include "model-check.h"
#include "rs_quat.h"

static double urand(unsigned *s) {
  *s = *s * 1103515245u + 12345u;
  return ((*s >> 8) & 0xFFFFFF) / (double)0x1000000;
}

static void test_conventions(void) {
  /* yaw 90 deg turns the body x axis (forward) to east */
  double q[4], v[3];
  const double x[3] = {1, 0, 0}, z[3] = {0, 0, 1};
  rs_q_from_euler(q, 0, 0, 90 * RS_DEG);
  rs_q_rotate(v, q, x);
  CHECK_NEAR(v[0], 0, 1e-12);
  CHECK_NEAR(v[1], 1, 1e-12);
  /* pitch up 30 deg lifts the nose: forward gets an upward (-z) component */
  rs_q_from_euler(q, 0, 30 * RS_DEG, 0);
  rs_q_rotate(v, q, x);
  CHECK_NEAR(v[2], -0.5, 1e-12);
  /* roll right 30 deg (right wing down): body z turns towards west (-y) */
  rs_q_from_euler(q, 30 * RS_DEG, 0, 0);
  rs_q_rotate(v, q, z);
  CHECK_NEAR(v[1], -0.5, 1e-12);
  /* Hamilton product: i j = k */
  const double i[4] = {0, 1, 0, 0}, j[4] = {0, 0, 1, 0};
  double k[4];
  rs_q_mul(k, i, j);
  CHECK_NEAR(k[3], 1, 0);
  CHECK_NEAR(k[0] + k[1] + k[2], 0, 0);
}

static void test_round_trips(void) {
  unsigned s = 7;
  for (int n = 0; n < 2000; n++) {
    double roll = (urand(&s) * 2 - 1) * RS_PI, pitch = (urand(&s) * 2 - 1) * 1.5,
           yaw = (urand(&s) * 2 - 1) * RS_PI;
    double q[4], r, p, y, R[9], q2[4], rv[3], q3[4];
    rs_q_from_euler(q, roll, pitch, yaw);
    CHECK_NEAR(rs_q_norm(q), 1, 1e-12);
    rs_q_to_euler(q, &r, &p, &y);
    CHECK_NEAR(rs_wrap_pi(r - roll), 0, 1e-9);
    CHECK_NEAR(p, pitch, 1e-9);
    CHECK_NEAR(rs_wrap_pi(y - yaw), 0, 1e-9);
    rs_q_to_dcm(R, q);
    rs_q_from_dcm(q2, R);
    double d = fabs(q[0] * q2[0] + q[1] * q2[1] + q[2] * q2[2] + q[3] * q2[3]);
    CHECK_NEAR(d, 1, 1e-12);
    rs_q_to_rotvec(rv, q);
    rs_q_from_rotvec(q3, rv);
    d = fabs(q[0] * q3[0] + q[1] * q3[1] + q[2] * q3[2] + q[3] * q3[3]);
    CHECK_NEAR(d, 1, 1e-12);
    /* the DCM and the quaternion rotate alike, and inverse undoes */
    double v[3] = {urand(&s) - 0.5, urand(&s) - 0.5, urand(&s) - 0.5}, a[3], b[3], c[3];
    rs_q_rotate(a, q, v);
    for (int k = 0; k < 3; k++)
      b[k] = R[3 * k] * v[0] + R[3 * k + 1] * v[1] + R[3 * k + 2] * v[2];
    CHECK_NEAR(a[0] - b[0], 0, 1e-12);
    CHECK_NEAR(a[1] - b[1], 0, 1e-12);
    CHECK_NEAR(a[2] - b[2], 0, 1e-12);
    rs_q_rotate_inv(c, q, a);
    CHECK_NEAR(c[0] - v[0], 0, 1e-12);
    CHECK_NEAR(c[2] - v[2], 0, 1e-12);
  }
}

static void test_two_vectors_and_slerp(void) {
  const double a[3] = {0, 0, 1}, b[3] = {1, 0, 0}, na[3] = {0, 0, -1};
  double q[4], v[3];
  rs_q_from_two_vectors(q, a, b);
  rs_q_rotate(v, q, a);
  CHECK_NEAR(v[0], 1, 1e-12);
  CHECK_NEAR(rs_q_angle(q), RS_PI / 2, 1e-12);
  rs_q_from_two_vectors(q, a, na); /* opposite: a half turn */
  rs_q_rotate(v, q, a);
  CHECK_NEAR(v[2], -1, 1e-12);
  double q0[4], q1[4], m[4];
  rs_q_identity(q0);
  rs_q_from_euler(q1, 0, 0, 1.0);
  rs_q_slerp(m, q0, q1, 0.25);
  double y;
  rs_q_to_euler(m, NULL, NULL, &y);
  CHECK_NEAR(y, 0.25, 1e-9);
  CHECK_NEAR(rs_wrap_pi(3 * RS_PI), RS_PI, 1e-12);
  CHECK_NEAR(rs_wrap_pi(-RS_PI / 2 - 4 * RS_PI), -RS_PI / 2, 1e-12);
}

/* The seed's kinematics qdot0 = -1/2 qv.w, qdotv = 1/2 (q0 I + [qv]x) w. */
static void test_kinematics(void) {
  const double q[4] = {0.8, 0.1, -0.3, 0.5}, w[3] = {0.3, -1.2, 0.7};
  double qd[4];
  rs_q_derivative(qd, q, w);
  CHECK_NEAR(qd[0], -0.5 * (q[1] * w[0] + q[2] * w[1] + q[3] * w[2]), 1e-15);
  double qxw[3] = {q[2] * w[2] - q[3] * w[1], q[3] * w[0] - q[1] * w[2],
                   q[1] * w[1] - q[2] * w[0]};
  for (int k = 0; k < 3; k++)
    CHECK_NEAR(qd[1 + k], 0.5 * (q[0] * w[k] + qxw[k]), 1e-15);
}

int main(void) {
  test_conventions();
  test_round_trips();
  test_two_vectors_and_slerp();
  test_kinematics();
  CHECK_DONE();
}
