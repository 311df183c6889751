/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs_heading.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "rs_angle.h"

void rs_heading_options_default(rs_heading_options *o) {
  o->declination_deg = 0;
  o->max_tilt_deg = 80;
  o->field_tolerance_pct = 15;
  o->inclination_tolerance_deg = 10;
  o->accel_tolerance_pct = 10;
  o->gravity = 0;
}

double rs_heading_wrap_deg(double deg) {
  double w = fmod(deg, 360);
  if (w < 0)
    w += 360;
  if (w >= 360) /* fmod of a tiny negative number can round up to 360 */
    w = 0;
  return w;
}

void rs_heading_compute(const double m[3], const double f[3], double expected_field,
                        double expected_incl, const rs_heading_options *opts, rs_heading *out) {
  rs_heading_options o;
  if (opts)
    o = *opts;
  else
    rs_heading_options_default(&o);
  memset(out, 0, sizeof *out);
  double roll = 0, pitch = 0;
  double fn = f ? sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]) : 0;
  if (f && fn > 0) {
    roll = atan2(-f[1], -f[2]);
    pitch = atan2(f[0], sqrt(f[1] * f[1] + f[2] * f[2]));
    out->tilt_deg = acos(fmax(-1, fmin(1, -f[2] / fn))) / RS_DEG;
    if (o.gravity > 0 && fabs(fn / o.gravity - 1) * 100 > o.accel_tolerance_pct)
      out->flags |= RS_HEADING_ACCEL;
  } else {
    out->flags |= RS_HEADING_LEVEL;
  }
  double cr = cos(roll), sr = sin(roll), cp = cos(pitch), sp = sin(pitch);
  double xh = m[0] * cp + (m[1] * sr + m[2] * cr) * sp;
  double yh = m[1] * cr - m[2] * sr;
  double mn = sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
  out->roll_deg = roll / RS_DEG;
  out->pitch_deg = pitch / RS_DEG;
  out->field_strength = mn;
  out->magnetic_heading_deg = rs_heading_wrap_deg(atan2(-yh, xh) / RS_DEG);
  out->heading_deg = rs_heading_wrap_deg(out->magnetic_heading_deg + o.declination_deg);
  if (f && fn > 0 && mn > 0) {
    /* down is opposite the specific force */
    double dn = -(m[0] * f[0] + m[1] * f[1] + m[2] * f[2]) / (mn * fn);
    out->inclination_deg = asin(fmax(-1, fmin(1, dn))) / RS_DEG;
  } else {
    out->inclination_deg = NAN;
  }
  if (!(sqrt(xh * xh + yh * yh) > 0.02 * mn)) {
    out->flags |= RS_HEADING_VERTICAL;
    out->heading_deg = out->magnetic_heading_deg = NAN;
  }
  if (out->tilt_deg > o.max_tilt_deg)
    out->flags |= RS_HEADING_TILT;
  if (expected_field > 0 && fabs(mn / expected_field - 1) * 100 > o.field_tolerance_pct)
    out->flags |= RS_HEADING_FIELD;
  if (isfinite(expected_incl) && isfinite(out->inclination_deg) &&
      fabs(out->inclination_deg - expected_incl) > o.inclination_tolerance_deg)
    out->flags |= RS_HEADING_INCLINATION;
}

void rs_heading_from_raw(const rs_calib *mag, const double m_raw[3], const double f[3],
                         const rs_heading_options *o, rs_heading *out) {
  double m[3];
  rs_calib_apply(mag, m_raw, m);
  rs_heading_compute(m, f, mag->reference, mag->inclination_deg, o, out);
}

void rs_heading_force_of_attitude(const double q[4], double g, double f[3]) {
  double w = q[0], x = q[1], y = q[2], z = q[3];
  double n = w * w + x * x + y * y + z * z;
  if (!(n > 0)) {
    f[0] = f[1] = 0;
    f[2] = -g;
    return;
  }
  /* the third row of R(q): the down axis in body coordinates */
  f[0] = -g * 2 * (x * z - w * y) / n;
  f[1] = -g * 2 * (y * z + w * x) / n;
  f[2] = -g * (w * w - x * x - y * y + z * z) / n;
}

bool rs_heading_tilt_force(const double f_meas[3], const double *f_est, double g, double tol,
                           double out[3]) {
  bool use_est = false;
  if (f_est && isfinite(f_est[0]) && isfinite(f_est[1]) && isfinite(f_est[2])) {
    double d[3] = {f_meas[0] - f_est[0], f_meas[1] - f_est[1], f_meas[2] - f_est[2]};
    use_est = !(sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) <= tol * g);
  }
  const double *src = use_est ? f_est : f_meas;
  for (int i = 0; i < 3; i++)
    out[i] = src[i];
  return use_est;
}

void rs_heading_flags_text(unsigned flags, char *out, size_t cap) {
  static const char *const names[] = {"tilt", "field", "inclination", "accel", "level", "vertical"};
  size_t o = 0;
  if (cap)
    out[0] = '\0';
  for (unsigned i = 0; i < sizeof names / sizeof *names; i++) {
    if (!(flags & (1u << i)))
      continue;
    int w = snprintf(out + o, o < cap ? cap - o : 0, "%s%s", o ? ";" : "", names[i]);
    if (w > 0)
      o += (size_t)w;
  }
}
