/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The airframe file: a flat JSON object in SI units (docs/model.md). */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "rs_airframe.h"
#include "rs_json.h"
#include "rs_maths.h"

enum {
  K_FORMAT,
  K_VERSION,
  K_NAME,
  K_MASS,
  K_G,
  K_J,
  K_FRAME,
  K_ROTORS,
  K_ARM,
  K_LAYOUT,
  K_C_R,
  K_W_B,
  K_C_T,
  K_C_M,
  K_T_M,
  K_J_RP,
  K_DRAG,
  K_DRAG_MOMENT,
  K_TMIN,
  K_TMAX,
  K_COUNT
};

const char *const rs_airframe_json_keys[] = {
    "format",       "version",      "name",  "mass_kg",    "gravity_m_s2", "inertia_kg_m2",
    "frame",        "rotor_count",  "arm_m", "rotors",     "C_R_rad_s",    "w_b_rad_s",
    "c_T_N_s2",     "c_M_N_m_s2",   "T_m_s", "J_RP_kg_m2", "drag_N_s_m",   "drag_moment_N_m_s",
    "throttle_min", "throttle_max", NULL,
};

unsigned rs_airframe_defaulted_keys(unsigned absent_mask) {
  unsigned m = absent_mask & ~(1u << K_FORMAT | 1u << K_VERSION | 1u << K_NAME);
  if (absent_mask & (1u << K_LAYOUT))
    return m & ~(1u << K_LAYOUT);
  return m & ~(1u << K_FRAME | 1u << K_ROTORS | 1u << K_ARM);
}

#define FORMAT_NAME "rigscope-airframe"

static bool number(const rs_json *v, const char *key, double *out, rs_error *err) {
  if (!rs_json_number(v, out))
    return rs_error_set(err, RS_ERR_INVALID, "airframe: \"%s\" must be a number, not %s", key,
                        rs_json_type_name(rs_json_type_of(v)));
  return true;
}

static bool layout(const rs_json *v, rs_airframe *af, rs_error *err) {
  size_t n = rs_json_count(v);
  if (rs_json_type_of(v) != RS_JSON_ARRAY || n < 2 || n > RS_ROTORS_MAX)
    return rs_error_set(err, RS_ERR_INVALID,
                        "airframe: \"rotors\" must be an array of 2 to 12 rotors, each "
                        "{\"angle_deg\": .., \"arm_m\": .., \"spin\": 1 or -1}");
  for (size_t i = 0; i < n; i++) {
    const rs_json *r = rs_json_at(v, i);
    double a, d, s;
    if (rs_json_type_of(r) != RS_JSON_OBJECT || rs_json_count(r) != 3 ||
        !rs_json_number(rs_json_get(r, "angle_deg"), &a) ||
        !rs_json_number(rs_json_get(r, "arm_m"), &d) || !rs_json_number(rs_json_get(r, "spin"), &s))
      return rs_error_set(err, RS_ERR_INVALID,
                          "airframe: each \"rotors\" entry needs exactly \"angle_deg\", "
                          "\"arm_m\" and \"spin\" as numbers");
    af->rotor[i].angle = a * RS_DEG;
    af->rotor[i].arm = d;
    af->rotor[i].spin = s > 0 ? 1 : -1;
    if (s != 1 && s != -1)
      return rs_error_set(err, RS_ERR_INVALID,
                          "airframe: a rotor's \"spin\" is 1 (counter-clockwise from above) "
                          "or -1");
  }
  af->n_rotors = (int)n;
  af->frame = RS_AIRFRAME_CUSTOM;
  return true;
}

/* Each of the object's keys known, its value in val[key]; the keys given in *seen. */
static bool collect_keys(const rs_json *root, const rs_json **val, unsigned *seen, rs_error *err) {
  if (rs_json_type_of(root) != RS_JSON_OBJECT) {
    rs_error_set(err, RS_ERR_INVALID, "airframe: the file must hold one JSON object, not %s",
                 rs_json_type_name(rs_json_type_of(root)));
    return false;
  }
  for (size_t i = 0; i < rs_json_count(root); i++) {
    const char *key = rs_json_key_at(root, i);
    int k = 0;
    while (rs_airframe_json_keys[k] && strcmp(rs_airframe_json_keys[k], key))
      k++;
    if (!rs_airframe_json_keys[k]) {
      rs_error_set(err, RS_ERR_INVALID,
                   "airframe: unknown key \"%s\" (docs/model.md lists the keys)", key);
      return false;
    }
    val[k] = rs_json_at(root, i);
    *seen |= 1u << k;
  }
  return true;
}

/* The file's format and version (this reader's, when given) and the name. */
static bool read_header(const rs_json **val, rs_airframe *af, rs_error *err) {
  if (val[K_FORMAT]) {
    size_t n;
    const char *f = rs_json_string(val[K_FORMAT], &n);
    if (!f || strcmp(f, FORMAT_NAME)) {
      rs_error_set(err, RS_ERR_INVALID, "airframe: \"format\" must be \"%s\"", FORMAT_NAME);
      return false;
    }
  }
  if (val[K_VERSION]) {
    double v;
    if (!number(val[K_VERSION], "version", &v, err))
      return false;
    if (v != 1) {
      rs_error_set(err, RS_ERR_INVALID, "airframe: this rigscope reads version 1 files");
      return false;
    }
  }
  if (val[K_NAME]) {
    size_t n;
    const char *s = rs_json_string(val[K_NAME], &n);
    if (!s) {
      rs_error_set(err, RS_ERR_INVALID, "airframe: \"name\" must be a string");
      return false;
    }
    if (strlen(s) != n) {
      rs_error_set(err, RS_ERR_INVALID,
                   "airframe: \"name\" holds a NUL character (\\u0000): a name "
                   "is text; remove it");
      return false;
    }
    snprintf(af->name, sizeof af->name, "%s", s);
  }
  return true;
}

/* The scalar parameters and the inertia given. */
static bool read_numbers(const rs_json **val, rs_airframe *af, rs_error *err) {
  struct {
    int key;
    double *dst;
  } nums[] = {
      {K_MASS, &af->mass},         {K_G, &af->g},
      {K_C_R, &af->C_R},           {K_W_B, &af->w_b},
      {K_C_T, &af->c_T},           {K_C_M, &af->c_M},
      {K_T_M, &af->T_m},           {K_J_RP, &af->J_RP},
      {K_DRAG, &af->drag},         {K_DRAG_MOMENT, &af->drag_moment},
      {K_TMIN, &af->throttle_min}, {K_TMAX, &af->throttle_max},
  };
  for (size_t i = 0; i < sizeof nums / sizeof nums[0]; i++)
    if (val[nums[i].key] &&
        !number(val[nums[i].key], rs_airframe_json_keys[nums[i].key], nums[i].dst, err))
      return false;
  if (val[K_J] && !rs_json_numbers(val[K_J], af->J, 3)) {
    rs_error_set(err, RS_ERR_INVALID, "airframe: \"inertia_kg_m2\" must be [Jxx, Jyy, Jzz]");
    return false;
  }
  return true;
}

/* The rotors: an explicit rotor list wins; else frame, rotors and arm. */
static bool read_rotors(const rs_json **val, rs_airframe *af, rs_error *err) {
  rs_airframe_frame kind = af->frame;
  int n = af->n_rotors;
  double arm = af->arm;
  if (val[K_FRAME]) {
    size_t sl;
    const char *s = rs_json_string(val[K_FRAME], &sl);
    if (s && !strcmp(s, "x"))
      kind = RS_AIRFRAME_X;
    else if (s && !strcmp(s, "plus"))
      kind = RS_AIRFRAME_PLUS;
    else if (s && !strcmp(s, "custom"))
      kind = RS_AIRFRAME_CUSTOM;
    else {
      rs_error_set(err, RS_ERR_INVALID, "airframe: \"frame\" is \"x\", \"plus\" or \"custom\"");
      return false;
    }
  }
  if (val[K_ROTORS]) {
    double v;
    if (!number(val[K_ROTORS], "rotor_count", &v, err))
      return false;
    if (v != floor(v) || v < 2 || v > RS_ROTORS_MAX) {
      rs_error_set(err, RS_ERR_INVALID,
                   "airframe: \"rotor_count\" must be a whole number from 2 to 12");
      return false;
    }
    n = (int)v;
  }
  if (val[K_ARM] && !number(val[K_ARM], "arm_m", &arm, err))
    return false;
  if (val[K_LAYOUT]) {
    if (!layout(val[K_LAYOUT], af, err))
      return false;
    if (val[K_ROTORS] && n != af->n_rotors) {
      rs_error_set(err, RS_ERR_INVALID,
                   "airframe: \"rotor_count\" disagrees with the length of \"rotors\"");
      return false;
    }
  } else if (kind == RS_AIRFRAME_CUSTOM) {
    rs_error_set(err, RS_ERR_INVALID, "airframe: a \"custom\" frame needs a \"rotors\" list");
    return false;
  } else if (!rs_airframe_layout(af, kind, n, arm)) {
    rs_error_set(err, RS_ERR_INVALID, "airframe: cannot lay out that frame");
    return false;
  }
  return true;
}

bool rs_airframe_from_json(const char *text, size_t len, rs_airframe *af, unsigned *absent_mask,
                           rs_error *err) {
  rs_error je;
  rs_json *root = rs_json_parse(text, len, &je);
  if (!root) {
    if (err) {
      *err = je; /* its code, line and column */
      rs_error_prefix(err, "airframe");
    }
    return false;
  }
  rs_airframe_default(af);
  unsigned seen = 0;
  const rs_json *val[K_COUNT] = {0};
  bool ok = collect_keys(root, val, &seen, err) && read_header(val, af, err) &&
            read_numbers(val, af, err) && read_rotors(val, af, err);
  if (ok && !rs_airframe_check(af, err)) {
    rs_error_prefix(err, "airframe");
    ok = false;
  }
  if (ok && absent_mask) {
    *absent_mask = 0;
    for (int k = 0; k < K_COUNT; k++)
      if (!(seen & (1u << k)))
        *absent_mask |= 1u << k;
  }
  rs_json_free(root);
  return ok;
}

bool rs_airframe_to_json(const rs_airframe *af, rs_strbuf *out) {
  rs_json_writer w;
  rs_json_writer_init(&w, out, true);
  rs_json_begin_object(&w);
  rs_json_key(&w, "format");
  rs_json_write_string(&w, FORMAT_NAME);
  rs_json_key(&w, "version");
  rs_json_write_int(&w, 1);
  rs_json_key(&w, "name");
  rs_json_write_string(&w, af->name);
  rs_json_key(&w, "mass_kg");
  rs_json_write_number(&w, af->mass);
  rs_json_key(&w, "gravity_m_s2");
  rs_json_write_number(&w, af->g);
  rs_json_key(&w, "inertia_kg_m2");
  rs_json_write_numbers(&w, af->J, 3);
  rs_json_key(&w, "frame");
  rs_json_write_string(&w, rs_airframe_frame_name(af->frame));
  rs_json_key(&w, "rotor_count");
  rs_json_write_int(&w, af->n_rotors);
  if (af->frame == RS_AIRFRAME_CUSTOM) {
    rs_json_key(&w, "rotors");
    rs_json_begin_array(&w);
    for (int i = 0; i < af->n_rotors; i++) {
      rs_json_begin_object(&w);
      rs_json_key(&w, "angle_deg");
      rs_json_write_number(&w, af->rotor[i].angle / RS_DEG);
      rs_json_key(&w, "arm_m");
      rs_json_write_number(&w, af->rotor[i].arm);
      rs_json_key(&w, "spin");
      rs_json_write_int(&w, af->rotor[i].spin);
      rs_json_end_object(&w);
    }
    rs_json_end_array(&w);
  } else {
    rs_json_key(&w, "arm_m");
    rs_json_write_number(&w, af->arm);
  }
  const struct {
    const char *k;
    double v;
  } nums[] = {
      {"c_T_N_s2", af->c_T},
      {"c_M_N_m_s2", af->c_M},
      {"C_R_rad_s", af->C_R},
      {"w_b_rad_s", af->w_b},
      {"T_m_s", af->T_m},
      {"J_RP_kg_m2", af->J_RP},
      {"drag_N_s_m", af->drag},
      {"drag_moment_N_m_s", af->drag_moment},
      {"throttle_min", af->throttle_min},
      {"throttle_max", af->throttle_max},
  };
  for (size_t i = 0; i < sizeof nums / sizeof nums[0]; i++) {
    rs_json_key(&w, nums[i].k);
    rs_json_write_number(&w, nums[i].v);
  }
  rs_json_end_object(&w);
  return rs_json_writer_finish(&w);
}
