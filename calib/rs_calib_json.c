/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs_calib_json.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "rs_json.h"
#include "rs_maths.h"

static void key_number(rs_json_writer *w, const char *k, double v) {
  rs_json_key(w, k);
  rs_json_write_number(w, v);
}

static void key_strings(rs_json_writer *w, const char *k, const rs_calib_text *t) {
  rs_json_key(w, k);
  rs_json_begin_array(w);
  for (size_t i = 0; i < t->n; i++)
    rs_json_write_string(w, t->text[i]);
  rs_json_end_array(w);
}

bool rs_calib_to_json(const rs_calib *c, rs_strbuf *out, bool pretty) {
  rs_json_writer w;
  rs_json_writer_init(&w, out, pretty);
  rs_json_begin_object(&w);
  rs_json_key(&w, "format");
  rs_json_write_string(&w, RS_CALIB_FORMAT);
  rs_json_key(&w, "version");
  rs_json_write_int(&w, RS_CALIB_VERSION);
  rs_json_key(&w, "kind");
  rs_json_write_string(&w, rs_calib_kind_name(c->kind));
  rs_json_key(&w, "method");
  rs_json_write_string(&w, c->method);
  rs_json_key(&w, "unit");
  rs_json_write_string(&w, c->unit);
  char axes[RS_AXES_SPEC_LEN];
  rs_axes_format(&c->axes, axes, sizeof axes);
  rs_json_key(&w, "axes");
  rs_json_write_string(&w, axes);
  rs_json_key(&w, "offset");
  rs_json_write_numbers(&w, c->offset, 3);
  rs_json_key(&w, "matrix");
  rs_json_begin_array(&w);
  for (int i = 0; i < 3; i++)
    rs_json_write_numbers(&w, c->matrix[i], 3);
  rs_json_end_array(&w);
  if (c->kind == RS_CALIB_MAG) {
    rs_json_key(&w, "alignment");
    rs_json_begin_array(&w);
    for (int i = 0; i < 3; i++)
      rs_json_write_numbers(&w, c->alignment[i], 3);
    rs_json_end_array(&w);
    key_number(&w, "alignment_deg", c->alignment_deg);
    key_number(&w, "field_strength", c->reference);
    key_number(&w, "inclination_deg", c->inclination_deg);
    key_number(&w, "residual_rms_pct", c->residual_rms_pct);
    key_number(&w, "coverage_pct", c->coverage_pct);
    key_number(&w, "wobble_pct", c->wobble_pct);
    key_number(&w, "axis_ratio", c->axis_ratio);
    key_number(&w, "condition", c->condition);
  } else {
    if (c->kind == RS_CALIB_ACCEL) {
      key_number(&w, "gravity", c->reference);
      key_number(&w, "residual_rms_pct", c->residual_rms_pct);
    }
    rs_json_key(&w, "noise_rms");
    rs_json_write_numbers(&w, c->noise_rms, 3);
  }
  rs_json_key(&w, "samples");
  rs_json_write_int(&w, (int64_t)c->samples);
  rs_json_key(&w, "outliers");
  rs_json_write_int(&w, (int64_t)c->outliers);
  rs_json_key(&w, "accepted");
  rs_json_write_bool(&w, c->accepted);
  key_strings(&w, "reasons", &c->reasons);
  key_strings(&w, "notes", &c->notes);
  rs_json_end_object(&w);
  return rs_json_writer_finish(&w);
}

/* a value that is not what a calibration holds */
static bool fail(rs_error *err, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

static bool fail(rs_error *err, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  rs_error_vset(err, RS_ERR_INVALID, fmt, ap);
  va_end(ap);
  rs_error_prefix(err, "calibration");
  return false;
}

/* An optional number: absent or null leave NAN; anything else must be a
 * number. */
static bool opt_number(const rs_json *root, const char *k, double *out, rs_error *err) {
  const rs_json *v = rs_json_get(root, k);
  *out = NAN;
  if (!v || rs_json_type_of(v) == RS_JSON_NULL)
    return true;
  if (!rs_json_number(v, out))
    return fail(err, "\"%s\" must be a number", k);
  return true;
}

static bool opt_string(const rs_json *root, const char *k, char *out, size_t cap, rs_error *err) {
  const rs_json *v = rs_json_get(root, k);
  out[0] = '\0';
  if (!v || rs_json_type_of(v) == RS_JSON_NULL)
    return true;
  const char *s = rs_json_string(v, NULL);
  if (!s)
    return fail(err, "\"%s\" must be a string", k);
  if (strlen(s) >= cap)
    return fail(err, "\"%s\" is too long", k);
  snprintf(out, cap, "%s", s);
  return true;
}

static bool opt_texts(const rs_json *root, const char *k, rs_calib_text *t, rs_error *err) {
  const rs_json *v = rs_json_get(root, k);
  t->n = 0;
  if (!v)
    return true;
  if (rs_json_type_of(v) != RS_JSON_ARRAY)
    return fail(err, "\"%s\" must be an array of strings", k);
  for (size_t i = 0; i < rs_json_count(v); i++) {
    const char *s = rs_json_string(rs_json_at(v, i), NULL);
    if (!s)
      return fail(err, "\"%s\" must be an array of strings", k);
    rs_calib_text_add(t, "%s", s);
  }
  return true;
}

static bool opt_count(const rs_json *root, const char *k, size_t *out, rs_error *err) {
  double d;
  if (!opt_number(root, k, &d, err))
    return false;
  *out = 0;
  if (isnan(d))
    return true;
  if (d < 0 || d != floor(d) || d > 9e15)
    return fail(err, "\"%s\" must be a whole number of at least 0", k);
  *out = (size_t)d;
  return true;
}

/* No sensor reads beyond a billion in any unit: such a value is a damaged
 * or mistyped file, and would overflow what it is applied to. */
#define RS_CALIB_VALUE_MAX 1e9

static bool within_range(const char *key, const double v[3], rs_error *err) {
  for (int k = 0; k < 3; k++)
    if (!(fabs(v[k]) <= RS_CALIB_VALUE_MAX))
      return fail(err,
                  "\"%s\" holds %g, beyond any sensor's range (at most %g either "
                  "way): the file is damaged or was mistyped; fit the calibration "
                  "again or correct that value",
                  key, v[k], RS_CALIB_VALUE_MAX);
  return true;
}

/* A rigscope calibration of a version this reads; c set up for its kind. */
static bool read_header(const rs_json *root, rs_calib *c, rs_error *err) {
  char buf[64];
  double d;
  if (rs_json_type_of(root) != RS_JSON_OBJECT)
    return fail(err, "expected a JSON object, found a %s",
                rs_json_type_name(rs_json_type_of(root)));
  if (!opt_string(root, "format", buf, sizeof buf, err))
    return false;
  if (strcmp(buf, RS_CALIB_FORMAT))
    return fail(err, "\"format\" must be \"%s\" (is this a rigscope calibration file?)",
                RS_CALIB_FORMAT);
  if (!opt_number(root, "version", &d, err))
    return false;
  if (isnan(d) || d < 1 || d != floor(d))
    return fail(err, "\"version\" must be a whole number of at least 1");
  if (d > RS_CALIB_VERSION)
    return fail(err, "version %.0f was written by a newer rigscope (this one reads version %d)", d,
                RS_CALIB_VERSION);
  if (!opt_string(root, "kind", buf, sizeof buf, err))
    return false;
  if (!rs_calib_kind_parse(buf, &c->kind))
    return fail(err, "\"kind\" must be \"mag\", \"accel\" or \"gyro\"");
  rs_calib_init(c, c->kind);
  return true;
}

/* The method, the unit and the axis mapping the raw readings came through. */
static bool read_labels(const rs_json *root, rs_calib *c, rs_error *err) {
  char buf[64];
  if (!opt_string(root, "method", c->method, sizeof c->method, err) ||
      !opt_string(root, "unit", c->unit, sizeof c->unit, err) ||
      !opt_string(root, "axes", buf, sizeof buf, err))
    return false;
  if (buf[0]) {
    rs_error why;
    if (!rs_axes_parse(buf, &c->axes, &why))
      return fail(err, "\"axes\": %s", why.message);
  }
  return true;
}

/* The offset and the matrix: in range, the matrix invertible and not a mirror. */
static bool read_correction(const rs_json *root, rs_calib *c, rs_error *err) {
  if (!rs_json_numbers(rs_json_get(root, "offset"), c->offset, 3))
    return fail(err, "\"offset\" must be an array of 3 numbers");
  if (!within_range("offset", c->offset, err))
    return false;
  const rs_json *m = rs_json_get(root, "matrix");
  bool rows = rs_json_count(m) == 3 && rs_json_type_of(m) == RS_JSON_ARRAY;
  for (size_t i = 0; rows && i < 3; i++)
    rows = rs_json_numbers(rs_json_at(m, i), c->matrix[i], 3);
  if (!rows)
    return fail(err, "\"matrix\" must be an array of 3 rows of 3 numbers");
  for (size_t i = 0; i < 3; i++)
    if (!within_range("matrix", c->matrix[i], err))
      return false;
  if (!(rs_m3_det(c->matrix) > 0))
    return fail(err, "\"matrix\" must have a positive determinant (it is singular or mirrors "
                     "the axes)");
  return true;
}

/* The alignment (absent in files of older rigscopes: none) must be a
 * rotation: orthonormal rows, determinant 1. */
static bool read_alignment(const rs_json *root, rs_calib *c, rs_error *err) {
  const rs_json *al = rs_json_get(root, "alignment");
  if (al && rs_json_type_of(al) != RS_JSON_NULL) {
    bool arows = rs_json_count(al) == 3 && rs_json_type_of(al) == RS_JSON_ARRAY;
    for (size_t i = 0; arows && i < 3; i++)
      arows = rs_json_numbers(rs_json_at(al, i), c->alignment[i], 3) &&
              isfinite(c->alignment[i][0] + c->alignment[i][1] + c->alignment[i][2]);
    for (int i = 0; arows && i < 3; i++)
      for (int j = 0; arows && j < 3; j++)
        arows = fabs(rs_v3_dot(c->alignment[i], c->alignment[j]) - (i == j)) < 1e-6;
    if (!arows || !(rs_m3_det(c->alignment) > 0))
      return fail(err, "\"alignment\" must be a rotation (3 orthonormal rows of 3 numbers, "
                       "determinant 1)");
  }
  return opt_number(root, "alignment_deg", &c->alignment_deg, err);
}

/* The field strength (mag, above 0) or gravity (accel) the fit was scaled
 * to; a gyro's bias has none. */
static bool read_reference(const rs_json *root, rs_calib *c, rs_error *err) {
  if (c->kind == RS_CALIB_GYRO) {
    c->reference = 0;
    return true;
  }
  const char *ref = c->kind == RS_CALIB_MAG ? "field_strength" : "gravity";
  if (!opt_number(root, ref, &c->reference, err))
    return false;
  if (c->kind == RS_CALIB_MAG && !(c->reference > 0))
    return fail(err, "\"field_strength\" must be a number above 0");
  return true;
}

/* The fit's quality figures, reasons and notes, noise and verdict. */
static bool read_quality(const rs_json *root, rs_calib *c, rs_error *err) {
  if (!opt_number(root, "inclination_deg", &c->inclination_deg, err) ||
      !opt_number(root, "residual_rms_pct", &c->residual_rms_pct, err) ||
      !opt_number(root, "coverage_pct", &c->coverage_pct, err) ||
      !opt_number(root, "wobble_pct", &c->wobble_pct, err) ||
      !opt_number(root, "axis_ratio", &c->axis_ratio, err) ||
      !opt_number(root, "condition", &c->condition, err) ||
      !opt_count(root, "samples", &c->samples, err) ||
      !opt_count(root, "outliers", &c->outliers, err) ||
      !opt_texts(root, "reasons", &c->reasons, err) || !opt_texts(root, "notes", &c->notes, err))
    return false;
  const rs_json *nr = rs_json_get(root, "noise_rms");
  if (nr && rs_json_type_of(nr) != RS_JSON_NULL) {
    /* elements may be null (unknown) */
    if (rs_json_type_of(nr) != RS_JSON_ARRAY || rs_json_count(nr) != 3)
      return fail(err, "\"noise_rms\" must be an array of 3 numbers");
    for (size_t i = 0; i < 3; i++) {
      const rs_json *x = rs_json_at(nr, i);
      if (rs_json_type_of(x) == RS_JSON_NULL)
        continue;
      if (!rs_json_number(x, &c->noise_rms[i]))
        return fail(err, "\"noise_rms\" must be an array of 3 numbers");
    }
  }
  const rs_json *acc = rs_json_get(root, "accepted");
  if (acc && !rs_json_bool(acc, &c->accepted))
    return fail(err, "\"accepted\" must be true or false");
  return true;
}

bool rs_calib_from_json(const char *text, size_t len, rs_calib *out, rs_error *err) {
  rs_error je;
  rs_json *root = rs_json_parse(text, len, &je);
  if (!root) {
    if (err) {
      *err = je; /* its code and place */
      rs_error_prefix(err, "calibration: not valid JSON");
    }
    return false;
  }
  rs_calib c;
  rs_calib_init(&c, RS_CALIB_MAG);
  bool ok = read_header(root, &c, err) && read_labels(root, &c, err) &&
            read_correction(root, &c, err) && read_alignment(root, &c, err) &&
            read_reference(root, &c, err) && read_quality(root, &c, err);
  if (ok)
    *out = c;
  rs_json_free(root);
  return ok;
}
