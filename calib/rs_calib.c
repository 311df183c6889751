/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs_calib.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

void rs_calib_text_add(rs_calib_text *t, const char *fmt, ...) {
  if (t->n >= RS_CALIB_MAX_REASONS)
    return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(t->text[t->n], RS_CALIB_REASON_LEN, fmt, ap);
  va_end(ap);
  t->n++;
}

void rs_calib_init(rs_calib *c, rs_calib_kind kind) {
  memset(c, 0, sizeof *c);
  c->kind = kind;
  c->axes = rs_axes_identity();
  for (int i = 0; i < 3; i++) {
    c->matrix[i][i] = 1;
    c->alignment[i][i] = 1;
    c->noise_rms[i] = NAN;
  }
  c->alignment_deg = NAN;
  c->reference = NAN;
  c->inclination_deg = NAN;
  c->residual_rms_pct = NAN;
  c->coverage_pct = NAN;
  c->wobble_pct = NAN;
  c->axis_ratio = NAN;
  c->condition = NAN;
}

void rs_calib_apply(const rs_calib *c, const double raw[3], double out[3]) {
  double d[3] = {raw[0] - c->offset[0], raw[1] - c->offset[1], raw[2] - c->offset[2]}, m[3];
  for (int i = 0; i < 3; i++)
    m[i] = c->matrix[i][0] * d[0] + c->matrix[i][1] * d[1] + c->matrix[i][2] * d[2];
  for (int i = 0; i < 3; i++)
    out[i] = c->alignment[i][0] * m[0] + c->alignment[i][1] * m[1] + c->alignment[i][2] * m[2];
}

void rs_calib_apply_sensor(const rs_calib *c, const double sensor[3], double out[3]) {
  double body[3];
  rs_axes_apply(&c->axes, sensor, body);
  rs_calib_apply(c, body, out);
}

const char *rs_calib_kind_name(rs_calib_kind k) {
  switch (k) {
  case RS_CALIB_MAG: return "mag";
  case RS_CALIB_ACCEL: return "accel";
  case RS_CALIB_GYRO: return "gyro";
  }
  return "mag";
}

bool rs_calib_kind_parse(const char *name, rs_calib_kind *out) {
  for (int k = 0; k < 3; k++)
    if (name && !strcmp(name, rs_calib_kind_name((rs_calib_kind)k))) {
      *out = (rs_calib_kind)k;
      return true;
    }
  return false;
}
