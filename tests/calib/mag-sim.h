/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Simulated magnetometer and accelerometer readings with a known
 * distortion, for the calibration tests and the benchmark.
 *
 * Earth: field F [µT] with inclination I (dip below horizontal), pointing
 * to magnetic north; gravity down (NED). A pose is yaw, pitch, roll (ZYX);
 * R rotates body vectors into NED, so a body reading is R' v_ned.
 * Magnetometer: m_raw = A m_body + b + noise, quantised to the HMC5883L's
 * LSB at gain 1090 LSB/G (0.0917 µT); noise 0.15 µT per axis as in the
 * shared recording's "unmoved" file. Accelerometer: specific force
 * (level at rest: (0, 0, -g)), noise 4 mg per axis.
 */
#pragma once

#include <math.h>

#include "../common/check.h"
#include "rs_maths.h"

#define SIM_G 9.80665
#define SIM_LSB_UT (100.0 / 1090.0)
#define SIM_MAG_NOISE_UT 0.15
#define SIM_ACC_NOISE (0.004 * SIM_G)

typedef struct {
  double field_uT, incl_deg;
  double A[3][3]; /* soft iron, symmetric */
  double b[3];    /* hard iron */
  double mag_noise, acc_noise;
  int quantise;
} sim_world;

static inline double deg2rad(double d) { return d * RS_DEG; }

/* R (body -> NED) of yaw, pitch, roll [rad] */
static inline void sim_rot(double yaw, double pitch, double roll, double R[3][3]) {
  double q[4];
  rs_q_from_euler(q, roll, pitch, yaw);
  rs_q_to_dcm(R, q);
}

/* a uniformly random rotation (from a random unit quaternion) */
static inline void sim_random_rot(test_rng *r, double R[3][3]) {
  double q[4];
  do {
    for (int i = 0; i < 4; i++)
      q[i] = test_normal(r);
  } while (rs_q_norm(q) < 1e-3);
  rs_q_normalize(q);
  rs_q_to_dcm(R, q);
}

static inline void sim_transpose_mul(const double R[3][3], const double v[3], double out[3]) {
  rs_m3_transpose_mul_v(out, R, v);
}

static inline double sim_quant(const sim_world *w, double v) {
  return w->quantise ? round(v / SIM_LSB_UT) * SIM_LSB_UT : v;
}

/* readings of a pose R: raw magnetometer [µT] and specific force [m/s²] */
static inline void sim_read(const sim_world *w, test_rng *r, const double R[3][3], double m[3],
                            double f[3]) {
  double I = deg2rad(w->incl_deg);
  double mn[3] = {w->field_uT * cos(I), 0, w->field_uT * sin(I)}, gn[3] = {0, 0, -SIM_G}, mb[3];
  sim_transpose_mul(R, mn, mb);
  for (int i = 0; i < 3; i++) {
    double v = w->A[i][0] * mb[0] + w->A[i][1] * mb[1] + w->A[i][2] * mb[2] + w->b[i];
    m[i] = sim_quant(w, v + w->mag_noise * test_normal(r));
  }
  if (f) {
    sim_transpose_mul(R, gn, f);
    for (int i = 0; i < 3; i++)
      f[i] += w->acc_noise * test_normal(r);
  }
}

/* A world with a random distortion: hard iron of hard_frac x the field in a
 * random direction, soft iron with diagonal 1 +- scale and symmetric
 * off-diagonals +- off (the extremes when extreme is set). */
static inline void sim_world_random(sim_world *w, test_rng *r, double hard_frac, double scale,
                                    double off, int extreme) {
  w->field_uT = 48;
  w->incl_deg = 60;
  w->mag_noise = SIM_MAG_NOISE_UT;
  w->acc_noise = SIM_ACC_NOISE;
  w->quantise = 1;
  double d[3], nd = 0;
  for (int i = 0; i < 3; i++) {
    d[i] = test_normal(r);
    nd += d[i] * d[i];
  }
  nd = sqrt(nd);
  for (int i = 0; i < 3; i++)
    w->b[i] = hard_frac * w->field_uT * d[i] / nd;
  for (int i = 0; i < 3; i++)
    for (int j = i; j < 3; j++) {
      double u = extreme ? ((test_next(r) & 1) ? 1 : -1) : 2 * test_uniform(r) - 1;
      w->A[i][j] = w->A[j][i] = i == j ? 1 + scale * u : off * u;
    }
}
