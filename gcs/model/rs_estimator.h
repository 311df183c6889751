/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Attitude estimators behind one interface. Every estimator is fed the same
 * sample sets and gives the same output, so the comparison, the CLI and the
 * GUI can run any of them, or all of them side by side.
 *
 *   rs_est e;
 *   rs_est_params p;
 *   rs_est_params_default(&p);
 *   rs_est_init(&e, RS_EST_ROBUST, &p);
 *   for each sample set s:  rs_est_update(&e, &s);  rs_est_quat(&e, q);
 *
 * Samples: body frame x forward, y right, z down; gyro in rad/s and/or the
 * angle the gyro integrated over dangle_dt seconds ending at t (what the
 * rig's firmware sends: the sum of a block of raw samples); accelerometer as
 * specific force in m/s^2 (reads about (0, 0, -g) when level and still);
 * magnetometer in µT, calibrated (hard and soft iron removed), or absent.
 * The output q (Hamilton, scalar first) rotates body vectors into NED,
 * with north the horizontal direction of the magnetic field.
 *
 * Start: every filter starts at the first sample set with an accelerometer
 * reading (roll and pitch from gravity). Its heading comes from the field of
 * that set (or the one held for it); without one the yaw is 0 until the
 * first field sample arrives, which then turns the estimate about the
 * vertical to magnetic north once (strapdown, Mahony, Madgwick; the robust
 * filter keeps its own heading offset). Before the first accelerometer
 * reading there is no estimate (rs_est_quat returns false).
 *
 * Timestamps may be irregular and frames may be missing: a sample whose t
 * is not after the previous one is ignored, a gap up to max_gap is bridged
 * with the gyro, and a longer gap restarts the estimate from the
 * accelerometer and magnetometer. The magnetometer may come in sample sets
 * of its own (it runs on its own clock): the robust filter uses each at its
 * own time (the attitude carried forward with the gyro rate); the others
 * hold it for the next sample set with an accelerometer (within
 * RS_EST_MAG_HOLD seconds), as they need both at once.
 */
#pragma once

#include <stdbool.h>
#include <stddef.h>

typedef struct {
  double t; /* s */
  bool has_gyro;
  double gyro[3]; /* rad/s */
  bool has_dangle;
  double dangle[3]; /* rad, integrated over the dangle_dt seconds before t */
  double dangle_dt; /* s */
  bool has_accel;
  double accel[3]; /* m/s^2, specific force */
  bool has_mag;
  double mag[3]; /* µT */
} rs_est_sample;

#define RS_EST_MAG_HOLD 0.2 /* s */

typedef enum {
  RS_EST_STRAPDOWN, /* gyro only, from the first accelerometer/magnetometer fix */
  RS_EST_ACCMAG,    /* accelerometer and magnetometer alone, no memory */
  RS_EST_MAHONY,    /* Mahony's explicit complementary filter */
  RS_EST_MADGWICK,  /* Madgwick's gradient-descent filter (reference) */
  RS_EST_ROBUST,    /* ours (the default): inertial-frame accelerometer
                       averaging, gyro bias filter, rest detection, magnetic
                       disturbance rejection and body-fixed offset removal */
  RS_EST_OFFLINE,   /* ours over a whole recording (rs_est_offline): the
                       robust filter forward and backward, combined; fed
                       sample by sample it is the robust filter */
  RS_EST_COUNT
} rs_est_kind;

typedef struct {
  double g;       /* m/s^2, gravity used to judge accelerations */
  double max_gap; /* s: longer gaps restart the estimate */
  /* Mahony: correction rate per unit error (rad/s) and integral gain (rad/s^2) */
  double mahony_kp, mahony_ki;
  /* Madgwick: gradient step, rad/s; madgwick_xio: the field reference at
   * half strength as in the x-io code BROAD ran (rs_est_classic.c), else
   * the paper's */
  double madgwick_beta;
  bool madgwick_xio;
  /* robust filter (rs_est_robust.c explains each) */
  double tau_acc;           /* s, specific-force averaging in the inertial frame */
  double tau_mag;           /* s, heading correction from the field */
  double bias_sigma_init;   /* rad/s, gyro bias uncertainty at the start */
  double bias_walk;         /* rad/s/sqrt(s), how fast the bias may drift
                               (its random walk; never beyond bias_sigma_init) */
  double bias_noise_motion; /* rad/s * sqrt(s), accelerometer-based bias
                               measurement noise while moving */
  double bias_noise_rest;   /* rad/s * sqrt(s), the same at rest */
  double bias_max;          /* rad/s, bound on the estimated gyro bias */
  double rest_gyro;         /* rad/s, rest threshold on the gyro deviation */
  double rest_acc;          /* m/s^2, rest threshold on the accelerometer deviation */
  double rest_time;         /* s of stillness before the rest state is entered */
  double mag_norm_tol;      /* fraction of the reference field strength */
  double mag_dip_tol;       /* rad, tolerated change of the field's dip */
  double mag_new_field;     /* s of a steady new field (while turning) before
                               it is accepted */
  double mag_new_turn;      /* rad the body must turn while a new field is
                               steady in the inertial frame */
  double mag_min_steady;    /* s undisturbed before the field corrects again */
} rs_est_params;

typedef struct {
  double t_prev;
  bool started;     /* a first fix was made */
  bool heading_set; /* ... and a field sample has set the heading */
  double q[4];      /* the estimate */
  double w_prev[3]; /* last gyro rate, for trapezoidal integration */
  bool have_w;
  double bias[3];     /* integral term (Mahony) */
  double mag_hold[3]; /* a field sample that came on its own ... */
  double t_mag_hold;
  bool mag_fresh; /* ... waiting for the next accelerometer sample */
} rs_est_simple;

/* Two first-order stages in series (a critically damped second-order
 * low-pass), n channels; before its time constant has elapsed once it is
 * the running mean of everything since the start. */
typedef struct {
  double s1[9], s2[9];
  double t_fill; /* s of input so far, while still averaging */
  unsigned long n_fill;
} rs_est_lp2;

typedef struct {
  double t_prev;
  bool started;
  double t_run; /* s since the (re)start */
  double qg[4]; /* body -> inertial frame, the gyro alone */
  double qa[4]; /* inertial -> levelled frame, from the accelerometer */
  double delta; /* rad, heading of the levelled frame about the vertical */
  bool delta_set;
  unsigned long n_mag; /* field samples used since the start */
  double w_prev[3];
  bool have_w;
  /* the accelerometer's average in the inertial frame, and for the bias
   * estimate the same average of R(body -> levelled) and of R b */
  rs_est_lp2 acc_lp, rot_lp, rb_lp;
  /* the heading loop's first-order averages of the same (vertical row) */
  double rot_lp_mag[3], rb_lp_mag;
  /* gyro bias and its covariance */
  double bias[3];
  double P[9];
  /* rest detection */
  double gyr_lp[3], acc_lp_rest[3];
  bool rest_lp_init;
  double still_for; /* s the sensors have been still */
  bool rest;
  /* the magnetic field: reference, current, candidate */
  double mag_norm_ref, mag_dip_ref;
  unsigned long mag_ref_n; /* field samples in the reference while settling */
  bool mag_ref_learned;    /* the reference is learned (kept across restarts) */
  double mag_norm_lp, mag_dip_lp;
  bool mag_lp_init;
  bool mag_disturbed;
  double mag_steady_for;                 /* s undisturbed */
  double cand_norm, cand_dip, cand_I[3]; /* a candidate new field */
  double cand_for, cand_turn;            /* s steady, rad turned meanwhile */
  bool cand_set;
  double t_mag;         /* time of the last field sample */
  double heading_sigma; /* rad, how well the heading is known */
  /* the body-fixed offset fit's running sums and result */
  double hi_W, hi_SR[9], hi_SRm[3], hi_Sm[3], hi_Smm;
  double hi_b[3], hi_turn, hi_res, hi_res0;
  bool hi_good, hi_used;
  double turn_since_mag; /* rad the body turned since the last field sample */
} rs_est_robust_state;

typedef struct {
  rs_est_kind kind;
  rs_est_params p;
  union {
    rs_est_simple s;
    rs_est_robust_state r;
  } u;
  unsigned long updates, restarts;
} rs_est;

/* Defaults: the robust filter's one fixed parameter set, and the BROAD
 * "TAGP" values for Mahony (Kp 0.74, Ki 0.0012) and Madgwick (beta 0.12). */
void rs_est_params_default(rs_est_params *p);

void rs_est_init(rs_est *e, rs_est_kind kind, const rs_est_params *p);
/* Feed one sample set. Returns false when the sample set was not used
 * (nothing finite in it); the estimate is then unchanged. */
bool rs_est_update(rs_est *e, const rs_est_sample *s);
/* Current estimate; the identity until the first fix. Returns whether the
 * estimate has started (a first accelerometer sample was seen). */
bool rs_est_quat(const rs_est *e, double q[4]);
/* Estimated gyro bias in rad/s (zero for filters that keep none). */
void rs_est_bias(const rs_est *e, double b[3]);
/* Robust filter's state flag (false for the others). */
bool rs_est_at_rest(const rs_est *e);

/* True for the robust filter and the offline estimator (which shares its
 * state: sample by sample it is the robust filter). */
static inline bool rs_est_kind_is_robust(rs_est_kind kind) {
  return kind == RS_EST_ROBUST || kind == RS_EST_OFFLINE;
}

/* The offline estimator: the attitude at every one of n sample sets from
 * the whole recording (s in time order, as rs_est_update takes them).
 * started[i] (may be NULL) says whether q[i] is an estimate. False when
 * out of memory. */
bool rs_est_offline(const rs_est_sample *s, size_t n, const rs_est_params *p, double (*q)[4],
                    bool *started);
/* The same with progress (may be NULL): called now and then with the
 * fraction done; returning false stops it (then false is returned too). */
typedef bool (*rs_est_progress_fn)(void *user, double fraction);
bool rs_est_offline_progress(const rs_est_sample *s, size_t n, const rs_est_params *p,
                             double (*q)[4], bool *started, rs_est_progress_fn progress,
                             void *user);

const char *rs_est_name(rs_est_kind kind);
/* "strapdown", "accmag", "mahony", "madgwick", "robust" (also "best"),
 * "offline" -> *out; false (*out untouched) when unknown or NULL. */
bool rs_est_kind_parse(const char *name, rs_est_kind *out);

/* Attitude from one accelerometer and (optionally, may be NULL) magnetometer
 * sample: roll and pitch from gravity, calib's tilt-compensated heading
 * (rs_heading_compute; within 10 deg of the vertical, where Euler angles
 * fail, the equivalent TRIAD construction). Without a field the yaw is 0.
 * Returns false if the accelerometer is zero or not finite. */
bool rs_accmag_quat(double q[4], const double accel[3], const double mag[3]);

/* internal: the per-filter updates (dt > 0; w the mean body rate over dt,
 * for Madgwick the rate of the current sample as in his paper) */
void rs_est_strapdown_step(rs_est_simple *s, const double w[3], double dt);
void rs_est_mahony_step(rs_est_simple *s, const rs_est_params *p, const double w[3],
                        const double *acc, const double *mag, double dt);
void rs_est_madgwick_step(rs_est_simple *s, const rs_est_params *p, const double w[3],
                          const double *acc, const double *mag, double dt);
void rs_est_robust_reset(rs_est_robust_state *r);
/* Start the robust filter with a known gyro bias (rad/s) and its
 * covariance (rad^2/s^2, row major), as the offline passes hand on. */
void rs_est_robust_seed_bias(rs_est_robust_state *r, const double bias[3], const double P[9]);
/* returns true when a long gap made it restart */
bool rs_est_robust_update(rs_est_robust_state *r, const rs_est_params *p, const rs_est_sample *s);
/* The body rotation over (t_prev, t] from a sample set: the firmware's
 * integrated angle when present (a part of a gap it does not cover is
 * bridged with the mean rate), else the trapezoid of the previous and
 * current rates. w_now gets the current rate. False without gyro data. */
bool rs_est_rotation(const rs_est_sample *s, double dt, const double w_prev[3], bool have_prev,
                     double rot[3], double w_now[3]);
