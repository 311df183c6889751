/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The rigid-body model: integration accuracy, conservation laws, gravity,
 * drag, rotor gyroscopic torque, ground contact, the controller. */
#include <string.h>

#include "model-check.h"
#include "rs_controller.h"
#include "rs_flight.h"
#include "rs_multicopter.h"
#include "rs_maths.h"

/* A body with the rotors stopped and no drag: free rigid body in free fall. */
static void free_body(rs_multicopter *mc, double jx, double jy, double jz) {
  rs_airframe af;
  rs_airframe_default(&af);
  af.J[0] = jx;
  af.J[1] = jy;
  af.J[2] = jz;
  af.J_RP = 0;
  af.drag = 0;
  rs_mc_init(mc, &af);
  for (int i = 0; i < af.n_rotors; i++)
    mc->x.rotor[i] = 0;
  rs_mc_set_throttle_all(mc, 0.0);
}

static void test_constant_rotation(void) {
  /* spin about a principal axis: the exact solution is q0 Exp(w t) */
  rs_multicopter mc;
  free_body(&mc, 0.02, 0.03, 0.04);
  const double w[3] = {0, 0, 2.0};
  rs_v3_copy(mc.x.w, w);
  rs_mc_step(&mc, 60.0);
  double r[3] = {0, 0, 2.0 * 60.0}, qe[4], qi[4], e[4];
  rs_q_from_rotvec(qe, r);
  rs_q_conj(qi, qe);
  rs_q_mul(e, mc.x.q, qi);
  CHECK(rs_q_angle(e) < 1e-9);
  CHECK_NEAR(rs_q_norm(mc.x.q), 1.0, 1e-12);
}

static void test_torque_free_tumble(void) {
  /* an asymmetric body tumbling: energy and the earth-frame angular
   * momentum stay put (the integrator adds no drift worth the name) */
  rs_multicopter mc;
  free_body(&mc, 0.02, 0.03, 0.05);
  rs_v3_set(mc.x.w, 1.0, 0.05, 2.0); /* near the unstable middle axis */
  double L0[3], Lb[3] = {0.02 * 1.0, 0.03 * 0.05, 0.05 * 2.0};
  rs_q_rotate(L0, mc.x.q, Lb);
  double E0 = 0.5 * (0.02 * 1.0 + 0.03 * 0.0025 + 0.05 * 4.0);
  rs_mc_step(&mc, 30.0);
  const double *w = mc.x.w;
  double Lb1[3] = {0.02 * w[0], 0.03 * w[1], 0.05 * w[2]}, L1[3];
  rs_q_rotate(L1, mc.x.q, Lb1);
  double E1 = 0.5 * (0.02 * w[0] * w[0] + 0.03 * w[1] * w[1] + 0.05 * w[2] * w[2]);
  double dL[3];
  rs_v3_sub(dL, L1, L0);
  CHECK(rs_v3_norm(dL) < 1e-9 * rs_v3_norm(L0));
  CHECK_NEAR(E1, E0, 1e-9 * E0);
  /* and it did tumble */
  CHECK(fabs(w[0] - 1.0) > 0.1 || fabs(w[2] - 2.0) > 0.1);
}

static void test_free_fall_and_drag(void) {
  rs_multicopter mc;
  free_body(&mc, 0.02, 0.02, 0.04);
  rs_mc_step(&mc, 3.0);
  CHECK_NEAR(mc.x.p[2], 0.5 * mc.af.g * 9.0, 1e-9);
  CHECK_NEAR(mc.x.v[2], mc.af.g * 3.0, 1e-9);
  /* an accelerometer in free fall reads nothing */
  CHECK(rs_v3_norm(mc.specific_force) < 1e-9);
  /* with linear drag the fall tends to m g / drag */
  free_body(&mc, 0.02, 0.02, 0.04);
  mc.af.drag = 0.5;
  rs_mc_step(&mc, 60.0);
  CHECK_NEAR(mc.x.v[2], mc.af.mass * mc.af.g / 0.5, 0.01);
}

static void test_hover_specific_force(void) {
  rs_airframe af;
  rs_airframe_default(&af);
  rs_multicopter mc;
  rs_mc_init(&mc, &af);
  rs_mc_step(&mc, 2.0);
  CHECK_NEAR(mc.specific_force[2], -af.g, 1e-9);
  CHECK(fabs(mc.x.p[2]) < 1e-9 && rs_v3_norm(mc.x.w) < 1e-12);
  /* rotors follow a throttle step with the time constant T_m */
  rs_mc_set_throttle_all(&mc, 0.7);
  double w_inf = rs_airframe_rotor_speed(&af, 0.7), w0 = mc.x.rotor[0];
  rs_mc_step(&mc, af.T_m);
  CHECK_NEAR((mc.x.rotor[0] - w0) / (w_inf - w0), 1.0 - exp(-1.0), 1e-6);
}

static void test_gyroscopic_torque(void) {
  /* unbalanced rotor spin (sum spin_i w_i = W) and a roll rate p give
   * a pitch acceleration -J_RP W p / Jyy (G_a = J_RP W (w x e3)) */
  rs_airframe af;
  rs_airframe_default(&af);
  af.c_T = 1e-12; /* no thrust moments to mix in */
  af.c_M = 0;
  af.drag = 0;
  rs_multicopter mc;
  rs_mc_init(&mc, &af);
  for (int i = 0; i < 4; i++) {
    mc.x.rotor[i] = af.rotor[i].spin > 0 ? 800.0 : 200.0;
    mc.throttle[i] = (mc.x.rotor[i] - af.w_b) / af.C_R; /* steady */
  }
  double W = 2 * 800.0 - 2 * 200.0;
  mc.x.w[0] = 0.5;
  double h = 1e-4;
  rs_mc_step(&mc, h);
  CHECK_NEAR(mc.x.w[1] / h, -af.J_RP * W * 0.5 / af.J[1], 1e-3 * fabs(af.J_RP * W * 0.5 / af.J[1]));
}

static void test_ground(void) {
  rs_airframe af;
  rs_airframe_default(&af);
  rs_multicopter mc;
  rs_mc_init(&mc, &af);
  mc.ground = true;
  rs_mc_set_throttle_all(&mc, 0.2);
  rs_mc_step(&mc, 2.0);
  CHECK(mc.on_ground && mc.x.p[2] == 0.0);
  CHECK_NEAR(mc.specific_force[2], -af.g, 1e-9);
  rs_mc_set_throttle_all(&mc, 0.8); /* take off */
  rs_mc_step(&mc, 2.0);
  CHECK(!mc.on_ground && mc.x.p[2] < -1.0);
}

static void test_controller_steps(void) {
  rs_flight f;
  CHECK(rs_flight_init(&f, NULL));
  rs_flight_set_manoeuvre(&f, RS_MANOEUVRE_MANUAL, NULL);
  rs_setpoint sp = {0};
  rs_setpoint_attitude(&sp, 20 * RS_DEG, -10 * RS_DEG, 60 * RS_DEG);
  sp.hold_altitude = true;
  sp.z = f.mc.x.p[2];
  rs_flight_set_setpoint(&f, &sp);
  rs_flight_step(&f, 4.0);
  double qi[4], e[4];
  rs_q_conj(qi, sp.q);
  rs_q_mul(e, f.mc.x.q, qi);
  CHECK(rs_q_angle(e) < 0.5 * RS_DEG);
  CHECK(fabs(f.mc.x.p[2] - sp.z) < 0.3); /* altitude held through the tilt */
  /* the step manoeuvre keeps the vehicle near its start (position hold) */
  CHECK(rs_flight_init(&f, NULL));
  rs_flight_set_manoeuvre(&f, RS_MANOEUVRE_ATTITUDE_STEPS, NULL);
  double maxtilt = 0, maxdist = 0;
  for (int i = 0; i < 6000; i++) {
    rs_flight_step(&f, 0.01);
    rs_flight_truth tr;
    rs_flight_truth_get(&f, &tr);
    double tilt = acos(fmin(1.0, cos(tr.roll) * cos(tr.pitch)));
    maxtilt = fmax(maxtilt, tilt);
    maxdist = fmax(maxdist, hypot(tr.p[0], tr.p[1]));
  }
  CHECK(maxtilt > 8 * RS_DEG && maxtilt < 30 * RS_DEG);
  CHECK(maxdist < 3.0);
}

/* rs_flight_truth_at: forward steps, the recent past interpolated, older
 * instants refused. */
static void test_truth_at(void) {
  rs_flight f;
  CHECK(rs_flight_init(&f, NULL));
  rs_flight_set_manoeuvre(&f, RS_MANOEUVRE_ATTITUDE_STEPS, NULL);
  rs_flight_truth a, b, c;
  CHECK(rs_flight_truth_at(&f, 8.1234, &a)); /* in the first roll doublet */
  CHECK_NEAR(a.t, 8.1234, 1e-9);
  CHECK(rs_flight_truth_at(&f, 8.2, &b));
  CHECK(rs_flight_truth_at(&f, 8.1234, &c)); /* back again: interpolated */
  double qi[4], e[4];
  rs_q_conj(qi, a.q);
  rs_q_mul(e, c.q, qi);
  CHECK(rs_q_angle(e) < 1e-5);
  CHECK_NEAR(c.w[0], a.w[0], 2e-3);
  CHECK_NEAR(c.specific_force[2], a.specific_force[2], 2e-3);
  CHECK(fabs(b.roll) > 1 * RS_DEG);        /* it did move */
  CHECK(!rs_flight_truth_at(&f, 7.0, &c)); /* beyond the kept history */
}

int main(void) {
  test_truth_at();
  test_constant_rotation();
  test_torque_free_tumble();
  test_free_fall_and_drag();
  test_hover_specific_force();
  test_gyroscopic_torque();
  test_ground();
  test_controller_steps();
  CHECK_DONE();
}
