/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Motor-test CSV to an rs_af_motor_log (columns by header name). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rs_af_io.h"
#include "rs_af_private.h"
#include "rs_csv.h"

void rs_af_csv_options_init(rs_af_csv_options *o) {
  o->throttle_unit = RS_AF_THROTTLE_AUTO;
  o->thrust_b = NAN;
  o->thrust_h = NAN;
  o->torque_arm = NAN;
}

void rs_af_motor_data_free(rs_af_motor_data *d) {
  free(d->store);
  free(d->lines);
  memset(d, 0, sizeof *d);
}

enum { C_T, C_THROTTLE, C_RPM, C_OMEGA, C_THRUST, C_THRUST_G, C_TORQUE, C_TORQUE_G, NCOL };
static const rs_csv_column columns[NCOL] = {
    {"t", RS_CSV_REQUIRED},
    {"throttle", RS_CSV_REQUIRED},
    {"rpm", 0},
    {"omega", 0},
    {"thrust", 0},
    {"thrust_g", 0},
    {"torque", 0},
    {"torque_g", 0},
};

static void header_list(const rs_csv_reader *r, char *buf, size_t cap) {
  size_t used = 0;
  buf[0] = '\0';
  for (size_t k = 0; k < rs_csv_header_count(r) && used + 1 < cap; k++) {
    int w = snprintf(buf + used, cap - used, "%s%s", k ? ", " : "", rs_csv_header_name(r, k));
    if (w < 0)
      break;
    used += (size_t)w;
  }
}

/* The header's columns against each other and the options. */
static rs_af_status check_columns(const rs_csv_reader *r, const bool *has,
                                  const rs_af_csv_options *opt, rs_error *err) {
  char header[200];
  header_list(r, header, sizeof header);
  if (has[C_RPM] && has[C_OMEGA])
    return rs_af_fail(err, RS_AF_ERR_MISSING,
                      "the header has both rpm and omega: keep one speed column");
  if (!has[C_RPM] && !has[C_OMEGA])
    return rs_af_fail(
        err, RS_AF_ERR_MISSING,
        "the log needs a speed column, rpm [rev/min] or omega [rad/s]; the header has: %s", header);
  if (has[C_THRUST] && has[C_THRUST_G])
    return rs_af_fail(err, RS_AF_ERR_MISSING, "the header has both thrust and thrust_g: keep one");
  if (has[C_TORQUE] && has[C_TORQUE_G])
    return rs_af_fail(err, RS_AF_ERR_MISSING, "the header has both torque and torque_g: keep one");
  if (has[C_TORQUE_G] && !(opt->torque_arm > 0.0))
    return rs_af_fail(err, RS_AF_ERR_OPTION,
                      "torque_g holds scale grams: give the torque rig's lever arm L in metres "
                      "(the distance from the motor axis to the point pressing on the scale)");
  if (has[C_THRUST] && !isnan(opt->thrust_b))
    return rs_af_fail(err, RS_AF_ERR_OPTION,
                      "the thrust lever (b, h) applies to scale grams: name the column thrust_g");
  if (!isnan(opt->thrust_b) != !isnan(opt->thrust_h) ||
      (!isnan(opt->thrust_b) && !(opt->thrust_b > 0.0 && opt->thrust_h > 0.0)))
    return rs_af_fail(err, RS_AF_ERR_OPTION,
                      "the thrust lever needs both b and h, positive, in metres");
  return RS_AF_OK;
}

/* The rows in growing columns: t, throttle (σ), omega, thrust, torque, raw
 * throttle, in SI units, with each row's input line. */
typedef struct {
  size_t n, cap;
  double *col[6];
  unsigned long *lines;
} rows;

static void rows_free(rows *w) {
  free(w->lines);
  for (int c = 0; c < 6; c++)
    free(w->col[c]);
}

static bool rows_init(rows *w) {
  w->n = 0;
  w->cap = 1024;
  w->lines = malloc(w->cap * sizeof *w->lines);
  bool ok = w->lines != NULL;
  for (int c = 0; c < 6; c++) {
    w->col[c] = malloc(w->cap * sizeof(double));
    ok &= w->col[c] != NULL;
  }
  return ok;
}

/* Room for twice as many rows; false (the old blocks kept) when out of memory. */
static bool rows_grow(rows *w) {
  w->cap *= 2;
  unsigned long *nl = realloc(w->lines, w->cap * sizeof *w->lines);
  if (!nl)
    return false;
  w->lines = nl;
  for (int c = 0; c < 6; c++) {
    double *g = realloc(w->col[c], w->cap * sizeof(double));
    if (!g)
      return false;
    w->col[c] = g;
  }
  return true;
}

/* The CSV's rows into w, converted: rpm to rad/s, scale grams to N and N m
 * through the rig's levers. */
static rs_af_status read_rows(rs_csv_reader *r, const bool *has, const rs_af_csv_options *opt,
                              rows *w, rs_error *err) {
  rs_error ce;
  double v[NCOL];
  int got = 0;
  bool oom = !rows_init(w);
  while (!oom && (got = rs_csv_next(r, v, &ce)) == 1) {
    if (w->n == w->cap && !rows_grow(w)) {
      oom = true;
      break;
    }
    size_t n = w->n;
    w->lines[n] = rs_csv_line(r);
    w->col[0][n] = v[C_T];
    w->col[5][n] = v[C_THROTTLE];
    w->col[2][n] = has[C_RPM] ? v[C_RPM] * (2.0 * 3.14159265358979323846 / 60.0) : v[C_OMEGA];
    w->col[3][n] = has[C_THRUST] ? v[C_THRUST]
                   : has[C_THRUST_G]
                       ? v[C_THRUST_G] * 1e-3 * RS_AF_G0 *
                             (isnan(opt->thrust_b) ? 1.0 : opt->thrust_b / opt->thrust_h)
                       : NAN;
    w->col[4][n] = has[C_TORQUE]     ? v[C_TORQUE]
                   : has[C_TORQUE_G] ? v[C_TORQUE_G] * 1e-3 * RS_AF_G0 * opt->torque_arm
                                     : NAN;
    w->n++;
  }
  if (oom)
    return rs_af_fail(err, RS_AF_ERR_NO_MEMORY, "out of memory reading the log");
  if (got < 0)
    return rs_af_fail_text(err, RS_AF_ERR_NOT_FINITE, &ce, NULL);
  if (w->n == 0)
    return rs_af_fail(err, RS_AF_ERR_TOO_FEW, "the log has a header but no rows");
  return RS_AF_OK;
}

/* The options' throttle unit, else the one the largest throttle implies. */
static rs_af_status throttle_unit(const rs_af_csv_options *opt, const rows *w,
                                  rs_af_throttle_unit *unit, rs_error *err) {
  *unit = opt->throttle_unit;
  if (*unit != RS_AF_THROTTLE_AUTO)
    return RS_AF_OK;
  double mx = -INFINITY;
  for (size_t i = 0; i < w->n; i++)
    mx = fmax(mx, w->col[5][i]);
  *unit = rs_af_throttle_detect(mx);
  if (*unit == RS_AF_THROTTLE_AUTO)
    return rs_af_fail(err, RS_AF_ERR_RANGE,
                      "cannot tell the throttle unit from its largest value %.6g (fraction up to "
                      "1, percent up to 100, pulse width 800..2500 us): give the unit",
                      mx);
  return RS_AF_OK;
}

/* The columns as out's log, in one block so the log is freed in one go;
 * out takes w's lines. */
static rs_af_status pack(rows *w, const bool *has, rs_af_throttle_unit unit, rs_af_motor_data *out,
                         rs_error *err) {
  size_t n = w->n;
  double *store = malloc(6 * n * sizeof *store);
  if (!store)
    return rs_af_fail(err, RS_AF_ERR_NO_MEMORY, "out of memory reading the log");
  for (int c = 0; c < 6; c++)
    memcpy(store + (size_t)c * n, w->col[c], n * sizeof *store);
  out->store = store;
  out->lines = w->lines;
  w->lines = NULL;
  out->throttle_unit = unit;
  out->speed_column = has[C_RPM] ? "rpm" : "omega";
  out->thrust_column = has[C_THRUST] ? "thrust" : has[C_THRUST_G] ? "thrust_g" : NULL;
  out->torque_column = has[C_TORQUE] ? "torque" : has[C_TORQUE_G] ? "torque_g" : NULL;
  rs_af_motor_log *log = &out->log;
  log->n = n;
  log->t = store;
  log->throttle = store + n;
  log->omega = store + 2 * n;
  log->thrust = out->thrust_column ? store + 3 * n : NULL;
  log->torque = out->torque_column ? store + 4 * n : NULL;
  log->throttle_raw = store + 5 * n;
  log->raw_unit = unit;
  log->line = out->lines;
  return RS_AF_OK;
}

rs_af_status rs_af_motor_csv_parse(const char *text, size_t len, const rs_af_csv_options *opt,
                                   rs_af_motor_data *out, rs_error *err) {
  memset(out, 0, sizeof *out);
  rs_af_csv_options defaults;
  if (!opt) {
    rs_af_csv_options_init(&defaults);
    opt = &defaults;
  }
  rs_error ce;
  rs_csv_reader *r = rs_csv_open_text(text, len, columns, NCOL, &ce);
  if (!r)
    return rs_af_fail_text(err, RS_AF_ERR_MISSING, &ce, NULL);
  bool has[NCOL];
  for (size_t c = 0; c < NCOL; c++)
    has[c] = rs_csv_has(r, c);
  rows w = {0};
  rs_af_status st = check_columns(r, has, opt, err);
  if (st == RS_AF_OK)
    st = read_rows(r, has, opt, &w, err);
  rs_csv_close(r);
  rs_af_throttle_unit unit = RS_AF_THROTTLE_AUTO;
  if (st == RS_AF_OK)
    st = throttle_unit(opt, &w, &unit, err);
  if (st == RS_AF_OK) {
    for (size_t i = 0; i < w.n; i++)
      w.col[1][i] = rs_af_throttle_to_fraction(w.col[5][i], unit);
    st = pack(&w, has, unit, out, err);
  }
  rows_free(&w);
  return st;
}
