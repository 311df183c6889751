/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-session-input.h"

#include <gio/gio.h>
#include <math.h>
#include <string.h>

#include "rs_calib_json.h"

gboolean rs_est_sample_from_core(const rs_sample *s, rs_est_sample *out) {
  memset(out, 0, sizeof *out);
  if (s->kind == RS_SAMPLE_IMU && s->u.imu.dt > 0) {
    const rs_imu_sample *m = &s->u.imu;
    out->t = s->t + m->dt;
    out->has_dangle = out->has_accel = true;
    out->dangle_dt = m->dt;
    memcpy(out->dangle, m->dtheta, sizeof out->dangle);
    memcpy(out->accel, m->f, sizeof out->accel);
    return TRUE;
  }
  if (s->kind == RS_SAMPLE_MAG && !s->u.mag.overflow) {
    out->t = s->t;
    out->has_mag = true;
    memcpy(out->mag, s->u.mag.b, sizeof out->mag);
    return TRUE;
  }
  return FALSE;
}

static const char *const kind_name[3] = {
    [RS_CALIB_MAG] = "mag", [RS_CALIB_ACCEL] = "accel", [RS_CALIB_GYRO] = "gyro"};

gboolean rs_est_calibs_from_store(RsStore *store, RsEstCalibs *out, GError **error) {
  memset(out, 0, sizeof *out);
  for (int k = 0; k < 3; k++) {
    GError *e = NULL;
    g_autoptr(RsCalibration) c = rs_store_latest_calibration(store, kind_name[k], TRUE, &e);
    if (!c) {
      if (e) {
        g_propagate_error(error, e);
        return FALSE;
      }
      continue;
    }
    rs_error err;
    if (!rs_calib_from_json(c->json, strlen(c->json), &out->calib[k], &err)) {
      g_set_error(error, G_IO_ERROR, G_IO_ERROR_INVALID_DATA,
                  "the library's %s calibration %" G_GINT64_FORMAT " is unreadable: %s",
                  kind_name[k], c->id, err.message);
      return FALSE;
    }
    out->have[k] = TRUE;
    out->id[k] = c->id;
  }
  return TRUE;
}

void rs_est_calibs_apply_input(const RsEstCalibs *c, rs_model_input *in) {
  static const rs_calib_kind order[3] = {RS_CALIB_GYRO, RS_CALIB_ACCEL, RS_CALIB_MAG};
  for (int i = 0; c && i < 3; i++)
    if (c->have[order[i]])
      rs_model_input_calibrate(in, &c->calib[order[i]]);
}

typedef struct {
  rs_model_input *in;
  double *clock_offset;
  RsReadProgressFunc progress;
  gpointer user_data;
  double duration; /* s, for the fraction */
  guint count;
  gboolean no_memory, stopped;
} ReadCtx;

static gboolean read_one(const rs_sample *x, gpointer data) {
  ReadCtx *c = data;
  if (c->progress && (++c->count & 0x3fff) == 0 &&
      !c->progress(c->duration > 0 ? CLAMP(x->t / c->duration, 0, 1) : 0, c->user_data)) {
    c->stopped = TRUE;
    return FALSE;
  }
  if (x->kind == RS_SAMPLE_STATUS && c->clock_offset && isnan(*c->clock_offset))
    *c->clock_offset = x->u.status.uptime_ms / 1000.0 - x->t;
  rs_est_sample s;
  if (!rs_est_sample_from_core(x, &s))
    return TRUE;
  if (!rs_model_input_append(c->in, &s)) {
    c->no_memory = TRUE;
    return FALSE;
  }
  return TRUE;
}

gboolean rs_session_est_input_progress(RsStore *store, gint64 session, const RsEstCalibs *calibs,
                                       rs_model_input *in, double *clock_offset,
                                       RsReadProgressFunc progress, gpointer user_data,
                                       GError **error) {
  memset(in, 0, sizeof *in);
  if (clock_offset)
    *clock_offset = NAN;
  ReadCtx c = {in, clock_offset, progress, user_data};
  if (progress) {
    g_autoptr(RsSessionInfo) info = rs_store_get_session(store, session, error);
    if (!info)
      return FALSE;
    c.duration = info->duration_s;
  }
  if (!rs_store_read_samples(store, session, -INFINITY, INFINITY,
                             RS_KIND(RS_SAMPLE_IMU) | RS_KIND(RS_SAMPLE_MAG) |
                                 RS_KIND(RS_SAMPLE_STATUS),
                             read_one, &c, error)) {
    rs_model_input_free(in);
    return FALSE;
  }
  if (c.no_memory || c.stopped) {
    rs_model_input_free(in);
    if (c.stopped)
      g_set_error(error, G_IO_ERROR, G_IO_ERROR_CANCELLED,
                  "reading session %" G_GINT64_FORMAT " stopped", session);
    else
      g_set_error(error, G_IO_ERROR, G_IO_ERROR_NO_SPACE,
                  "out of memory reading session %" G_GINT64_FORMAT, session);
    return FALSE;
  }
  rs_model_input_sort(in);
  if (in->n == 0) {
    rs_model_input_free(in);
    g_set_error(error, G_IO_ERROR, G_IO_ERROR_INVALID_DATA,
                "session %" G_GINT64_FORMAT " has no IMU or magnetometer samples", session);
    return FALSE;
  }
  rs_est_calibs_apply_input(calibs, in);
  return TRUE;
}

gboolean rs_session_est_input(RsStore *store, gint64 session, const RsEstCalibs *calibs,
                              rs_model_input *in, double *clock_offset, GError **error) {
  return rs_session_est_input_progress(store, session, calibs, in, clock_offset, NULL, NULL, error);
}
