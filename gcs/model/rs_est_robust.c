/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The robust attitude filter (ours, the default). The attitude is kept as
 * three parts,
 *
 *   q = Rz(delta) * qa * qg
 *
 * qg      the gyro integrated from the start, bias removed (body -> an
 *         "inertial" frame that turns only as fast as the bias is wrong);
 * qa      the inclination correction (inertial -> levelled frame), from
 *         the accelerometer;
 * delta   the heading of the levelled frame about the vertical, from the
 *         magnetometer.
 *
 * Why each part is shaped as it is:
 *
 * Accelerometer. In the inertial frame gravity is constant, while the
 * body's own accelerations are the changes of a bounded velocity: their
 * average over a few seconds is small however hard the body is shaken or
 * carried about. So the specific force is rotated into the inertial frame
 * and averaged there (two first-order stages, tau_acc in all); qa is then
 * set, every sample, to level that average. Every sample counts, shocks
 * included: leaving some out would bias the average (it would drop some
 * phases of a motion and keep others).
 *
 * Gyro bias. A Kalman filter on the three bias components. At rest the
 * averaged gyro measures the bias directly. While moving, the turn qa had
 * to make is the inertial frame's drift, which is R(body -> level) times
 * the bias error, seen through the same averaging; averaging R, and R
 * times the bias in use, the same way turns each correction into a
 * measurement of the horizontal bias components (the vertical one is
 * observed as the body turns, or by the heading loop). A bias not observed
 * is slowly forgotten back to its initial uncertainty.
 *
 * Magnetometer. It only ever turns the heading (delta), never the tilt,
 * by a first-order loop of tau_mag towards the field's horizontal
 * direction. The field is trusted while its strength and dip stay near a
 * reference learned from it; otherwise the gyro carries the heading. A
 * field that stays off is accepted as a new reference only once it has
 * been steady in the inertial frame for mag_new_field seconds while the
 * body turned at least mag_new_turn: a field fixed to the body (a magnet
 * or iron on the rig) turns with the body, so it never passes that test,
 * whereas the Earth's field in a new place does. Until the inclination
 * has settled after a start the reference is the mean field so far (a rig
 * started while moving would otherwise learn a wrong dip).
 *
 * Time: every rate uses the actual dt; gaps up to max_gap are bridged with
 * the gyro; a longer one restarts the attitude but keeps the bias.
 */
#include <math.h>
#include <string.h>

#include "rs_estimator.h"
#include "rs_maths.h"

/* gyro and accelerometer smoothing for the rest detector */
#define REST_LP_TAU 0.5
/* smoothing of the field's strength and dip before they are judged */
#define MAG_LP_TAU 0.05
/* the reference field follows slow changes of an accepted field */
#define MAG_REF_TAU 20.0
/* a candidate field is steady while its inertial-frame vector stays within
 * this fraction of its strength (about 8 degrees) */
#define MAG_CAND_TOL 0.15
/* how much slower the bias about the vertical may drift (see bias_predict) */
#define BIAS_VERTICAL_WALK 1e-4
/* the body-fixed offset fit (offset_fit): its memory, the least turn it
 * needs, the largest residual it may leave (of the field strength), and
 * the smallest offset worth removing (of the field strength) */
#define HI_TAU 7.0
#define HI_MIN_TURN 0.15
#define HI_MAX_RES 0.12
#define HI_MIN_OFFSET 0.05
#define HI_MAX_RES_RATIO 0.7
/* a gap of at least GAP_MIN s that the body turned through more than
 * GAP_MAX_TURN rad (by the rates around it) restarts the estimate */
#define GAP_MIN 0.25
#define GAP_MAX_TURN (30.0 * RS_DEG)
/* The heading's uncertainty (heading_sigma, rad): while a clean field
 * corrects it, with a field whose offset was removed, before any field;
 * and how fast it grows with the gyro alone (rad/s: the drift of a gyro in
 * brisk motion, its scale and the bias left). The offline estimator
 * weighs its two directions by it. */
#define HEADING_SIGMA_FIELD (1.0 * RS_DEG)
#define HEADING_SIGMA_OFFSET (3.0 * RS_DEG)
#define HEADING_SIGMA_NONE RS_PI
#define HEADING_DRIFT (0.05 * RS_DEG)

static double alpha(double dt, double tau) { return tau > 0 ? 1.0 - exp(-dt / tau) : 1.0; }

static void lp2_update(rs_est_lp2 *f, const double *x, int n, double dt, double tau) {
  if (f->t_fill < tau) {
    /* until the first time constant has passed: the mean of all so far */
    f->n_fill++;
    for (int i = 0; i < n; i++) {
      f->s1[i] += (x[i] - f->s1[i]) / (double)f->n_fill;
      f->s2[i] = f->s1[i];
    }
    f->t_fill += dt > 0 ? dt : 0.0;
    return;
  }
  double a = alpha(dt, 0.5 * tau);
  for (int i = 0; i < n; i++) {
    f->s1[i] += a * (x[i] - f->s1[i]);
    f->s2[i] += a * (f->s1[i] - f->s2[i]);
  }
}

static bool lp2_filled(const rs_est_lp2 *f, double tau) { return f->t_fill >= tau; }

static void clamp_bias(double b[3], double max) {
  for (int i = 0; i < 3; i++) {
    if (b[i] > max)
      b[i] = max;
    if (b[i] < -max)
      b[i] = -max;
  }
}

void rs_est_robust_reset(rs_est_robust_state *r) {
  memset(r, 0, sizeof *r);
  rs_q_identity(r->qg);
  rs_q_identity(r->qa);
}

void rs_est_robust_seed_bias(rs_est_robust_state *r, const double bias[3], const double P[9]) {
  memcpy(r->bias, bias, sizeof r->bias);
  memcpy(r->P, P, sizeof r->P);
}

/* (Re)start from one accelerometer sample: the inertial frame is the body
 * at this instant, qa levels it, the heading waits for the field. The bias
 * and its covariance are kept by the caller across a restart. */
static void start(rs_est_robust_state *r, const rs_est_params *p, const double acc[3], double t) {
  double bias[3], P[9];
  bool keep = r->P[0] > 0;
  memcpy(bias, r->bias, sizeof bias);
  memcpy(P, r->P, sizeof P);
  /* the field, like the bias, has not changed over a gap */
  bool field = r->mag_ref_learned;
  double norm = r->mag_norm_ref, dip = r->mag_dip_ref;
  rs_est_robust_reset(r);
  if (field) {
    r->mag_ref_learned = true;
    r->mag_norm_ref = norm;
    r->mag_dip_ref = dip;
  }
  if (keep) {
    memcpy(r->bias, bias, sizeof bias);
    memcpy(r->P, P, sizeof P);
  } else {
    double v = p->bias_sigma_init * p->bias_sigma_init;
    r->P[0] = r->P[4] = r->P[8] = v;
  }
  const double up[3] = {0, 0, -1};
  double a[3];
  rs_v3_copy(a, acc);
  if (rs_v3_normalize(a) > 0)
    rs_q_from_two_vectors(r->qa, a, up);
  r->t_prev = t;
  r->t_mag = t;
  r->heading_sigma = HEADING_SIGMA_NONE;
  r->started = true;
}

/* Kalman measurement update of the bias: y = H b + noise (m rows, each of
 * variance var, independent). */
static void bias_measure(rs_est_robust_state *r, const rs_est_params *p, const double H[][3],
                         const double *y, int m, double var) {
  double PHt[3][3] = {{0}}, S[3][3] = {{0}}, Si[3][3] = {{0}};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < m; j++)
      for (int k = 0; k < 3; k++)
        PHt[i][j] += r->P[3 * i + k] * H[j][k];
  for (int i = 0; i < m; i++)
    for (int j = 0; j < m; j++) {
      for (int k = 0; k < 3; k++)
        S[i][j] += H[i][k] * PHt[k][j];
      if (i == j)
        S[i][j] += var;
    }
  double Sc[9], Sic[9]; /* S and its inverse packed m x m */
  for (int i = 0; i < m; i++)
    for (int j = 0; j < m; j++)
      Sc[m * i + j] = S[i][j];
  if (!rs_la_spd_inverse(Sic, Sc, (size_t)m))
    return;
  for (int i = 0; i < m; i++)
    for (int j = 0; j < m; j++)
      Si[i][j] = Sic[m * i + j];
  double K[3][3] = {{0}};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < m; j++)
      for (int k = 0; k < m; k++)
        K[i][j] += PHt[i][k] * Si[k][j];
  double e[3];
  for (int j = 0; j < m; j++)
    e[j] = y[j] - (H[j][0] * r->bias[0] + H[j][1] * r->bias[1] + H[j][2] * r->bias[2]);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < m; j++)
      r->bias[i] += K[i][j] * e[j];
  clamp_bias(r->bias, p->bias_max);
  /* P -= K H P = K (P H^T)^T */
  double P[9];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      double s = 0;
      for (int k = 0; k < m; k++)
        s += K[i][k] * PHt[j][k];
      P[3 * i + j] = r->P[3 * i + j] - s;
    }
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      r->P[3 * i + j] = 0.5 * (P[3 * i + j] + P[3 * j + i]);
}

/* The bias drifts (a random walk of bias_walk), so its uncertainty grows,
 * up to the initial one. While moving only in the horizontal plane of the
 * levelled frame, which the accelerometer observes: uncertainty grown
 * where nothing measures it would let the noise of other measurements leak
 * in through their correlations (the bias about the vertical is measured
 * only as the body turns). At rest all three are measured. */
static void bias_predict(rs_est_robust_state *r, const rs_est_params *p, double dt) {
  double v0 = p->bias_sigma_init * p->bias_sigma_init;
  double q = p->bias_walk * p->bias_walk * dt;
  double qL[4], R[3][3];
  rs_q_mul(qL, r->qa, r->qg);
  rs_q_to_dcm(R, qL);
  const double w[3] = {q, q, r->rest ? q : q * BIAS_VERTICAL_WALK};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      double s = 0;
      for (int k = 0; k < 3; k++)
        s += R[k][i] * w[k] * R[k][j];
      r->P[3 * i + j] += s;
    }
  for (int i = 0; i < 3; i++) {
    if (r->P[4 * i] <= v0)
      continue;
    double f = sqrt(v0 / r->P[4 * i]);
    for (int j = 0; j < 3; j++) {
      r->P[3 * i + j] *= f;
      r->P[3 * j + i] *= f;
    }
  }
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
    rs_v3_copy(r->acc_lp_rest, acc);
    r->rest_lp_init = true;
    return;
  }
  double a = alpha(dt, REST_LP_TAU);
  double dg[3], da[3];
  for (int i = 0; i < 3; i++) {
    r->gyr_lp[i] += a * (w[i] - r->gyr_lp[i]);
    r->acc_lp_rest[i] += a * (acc[i] - r->acc_lp_rest[i]);
  }
  rs_v3_sub(dg, w, r->gyr_lp);
  rs_v3_sub(da, acc, r->acc_lp_rest);
  bool still = rs_v3_norm(dg) < p->rest_gyro && rs_v3_norm(da) < p->rest_acc &&
               rs_v3_norm(r->gyr_lp) < p->bias_max;
  r->still_for = still ? r->still_for + dt : 0.0;
  r->rest = r->still_for >= p->rest_time;
}

static void acc_update(rs_est_robust_state *r, const rs_est_params *p, const double acc[3],
                       const double qg_acc[4], double dt) {
  if (!(rs_v3_norm(acc) > 0))
    return;
  double aI[3], aL[3], qc[4];
  rs_q_rotate(aI, qg_acc, acc);
  lp2_update(&r->acc_lp, aI, 3, dt, p->tau_acc);
  rs_q_rotate(aL, r->qa, r->acc_lp.s2);
  if (rs_v3_normalize(aL) <= 0)
    return;
  const double up[3] = {0, 0, -1};
  rs_q_from_two_vectors(qc, aL, up);
  rs_q_mul(r->qa, qc, r->qa);
  rs_q_normalize(r->qa);

  /* the bias measurement this correction makes (see the top) */
  double qL[4], RL[3][3], Rb[3];
  rs_q_mul(qL, r->qa, r->qg);
  rs_q_to_dcm(RL, qL);
  rs_m3_mul_v(Rb, RL, r->bias);
  bool filled = lp2_filled(&r->rot_lp, p->tau_acc);
  lp2_update(&r->rot_lp, (const double *)RL, 9, dt, p->tau_acc);
  lp2_update(&r->rb_lp, Rb, 3, dt, p->tau_acc);
  if (!filled || r->rest || !(dt > 0) || !(p->bias_noise_motion > 0))
    return;
  double c[3];
  rs_q_to_rotvec(c, qc);
  double H[2][3], y[2];
  for (int j = 0; j < 2; j++) {
    for (int k = 0; k < 3; k++)
      H[j][k] = r->rot_lp.s2[3 * j + k];
    y[j] = r->rb_lp.s2[j] - c[j] / dt;
  }
  double s = p->bias_noise_motion;
  bias_measure(r, p, (const double(*)[3])H, y, 2, s * s / dt);
}

/* The field's strength, dip and horizontal direction in the levelled
 * frame. False when it is (nearly) vertical: no heading in it. */
static bool field_angles(const rs_est_robust_state *r, const double m[3], double *n, double *dip,
                         double *dir) {
  double qL[4], mL[3];
  rs_q_mul(qL, r->qa, r->qg);
  rs_q_rotate(mL, qL, m);
  *n = rs_v3_norm(mL);
  double hor = sqrt(mL[0] * mL[0] + mL[1] * mL[1]);
  if (!(*n > 0) || hor < 1e-3 * *n)
    return false;
  *dip = atan2(mL[2], hor);
  *dir = atan2(mL[1], mL[0]);
  return true;
}

/* The body-fixed offset fit. Over the last HI_TAU seconds the readings are
 * modelled as m = R(qg)^T c + b: an unknown field c constant in the
 * inertial frame plus an unknown offset b fixed to the body. Least squares
 * needs only running sums; eliminating c leaves
 *   (W I - S_R^T S_R / W) b = S_m - S_R^T S_Rm / W,
 * whose matrix (divided by W) measures how much the body turned: 0 for
 * no turn about an axis, up to 1. The fit is trusted when the body turned
 * about every axis and the model explains the readings closely. */
static void offset_fit(rs_est_robust_state *r, const double m[3], double dt) {
  double R[3][3];
  rs_q_to_dcm(R, r->qg);
  double l = exp(-dt / HI_TAU);
  r->hi_W = l * r->hi_W + 1.0;
  r->hi_Smm = l * r->hi_Smm + rs_v3_dot(m, m);
  for (int i = 0; i < 3; i++) {
    r->hi_Sm[i] = l * r->hi_Sm[i] + m[i];
    double Rm = R[i][0] * m[0] + R[i][1] * m[1] + R[i][2] * m[2];
    r->hi_SRm[i] = l * r->hi_SRm[i] + Rm;
  }
  for (int i = 0; i < 9; i++)
    r->hi_SR[i] = l * r->hi_SR[i] + R[i / 3][i % 3];
  r->hi_good = false;
  double W = r->hi_W;
  if (W < 10.0)
    return;
  double M[9], rhs[3];
  for (int i = 0; i < 3; i++) {
    double s = 0;
    for (int k = 0; k < 3; k++)
      s += r->hi_SR[3 * k + i] * r->hi_SRm[k];
    rhs[i] = r->hi_Sm[i] - s / W;
    for (int j = 0; j < 3; j++) {
      double t = 0;
      for (int k = 0; k < 3; k++)
        t += r->hi_SR[3 * k + i] * r->hi_SR[3 * k + j];
      M[3 * i + j] = (i == j ? W : 0.0) - t / W;
    }
  }
  double Mn[9];
  for (int i = 0; i < 9; i++)
    Mn[i] = M[i] / W;
  double eig[3], vec[9];
  r->hi_turn = rs_la_sym_eigen(eig, vec, Mn, 3) ? eig[0] : 0; /* the smallest */
  if (r->hi_turn < HI_MIN_TURN)
    return;
  double b[3], c[3]; /* M is positive definite once the body has turned */
  if (!rs_la_cholesky_solve(b, M, rhs, 3))
    return;
  for (int i = 0; i < 3; i++)
    c[i] = (r->hi_SRm[i] -
            (r->hi_SR[3 * i] * b[0] + r->hi_SR[3 * i + 1] * b[1] + r->hi_SR[3 * i + 2] * b[2])) /
           W;
  double cSRb = 0;
  for (int i = 0; i < 3; i++)
    cSRb +=
        c[i] * (r->hi_SR[3 * i] * b[0] + r->hi_SR[3 * i + 1] * b[1] + r->hi_SR[3 * i + 2] * b[2]);
  double res2 = (r->hi_Smm - 2.0 * (rs_v3_dot(c, r->hi_SRm) + rs_v3_dot(b, r->hi_Sm)) +
                 W * rs_v3_dot(c, c) + 2.0 * cSRb + W * rs_v3_dot(b, b)) /
                W;
  double cn = rs_v3_norm(c);
  r->hi_res = res2 > 0 ? sqrt(res2) / (cn > 0 ? cn : 1.0) : 0.0;
  /* the same without an offset: c alone, the mean of R m */
  double res02 = (r->hi_Smm - rs_v3_dot(r->hi_SRm, r->hi_SRm) / W) / W;
  r->hi_res0 = res02 > 0 ? sqrt(res02) / (cn > 0 ? cn : 1.0) : 0.0;
  /* a good fit, and the offset must explain at least half of what the
   * readings vary by beyond a field constant in the inertial frame (a
   * disturbance fixed in space rather than to the body fits much worse) */
  if (r->hi_res > HI_MAX_RES || r->hi_res > HI_MAX_RES_RATIO * r->hi_res0)
    return;
  /* and this very reading must agree with the model */
  double pred[3], dm[3];
  rs_q_rotate_inv(pred, r->qg, c);
  rs_v3_add(pred, pred, b);
  rs_v3_sub(dm, m, pred);
  if (rs_v3_norm(dm) > HI_MAX_RES * cn)
    return;
  rs_v3_copy(r->hi_b, b);
  r->hi_good = true;
}

static bool field_matches(const rs_est_robust_state *r, const rs_est_params *p, double n,
                          double dip) {
  return fabs(n - r->mag_norm_ref) <= p->mag_norm_tol * r->mag_norm_ref &&
         fabs(dip - r->mag_dip_ref) <= p->mag_dip_tol;
}

static void mag_update(rs_est_robust_state *r, const rs_est_params *p, const double mag[3],
                       double t) {
  /* the field may come slower than the IMU: its own interval */
  double dt = t > r->t_mag ? t - r->t_mag : 0.0;
  if (dt > p->max_gap)
    dt = p->max_gap;
  r->t_mag = t;
  double turned = r->turn_since_mag;
  r->turn_since_mag = 0.0;
  double n, dip, dir;
  if (!(rs_v3_norm(mag) > 0))
    return;
  offset_fit(r, mag, dt);
  if (!field_angles(r, mag, &n, &dip, &dir))
    return;
  double mI[3];
  rs_q_rotate(mI, r->qg, mag);

  if (!r->mag_lp_init) {
    r->mag_norm_lp = n;
    r->mag_dip_lp = dip;
    r->mag_lp_init = true;
  } else {
    double a = alpha(dt, MAG_LP_TAU);
    r->mag_norm_lp += a * (n - r->mag_norm_lp);
    r->mag_dip_lp += a * (dip - r->mag_dip_lp);
  }
  /* The reference: until the inclination has settled (the first tau_acc
   * after a start, when the rig may be moving) the mean of the field so
   * far, judged by nothing; then the learned field. */
  double nl = r->mag_norm_lp, dl = r->mag_dip_lp;
  bool settling = r->t_run < p->tau_acc;
  if (settling && !r->mag_ref_learned) {
    r->mag_ref_n++;
    r->mag_norm_ref += (nl - r->mag_norm_ref) / (double)r->mag_ref_n;
    r->mag_dip_ref += (dl - r->mag_dip_ref) / (double)r->mag_ref_n;
  }
  if (!settling)
    r->mag_ref_learned = true;
  bool off = !settling && !field_matches(r, p, nl, dl);
  /* A body-fixed offset the fit explains: the field without it. Such an
   * offset is a disturbance however the strength and dip happen to fall. */
  r->hi_used = false;
  if (r->hi_good && rs_v3_norm(r->hi_b) > HI_MIN_OFFSET * r->mag_norm_ref) {
    double mc[3], nc, dc, dirc;
    rs_v3_sub(mc, mag, r->hi_b);
    off = true;
    if (field_angles(r, mc, &nc, &dc, &dirc) && field_matches(r, p, nc, dc)) {
      off = false;
      nl = nc;
      dl = dc;
      dir = dirc;
      r->hi_used = true;
    }
  }
  double target = -dir;
  if (off) {
    /* is it a new field? steady in the inertial frame while turning */
    double dI[3];
    rs_v3_sub(dI, mI, r->cand_I);
    bool same = r->cand_set && fabs(nl - r->cand_norm) <= p->mag_norm_tol * r->cand_norm &&
                fabs(dl - r->cand_dip) <= p->mag_dip_tol &&
                rs_v3_norm(dI) <= MAG_CAND_TOL * r->cand_norm;
    if (same) {
      r->cand_for += dt;
      r->cand_turn += turned;
      double a = alpha(dt, 1.0);
      r->cand_norm += a * (nl - r->cand_norm);
      r->cand_dip += a * (dl - r->cand_dip);
      for (int i = 0; i < 3; i++)
        r->cand_I[i] += a * (mI[i] - r->cand_I[i]);
    } else {
      r->cand_set = true;
      r->cand_norm = nl;
      r->cand_dip = dl;
      rs_v3_copy(r->cand_I, mI);
      r->cand_for = 0.0;
      r->cand_turn = 0.0;
    }
    if (r->cand_for >= p->mag_new_field && r->cand_turn >= p->mag_new_turn) {
      /* accepted: its horizontal direction is north from now on */
      r->mag_norm_ref = r->cand_norm;
      r->mag_dip_ref = r->cand_dip;
      off = false;
      r->mag_steady_for = p->mag_min_steady;
    }
  }
  r->mag_disturbed = off;
  if (off) {
    r->mag_steady_for = 0.0;
    return;
  }
  r->cand_set = false;
  r->mag_steady_for += dt;
  if (r->mag_steady_for < p->mag_min_steady && r->delta_set)
    return;
  double ar = alpha(dt, MAG_REF_TAU);
  r->mag_norm_ref += ar * (nl - r->mag_norm_ref);
  r->mag_dip_ref += ar * (dl - r->mag_dip_ref);
  if (!r->delta_set) {
    r->delta = target;
    r->delta_set = true;
    r->n_mag = 1;
    r->heading_sigma = HEADING_SIGMA_FIELD;
    return;
  }
  /* a first-order loop, averaging the first samples evenly */
  r->n_mag++;
  double k = alpha(dt, p->tau_mag);
  if (k < 1.0 / (double)r->n_mag)
    k = 1.0 / (double)r->n_mag;
  r->delta = rs_wrap_pi(r->delta + k * rs_wrap_pi(target - r->delta));
  /* a field with an offset removed is a weaker reference than a clean one */
  r->heading_sigma =
      fmin(r->heading_sigma, r->hi_used ? HEADING_SIGMA_OFFSET : HEADING_SIGMA_FIELD);
}

/* The body rotation over the sample set, bias removed; qg_acc gets the
 * attitude at the accelerometer's instant (mid-block for the firmware's
 * block means). Returns false without gyro data. */
static bool propagate(rs_est_robust_state *r, const rs_est_sample *s, double dt, double qg_acc[4],
                      double w_now[3]) {
  double rot[3];
  if (!rs_est_rotation(s, dt, r->w_prev, false, rot, w_now)) {
    rs_q_copy(qg_acc, r->qg);
    return false;
  }
  double dq[4], part[3];
  rs_v3_axpy(rot, -dt, r->bias);
  r->turn_since_mag += rs_v3_norm(rot);
  rs_q_copy(qg_acc, r->qg);
  bool block = s->has_dangle && s->dangle_dt > 0;
  if (block) {
    /* the part of a gap before the block came first, then half the block */
    double before = dt > s->dangle_dt ? dt - s->dangle_dt : 0.0;
    rs_v3_scale(part, rot, (before + 0.5 * fmin(s->dangle_dt, dt)) / dt);
    rs_q_from_rotvec(dq, part);
    rs_q_mul(qg_acc, r->qg, dq);
  }
  rs_q_from_rotvec(dq, rot);
  rs_q_mul(r->qg, r->qg, dq);
  rs_q_normalize(r->qg);
  if (!block)
    rs_q_copy(qg_acc, r->qg);
  rs_v3_copy(r->w_prev, w_now);
  r->have_w = true;
  return true;
}

/* A gap the gyro cannot bridge: longer than a sample interval and with
 * the body turning so fast on either side of it that the rotation across
 * it is a guess. A fresh start from the accelerometer is better then. */
static bool gap_lost_attitude(const rs_est_robust_state *r, const rs_est_sample *s, double dt) {
  double uncovered = dt;
  if (s->has_dangle && s->dangle_dt > 0)
    uncovered = dt - s->dangle_dt;
  if (uncovered < GAP_MIN)
    return false;
  double w = r->have_w ? rs_v3_norm(r->w_prev) : 0.0;
  if (s->has_gyro && rs_v3_finite(s->gyro))
    w = fmax(w, rs_v3_norm(s->gyro));
  else if (s->has_dangle && s->dangle_dt > 0 && rs_v3_finite(s->dangle))
    w = fmax(w, rs_v3_norm(s->dangle) / s->dangle_dt);
  return w * uncovered > GAP_MAX_TURN;
}

bool rs_est_robust_update(rs_est_robust_state *r, const rs_est_params *p, const rs_est_sample *s) {
  const double *acc = s->has_accel && rs_v3_finite(s->accel) ? s->accel : NULL;
  const double *mag = s->has_mag && rs_v3_finite(s->mag) ? s->mag : NULL;
  double w_now[3], rot[3];
  if (!r->started) {
    if (!acc)
      return false;
    start(r, p, acc, s->t);
    if (rs_est_rotation(s, 0.0, r->w_prev, false, rot, w_now)) {
      rs_v3_copy(r->w_prev, w_now);
      r->have_w = true;
    }
    if (mag)
      mag_update(r, p, mag, s->t);
    return false;
  }
  bool rate = (s->has_gyro && rs_v3_finite(s->gyro)) ||
              (s->has_dangle && rs_v3_finite(s->dangle) && s->dangle_dt > 0);
  if (!rate) {
    /* a field sample on its own (the magnetometer runs on its own clock):
     * used at its own instant, the attitude carried there by the last rate;
     * the gyro integration's time is left alone so the next block still
     * covers its whole interval */
    if (mag && fabs(s->t - r->t_prev) <= p->max_gap) {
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
  if (dt > p->max_gap || gap_lost_attitude(r, s, dt)) {
    if (acc) {
      start(r, p, acc, s->t);
      if (mag)
        mag_update(r, p, mag, s->t);
    } else {
      r->started = false;
    }
    return true;
  }
  double qg_acc[4];
  bool have_rot = propagate(r, s, dt, qg_acc, w_now);
  r->t_prev = s->t;
  r->t_run += dt;
  r->heading_sigma += HEADING_DRIFT * dt;
  bias_predict(r, p, dt);
  rest_detect(r, p, have_rot ? w_now : NULL, acc, dt);
  if (r->rest && p->bias_noise_rest > 0) {
    const double I[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    double s2 = p->bias_noise_rest * p->bias_noise_rest;
    bias_measure(r, p, I, r->gyr_lp, 3, s2 / dt);
  }
  if (acc)
    acc_update(r, p, acc, qg_acc, dt);
  if (mag)
    mag_update(r, p, mag, s->t);
  return false;
}
