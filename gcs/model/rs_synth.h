/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Synthetic sensor data with known truth: motion generators and a sensor
 * noise model, for the accuracy tests, the benchmark and anyone who wants
 * data with truth while the emulated board is not at hand.
 *
 * Motions: "flight" is the multicopter model flying the attitude-step
 * manoeuvre (rs_flight); "tumble" turns a hand-held rig through every
 * orientation with smooth random rates and small translations.
 * Sensors: gyro with bias, bias random walk and white noise; accelerometer
 * with bias and noise; magnetometer reading a fixed earth field (plus an
 * optional disturbance window) with noise; rates and dropouts configurable.
 * Everything is deterministic for a given seed.
 */
#pragma once

#include <stdbool.h>
#include <stddef.h>

#include "rs_estimator.h"
#include "rs_flight.h"

typedef struct {
  double rate;                   /* Hz, IMU sample rate */
  double mag_rate;               /* Hz, magnetometer rate (<= rate); 0: none */
  double gyro_noise;             /* rad/s/sqrt(Hz), white noise density */
  double gyro_bias[3];           /* rad/s, initial bias */
  double gyro_bias_walk;         /* rad/s/sqrt(s), bias random walk */
  double acc_noise;              /* m/s^2/sqrt(Hz) */
  double acc_bias[3];            /* m/s^2 */
  double mag_noise;              /* µT per sample, standard deviation */
  double field[3];               /* µT, earth field in NED */
  double disturb_t0, disturb_t1; /* s, window of an added field */
  double disturb[3];             /* µT, the added field (body frame) */
  double drop;                   /* probability a sample set is lost */
  double jitter;                 /* s, timestamp jitter (uniform +-) */
  double g;                      /* m/s^2 */
  unsigned long seed;
} rs_sensor_params;

typedef struct {
  double t;
  double q[4]; /* body -> NED */
  double w[3]; /* rad/s */
  double f[3]; /* m/s^2 specific force */
} rs_truth_sample;

typedef enum { RS_MOTION_FLIGHT, RS_MOTION_TUMBLE, RS_MOTION_STILL } rs_motion_kind;

typedef struct {
  rs_motion_kind kind;
  rs_flight flight;
  double t, dt_max;
  double q[4];
  double phase[3][3], freq[3][3], amp[3][3];    /* tumble rates */
  double tphase[3][2], tfreq[3][2], tamp[3][2]; /* tumble translation */
  double g;
} rs_motion;

typedef struct {
  rs_sensor_params p;
  unsigned long long rng;
  double bias[3];
  double t_next_mag;
  double t_prev_sample;
  bool have_prev;
} rs_sensor_model;

/* Defaults: MPU6050-like noise (0.005 deg/s/sqrt(Hz) gyro, 400 µg/sqrt(Hz)
 * accelerometer), 100 Hz IMU, 75 Hz magnetometer, 0.3 µT noise, a field
 * of 48 µT dipping 65 deg, small biases; no drops, no jitter. */
void rs_sensor_params_default(rs_sensor_params *p);

/* A motion starting level, heading north; seed picks the tumble's rates.
 * The flight flies the lesson's airframe, or af with the second form
 * (NULL: the lesson's). False if the airframe is refused. */
bool rs_motion_init(rs_motion *m, rs_motion_kind kind, unsigned long seed);
bool rs_motion_init_airframe(rs_motion *m, rs_motion_kind kind, unsigned long seed,
                             const rs_airframe *af);
/* Advance to time t (>= the current time) and give the truth there. */
void rs_motion_advance(rs_motion *m, double t, rs_truth_sample *out);

void rs_sensor_init(rs_sensor_model *s, const rs_sensor_params *p);
/* The sensors' reading of one truth sample (time and all). Returns false
 * when the sample set is dropped (it still advances the noise processes). */
bool rs_sensor_read(rs_sensor_model *s, const rs_truth_sample *tr, rs_est_sample *out);

/* Fill up to n samples of a run of `seconds` (truth optional, may be NULL).
 * Returns the number of sample sets written (dropped ones are skipped in
 * both arrays, so the two stay paired). */
size_t rs_synth_run(rs_motion_kind kind, const rs_sensor_params *p, const rs_airframe *af,
                    double seconds, rs_est_sample *samples, rs_truth_sample *truth, size_t n);
/* "flight", "tumble", "still" -> *out; false (*out untouched) when unknown. */
bool rs_motion_kind_parse(const char *name, rs_motion_kind *out);

/* Uniform and normal deviates from the model's generator. */
double rs_synth_uniform(unsigned long long *state);
double rs_synth_normal(unsigned long long *state);
