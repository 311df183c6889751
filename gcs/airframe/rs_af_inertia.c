/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs_af_inertia.h"

#include <math.h>
#include <string.h>
#include <strings.h>

#include "rs_af_private.h"

const char *rs_af_frame_name(rs_af_frame f) { return f == RS_AF_FRAME_PLUS ? "plus" : "x"; }

bool rs_af_frame_parse(const char *s, rs_af_frame *out) {
  if (!strcasecmp(s, "plus") || !strcmp(s, "+")) {
    *out = RS_AF_FRAME_PLUS;
    return true;
  }
  if (!strcasecmp(s, "x")) {
    *out = RS_AF_FRAME_X;
    return true;
  }
  return false;
}

/*
 * A body of mass m on an arm at angle phi from body x, its centre at
 * distance rho from the vehicle's centre, with central moments Ia about the
 * axis along the arm, Ic about the horizontal axis across the arm and Iz
 * about the vertical: rotate the central inertia into body axes and move it
 * by the parallel-axis theorem (offset (rho cos phi, rho sin phi, 0)).
 */
static void add_on_arm(rs_af_share *s, double m, double rho, double phi, double Ia, double Ic,
                       double Iz) {
  double c = cos(phi), sn = sin(phi);
  s->mass += m;
  s->J[0] += Ia * c * c + Ic * sn * sn + m * rho * rho * sn * sn;
  s->J[1] += Ia * sn * sn + Ic * c * c + m * rho * rho * c * c;
  s->J[2] += Iz + m * rho * rho;
}

static bool bad(double v, bool may_be_zero) {
  return !isfinite(v) || v < 0.0 || (!may_be_zero && v == 0.0);
}

rs_af_status rs_af_inertia_compute(const rs_af_parts *p, rs_af_inertia *out, rs_error *err) {
  memset(out, 0, sizeof *out);
  if (p->rotors < 3 || p->rotors > 12)
    return rs_af_fail(err, RS_AF_ERR_RANGE,
                      "a frame needs 3 to 12 rotors (got %u); a symmetric frame is assumed",
                      p->rotors);
  struct {
    double v;
    const char *name;
    bool zero_ok;
  } checks[] = {
      {p->motor.mass, "motor mass", false},    {p->motor.distance, "motor distance", false},
      {p->motor.height, "motor height", true}, {p->motor.radius, "motor radius", true},
      {p->esc.mass, "ESC mass", true},         {p->esc.width, "ESC width", true},
      {p->esc.length, "ESC length", true},     {p->esc.height, "ESC height", true},
      {p->esc.distance, "ESC distance", true}, {p->hub.mass, "hub mass", false},
      {p->hub.radius, "hub radius", true},     {p->hub.height, "hub height", true},
      {p->arm.mass, "arm mass", true},         {p->arm.radius, "arm radius", true},
      {p->arm.length, "arm length", true},
  };
  for (size_t i = 0; i < sizeof checks / sizeof checks[0]; i++)
    if (bad(checks[i].v, checks[i].zero_ok))
      return rs_af_fail(err, RS_AF_ERR_RANGE, "the %s must be a %s number (got %.6g)",
                        checks[i].name, checks[i].zero_ok ? "non-negative" : "positive",
                        checks[i].v);
  if (p->arm.mass > 0.0 && !(p->arm.length > 0.0))
    return rs_af_fail(err, RS_AF_ERR_RANGE, "the arms have a mass but no length");

  double step = 2.0 * 3.14159265358979323846 / p->rotors;
  double offset = p->frame == RS_AF_FRAME_X ? step / 2.0 : 0.0;
  for (unsigned i = 0; i < p->rotors; i++) {
    double phi = offset + step * i;
    /* motor: solid cylinder, axis vertical */
    double m = p->motor.mass, r = p->motor.radius, h = p->motor.height;
    double side = m * (3.0 * r * r + h * h) / 12.0;
    add_on_arm(&out->motors, m, p->motor.distance, phi, side, side, 0.5 * m * r * r);
    /* ESC: box of width a (across), length b (along), height c */
    m = p->esc.mass;
    if (m > 0.0) {
      double a = p->esc.width, b = p->esc.length, c = p->esc.height;
      add_on_arm(&out->escs, m, p->esc.distance, phi, m * (a * a + c * c) / 12.0,
                 m * (b * b + c * c) / 12.0, m * (a * a + b * b) / 12.0);
    }
    /* arm: solid rod along the arm, from the hub's edge */
    m = p->arm.mass;
    if (m > 0.0) {
      double ra = p->arm.radius, L = p->arm.length;
      double across = m * (3.0 * ra * ra + L * L) / 12.0;
      add_on_arm(&out->arms, m, p->hub.radius + L / 2.0, phi, 0.5 * m * ra * ra, across, across);
    }
  }
  /* hub: solid cylinder on the vertical axis through the centre */
  double mh = p->hub.mass, R = p->hub.radius, H = p->hub.height;
  out->hub.mass = mh;
  out->hub.J[0] = out->hub.J[1] = mh * (3.0 * R * R + H * H) / 12.0;
  out->hub.J[2] = 0.5 * mh * R * R;

  const rs_af_share *all[4] = {&out->motors, &out->escs, &out->hub, &out->arms};
  for (int k = 0; k < 4; k++) {
    out->mass += all[k]->mass;
    for (int a = 0; a < 3; a++)
      out->J[a] += all[k]->J[a];
  }
  out->arm_length = p->motor.distance;
  return RS_AF_OK;
}
