/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * A multicopter airframe: mass, inertia, rotor layout and propulsor
 * constants (seed 000, the RflySim lesson 06 model; docs/model.md lists
 * where each default comes from and the JSON file format).
 *
 * Rotor i sits at arm length d_i, at angle phi_i from the body x axis
 * towards y, and spins so that its drag torque on the body is
 * spin_i * c_M * w_i^2 about body z (spin +1: counter-clockwise seen from
 * above). Control effectiveness (seed 000, n rotors):
 *
 *   f     = sum c_T w_i^2
 *   tau_x = sum -d_i c_T sin(phi_i) w_i^2
 *   tau_y = sum  d_i c_T cos(phi_i) w_i^2
 *   tau_z = sum spin_i c_M w_i^2
 *
 * Propulsor: w_i = (C_R sigma_i + w_b) / (T_m s + 1), sigma_i clamped to
 * [throttle_min, throttle_max] and the steady speed to >= 0.
 */
#pragma once

#include <stdbool.h>
#include <stddef.h>

#include "rs_error.h"
#include "rs_strbuf.h"

#define RS_ROTORS_MAX 12

typedef enum { RS_AIRFRAME_PLUS, RS_AIRFRAME_X, RS_AIRFRAME_CUSTOM } rs_airframe_frame;

typedef struct {
  double angle; /* rad, arm direction from body x towards body y */
  double arm;   /* m, from the centre of mass */
  int spin;     /* +1 counter-clockwise seen from above, -1 clockwise */
} rs_rotor;

typedef struct {
  char name[64];
  double mass; /* kg */
  double g;    /* m/s^2 */
  double J[3]; /* kg m^2, principal moments Jxx, Jyy, Jzz */
  rs_airframe_frame frame;
  int n_rotors;
  double arm; /* m, for the plus and X layouts */
  rs_rotor rotor[RS_ROTORS_MAX];
  double c_T;         /* N / (rad/s)^2 */
  double c_M;         /* N m / (rad/s)^2 */
  double C_R;         /* rad/s per unit throttle */
  double w_b;         /* rad/s, throttle-to-speed offset */
  double T_m;         /* s, motor time constant */
  double J_RP;        /* kg m^2, rotor and propeller inertia */
  double drag;        /* N s/m, linear drag on the velocity */
  double drag_moment; /* N m s/rad, rotational damping */
  double throttle_min, throttle_max;
} rs_airframe;

/* The lesson's quadcopter in X configuration (seed 000). */
void rs_airframe_default(rs_airframe *af);

/* Lay out n rotors evenly as a plus (first arm on body x) or X (first arm
 * half a step clockwise of x) frame. For n = 4 this is the seed's numbering:
 * plus 1 front, 2 right, 3 rear, 4 left, spins +,-,+,-; X 1 front-right,
 * 2 rear-left, 3 front-left, 4 rear-right, spins +,+,-,-. Other n: numbered
 * clockwise seen from above, spins alternating from +1. Returns false if n
 * is out of range (2..RS_ROTORS_MAX) or the kind is RS_AIRFRAME_CUSTOM. */
bool rs_airframe_layout(rs_airframe *af, rs_airframe_frame kind, int n, double arm);

/* Thrust and moments [f, tau_x, tau_y, tau_z] from rotor speeds (rad/s). */
void rs_airframe_effectiveness(const rs_airframe *af, const double w[], double out[4]);
/* The 4 x n effectiveness matrix M (row major, n = af->n_rotors) with
 * [f, tau] = M [w_1^2 ... w_n^2]. */
void rs_airframe_matrix(const rs_airframe *af, double *M);

/* Steady rotor speed for throttle sigma (clamped), rad/s. */
double rs_airframe_rotor_speed(const rs_airframe *af, double sigma);
/* Hover: every rotor at w* = sqrt(m g / (n c_T)), throttle (w* - w_b) / C_R. */
double rs_airframe_hover_speed(const rs_airframe *af);
double rs_airframe_hover_throttle(const rs_airframe *af);

/* Check an airframe for values that cannot fly; false with err (may be
 * NULL) filled: RS_ERR_INVALID and a sentence naming the field. */
bool rs_airframe_check(const rs_airframe *af, rs_error *err);

const char *rs_airframe_frame_name(rs_airframe_frame kind);

/* ---- the airframe file (JSON; docs/model.md has the schema) ------------- */

/* Parse an airframe file over the lesson's defaults: keys absent from the
 * file keep the default value (absent_mask gets bit k for each key of
 * rs_airframe_json_keys that was absent, when not NULL). Unknown keys, wrong
 * types and values rs_airframe_check rejects are errors: returns false
 * with err filled (line and column for syntax errors), messages starting
 * "airframe: ". */
bool rs_airframe_from_json(const char *text, size_t len, rs_airframe *af, unsigned *absent_mask,
                           rs_error *err);
/* Write af as an airframe file (pretty JSON). Returns false only when out
 * of memory. */
bool rs_airframe_to_json(const rs_airframe *af, rs_strbuf *out);
/* The keys the file may hold, NULL-terminated (for messages and docs). */
extern const char *const rs_airframe_json_keys[];
/* Of the keys a file left out (absent_mask of rs_airframe_from_json), those
 * whose lesson default the airframe now flies with: not the bookkeeping
 * (format, version, name), and only the layout keys the layout reads (an
 * explicit "rotors" list replaces "frame", "rotor_count" and "arm_m";
 * without one, x and plus frames have no use for "rotors"). */
unsigned rs_airframe_defaulted_keys(unsigned absent_mask);
