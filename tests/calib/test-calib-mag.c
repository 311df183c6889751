/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Magnetometer fits recover a known distortion; every quality gate fires on
 * the data it is meant for, alone, with words the user can act on. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mag-sim.h"
#include "rs_maths.h"
#include "rs_mag.h"

typedef double vec3[3];

/* n readings from random orientations */
static vec3 *sphere_data(const sim_world *w, test_rng *r, size_t n) {
  vec3 *m = malloc(n * sizeof *m);
  CHECK(m);
  for (size_t i = 0; i < n; i++) {
    double R[3][3];
    sim_random_rot(r, R);
    sim_read(w, r, R, m[i], NULL);
  }
  return m;
}

/* readings with pitch and roll within +-max_tilt_deg, any yaw */
static vec3 *upright_data(const sim_world *w, test_rng *r, size_t n, double max_tilt_deg) {
  vec3 *m = malloc(n * sizeof *m);
  CHECK(m);
  for (size_t i = 0; i < n; i++) {
    double R[3][3];
    sim_rot(2 * M_PI * test_uniform(r), deg2rad(max_tilt_deg * (2 * test_uniform(r) - 1)),
            deg2rad(max_tilt_deg * (2 * test_uniform(r) - 1)), R);
    sim_read(w, r, R, m[i], NULL);
  }
  return m;
}

static const vec3 *C(vec3 *m) { return (const vec3 *)m; }

/* matrix * A is a multiple of the identity: the soft iron is undone */
static void check_undoes(const double M[3][3], const double A[3][3], double tol) {
  double P[3][3];
  rs_m3_mul(P, M, A);
  double s = (P[0][0] + P[1][1] + P[2][2]) / 3;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      CHECK_NEAR(P[i][j] / s, i == j, tol);
}

static void test_fits(void) {
  test_rng r = {101};
  for (int trial = 0; trial < 5; trial++) {
    sim_world w;
    sim_world_random(&w, &r, 2.0, 0.3, 0.15, trial % 2);
    vec3 *m = sphere_data(&w, &r, 3000);
    rs_mag_fit f;
    CHECK(rs_mag_fit_ellipsoid(C(m), 3000, NULL, &f) == RS_MAG_FIT_OK);
    for (int a = 0; a < 3; a++)
      CHECK_NEAR(f.offset[a], w.b[a], 0.05);
    check_undoes(f.matrix, w.A, 0.003);
    CHECK_NEAR(rs_m3_det(f.matrix), 1, 1e-9);
    CHECK(f.residual_rms_pct < 0.6 && f.condition < 100);
    /* min/max cannot undo off-diagonal soft iron: much worse */
    rs_mag_fit mm;
    CHECK(rs_mag_fit_minmax(C(m), 3000, NULL, &mm) == RS_MAG_FIT_OK);
    CHECK(mm.residual_rms_pct > 3 * f.residual_rms_pct);
    free(m);
  }
  /* pure hard iron: the sphere is exact, and min/max finds the offset */
  sim_world w;
  sim_world_random(&w, &r, 1.0, 0, 0, 0);
  vec3 *m = sphere_data(&w, &r, 3000);
  rs_mag_fit s, mm;
  CHECK(rs_mag_fit_sphere(C(m), 3000, NULL, &s) == RS_MAG_FIT_OK);
  for (int a = 0; a < 3; a++) {
    CHECK_NEAR(s.offset[a], w.b[a], 0.05);
    CHECK(s.matrix[a][a] == 1);
  }
  CHECK_NEAR(s.field_strength, w.field_uT, 0.05);
  CHECK(rs_mag_fit_minmax(C(m), 3000, NULL, &mm) == RS_MAG_FIT_OK);
  for (int a = 0; a < 3; a++)
    CHECK_NEAR(mm.offset[a], w.b[a], 0.5);
  /* the use mask leaves samples out: garbage behind a zero mask is ignored */
  unsigned char *use = malloc(3000);
  memset(use, 1, 3000);
  for (int i = 0; i < 100; i++) {
    m[i][0] = 1e4;
    use[i] = 0;
  }
  rs_mag_fit e;
  CHECK(rs_mag_fit_ellipsoid(C(m), 3000, use, &e) == RS_MAG_FIT_OK);
  CHECK_NEAR(e.offset[0], w.b[0], 0.05);
  m[0][1] = NAN;
  CHECK(rs_mag_fit_ellipsoid(C(m), 3000, NULL, &e) == RS_MAG_FIT_INVALID);
  CHECK(rs_mag_fit_ellipsoid(C(m), 5, NULL, &e) == RS_MAG_FIT_INVALID);
  CHECK(rs_mag_fit_ellipsoid(C(m + 1), 5, NULL, &e) == RS_MAG_FIT_TOO_FEW);
  free(use);
  free(m);
}

/* calibrate and check exactly these gates failed, with these words */
static void expect(const vec3 *m, size_t n, const rs_mag_options *o, unsigned gates,
                   const char *words, rs_mag_quality *q) {
  rs_calib c;
  bool acc = rs_mag_calibrate(m, n, NULL, o, &c, q);
  if (q->failed != gates) {
    fprintf(stderr, "gates 0x%x, expected 0x%x\n", q->failed, gates);
    for (size_t i = 0; i < c.reasons.n; i++)
      fprintf(stderr, "  %s\n", c.reasons.text[i]);
  }
  CHECK(q->failed == gates);
  CHECK(acc == (gates == 0) && c.accepted == acc && q->accepted == acc);
  CHECK(gates == 0 ? c.reasons.n == 0 : c.reasons.n >= 1);
  if (words) {
    bool found = false;
    for (size_t i = 0; i < c.reasons.n; i++)
      found |= strstr(c.reasons.text[i], words) != NULL;
    if (!found)
      fprintf(stderr, "no reason says \"%s\"\n", words);
    CHECK(found);
  }
  if (!q->fitted) {
    /* degenerate data is never fitted into numbers */
    CHECK(c.offset[0] == 0 && c.matrix[0][0] == 1 && c.matrix[0][1] == 0);
  }
}

static void test_gates(void) {
  test_rng r = {202};
  sim_world w;
  sim_world_random(&w, &r, 1.5, 0.2, 0.1, 0);
  rs_mag_options o;
  rs_mag_options_default(&o);
  o.unit = "uT";
  rs_mag_quality q;

  vec3 *good = sphere_data(&w, &r, 1500);
  expect(C(good), 1500, &o, 0, NULL, &q);
  CHECK(q.coverage_pct > 95 && q.wobble_pct < 0.5 && q.residual_rms_pct < 0.6);
  CHECK_NEAR(q.field_strength_uT, q.field_strength, 0);

  expect(C(good), 60, &o, RS_MAG_GATE_SAMPLES, "keep turning the rig", &q);
  CHECK(!q.fitted);

  /* turned about the vertical only: a ring */
  vec3 *ring = upright_data(&w, &r, 1500, 1);
  expect(C(ring), 1500, &o, RS_MAG_GATE_PLANAR, "turn it about the other axes", &q);
  CHECK(!q.fitted);

  /* small tilts only: fitted, but directions are missing and the fit is loose */
  vec3 *cap = upright_data(&w, &r, 1500, 25);
  rs_calib c;
  rs_mag_calibrate(C(cap), 1500, NULL, &o, &c, &q);
  CHECK(q.fitted && !q.accepted && (q.failed & RS_MAG_GATE_COVERAGE));
  bool says = false;
  for (size_t i = 0; i < c.reasons.n; i++)
    says |= strstr(c.reasons.text[i], "cover the missing directions") &&
            strstr(c.reasons.text[i], "top (");
  CHECK(says);

  /* one metric alone blocks acceptance: the same good data, one limit tightened */
  rs_mag_options t = o;
  t.min_coverage_pct = 101;
  expect(C(good), 1500, &t, RS_MAG_GATE_COVERAGE, "cover the missing directions", &q);
  t = o;
  t.max_residual_pct = 0.1;
  expect(C(good), 1500, &t, RS_MAG_GATE_RESIDUAL, "move away from metal", &q);
  t = o;
  t.max_wobble_pct = 1e-6;
  expect(C(good), 1500, &t, RS_MAG_GATE_WOBBLE, "collect more readings", &q);
  t = o;
  t.max_condition = 1.5;
  expect(C(good), 1500, &t, RS_MAG_GATE_CONDITION, "turn the rig about other axes", &q);
  t = o;
  t.max_axis_ratio = 1.0001;
  expect(C(good), 1500, &t, RS_MAG_GATE_AXIS_RATIO, "further from steel", &q);

  /* field strength against the Earth's, when the unit is known */
  t = o;
  t.unit = "nT"; /* 40 µT read as nT: 0.04 µT */
  expect(C(good), 1500, &t, RS_MAG_GATE_FIELD_LOW, "too weak for the Earth's", &q);
  t.unit = "gauss"; /* 4000 µT */
  expect(C(good), 1500, &t, RS_MAG_GATE_FIELD_HIGH, "too strong for the Earth's", &q);
  t.unit = NULL; /* unknown: the gate is skipped, with a note */
  rs_mag_calibrate(C(good), 1500, NULL, &t, &c, &q);
  CHECK(q.accepted && isnan(q.field_strength_uT) && c.notes.n == 1);
  CHECK_HAS(c.notes.text[0], "unit of the readings is unknown");

  /* min/max on off-diagonal soft iron: the residual gate names the method */
  t = o;
  t.method = RS_MAG_MINMAX;
  sim_world skew;
  sim_world_random(&skew, &r, 1.0, 0.3, 0.15, 1);
  vec3 *sk = sphere_data(&skew, &r, 1500);
  rs_mag_calibrate(C(sk), 1500, NULL, &t, &c, &q);
  CHECK(q.fitted && (q.failed & RS_MAG_GATE_RESIDUAL));
  CHECK_HAS(c.reasons.text[0], "use the ellipsoid method");

  /* the field changed half-way (steel brought near): outliers and residual */
  vec3 *moved = sphere_data(&w, &r, 1500);
  for (size_t i = 750; i < 1500; i++)
    moved[i][0] += 4; /* 10 % of the field on one axis */
  rs_mag_calibrate(C(moved), 1500, NULL, &o, &c, &q);
  CHECK(q.fitted && !q.accepted && (q.failed & (RS_MAG_GATE_OUTLIERS | RS_MAG_GATE_RESIDUAL)));

  /* a few glitches are left out and noted, without blocking */
  vec3 *glitch = sphere_data(&w, &r, 1500);
  for (size_t i = 0; i < 15; i++)
    glitch[i * 97][i % 3] = -409.6; /* an HMC5883L overflow reading */
  rs_mag_calibrate(C(glitch), 1500, NULL, &o, &c, &q);
  if (!(q.accepted && q.outliers == 15))
    fprintf(stderr, "acc %d outliers %zu failed 0x%x res %g %s\n", q.accepted, q.outliers, q.failed,
            q.residual_rms_pct, c.reasons.n ? c.reasons.text[0] : "");
  CHECK(q.accepted && q.outliers == 15 && c.outliers == 15 && q.used == 1485);
  CHECK_HAS(c.notes.text[0], "15 of 1500 readings did not fit");
  /* too many glitches block it */
  for (size_t i = 0; i < 150; i++)
    glitch[i * 9][i % 3] = 300;
  expect(C(glitch), 1500, &o, RS_MAG_GATE_OUTLIERS, "keep the surroundings still", &q);

  /* NaN readings are refused, not fitted */
  good[7][1] = NAN;
  expect(C(good), 1500, &o, RS_MAG_GATE_SAMPLES, "not numbers", &q);

  free(good);
  free(ring);
  free(cap);
  free(sk);
  free(moved);
  free(glitch);
}

static void test_inclination_and_hint(void) {
  test_rng r = {303};
  sim_world w;
  sim_world_random(&w, &r, 1.0, 0.2, 0.1, 0);
  w.incl_deg = 64;
  size_t n = 1500;
  vec3 *m = malloc(n * sizeof *m), *f = malloc(n * sizeof *f);
  for (size_t i = 0; i < n; i++) {
    double R[3][3];
    sim_random_rot(&r, R);
    sim_read(&w, &r, R, m[i], f[i]);
  }
  rs_calib c;
  rs_mag_quality q;
  rs_mag_calibrate(C(m), n, C(f), NULL, &c, &q);
  CHECK(q.accepted);
  CHECK_NEAR(q.inclination_deg, 64, 0.3);
  CHECK_NEAR(c.inclination_deg, 64, 0.3);
  CHECK(q.inclination_std_deg < 1);
  free(m);
  free(f);

  /* the hint names the side of the rig nearest each empty region */
  rs_sphere_grid g;
  rs_sphere_grid_init(&g, 100);
  unsigned cnt[100];
  for (int k = 0; k < 100; k++)
    cnt[k] = 1;
  cnt[0] = 0;  /* +z: underside */
  cnt[99] = 0; /* -z: top */
  cnt[98] = 0;
  char hint[200];
  rs_mag_gap_hint(&g, cnt, hint, sizeof hint);
  CHECK_STR(hint, "top (2 regions), underside (1 region)");
}

int main(void) {
  test_fits();
  test_gates();
  test_inclination_and_hint();
  printf("mag: all checks passed\n");
  return 0;
}
