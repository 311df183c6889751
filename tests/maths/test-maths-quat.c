/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Quaternions: conventions (Hamilton, scalar first, body -> NED), Euler
 * Z-Y-X, rotation vectors, DCM round trips, and the 3-vectors beside them. */
#include <stdlib.h>

#include "../common/check.h"
#include "rs_maths.h"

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
    double q[4], r, p, y, R[3][3], q2[4], rv[3], q3[4];
    rs_q_from_euler(q, roll, pitch, yaw);
    CHECK_NEAR(rs_q_norm(q), 1, 1e-12);
    rs_q_to_euler(&r, &p, &y, q);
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
      b[k] = R[k][0] * v[0] + R[k][1] * v[1] + R[k][2] * v[2];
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
  rs_q_to_euler(NULL, NULL, &y, m);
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
  double qxw[3] = {q[2] * w[2] - q[3] * w[1], q[3] * w[0] - q[1] * w[2], q[1] * w[1] - q[2] * w[0]};
  for (int k = 0; k < 3; k++)
    CHECK_NEAR(qd[1 + k], 0.5 * (q[0] * w[k] + qxw[k]), 1e-15);
}

/* The DCM of q is the rotation matrix of its rotation vector, and the
 * matrix's rotation vector is q's; -q is the same rotation. */
static void test_matrix_forms(void) {
  unsigned s = 11;
  for (int n = 0; n < 500; n++) {
    double r[3] = {urand(&s) - 0.5, urand(&s) - 0.5, urand(&s) - 0.5}, q[4], Rq[3][3], Rr[3][3];
    rs_v3_scale(r, r, 4.0); /* up to ~3.4 rad */
    rs_q_from_rotvec(q, r);
    rs_q_to_dcm(Rq, q);
    rs_m3_from_rotvec(Rr, r);
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++)
        CHECK_NEAR(Rq[i][j], Rr[i][j], 1e-12);
    if (rs_v3_norm(r) < 3.0) {
      double back[3];
      rs_m3_to_rotvec(back, Rr);
      for (int k = 0; k < 3; k++)
        CHECK_NEAR(back[k], r[k], 1e-9);
    }
    /* Rᵀ undoes R, as the inverse rotation does */
    const double v[3] = {0.3, -1.1, 2.0};
    double a[3], b[3], c[3];
    rs_m3_mul_v(a, Rq, v);
    rs_m3_transpose_mul_v(b, Rq, a);
    rs_q_rotate_inv(c, q, a);
    for (int k = 0; k < 3; k++) {
      CHECK_NEAR(b[k], v[k], 1e-12);
      CHECK_NEAR(c[k], v[k], 1e-12);
    }
    double m[4] = {-q[0], -q[1], -q[2], -q[3]};
    rs_q_make_positive(m);
    CHECK(m[0] >= 0);
    CHECK_NEAR(fabs(m[0] * q[0] + m[1] * q[1] + m[2] * q[2] + m[3] * q[3]), 1, 1e-12);
  }
}

static void test_vectors(void) {
  double a[3], b[3] = {1, 2, 3}, c[3];
  rs_v3_set(a, 4, -5, 6);
  CHECK(rs_v3_dot(a, b) == 4 - 10 + 18);
  rs_v3_cross(c, a, b); /* (-15 - 12, 6 - 12, 8 + 5) */
  CHECK(c[0] == -27 && c[1] == -6 && c[2] == 13);
  rs_v3_cross(a, a, b); /* the result may be an input */
  CHECK(a[0] == -27 && a[1] == -6 && a[2] == 13);
  rs_v3_sub(c, c, a);
  CHECK(rs_v3_norm(c) == 0);
  rs_v3_copy(c, b);
  rs_v3_axpy(c, 2, b);
  CHECK(c[0] == 3 && c[1] == 6 && c[2] == 9);
  rs_v3_add(c, c, b);
  rs_v3_scale(c, c, 0.25);
  CHECK(c[0] == 1 && c[2] == 3);
  double v[3] = {3, 4, 12};
  CHECK(rs_v3_normalize(v) == 13);
  CHECK_NEAR(rs_v3_norm(v), 1, 1e-15);
  double z[3] = {0, 0, 0};
  CHECK(rs_v3_normalize(z) == 0 && z[0] == 0);
  CHECK(rs_v3_finite(v));
  v[1] = NAN;
  CHECK(!rs_v3_finite(v));
  double qn[4] = {1, 0, INFINITY, 0};
  CHECK(!rs_q_finite(qn));
  rs_q_normalize(qn); /* not finite: the identity */
  CHECK(qn[0] == 1 && qn[2] == 0);
}

int main(void) {
  test_conventions();
  test_round_trips();
  test_two_vectors_and_slerp();
  test_kinematics();
  test_matrix_forms();
  test_vectors();
  printf("quat: all checks passed\n");
  return 0;
}
