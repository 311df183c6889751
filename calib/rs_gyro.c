/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Gyroscope bias at rest (rs_gyro.h has the contract). */
#include "rs_gyro.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "rs_angle.h"

void rs_gyro_config_default(rs_gyro_config *c) {
  memset(c, 0, sizeof *c);
  c->unit = "rad/s";
  c->samples = 200;
  c->window = 20;
}

void rs_gyro_bias_init(rs_gyro_bias *c, const rs_gyro_config *cfg) {
  memset(c, 0, sizeof *c);
  if (cfg)
    c->cfg = *cfg;
  else
    rs_gyro_config_default(&c->cfg);
  if (!c->cfg.samples)
    c->cfg.samples = 200;
  if (!c->cfg.window)
    c->cfg.window = 20;
  c->unit_per_rad = c->cfg.unit && !strcmp(c->cfg.unit, "dps") ? 1 / RS_DEG : 1;
  c->tol = c->cfg.still_tolerance > 0 ? c->cfg.still_tolerance : 0.01 * c->unit_per_rad;
  rs_still_init(&c->gyr, c->cfg.window);
  rs_still_init(&c->acc, c->cfg.window);
}

rs_gyro_status rs_gyro_bias_add(rs_gyro_bias *c, const double w[3], const double f[3]) {
  rs_gyro_status st = {false, false, 0, false};
  if (isfinite(w[0]) && isfinite(w[1]) && isfinite(w[2])) {
    c->offered++;
    rs_still_add(&c->gyr, w);
    bool acc_still = true;
    if (f && isfinite(f[0]) && isfinite(f[1]) && isfinite(f[2])) {
      rs_still_add(&c->acc, f);
      c->have_accel = true;
    }
    if (c->have_accel) {
      double mean[3];
      bool full = rs_still_stats(&c->acc, mean, NULL);
      double tol = c->cfg.accel_tolerance > 0
                       ? c->cfg.accel_tolerance
                       : 0.015 * sqrt(mean[0] * mean[0] + mean[1] * mean[1] + mean[2] * mean[2]);
      acc_still = full && rs_still_is_still(&c->acc, tol);
    }
    st.still = rs_still_is_still(&c->gyr, c->tol) && acc_still;
    if (!st.still && c->gyr.n == c->gyr.window)
      c->moving++;
    if (st.still && c->count < c->cfg.samples) {
      for (int a = 0; a < 3; a++) {
        c->sum[a] += w[a];
        c->sumsq[a] += w[a] * w[a];
      }
      c->count++;
      st.counted = true;
    }
  }
  st.progress = c->count >= c->cfg.samples ? 1 : (double)c->count / (double)c->cfg.samples;
  st.complete = c->count >= c->cfg.samples;
  return st;
}

bool rs_gyro_bias_fit(const rs_gyro_bias *c, rs_calib *out) {
  rs_calib_init(out, RS_CALIB_GYRO);
  snprintf(out->method, sizeof out->method, "rest");
  snprintf(out->unit, sizeof out->unit, "%s", c->cfg.unit ? c->cfg.unit : "");
  out->reference = 0;
  /* a reading counts once a whole window before it shows the rig still */
  size_t warmup = c->gyr.window - 1, least = c->cfg.samples + warmup;
  if (c->count < c->cfg.samples && c->moving == 0 && c->offered < least) {
    rs_calib_text_add(&out->reasons,
                      "only %zu readings where at least %zu are needed (%zu still ones "
                      "averaged, after the first %zu that show the rig is still): record it "
                      "at rest for longer, or average fewer readings",
                      c->offered, least, c->cfg.samples, warmup);
    if (c->count == 0)
      return false;
  } else if (c->count < c->cfg.samples) {
    rs_calib_text_add(&out->reasons,
                      "only %zu still readings of %zu needed (the rig moved during %zu of %zu "
                      "readings): put it down on a steady surface and do not touch it until "
                      "the calibration is done",
                      c->count, c->cfg.samples, c->moving, c->offered);
    if (c->count == 0)
      return false;
  }
  double n = (double)c->count;
  for (int a = 0; a < 3; a++) {
    out->offset[a] = c->sum[a] / n;
    out->noise_rms[a] = sqrt(fmax(0, c->sumsq[a] / n - out->offset[a] * out->offset[a]));
  }
  out->samples = c->count;
  double mag = sqrt(out->offset[0] * out->offset[0] + out->offset[1] * out->offset[1] +
                    out->offset[2] * out->offset[2]);
  /* the MPU6050's zero-rate offset is specified within ±20 °/s */
  if (mag > 20 * RS_DEG * c->unit_per_rad)
    rs_calib_text_add(&out->notes,
                      "the offset (%.3g %s) is beyond an MPU6050's ±20 °/s: check "
                      "the unit of the readings",
                      mag, c->cfg.unit ? c->cfg.unit : "");
  out->accepted = out->reasons.n == 0;
  return out->accepted;
}
