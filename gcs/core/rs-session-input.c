/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-session-input.h"

#include <gio/gio.h>
#include <math.h>
#include <string.h>

#include "rs_calib_json.h"

gboolean
rs_est_sample_from_core (const rs_sample *s, rs_est_sample *out)
{
  memset (out, 0, sizeof *out);
  if (s->kind == RS_SAMPLE_IMU && s->u.imu.dt > 0)
    {
      const rs_imu_sample *m = &s->u.imu;
      out->t = s->t + m->dt;
      out->has_dangle = out->has_accel = true;
      out->dangle_dt = m->dt;
      memcpy (out->dangle, m->dtheta, sizeof out->dangle);
      memcpy (out->accel, m->f, sizeof out->accel);
      return TRUE;
    }
  if (s->kind == RS_SAMPLE_MAG && !s->u.mag.overflow)
    {
      out->t = s->t;
      out->has_mag = true;
      memcpy (out->mag, s->u.mag.b, sizeof out->mag);
      return TRUE;
    }
  return FALSE;
}

static const char *const kind_name[3] = { [RS_CALIB_MAG] = "mag", [RS_CALIB_ACCEL] = "accel",
                                          [RS_CALIB_GYRO] = "gyro" };

gboolean
rs_est_calibs_from_store (RsStore *store, RsEstCalibs *out, GError **error)
{
  memset (out, 0, sizeof *out);
  for (int k = 0; k < 3; k++)
    {
      GError *e = NULL;
      g_autoptr (RsCalibration) c = rs_store_latest_calibration (store, kind_name[k], TRUE, &e);
      if (!c)
        {
          if (e)
            {
              g_propagate_error (error, e);
              return FALSE;
            }
          continue;
        }
      char err[400];
      if (!rs_calib_from_json (c->json, strlen (c->json), &out->calib[k], err, sizeof err))
        {
          g_set_error (error, G_IO_ERROR, G_IO_ERROR_INVALID_DATA,
                       "the library's %s calibration %" G_GINT64_FORMAT " is unreadable: %s",
                       kind_name[k], c->id, err);
          return FALSE;
        }
      out->have[k] = TRUE;
      out->id[k] = c->id;
    }
  return TRUE;
}

void
rs_est_calibs_apply_input (const RsEstCalibs *c, rs_model_input *in)
{
  static const rs_calib_kind order[3] = { RS_CALIB_GYRO, RS_CALIB_ACCEL, RS_CALIB_MAG };
  for (int i = 0; c && i < 3; i++)
    if (c->have[order[i]])
      rs_model_input_calibrate (in, &c->calib[order[i]]);
}

void
rs_est_calibs_apply (const RsEstCalibs *c, rs_est_sample *s)
{
  rs_model_input one = { .n = 1, .s = s };
  rs_est_calibs_apply_input (c, &one);
}

gboolean
rs_session_est_input (RsStore *store, gint64 session, const RsEstCalibs *calibs,
                      rs_model_input *in, double *clock_offset, GError **error)
{
  memset (in, 0, sizeof *in);
  if (clock_offset)
    *clock_offset = NAN;
  g_autoptr (GArray) a = rs_store_read_samples_array (
      store, session, -INFINITY, INFINITY,
      RS_KIND (RS_SAMPLE_IMU) | RS_KIND (RS_SAMPLE_MAG) | RS_KIND (RS_SAMPLE_STATUS), error);
  if (!a)
    return FALSE;
  for (guint i = 0; i < a->len; i++)
    {
      const rs_sample *x = &g_array_index (a, rs_sample, i);
      if (x->kind == RS_SAMPLE_STATUS && clock_offset && isnan (*clock_offset))
        *clock_offset = x->u.status.uptime_ms / 1000.0 - x->t;
      rs_est_sample s;
      if (!rs_est_sample_from_core (x, &s))
        continue;
      if (!rs_model_input_append (in, &s))
        {
          rs_model_input_free (in);
          g_set_error (error, G_IO_ERROR, G_IO_ERROR_NO_SPACE,
                       "out of memory reading session %" G_GINT64_FORMAT, session);
          return FALSE;
        }
    }
  rs_model_input_sort (in);
  if (in->n == 0)
    {
      rs_model_input_free (in);
      g_set_error (error, G_IO_ERROR, G_IO_ERROR_INVALID_DATA,
                   "session %" G_GINT64_FORMAT " has no IMU or magnetometer samples", session);
      return FALSE;
    }
  rs_est_calibs_apply_input (calibs, in);
  return TRUE;
}
