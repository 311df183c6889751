/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The parts file (JSON) to rs_af_parts, converting g/cm or oz/in to SI. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "rs_af_io.h"
#include "rs_af_private.h"
#include "rs_json.h"

static const char *const param_names[RS_AF_PARAMS] = {"C_R", "omega_b", "c_T",
                                                      "c_M", "T_m",     "J_RP"};
static const char *const param_units[RS_AF_PARAMS] = {"rad/s",         "rad/s", "N/(rad/s)^2",
                                                      "N m/(rad/s)^2", "s",     "kg m^2"};

const char *rs_af_param_name(rs_af_param p) {
  return (unsigned)p < RS_AF_PARAMS ? param_names[p] : "unknown";
}
const char *rs_af_param_unit(rs_af_param p) {
  return (unsigned)p < RS_AF_PARAMS ? param_units[p] : "";
}

void rs_af_propulsion_init(rs_af_propulsion *p) {
  for (int k = 0; k < RS_AF_PARAMS; k++)
    p->value[k] = p->se[k] = NAN;
}

/* Every key of object o must be one of keys[] (a typo must not pass as an
 * absent value). */
static rs_af_status only_keys(const rs_json *o, const char *where, const char *const *keys,
                              rs_error *err) {
  for (size_t i = 0; i < rs_json_count(o); i++) {
    const char *k = rs_json_key_at(o, i);
    bool known = false;
    for (const char *const *q = keys; *q; q++)
      known |= !strcmp(*q, k);
    if (!known) {
      char list[200] = "";
      for (const char *const *q = keys; *q; q++) {
        size_t used = strlen(list);
        snprintf(list + used, sizeof list - used, "%s%s", q == keys ? "" : ", ", *q);
      }
      return rs_af_fail(err, RS_AF_ERR_OPTION, "%s%s\"%s\" is not a known key; known: %s", where,
                        *where ? ": " : "", k, list);
    }
  }
  return RS_AF_OK;
}

/* A number member: required or not (NaN when absent and optional), times scale. */
static rs_af_status number(const rs_json *o, const char *obj, const char *key, bool required,
                           double scale, double *out, rs_error *err) {
  const rs_json *v = rs_json_get(o, key);
  if (!v) {
    *out = NAN;
    if (required)
      return rs_af_fail(err, RS_AF_ERR_MISSING, "the parts file has no %s%s%s", obj,
                        *obj ? "." : "", key);
    return RS_AF_OK;
  }
  double d;
  if (!rs_json_number(v, &d))
    return rs_af_fail(err, RS_AF_ERR_OPTION, "%s%s%s must be a number, not %s", obj,
                      *obj ? "." : "", key, rs_json_type_name(rs_json_type_of(v)));
  *out = d * scale;
  return RS_AF_OK;
}

typedef struct {
  double mass, length;
  const char *mass_unit, *length_unit;
} unit_system;

static rs_af_status section(const rs_json *root, const char *name, bool required,
                            const char *const *keys, const bool *key_required, const bool *is_mass,
                            const unit_system *u, double *out, rs_error *err) {
  const rs_json *o = rs_json_get(root, name);
  size_t nk = 0;
  while (keys[nk])
    nk++;
  if (!o) {
    for (size_t k = 0; k < nk; k++)
      out[k] = 0.0;
    if (required)
      return rs_af_fail(err, RS_AF_ERR_MISSING, "the parts file has no \"%s\" section", name);
    return RS_AF_OK;
  }
  if (rs_json_type_of(o) != RS_JSON_OBJECT)
    return rs_af_fail(err, RS_AF_ERR_OPTION, "\"%s\" must be an object of numbers", name);
  rs_af_status st = only_keys(o, name, keys, err);
  for (size_t k = 0; k < nk && st == RS_AF_OK; k++)
    st = number(o, name, keys[k], key_required[k], is_mass[k] ? u->mass : u->length, &out[k], err);
  return st;
}

rs_af_status rs_af_parts_parse(const char *text, size_t len, rs_af_parts_file *out, rs_error *err) {
  memset(out, 0, sizeof *out);
  rs_af_propulsion_init(&out->propulsion);
  out->total_mass = NAN;
  rs_error je;
  rs_json *root = rs_json_parse(text, len, &je);
  if (!root)
    return rs_af_fail_text(err, RS_AF_ERR_OPTION, &je, "the parts file is not valid JSON");
  rs_af_status st = RS_AF_OK;
  static const char *const top[] = {"name", "units", "frame",      "rotors",     "motor",   "esc",
                                    "hub",  "arm",   "total_mass", "propulsion", "comment", NULL};
  if (rs_json_type_of(root) != RS_JSON_OBJECT)
    st = rs_af_fail(err, RS_AF_ERR_OPTION, "the parts file must hold one JSON object");
  else
    st = only_keys(root, "", top, err);

  unit_system u = {1.0, 1.0, "kg", "m"};
  const char *s;
  if (st == RS_AF_OK) {
    s = rs_json_string(rs_json_get(root, "units"), NULL);
    if (!s)
      st = rs_af_fail(err, RS_AF_ERR_MISSING,
                      "the parts file must say its units: \"units\": \"si\" (kg, m), \"g_cm\" "
                      "(g, cm) or \"oz_in\" (oz, in)");
    else if (!strcmp(s, "si"))
      u = (unit_system){1.0, 1.0, "kg", "m"};
    else if (!strcmp(s, "g_cm"))
      u = (unit_system){1e-3, 1e-2, "g", "cm"};
    else if (!strcmp(s, "oz_in"))
      u = (unit_system){0.028349523125, 0.0254, "oz", "in"};
    else
      st = rs_af_fail(err, RS_AF_ERR_OPTION,
                      "units \"%s\" is not one of \"si\", \"g_cm\", \"oz_in\"", s);
  }
  rs_af_parts *p = &out->parts;
  if (st == RS_AF_OK) {
    s = rs_json_string(rs_json_get(root, "frame"), NULL);
    if (!s || !rs_af_frame_parse(s, &p->frame))
      st = rs_af_fail(err, RS_AF_ERR_MISSING,
                      "the parts file needs \"frame\": \"x\" or \"plus\" (plus: the first arm "
                      "points forward along body x)");
  }
  if (st == RS_AF_OK) {
    double n = 4.0;
    const rs_json *r = rs_json_get(root, "rotors");
    if (r && (!rs_json_number(r, &n) || n != floor(n) || n < 3 || n > 12))
      st = rs_af_fail(err, RS_AF_ERR_OPTION, "\"rotors\" must be a whole number from 3 to 12");
    p->rotors = (unsigned)n;
  }
  if (st == RS_AF_OK) {
    size_t n = 0;
    s = rs_json_string(rs_json_get(root, "name"), &n);
    if (s && strlen(s) != n)
      st = rs_af_fail(err, RS_AF_ERR_RANGE,
                      "\"name\" holds a NUL character (\\u0000): a name "
                      "is text; remove it");
    snprintf(out->name, sizeof out->name, "%s", s ? s : "measured");
  }
  /* sections: keys, which are required, which are masses */
  static const char *const motor_k[] = {"mass", "distance", "height", "radius", NULL};
  static const bool motor_req[] = {true, true, true, true}, motor_m[] = {true, false, false, false};
  static const char *const esc_k[] = {"mass", "width", "length", "height", "distance", NULL};
  static const bool esc_req[] = {true, true, true, false, true},
                    esc_m[] = {true, false, false, false, false};
  static const char *const hub_k[] = {"mass", "radius", "height", NULL};
  static const bool hub_req[] = {false, true, true}, hub_m[] = {true, false, false};
  static const char *const arm_k[] = {"mass", "radius", "length", NULL};
  static const bool arm_req[] = {true, true, true}, arm_m[] = {true, false, false};
  double mv[4], ev[5], hv[3], av[3];
  if (st == RS_AF_OK)
    st = section(root, "motor", true, motor_k, motor_req, motor_m, &u, mv, err);
  if (st == RS_AF_OK)
    st = section(root, "esc", false, esc_k, esc_req, esc_m, &u, ev, err);
  if (st == RS_AF_OK)
    st = section(root, "hub", true, hub_k, hub_req, hub_m, &u, hv, err);
  if (st == RS_AF_OK)
    st = section(root, "arm", false, arm_k, arm_req, arm_m, &u, av, err);
  if (st == RS_AF_OK)
    st = number(root, "", "total_mass", false, u.mass, &out->total_mass, err);
  if (st == RS_AF_OK) {
    p->motor.mass = mv[0];
    p->motor.distance = mv[1];
    p->motor.height = mv[2];
    p->motor.radius = mv[3];
    p->esc.mass = ev[0];
    p->esc.width = ev[1];
    p->esc.length = ev[2];
    p->esc.height = isnan(ev[3]) ? 0.0 : ev[3];
    p->esc.distance = ev[4];
    p->hub.radius = hv[1];
    p->hub.height = hv[2];
    p->arm.mass = av[0];
    p->arm.radius = av[1];
    p->arm.length = av[2];
    /* The hub is often weighed as what is left: total minus the parts
     * (the seed's advice). Given both, they must agree. */
    double others = p->rotors * (p->motor.mass + p->esc.mass + p->arm.mass);
    double total = out->total_mass;
    if (isnan(hv[0]) && isnan(total))
      st = rs_af_fail(err, RS_AF_ERR_MISSING,
                      "give hub.mass, or total_mass (the vehicle ready to fly) and the hub is "
                      "what the other parts leave");
    else if (isnan(hv[0]) && !(total > others))
      st = rs_af_fail(err, RS_AF_ERR_RANGE,
                      "total_mass %.6g %s is not more than the motors, ESCs and arms together "
                      "(%.6g %s): check the masses",
                      total / u.mass, u.mass_unit, others / u.mass, u.mass_unit);
    else if (!isnan(hv[0]) && !isnan(total) && fabs(hv[0] + others - total) > 0.02 * total)
      st = rs_af_fail(err, RS_AF_ERR_RANGE,
                      "the parts add up to %.6g %s but total_mass is %.6g %s; correct one of "
                      "them or leave hub.mass out",
                      (hv[0] + others) / u.mass, u.mass_unit, total / u.mass, u.mass_unit);
    else
      p->hub.mass = isnan(hv[0]) ? total - others : hv[0];
  }
  /* propulsion values measured elsewhere, always SI */
  const rs_json *prop = rs_json_get(root, "propulsion");
  if (st == RS_AF_OK && prop) {
    static const char *const pk[] = {"C_R", "omega_b", "c_T", "c_M", "T_m", "J_RP", NULL};
    if (rs_json_type_of(prop) != RS_JSON_OBJECT)
      st = rs_af_fail(err, RS_AF_ERR_OPTION, "\"propulsion\" must be an object of numbers");
    else
      st = only_keys(prop, "propulsion", pk, err);
    for (int k = 0; k < RS_AF_PARAMS && st == RS_AF_OK; k++)
      st = number(prop, "propulsion", pk[k], false, 1.0, &out->propulsion.value[k], err);
  }
  rs_json_free(root);
  return st;
}
