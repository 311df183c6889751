/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs_af_airframe.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "rs_af_private.h"

const char *rs_af_origin_name(rs_af_origin o) {
  switch (o) {
  case RS_AF_FROM_FITS: return "fit";
  case RS_AF_FROM_PARTS: return "parts file";
  case RS_AF_FROM_DEFAULT: break;
  }
  return "default, not measured";
}

void rs_af_lesson_propulsion(rs_af_propulsion *p) {
  rs_airframe d;
  rs_airframe_default(&d);
  rs_af_propulsion_init(p);
  p->value[RS_AF_P_C_R] = d.C_R;
  p->value[RS_AF_P_OMEGA_B] = d.w_b;
  p->value[RS_AF_P_C_T] = d.c_T;
  p->value[RS_AF_P_C_M] = d.c_M;
  p->value[RS_AF_P_T_M] = d.T_m;
  p->value[RS_AF_P_J_RP] = d.J_RP;
}

rs_af_status rs_af_airframe_build(const rs_af_parts_file *parts, const rs_af_propulsion *fitted,
                                  rs_af_airframe *out, rs_error *err) {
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
  /* the model's airframe: its defaults (g, drag, throttle range), then ours */
  rs_airframe *m = &out->model;
  rs_airframe_default(m);
  snprintf(m->name, sizeof m->name, "%s", out->name);
  m->mass = out->mass;
  memcpy(m->J, out->J, sizeof m->J);
  if (!rs_airframe_layout(m, out->frame == RS_AF_FRAME_PLUS ? RS_AIRFRAME_PLUS : RS_AIRFRAME_X,
                          (int)out->rotors, out->arm))
    return rs_af_fail(err, RS_AF_ERR_RANGE, "the model cannot lay out %u rotors", out->rotors);
  m->C_R = v[RS_AF_P_C_R];
  m->w_b = v[RS_AF_P_OMEGA_B];
  m->c_T = v[RS_AF_P_C_T];
  m->c_M = v[RS_AF_P_C_M];
  m->T_m = v[RS_AF_P_T_M];
  m->J_RP = v[RS_AF_P_J_RP];
  out->hover_throttle = rs_airframe_hover_throttle(m);
  if (!(out->hover_throttle < 1.0))
    return rs_af_fail(err, RS_AF_ERR_RANGE,
                      "this airframe cannot hover: %.4g kg needs %.4g rad/s per rotor, throttle "
                      "%.3g; check the masses (units?) and c_T",
                      out->mass, rs_airframe_hover_speed(m), out->hover_throttle);
  rs_error why;
  if (!rs_airframe_check(m, &why))
    return rs_af_fail(err, RS_AF_ERR_RANGE, "the model refuses this airframe: %s", why.message);
  return RS_AF_OK;
}

/* The model's own writer: the file is whatever the model reads back. */
bool rs_af_airframe_write(rs_strbuf *out, const rs_af_airframe *af) {
  return rs_airframe_to_json(&af->model, out);
}
