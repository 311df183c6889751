/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The motor-test log: checks, throttle runs, units, and the fit results. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rs_af_private.h"

void rs_af_motor_options_init(rs_af_motor_options *o) {
  o->low = NAN;
  o->high = NAN;
  o->settle_s = NAN;
  o->level_tol = NAN;
  o->quadratic = false;
  o->min_step = NAN;
  o->fit_delay = true;
}

void rs_af_resolve(const rs_af_motor_options *o, rs_af_resolved *r) {
  r->settle_s = isnan(o->settle_s) ? 0.5 : o->settle_s;
  r->level_tol = isnan(o->level_tol) ? 0.002 : o->level_tol;
  r->min_step = isnan(o->min_step) ? 0.05 : o->min_step;
}

rs_af_status rs_af_fail(rs_error *err, rs_af_status st, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  rs_error_vset(err, (int)st, fmt, ap);
  va_end(ap);
  return st;
}

rs_af_status rs_af_fail_text(rs_error *err, rs_af_status st, const rs_error *e, const char *what) {
  if (err) {
    *err = *e;
    err->code = (int)st;
    if (what)
      rs_error_prefix(err, "%s", what);
  }
  return st;
}

void rs_af_where(const rs_af_motor_log *log, size_t i, char *buf, size_t cap) {
  if (log->line)
    snprintf(buf, cap, "line %lu", log->line[i]);
  else
    snprintf(buf, cap, "sample %zu", i + 1);
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

double rs_af_median(double *v, size_t n) {
  if (n == 0)
    return NAN;
  qsort(v, n, sizeof *v, cmp_double);
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

size_t rs_af_distinct(const double *v, size_t n, double tol) {
  if (n == 0)
    return 0;
  double *s = malloc(n * sizeof *s);
  if (!s)
    return 0;
  memcpy(s, v, n * sizeof *s);
  qsort(s, n, sizeof *s, cmp_double);
  size_t count = 1;
  double base = s[0];
  for (size_t i = 1; i < n; i++)
    if (s[i] - base > tol) {
      count++;
      base = s[i];
    }
  free(s);
  return count;
}

size_t rs_af_levels(const rs_af_motor_log *log, double tol, rs_af_level **out) {
  *out = NULL;
  if (log->n == 0)
    return 0;
  size_t cap = 16, n = 0;
  rs_af_level *lv = malloc(cap * sizeof *lv);
  if (!lv)
    return 0;
  lv[0] = (rs_af_level){0, 1, log->throttle[0]};
  n = 1;
  for (size_t i = 1; i < log->n; i++) {
    if (fabs(log->throttle[i] - lv[n - 1].sigma) <= tol) {
      lv[n - 1].end = i + 1;
      continue;
    }
    if (n == cap) {
      cap *= 2;
      rs_af_level *grown = realloc(lv, cap * sizeof *lv);
      if (!grown) {
        free(lv);
        return 0;
      }
      lv = grown;
    }
    lv[n++] = (rs_af_level){i, i + 1, log->throttle[i]};
  }
  *out = lv;
  return n;
}

double rs_af_top_speed(const rs_af_motor_log *log) {
  double wmax = 0.0;
  for (size_t i = 0; i < log->n; i++)
    wmax = fmax(wmax, log->omega[i]);
  return wmax;
}

rs_af_status rs_af_motor_check(const rs_af_motor_log *log, rs_error *err) {
  char where[48];
  if (log->n == 0 || !log->t || !log->throttle || !log->omega)
    return rs_af_fail(err, RS_AF_ERR_TOO_FEW,
                      "the log is empty: it needs rows of t, throttle and speed");
  struct {
    const double *v;
    const char *name;
  } cols[] = {{log->t, "t"},
              {log->throttle, "throttle"},
              {log->omega, "speed"},
              {log->thrust, "thrust"},
              {log->torque, "torque"}};
  for (size_t c = 0; c < sizeof cols / sizeof cols[0]; c++) {
    if (!cols[c].v)
      continue;
    for (size_t i = 0; i < log->n; i++)
      if (!isfinite(cols[c].v[i])) {
        rs_af_where(log, i, where, sizeof where);
        return rs_af_fail(err, RS_AF_ERR_NOT_FINITE,
                          "%s: the %s is not a finite number; remove or repair that row", where,
                          cols[c].name);
      }
  }
  for (size_t i = 1; i < log->n; i++)
    if (!(log->t[i] > log->t[i - 1])) {
      rs_af_where(log, i, where, sizeof where);
      return rs_af_fail(
          err, RS_AF_ERR_TIME,
          "%s: time %.6g s does not follow the previous row's %.6g s; the log must be in "
          "time order without repeated times",
          where, log->t[i], log->t[i - 1]);
    }
  for (size_t i = 0; i < log->n; i++) {
    if (log->throttle[i] < -1e-9 || log->throttle[i] > 1.0 + 1e-9) {
      rs_af_where(log, i, where, sizeof where);
      return rs_af_fail(err, RS_AF_ERR_RANGE,
                        "%s: throttle %.6g is outside 0..1 after unit conversion; check the "
                        "throttle unit (fraction, percent or µs)",
                        where, log->throttle[i]);
    }
    if (log->omega[i] < 0.0) {
      rs_af_where(log, i, where, sizeof where);
      return rs_af_fail(err, RS_AF_ERR_RANGE,
                        "%s: negative rotor speed %.6g rad/s; a speed log holds magnitudes", where,
                        log->omega[i]);
    }
  }
  return RS_AF_OK;
}

rs_af_status rs_af_motor_fit(const rs_af_motor_log *log, rs_af_fit_kind kind,
                             const rs_af_motor_options *opt, rs_af_fit *out, rs_error *err) {
  memset(out, 0, sizeof *out);
  rs_af_motor_options defaults;
  if (!opt) {
    rs_af_motor_options_init(&defaults);
    opt = &defaults;
  }
  rs_error_clear(err);
  rs_af_status st = rs_af_motor_check(log, err);
  if (st != RS_AF_OK)
    return st;
  if (!isnan(opt->low) && !isnan(opt->high) && !(opt->low < opt->high))
    return rs_af_fail(
        err, RS_AF_ERR_OPTION,
        "the throttle window's low cut-off (%.4g) must be below its high cut-off (%.4g)", opt->low,
        opt->high);
  if (!isnan(opt->settle_s) && !(opt->settle_s >= 0.0))
    return rs_af_fail(err, RS_AF_ERR_OPTION, "the settling time must be 0 s or more (got %.4g)",
                      opt->settle_s);
  if (!isnan(opt->level_tol) && !(opt->level_tol >= 0.0 && opt->level_tol < 0.5))
    return rs_af_fail(err, RS_AF_ERR_OPTION,
                      "the throttle level tolerance must be in 0..0.5 (got %.4g)", opt->level_tol);
  if (!isnan(opt->min_step) && !(opt->min_step > 0.0 && opt->min_step <= 1.0))
    return rs_af_fail(err, RS_AF_ERR_OPTION,
                      "the smallest throttle step must be above 0 and at most 1 (got %.4g)",
                      opt->min_step);
  if (kind == RS_AF_FIT_STEP)
    st = rs_af_fit_step(log, opt, out, err);
  else
    st = rs_af_fit_steady(log, kind, opt, out, err);
  if (st != RS_AF_OK)
    rs_af_fit_clear(out);
  return st;
}

bool rs_af_motor_has_step(const rs_af_motor_log *log, const rs_af_motor_options *opt) {
  rs_af_motor_options defaults;
  if (!opt) {
    rs_af_motor_options_init(&defaults);
    opt = &defaults;
  }
  rs_af_resolved r;
  rs_af_resolve(opt, &r);
  rs_af_level *lv;
  size_t n = rs_af_levels(log, r.level_tol, &lv);
  bool found = false;
  for (size_t j = 1; j < n && !found; j++)
    found = fabs(lv[j].sigma - lv[j - 1].sigma) >= r.min_step;
  free(lv);
  return found;
}

size_t rs_af_motor_fit_many(const rs_af_motor_log *log, const rs_af_fit_kind *kinds, size_t nkinds,
                            const rs_af_motor_options *opt, rs_af_fit_run *runs) {
  rs_af_fit_kind chosen[RS_AF_FIT_KINDS];
  size_t n = 0;
  if (nkinds == 0) {
    bool quad = opt && opt->quadratic;
    chosen[n++] = RS_AF_FIT_SPEED;
    if (log->thrust)
      chosen[n++] = RS_AF_FIT_THRUST;
    if (log->torque)
      chosen[n++] = RS_AF_FIT_TORQUE;
    if (log->n && rs_af_motor_check(log, NULL) == RS_AF_OK && rs_af_motor_has_step(log, opt))
      chosen[n++] = RS_AF_FIT_STEP;
    if (quad)
      chosen[n++] = RS_AF_FIT_SPEED_DUTY;
    if (quad && log->thrust)
      chosen[n++] = RS_AF_FIT_THRUST_DUTY;
  } else {
    for (size_t i = 0; i < nkinds; i++) {
      bool dup = false;
      for (size_t j = 0; j < n; j++)
        dup |= chosen[j] == kinds[i];
      if (!dup && (unsigned)kinds[i] < RS_AF_FIT_KINDS)
        chosen[n++] = kinds[i];
    }
  }
  for (size_t i = 0; i < n; i++) {
    rs_error err;
    runs[i].kind = chosen[i];
    runs[i].status = rs_af_motor_fit(log, chosen[i], opt, &runs[i].fit, &err);
    runs[i].skipped =
        nkinds == 0 && chosen[i] == RS_AF_FIT_STEP &&
        (runs[i].status == RS_AF_ERR_NO_STEP || runs[i].status == RS_AF_ERR_NO_RESPONSE);
    snprintf(runs[i].reason, sizeof runs[i].reason, "%s", runs[i].status ? err.message : "");
  }
  return n;
}

void rs_af_fit_runs_clear(rs_af_fit_run *runs, size_t n) {
  for (size_t i = 0; i < n; i++)
    rs_af_fit_clear(&runs[i].fit);
}

/* ---- results ------------------------------------------------------------ */

double rs_af_fit_eval(const rs_af_fit *f, double x) {
  const double *p = f->value;
  switch (f->curve) {
  case RS_AF_CURVE_LINE: return p[0] * x + p[1];
  case RS_AF_CURVE_SQUARE: return p[0] * x * x;
  case RS_AF_CURVE_QUADRATIC: return (p[0] * x + p[1]) * x + p[2];
  case RS_AF_CURVE_STEP: {
    double u = x - p[4] - p[3];
    return u <= 0.0 ? p[0] : p[0] + (p[1] - p[0]) * (1.0 - exp(-u / p[2]));
  }
  case RS_AF_CURVE_NONE: break;
  }
  return NAN;
}

double rs_af_fit_param(const rs_af_fit *f, const char *name, double *se) {
  for (size_t j = 0; j < f->nparams; j++)
    if (f->name[j] && !strcmp(f->name[j], name)) {
      if (se)
        *se = f->se[j];
      return f->value[j];
    }
  if (se)
    *se = NAN;
  return NAN;
}

void rs_af_fit_clear(rs_af_fit *f) {
  if (!f)
    return;
  for (size_t i = 0; i < f->nsub; i++)
    rs_af_fit_clear(&f->sub[i]);
  free(f->sub);
  free(f->x);
  free(f->y);
  memset(f, 0, sizeof *f);
}

static const char *const kind_names[RS_AF_FIT_KINDS] = {
    "speed", "thrust", "torque", "step", "speed_duty", "thrust_duty",
};

const char *rs_af_fit_kind_name(rs_af_fit_kind k) {
  return (unsigned)k < RS_AF_FIT_KINDS ? kind_names[k] : "unknown";
}

bool rs_af_fit_kind_parse(const char *s, rs_af_fit_kind *out) {
  for (unsigned k = 0; k < RS_AF_FIT_KINDS; k++)
    if (!strcmp(s, kind_names[k])) {
      *out = (rs_af_fit_kind)k;
      return true;
    }
  return false;
}

/* ---- throttle units ----------------------------------------------------- */

rs_af_throttle_unit rs_af_throttle_detect(double max) {
  if (!isfinite(max) || max < 0.0)
    return RS_AF_THROTTLE_AUTO;
  if (max <= 1.0)
    return RS_AF_THROTTLE_FRACTION;
  if (max <= 100.0)
    return RS_AF_THROTTLE_PERCENT;
  if (max >= 800.0 && max <= 2500.0)
    return RS_AF_THROTTLE_US;
  return RS_AF_THROTTLE_AUTO;
}

double rs_af_throttle_to_fraction(double raw, rs_af_throttle_unit u) {
  switch (u) {
  case RS_AF_THROTTLE_PERCENT: return raw / 100.0;
  case RS_AF_THROTTLE_US: return (raw - 1000.0) / 1000.0;
  case RS_AF_THROTTLE_FRACTION:
  case RS_AF_THROTTLE_AUTO: break;
  }
  return raw;
}

double rs_af_throttle_from_fraction(double sigma, rs_af_throttle_unit u) {
  switch (u) {
  case RS_AF_THROTTLE_PERCENT: return sigma * 100.0;
  case RS_AF_THROTTLE_US: return 1000.0 + sigma * 1000.0;
  case RS_AF_THROTTLE_FRACTION:
  case RS_AF_THROTTLE_AUTO: break;
  }
  return sigma;
}

double rs_af_throttle_span_to_fraction(double span, rs_af_throttle_unit u) {
  return rs_af_throttle_to_fraction(span, u) - rs_af_throttle_to_fraction(0.0, u);
}

bool rs_af_throttle_unit_parse(const char *s, rs_af_throttle_unit *out) {
  static const struct {
    const char *name;
    rs_af_throttle_unit u;
  } names[] = {{"fraction", RS_AF_THROTTLE_FRACTION},
               {"percent", RS_AF_THROTTLE_PERCENT},
               {"%", RS_AF_THROTTLE_PERCENT},
               {"us", RS_AF_THROTTLE_US},
               {"auto", RS_AF_THROTTLE_AUTO}};
  for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
    if (!strcmp(s, names[i].name)) {
      *out = names[i].u;
      return true;
    }
  return false;
}

const char *rs_af_throttle_unit_name(rs_af_throttle_unit u) {
  switch (u) {
  case RS_AF_THROTTLE_FRACTION: return "fraction";
  case RS_AF_THROTTLE_PERCENT: return "percent";
  case RS_AF_THROTTLE_US: return "us";
  case RS_AF_THROTTLE_AUTO: break;
  }
  return "auto";
}
