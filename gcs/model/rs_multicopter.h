/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The multicopter's rigid-body model (seed 000): propulsor, control
 * effectiveness, rigid body with rotor gyroscopic and reaction torques,
 * translation with gravity, thrust and linear drag, quaternion kinematics.
 * Integrated with fixed-step RK4 (step at most max_step) and the quaternion
 * renormalised after every step.
 *
 *   e_p' = e_v
 *   e_v' = g e3 + R (-f e3) / m - drag e_v / m
 *   q'   = 1/2 q (0, w)
 *   J w' = -w x (J w) + tau + G_a - drag_moment w
 *   G_a  = J_RP (sum spin_i w_i) (w x e3)   (rotor gyroscopic torque)
 *   tau_z also carries the rotors' reaction sum spin_i J_RP w_i'
 *   w_i' = (C_R sigma_i + w_b - w_i) / T_m
 *
 * Frames: NED earth, body x forward, y right, z down; q rotates body
 * vectors into NED.
 */
#pragma once

#include <stdbool.h>

#include "rs_airframe.h"

typedef struct {
  double p[3];                 /* m, NED position */
  double v[3];                 /* m/s, NED velocity */
  double q[4];                 /* attitude, body -> NED */
  double w[3];                 /* rad/s, body rates */
  double rotor[RS_ROTORS_MAX]; /* rad/s, rotor speeds */
} rs_mc_state;

typedef struct {
  rs_airframe af;
  rs_mc_state x;
  double t;                       /* s */
  double throttle[RS_ROTORS_MAX]; /* commands, held over a step */
  double max_step;                /* s, integrator step bound */
  bool ground;                    /* a ground plane at ground_z stops the fall */
  double ground_z;                /* m, NED (down positive) */
  bool on_ground;
  /* of the last step's end */
  double specific_force[3]; /* m/s^2, body: what an accelerometer reads */
  double acc[3];            /* m/s^2, NED acceleration */
} rs_multicopter;

/* At rest at the origin, level, heading north, rotors at hover speed with
 * hover throttle commanded (so it hovers until told otherwise). */
void rs_mc_init(rs_multicopter *mc, const rs_airframe *af);
/* Set every rotor's throttle, or one rotor's. */
void rs_mc_set_throttle_all(rs_multicopter *mc, double sigma);
void rs_mc_set_throttle(rs_multicopter *mc, const double sigma[]);
/* Advance by dt seconds (split into steps of at most max_step). */
void rs_mc_step(rs_multicopter *mc, double dt);
