/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The rig's sensor pair on real recordings (shared/data/hmc5883l_mpu6050,
 * EUPL-1.2, github.com/sunsided/sensor-fusion data set 2): chip axes X
 * forward, Y left, Z up (mapped to the body frame with x,-y,-z), the
 * magnetometer in gauss, the accelerometer in g. That accelerometer reads
 * -1 g on the up axis: it gives gravity, the opposite of the specific force
 * rigscope expects (+1 g up at rest), so its readings are negated after the
 * mapping (in all: -x,y,z).
 *
 * Skipped (exit 77) when the shared directory is absent.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../common/check.h"
#include "rs_axes.h"
#include "rs_csv.h"
#include "rs_accel.h"
#include "rs_heading.h"
#include "rs_mag.h"

typedef double vec3[3];

static char *slurp(const char *path, size_t *len) {
  FILE *f = fopen(path, "rb");
  if (!f)
    return NULL;
  size_t cap = 1 << 16, n = 0;
  char *buf = malloc(cap);
  size_t got;
  while (buf && (got = fread(buf + n, 1, cap - n, f)) > 0) {
    n += got;
    if (n == cap) {
      char *b = realloc(buf, cap *= 2);
      if (!b) {
        free(buf);
        buf = NULL;
      }
      buf = b;
    }
  }
  fclose(f);
  *len = n;
  return buf;
}

/* t and three columns of a recording, mapped to the body frame */
static size_t load(const char *dir, const char *name, const char *c0, const char *c1,
                   const char *c2, double **t, vec3 **v) {
  char path[1024];
  snprintf(path, sizeof path, "%s/hmc5883l_mpu6050/%s", dir, name);
  size_t len;
  char *text = slurp(path, &len);
  if (!text)
    fprintf(stderr, "cannot read %s\n", path);
  CHECK(text);
  const rs_csv_column cols[] = {{"t_s", RS_CSV_REQUIRED},
                                {c0, RS_CSV_REQUIRED},
                                {c1, RS_CSV_REQUIRED},
                                {c2, RS_CSV_REQUIRED}};
  rs_csv_table tab;
  rs_error e;
  if (!rs_csv_load_text(text, len, cols, 4, &tab, &e))
    fprintf(stderr, "%s: %s\n", path, e.message);
  CHECK(tab.nrows > 0);
  free(text);
  rs_axes ax;
  CHECK(rs_axes_parse(RS_AXES_DEFAULT, &ax, NULL));
  *t = malloc(tab.nrows * sizeof **t);
  *v = malloc(tab.nrows * sizeof **v);
  for (size_t i = 0; i < tab.nrows; i++) {
    (*t)[i] = rs_csv_at(&tab, i, 0);
    double chip[3] = {rs_csv_at(&tab, i, 1), rs_csv_at(&tab, i, 2), rs_csv_at(&tab, i, 3)};
    rs_axes_apply(&ax, chip, (*v)[i]);
  }
  size_t n = tab.nrows;
  rs_csv_table_free(&tab);
  return n;
}

static void negate(vec3 *v, size_t n) {
  for (size_t i = 0; i < n; i++)
    for (int k = 0; k < 3; k++)
      v[i][k] = -v[i][k];
}

/* the accelerometer at the magnetometer's times (linear interpolation) */
static vec3 *accel_at(const double *tm, size_t nm, const double *ta, const vec3 *a, size_t na) {
  vec3 *out = malloc(nm * sizeof *out);
  size_t j = 0;
  for (size_t i = 0; i < nm; i++) {
    while (j + 2 < na && ta[j + 1] < tm[i])
      j++;
    double u = (tm[i] - ta[j]) / (ta[j + 1] - ta[j]);
    u = fmax(0, fmin(1, u));
    for (int k = 0; k < 3; k++)
      out[i][k] = a[j][k] + u * (a[j + 1][k] - a[j][k]);
  }
  return out;
}

/* which MPU readings are at rest: every axis's spread over the 11 readings
 * around it below 0.02 g and the gyro (its bias removed) below 15 °/s */
static unsigned char *at_rest(const vec3 *a, const vec3 *g, size_t n, const double bias[3]) {
  unsigned char *still = calloc(n, 1);
  CHECK(still);
  for (size_t i = 5; i + 5 < n; i++) {
    double worst = 0;
    for (int k = 0; k < 3; k++) {
      double s1 = 0, s2 = 0;
      for (size_t j = i - 5; j <= i + 5; j++) {
        s1 += a[j][k];
        s2 += a[j][k] * a[j][k];
      }
      worst = fmax(worst, sqrt(fmax(0, s2 / 11 - (s1 / 11) * (s1 / 11))));
    }
    double w[3] = {g[i][0] - bias[0], g[i][1] - bias[1], g[i][2] - bias[2]};
    still[i] = worst < 0.02 && sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]) < 15;
  }
  return still;
}

/*
 * The magnetometer-to-accelerometer alignment on the real pair: the dip
 * over the magnetometer readings taken at rest in the full-sphere
 * recording, with the raw and with the calibrated accelerometer, without
 * and with the rotation fitted. The accelerometer's calibration comes from
 * its own rests in the full-sphere and roll-and-tilt recordings (offset and
 * scale from poses, rs_accel_solve_poses): the recordings have no six-face
 * session.
 */
static void alignment(const char *dir, const vec3 *m, const double *tm, size_t nm) {
  double *ta, *tb, *tu;
  vec3 *a, *g, *b, *gb, *u, *gu;
  size_t na = load(dir, "full-sphere_mpu6050.csv", "acc_x_g", "acc_y_g", "acc_z_g", &ta, &a);
  load(dir, "full-sphere_mpu6050.csv", "gyr_x_dps", "gyr_y_dps", "gyr_z_dps", &ta, &g);
  size_t nb =
      load(dir, "roll-and-tilt-at-45-90_mpu6050.csv", "acc_x_g", "acc_y_g", "acc_z_g", &tb, &b);
  load(dir, "roll-and-tilt-at-45-90_mpu6050.csv", "gyr_x_dps", "gyr_y_dps", "gyr_z_dps", &tb, &gb);
  size_t nu = load(dir, "unmoved-with-x-pointing-forward_mpu6050.csv", "gyr_x_dps", "gyr_y_dps",
                   "gyr_z_dps", &tu, &gu);
  load(dir, "unmoved-with-x-pointing-forward_mpu6050.csv", "acc_x_g", "acc_y_g", "acc_z_g", &tu,
       &u);
  negate(a, na);
  negate(b, nb);
  double bias[3] = {0, 0, 0};
  for (size_t i = 0; i < nu; i++)
    for (int k = 0; k < 3; k++)
      bias[k] += gu[i][k] / (double)nu;
  unsigned char *sa = at_rest(a, g, na, bias), *sb = at_rest(b, gb, nb, bias);
  vec3 *rest = malloc((na + nb) * sizeof *rest);
  size_t nr = 0;
  for (size_t i = 0; i < na; i++)
    if (sa[i])
      memcpy(rest[nr++], a[i], sizeof *rest);
  for (size_t i = 0; i < nb; i++)
    if (sb[i])
      memcpy(rest[nr++], b[i], sizeof *rest);
  rs_calib acal;
  rs_calib_init(&acal, RS_CALIB_ACCEL);
  double so[3], ss[3];
  CHECK(rs_accel_solve_poses((const vec3 *)rest, nr, 1.0, so, ss));
  for (int k = 0; k < 3; k++) {
    acal.offset[k] = so[k];
    acal.matrix[k][k] = ss[k];
  }
  printf("accelerometer from %zu readings at rest: offset %.4f %.4f %.4f g, scale %.4f %.4f "
         "%.4f\n",
         nr, so[0], so[1], so[2], ss[0], ss[1], ss[2]);

  /* the magnetometer readings at rest, each with the accelerometer then
   * (interpolated), raw and calibrated; NAN where the rig moved */
  vec3 *am = accel_at(tm, nm, ta, (const vec3 *)a, na);
  vec3 *raw = malloc(nm * sizeof *raw), *cal = malloc(nm * sizeof *cal);
  size_t j = 0, still = 0;
  for (size_t i = 0; i < nm; i++) {
    while (j + 1 < na && ta[j + 1] < tm[i])
      j++;
    bool rest_i = sa[j] && j + 1 < na && sa[j + 1];
    still += rest_i;
    for (int k = 0; k < 3; k++)
      raw[i][k] = rest_i ? am[i][k] : NAN;
    rs_calib_apply(&acal, raw[i], cal[i]);
  }
  rs_mag_options o;
  rs_mag_options_default(&o);
  o.unit = "gauss";
  o.align = true;
  rs_calib c1, c2;
  rs_mag_quality q1, q2;
  rs_mag_calibrate(m, nm, (const vec3 *)raw, &o, &c1, &q1);
  rs_mag_calibrate(m, nm, (const vec3 *)cal, &o, &c2, &q2);
  const rs_mag_alignment *r1 = &q1.alignment, *r2 = &q2.alignment;
  printf("dip over %zu magnetometer readings at rest (%zu kept by the fit):\n", still, r2->used);
  printf("  raw accelerometer:        spread %.2f deg (%.2f..%.2f), aligned (%.2f deg) %.2f "
         "deg (%.2f..%.2f)\n",
         r1->before.std_deg, r1->before.p5_deg, r1->before.p95_deg, r1->angle_deg,
         r1->after.std_deg, r1->after.p5_deg, r1->after.p95_deg);
  printf("  calibrated accelerometer: spread %.2f deg (%.2f..%.2f), aligned (%.2f deg) %.2f "
         "deg (%.2f..%.2f); inclination %.2f deg\n",
         r2->before.std_deg, r2->before.p5_deg, r2->before.p95_deg, r2->angle_deg,
         r2->after.std_deg, r2->after.p5_deg, r2->after.p95_deg, q2.inclination_deg);
  printf("  rotations found: %.2f, %.2f, %.2f deg (raw), %.2f, %.2f, %.2f deg (calibrated)\n",
         r1->rotation_vector[0] * 180 / M_PI, r1->rotation_vector[1] * 180 / M_PI,
         r1->rotation_vector[2] * 180 / M_PI, r2->rotation_vector[0] * 180 / M_PI,
         r2->rotation_vector[1] * 180 / M_PI, r2->rotation_vector[2] * 180 / M_PI);
  CHECK(r2->status == RS_ALIGN_OK && r2->angle_deg < 5);
  CHECK(r2->after.std_deg < r2->before.std_deg && r2->after.std_deg < 1.0);
  CHECK(still > 300 && r2->used > still / 2);
  free(ta);
  free(tb);
  free(tu);
  free(a);
  free(g);
  free(b);
  free(gb);
  free(u);
  free(gu);
  free(sa);
  free(sb);
  free(rest);
  free(am);
  free(raw);
  free(cal);
}

int main(int argc, char **argv) {
  const char *dir = argc > 1 ? argv[1] : "../shared/data";
  char probe[1024];
  snprintf(probe, sizeof probe, "%s/hmc5883l_mpu6050/full-sphere_hmc5883l.csv", dir);
  FILE *f = fopen(probe, "r");
  if (!f) {
    printf("skipped: the shared recordings are absent (%s)\n", probe);
    return 77;
  }
  fclose(f);

  double *tm, *ta;
  vec3 *m, *a;
  size_t nm =
      load(dir, "full-sphere_hmc5883l.csv", "mag_x_gauss", "mag_y_gauss", "mag_z_gauss", &tm, &m);
  size_t na = load(dir, "full-sphere_mpu6050.csv", "acc_x_g", "acc_y_g", "acc_z_g", &ta, &a);
  negate(a, na);
  CHECK(nm == 8190);
  vec3 *am = accel_at(tm, nm, ta, (const vec3 *)a, na);

  rs_mag_options o;
  rs_mag_options_default(&o);
  o.unit = "gauss";
  rs_calib ell, sph, mm;
  rs_mag_quality q, qs, qm;
  bool accepted = rs_mag_calibrate((const vec3 *)m, nm, (const vec3 *)am, &o, &ell, &q);
  for (size_t i = 0; i < ell.reasons.n; i++)
    fprintf(stderr, "  %s\n", ell.reasons.text[i]);
  o.method = RS_MAG_SPHERE;
  rs_mag_calibrate((const vec3 *)m, nm, NULL, &o, &sph, &qs);
  o.method = RS_MAG_MINMAX;
  rs_mag_calibrate((const vec3 *)m, nm, NULL, &o, &mm, &qm);
  printf("full-sphere (%zu readings): residual ellipsoid %.3f %%, sphere %.3f %%, min/max "
         "%.3f %%\n",
         nm, q.residual_rms_pct, qs.residual_rms_pct, qm.residual_rms_pct);
  printf("  field %.2f uT, coverage %.0f %%, wobble %.3f %%, axis ratio %.3f, condition %.3g, "
         "outliers %zu\n",
         q.field_strength_uT, q.coverage_pct, q.wobble_pct, q.axis_ratio, q.condition, q.outliers);
  printf("  inclination %.2f deg (spread %.2f deg)\n", q.inclination_deg, q.inclination_std_deg);
  CHECK(accepted);
  CHECK(q.residual_rms_pct <= 0.6);
  CHECK(qs.residual_rms_pct > 3 && qm.residual_rms_pct > 2 * q.residual_rms_pct);
  CHECK(q.field_strength_uT > 22 && q.field_strength_uT < 67);
  /* the magnetometer and accelerometer agree on the frame: the dip stays
   * put while the rig turns through every orientation */
  CHECK(q.inclination_std_deg < 3);
  alignment(dir, (const vec3 *)m, tm, nm);

  /* heading while turning counter-clockwise (seen from above) twice:
   * the heading decreases by about 720 degrees */
  double *t2, *t2a;
  vec3 *m2, *a2;
  size_t n2 = load(dir, "rotate-ccw-around-z-pointing-up_hmc5883l.csv", "mag_x_gauss",
                   "mag_y_gauss", "mag_z_gauss", &t2, &m2);
  size_t n2a = load(dir, "rotate-ccw-around-z-pointing-up_mpu6050.csv", "acc_x_g", "acc_y_g",
                    "acc_z_g", &t2a, &a2);
  negate(a2, n2a);
  vec3 *a2m = accel_at(t2, n2, t2a, (const vec3 *)a2, n2a);
  rs_heading_options ho;
  rs_heading_options_default(&ho);
  ho.gravity = 1;
  double total = 0, prev = NAN;
  size_t flagged = 0;
  for (size_t i = 0; i < n2; i++) {
    rs_heading h;
    rs_heading_from_raw(&ell, m2[i], a2m[i], &ho, &h);
    flagged += (h.flags & (RS_HEADING_FIELD | RS_HEADING_TILT)) != 0;
    if (!isnan(prev))
      total += fmod(h.heading_deg - prev + 540, 360) - 180;
    prev = h.heading_deg;
  }
  printf("rotate-ccw-around-z-pointing-up: heading turned by %.1f deg, %zu of %zu readings "
         "flagged\n",
         total, flagged, n2);
  CHECK(total < -680 && total > -760);
  CHECK(flagged < n2 / 50);

  /* at rest the heading is steady */
  double *t3, *t3a;
  vec3 *m3, *a3;
  size_t n3 = load(dir, "unmoved-with-x-pointing-forward_hmc5883l.csv", "mag_x_gauss",
                   "mag_y_gauss", "mag_z_gauss", &t3, &m3);
  size_t n3a = load(dir, "unmoved-with-x-pointing-forward_mpu6050.csv", "acc_x_g", "acc_y_g",
                    "acc_z_g", &t3a, &a3);
  negate(a3, n3a);
  vec3 *a3m = accel_at(t3, n3, t3a, (const vec3 *)a3, n3a);
  double s = 0, s2 = 0, ref = NAN;
  for (size_t i = 0; i < n3; i++) {
    rs_heading h;
    rs_heading_from_raw(&ell, m3[i], a3m[i], &ho, &h);
    if (isnan(ref))
      ref = h.heading_deg;
    double d = fmod(h.heading_deg - ref + 540, 360) - 180;
    s += d;
    s2 += d * d;
  }
  double mean = s / (double)n3, sd = sqrt(fmax(0, s2 / (double)n3 - mean * mean));
  printf("unmoved: heading %.2f deg, spread %.3f deg over %zu readings\n",
         rs_heading_wrap_deg(ref + mean), sd, n3);
  CHECK(sd < 1.0);
  /* the recorder aligned the rig with north "as much as possible" */
  double north = fmod(ref + mean + 540, 360) - 180;
  CHECK(fabs(north) < 10);

  free(tm);
  free(ta);
  free(m);
  free(a);
  free(am);
  free(t2);
  free(t2a);
  free(m2);
  free(a2);
  free(a2m);
  free(t3);
  free(t3a);
  free(m3);
  free(a3);
  free(a3m);
  printf("real recordings: all checks passed\n");
  return 0;
}
