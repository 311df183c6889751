/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Magnetometer calibration with quality gates (rs_mag.h has the contract). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rs_maths.h"
#include "rs_mag.h"

void rs_mag_options_default(rs_mag_options *o) {
  memset(o, 0, sizeof *o);
  o->method = RS_MAG_ELLIPSOID;
  o->unit = NULL;
  o->min_samples = 100;
  o->min_planarity = 0.05;
  o->max_residual_pct = 2.0;
  o->min_coverage_pct = 70;
  o->max_wobble_pct = 1.0;
  o->max_axis_ratio = 3.0;
  o->max_condition = 1e5;
  o->max_outlier_pct = 5;
  o->field_min_uT = 20;
  o->field_max_uT = 70;
  o->regions = 100;
  o->reject_outliers = true;
  o->align = false;
  rs_align_options_default(&o->align_options);
  o->earth_field_uT = NAN;
  o->earth_inclination_deg = NAN;
  o->earth_field_tolerance_pct = 5;
  o->earth_dip_tolerance_deg = 2;
  o->max_dip_spread_deg = 3;
}

double rs_mag_unit_to_uT(const char *u) {
  if (!u || !*u)
    return NAN;
  static const struct {
    const char *name;
    double f;
  } units[] = {
      {"uT", 1},   {"\xC2\xB5T", 1}, {"microtesla", 1},   {"nT", 1e-3},
      {"mT", 1e3}, {"T", 1e6},       {"gauss", 100},      {"G", 100},
      {"Gs", 100}, {"mG", 0.1},      {"milligauss", 0.1},
  };
  for (size_t i = 0; i < sizeof units / sizeof *units; i++)
    if (!strcmp(u, units[i].name))
      return units[i].f;
  return NAN;
}

/* k-th smallest of v[n] (reorders v): Wirth's selection */
static double select_kth(double *v, size_t n, size_t kk) {
  long l = 0, r = (long)n - 1, k = (long)kk;
  while (l < r) {
    double x = v[k];
    long i = l, j = r;
    do {
      while (v[i] < x)
        i++;
      while (x < v[j])
        j--;
      if (i <= j) {
        double t = v[i];
        v[i] = v[j];
        v[j] = t;
        i++;
        j--;
      }
    } while (i <= j);
    if (j < k)
      l = i;
    if (k < i)
      r = j;
  }
  return v[k];
}

static double median(double *v, size_t n) { return n ? select_kth(v, n, n / 2) : NAN; }

static void calibrated(const rs_mag_fit *f, const double m[3], double out[3]) {
  double d[3] = {m[0] - f->offset[0], m[1] - f->offset[1], m[2] - f->offset[2]};
  rs_m3_mul_v(out, f->matrix, d);
}

/* body axis labels for the gap hint: the side of the rig that should point
 * along the field for a direction near that axis */
static const char *const SIDE[6] = {"nose", "tail", "right side", "left side", "underside", "top"};

void rs_mag_gap_hint(const rs_sphere_grid *g, const unsigned *count, char *out, size_t cap) {
  unsigned per[6] = {0};
  for (size_t k = 0; k < g->n; k++) {
    if (count[k])
      continue;
    rs_sphere_region r;
    rs_sphere_grid_region(g, k, &r);
    int best = 0;
    double bv = -2;
    for (int a = 0; a < 3; a++)
      for (int s = 0; s < 2; s++) {
        double v = s ? -r.centre[a] : r.centre[a];
        if (v > bv) {
          bv = v;
          best = 2 * a + s;
        }
      }
    per[best]++;
  }
  size_t o = 0;
  if (cap)
    out[0] = '\0';
  for (int done = 0; done < 6; done++) {
    int best = -1;
    for (int i = 0; i < 6; i++)
      if (per[i] && (best < 0 || per[i] > per[best]))
        best = i;
    if (best < 0)
      break;
    int w = snprintf(out + o, o < cap ? cap - o : 0, "%s%s (%u region%s)", o ? ", " : "",
                     SIDE[best], per[best], per[best] == 1 ? "" : "s");
    if (w > 0)
      o += (size_t)w;
    if (o >= cap)
      break;
    per[best] = 0;
  }
}

static void quality_init(rs_mag_quality *q, size_t n) {
  memset(q, 0, sizeof *q);
  q->samples = n;
  q->planarity = NAN;
  q->residual_rms_pct = NAN;
  q->field_strength = NAN;
  q->field_strength_uT = NAN;
  q->coverage_pct = NAN;
  q->wobble_pct = NAN;
  q->axis_ratio = NAN;
  q->condition = NAN;
  q->inclination_deg = NAN;
  q->inclination_std_deg = NAN;
  q->inclination_std_before_deg = NAN;
  rs_m3_identity(q->alignment.rotation);
  q->alignment.status = RS_ALIGN_TOO_FEW;
  q->alignment.inclination_deg = NAN;
  q->earth_field_uT = NAN;
  q->earth_inclination_deg = NAN;
  q->field_error_pct = NAN;
  q->dip_error_deg = NAN;
}

/* Smallest / largest eigenvalue of the samples' covariance. */
static double planarity(const double (*m)[3], size_t n) {
  double mu[3] = {0, 0, 0}, c[3][3] = {{0}};
  for (size_t i = 0; i < n; i++)
    for (int a = 0; a < 3; a++)
      mu[a] += m[i][a] / (double)n;
  for (size_t i = 0; i < n; i++)
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++)
        c[a][b] += (m[i][a] - mu[a]) * (m[i][b] - mu[b]);
  double w[3], v[3][3];
  if (!rs_m3_sym_eigen(w, v, c) || !(w[2] > 0))
    return 0;
  return fmax(0, w[0]) / w[2];
}

static const char *method_shape(rs_mag_method m) {
  return m == RS_MAG_ELLIPSOID ? "ellipsoid" : m == RS_MAG_SPHERE ? "sphere" : "min/max box";
}

/* Centre wobble: the largest distance, in % of the field, between the
 * centre fitted on all used readings and on each quarter of them (every
 * fourth reading). */
static double wobble(const double (*m)[3], size_t n, const unsigned char *use, rs_mag_method method,
                     const rs_mag_fit *all, unsigned char *mask) {
  double worst = 0;
  for (int part = 0; part < 4; part++) {
    size_t rank = 0;
    for (size_t i = 0; i < n; i++) {
      mask[i] = 0;
      if (use[i])
        mask[i] = (rank++ % 4) == (size_t)part;
    }
    rs_mag_fit f;
    if (rs_mag_fit_method(method, m, n, mask, &f) != RS_MAG_FIT_OK)
      return INFINITY;
    double d[3] = {f.offset[0] - all->offset[0], f.offset[1] - all->offset[1],
                   f.offset[2] - all->offset[2]};
    worst = fmax(worst, 100 * rs_v3_norm(d) / all->field_strength);
  }
  return worst;
}

static void fill_calib(rs_calib *out, const rs_mag_options *o, const rs_mag_fit *f,
                       const rs_mag_quality *q) {
  memcpy(out->offset, f->offset, sizeof out->offset);
  memcpy(out->matrix, f->matrix, sizeof out->matrix);
  out->reference = f->field_strength;
  out->inclination_deg = q->inclination_deg;
  out->residual_rms_pct = q->residual_rms_pct;
  out->coverage_pct = q->coverage_pct;
  out->wobble_pct = q->wobble_pct;
  out->axis_ratio = q->axis_ratio;
  out->condition = q->condition;
  out->samples = q->used;
  out->outliers = q->outliers;
  if (q->alignment.status == RS_ALIGN_OK) {
    memcpy(out->alignment, q->alignment.rotation, sizeof out->alignment);
    out->alignment_deg = q->alignment.angle_deg;
  }
  (void)o;
}

bool rs_mag_calibrate(const double (*m)[3], size_t n, const double (*accel)[3],
                      const rs_mag_options *opts, rs_calib *out, rs_mag_quality *qout) {
  return rs_mag_calibrate_streams(m, n, accel, NULL, NULL, 0, opts, out, qout);
}

/* One calibration's working state, passed along its steps. */
typedef struct {
  const double (*m)[3];
  size_t n;
  rs_mag_options o;
  rs_mag_quality *q;
  rs_calib *out;
  rs_calib_text *why;  /* out's reasons */
  unsigned char *use;  /* the readings kept by the outlier rejection */
  unsigned char *mask; /* scratch for the wobble's parts */
  double *res, *tmp;   /* each reading's distance, and scratch for medians */
  rs_mag_fit f;
  rs_sphere_grid grid;
} mag_run;

/* Readings a fit can start from: all numbers, enough of them, not in one
 * plane. Otherwise the reason, and false. */
static bool readings_usable(mag_run *c) {
  const rs_mag_options *o = &c->o;
  rs_mag_quality *q = c->q;
  size_t n = c->n, finite = 0;
  for (size_t i = 0; i < n; i++)
    finite += isfinite(c->m[i][0]) && isfinite(c->m[i][1]) && isfinite(c->m[i][2]);
  if (finite != n) {
    rs_calib_text_add(c->why,
                      "%zu readings are not numbers (NaN or infinite): remove them and "
                      "calibrate again",
                      n - finite);
    q->failed |= RS_MAG_GATE_SAMPLES;
    return false;
  }
  size_t need = o->min_samples > 12 ? o->min_samples : 12;
  if (n < need) {
    rs_calib_text_add(c->why,
                      "only %zu distinct readings (at least %zu needed): keep turning the "
                      "rig slowly through every direction",
                      n, need);
    q->failed |= RS_MAG_GATE_SAMPLES;
    return false;
  }
  q->planarity = planarity(c->m, n);
  if (q->planarity < o->min_planarity) {
    rs_calib_text_add(c->why, "the readings lie in one plane, as when the rig is turned about one "
                              "axis only: turn it about the other axes too (nose up and down, "
                              "roll to each side, upside down)");
    q->failed |= RS_MAG_GATE_PLANAR;
    return false;
  }
  return true;
}

static bool scratch_alloc(mag_run *c) {
  c->use = malloc(c->n);
  c->mask = malloc(c->n);
  c->res = malloc(c->n * sizeof *c->res);
  c->tmp = malloc(c->n * sizeof *c->tmp);
  if (!c->use || !c->mask || !c->res || !c->tmp) {
    rs_calib_text_add(c->why, "out of memory");
    c->q->failed |= RS_MAG_GATE_SAMPLES;
    return false;
  }
  memset(c->use, 1, c->n);
  return true;
}

static void scratch_free(mag_run *c) {
  free(c->use);
  free(c->mask);
  free(c->res);
  free(c->tmp);
}

/* Gross outliers (overflow readings, glitches): far from the per-axis
 * median compared with the median distance from it; valid readings on any
 * ellipsoid of sane shape stay within a factor 3. Returns how many. */
static size_t drop_gross_outliers(mag_run *c) {
  const double(*m)[3] = c->m;
  size_t n = c->n, dropped = 0;
  double med[3];
  for (int a = 0; a < 3; a++) {
    for (size_t i = 0; i < n; i++)
      c->tmp[i] = m[i][a];
    med[a] = median(c->tmp, n);
  }
  for (size_t i = 0; i < n; i++) {
    double d[3] = {m[i][0] - med[0], m[i][1] - med[1], m[i][2] - med[2]};
    c->res[i] = c->tmp[i] = rs_v3_norm(d);
  }
  double dm = median(c->tmp, n);
  for (size_t i = 0; i < n; i++)
    if (c->res[i] > 3 * dm || c->res[i] < dm / 3) {
      c->use[i] = 0;
      dropped++;
    }
  return dropped;
}

/* Readings off the fitted surface by more than a robust 6 sigma (at least
 * 1 % of the field). Returns how many were newly dropped. */
static size_t drop_off_surface(mag_run *c) {
  size_t n = c->n, k = 0;
  for (size_t i = 0; i < n; i++) {
    double cal[3];
    calibrated(&c->f, c->m[i], cal);
    c->res[i] = fabs(rs_v3_norm(cal) / c->f.field_strength - 1);
    if (c->use[i])
      c->tmp[k++] = c->res[i];
  }
  double sigma = 1.4826 * median(c->tmp, k);
  double limit = fmax(6 * sigma, 0.01);
  size_t found = 0;
  for (size_t i = 0; i < n; i++)
    if (c->use[i] && c->res[i] > limit) {
      c->use[i] = 0;
      found++;
    }
  return found;
}

/* The fit on the readings left once the outliers are out: the gross ones
 * first, then (not for min/max) refitting while the fit finds new ones,
 * three passes at most. */
static rs_mag_fit_status fit_without_outliers(mag_run *c) {
  const rs_mag_options *o = &c->o;
  size_t out_n = 0;
  if (o->reject_outliers)
    out_n = drop_gross_outliers(c);
  rs_mag_fit_status st = rs_mag_fit_method(o->method, c->m, c->n, c->use, &c->f);
  for (int pass = 0;
       pass < 3 && st == RS_MAG_FIT_OK && o->reject_outliers && o->method != RS_MAG_MINMAX;
       pass++) {
    size_t found = drop_off_surface(c);
    if (!found)
      break;
    out_n += found;
    st = rs_mag_fit_method(o->method, c->m, c->n, c->use, &c->f);
  }
  c->q->outliers = out_n;
  c->q->used = c->n - out_n;
  return st;
}

/* A fit of the method's shape, with its figures in q; otherwise the
 * reason, and false. */
static bool keep_fit(mag_run *c, rs_mag_fit_status st) {
  rs_mag_quality *q = c->q;
  const rs_mag_fit *f = &c->f;
  if (st != RS_MAG_FIT_OK || !(f->field_strength > 0) || !isfinite(f->axis_ratio)) {
    rs_calib_text_add(c->why,
                      "no %s fits the readings: turn the rig about other axes and cover "
                      "all directions",
                      method_shape(c->o.method));
    q->failed |= RS_MAG_GATE_SHAPE;
    return false;
  }
  q->fitted = true;
  q->residual_rms_pct = f->residual_rms_pct;
  q->field_strength = f->field_strength;
  q->axis_ratio = f->axis_ratio;
  q->condition = f->condition;
  q->field_strength_uT = f->field_strength * rs_mag_unit_to_uT(c->o.unit);
  return true;
}

/* The regions of the sphere the kept readings' calibrated directions fall in. */
static void measure_coverage(mag_run *c) {
  rs_mag_quality *q = c->q;
  if (!rs_sphere_grid_init(&c->grid, c->o.regions))
    rs_sphere_grid_init(&c->grid, 100);
  q->regions = c->grid.n;
  for (size_t i = 0; i < c->n; i++) {
    if (!c->use[i])
      continue;
    double cal[3];
    calibrated(&c->f, c->m[i], cal);
    q->region_count[rs_sphere_grid_find(&c->grid, cal)]++;
  }
  for (size_t k = 0; k < c->grid.n; k++)
    q->covered += q->region_count[k] > 0;
  q->coverage_pct = 100.0 * (double)q->covered / (double)c->grid.n;
}

/* Inclination from the accelerometer on the readings taken at rest, and the
 * rotation between the two sensors that makes it the same in every
 * orientation (fitted only with o.align). The streams am, af (na of them)
 * replace m and accel when given. */
static void measure_dip(mag_run *c, const double (*accel)[3], const double (*am)[3],
                        const double (*af)[3], size_t na) {
  bool streams = na > 0 && am && af;
  if (!accel && !streams)
    return;
  size_t nc = streams ? na : c->n;
  double(*cal)[3] = malloc(nc * sizeof *cal);
  if (!cal)
    return;
  for (size_t i = 0; i < nc; i++)
    calibrated(&c->f, streams ? am[i] : c->m[i], cal[i]);
  rs_align_options ao = c->o.align_options;
  if (!c->o.align)
    ao.min_readings = (size_t)-1; /* measure the dip, fit nothing */
  rs_mag_quality *q = c->q;
  rs_mag_align_fit((const double(*)[3])cal, streams ? af : accel, nc, streams ? NULL : c->use, &ao,
                   &q->alignment);
  const rs_mag_alignment *al = &q->alignment;
  if (al->before.n >= 10) {
    const rs_dip_stats *d = al->status == RS_ALIGN_OK ? &al->after : &al->before;
    q->inclination_deg = d->mean_deg;
    q->inclination_std_deg = d->std_deg;
    q->inclination_std_before_deg = al->before.std_deg;
  }
  free(cal);
}

/* ---- the gates: each failure in words the user can act on ---- */

static void gate_condition(mag_run *c) {
  rs_mag_quality *q = c->q;
  if (q->condition > c->o.max_condition) {
    q->failed |= RS_MAG_GATE_CONDITION;
    rs_calib_text_add(c->why,
                      "the fit is poorly determined (condition number %.3g, at most %.3g): "
                      "turn the rig about other axes so the readings cover every direction",
                      q->condition, c->o.max_condition);
  }
}

static void gate_coverage(mag_run *c) {
  rs_mag_quality *q = c->q;
  if (q->coverage_pct < c->o.min_coverage_pct) {
    char hint[200];
    rs_mag_gap_hint(&c->grid, q->region_count, hint, sizeof hint);
    q->failed |= RS_MAG_GATE_COVERAGE;
    rs_calib_text_add(c->why,
                      "coverage is %.0f %% (at least %.0f %% needed): cover the missing "
                      "directions by pointing each of these sides of the rig along the "
                      "Earth's field (towards magnetic north and steeply downwards in the "
                      "northern hemisphere): %s",
                      q->coverage_pct, c->o.min_coverage_pct, hint);
  }
}

static void gate_residual(mag_run *c) {
  rs_mag_quality *q = c->q;
  const rs_mag_options *o = &c->o;
  if (!(q->residual_rms_pct > o->max_residual_pct))
    return;
  q->failed |= RS_MAG_GATE_RESIDUAL;
  const char *shape = method_shape(o->method);
  if (o->method == RS_MAG_ELLIPSOID)
    rs_calib_text_add(c->why,
                      "the readings fit the %s poorly (residual %.2f %% of the field, "
                      "at most %.2f %%): the field changed while calibrating; move away "
                      "from metal, magnets, motors and wires carrying current, and start "
                      "again",
                      shape, q->residual_rms_pct, o->max_residual_pct);
  else
    rs_calib_text_add(c->why,
                      "the readings fit the %s poorly (residual %.2f %% of the field, "
                      "at most %.2f %%): this method cannot model the distortion; use "
                      "the ellipsoid method",
                      shape, q->residual_rms_pct, o->max_residual_pct);
}

/* The options give the Earth's field here (from the World Magnetic Model). */
static bool earth_known(const rs_mag_options *o) {
  return isfinite(o->earth_field_uT) && o->earth_field_uT > 0;
}

/* The fit's field against the Earth's here, when both are known. */
static void gate_earth_field(mag_run *c) {
  rs_mag_quality *q = c->q;
  const rs_mag_options *o = &c->o;
  if (!earth_known(o) || !isfinite(q->field_strength_uT))
    return;
  q->field_error_pct = 100 * (q->field_strength_uT / o->earth_field_uT - 1);
  if (!(fabs(q->field_error_pct) > o->earth_field_tolerance_pct))
    return;
  q->failed |= RS_MAG_GATE_EARTH_FIELD;
  if (q->field_error_pct > 0)
    rs_calib_text_add(c->why,
                      "the fit's field is %.1f %% above the Earth's here (%.1f "
                      "\xC2\xB5T against %.1f \xC2\xB5T by the World Magnetic Model; "
                      "at most %.0f %%): something magnetic near the rig adds to it, or "
                      "the sensor's gain or range setting is off; move away from steel "
                      "and magnets, check the magnetometer's gain, and calibrate again",
                      q->field_error_pct, q->field_strength_uT, o->earth_field_uT,
                      o->earth_field_tolerance_pct);
  else
    rs_calib_text_add(c->why,
                      "the fit's field is %.1f %% below the Earth's here (%.1f "
                      "\xC2\xB5T against %.1f \xC2\xB5T by the World Magnetic Model; "
                      "at most %.0f %%): steel around the rig shields it (a car, a steel "
                      "desk, reinforced concrete), or the sensor's gain or range setting "
                      "is off; move away from steel, check the gain, and calibrate again",
                      -q->field_error_pct, q->field_strength_uT, o->earth_field_uT,
                      o->earth_field_tolerance_pct);
}

/* The measured dip against the Earth's here, when both are known. */
static void gate_earth_dip(mag_run *c) {
  rs_mag_quality *q = c->q;
  const rs_mag_options *o = &c->o;
  if (!earth_known(o) || !isfinite(o->earth_inclination_deg) || !isfinite(q->inclination_deg))
    return;
  q->dip_error_deg = q->inclination_deg - o->earth_inclination_deg;
  if (fabs(q->dip_error_deg) > o->earth_dip_tolerance_deg) {
    q->failed |= RS_MAG_GATE_EARTH_DIP;
    rs_calib_text_add(c->why,
                      "the dip between the calibrated field and gravity is %.1f\xC2\xB0, "
                      "the Earth's here is %.1f\xC2\xB0 (the World Magnetic Model; at "
                      "most %.0f\xC2\xB0 apart): a local disturbance bends the field "
                      "(steel or a magnet nearby: move away from it), or the "
                      "accelerometer is not calibrated (calibrate it first, six faces)",
                      q->inclination_deg, o->earth_inclination_deg, o->earth_dip_tolerance_deg);
  }
}

/* One place has one dip: a spread is noted, not refused. */
static void note_dip_spread(mag_run *c) {
  const rs_mag_quality *q = c->q;
  if (isfinite(q->inclination_std_deg) && q->inclination_std_deg > c->o.max_dip_spread_deg)
    rs_calib_text_add(&c->out->notes,
                      "the dip changes by %.1f\xC2\xB0 (standard deviation, more "
                      "than %.1f\xC2\xB0) as the rig turns, where one place has "
                      "one dip: the rig accelerated (turn it slowly, pausing), the "
                      "accelerometer is not calibrated, or the field is disturbed; "
                      "tilted headings may be off by as much",
                      q->inclination_std_deg, c->o.max_dip_spread_deg);
}

/* The field within the Earth's plausible range, when no model's field
 * replaces it and the unit is known. */
static void gate_field_range(mag_run *c) {
  rs_mag_quality *q = c->q;
  const rs_mag_options *o = &c->o;
  if (earth_known(o) && isfinite(q->field_strength_uT))
    return; /* the model's field replaces the plausibility range */
  if (!isfinite(q->field_strength_uT)) {
    rs_calib_text_add(&c->out->notes, "field strength not checked against the Earth's: the unit "
                                      "of the readings is unknown (state it, e.g. uT or gauss)");
  } else if (q->field_strength_uT > o->field_max_uT) {
    q->failed |= RS_MAG_GATE_FIELD_HIGH;
    rs_calib_text_add(c->why,
                      "the field is %.1f \xC2\xB5T, too strong for the Earth's (about "
                      "22 to 67 \xC2\xB5T): something magnetic nearby adds to it; move "
                      "away from metal and magnets (or check the unit of the readings)",
                      q->field_strength_uT);
  } else if (q->field_strength_uT < o->field_min_uT) {
    q->failed |= RS_MAG_GATE_FIELD_LOW;
    rs_calib_text_add(c->why,
                      "the field is %.1f \xC2\xB5T, too weak for the Earth's (about 22 "
                      "to 67 \xC2\xB5T): steel around the rig shields it (a car, a steel "
                      "desk, reinforced concrete); move away from metal (or check the "
                      "unit of the readings)",
                      q->field_strength_uT);
  }
}

static void gate_wobble(mag_run *c) {
  rs_mag_quality *q = c->q;
  if (!(q->wobble_pct > c->o.max_wobble_pct))
    return;
  q->failed |= RS_MAG_GATE_WOBBLE;
  if (isfinite(q->wobble_pct))
    rs_calib_text_add(c->why,
                      "the centre of the fit is not pinned down (it moves by %.2f %% of "
                      "the field between parts of the data, at most %.2f %%): collect "
                      "more readings spread over all directions, turning slowly",
                      q->wobble_pct, c->o.max_wobble_pct);
  else
    rs_calib_text_add(c->why, "the centre of the fit is not pinned down (parts of the data do "
                              "not fit on their own): collect more readings spread over all "
                              "directions, turning slowly");
}

static void gate_axis_ratio(mag_run *c) {
  rs_mag_quality *q = c->q;
  if (q->axis_ratio > c->o.max_axis_ratio) {
    q->failed |= RS_MAG_GATE_AXIS_RATIO;
    rs_calib_text_add(c->why,
                      "the distortion is implausibly strong (the readings' %s is %.2f "
                      "times longer one way than another, at most %.2f): mount the "
                      "magnetometer further from steel parts, or check the data",
                      method_shape(c->o.method), q->axis_ratio, c->o.max_axis_ratio);
  }
}

static void gate_outliers(mag_run *c) {
  rs_mag_quality *q = c->q;
  double out_pct = 100.0 * (double)q->outliers / (double)c->n;
  if (out_pct > c->o.max_outlier_pct) {
    q->failed |= RS_MAG_GATE_OUTLIERS;
    rs_calib_text_add(c->why,
                      "%.1f %% of the readings do not fit (at most %.1f %%): the field "
                      "changed during the calibration (steel or a magnet moved nearby, or "
                      "a motor or current was switched on); keep the surroundings still "
                      "and start again",
                      out_pct, c->o.max_outlier_pct);
  }
}

/* What became of the magnetometer-to-accelerometer alignment asked for. */
static void note_alignment(mag_run *c) {
  const rs_mag_alignment *al = &c->q->alignment;
  rs_calib_text *notes = &c->out->notes;
  switch (al->status) {
  case RS_ALIGN_OK:
    rs_calib_text_add(notes,
                      "the magnetometer's axes are turned by %.2f\xC2\xB0 onto "
                      "the accelerometer's: the dip's spread over %zu readings "
                      "at rest went from %.2f\xC2\xB0 to %.2f\xC2\xB0",
                      al->angle_deg, al->used, al->before.std_deg, al->after.std_deg);
    break;
  case RS_ALIGN_TOO_FEW:
    rs_calib_text_add(notes,
                      "no magnetometer-to-accelerometer alignment: only %zu "
                      "readings at rest (at least %zu); pause now and then "
                      "while turning the rig",
                      al->used, c->o.align_options.min_readings);
    break;
  case RS_ALIGN_UNDETERMINED:
    rs_calib_text_add(notes, "no magnetometer-to-accelerometer alignment: the "
                             "orientations at rest do not pin it down; pause in more "
                             "orientations (nose up and down, on each side)");
    break;
  case RS_ALIGN_TOO_LARGE:
    rs_calib_text_add(notes,
                      "the magnetometer's and the accelerometer's axes differ "
                      "by %.1f\xC2\xB0, more than a board's mounting: not "
                      "applied; check the axis mappings of both sensors",
                      al->angle_deg);
    break;
  }
}

/* Every gate on the fit, in the order its reasons are read. */
static void judge(mag_run *c, bool with_accel) {
  gate_condition(c);
  gate_coverage(c);
  gate_residual(c);
  c->q->earth_field_uT = c->o.earth_field_uT;
  c->q->earth_inclination_deg = c->o.earth_inclination_deg;
  gate_earth_field(c);
  gate_earth_dip(c);
  note_dip_spread(c);
  gate_field_range(c);
  gate_wobble(c);
  gate_axis_ratio(c);
  gate_outliers(c);
  if (with_accel && c->o.align)
    note_alignment(c);
  if (c->q->outliers)
    rs_calib_text_add(&c->out->notes, "%zu of %zu readings did not fit and were left out",
                      c->q->outliers, c->n);
}

bool rs_mag_calibrate_streams(const double (*m)[3], size_t n, const double (*accel)[3],
                              const double (*am)[3], const double (*af)[3], size_t na,
                              const rs_mag_options *opts, rs_calib *out, rs_mag_quality *qout) {
  rs_mag_quality qs;
  mag_run c = {.m = m, .n = n, .q = qout ? qout : &qs, .out = out, .why = &out->reasons};
  if (opts)
    c.o = *opts;
  else
    rs_mag_options_default(&c.o);
  quality_init(c.q, n);
  rs_calib_init(out, RS_CALIB_MAG);
  snprintf(out->method, sizeof out->method, "%s", rs_mag_method_name(c.o.method));
  snprintf(out->unit, sizeof out->unit, "%s", c.o.unit ? c.o.unit : "");
  if (!readings_usable(&c))
    return false;

  bool fitted = scratch_alloc(&c) && keep_fit(&c, fit_without_outliers(&c));
  if (fitted) {
    measure_coverage(&c);
    c.q->wobble_pct = wobble(m, n, c.use, c.o.method, &c.f, c.mask);
    measure_dip(&c, accel, am, af, na);
    /* the streams' accelerometer counts for the notes too */
    judge(&c, accel || (na > 0 && am && af));
    c.q->accepted = c.q->failed == 0;
    fill_calib(out, &c.o, &c.f, c.q);
    out->accepted = c.q->accepted;
  }
  scratch_free(&c);
  return fitted && c.q->accepted;
}
