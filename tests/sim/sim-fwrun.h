/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Running the rig firmware in rig-sim for a test: one flat-out run with
 * its capture, truth and stats read back, and the units and helpers the
 * firmware tests share.
 */
#ifndef SIM_FWRUN_H
#define SIM_FWRUN_H

#include "sim-data.h"
#include "sim-harness.h"
#include "sim-test.h"

static const char *rig_sim, *firmware;

typedef struct {
  sim_proc p;
  char cap[400], truth[400], stats[400];
  sim_frames f;
  sim_truth_table t;
  rs_json *st;
  int rc;
} run_t;

static run_t R;

/* rig-sim flat out for duration s with extra arguments; loads the results */
static inline int run(const char *tag, double duration, const char *const extra[]) {
  if (harness_tmpdir(&R.p, tag))
    return -1;
  snprintf(R.cap, sizeof R.cap, "%s/cap.bin", R.p.dir);
  snprintf(R.truth, sizeof R.truth, "%s/truth.csv", R.p.dir);
  snprintf(R.stats, sizeof R.stats, "%s/stats.json", R.p.dir);
  char dur[32];
  snprintf(dur, sizeof dur, "%g", duration);
  const char *argv[64] = {
      rig_sim,     "--firmware", firmware,  "--speed", "0",       "--quiet", "--duration",   dur,
      "--capture", R.cap,        "--truth", R.truth,   "--stats", R.stats,   "--truth-rate", "200"};
  int n = 16;
  for (int i = 0; extra && extra[i] && n < 62; i++)
    argv[n++] = extra[i];
  argv[n] = NULL;
  if (harness_spawn(&R.p, (char *const *)argv))
    return -1;
  R.rc = harness_join(&R.p, 55);
  if (R.rc != 0) {
    fprintf(stderr, "rig-sim exited with %d\n", R.rc);
    return -1;
  }
  if (frames_load(R.cap, &R.f) || truth_load(R.truth, &R.t) || !(R.st = stats_load(R.stats))) {
    fprintf(stderr, "cannot read the run's results in %s\n", R.p.dir);
    return -1;
  }
  return 0;
}

static inline void run_free(void) {
  frames_free(&R.f);
  truth_free(&R.t);
  rs_json_free(R.st);
  R.st = NULL;
  harness_cleanup(&R.p);
}

/* ---- units ----------------------------------------------------------------- */

static inline double accel_lsb_per_ms2(int fs) { return (16384 >> fs) / 9.80665; }
static inline double gyro_lsb_per_rads(int fs) {
  static const double d[4] = {131, 65.5, 32.8, 16.4};
  return d[fs & 3] * 180 / M_PI;
}
static inline double mag_lsb_per_ut(const rs_mag *m) {
  static const double g[8] = {1370, 1090, 820, 660, 440, 390, 330, 230};
  if (m->chip == RS_MAG_CHIP_QMC5883L)
    return (m->gain ? 3000.0 : 12000.0) / 100;
  return g[m->gain & 7] / 100;
}
static inline void chip_to_body(const double c[3], double b[3]) {
  b[0] = c[0];
  b[1] = -c[1];
  b[2] = -c[2];
}

/* the sensors' biases from the truth header, body axes */
static inline void biases(double gb[3], double ab[3]) {
  double g[3], a[3];
  CHECK(truth_param(&R.t, "gyro_bias_chip_rad_s", g, 3) == 0);
  CHECK(truth_param(&R.t, "accel_bias_chip_m_s2", a, 3) == 0);
  chip_to_body(g, gb);
  chip_to_body(a, ab);
}

/* the link delivered everything intact and the decoder agrees */
static inline void check_clean_link(void) {
  CHECK_EQ_INT(R.f.c.integrity_failures, 0);
  CHECK_EQ_INT(R.f.c.lost_frames, 0);
  CHECK_EQ_INT(R.f.c.frames_ok, stats_num(R.st, "radio.down.frames_intact"));
  CHECK(R.f.n > 10);
}

static const rs_status *last_status(void) {
  const rs_msg *m = frames_last(&R.f, RS_MSG_STATUS);
  CHECK(m != NULL);
  return m ? &m->u.status : NULL;
}

/* frames of a type whose start time (rig µs) is in [a, b) s */
static inline size_t count_between(int type, double a, double b) {
  size_t k = 0;
  for (size_t i = 0; i < R.f.n; i++) {
    const rs_msg *m = &R.f.m[i];
    if (m->type != type)
      continue;
    double t = type == RS_MSG_IMU      ? m->u.imu.t_us * 1e-6
               : type == RS_MSG_MAG    ? m->u.mag.t_us * 1e-6
               : type == RS_MSG_RANGE  ? m->u.range.t_us * 1e-6
               : type == RS_MSG_STATUS ? m->u.status.uptime_ms * 1e-3
                                       : -1;
    k += t >= a && t < b;
  }
  return k;
}

/* integral of truth column c over [a, b], trapezoids on the truth rows */
static inline double truth_integral(int c, double a, double b) {
  double s = 0, h = 1e-3;
  for (double t = a; t < b; t += h) {
    double e = t + h > b ? b : t + h;
    s += (truth_at(&R.t, c, t) + truth_at(&R.t, c, e)) / 2 * (e - t);
  }
  return s;
}

static inline int fwrun_main(int argc, char **argv, const char *name,
                             void (*dispatch)(const char *)) {
  if (argc != 4) {
    fprintf(stderr, "usage: %s RIG_SIM FIRMWARE_ELF CASE\n", name);
    return 2;
  }
  rig_sim = argv[1];
  firmware = argv[2];
  if (harness_need_built((const char *const[]){rig_sim, firmware}, 2))
    return 1;
  signal(SIGPIPE, SIG_IGN);
  dispatch(argv[3]);
  run_free();
  return sim_test_done(argv[3]);
}

#endif
