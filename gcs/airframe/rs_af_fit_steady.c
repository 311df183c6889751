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

rs_af_status rs_af_fit_steady(const rs_af_motor_log *log, rs_af_fit_kind kind,
                              const rs_af_motor_options *opt, rs_af_fit *out, rs_error *err) {
  const kind_info *ki = info_of(kind);
  if (!ki)
    return rs_af_fail(err, RS_AF_ERR_OPTION, "unknown steady fit kind %d", (int)kind);
  const double *yv = log->omega;
  if (kind == RS_AF_FIT_THRUST || kind == RS_AF_FIT_THRUST_DUTY) {
    yv = log->thrust;
    if (!yv)
      return rs_af_fail(err, RS_AF_ERR_MISSING,
                        "the log has no thrust column: the thrust fit needs thrust measured on "
                        "the rig (in N, or scale grams)");
  } else if (kind == RS_AF_FIT_TORQUE) {
    yv = log->torque;
    if (!yv)
      return rs_af_fail(err, RS_AF_ERR_MISSING,
                        "the log has no torque column: the torque fit needs the reaction torque "
                        "(in N m, or scale grams with the rig's lever arm)");
  }
  const double *raw = log->throttle_raw ? log->throttle_raw : log->throttle;
  bool duty = kind == RS_AF_FIT_SPEED_DUTY || kind == RS_AF_FIT_THRUST_DUTY;

  rs_af_resolved r;
  rs_af_resolve(opt, &r);
  rs_af_level *lv = NULL;
  size_t nlv = rs_af_levels(log, r.level_tol, &lv);
  if (nlv == 0)
    return rs_af_fail(err, RS_AF_ERR_NO_MEMORY, "out of memory");

  double spin = RS_AF_SPIN_FRACTION * rs_af_top_speed(log);

  /* Candidate levels: throttle above zero, the motor turning once settled. */
  double lo = INFINITY, hi = -INFINITY;
  size_t settled_total = 0;
  for (size_t j = 0; j < nlv; j++) {
    if (lv[j].sigma <= r.level_tol)
      continue;
    double t0 = log->t[lv[j].begin];
    size_t turning = 0, settled = 0;
    for (size_t i = lv[j].begin; i < lv[j].end; i++)
      if (log->t[i] - t0 >= r.settle_s) {
        settled++;
        turning += log->omega[i] > spin;
      }
    settled_total += settled;
    if (settled > 0 && 2 * turning > settled) {
      lo = fmin(lo, lv[j].sigma);
      hi = fmax(hi, lv[j].sigma);
    }
  }
  if (!isnan(opt->low))
    lo = opt->low;
  if (!isnan(opt->high))
    hi = opt->high;
  char a[32], b[32];
  if (!(lo <= hi)) {
    free(lv);
    if (settled_total == 0)
      return rs_af_fail(err, RS_AF_ERR_TOO_FEW,
                        "no throttle level is held longer than the settling time (%.3g s): hold "
                        "each level longer, or lower the settling time",
                        r.settle_s);
    return rs_af_fail(err, RS_AF_ERR_TOO_FEW,
                      "the motor does not turn at any non-zero throttle level of the log; check "
                      "the speed column");
  }

  /* Gather the points and per-level sums. */
  double *x = malloc(log->n * sizeof *x), *y = malloc(log->n * sizeof *y);
  double *u = malloc(log->n * sizeof *u), *ps = malloc(log->n * sizeof *ps);
  level_sum *ls = malloc(nlv * sizeof *ls);
  if (!x || !y || !u || !ps || !ls) {
    free(x);
    free(y);
    free(u);
    free(ps);
    free(ls);
    free(lv);
    return rs_af_fail(err, RS_AF_ERR_NO_MEMORY, "out of memory");
  }
  size_t n = 0, nls = 0;
  for (size_t j = 0; j < nlv; j++) {
    if (lv[j].sigma <= r.level_tol || lv[j].sigma < lo - 1e-9 || lv[j].sigma > hi + 1e-9)
      continue;
    double t0 = log->t[lv[j].begin];
    level_sum s = {lv[j].sigma, 0, 0, 0};
    for (size_t i = lv[j].begin; i < lv[j].end; i++) {
      if (log->t[i] - t0 < r.settle_s || !(log->omega[i] > spin))
        continue;
      double xi;
      switch (kind) {
      case RS_AF_FIT_SPEED:
        xi = log->throttle[i];
        u[n] = xi;
        break;
      case RS_AF_FIT_THRUST:
      case RS_AF_FIT_TORQUE:
        xi = log->omega[i];
        u[n] = xi * xi;
        break;
      default:
        xi = raw[i];
        u[n] = xi;
        break;
      }
      x[n] = xi;
      y[n] = yv[i];
      ps[n] = lv[j].sigma;
      s.sx += u[n];
      s.sy += y[n];
      s.n++;
      n++;
    }
    if (s.n)
      ls[nls++] = s;
  }
  free(lv);
  fmt_throttle(log, lo, a, sizeof a);
  fmt_throttle(log, hi, b, sizeof b);

  rs_af_status st = RS_AF_OK;
  size_t need_levels = ki->k == 3 ? 3 : 2;
  size_t levels = 0;
  if (nls > 0) { /* merge revisited levels, sorted by throttle */
    qsort(ls, nls, sizeof *ls, cmp_level);
    size_t m = 0;
    for (size_t j = 1; j < nls; j++) {
      if (ls[j].sigma - ls[m].sigma <= r.level_tol) {
        ls[m].sx += ls[j].sx;
        ls[m].sy += ls[j].sy;
        ls[m].n += ls[j].n;
      } else {
        ls[++m] = ls[j];
      }
    }
    levels = m + 1;
  }
  if (n == 0) {
    st = rs_af_fail(err, RS_AF_ERR_TOO_FEW,
                    "no steady samples with the motor turning in the throttle window %s..%s; "
                    "widen the window or hold each level longer than %.3g s",
                    a, b, r.settle_s);
  } else if (levels < need_levels) {
    char list[80] = "", one[32];
    for (size_t j = 0; j < levels; j++) {
      fmt_throttle(log, ls[j].sigma, one, sizeof one);
      size_t used = strlen(list);
      snprintf(list + used, sizeof list - used, "%s%s", j ? ", " : "", one);
    }
    st = rs_af_fail(err, RS_AF_ERR_ONE_LEVEL,
                    "only %zu throttle level%s (%s) in the window %s..%s: the %s%s fit needs at "
                    "least %zu; log more levels or widen the window",
                    levels, levels == 1 ? "" : "s", list, a, b, ki->what, duty ? " duty-curve" : "",
                    need_levels);
  } else if (n < ki->k + 4) {
    st = rs_af_fail(err, RS_AF_ERR_TOO_FEW,
                    "only %zu steady samples in the window %s..%s: the %s fit needs at least %zu",
                    n, a, b, ki->what, ki->k + 4);
  }

  /* Clipping: the largest reading repeated exactly at two or more levels
   * (a sensor or an ADC at the end of its range). */
  if (st == RS_AF_OK) {
    double ymax = -INFINITY;
    for (size_t i = 0; i < n; i++)
      ymax = fmax(ymax, y[i]);
    size_t at_max = 0;
    for (size_t i = 0; i < n; i++)
      if (y[i] == ymax)
        ps[at_max++] = ps[i];
    if (at_max >= 3 && rs_af_distinct(ps, at_max, r.level_tol) >= 2) {
      double smin = INFINITY;
      for (size_t i = 0; i < at_max; i++)
        smin = fmin(smin, ps[i]);
      char t1[32];
      fmt_throttle(log, smin, t1, sizeof t1);
      st = rs_af_fail(err, RS_AF_ERR_SATURATED,
                      "the %s reads exactly %.6g at %zu samples on several throttle levels from "
                      "%s up: the sensor clips there; set the high cut-off below %s or use a "
                      "larger sensor range",
                      ki->what, ymax, at_max, t1, t1);
    }
  }
  free(u);
  free(ps);

  /* The fit's x-variable and y per level, as means, for the saturation test. */
  if (st == RS_AF_OK && !duty && levels >= 3) {
    double *xm = malloc(2 * levels * sizeof *xm), *ym = xm + levels;
    if (!xm) {
      free(ls);
      free(x);
      free(y);
      return rs_af_fail(err, RS_AF_ERR_NO_MEMORY, "out of memory");
    }
    for (size_t j = 0; j < levels; j++) {
      xm[j] = ls[j].sx / (double)ls[j].n;
      ym[j] = ls[j].sy / (double)ls[j].n;
    }
    double s_rest = level_slope(levels - 1, xm, ym);
    double dx = xm[levels - 1] - xm[levels - 2];
    double s_top = dx != 0.0 ? (ym[levels - 1] - ym[levels - 2]) / dx : NAN;
    if (s_rest > 0.0 && !(s_top >= 0.3 * s_rest)) {
      char t1[32], t2[32];
      fmt_throttle(log, ls[levels - 2].sigma, t1, sizeof t1);
      fmt_throttle(log, ls[levels - 1].sigma, t2, sizeof t2);
      st = rs_af_fail(err, RS_AF_ERR_SATURATED,
                      "the %s stops rising between throttle %s and %s (%.4g -> %.4g): the "
                      "motor, the ESC or the sensor saturates; set the high cut-off below %s",
                      ki->what, t1, t2, ym[levels - 2], ym[levels - 1], t2);
    }
    free(xm);
  }
  free(ls);

  rs_lsq fit;
  if (st == RS_AF_OK) {
    rs_lsq_status ls_st;
    double *uu = malloc(n * sizeof *uu);
    if (!uu) {
      st = rs_af_fail(err, RS_AF_ERR_NO_MEMORY, "out of memory");
    } else {
      switch (kind) {
      case RS_AF_FIT_SPEED: ls_st = rs_lsq_line(&fit, x, y, n); break;
      case RS_AF_FIT_THRUST:
      case RS_AF_FIT_TORQUE:
        for (size_t i = 0; i < n; i++)
          uu[i] = x[i] * x[i];
        ls_st = rs_lsq_proportional(&fit, uu, y, n);
        break;
      default: ls_st = rs_lsq_quadratic(&fit, x, y, n); break;
      }
      free(uu);
      if (ls_st != RS_LSQ_OK)
        st = rs_af_fail(err, RS_AF_ERR_BAD_FIT, "the %s fit failed: %s", ki->what,
                        rs_lsq_status_phrase(ls_st));
    }
  }
  if (st == RS_AF_OK && ki->k < 3 && !(fit.p[0] > 0.0)) {
    if (kind == RS_AF_FIT_SPEED)
      st = rs_af_fail(err, RS_AF_ERR_BAD_FIT,
                      "the speed falls as the throttle rises (C_R = %.4g rad/s): check that the "
                      "throttle and speed columns belong together",
                      fit.p[0]);
    else
      st = rs_af_fail(err, RS_AF_ERR_BAD_FIT,
                      "the %s falls as the speed rises (%s = %.4g): the reading's sign is "
                      "reversed; negate the %s column (or read the scale on the other side)",
                      ki->what, ki->name[0], fit.p[0], ki->what);
  }
  if (st != RS_AF_OK) {
    free(x);
    free(y);
    return st;
  }

  out->kind = kind;
  out->curve = ki->curve;
  out->nparams = ki->k;
  const char *const *units = duty ? duty_units(kind, log->raw_unit) : ki->unit;
  for (size_t j = 0; j < ki->k; j++) {
    out->name[j] = ki->name[j];
    out->unit[j] = units[j];
    out->value[j] = fit.p[j];
    out->se[j] = fit.se[j];
  }
  out->r2 = fit.r2;
  out->rms = fit.rms;
  out->npoints = n;
  out->levels = levels;
  out->low = lo;
  out->high = hi;
  out->x = x;
  out->y = y;
  out->x_label = ki->x_label;
  out->y_label = ki->y_label;
  return RS_AF_OK;
}
