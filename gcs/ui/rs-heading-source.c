/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-heading-source.h"

#include <gio/gio.h>
#include <math.h>
#include <string.h>

#include "rs_calib_json.h"
#include "rs_heading.h"

void
rs_heading_source_init (RsHeadingSource *h)
{
  memset (h, 0, sizeof *h);
  rs_calib_init (&h->mag, RS_CALIB_MAG);
}

void
rs_heading_source_set (RsHeadingSource *h, const rs_calib *mag, gint64 store_id)
{
  h->mag = *mag;
  h->have = TRUE;
  h->store_id = store_id;
}

void
rs_heading_source_clear (RsHeadingSource *h)
{
  h->have = FALSE;
  h->store_id = 0;
}

gboolean
rs_heading_source_set_json (RsHeadingSource *h, const char *json, gint64 store_id, GError **error)
{
  rs_calib c;
  char err[256];
  if (!rs_calib_from_json (json, strlen (json), &c, err, sizeof err))
    {
      g_set_error (error, G_IO_ERROR, G_IO_ERROR_INVALID_DATA, "%s", err);
      return FALSE;
    }
  if (c.kind != RS_CALIB_MAG)
    {
      g_set_error (error, G_IO_ERROR, G_IO_ERROR_INVALID_DATA,
                   "This is a %s calibration, not a magnetometer one", rs_calib_kind_name (c.kind));
      return FALSE;
    }
  rs_heading_source_set (h, &c, store_id);
  return TRUE;
}

gboolean
rs_heading_source_func (gpointer user_data, const double m_raw[3], const double accel[3],
                        double m_cal[3], double *heading_mag, double *heading_true,
                        RsCompassFlags *flags)
{
  RsHeadingSource *h = user_data;
  *flags = RS_COMPASS_UNCALIBRATED;
  if (!h->have)
    return FALSE;
  rs_heading_options o;
  rs_heading_options_default (&o);
  o.declination_deg = h->declination_deg;
  o.gravity = 9.80665; /* the core's specific force is in m/s² */
  rs_heading hd;
  rs_heading_from_raw (&h->mag, m_raw, accel, &o, &hd);
  rs_calib_apply (&h->mag, m_raw, m_cal);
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
