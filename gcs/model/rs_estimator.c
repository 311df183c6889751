/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The estimators' common front: parameters, time handling, dispatch. */
#include "rs_estimator.h"

#include <math.h>
#include <string.h>

#include "rs_heading.h"
#include "rs_maths.h"

static const char *const names[RS_EST_COUNT] = {
    [RS_EST_STRAPDOWN] = "strapdown", [RS_EST_ACCMAG] = "accmag", [RS_EST_MAHONY] = "mahony",
    [RS_EST_MADGWICK] = "madgwick",   [RS_EST_ROBUST] = "robust", [RS_EST_OFFLINE] = "offline",
};

void rs_est_params_default(rs_est_params *p) {
  memset(p, 0, sizeof *p);
  p->g = 9.80665;
  p->max_gap = 2.0;
  p->mahony_kp = 0.74;
  p->mahony_ki = 0.0012;
  p->madgwick_beta = 0.12;
  p->tau_acc = 3.0;
  p->tau_mag = 9.0;
  p->bias_sigma_init = 0.5 * RS_DEG;
  p->bias_walk = 0.005 * RS_DEG;
  p->bias_noise_motion = 0.1 * RS_DEG;
  p->bias_noise_rest = 0.03 * RS_DEG;
  p->bias_max = 0.5;
  p->rest_gyro = 2.0 * RS_DEG;
  p->rest_acc = 0.5;
  p->rest_time = 1.5;
  p->mag_norm_tol = 0.1;
  p->mag_dip_tol = 6.0 * RS_DEG;
  p->mag_new_field = 20.0;
  p->mag_new_turn = 90.0 * RS_DEG;
  p->mag_min_steady = 0.5;
}

const char *rs_est_name(rs_est_kind kind) {
  return (unsigned)kind < RS_EST_COUNT ? names[kind] : "?";
}

bool rs_est_kind_parse(const char *name, rs_est_kind *out) {
  if (!name)
    return false;
  for (int i = 0; i < RS_EST_COUNT; i++)
    if (!strcmp(name, names[i])) {
      *out = (rs_est_kind)i;
      return true;
    }
  if (strcmp(name, "best"))
    return false;
  *out = RS_EST_ROBUST;
  return true;
}

/* The TRIAD construction: exact at any attitude (used near the vertical,
 * where Euler angles and so the compass formula break down). */
static bool triad(double q[4], const double accel[3], const double mag[3]) {
  /* the body-frame directions of the NED axes: down opposes the specific
   * force, east is down x field, north completes the triad */
  double down[3], east[3], north[3];
  rs_v3_scale(down, accel, -1.0);
  rs_v3_normalize(down);
  rs_v3_cross(east, down, mag);
  if (rs_v3_normalize(east) <= 1e-9 * rs_v3_norm(mag))
    return false;
  rs_v3_cross(north, east, down);
  const double R[3][3] = {
      {north[0], north[1], north[2]}, {east[0], east[1], east[2]}, {down[0], down[1], down[2]}};
  rs_q_from_dcm(q, R);
  return true;
}

bool rs_accmag_quat(double q[4], const double accel[3], const double mag[3]) {
  if (!rs_v3_finite(accel) || rs_v3_norm(accel) <= 0.0)
    return false;
  double roll = atan2(-accel[1], -accel[2]);
  double pitch = atan2(accel[0], sqrt(accel[1] * accel[1] + accel[2] * accel[2]));
  if (!mag || !rs_v3_finite(mag) || rs_v3_norm(mag) <= 0.0) {
    rs_q_from_euler(q, roll, pitch, 0.0); /* no field: yaw zero */
    return true;
  }
  if (fabs(pitch) > 80.0 * RS_DEG)
    return triad(q, accel, mag) || (rs_q_from_euler(q, roll, pitch, 0.0), true);
  /* calib's tilt-compensated compass heading (magnetic north) */
  rs_heading_options o;
  rs_heading_options_default(&o);
  rs_heading h;
  rs_heading_compute(mag, accel, NAN, NAN, &o, &h);
  double yaw = (h.flags & RS_HEADING_VERTICAL) ? 0.0 : h.magnetic_heading_deg * RS_DEG;
  rs_q_from_euler(q, roll, pitch, yaw);
  return true;
}

void rs_est_init(rs_est *e, rs_est_kind kind, const rs_est_params *p) {
  memset(e, 0, sizeof *e);
  e->kind = kind;
  if (p)
    e->p = *p;
  else
    rs_est_params_default(&e->p);
  if (rs_est_kind_is_robust(kind))
    rs_est_robust_reset(&e->u.r);
  else
    rs_q_identity(e->u.s.q);
}

static bool sample_usable(const rs_est_sample *s) {
  if (!isfinite(s->t))
    return false;
  return (s->has_gyro && rs_v3_finite(s->gyro)) ||
         (s->has_dangle && rs_v3_finite(s->dangle) && s->dangle_dt > 0) ||
         (s->has_accel && rs_v3_finite(s->accel)) || (s->has_mag && rs_v3_finite(s->mag));
}

bool rs_est_rotation(const rs_est_sample *s, double dt, const double w_prev[3], bool have_prev,
                     double rot[3], double w_now[3]) {
  if (s->has_dangle && rs_v3_finite(s->dangle) && s->dangle_dt > 0) {
    rs_v3_scale(w_now, s->dangle, 1.0 / s->dangle_dt);
    rs_v3_copy(rot, s->dangle);
    double missing = dt - s->dangle_dt;
    if (missing > 0) {
      double wm[3];
      if (have_prev) {
        rs_v3_add(wm, w_prev, w_now);
        rs_v3_scale(wm, wm, 0.5);
      } else {
        rs_v3_copy(wm, w_now);
      }
      rs_v3_axpy(rot, missing, wm);
    } else if (missing < 0) {
      /* the block overlaps the previous sample set: take only our share */
      rs_v3_scale(rot, s->dangle, dt / s->dangle_dt);
    }
    return true;
  }
  if (s->has_gyro && rs_v3_finite(s->gyro)) {
    rs_v3_copy(w_now, s->gyro);
    if (have_prev) {
      rs_v3_add(rot, w_prev, w_now);
      rs_v3_scale(rot, rot, 0.5 * dt);
    } else {
      rs_v3_scale(rot, w_now, dt);
    }
    return true;
  }
  return false;
}

/* Roll and pitch from the accelerometer, the heading from the field when
 * there is one (else yaw 0 until the first field sample, set_heading). */
static void simple_start(rs_est_simple *st, const rs_est_sample *s, const double *mag) {
  rs_accmag_quat(st->q, s->accel, mag);
  st->heading_set = mag && rs_v3_norm(mag) > 0.0;
  st->t_prev = s->t;
  st->started = true;
}

/* Turn the estimate about the vertical so the field's horizontal part
 * points north: the heading of a filter that started without a field.
 * False when the field is vertical under the estimate (try the next). */
static bool set_heading(rs_est_simple *st, const double mag[3]) {
  double h[3], z[4];
  rs_q_rotate(h, st->q, mag);
  double horizontal = sqrt(h[0] * h[0] + h[1] * h[1]);
  if (!(horizontal > 1e-6 * rs_v3_norm(h)))
    return false;
  const double down[3] = {0, 0, 1};
  rs_q_from_axis_angle(z, down, -atan2(h[1], h[0]));
  rs_q_mul(st->q, z, st->q);
  rs_q_normalize(st->q);
  return true;
}

/* Strapdown, Mahony, Madgwick: propagate to s->t with the sample set's
 * rate and correct with acc and mag (either may be NULL). */
static void simple_step(rs_est *e, const rs_est_sample *s, const double *acc, const double *mag) {
  rs_est_simple *st = &e->u.s;
  if (!(s->has_gyro && rs_v3_finite(s->gyro)) &&
      !(s->has_dangle && rs_v3_finite(s->dangle) && s->dangle_dt > 0))
    return; /* no rate: these filters correct only alongside the gyro */
  double dt = s->t - st->t_prev;
  if (!(dt > 0.0))
    return; /* repeated or out-of-order time: nothing to propagate */
  if (dt > e->p.max_gap) {
    e->restarts++;
    st->have_w = false;
    if (acc)
      simple_start(st, s, mag);
    else
      st->t_prev = s->t;
    return;
  }
  double w_now[3], rot[3];
  /* Madgwick's paper integrates the current sample's rate over the step;
   * the others take the trapezoid with the previous rate */
  bool trapezoid = e->kind != RS_EST_MADGWICK;
  bool have_rot = rs_est_rotation(s, dt, st->w_prev, st->have_w && trapezoid, rot, w_now);
  if (have_rot) {
    rs_v3_copy(st->w_prev, w_now);
    st->have_w = true;
  } else {
    rs_v3_set(rot, 0, 0, 0);
  }
  double w[3];
  rs_v3_scale(w, rot, 1.0 / dt);
  switch (e->kind) {
  case RS_EST_STRAPDOWN: rs_est_strapdown_step(st, w, dt); break;
  case RS_EST_MAHONY: rs_est_mahony_step(st, &e->p, w, acc, mag, dt); break;
  case RS_EST_MADGWICK: rs_est_madgwick_step(st, &e->p, w, acc, mag, dt); break;
  default: break;
  }
  st->t_prev = s->t;
}

static bool simple_update(rs_est *e, const rs_est_sample *s) {
  rs_est_simple *st = &e->u.s;
  const double *acc = s->has_accel && rs_v3_finite(s->accel) ? s->accel : NULL;
  const double *mag = s->has_mag && rs_v3_finite(s->mag) ? s->mag : NULL;
  if (mag && !acc) {
    /* a field sample on its own: keep it for the next accelerometer */
    rs_v3_copy(st->mag_hold, mag);
    st->t_mag_hold = s->t;
    st->mag_fresh = true;
    return true;
  }
  /* accmag keeps showing the last field; the filters use each only once */
  if (!mag && acc && (st->mag_fresh || e->kind == RS_EST_ACCMAG) &&
      fabs(s->t - st->t_mag_hold) <= RS_EST_MAG_HOLD)
    mag = st->mag_hold;
  if (acc)
    st->mag_fresh = false;
  double w_now[3], rot[3];
  if (!st->started) {
    if (!acc)
      return true;
    simple_start(st, s, mag);
    if (rs_est_rotation(s, 0.0, st->w_prev, false, rot, w_now)) {
      rs_v3_copy(st->w_prev, w_now);
      st->have_w = true;
    }
    return true;
  }
  if (e->kind == RS_EST_ACCMAG) {
    if (acc)
      rs_accmag_quat(st->q, acc, mag);
    st->t_prev = s->t > st->t_prev ? s->t : st->t_prev;
    return true;
  }
  /* the first field sample sets the heading and is not a correction (a
   * filter would take a yaw error of any size for tilt and bias) */
  bool first_field = mag && !st->heading_set;
  simple_step(e, s, acc, first_field ? NULL : mag);
  if (first_field)
    st->heading_set = set_heading(st, mag);
  return true;
}

bool rs_est_update(rs_est *e, const rs_est_sample *s) {
  if (!sample_usable(s))
    return false;
  e->updates++;
  if (rs_est_kind_is_robust(e->kind)) {
    if (rs_est_robust_update(&e->u.r, &e->p, s))
      e->restarts++;
    return true;
  }
  return simple_update(e, s);
}

bool rs_est_quat(const rs_est *e, double q[4]) {
  if (rs_est_kind_is_robust(e->kind)) {
    const rs_est_robust_state *r = &e->u.r;
    double a[4], z[4];
    rs_q_mul(a, r->qa, r->qg);
    const double axis[3] = {0, 0, 1};
    rs_q_from_axis_angle(z, axis, r->delta);
    rs_q_mul(q, z, a);
    rs_q_normalize(q);
    if (q[0] < 0)
      for (int i = 0; i < 4; i++)
        q[i] = -q[i];
    return r->started;
  }
  rs_q_copy(q, e->u.s.q);
  if (q[0] < 0)
    for (int i = 0; i < 4; i++)
      q[i] = -q[i];
  return e->u.s.started;
}

void rs_est_bias(const rs_est *e, double b[3]) {
  if (rs_est_kind_is_robust(e->kind))
    rs_v3_copy(b, e->u.r.bias);
  else if (e->kind == RS_EST_MAHONY)
    rs_v3_scale(b, e->u.s.bias, -1.0); /* the integral term adds the opposite */
  else
    rs_v3_set(b, 0, 0, 0);
}

bool rs_est_at_rest(const rs_est *e) { return rs_est_kind_is_robust(e->kind) && e->u.r.rest; }
