/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs_axes.h"

#include <stdio.h>
#include <string.h>

rs_axes rs_axes_identity(void) { return (rs_axes){{0, 1, 2}, {1, 1, 1}}; }

void rs_axes_default(rs_axes *a) { *a = (rs_axes){{0, 1, 2}, {1, -1, -1}}; }

static bool say(rs_error *err, const char *spec, const char *what) {
  return rs_error_set(err, RS_ERR_SYNTAX,
                      "bad axis mapping '%.40s': %s (write three of x, y, z with signs, "
                      "such as x,-y,-z)",
                      spec, what);
}

bool rs_axes_parse(const char *spec, rs_axes *out, rs_error *err) {
  if (!spec)
    spec = "";
  rs_axes a;
  bool used[3] = {false, false, false};
  const char *p = spec;
  for (int i = 0; i < 3; i++) {
    while (*p == ' ' || *p == '\t')
      p++;
    int sign = 1;
    if (*p == '+' || *p == '-') {
      sign = *p == '-' ? -1 : 1;
      p++;
      while (*p == ' ' || *p == '\t')
        p++;
    }
    char c = *p;
    int axis = (c == 'x' || c == 'X')   ? 0
               : (c == 'y' || c == 'Y') ? 1
               : (c == 'z' || c == 'Z') ? 2
                                        : -1;
    if (axis < 0) {
      char what[64];
      if (c == '\0' || c == ',')
        snprintf(what, sizeof what, "item %d is missing an axis", i + 1);
      else
        snprintf(what, sizeof what, "item %d is not x, y or z", i + 1);
      return say(err, spec, what);
    }
    if (used[axis]) {
      char what[64];
      snprintf(what, sizeof what, "axis '%c' is used twice", "xyz"[axis]);
      return say(err, spec, what);
    }
    used[axis] = true;
    a.axis[i] = (int8_t)axis;
    a.sign[i] = (int8_t)sign;
    p++;
    while (*p == ' ' || *p == '\t')
      p++;
    if (i < 2) {
      if (*p != ',') {
        return say(err, spec, "expected three items separated by commas");
      }
      p++;
    }
  }
  if (*p != '\0') {
    return say(err, spec, "there is text after the third item");
  }
  *out = a;
  return true;
}

void rs_axes_format(const rs_axes *a, char *out, size_t cap) {
  char buf[RS_AXES_SPEC_LEN];
  size_t o = 0;
  for (int i = 0; i < 3; i++) {
    if (i)
      buf[o++] = ',';
    if (a->sign[i] < 0)
      buf[o++] = '-';
    buf[o++] = "xyz"[(a->axis[i] % 3 + 3) % 3];
  }
  buf[o] = '\0';
  if (cap)
    snprintf(out, cap, "%s", buf);
}

void rs_axes_apply(const rs_axes *a, const double in[3], double out[3]) {
  double t[3];
  for (int i = 0; i < 3; i++)
    t[i] = a->sign[i] * in[a->axis[i]];
  memcpy(out, t, sizeof t);
}

rs_axes rs_axes_compose(const rs_axes *first, const rs_axes *then) {
  /* out[i] = then.sign[i] * mid[then.axis[i]],
   * mid[j] = first.sign[j] * in[first.axis[j]] */
  rs_axes c;
  for (int i = 0; i < 3; i++) {
    int j = then->axis[i];
    c.axis[i] = first->axis[j];
    c.sign[i] = (int8_t)(then->sign[i] * first->sign[j]);
  }
  return c;
}

rs_axes rs_axes_invert(const rs_axes *a) {
  /* out[i] = s_i in[axis_i]  =>  in[axis_i] = s_i out[i] */
  rs_axes inv;
  for (int i = 0; i < 3; i++) {
    inv.axis[a->axis[i]] = (int8_t)i;
    inv.sign[a->axis[i]] = a->sign[i];
  }
  return inv;
}

void rs_axes_matrix(const rs_axes *a, double m[3][3]) {
  memset(m, 0, 9 * sizeof(double));
  for (int i = 0; i < 3; i++)
    m[i][a->axis[i]] = a->sign[i];
}

int rs_axes_det(const rs_axes *a) {
  /* permutation parity times the product of the signs */
  int inversions = 0;
  for (int i = 0; i < 3; i++)
    for (int j = i + 1; j < 3; j++)
      inversions += a->axis[i] > a->axis[j];
  int d = inversions % 2 ? -1 : 1;
  for (int i = 0; i < 3; i++)
    d *= a->sign[i];
  return d;
}

bool rs_axes_equal(const rs_axes *a, const rs_axes *b) {
  for (int i = 0; i < 3; i++)
    if (a->axis[i] != b->axis[i] || a->sign[i] != b->sign[i])
      return -1;
  return true;
}
