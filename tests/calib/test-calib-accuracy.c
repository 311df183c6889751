/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Heading accuracy after calibration, on generated data with a known
 * distortion: hard iron up to 2x the field, soft-iron scale up to 30 % and
 * off-diagonals up to 15 %, HMC5883L-like noise and quantisation.
 *
 * Calibration: 1500 readings from random orientations through the wizard's
 * collector. Judging: static poses, every 15° of heading, tilts up to 60°,
 * each averaged over 32 readings (under half a second at 75 Hz), as a user
 * holding the rig still would see them. The ellipsoid fit must stay within
 * 0.3° RMS; min/max (the seed's method) is printed beside it.
 */
#include <stdio.h>
#include <stdlib.h>

#include "mag-sim.h"
#include "rs_heading.h"
#include "rs_mag.h"

#define WINDOW 32

static double angle_diff(double a, double b) { return fmod(a - b + 540, 360) - 180; }

typedef struct {
  double rms, max, single_rms;
} score;

/* heading error of a calibration over the static poses */
static score judge(const sim_world *w, test_rng *r, const rs_calib *cal) {
  static const int tilts[][2] = {{0, 0},    {20, 0},   {-20, 0},   {0, 20},  {0, -20},
                                 {40, 0},   {-40, 0},  {0, 40},    {0, -40}, {30, 30},
                                 {-30, 30}, {30, -30}, {-30, -30}, {40, 40}, {-40, -40},
                                 {60, 0},   {-60, 0},  {0, 60},    {0, -60}, {45, -35}};
  const size_t nt = sizeof tilts / sizeof *tilts;
  double s2 = 0, s2one = 0, worst = 0;
  size_t n = 0;
  rs_heading_options o;
  rs_heading_options_default(&o);
  for (int yaw = 0; yaw < 360; yaw += 15)
    for (size_t t = 0; t < nt; t++) {
      double R[3][3], m[3] = {0, 0, 0}, f[3] = {0, 0, 0};
      sim_rot(deg2rad(yaw), deg2rad(tilts[t][0]), deg2rad(tilts[t][1]), R);
      for (int k = 0; k < WINDOW; k++) {
        double mk[3], fk[3];
        sim_read(w, r, R, mk, fk);
        if (k == 0) {
          rs_heading one;
          rs_heading_from_raw(cal, mk, fk, &o, &one);
          double e1 = angle_diff(one.heading_deg, yaw);
          s2one += e1 * e1;
        }
        for (int a = 0; a < 3; a++) {
          m[a] += mk[a] / WINDOW;
          f[a] += fk[a] / WINDOW;
        }
      }
      rs_heading h;
      rs_heading_from_raw(cal, m, f, &o, &h);
      double e = angle_diff(h.heading_deg, yaw);
      s2 += e * e;
      worst = fmax(worst, fabs(e));
      n++;
    }
  score sc = {sqrt(s2 / (double)n), worst, sqrt(s2one / (double)n)};
  return sc;
}

int main(void) {
  typedef struct {
    const char *name;
    double hard, scale, off;
    int extreme;
    double field, incl;
  } scenario;
  static const scenario cases[] = {
      {"extreme: 2x hard, 30 % scale, 15 % off", 2.0, 0.30, 0.15, 1, 48, 60},
      {"extreme, another draw", 2.0, 0.30, 0.15, 1, 48, 60},
      {"random within the limits", 2.0, 0.30, 0.15, 0, 48, 60},
      {"moderate: 1x hard, 10 % scale, 5 % off", 1.0, 0.10, 0.05, 0, 48, 60},
      {"high latitude (incl 72, 55 uT)", 2.0, 0.30, 0.15, 1, 55, 72},
      {"near the equator (incl 20, 30 uT)", 2.0, 0.30, 0.15, 1, 30, 20},
  };
  test_rng r = {2024};
  bool ok = true;
  printf("heading RMS error [deg] on static poses (tilt <= 60 deg, %d-reading average)\n", WINDOW);
  printf("%-40s %10s %10s %10s %12s %10s\n", "distortion", "ellipsoid", "max", "1 reading",
         "min/max", "max");
  for (size_t k = 0; k < sizeof cases / sizeof *cases; k++) {
    const scenario *s = &cases[k];
    sim_world w;
    sim_world_random(&w, &r, s->hard, s->scale, s->off, s->extreme);
    w.field_uT = s->field;
    for (int a = 0; a < 3; a++)
      w.b[a] *= s->field / 48;
    w.incl_deg = s->incl;
    rs_mag_collector *c = rs_mag_collector_new(NULL);
    CHECK(c);
    for (int i = 0; i < 1500; i++) {
      double R[3][3], m[3], f[3];
      sim_random_rot(&r, R);
      sim_read(&w, &r, R, m, f);
      rs_mag_collector_add(c, m, f);
    }
    rs_mag_options o;
    rs_mag_options_default(&o);
    o.unit = "uT";
    rs_calib ell, mm;
    rs_mag_quality q;
    bool accepted = rs_mag_collector_calibrate(c, &o, &ell, &q);
    if (!accepted)
      for (size_t i = 0; i < ell.reasons.n; i++)
        fprintf(stderr, "  rejected: %s\n", ell.reasons.text[i]);
    CHECK(accepted);
    o.method = RS_MAG_MINMAX;
    rs_mag_collector_calibrate(c, &o, &mm, NULL);
    score se = judge(&w, &r, &ell), sm = judge(&w, &r, &mm);
    printf("%-40s %10.3f %10.3f %10.3f %12.3f %10.3f\n", s->name, se.rms, se.max, se.single_rms,
           sm.rms, sm.max);
    ok &= se.rms <= 0.3;
    CHECK(se.rms < sm.rms);
    rs_mag_collector_free(c);
  }
  CHECK(ok);
  printf("accuracy: all checks passed\n");
  return 0;
}
