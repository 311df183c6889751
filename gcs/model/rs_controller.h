/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * A simple cascaded attitude controller for the multicopter model, in
 * throttle units like the lesson's Simulink controller (so the airframe's
 * inertia and rotor constants show in the response, as the lesson's
 * experiments expect):
 *
 *   attitude error (quaternion) --P--> body rate setpoint
 *   rate error --PID--> roll/pitch/yaw throttle differentials u
 *   sigma_i = collective + mix_i . u     (mix from the rotor layout)
 *
 * The collective is either a fixed throttle (the lesson's open-loop
 * "Throttle command") or an altitude hold around the hover throttle.
 */
#pragma once

#include <stdbool.h>

#include "rs_airframe.h"
#include "rs_multicopter.h"

typedef struct {
  double kp_att[3];   /* rad/s per rad */
  double kp_rate[3];  /* throttle per rad/s */
  double ki_rate[3];  /* throttle per rad */
  double kd_rate[3];  /* throttle per rad/s^2 */
  double rate_max[3]; /* rad/s, bound on the rate setpoint */
  double i_max;       /* throttle, bound on each integral term */
  double kp_alt;      /* throttle per m */
  double kd_alt;      /* throttle per m/s */
  double ki_alt;      /* throttle per m s */
} rs_ctrl_gains;

typedef enum {
  RS_SP_ATTITUDE, /* hold q */
  RS_SP_RATE      /* hold body rates */
} rs_sp_mode;

typedef struct {
  rs_sp_mode mode;
  double q[4];    /* RS_SP_ATTITUDE */
  double rate[3]; /* RS_SP_RATE, rad/s */
  bool hold_altitude;
  double z;        /* m, NED altitude setpoint when holding */
  double throttle; /* collective when not holding altitude */
} rs_setpoint;

typedef struct {
  rs_ctrl_gains g;
  int n;
  double mix[RS_ROTORS_MAX][3];
  double hover_throttle, hover_speed, C_R, w_b; /* feed-forward */
  double throttle_min, throttle_max;
  double integ[3], alt_integ;
  double rate_err_prev[3];
  bool have_prev;
} rs_ctrl;

/* Gains tuned on the lesson's airframe (rs_airframe_default). */
void rs_ctrl_gains_default(rs_ctrl_gains *g);
/* The airframe gives the mixer and the hover feed-forward only; gains NULL
 * takes the defaults. */
void rs_ctrl_init(rs_ctrl *c, const rs_airframe *af, const rs_ctrl_gains *g);
/* One control period: measured attitude, rates, position and velocity in,
 * per-rotor throttle out (n values). */
void rs_ctrl_update(rs_ctrl *c, const rs_setpoint *sp, const rs_mc_state *x, double dt,
                    double throttle[]);
/* Setpoint helpers. */
void rs_setpoint_attitude(rs_setpoint *sp, double roll, double pitch, double yaw);
