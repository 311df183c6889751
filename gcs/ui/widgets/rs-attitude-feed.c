/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-attitude-feed.h"

#include <string.h>

#include "rs-session-input.h"
#include "rs_maths.h"

void
rs_attitude_feed_init (RsAttitudeFeed *f, rs_est_kind kind)
{
  memset (f, 0, sizeof *f);
  f->kind = kind;
  rs_attitude_feed_reset (f);
}

void
rs_attitude_feed_reset (RsAttitudeFeed *f)
{
  rs_est_params p;
  rs_est_params_default (&p);
  rs_est_init (&f->est, f->kind, &p);
  f->started = FALSE;
  f->t_last = -G_MAXDOUBLE;
}

void
rs_attitude_sample_from_imu (const rs_sample *s, rs_est_sample *o)
{
  const rs_imu_sample *m = &s->u.imu;
  memset (o, 0, sizeof *o);
  /* the block's delta angle ends at its last sample: t is its first */
  o->t = s->t + m->dt;
  o->has_gyro = TRUE;
  memcpy (o->gyro, m->w, sizeof o->gyro);
  o->has_dangle = m->dt > 0;
  memcpy (o->dangle, m->dtheta, sizeof o->dangle);
  o->dangle_dt = m->dt;
  o->has_accel = TRUE;
  memcpy (o->accel, m->f, sizeof o->accel);
}

gboolean
rs_attitude_feed_imu (RsAttitudeFeed *f, const rs_sample *s)
{
  g_return_val_if_fail (s->kind == RS_SAMPLE_IMU, FALSE);
  rs_est_sample e;
  /* the core's conversion, as a session's for the CLI and the Model page */
  if (!rs_est_sample_from_core (s, &e))
    return FALSE;
  if (!rs_est_update (&f->est, &e))
    return FALSE;
  f->t_last = e.t;
  f->started = TRUE;
  return TRUE;
}

gboolean
rs_attitude_feed_mag (RsAttitudeFeed *f, double t, const double mag[3])
{
  if (!f->started)
    return FALSE;
  rs_est_sample e;
  memset (&e, 0, sizeof e);
  /* never behind the IMU: an older time would only refresh the field */
  e.t = MAX (t, f->t_last);
  e.has_mag = TRUE;
  memcpy (e.mag, mag, sizeof e.mag);
  return rs_est_update (&f->est, &e);
}

gboolean
rs_attitude_feed_get (const RsAttitudeFeed *f, double q[4], double *roll, double *pitch,
                      double *yaw)
{
  if (!rs_est_quat (&f->est, q))
    return FALSE;
  rs_q_to_euler (roll, pitch, yaw, q);
  return TRUE;
}
