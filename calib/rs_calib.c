/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs_calib.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

/* A text cut at its end may end in the middle of a UTF-8 character: drop
 * the partial character (a calibration file's long reason was cut so, and
 * written back with a replacement character, it read back different). */
static void cut_partial_utf8(char *s) {
  size_t n = strlen(s), i = n, cont = 0;
  while (i > 0 && cont < 3 && ((unsigned char)s[i - 1] & 0xC0u) == 0x80u) {
    i--;
    cont++;
  }
  if (i == 0)
    return;
  unsigned char lead = (unsigned char)s[i - 1];
  size_t want = lead < 0x80u              ? 1
                : (lead & 0xE0u) == 0xC0u ? 2
                : (lead & 0xF0u) == 0xE0u ? 3
                : (lead & 0xF8u) == 0xF0u ? 4
                                          : 1;
  if (cont + 1 < want)
    s[i - 1] = '\0';
}

void rs_calib_text_add(rs_calib_text *t, const char *fmt, ...) {
  if (t->n >= RS_CALIB_MAX_REASONS)
    return;
  va_list ap;
  va_start(ap, fmt);
  int len = vsnprintf(t->text[t->n], RS_CALIB_REASON_LEN, fmt, ap);
  va_end(ap);
  if (len >= (int)RS_CALIB_REASON_LEN)
    cut_partial_utf8(t->text[t->n]);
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
