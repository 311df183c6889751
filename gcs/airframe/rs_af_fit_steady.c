/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Steady-state fits: speed vs throttle, thrust and torque vs speed², and
 * the quadratic duty curves. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rs_maths.h"
#include "rs_af_private.h"

/* The throttle σ as the user logged it, for messages. */
static void fmt_throttle(const rs_af_motor_log *log, double sigma, char *buf, size_t cap) {
  switch (log->raw_unit) {
  case RS_AF_THROTTLE_PERCENT: snprintf(buf, cap, "%.4g %%", sigma * 100.0); break;
  case RS_AF_THROTTLE_US: snprintf(buf, cap, "%.4g us", 1000.0 + sigma * 1000.0); break;
  default: snprintf(buf, cap, "%.4g", sigma); break;
  }
}

typedef struct {
  double sigma;  /* throttle of the level */
  double sx, sy; /* sums of the fit's x-variable and y over the level */
  size_t n;
} level_sum;

static int cmp_level(const void *a, const void *b) {
  double x = ((const level_sum *)a)->sigma, y = ((const level_sum *)b)->sigma;
  return (x > y) - (x < y);
}

/* What each kind fits: names for messages and the result. */
typedef struct {
  const char *what; /* "speed", "thrust", ... in sentences */
  const char *x_label, *y_label;
  size_t k; /* parameters */
  rs_af_curve curve;
  const char *name[3], *unit[3];
} kind_info;

static const kind_info *info_of(rs_af_fit_kind kind) {
  static const kind_info speed = {"speed",          "throttle",         "omega [rad/s]",   2,
                                  RS_AF_CURVE_LINE, {"C_R", "omega_b"}, {"rad/s", "rad/s"}};
  static const kind_info thrust = {"thrust",           "omega [rad/s]", "thrust [N]",   1,
                                   RS_AF_CURVE_SQUARE, {"c_T"},         {"N/(rad/s)^2"}};
  static const kind_info torque = {"torque",           "omega [rad/s]", "torque [N m]",   1,
                                   RS_AF_CURVE_SQUARE, {"c_M"},         {"N m/(rad/s)^2"}};
  static const kind_info speed_duty = {"speed",     "throttle (as logged)", "omega [rad/s]",
                                       3,           RS_AF_CURVE_QUADRATIC,  {"a", "b", "c"},
                                       {"", "", ""}};
  static const kind_info thrust_duty = {"thrust",    "throttle (as logged)", "thrust [N]",
                                        3,           RS_AF_CURVE_QUADRATIC,  {"a", "b", "c"},
                                        {"", "", ""}};
  switch (kind) {
  case RS_AF_FIT_SPEED: return &speed;
  case RS_AF_FIT_THRUST: return &thrust;
  case RS_AF_FIT_TORQUE: return &torque;
  case RS_AF_FIT_SPEED_DUTY: return &speed_duty;
  case RS_AF_FIT_THRUST_DUTY: return &thrust_duty;
  case RS_AF_FIT_STEP: break;
  }
  return NULL;
}

/* Units of the duty-curve coefficients a, b, c for the log's throttle unit. */
static const char *const *duty_units(rs_af_fit_kind kind, rs_af_throttle_unit u) {
  static const char *const speed[4][3] = {
      {"rad/s", "rad/s", "rad/s"}, /* fraction (and auto) */
      {"rad/s", "rad/s", "rad/s"},
      {"rad/s/%^2", "rad/s/%", "rad/s"},
      {"rad/s/us^2", "rad/s/us", "rad/s"},
  };
  static const char *const thrust[4][3] = {
      {"N", "N", "N"},
      {"N", "N", "N"},
      {"N/%^2", "N/%", "N"},
      {"N/us^2", "N/us", "N"},
  };
  unsigned i = (unsigned)u < 4 ? (unsigned)u : 0;
  return kind == RS_AF_FIT_THRUST_DUTY ? thrust[i] : speed[i];
}

/* Least-squares slope of y on x over levels [0, n). */
static double level_slope(size_t n, const double *xm, const double *ym) {
  double mx = 0, my = 0, sxx = 0, sxy = 0;
  for (size_t i = 0; i < n; i++) {
    mx += xm[i];
    my += ym[i];
  }
  mx /= (double)n;
  my /= (double)n;
  for (size_t i = 0; i < n; i++) {
    sxx += (xm[i] - mx) * (xm[i] - mx);
    sxy += (xm[i] - mx) * (ym[i] - my);
  }
  return sxx > 0 ? sxy / sxx : NAN;
}

/* One steady fit's working state, passed along its steps. */
typedef struct {
  const rs_af_motor_log *log;
  rs_af_fit_kind kind;
  const kind_info *ki;
  bool duty;        /* a duty curve: fitted on the throttle as logged */
  const double *yv; /* the fitted column */
  rs_af_resolved r; /* the options with their defaults */
  rs_af_level *lv;  /* the log's throttle levels */
  size_t nlv;
  double spin;        /* speed above which the motor counts as turning */
  double lo, hi;      /* the throttle window */
  char a[32], b[32];  /* lo and hi as logged, for messages */
  double *x, *y, *ps; /* the points and each one's level throttle */
  size_t n;
  level_sum *ls; /* per-level sums, revisited levels merged into the first */
  size_t nls, levels;
  rs_lsq fit;
} steady;

/* The column the kind fits against the throttle or the speed. */
static rs_af_status fitted_column(steady *s, rs_error *err) {
  const rs_af_motor_log *log = s->log;
  s->yv = log->omega;
  if (s->kind == RS_AF_FIT_THRUST || s->kind == RS_AF_FIT_THRUST_DUTY) {
    s->yv = log->thrust;
    if (!s->yv)
      return rs_af_fail(err, RS_AF_ERR_MISSING,
                        "the log has no thrust column: the thrust fit needs thrust measured on "
                        "the rig (in N, or scale grams)");
  } else if (s->kind == RS_AF_FIT_TORQUE) {
    s->yv = log->torque;
    if (!s->yv)
      return rs_af_fail(err, RS_AF_ERR_MISSING,
                        "the log has no torque column: the torque fit needs the reaction torque "
                        "(in N m, or scale grams with the rig's lever arm)");
  }
  return RS_AF_OK;
}

/* The throttle window: the levels above zero with the motor turning once
 * settled, unless the options set its ends. */
static rs_af_status throttle_window(steady *s, const rs_af_motor_options *opt, rs_error *err) {
  const rs_af_motor_log *log = s->log;
  double lo = INFINITY, hi = -INFINITY;
  size_t settled_total = 0;
  for (size_t j = 0; j < s->nlv; j++) {
    const rs_af_level *l = &s->lv[j];
    if (l->sigma <= s->r.level_tol)
      continue;
    double t0 = log->t[l->begin];
    size_t turning = 0, settled = 0;
    for (size_t i = l->begin; i < l->end; i++)
      if (log->t[i] - t0 >= s->r.settle_s) {
        settled++;
        turning += log->omega[i] > s->spin;
      }
    settled_total += settled;
    if (settled > 0 && 2 * turning > settled) {
      lo = fmin(lo, l->sigma);
      hi = fmax(hi, l->sigma);
    }
  }
  if (!isnan(opt->low))
    lo = opt->low;
  if (!isnan(opt->high))
    hi = opt->high;
  if (!(lo <= hi)) {
    if (settled_total == 0)
      return rs_af_fail(err, RS_AF_ERR_TOO_FEW,
                        "no throttle level is held longer than the settling time (%.3g s): hold "
                        "each level longer, or lower the settling time",
                        s->r.settle_s);
    return rs_af_fail(err, RS_AF_ERR_TOO_FEW,
                      "the motor does not turn at any non-zero throttle level of the log; check "
                      "the speed column");
  }
  s->lo = lo;
  s->hi = hi;
  fmt_throttle(log, lo, s->a, sizeof s->a);
  fmt_throttle(log, hi, s->b, sizeof s->b);
  return RS_AF_OK;
}

/* Revisited levels merged into one, sorted by throttle: s->levels of them. */
static void merge_levels(steady *s) {
  s->levels = 0;
  if (s->nls == 0)
    return;
  level_sum *ls = s->ls;
  qsort(ls, s->nls, sizeof *ls, cmp_level);
  size_t m = 0;
  for (size_t j = 1; j < s->nls; j++) {
    if (ls[j].sigma - ls[m].sigma <= s->r.level_tol) {
      ls[m].sx += ls[j].sx;
      ls[m].sy += ls[j].sy;
      ls[m].n += ls[j].n;
    } else {
      ls[++m] = ls[j];
    }
  }
  s->levels = m + 1;
}

/* The settled samples with the motor turning in the window as points (x, y),
 * and their sums per level. */
static rs_af_status gather_points(steady *s, rs_error *err) {
  const rs_af_motor_log *log = s->log;
  const double *raw = log->throttle_raw ? log->throttle_raw : log->throttle;
  s->x = malloc(log->n * sizeof *s->x);
  s->y = malloc(log->n * sizeof *s->y);
  s->ps = malloc(log->n * sizeof *s->ps);
  s->ls = malloc(s->nlv * sizeof *s->ls);
  if (!s->x || !s->y || !s->ps || !s->ls)
    return rs_af_fail(err, RS_AF_ERR_NO_MEMORY, "out of memory");
  size_t n = 0, nls = 0;
  for (size_t j = 0; j < s->nlv; j++) {
    const rs_af_level *l = &s->lv[j];
    if (l->sigma <= s->r.level_tol || l->sigma < s->lo - 1e-9 || l->sigma > s->hi + 1e-9)
      continue;
    double t0 = log->t[l->begin];
    level_sum sum = {l->sigma, 0, 0, 0};
    for (size_t i = l->begin; i < l->end; i++) {
      if (log->t[i] - t0 < s->r.settle_s || !(log->omega[i] > s->spin))
        continue;
      double xi, ui; /* the point's x, and the fit's x-variable */
      switch (s->kind) {
      case RS_AF_FIT_SPEED:
        xi = log->throttle[i];
        ui = xi;
        break;
      case RS_AF_FIT_THRUST:
      case RS_AF_FIT_TORQUE:
        xi = log->omega[i];
        ui = xi * xi;
        break;
      default:
        xi = raw[i];
        ui = xi;
        break;
      }
      s->x[n] = xi;
      s->y[n] = s->yv[i];
      s->ps[n] = l->sigma;
      sum.sx += ui;
      sum.sy += s->y[n];
      sum.n++;
      n++;
    }
    if (sum.n)
      s->ls[nls++] = sum;
  }
  s->n = n;
  s->nls = nls;
  merge_levels(s);
  return RS_AF_OK;
}

/* Enough points on enough levels for the kind's parameters. */
static rs_af_status enough_points(const steady *s, rs_error *err) {
  const kind_info *ki = s->ki;
  size_t need_levels = ki->k == 3 ? 3 : 2;
  if (s->n == 0)
    return rs_af_fail(err, RS_AF_ERR_TOO_FEW,
                      "no steady samples with the motor turning in the throttle window %s..%s; "
                      "widen the window or hold each level longer than %.3g s",
                      s->a, s->b, s->r.settle_s);
  if (s->levels < need_levels) {
    char list[80] = "", one[32];
    for (size_t j = 0; j < s->levels; j++) {
      fmt_throttle(s->log, s->ls[j].sigma, one, sizeof one);
      size_t used = strlen(list);
      snprintf(list + used, sizeof list - used, "%s%s", j ? ", " : "", one);
    }
    return rs_af_fail(err, RS_AF_ERR_ONE_LEVEL,
                      "only %zu throttle level%s (%s) in the window %s..%s: the %s%s fit needs at "
                      "least %zu; log more levels or widen the window",
                      s->levels, s->levels == 1 ? "" : "s", list, s->a, s->b, ki->what,
                      s->duty ? " duty-curve" : "", need_levels);
  }
  if (s->n < ki->k + 4)
    return rs_af_fail(err, RS_AF_ERR_TOO_FEW,
                      "only %zu steady samples in the window %s..%s: the %s fit needs at least %zu",
                      s->n, s->a, s->b, ki->what, ki->k + 4);
  return RS_AF_OK;
}

/* Clipping: the largest reading repeated exactly at two or more levels
 * (a sensor or an ADC at the end of its range). Reorders s->ps. */
static rs_af_status not_clipped(steady *s, rs_error *err) {
  double ymax = -INFINITY;
  for (size_t i = 0; i < s->n; i++)
    ymax = fmax(ymax, s->y[i]);
  size_t at_max = 0;
  for (size_t i = 0; i < s->n; i++)
    if (s->y[i] == ymax)
      s->ps[at_max++] = s->ps[i];
  if (at_max >= 3 && rs_af_distinct(s->ps, at_max, s->r.level_tol) >= 2) {
    double smin = INFINITY;
    for (size_t i = 0; i < at_max; i++)
      smin = fmin(smin, s->ps[i]);
    char t1[32];
    fmt_throttle(s->log, smin, t1, sizeof t1);
    return rs_af_fail(err, RS_AF_ERR_SATURATED,
                      "the %s reads exactly %.6g at %zu samples on several throttle levels from "
                      "%s up: the sensor clips there; set the high cut-off below %s or use a "
                      "larger sensor range",
                      s->ki->what, ymax, at_max, t1, t1);
  }
  return RS_AF_OK;
}

/* Saturation: the top level's rise, on the level means, under 0.3 times the
 * slope over the levels below it (the motor, the ESC or the sensor at its
 * limit). Not for the duty curves: a parabola may bend by itself. */
static rs_af_status top_still_rising(const steady *s, rs_error *err) {
  size_t levels = s->levels;
  if (s->duty || levels < 3)
    return RS_AF_OK;
  double *xm = malloc(2 * levels * sizeof *xm), *ym = xm + levels;
  if (!xm)
    return rs_af_fail(err, RS_AF_ERR_NO_MEMORY, "out of memory");
  for (size_t j = 0; j < levels; j++) {
    xm[j] = s->ls[j].sx / (double)s->ls[j].n;
    ym[j] = s->ls[j].sy / (double)s->ls[j].n;
  }
  double s_rest = level_slope(levels - 1, xm, ym);
  double dx = xm[levels - 1] - xm[levels - 2];
  double s_top = dx != 0.0 ? (ym[levels - 1] - ym[levels - 2]) / dx : NAN;
  rs_af_status st = RS_AF_OK;
  if (s_rest > 0.0 && !(s_top >= 0.3 * s_rest)) {
    char t1[32], t2[32];
    fmt_throttle(s->log, s->ls[levels - 2].sigma, t1, sizeof t1);
    fmt_throttle(s->log, s->ls[levels - 1].sigma, t2, sizeof t2);
    st = rs_af_fail(err, RS_AF_ERR_SATURATED,
                    "the %s stops rising between throttle %s and %s (%.4g -> %.4g): the "
                    "motor, the ESC or the sensor saturates; set the high cut-off below %s",
                    s->ki->what, t1, t2, ym[levels - 2], ym[levels - 1], t2);
  }
  free(xm);
  return st;
}

/* The least-squares fit of the kind's curve to the points. */
static rs_af_status fit_curve(steady *s, rs_error *err) {
  size_t n = s->n;
  double *uu = malloc(n * sizeof *uu);
  if (!uu)
    return rs_af_fail(err, RS_AF_ERR_NO_MEMORY, "out of memory");
  rs_lsq_status ls_st;
  switch (s->kind) {
  case RS_AF_FIT_SPEED: ls_st = rs_lsq_line(&s->fit, s->x, s->y, n); break;
  case RS_AF_FIT_THRUST:
  case RS_AF_FIT_TORQUE:
    for (size_t i = 0; i < n; i++)
      uu[i] = s->x[i] * s->x[i];
    ls_st = rs_lsq_proportional(&s->fit, uu, s->y, n);
    break;
  default: ls_st = rs_lsq_quadratic(&s->fit, s->x, s->y, n); break;
  }
  free(uu);
  if (ls_st != RS_LSQ_OK)
    return rs_af_fail(err, RS_AF_ERR_BAD_FIT, "the %s fit failed: %s", s->ki->what,
                      rs_lsq_status_phrase(ls_st));
  return RS_AF_OK;
}

/* A speed or a load that falls as the motor speeds up is a column mistake
 * (wrong pairing, reversed sign), not a motor. Not for the duty curves,
 * whose leading coefficient may have either sign. */
static rs_af_status slope_positive(const steady *s, rs_error *err) {
  const kind_info *ki = s->ki;
  if (ki->k >= 3 || s->fit.p[0] > 0.0)
    return RS_AF_OK;
  if (s->kind == RS_AF_FIT_SPEED)
    return rs_af_fail(err, RS_AF_ERR_BAD_FIT,
                      "the speed falls as the throttle rises (C_R = %.4g rad/s): check that the "
                      "throttle and speed columns belong together",
                      s->fit.p[0]);
  return rs_af_fail(err, RS_AF_ERR_BAD_FIT,
                    "the %s falls as the speed rises (%s = %.4g): the reading's sign is "
                    "reversed; negate the %s column (or read the scale on the other side)",
                    ki->what, ki->name[0], s->fit.p[0], ki->what);
}

/* The fit as the result; out takes the points. */
static void fill_fit(steady *s, rs_af_fit *out) {
  const kind_info *ki = s->ki;
  out->kind = s->kind;
  out->curve = ki->curve;
  out->nparams = ki->k;
  const char *const *units = s->duty ? duty_units(s->kind, s->log->raw_unit) : ki->unit;
  for (size_t j = 0; j < ki->k; j++) {
    out->name[j] = ki->name[j];
    out->unit[j] = units[j];
    out->value[j] = s->fit.p[j];
    out->se[j] = s->fit.se[j];
  }
  out->r2 = s->fit.r2;
  out->rms = s->fit.rms;
  out->npoints = s->n;
  out->levels = s->levels;
  out->low = s->lo;
  out->high = s->hi;
  out->x = s->x;
  out->y = s->y;
  s->x = s->y = NULL;
  out->x_label = ki->x_label;
  out->y_label = ki->y_label;
}

rs_af_status rs_af_fit_steady(const rs_af_motor_log *log, rs_af_fit_kind kind,
                              const rs_af_motor_options *opt, rs_af_fit *out, rs_error *err) {
  steady s = {.log = log, .kind = kind, .ki = info_of(kind)};
  if (!s.ki)
    return rs_af_fail(err, RS_AF_ERR_OPTION, "unknown steady fit kind %d", (int)kind);
  s.duty = kind == RS_AF_FIT_SPEED_DUTY || kind == RS_AF_FIT_THRUST_DUTY;
  rs_af_status st = fitted_column(&s, err);
  if (st != RS_AF_OK)
    return st;
  rs_af_resolve(opt, &s.r);
  s.nlv = rs_af_levels(log, s.r.level_tol, &s.lv);
  if (s.nlv == 0)
    return rs_af_fail(err, RS_AF_ERR_NO_MEMORY, "out of memory");
  s.spin = RS_AF_SPIN_FRACTION * rs_af_top_speed(log);

  st = throttle_window(&s, opt, err);
  if (st == RS_AF_OK)
    st = gather_points(&s, err);
  if (st == RS_AF_OK)
    st = enough_points(&s, err);
  if (st == RS_AF_OK)
    st = not_clipped(&s, err);
  if (st == RS_AF_OK)
    st = top_still_rising(&s, err);
  if (st == RS_AF_OK)
    st = fit_curve(&s, err);
  if (st == RS_AF_OK)
    st = slope_positive(&s, err);
  if (st == RS_AF_OK)
    fill_fit(&s, out);
  free(s.lv);
  free(s.ls);
  free(s.ps);
  free(s.x);
  free(s.y);
  return st;
}
