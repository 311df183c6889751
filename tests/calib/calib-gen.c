/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * calib-gen: CSV files of simulated readings (mag-sim.h) for the CLI tests.
 *   calib-gen mag|ring|poses|poses-acc|accel6|gyro
 * Columns t,mx,my,mz,ax,ay,az,gx,gy,gz in the body frame (µT, m/s², rad/s);
 * "poses" adds true_deg, the heading each row was made at; "poses-acc" is the
 * same with the accelerometer's offset and gain of "accel6". Every mode uses
 * the same distorted world, so a calibration from "mag" applies to "poses".
 */
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include "mag-sim.h"

static void row(double t, const double m[3], const double f[3], const double w[3]) {
  printf("%.4f,%.4f,%.4f,%.4f,%.5f,%.5f,%.5f,%.6f,%.6f,%.6f", t, m[0], m[1], m[2], f[0], f[1], f[2],
         w[0], w[1], w[2]);
}

int main(int argc, char **argv) {
  const char *mode = argc > 1 ? argv[1] : "mag";
  test_rng r = {4242};
  sim_world w;
  sim_world_random(&w, &r, 2.0, 0.3, 0.15, 1);
  test_rng noise = {7};
  double zero[3] = {0, 0, 0};
  const double acc_off[3] = {0.3, -0.4, 0.6}, acc_gain[3] = {1.02, 0.98, 1.03};
  bool poses = !strncmp(mode, "poses", 5);
  printf("t,mx,my,mz,ax,ay,az,gx,gy,gz%s\n", poses ? ",true_deg" : "");
  if (!strcmp(mode, "mag") || !strcmp(mode, "ring")) {
    for (int i = 0; i < 2000; i++) {
      double R[3][3], m[3], f[3];
      if (!strcmp(mode, "mag"))
        sim_random_rot(&noise, R);
      else
        sim_rot(2 * M_PI * i / 2000.0, 0, 0, R);
      sim_read(&w, &noise, R, m, f);
      row(i * 0.0133, m, f, zero);
      printf("\n");
    }
  } else if (poses) {
    int k = 0;
    for (int yaw = 0; yaw < 360; yaw += 10)
      for (int tilt = -45; tilt <= 45; tilt += 45) {
        double R[3][3], m[3] = {0, 0, 0}, f[3] = {0, 0, 0};
        sim_rot(deg2rad(yaw), deg2rad(tilt), deg2rad(-tilt * 0.7), R);
        for (int j = 0; j < 32; j++) { /* the static pose, averaged as a user would */
          double mj[3], fj[3];
          sim_read(&w, &noise, R, mj, fj);
          for (int a = 0; a < 3; a++) {
            m[a] += mj[a] / 32;
            f[a] += fj[a] / 32;
          }
        }
        if (!strcmp(mode, "poses-acc"))
          for (int a = 0; a < 3; a++)
            f[a] = acc_gain[a] * f[a] + acc_off[a];
        row(k++ * 0.5, m, f, zero);
        printf(",%d\n", yaw);
      }
  } else if (!strcmp(mode, "accel6")) {
    const double *off = acc_off, *gain = acc_gain;
    double t = 0;
    for (int face = 0; face < 6; face++) {
      for (int i = 0; i < 180; i++, t += 0.01) {
        double f[3] = {0, 0, 0}, raw[3], gyr[3];
        f[face / 2] = face % 2 ? SIM_G : -SIM_G;
        /* the first readings on a face: still being put down */
        double shake = i < 30 ? 1.5 * sin(i) : 0;
        for (int a = 0; a < 3; a++) {
          raw[a] = gain[a] * f[a] + off[a] + shake + 0.03 * test_normal(&noise);
          gyr[a] = 0.01 + (i < 30 ? 0.5 : 0) + 0.002 * test_normal(&noise);
        }
        row(t, zero, raw, gyr);
        printf("\n");
      }
    }
  } else if (!strcmp(mode, "gyro")) {
    const double bias[3] = {0.021, -0.034, 0.008};
    for (int i = 0; i < 400; i++) {
      double g[3], f[3] = {0.05 * test_normal(&noise), 0.05 * test_normal(&noise), -SIM_G};
      for (int a = 0; a < 3; a++)
        g[a] = bias[a] + 0.001 * test_normal(&noise);
      row(i * 0.01, zero, f, g);
      printf("\n");
    }
  } else {
    fprintf(stderr, "calib-gen: unknown mode '%s'\n", mode);
    return 2;
  }
  return 0;
}
