/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rs_af_inertia: total mass and principal moments of inertia of a
 * multicopter from its measured parts, as the seed's modelling form does
 * (003_…): motors as solid cylinders standing on the arms, ESCs as boxes
 * lying on the arms, the hub as a solid cylinder, the arms as solid rods
 * from the hub's edge outwards, each moved to the vehicle's centre by the
 * parallel-axis theorem. The centre of mass is taken at the geometric
 * centre in the plane of the arms (as the seed assumes); vertical offsets
 * between parts are neglected. docs/airframe.md gives the formulas.
 *
 * SI units here (kg, m); the parts file reader converts g/cm.
 */
#pragma once

#include <stdbool.h>
#include <stddef.h>

#include "rs_af_motor.h" /* rs_error */

typedef enum { RS_AF_FRAME_PLUS, RS_AF_FRAME_X } rs_af_frame;

typedef struct {
  unsigned rotors;   /* arms, one motor and one ESC each (4 for a quadcopter) */
  rs_af_frame frame; /* plus: first arm on body x; X: half an arm spacing off it */
  struct {
    double mass;     /* one motor with its propeller */
    double distance; /* from the vehicle's centre to the motor's axis */
    double height;   /* of the motor body above the arm */
    double radius;   /* of the motor body */
  } motor;
  struct {
    double mass;     /* one ESC; 0 when there are none on the arms */
    double width;    /* across the arm */
    double length;   /* along the arm */
    double height;   /* thickness (0: a flat plate) */
    double distance; /* from the vehicle's centre to the ESC's centre */
  } esc;
  struct {
    double mass; /* everything in the centre: battery, controller, frame plates */
    double radius;
    double height;
  } hub;
  struct {
    double mass;   /* one arm alone */
    double radius; /* of the arm as a round rod */
    double length; /* from the hub's edge to its end */
  } arm;
} rs_af_parts;

/* A part group's share of the totals. */
typedef struct {
  double mass;
  double J[3];
} rs_af_share;

typedef struct {
  double mass;       /* kg */
  double J[3];       /* kg m², Jxx, Jyy, Jzz about the centre of mass */
  double arm_length; /* m, motor distance (the model's d) */
  rs_af_share motors, escs, hub, arms;
} rs_af_inertia;

/* Check the parts (positive masses and sizes where needed) and compute. */
rs_af_status rs_af_inertia_compute(const rs_af_parts *parts, rs_af_inertia *out, rs_error *err);

const char *rs_af_frame_name(rs_af_frame f); /* "plus", "x" */
bool rs_af_frame_parse(const char *s, rs_af_frame *out);
