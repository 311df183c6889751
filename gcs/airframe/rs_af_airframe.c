/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs_af_airframe.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "rs_af_private.h"
#include "rs_json.h"

#define LESSON_G 9.8 /* the lesson's (and the model's default) gravity */

const char *rs_af_origin_name(rs_af_origin o) {
  switch (o) {
  case RS_AF_FROM_FITS: return "fit";
  case RS_AF_FROM_PARTS: return "parts file";
  case RS_AF_FROM_DEFAULT: break;
  }
  return "lesson default";
}

void rs_af_lesson_propulsion(rs_af_propulsion *p) {
  rs_af_propulsion_init(p);
  p->value[RS_AF_P_C_R] = 1148.0;
  p->value[RS_AF_P_OMEGA_B] = -141.4;
  p->value[RS_AF_P_C_T] = 1.105e-5;
  p->value[RS_AF_P_C_M] = 1.779e-7;
  p->value[RS_AF_P_T_M] = 0.062;
  p->value[RS_AF_P_J_RP] = 1.287e-4;
}

rs_af_status rs_af_airframe_build(const rs_af_parts_file *parts, const rs_af_propulsion *fitted,
                                  rs_af_airframe *out, rs_af_error *err) {
  memset(out, 0, sizeof *out);
  rs_af_status st = rs_af_inertia_compute(&parts->parts, &out->inertia, err);
  if (st != RS_AF_OK)
    return st;
  snprintf(out->name, sizeof out->name, "%s", parts->name);
  out->frame = parts->parts.frame;
  out->rotors = parts->parts.rotors;
  out->arm = out->inertia.arm_length;
  out->mass = out->inertia.mass;
  memcpy(out->J, out->inertia.J, sizeof out->J);

  rs_af_propulsion lesson;
  rs_af_lesson_propulsion(&lesson);
  for (int k = 0; k < RS_AF_PARAMS; k++) {
    double f = fitted ? fitted->value[k] : NAN, p = parts->propulsion.value[k];
    if (!isnan(f) && !isnan(p))
      return rs_af_fail(err, RS_AF_ERR_OPTION,
                        "%s is both fitted (%.6g) and set in the parts file (%.6g): keep one",
                        rs_af_param_name((rs_af_param)k), f, p);
    if (!isnan(f)) {
      out->prop.value[k] = f;
      out->prop.se[k] = fitted->se[k];
      out->origin[k] = RS_AF_FROM_FITS;
    } else if (!isnan(p)) {
      out->prop.value[k] = p;
      out->prop.se[k] = NAN;
      out->origin[k] = RS_AF_FROM_PARTS;
    } else {
      out->prop.value[k] = lesson.value[k];
      out->prop.se[k] = NAN;
      out->origin[k] = RS_AF_FROM_DEFAULT;
    }
  }
  const double *v = out->prop.value;
  if (!(v[RS_AF_P_C_R] > 0.0) || !(v[RS_AF_P_C_T] > 0.0) || !(v[RS_AF_P_C_M] > 0.0) ||
      !(v[RS_AF_P_T_M] > 0.0) || !(v[RS_AF_P_J_RP] >= 0.0) || !isfinite(v[RS_AF_P_OMEGA_B]))
    return rs_af_fail(err, RS_AF_ERR_RANGE,
                      "C_R, c_T, c_M and T_m must be positive, J_RP not negative and omega_b a "
                      "number (got %.6g, %.6g, %.6g, %.6g, %.6g, %.6g)",
                      v[RS_AF_P_C_R], v[RS_AF_P_C_T], v[RS_AF_P_C_M], v[RS_AF_P_T_M],
                      v[RS_AF_P_J_RP], v[RS_AF_P_OMEGA_B]);
  double w_hover = sqrt(out->mass * LESSON_G / (out->rotors * v[RS_AF_P_C_T]));
  out->hover_throttle = (w_hover - v[RS_AF_P_OMEGA_B]) / v[RS_AF_P_C_R];
  if (!(out->hover_throttle < 1.0))
    return rs_af_fail(err, RS_AF_ERR_RANGE,
                      "this airframe cannot hover: %.4g kg needs %.4g rad/s per rotor, throttle "
                      "%.3g at full C_R; check the masses (units?) and c_T",
                      out->mass, w_hover, out->hover_throttle);
  return RS_AF_OK;
}

bool rs_af_airframe_write(rs_strbuf *out, const rs_af_airframe *af) {
  rs_json_writer w;
  rs_json_writer_init(&w, out, true);
  rs_json_begin_object(&w);
  rs_json_key(&w, "name");
  rs_json_write_string(&w, af->name);
  rs_json_key(&w, "mass");
  rs_json_write_number(&w, af->mass);
  rs_json_key(&w, "J");
  rs_json_write_numbers(&w, af->J, 3);
  rs_json_key(&w, "frame");
  rs_json_write_string(&w, rs_af_frame_name(af->frame));
  rs_json_key(&w, "rotors");
  rs_json_write_int(&w, af->rotors);
  rs_json_key(&w, "arm");
  rs_json_write_number(&w, af->arm);
  static const char *const keys[RS_AF_PARAMS] = {"C_R", "w_b", "c_T", "c_M", "T_m", "J_RP"};
  for (int k = 0; k < RS_AF_PARAMS; k++) {
    rs_json_key(&w, keys[k]);
    rs_json_write_number(&w, af->prop.value[k]);
  }
  rs_json_end_object(&w);
  return rs_json_writer_finish(&w);
}
