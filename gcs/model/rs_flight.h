/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * A flying multicopter for the emulated board's `flight` scenario and for
 * synthetic test data: the model, its attitude controller and a manoeuvre
 * generator behind one step call.
 *
 *   rs_flight f;
 *   rs_flight_init(&f, NULL);                   the lesson's quadcopter
 *   rs_flight_set_manoeuvre(&f, RS_MANOEUVRE_ATTITUDE_STEPS, NULL);
 *   every tick:  rs_flight_step(&f, dt);  rs_flight_truth_get(&f, &tr);
 *
 * The truth is what ideal sensors would read: tr.w for a gyro, and
 * tr.specific_force for an accelerometer (body frame, m/s^2, (0, 0, -g)
 * in a level hover); tr.q rotates body vectors into NED (for a
 * magnetometer, rotate the earth field by q* into the body).
 */
#pragma once

#include <stdbool.h>

#include "rs_airframe.h"
#include "rs_controller.h"
#include "rs_multicopter.h"

typedef enum {
  RS_MANOEUVRE_HOVER,          /* position, heading and altitude held */
  RS_MANOEUVRE_ATTITUDE_STEPS, /* hover, then repeating roll and pitch
                                  doublets and yaw steps, position held */
  RS_MANOEUVRE_YAW_RATE_STEP,  /* the lesson's yaw-rate step, fixed throttle */
  RS_MANOEUVRE_MANUAL          /* the caller's setpoint (rs_flight_set_setpoint) */
} rs_manoeuvre;

typedef struct {
  double step;     /* rad, roll and pitch step size (default 10 deg) */
  double yaw_step; /* rad, yaw step size (default 45 deg) */
  double hold;     /* s, time on each entry of the sequence (default 3) */
  double doublet;  /* s, each half of a roll or pitch doublet (default 0.5) */
  double settle;   /* s of hover before the steps begin (default 5) */
  double yaw_rate; /* rad/s, the yaw-rate step (default 0.5) */
  double altitude; /* m above the start point held (default 10) */
  double throttle; /* collective of the yaw-rate step; <= 0: hover throttle */
} rs_manoeuvre_params;

/* A past instant, for rs_flight_truth_at. */
typedef struct {
  double t, q[4], w[3], f[3], p[3], v[3];
} rs_flight_past;

#define RS_FLIGHT_HISTORY 128 /* control periods kept (0.256 s at 2 ms) */

typedef struct {
  rs_multicopter mc;
  rs_ctrl ctrl;
  rs_setpoint sp;
  rs_manoeuvre man;
  rs_manoeuvre_params mp;
  double t_man;                           /* s since the manoeuvre began */
  double yaw0;                            /* rad, heading when it began */
  double yaw_sp;                          /* rad, heading held in hover */
  double p_hold[2];                       /* m, NED north and east position held */
  double ctrl_period;                     /* s, controller period (default 2 ms) */
  double ctrl_phase;                      /* s since the last control update */
  rs_flight_past past[RS_FLIGHT_HISTORY]; /* ring of recent instants */
  unsigned past_head, past_count;
} rs_flight;

typedef struct {
  double t;                  /* s */
  double q[4];               /* body -> NED */
  double roll, pitch, yaw;   /* rad, of q */
  double w[3];               /* rad/s, body rates */
  double specific_force[3];  /* m/s^2, body */
  double p[3], v[3], acc[3]; /* NED m, m/s, m/s^2 */
  int n_rotors;
  double throttle[RS_ROTORS_MAX];
  double rotor[RS_ROTORS_MAX]; /* rad/s */
} rs_flight_truth;

void rs_manoeuvre_params_default(rs_manoeuvre_params *p);
/* af NULL: the lesson's airframe. Starts hovering level at the default
 * altitude, heading north. Returns false (with f unusable) if the airframe
 * fails rs_airframe_check. */
bool rs_flight_init(rs_flight *f, const rs_airframe *af);
/* Start a manoeuvre now, holding the current position, altitude and
 * heading; p NULL keeps the parameters in use. */
void rs_flight_set_manoeuvre(rs_flight *f, rs_manoeuvre m, const rs_manoeuvre_params *p);
/* RS_MANOEUVRE_MANUAL: the setpoint to hold from now on. */
void rs_flight_set_setpoint(rs_flight *f, const rs_setpoint *sp);
/* Advance by dt seconds (any dt > 0; the controller runs at its own rate). */
void rs_flight_step(rs_flight *f, double dt);
void rs_flight_truth_get(const rs_flight *f, rs_flight_truth *tr);
/* The truth at time t for callers that ask at any instant (several sensor
 * models, a truth log): a later t steps the flight there; an earlier one
 * within the last RS_FLIGHT_HISTORY control periods is interpolated from
 * the kept instants (attitude by slerp). Fills q, roll/pitch/yaw, w,
 * specific_force, p, v and t. Returns false when t is older than that
 * (the oldest kept instant is given). */
bool rs_flight_truth_at(rs_flight *f, double t, rs_flight_truth *tr);
