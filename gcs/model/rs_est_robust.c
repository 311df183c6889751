/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The robust attitude filter (ours). The attitude is kept as three parts,
 *
 *   q = Rz(delta) * qinc * qg
 *
 * qg      the gyro integrated from the start (body -> an "inertial" frame
 *         that turns only as fast as the gyro bias is wrong);
 * qinc    the inclination correction (inertial -> levelled frame), from the
 *         accelerometer;
 * delta   the heading offset about the vertical, from the magnetometer.
 *
 * Accelerometer: the specific force rotated into the inertial frame is
 * averaged there by two first-order stages (time constant tau_acc). In that
 * frame gravity is constant while the vehicle's own accelerations average
 * towards zero (they are changes of a bounded velocity), so the average
 * points up even while the body moves; qinc is then set to level it, fully,
 * every sample. Samples far from 1 g are excluded from the average.
 *
 * Magnetometer: only the heading is corrected (the field never tilts the
 * estimate), towards the field's horizontal direction, with time constant
 * tau_mag. A field whose strength or dip leaves the trusted values by more
 * than mag_norm_tol / mag_dip_tol is ignored; a new field that stays steady
 * for mag_new_field seconds becomes the trusted one.
 *
 * Gyro bias: at rest (gyro and accelerometer steady for rest_time) the bias
 * is the averaged gyro (tau_bias_rest); while moving, the corrections the
 * accelerometer and magnetometer had to make are fed back slowly (tau_bias).
 *
 * Time: every rate is computed from the actual dt, gaps are bridged with the
 * trapezoid of the rates around them, and all time constants start short
 * and grow to their nominal values over the first seconds after a (re)start.
 */
#include <math.h>
#include <string.h>

#include "rs_estimator.h"
#include "rs_quat.h"

/* gyro and accelerometer smoothing for the rest detector */
#define REST_LP_TAU 0.5
/* shortest time constant used right after a start */
#define TAU_MIN 0.05
/* smallest normalisation of the bias learning (see acc_update) */
#define NORM_FLOOR 0.1

void rs_est_robust_reset(rs_est_robust_state *r) {
  memset(r, 0, sizeof *r);
  rs_q_identity(r->qg);
  rs_q_identity(r->qinc);
  r->acc_weight = 1.0;
}

/* y += a (R(q) - y) for a 3x3 row-major matrix */
static void lp_mat(double y[9], const double q[4], double a) {
  double R[9];
  rs_q_to_dcm(R, q);
  for (int i = 0; i < 9; i++)
    y[i] += a * (R[i] - y[i]);
}

static double alpha(double dt, double tau) {
  return tau > 0 ? 1.0 - exp(-dt / tau) : 1.0;
}

static void lp(double y[3], const double x[3], double a) {
  for (int i = 0; i < 3; i++)
    y[i] += a * (x[i] - y[i]);
}

/* (Re)start from one accelerometer sample and, if present, the field:
 * the inertial frame is the current body attitude's levelled frame. */
static void start(rs_est_robust_state *r, const double acc[3], const double *mag, double t) {
  double q[4];
  rs_accmag_quat(q, acc, mag);
  /* put all of it in qinc (qg = identity) and the heading in delta */
  double roll, pitch, yaw;
  rs_q_to_euler(q, &roll, &pitch, &yaw);
  rs_q_identity(r->qg);
  rs_q_from_euler(r->qinc, roll, pitch, 0.0);
  r->delta = yaw;
  r->delta_set = mag != NULL;
  /* the average starts at this sample, rotated into the inertial frame */
  double aI[3];
  rs_v3_copy(aI, acc);
  rs_v3_copy(r->lp1, aI);
  rs_v3_copy(r->lp2, aI);
  rs_q_to_dcm(r->mr1, r->qg);
  rs_q_to_dcm(r->mr2, r->qg);
  const double down[3] = {0, 0, 1};
  rs_q_rotate_inv(r->vm, r->qinc, down);
  r->t_prev = t;
  r->t_run = 0.0;
  r->started = true;
  r->have_w = false;
  r->still_for = 0.0;
  r->rest = false;
  r->rest_lp_init = false;
  r->mag_ref_set = false;
  r->mag_disturbed = false;
  r->cand_for = 0.0;
  r->acc_weight = 1.0;
  r->t_mag = t;
}

static void clamp_bias(double b[3], double max) {
  for (int i = 0; i < 3; i++) {
    if (b[i] > max)
      b[i] = max;
    if (b[i] < -max)
      b[i] = -max;
  }
}

/* How far the gyro bias is known, 0..1: a rest measures it (rising over
 * three of the rest learning's time constants, so a short pause counts for
 * little) and it is forgotten over rest_memory. Slow bias learning while
 * moving and slow heading correction are only safe while it is known;
 * without a rest both stay fast (learning while moving is never trusted to
 * have finished). */
static double interp_conf(const rs_est_robust_state *r, double fast, double slow) {
  return fast + (slow - fast) * r->bias_conf;
}

static double tau_bias_moving(const rs_est_robust_state *r, const rs_est_params *p) {
  return interp_conf(r, p->tau_bias_fast, p->tau_bias);
}

static void bias_confidence(rs_est_robust_state *r, const rs_est_params *p, double dt) {
  if (r->rest) {
    r->bias_conf += alpha(dt, 3.0 * p->tau_bias_rest) * (1.0 - r->bias_conf);
    return;
  }
  r->bias_conf -= alpha(dt, p->rest_memory) * r->bias_conf;
}

static void rest_detect(rs_est_robust_state *r, const rs_est_params *p, const double *w,
                        const double *acc, double dt) {
  if (!w || !acc) {
    r->still_for = 0.0;
    r->rest = false;
    return;
  }
  if (!r->rest_lp_init) {
    rs_v3_copy(r->gyr_lp, w);
    rs_v3_copy(r->acc_lp, acc);
    r->rest_lp_init = true;
    return;
  }
  double a = alpha(dt, REST_LP_TAU);
  lp(r->gyr_lp, w, a);
  lp(r->acc_lp, acc, a);
  double dg[3], da[3];
  rs_v3_sub(dg, w, r->gyr_lp);
  rs_v3_sub(da, acc, r->acc_lp);
  double rate[3];
  rs_v3_sub(rate, r->gyr_lp, r->bias);
  bool still = rs_v3_norm(dg) < p->rest_gyro && rs_v3_norm(da) < p->rest_acc &&
               rs_v3_norm(r->gyr_lp) < p->bias_max;
  /* a slow steady turn is not rest: allow it only while the turn rate is
   * within what the bias could still be wrong by */
  if (still && rs_v3_norm(rate) > 10.0 * p->rest_gyro)
    still = false;
  r->still_for = still ? r->still_for + dt : 0.0;
  r->rest = r->still_for >= p->rest_time;
  bias_confidence(r, p, dt);
}

static void acc_update(rs_est_robust_state *r, const rs_est_params *p, const double acc[3],
                       const double qg_acc[4], double dt) {
  double an = rs_v3_norm(acc);
  if (!(an > 0))
    return;
  /* Accelerations are rejected by the averaging itself; weighting samples
   * by how far they are from 1 g would bias the average (it drops some
   * directions of the acceleration more than others), so only samples far
   * off (a shock, a clipped axis) are left out. */
  double wgt = fabs(an - p->g) > p->acc_tol * p->g ? 0.0 : 1.0;
  r->acc_weight = wgt;
  double tau = r->t_run < p->tau_acc ? r->t_run : p->tau_acc;
  if (tau < TAU_MIN)
    tau = TAU_MIN;
  double aI[3];
  rs_q_rotate(aI, qg_acc, acc);
  double a = wgt * alpha(dt, 0.5 * tau);
  lp(r->lp1, aI, a);
  lp(r->lp2, r->lp1, a);
  /* level the average: rotate qinc so that qinc * lp2 points up (-z) */
  double aE[3], qc[4];
  rs_q_rotate(aE, r->qinc, r->lp2);
  if (rs_v3_normalize(aE) <= 0)
    return;
  const double up[3] = {0, 0, -1};
  rs_q_from_two_vectors(qc, aE, up);
  rs_q_mul(r->qinc, qc, r->qinc);
  rs_q_normalize(r->qinc);
  /* Bias from the accelerometer corrections. A gyro bias error db turns
   * the inertial frame at R(qg) db; the averaged specific force lags that
   * through the two stages, so the correction seen now is the same average
   * of R(qg) db. Keeping that average of R(qg) (mr2) maps the correction
   * back to body axes with matching delay, even while the body turns. */
  lp_mat(r->mr1, r->qg, a);
  for (int i = 0; i < 9; i++)
    r->mr2[i] += a * (r->mr1[i] - r->mr2[i]);
  if (r->t_run > p->tau_acc && !r->rest && wgt > 0) {
    double c[3], cI[3], cb[3];
    rs_q_to_rotvec(c, qc);
    rs_q_rotate_inv(cI, r->qinc, c);
    double n2 = 0;
    for (int k = 0; k < 3; k++) /* mr2 transposed */
      cb[k] = r->mr2[k] * cI[0] + r->mr2[3 + k] * cI[1] + r->mr2[6 + k] * cI[2];
    for (int i = 0; i < 9; i++)
      n2 += r->mr2[i] * r->mr2[i];
    /* fast turning shrinks the averaged matrix and the corrections alike:
     * normalise so the learning rate stays tau_b (within reason) */
    n2 = n2 / 3.0 > NORM_FLOOR ? n2 / 3.0 : NORM_FLOOR;
    rs_v3_axpy(r->bias, -1.0 / (tau_bias_moving(r, p) * n2), cb);
    clamp_bias(r->bias, p->bias_max);
  }
}

static void mag_update(rs_est_robust_state *r, const rs_est_params *p, const double mag[3],
                       double t) {
  /* the field may come slower than the IMU: its own interval */
  double dt = t > r->t_mag ? t - r->t_mag : 0.0;
  if (dt > p->max_gap)
    dt = p->max_gap;
  r->t_mag = t;
  double n = rs_v3_norm(mag);
  if (!(n > 0))
    return;
  double ql[4], mE[3];
  rs_q_mul(ql, r->qinc, r->qg);
  rs_q_rotate(mE, ql, mag);
  double hor = sqrt(mE[0] * mE[0] + mE[1] * mE[1]);
  if (hor < 1e-3 * n)
    return; /* field vertical: no heading in it */
  double dip = atan2(mE[2], hor);
  double target = -atan2(mE[1], mE[0]);
  if (!r->delta_set) {
    r->delta = target;
    r->delta_set = true;
  }
  /* disturbance: compare strength and dip with the trusted field */
  if (!r->mag_ref_set || r->t_run < p->rest_time) {
    r->mag_norm_ref = n;
    r->mag_dip_ref = dip;
    r->mag_ref_set = true;
  }
  bool off = fabs(n - r->mag_norm_ref) > p->mag_norm_tol * r->mag_norm_ref ||
             fabs(dip - r->mag_dip_ref) > p->mag_dip_tol;
  if (off) {
    /* a steady new field (moved to another place) is accepted after a while */
    bool same = fabs(n - r->mag_norm_cand) <= p->mag_norm_tol * r->mag_norm_cand &&
                fabs(dip - r->mag_dip_cand) <= p->mag_dip_tol;
    if (r->cand_for > 0 && same) {
      r->cand_for += dt;
      double a = alpha(dt, 1.0);
      r->mag_norm_cand += a * (n - r->mag_norm_cand);
      r->mag_dip_cand += a * (dip - r->mag_dip_cand);
    } else {
      r->mag_norm_cand = n;
      r->mag_dip_cand = dip;
      r->cand_for = dt > 0 ? dt : 1e-6;
    }
    if (r->cand_for >= p->mag_new_field) {
      r->mag_norm_ref = r->mag_norm_cand;
      r->mag_dip_ref = r->mag_dip_cand;
      off = false;
    }
  }
  r->mag_disturbed = off;
  if (off) {
    r->mag_undisturbed_for = 0;
    return;
  }
  r->cand_for = 0;
  r->mag_undisturbed_for += dt;
  /* the trusted field follows slow changes */
  double ar = alpha(dt, 10.0 * p->tau_mag);
  r->mag_norm_ref += ar * (n - r->mag_norm_ref);
  r->mag_dip_ref += ar * (dip - r->mag_dip_ref);
  /* at rest the gyro adds nothing to average the field against */
  double tau_nom = r->rest ? p->tau_mag_fast : interp_conf(r, p->tau_mag_fast, p->tau_mag);
  double tau = r->t_run < tau_nom ? r->t_run : tau_nom;
  if (tau < TAU_MIN)
    tau = TAU_MIN;
  double err = rs_wrap_pi(target - r->delta);
  double step = alpha(dt, tau) * err;
  r->delta = rs_wrap_pi(r->delta + step);
  /* bias from the heading corrections: they lag the heading drift (the
   * vertical's body axis dotted with db) through the first-order loop of
   * tau, so that same average of the body-frame vertical maps them back */
  double ub[3];
  const double down[3] = {0, 0, 1};
  rs_q_rotate_inv(ub, ql, down);
  lp(r->vm, ub, alpha(dt, tau));
  if (r->t_run > p->tau_mag && !r->rest && dt > 0) {
    double n2 = rs_v3_dot(r->vm, r->vm);
    n2 = n2 > NORM_FLOOR ? n2 : NORM_FLOOR;
    double tb = tau_bias_moving(r, p);
    if (tb < 2.0 * p->tau_mag) /* keeps this slower loop damped */
      tb = 2.0 * p->tau_mag;
    rs_v3_axpy(r->bias, -step / (tb * n2), r->vm);
    clamp_bias(r->bias, p->bias_max);
  }
}

bool rs_est_robust_update(rs_est_robust_state *r, const rs_est_params *p,
                          const rs_est_sample *s) {
  const double *acc = s->has_accel && rs_v3_finite(s->accel) ? s->accel : NULL;
  const double *mag = s->has_mag && rs_v3_finite(s->mag) ? s->mag : NULL;
  double rot[3], w_now[3];
  if (!r->started) {
    if (!acc)
      return false;
    start(r, acc, mag, s->t);
    if (rs_est_rotation(s, 0.0, r->w_prev, false, rot, w_now)) {
      rs_v3_copy(r->w_prev, w_now);
      r->have_w = true;
    }
    return false;
  }
  bool rate = (s->has_gyro && rs_v3_finite(s->gyro)) ||
              (s->has_dangle && rs_v3_finite(s->dangle) && s->dangle_dt > 0);
  if (!rate) {
    /* a field sample on its own (the magnetometer runs on its own clock):
     * use it, and leave the gyro integration's time alone so the next
     * block still covers its whole interval */
    if (mag && fabs(s->t - r->t_prev) <= p->max_gap) {
      /* the attitude at the field's instant: carried by the last rate */
      double qg[4], dq[4], w[3];
      rs_q_copy(qg, r->qg);
      if (r->have_w) {
        rs_v3_sub(w, r->w_prev, r->bias);
        rs_v3_scale(w, w, s->t - r->t_prev);
        rs_q_from_rotvec(dq, w);
        rs_q_mul(r->qg, r->qg, dq);
      }
      mag_update(r, p, mag, s->t);
      rs_q_copy(r->qg, qg);
    }
    return false;
  }
  double dt = s->t - r->t_prev;
  if (!(dt > 0.0))
    return false; /* repeated or out-of-order time: nothing to integrate */
  if (dt > p->max_gap) {
    if (acc) {
      double bias[3];
      rs_v3_copy(bias, r->bias); /* the bias survives a restart */
      start(r, acc, mag, s->t);
      rs_v3_copy(r->bias, bias);
    } else {
      r->started = false;
    }
    return true;
  }
  bool have_rot = rs_est_rotation(s, dt, r->w_prev, r->have_w, rot, w_now);
  /* where the body was when the accelerometer read: now, or for a block
   * (the firmware's mean specific force beside its delta angle) half-way */
  double qg_acc[4];
  if (have_rot) {
    double dq[4], half[3];
    rs_v3_axpy(rot, -dt, r->bias);
    rs_q_copy(qg_acc, r->qg);
    if (s->has_dangle && s->dangle_dt > 0) {
      rs_v3_scale(half, rot, 0.5 * fmin(s->dangle_dt, dt) / dt);
      rs_q_from_rotvec(dq, half);
      rs_q_mul(qg_acc, r->qg, dq);
      /* the part of a gap before the block came first */
      if (dt > s->dangle_dt) {
        rs_v3_scale(half, rot, (dt - s->dangle_dt) / dt);
        rs_q_from_rotvec(dq, half);
        rs_q_mul(qg_acc, qg_acc, dq);
      }
    }
    rs_q_from_rotvec(dq, rot);
    rs_q_mul(r->qg, r->qg, dq);
    rs_q_normalize(r->qg);
    if (!(s->has_dangle && s->dangle_dt > 0))
      rs_q_copy(qg_acc, r->qg);
    rs_v3_copy(r->w_prev, w_now);
    r->have_w = true;
  } else {
    rs_q_copy(qg_acc, r->qg);
  }
  r->t_prev = s->t;
  r->t_run += dt;
  rest_detect(r, p, have_rot ? w_now : NULL, acc, dt);
  if (r->rest && p->tau_bias_rest > 0) {
    double b[3];
    rs_v3_sub(b, r->gyr_lp, r->bias);
    rs_v3_axpy(r->bias, alpha(dt, p->tau_bias_rest), b);
    clamp_bias(r->bias, p->bias_max);
  }
  if (acc)
    acc_update(r, p, acc, qg_acc, dt);
  if (mag)
    mag_update(r, p, mag, s->t);
  return false;
}
