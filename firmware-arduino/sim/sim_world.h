/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The truth the emulated sensors measure: a motion scenario (attitude,
 * body rates, specific force as functions of simulated time), the local
 * magnetic field with the rig's hard- and soft-iron distortion, and the
 * geometry the range sensor sees. Functions of time (the flight scenario
 * keeps its model's last seconds), so any part may ask for any recent
 * instant.
 *
 * Frames: body x forward, y right, z down; earth NED. The chips are
 * mounted with chip x forward and chip z up, so a body vector is
 * (chip x, -chip y, -chip z) and back (sim_body_to_chip).
 */
#ifndef SIM_WORLD_H
#define SIM_WORLD_H

#include "rs_maths.h"
#include "sim_scenarios.h"

#define SIM_G 9.80665 /* standard gravity, m/s^2 */

#define SIM_SCENARIO_ENUM_(e, name, what) e,
typedef enum { SIM_SCENARIO_LIST(SIM_SCENARIO_ENUM_) } sim_scenario;
#undef SIM_SCENARIO_ENUM_

typedef enum { SIM_RANGE_FLOOR = 0, SIM_RANGE_WALL } sim_range_target;
typedef enum { SIM_RANGE_AXIS_DOWN = 0, SIM_RANGE_AXIS_FORWARD } sim_range_axis;

struct sim_flight;

typedef struct {
  sim_scenario scenario;
  struct sim_flight *flight;  /* the model flying the flight scenario */
  double flight_alt_m;        /* its hover height above the floor */
  const char *airframe_path;  /* its airframe file, NULL: the lesson's */
  double roll0, pitch0, yaw0; /* initial attitude, rad */
  double settle_s;            /* still for this long before moving */
  double yaw_rate;            /* yaw-sweep mean rate, rad/s */
  double turn_back_s;         /* tumble: back and forth every this many s; 0: onwards */
  /* local field: strength µT, inclination (down positive) and
   * declination (east positive), rad */
  double field_ut, incl, decl;
  /* the magnetometer chip's axes turned against the body's (the
   * accelerometer's) by this rotation vector, rad, body axes: it reads the
   * field as R(mag_misalign)ᵀ m_body; zero by default */
  double mag_misalign[3];
  double hard_iron[3];    /* µT, body frame, added after soft iron */
  double soft_iron[3][3]; /* body frame, identity when undistorted */
  sim_range_target range_target;
  sim_range_axis range_axis;
  double range_dist_m;    /* floor below / wall ahead (north) */
  double range_beam_half; /* rad: beyond this incidence no echo returns */
  double air_temp_c;
} sim_world_cfg;

typedef struct {
  double t;           /* s since power-on */
  double q[4];        /* body -> NED (Hamilton, scalar first) */
  double rate[3];     /* body angular rate, rad/s */
  double f_body[3];   /* specific force, m/s^2, body */
  double mag_body[3]; /* the earth's field in body axes, µT */
  double mag_meas[3]; /* what a magnetometer on the rig sees: distorted */
  double range_m;     /* distance along the sensor axis; < 0: no echo */
} sim_truth;

void sim_world_cfg_default(sim_world_cfg *c);
/* Fills *out for time t (s). */
void sim_world_truth(const sim_world_cfg *c, double t, sim_truth *out);
/* The field in NED, µT. */
void sim_world_field_ned(const sim_world_cfg *c, double out[3]);
/* "static", ...; "?" when s is none of them */
const char *sim_scenario_name(sim_scenario s);
/* -1 when the name is unknown */
int sim_scenario_parse(const char *name);

void sim_body_to_chip(const double body[3], double chip[3]);

#endif
