/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-calibration-set.h"

#include <gio/gio.h>
#include <math.h>
#include <string.h>

#include "rs-attitude-feed.h"
#include "rs_calib_json.h"
#include "rs_heading.h"
#include "rs_model_io.h"

/* The unit of the live data each kind applies to (the core's SI units). */
static const char *const live_unit[3] = { "uT", "m/s2", "rad/s" };
static const char *const live_unit_shown[3] = { "µT", "m/s²", "rad/s" };
static const char *const kind_title[3] = { "magnetometer", "accelerometer", "gyro" };

void
rs_calibration_set_init (RsCalibrationSet *set)
{
  memset (set, 0, sizeof *set);
  for (int k = 0; k < 3; k++)
    rs_calib_init (&set->kind[k].calib, (rs_calib_kind) k);
}

gboolean
rs_calibration_set_use (RsCalibrationSet *set, const rs_calib *c, gint64 store_id,
                        const char *origin, GError **error)
{
  g_return_val_if_fail (c->kind <= RS_CALIB_GYRO, FALSE);
  if (c->unit[0] && strcmp (c->unit, live_unit[c->kind]) != 0)
    {
      char id[32] = "";
      if (store_id)
        g_snprintf (id, sizeof id, " %" G_GINT64_FORMAT, store_id);
      g_set_error (error, G_IO_ERROR, G_IO_ERROR_INVALID_DATA,
                   "The %s calibration%s is in %s, but the live data are in %s: fit it again "
                   "from the rig (Calibrate page) to use it here",
                   kind_title[c->kind], id, c->unit, live_unit_shown[c->kind]);
      return FALSE;
    }
  RsActiveCalibration *a = &set->kind[c->kind];
  a->calib = *c;
  a->have = TRUE;
  a->store_id = store_id;
  g_strlcpy (a->origin, origin ? origin : "", sizeof a->origin);
  return TRUE;
}

gboolean
rs_calibration_set_use_json (RsCalibrationSet *set, const char *json, gint64 store_id,
                             const char *origin, GError **error)
{
  rs_calib c;
  rs_error err;
  if (!rs_calib_from_json (json, strlen (json), &c, &err))
    {
      g_set_error (error, G_IO_ERROR, G_IO_ERROR_INVALID_DATA, "%s", err.message);
      return FALSE;
    }
  return rs_calibration_set_use (set, &c, store_id, origin, error);
}

void
rs_calibration_set_clear (RsCalibrationSet *set, rs_calib_kind kind)
{
  g_return_if_fail (kind <= RS_CALIB_GYRO);
  set->kind[kind].have = FALSE;
  set->kind[kind].store_id = 0;
}

const RsActiveCalibration *
rs_calibration_set_get (const RsCalibrationSet *set, rs_calib_kind kind)
{
  g_return_val_if_fail (kind <= RS_CALIB_GYRO, NULL);
  return set->kind[kind].have ? &set->kind[kind] : NULL;
}

char *
rs_calibration_set_describe (const RsCalibrationSet *set)
{
  GString *s = g_string_new ("Calibrations: ");
  for (int k = 0; k < 3; k++)
    {
      const RsActiveCalibration *a = &set->kind[k];
      if (k)
        g_string_append (s, " · ");
      g_string_append (s, kind_title[k]);
      if (!a->have)
        g_string_append (s, " none");
      else if (a->store_id)
        g_string_append_printf (s, " #%" G_GINT64_FORMAT, a->store_id);
      else
        g_string_append_printf (s, " (%s)", a->origin[0] ? a->origin : "not saved");
    }
  return g_string_free (s, FALSE);
}

gboolean
rs_calibration_set_imu_func (gpointer user_data, const rs_sample *in, rs_sample *out)
{
  const RsCalibrationSet *set = user_data;
  const RsActiveCalibration *acc = &set->kind[RS_CALIB_ACCEL], *gyr = &set->kind[RS_CALIB_GYRO];
  if (in->kind != RS_SAMPLE_IMU || (!acc->have && !gyr->have))
    return FALSE;
  /* the model's own correction of a sample set: specific force, rate and
   * the block's delta angle alike */
  rs_est_sample e;
  rs_attitude_sample_from_imu (in, &e);
  rs_model_input one = { .n = 1, .s = &e };
  if (acc->have)
    rs_model_input_calibrate (&one, &acc->calib);
  if (gyr->have)
    rs_model_input_calibrate (&one, &gyr->calib);
  *out = *in;
  memcpy (out->u.imu.f, e.accel, sizeof out->u.imu.f);
  memcpy (out->u.imu.w, e.gyro, sizeof out->u.imu.w);
  if (e.has_dangle)
    memcpy (out->u.imu.dtheta, e.dangle, sizeof out->u.imu.dtheta);
  return TRUE;
}

gboolean
rs_calibration_set_heading_func (gpointer user_data, const double m_raw[3], const double accel[3],
                                 double m_cal[3], double *heading_mag, double *heading_true,
                                 RsCompassFlags *flags)
{
  const RsCalibrationSet *set = user_data;
  const RsActiveCalibration *mag = &set->kind[RS_CALIB_MAG];
  *flags = RS_COMPASS_UNCALIBRATED;
  if (!mag->have)
    return FALSE;
  rs_heading_options o;
  rs_heading_options_default (&o);
  o.declination_deg = set->declination_deg;
  o.gravity = 9.80665; /* the core's specific force is in m/s² */
  rs_heading hd;
  rs_heading_from_raw (&mag->calib, m_raw, accel, &o, &hd);
  rs_calib_apply (&mag->calib, m_raw, m_cal);
  if (isnan (hd.magnetic_heading_deg))
    return FALSE;
  RsCompassFlags f = RS_COMPASS_OK;
  if (hd.flags & (RS_HEADING_TILT | RS_HEADING_VERTICAL))
    f |= RS_COMPASS_TILTED;
  if (hd.flags & (RS_HEADING_FIELD | RS_HEADING_INCLINATION))
    f |= RS_COMPASS_DISTURBED;
  *flags = f;
  *heading_mag = hd.magnetic_heading_deg * G_PI / 180;
  *heading_true = hd.heading_deg * G_PI / 180;
  return TRUE;
}
