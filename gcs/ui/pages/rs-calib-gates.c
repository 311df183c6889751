/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-calib-gates.h"

#include <math.h>

const char *
rs_calib_gate_verdict_name (RsGateVerdict v)
{
  return v == RS_GATE_PASS ? "pass" : v == RS_GATE_FAIL ? "fail" : "not checked";
}

static RsCalibGate *
gate (RsCalibGate *g, const char *name, unsigned failed, unsigned bits, gboolean checked)
{
  g->name = name;
  g->value[0] = g->limit[0] = 0;
  g->verdict = (failed & bits) ? RS_GATE_FAIL : checked ? RS_GATE_PASS : RS_GATE_NOT_CHECKED;
  return g;
}

guint
rs_calib_mag_gates (const rs_mag_quality *q, const rs_mag_options *o, RsCalibGate *out)
{
  guint n = 0;
  unsigned f = q->failed;
  /* calib checks in this order and stops at the first degenerate case */
  gboolean samples_ok = !(f & RS_MAG_GATE_SAMPLES) || q->fitted;
  gboolean planar_checked = samples_ok;
  gboolean shape_checked = planar_checked && !(f & RS_MAG_GATE_PLANAR);
  gboolean fitted = q->fitted;
  RsCalibGate *g;

  g = gate (&out[n++], "Readings", f, RS_MAG_GATE_SAMPLES, TRUE);
  g_snprintf (g->value, sizeof g->value, "%zu", q->samples);
  g_snprintf (g->limit, sizeof g->limit, "at least %zu", o->min_samples);

  g = gate (&out[n++], "Turned about every axis", f, RS_MAG_GATE_PLANAR, planar_checked);
  if (planar_checked && isfinite (q->planarity))
    g_snprintf (g->value, sizeof g->value, "flatness %.3f", q->planarity);
  g_snprintf (g->limit, sizeof g->limit, "at least %.3f", o->min_planarity);

  g = gate (&out[n++], "An ellipsoid fits", f, RS_MAG_GATE_SHAPE, shape_checked);
  g_strlcpy (g->value, fitted ? "yes" : shape_checked ? "no" : "", sizeof g->value);

  g = gate (&out[n++], "Fit well determined", f, RS_MAG_GATE_CONDITION, fitted);
  if (fitted && isfinite (q->condition))
    g_snprintf (g->value, sizeof g->value, "condition %.3g", q->condition);
  g_snprintf (g->limit, sizeof g->limit, "at most %.3g", o->max_condition);

  g = gate (&out[n++], "Directions covered", f, RS_MAG_GATE_COVERAGE, fitted);
  if (fitted)
    g_snprintf (g->value, sizeof g->value, "%.0f %% (%zu of %zu)", q->coverage_pct, q->covered,
                q->regions);
  g_snprintf (g->limit, sizeof g->limit, "at least %.0f %%", o->min_coverage_pct);

  g = gate (&out[n++], "Residual", f, RS_MAG_GATE_RESIDUAL, fitted);
  if (fitted)
    g_snprintf (g->value, sizeof g->value, "%.2f %% of the field", q->residual_rms_pct);
  g_snprintf (g->limit, sizeof g->limit, "at most %.2f %%", o->max_residual_pct);

  gboolean earth = isfinite (q->earth_field_uT);
  if (earth)
    {
      /* the fit's field and dip beside the World Magnetic Model's here */
      gboolean have = fitted && isfinite (q->field_error_pct);
      g = gate (&out[n++], "Field as the Earth's here", f, RS_MAG_GATE_EARTH_FIELD, have);
      if (have)
        g_snprintf (g->value, sizeof g->value, "%.1f µT (Earth %.1f µT, %+.1f %%)",
                    q->field_strength_uT, q->earth_field_uT, q->field_error_pct);
      g_snprintf (g->limit, sizeof g->limit, "within %.0f %%", o->earth_field_tolerance_pct);
      have = fitted && isfinite (q->dip_error_deg);
      g = gate (&out[n++], "Dip as the Earth's here", f, RS_MAG_GATE_EARTH_DIP, have);
      if (have)
        g_snprintf (g->value, sizeof g->value, "%.1f° (Earth %.1f°, %+.1f°)", q->inclination_deg,
                    q->earth_inclination_deg, q->dip_error_deg);
      else if (fitted)
        g_strlcpy (g->value, "no accelerometer readings", sizeof g->value);
      g_snprintf (g->limit, sizeof g->limit, "within %.0f°", o->earth_dip_tolerance_deg);
    }
  else
    {
      g = gate (&out[n++], "Earth-like field strength", f,
                RS_MAG_GATE_FIELD_HIGH | RS_MAG_GATE_FIELD_LOW,
                fitted && isfinite (q->field_strength_uT));
      if (fitted && isfinite (q->field_strength_uT))
        g_snprintf (g->value, sizeof g->value, "%.1f µT (no location)", q->field_strength_uT);
      g_snprintf (g->limit, sizeof g->limit, "%.0f to %.0f µT", o->field_min_uT, o->field_max_uT);
    }

  g = gate (&out[n++], "Centre pinned down", f, RS_MAG_GATE_WOBBLE, fitted);
  if (fitted && isfinite (q->wobble_pct))
    g_snprintf (g->value, sizeof g->value, "wobble %.2f %%", q->wobble_pct);
  g_snprintf (g->limit, sizeof g->limit, "at most %.2f %%", o->max_wobble_pct);

  g = gate (&out[n++], "Plausible distortion", f, RS_MAG_GATE_AXIS_RATIO, fitted);
  if (fitted)
    g_snprintf (g->value, sizeof g->value, "axis ratio %.2f", q->axis_ratio);
  g_snprintf (g->limit, sizeof g->limit, "at most %.2f", o->max_axis_ratio);

  g = gate (&out[n++], "Few readings off the fit", f, RS_MAG_GATE_OUTLIERS, fitted);
  if (fitted && q->samples)
    g_snprintf (g->value, sizeof g->value, "%zu (%.1f %%)", q->outliers,
                100.0 * (double) q->outliers / (double) q->samples);
  g_snprintf (g->limit, sizeof g->limit, "at most %.1f %%", o->max_outlier_pct);
  return n;
}

guint
rs_calib_accel_gates (const rs_accel6 *c, const rs_calib *result, RsCalibGate *out)
{
  guint n = 0;
  for (int f = 0; f < RS_FACE_COUNT; f++)
    {
      double p = rs_accel6_progress (c, f);
      RsCalibGate *g = &out[n++];
      g->name = rs_face_name (f);
      g_snprintf (g->value, sizeof g->value, "%.0f %% of the still readings", 100 * p);
      g_strlcpy (g->limit, "100 %", sizeof g->limit);
      g->verdict = p >= 1 ? RS_GATE_PASS : RS_GATE_FAIL;
    }
  RsCalibGate *g = &out[n++];
  g->name = "Fit accepted";
  g_strlcpy (g->value, result->accepted ? "yes" : "no", sizeof g->value);
  g->limit[0] = 0;
  g->verdict = result->accepted ? RS_GATE_PASS : RS_GATE_FAIL;
  return n;
}

guint
rs_calib_gyro_gates (const rs_gyro_bias *c, const rs_calib *result, RsCalibGate *out)
{
  guint n = 0;
  RsCalibGate *g = &out[n++];
  g->name = "Still readings";
  g_snprintf (g->value, sizeof g->value, "%zu (%zu moving left out)", c->count, c->moving);
  g_snprintf (g->limit, sizeof g->limit, "at least %zu", c->cfg.samples);
  g->verdict = c->count >= c->cfg.samples ? RS_GATE_PASS : RS_GATE_FAIL;
  g = &out[n++];
  g->name = "Fit accepted";
  g_strlcpy (g->value, result->accepted ? "yes" : "no", sizeof g->value);
  g->limit[0] = 0;
  g->verdict = result->accepted ? RS_GATE_PASS : RS_GATE_FAIL;
  return n;
}

char *
rs_calib_describe (const rs_calib *c, const rs_mag_quality *q)
{
  GString *s = g_string_new (NULL);
  const char *u = c->unit[0] ? c->unit : "input units";
  g_string_append_printf (s, "%s calibration, method %s. Offset (%.3f, %.3f, %.3f) %s.\n",
                          rs_calib_kind_name (c->kind), c->method, c->offset[0], c->offset[1],
                          c->offset[2], u);
  g_string_append_printf (s, "Matrix [%.4f %.4f %.4f; %.4f %.4f %.4f; %.4f %.4f %.4f].",
                          c->matrix[0][0], c->matrix[0][1], c->matrix[0][2], c->matrix[1][0],
                          c->matrix[1][1], c->matrix[1][2], c->matrix[2][0], c->matrix[2][1],
                          c->matrix[2][2]);
  if (c->kind == RS_CALIB_MAG && q && q->fitted)
    {
      g_string_append_printf (s, "\nField %.2f %s", c->reference, u);
      if (isfinite (c->inclination_deg))
        g_string_append_printf (s, ", dip %.1f° (spread %.2f° over the readings at rest)",
                                c->inclination_deg, q->inclination_std_deg);
      if (q->alignment.status == RS_ALIGN_OK)
        g_string_append_printf (s,
                                ", the magnetometer turned %.2f° onto the accelerometer "
                                "(spread %.2f° without)",
                                q->alignment.angle_deg, q->inclination_std_before_deg);
      g_string_append_printf (s, "; %zu readings used, %zu left out.", q->used, q->outliers);
    }
  else if (c->kind != RS_CALIB_MAG)
    g_string_append_printf (s, "\nNoise at rest (%.4g, %.4g, %.4g) %s.", c->noise_rms[0],
                            c->noise_rms[1], c->noise_rms[2], u);
  return g_string_free (s, FALSE);
}
