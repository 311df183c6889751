/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Magnetometer-to-accelerometer alignment (calib/rs_mag_align.h) on
 * simulated readings with a known misalignment: the magnetometer's axes
 * turned by a small rotation Q0 against the accelerometer's, on top of
 * hard and soft iron. The ellipsoid fit cannot see Q0 (|m| does not
 * change); the dip does. Checks: the rotation recovered within 0.2°, the
 * dip spread before and after, the heading error it removes, the
 * calibration applying it everywhere (rs_calib_apply, JSON round trip),
 * and the refusals (too few readings, a turn about one axis only).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mag-sim.h"
#include "rs_calib_json.h"
#include "rs_heading.h"
#include "rs_maths.h"
#include "rs_mag.h"
#include "rs_mag_align.h"

#define N 3000

/* angle between two vectors, degrees */
static double angle_deg(const double a[3], const double b[3]) {
  double c = rs_v3_dot(a, b) / (rs_v3_norm(a) * rs_v3_norm(b));
  return acos(fmax(-1, fmin(1, c))) * 180 / M_PI;
}

/* the magnetometer's raw reading: its own axes are Q0ᵀ of the body's, so
 * it reads A · Q0ᵀ... as sim_read does, with the body field turned first */
static void read_misaligned(const sim_world *w, test_rng *r, const double R[3][3],
                            const double Q0[3][3], double m[3], double f[3]) {
  /* a pose seen by the magnetometer: R · Q0ᵀ (its frame is turned by Q0) */
  double Rm[3][3];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      Rm[i][j] = R[i][0] * Q0[j][0] + R[i][1] * Q0[j][1] + R[i][2] * Q0[j][2];
  sim_read(w, r, Rm, m, NULL);
  double unused[3];
  sim_read(w, r, R, unused, f);
}

static double heading_rms(const rs_calib *c, double (*m)[3], double (*f)[3], double (*R)[3][3],
                          size_t n) {
  rs_heading_options ho;
  rs_heading_options_default(&ho);
  double s = 0;
  size_t k = 0;
  for (size_t i = 0; i < n; i++) {
    if (i % 3 == 0)
      continue; /* the poses in any orientation: no heading upside down */
    rs_heading h;
    rs_heading_from_raw(c, m[i], f[i], &ho, &h);
    /* the truth: yaw of the body x axis in NED */
    double truth = atan2(R[i][1][0], R[i][0][0]) * 180 / M_PI;
    double e = fmod(h.magnetic_heading_deg - truth + 540, 360) - 180;
    s += e * e;
    k++;
  }
  return sqrt(s / (double)k);
}

static void misaligned(void) {
  test_rng r = {2024};
  sim_world w;
  sim_world_random(&w, &r, 0.5, 0.1, 0.05, 0);
  w.incl_deg = 64;
  const double q0_deg[3] = {1.2, -0.8, 1.5}; /* the known misalignment */
  double rv[3], Q0[3][3];
  for (int a = 0; a < 3; a++)
    rv[a] = q0_deg[a] * M_PI / 180;
  rs_m3_from_rotvec(Q0, rv);
  static double m[N][3], f[N][3], R[N][3][3];
  /* poses tilted no more than 70° (heading is defined), every yaw */
  for (size_t i = 0; i < N; i++) {
    double yaw = 2 * M_PI * test_uniform(&r), pitch = deg2rad(140 * test_uniform(&r) - 70),
           roll = deg2rad(140 * test_uniform(&r) - 70);
    if (i % 3 == 0)
      sim_random_rot(&r, R[i]); /* and some in every orientation, for the fit */
    else
      sim_rot(yaw, pitch, roll, R[i]);
    read_misaligned(&w, &r, R[i], Q0, m[i], f[i]);
  }
  rs_mag_options o;
  rs_mag_options_default(&o);
  o.unit = "uT";
  o.align = true; /* the simulated accelerometer is exact */
  rs_calib c;
  rs_mag_quality q;
  CHECK(rs_mag_calibrate((const double(*)[3])m, N, (const double(*)[3])f, &o, &c, &q));

  /* the rotation found turns the calibrated field onto the body field */
  double worst = 0, mean = 0, unaligned = 0;
  for (size_t i = 0; i < N; i++) {
    double cal[3], fit_only[3], truth[3];
    rs_calib_apply(&c, m[i], cal);
    rs_calib c0 = c;
    rs_m3_identity(c0.alignment);
    rs_calib_apply(&c0, m[i], fit_only);
    double I = deg2rad(w.incl_deg), mn[3] = {cos(I), 0, sin(I)};
    sim_transpose_mul(R[i], mn, truth);
    double e = angle_deg(cal, truth);
    worst = fmax(worst, e);
    mean += e / N;
    unaligned += angle_deg(fit_only, truth) / N;
  }
  double found[3];
  rs_m3_to_rotvec(found, (const double(*)[3])c.alignment);
  /* c.alignment should undo Q0: c.alignment · Q0 = I */
  double P[3][3], pv[3];
  rs_m3_mul(P, (const double(*)[3])c.alignment, (const double(*)[3])Q0);
  rs_m3_to_rotvec(pv, (const double(*)[3])P);
  double left = rs_v3_norm(pv) * 180 / M_PI;
  printf("misalignment %.2f, %.2f, %.2f deg (%.2f deg): found %.2f, %.2f, %.2f deg, %.3f deg left; "
         "field direction error %.3f deg without alignment, %.3f deg with (worst %.3f)\n",
         q0_deg[0], q0_deg[1], q0_deg[2], rs_v3_norm(rv) * 180 / M_PI, -found[0] * 180 / M_PI,
         -found[1] * 180 / M_PI, -found[2] * 180 / M_PI, left, unaligned, mean, worst);
  CHECK(left <= 0.2);
  CHECK(mean < 0.35 && unaligned > 4 * mean); /* the rest is the sensor noise */
  printf("dip spread %.3f deg before, %.3f deg after (%.2f..%.2f -> %.2f..%.2f); inclination "
         "%.2f deg (64 simulated)\n",
         q.inclination_std_before_deg, q.inclination_std_deg, q.alignment.before.p5_deg,
         q.alignment.before.p95_deg, q.alignment.after.p5_deg, q.alignment.after.p95_deg,
         q.inclination_deg);
  CHECK(q.inclination_std_before_deg > 3 * q.inclination_std_deg);
  CHECK(q.inclination_std_deg < 0.4);
  CHECK_NEAR(q.inclination_deg, 64, 0.1);
  CHECK(q.alignment.status == RS_ALIGN_OK);
  CHECK_NEAR(c.alignment_deg, rs_v3_norm(rv) * 180 / M_PI, 0.2);

  /* the heading error it removes: noisy readings as fitted, and the same
   * poses without noise (the error the calibration alone leaves) */
  rs_calib c0 = c;
  rs_m3_identity(c0.alignment);
  double before = heading_rms(&c0, m, f, R, N), after = heading_rms(&c, m, f, R, N);
  sim_world quiet = w;
  quiet.mag_noise = quiet.acc_noise = 0;
  quiet.quantise = 0;
  for (size_t i = 0; i < N; i++)
    read_misaligned(&quiet, &r, R[i], Q0, m[i], f[i]);
  double before_q = heading_rms(&c0, m, f, R, N), after_q = heading_rms(&c, m, f, R, N);
  printf("heading RMS error (tilts up to 70 deg) without the alignment %.3f deg, with it %.3f "
         "deg; without sensor noise %.3f and %.3f deg\n",
         before, after, before_q, after_q);
  CHECK(after < 1.0 && before > 3 * after);
  CHECK(after_q < 0.1 && before_q > 2);

  /* the JSON keeps it, and applying the read-back calibration gives the same */
  rs_strbuf js = RS_STRBUF_INIT;
  CHECK(rs_calib_to_json(&c, &js, false));
  CHECK_HAS(rs_strbuf_str(&js), "\"alignment\":");
  rs_calib back;
  rs_error err;
  CHECK(rs_calib_from_json(js.data, js.len, &back, &err));
  double a1[3], a2[3];
  rs_calib_apply(&c, m[7], a1);
  rs_calib_apply(&back, m[7], a2);
  for (int k = 0; k < 3; k++)
    CHECK_NEAR(a1[k], a2[k], 1e-12 * fabs(a1[k]) + 1e-15);
  /* a file without an alignment (older rigscope) reads as none */
  char *old = strstr(js.data, "\"alignment\":");
  CHECK(old);
  char *end = strchr(old, ']');
  end = strchr(end + 1, ']');
  end = strchr(end + 1, ']');
  end = strchr(end + 1, ']'); /* the three rows and the outer array */
  memmove(old, end + 2, strlen(end + 2) + 1);
  CHECK(rs_calib_from_json(js.data, strlen(js.data), &back, &err));
  CHECK_NEAR(back.alignment[0][1], 0, 0);
  CHECK_NEAR(back.alignment[1][1], 1, 0);
  /* a matrix that is no rotation is refused */
  rs_calib bad = c;
  bad.alignment[0][0] = 1.5;
  rs_strbuf_clear(&js);
  CHECK(rs_calib_to_json(&bad, &js, false));
  CHECK(!rs_calib_from_json(js.data, js.len, &back, &err));
  CHECK_HAS(err.message, "\"alignment\" must be a rotation");
  rs_strbuf_free(&js);
}

static void refusals(void) {
  test_rng r = {5};
  sim_world w;
  sim_world_random(&w, &r, 0.3, 0.05, 0.02, 0);
  static double m[N][3], f[N][3];
  /* turned about the vertical only: the rotation about one axis is free */
  for (size_t i = 0; i < N; i++) {
    double R[3][3];
    sim_rot(2 * M_PI * i / N * 3, deg2rad(3), deg2rad(-2), R);
    sim_read(&w, &r, R, m[i], f[i]);
  }
  rs_mag_alignment a;
  rs_mag_align_fit((const double(*)[3])m, (const double(*)[3])f, N, NULL, NULL, &a);
  CHECK(a.status == RS_ALIGN_UNDETERMINED);
  CHECK_NEAR(a.rotation[0][0], 1, 0);
  CHECK(a.before.n > 100);
  /* too few still readings */
  rs_mag_align_fit((const double(*)[3])m, (const double(*)[3])f, 10, NULL, NULL, &a);
  CHECK(a.status == RS_ALIGN_TOO_FEW);
  /* a quarter turn is not a misalignment: refused */
  for (size_t i = 0; i < N; i++) {
    double R[3][3];
    sim_random_rot(&r, R);
    sim_read(&w, &r, R, m[i], f[i]);
    double t = m[i][0];
    m[i][0] = -m[i][1];
    m[i][1] = t;
  }
  rs_mag_align_fit((const double(*)[3])m, (const double(*)[3])f, N, NULL, NULL, &a);
  CHECK(a.status == RS_ALIGN_TOO_LARGE || a.status == RS_ALIGN_UNDETERMINED || a.angle_deg > 10);
  CHECK_NEAR(a.rotation[1][1], 1, 0);
  /* the rotation helpers invert each other */
  double v[3] = {0.01, -0.02, 0.03}, Rv[3][3], back[3];
  rs_m3_from_rotvec(Rv, v);
  rs_m3_to_rotvec(back, (const double(*)[3])Rv);
  for (int k = 0; k < 3; k++)
    CHECK_NEAR(back[k], v[k], 1e-12);
}

int main(void) {
  misaligned();
  refusals();
  return 0;
}
