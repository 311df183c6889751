/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The fits file: what `rigscope-cli fit motor --json` writes and
 * `rigscope-cli airframe --fit` reads (docs/airframe.md). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "rs_af_io.h"
#include "rs_af_private.h"
#include "rs_json.h"

#define FITS_FORMAT "rigscope-motor-fits"
#define FITS_VERSION 1

static const char *curve_name(rs_af_curve c) {
  switch (c) {
  case RS_AF_CURVE_LINE: return "line";
  case RS_AF_CURVE_SQUARE: return "square";
  case RS_AF_CURVE_QUADRATIC: return "quadratic";
  case RS_AF_CURVE_STEP: return "first_order_step";
  case RS_AF_CURVE_NONE: break;
  }
  return "none";
}

static void write_params(rs_json_writer *w, const rs_af_fit *f) {
  rs_json_key(w, "params");
  rs_json_begin_object(w);
  for (size_t j = 0; j < f->nparams; j++) {
    rs_json_key(w, f->name[j]);
    rs_json_begin_object(w);
    rs_json_key(w, "value");
    rs_json_write_number(w, f->value[j]);
    rs_json_key(w, "se");
    rs_json_write_number(w, f->se[j]);
    rs_json_key(w, "unit");
    rs_json_write_string(w, f->unit[j]);
    rs_json_end_object(w);
  }
  rs_json_end_object(w);
}

static void write_stats(rs_json_writer *w, const rs_af_fit *f) {
  rs_json_key(w, "r2");
  rs_json_write_number(w, f->r2);
  rs_json_key(w, "rms");
  rs_json_write_number(w, f->rms);
  rs_json_key(w, "points");
  rs_json_write_int(w, (int64_t)f->npoints);
}

static void write_points(rs_json_writer *w, const rs_af_fit *f) {
  rs_json_key(w, "data");
  rs_json_begin_array(w);
  for (size_t i = 0; i < f->npoints; i++) {
    double xy[2] = {f->x[i], f->y[i]};
    rs_json_write_numbers(w, xy, 2);
  }
  rs_json_end_array(w);
}

static void write_fit(rs_json_writer *w, const rs_af_fit *f, const rs_af_fits_meta *meta) {
  rs_json_begin_object(w);
  rs_json_key(w, "curve");
  rs_json_write_string(w, curve_name(f->curve));
  if (f->x_label) {
    rs_json_key(w, "x");
    rs_json_write_string(w, f->x_label);
    rs_json_key(w, "y");
    rs_json_write_string(w, f->y_label);
  }
  write_params(w, f);
  write_stats(w, f);
  rs_json_key(w, "levels");
  rs_json_write_int(w, (int64_t)f->levels);
  rs_json_key(w, "throttle_low");
  rs_json_write_number(w, f->low);
  rs_json_key(w, "throttle_high");
  rs_json_write_number(w, f->high);
  if (f->note[0]) {
    rs_json_key(w, "note");
    rs_json_write_string(w, f->note);
  }
  if (f->nsub) {
    rs_json_key(w, "steps");
    rs_json_begin_array(w);
    for (size_t k = 0; k < f->nsub; k++) {
      const rs_af_fit *s = &f->sub[k];
      rs_json_begin_object(w);
      write_params(w, s);
      write_stats(w, s);
      rs_json_key(w, "throttle_from");
      rs_json_write_number(w, s->value[1] >= s->value[0] ? s->low : s->high);
      rs_json_key(w, "throttle_to");
      rs_json_write_number(w, s->value[1] >= s->value[0] ? s->high : s->low);
      if (meta->points && s->x)
        write_points(w, s);
      rs_json_end_object(w);
    }
    rs_json_end_array(w);
  }
  if (meta->points && f->x)
    write_points(w, f);
  rs_json_end_object(w);
}

bool rs_af_fits_write(rs_strbuf *out, const rs_af_fit_entry *e, size_t n,
                      const rs_af_fits_meta *meta) {
  rs_json_writer w;
  rs_json_writer_init(&w, out, true);
  rs_json_begin_object(&w);
  rs_json_key(&w, "format");
  rs_json_write_string(&w, FITS_FORMAT);
  rs_json_key(&w, "version");
  rs_json_write_int(&w, FITS_VERSION);
  if (meta->source) {
    rs_json_key(&w, "source");
    rs_json_write_string(&w, meta->source);
  }
  rs_json_key(&w, "throttle_unit");
  rs_json_write_string(&w, rs_af_throttle_unit_name(meta->throttle_unit));
  rs_json_key(&w, "fits");
  rs_json_begin_object(&w);
  for (size_t i = 0; i < n; i++)
    if (e[i].fit) {
      rs_json_key(&w, rs_af_fit_kind_name(e[i].kind));
      write_fit(&w, e[i].fit, meta);
    }
  rs_json_end_object(&w);
  rs_json_key(&w, "failed");
  rs_json_begin_object(&w);
  for (size_t i = 0; i < n; i++)
    if (!e[i].fit) {
      rs_json_key(&w, rs_af_fit_kind_name(e[i].kind));
      rs_json_write_string(&w, e[i].reason ? e[i].reason : "");
    }
  rs_json_end_object(&w);
  rs_json_end_object(&w);
  return rs_json_writer_finish(&w);
}

/* which fit holds which airframe parameter */
static const struct {
  const char *fit, *param;
  rs_af_param p;
} sources[] = {
    {"speed", "C_R", RS_AF_P_C_R},  {"speed", "omega_b", RS_AF_P_OMEGA_B},
    {"thrust", "c_T", RS_AF_P_C_T}, {"torque", "c_M", RS_AF_P_C_M},
    {"step", "T_m", RS_AF_P_T_M},
};

rs_af_status rs_af_fits_read(const char *text, size_t len, rs_af_propulsion *p, rs_error *err) {
  rs_error je;
  rs_json *root = rs_json_parse(text, len, &je);
  if (!root)
    return rs_af_fail_text(err, RS_AF_ERR_OPTION, &je, "not valid JSON");
  rs_af_status st = RS_AF_OK;
  const char *fmt = rs_json_string(rs_json_get(root, "format"), NULL);
  double version = 0;
  if (!fmt || strcmp(fmt, FITS_FORMAT))
    st = rs_af_fail(err, RS_AF_ERR_OPTION,
                    "not a motor fits file (\"format\" must be \"" FITS_FORMAT
                    "\"): write one with 'rigscope-cli fit motor --json'");
  else if (!rs_json_number(rs_json_get(root, "version"), &version) || version != FITS_VERSION)
    st = rs_af_fail(err, RS_AF_ERR_OPTION, "fits file version %g is not %d, the one this reads",
                    version, FITS_VERSION);
  const rs_json *fits = rs_json_get(root, "fits");
  if (st == RS_AF_OK && rs_json_type_of(fits) != RS_JSON_OBJECT)
    st = rs_af_fail(err, RS_AF_ERR_MISSING, "the fits file has no \"fits\" object");
  size_t found = 0;
  for (size_t i = 0; st == RS_AF_OK && i < sizeof sources / sizeof sources[0]; i++) {
    const rs_json *param =
        rs_json_get(rs_json_get(rs_json_get(fits, sources[i].fit), "params"), sources[i].param);
    if (!param)
      continue;
    double v, se = NAN;
    if (!rs_json_number(rs_json_get(param, "value"), &v) || !isfinite(v)) {
      st = rs_af_fail(err, RS_AF_ERR_NOT_FINITE, "fits.%s.params.%s.value is not a number",
                      sources[i].fit, sources[i].param);
      break;
    }
    rs_json_number(rs_json_get(param, "se"), &se);
    if (!isnan(p->value[sources[i].p])) {
      st = rs_af_fail(err, RS_AF_ERR_OPTION,
                      "%s is given twice (by an earlier fits file and by this one): keep one",
                      sources[i].param);
      break;
    }
    p->value[sources[i].p] = v;
    p->se[sources[i].p] = se;
    found++;
  }
  if (st == RS_AF_OK && found == 0)
    st = rs_af_fail(err, RS_AF_ERR_MISSING,
                    "the fits file holds no speed, thrust, torque or step fit (see its \"failed\" "
                    "entries for why)");
  rs_json_free(root);
  return st;
}
