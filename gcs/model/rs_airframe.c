/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs_airframe.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "rs_maths.h"

void rs_airframe_default(rs_airframe *af) {
  memset(af, 0, sizeof *af);
  snprintf(af->name, sizeof af->name, "lesson06-quad-x");
  /* seed 000: mass, Jzz, c_T, c_M, C_R, w_b and g = 9.8 as the lesson
   * computes its hover throttle with */
  af->mass = 1.4;
  af->g = 9.8;
  af->c_T = 1.105e-5;
  af->c_M = 1.779e-7;
  af->C_R = 1148.0;
  af->w_b = -141.4;
  af->J[2] = 0.0366;
  /* not in the lesson's text (docs/model.md): Jxx = Jyy from Jzz with the
   * roll/yaw ratio of seed 004's measured frame (0.0457 / 0.0846); the
   * motor time constant of seed 004's identified rotor response; arm,
   * rotor inertia and drag typical of a 450 mm frame */
  af->J[0] = af->J[1] = 0.0366 * 0.0457 / 0.0846;
  af->T_m = 0.062;
  af->J_RP = 1.287e-4;
  af->drag = 0.055;
  af->drag_moment = 0.0;
  af->throttle_min = 0.0;
  af->throttle_max = 1.0;
  rs_airframe_layout(af, RS_AIRFRAME_X, 4, 0.225);
}

bool rs_airframe_layout(rs_airframe *af, rs_airframe_frame kind, int n, double arm) {
  if (n < 2 || n > RS_ROTORS_MAX || kind == RS_AIRFRAME_CUSTOM)
    return false;
  af->frame = kind;
  af->n_rotors = n;
  af->arm = arm;
  if (n == 4) {
    static const double plus_deg[4] = {0, 90, 180, 270}, x_deg[4] = {45, 225, 315, 135};
    static const int plus_spin[4] = {1, -1, 1, -1}, x_spin[4] = {1, 1, -1, -1};
    for (int i = 0; i < 4; i++) {
      af->rotor[i].angle = (kind == RS_AIRFRAME_PLUS ? plus_deg[i] : x_deg[i]) * RS_DEG;
      af->rotor[i].spin = kind == RS_AIRFRAME_PLUS ? plus_spin[i] : x_spin[i];
      af->rotor[i].arm = arm;
    }
    return true;
  }
  double step = 2.0 * RS_PI / n;
  for (int i = 0; i < n; i++) {
    af->rotor[i].angle = i * step + (kind == RS_AIRFRAME_X ? 0.5 * step : 0.0);
    af->rotor[i].spin = (i % 2 == 0) ? 1 : -1;
    af->rotor[i].arm = arm;
  }
  return true;
}

void rs_airframe_matrix(const rs_airframe *af, double *M) {
  int n = af->n_rotors;
  for (int i = 0; i < n; i++) {
    const rs_rotor *r = &af->rotor[i];
    M[0 * n + i] = af->c_T;
    M[1 * n + i] = -r->arm * af->c_T * sin(r->angle);
    M[2 * n + i] = r->arm * af->c_T * cos(r->angle);
    M[3 * n + i] = r->spin * af->c_M;
  }
}

void rs_airframe_effectiveness(const rs_airframe *af, const double w[], double out[4]) {
  out[0] = out[1] = out[2] = out[3] = 0.0;
  for (int i = 0; i < af->n_rotors; i++) {
    const rs_rotor *r = &af->rotor[i];
    double w2 = w[i] * w[i];
    double T = af->c_T * w2;
    out[0] += T;
    out[1] += -r->arm * sin(r->angle) * T;
    out[2] += r->arm * cos(r->angle) * T;
    out[3] += r->spin * af->c_M * w2;
  }
}

double rs_airframe_rotor_speed(const rs_airframe *af, double sigma) {
  if (sigma < af->throttle_min)
    sigma = af->throttle_min;
  if (sigma > af->throttle_max)
    sigma = af->throttle_max;
  double w = af->C_R * sigma + af->w_b;
  return w > 0.0 ? w : 0.0;
}

double rs_airframe_hover_speed(const rs_airframe *af) {
  return sqrt(af->mass * af->g / (af->n_rotors * af->c_T));
}

double rs_airframe_hover_throttle(const rs_airframe *af) {
  return (rs_airframe_hover_speed(af) - af->w_b) / af->C_R;
}

const char *rs_airframe_frame_name(rs_airframe_frame kind) {
  switch (kind) {
  case RS_AIRFRAME_PLUS: return "plus";
  case RS_AIRFRAME_X: return "x";
  case RS_AIRFRAME_CUSTOM: return "custom";
  }
  return "?";
}

static bool fail(rs_error *err, const char *what) {
  return rs_error_set(err, RS_ERR_INVALID, "%s", what);
}

bool rs_airframe_check(const rs_airframe *af, rs_error *err) {
  if (!(af->mass > 0) || !isfinite(af->mass))
    return fail(err, "mass_kg must be a positive number");
  if (!(af->g > 0) || !isfinite(af->g))
    return fail(err, "gravity_m_s2 must be a positive number");
  for (int i = 0; i < 3; i++)
    if (!(af->J[i] > 0) || !isfinite(af->J[i]))
      return fail(err, "inertia_kg_m2 needs three positive moments [Jxx, Jyy, Jzz]");
  if (af->n_rotors < 2 || af->n_rotors > RS_ROTORS_MAX)
    return fail(err, "rotor_count must be between 2 and 12");
  for (int i = 0; i < af->n_rotors; i++) {
    if (!(af->rotor[i].arm > 0) || !isfinite(af->rotor[i].arm) || !isfinite(af->rotor[i].angle))
      return fail(err, "every rotor needs a positive arm_m and a finite angle_deg");
    if (af->rotor[i].spin != 1 && af->rotor[i].spin != -1)
      return fail(err, "rotor spin must be 1 (counter-clockwise from above) or -1");
  }
  if (!(af->c_T > 0) || !isfinite(af->c_T))
    return fail(err, "c_T_N_s2 (thrust coefficient) must be positive");
  if (!(af->c_M >= 0) || !isfinite(af->c_M))
    return fail(err, "c_M_N_m_s2 (torque coefficient) must be zero or positive");
  if (!(af->C_R > 0) || !isfinite(af->C_R))
    return fail(err, "C_R_rad_s (throttle slope) must be positive");
  if (!isfinite(af->w_b))
    return fail(err, "w_b_rad_s (throttle offset) must be a number");
  if (!(af->T_m > 0) || !isfinite(af->T_m))
    return fail(err, "T_m_s (motor time constant) must be positive");
  if (!(af->J_RP >= 0) || !(af->drag >= 0) || !(af->drag_moment >= 0))
    return fail(err, "J_RP_kg_m2, drag_N_s_m and drag_moment_N_m_s must be zero or positive");
  if (!(af->throttle_min >= 0) || !(af->throttle_max <= 1) ||
      !(af->throttle_min < af->throttle_max))
    return fail(err, "throttle_min and throttle_max must satisfy 0 <= min < max <= 1");
  if (rs_airframe_rotor_speed(af, af->throttle_max) <= rs_airframe_hover_speed(af))
    return fail(err, "full throttle does not lift this mass: raise c_T_N_s2 or C_R_rad_s, "
                     "or lower mass_kg");
  return true;
}
