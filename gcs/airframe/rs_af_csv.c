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

  char header[200];
  header_list(r, header, sizeof header);
  bool has[NCOL];
  for (size_t c = 0; c < NCOL; c++)
    has[c] = rs_csv_has(r, c);
  rs_af_status st = RS_AF_OK;
  if (has[C_RPM] && has[C_OMEGA])
    st = rs_af_fail(err, RS_AF_ERR_MISSING,
                    "the header has both rpm and omega: keep one speed column");
  else if (!has[C_RPM] && !has[C_OMEGA])
    st = rs_af_fail(
        err, RS_AF_ERR_MISSING,
        "the log needs a speed column, rpm [rev/min] or omega [rad/s]; the header has: %s", header);
  else if (has[C_THRUST] && has[C_THRUST_G])
    st = rs_af_fail(err, RS_AF_ERR_MISSING, "the header has both thrust and thrust_g: keep one");
  else if (has[C_TORQUE] && has[C_TORQUE_G])
    st = rs_af_fail(err, RS_AF_ERR_MISSING, "the header has both torque and torque_g: keep one");
  else if (has[C_TORQUE_G] && !(opt->torque_arm > 0.0))
    st = rs_af_fail(err, RS_AF_ERR_OPTION,
                    "torque_g holds scale grams: give the torque rig's lever arm L in metres "
                    "(the distance from the motor axis to the point pressing on the scale)");
  else if (has[C_THRUST] && !isnan(opt->thrust_b))
    st = rs_af_fail(err, RS_AF_ERR_OPTION,
                    "the thrust lever (b, h) applies to scale grams: name the column thrust_g");
  else if (!isnan(opt->thrust_b) != !isnan(opt->thrust_h) ||
           (!isnan(opt->thrust_b) && !(opt->thrust_b > 0.0 && opt->thrust_h > 0.0)))
    st = rs_af_fail(err, RS_AF_ERR_OPTION,
                    "the thrust lever needs both b and h, positive, in metres");
  if (st != RS_AF_OK) {
    rs_csv_close(r);
    return st;
  }

  /* rows into growing columns: t, throttle (σ), omega, thrust, torque, raw throttle */
  size_t cap = 1024, n = 0;
  double *col[6] = {0};
  unsigned long *lines = malloc(cap * sizeof *lines);
  for (int c = 0; c < 6; c++)
    col[c] = malloc(cap * sizeof(double));
  double v[NCOL];
  int got;
  bool oom = !lines;
  for (int c = 0; c < 6; c++)
    oom |= !col[c];
  while (!oom && (got = rs_csv_next(r, v, &ce)) == 1) {
    if (n == cap) {
      cap *= 2;
      unsigned long *nl = realloc(lines, cap * sizeof *lines);
      if (nl)
        lines = nl;
      oom |= !nl;
      for (int c = 0; c < 6 && !oom; c++) {
        double *g = realloc(col[c], cap * sizeof(double));
        if (g)
          col[c] = g;
        oom |= !g;
      }
      if (oom)
        break;
    }
    lines[n] = rs_csv_line(r);
    col[0][n] = v[C_T];
    col[5][n] = v[C_THROTTLE];
    col[2][n] = has[C_RPM] ? v[C_RPM] * (2.0 * 3.14159265358979323846 / 60.0) : v[C_OMEGA];
    col[3][n] = has[C_THRUST]     ? v[C_THRUST]
                : has[C_THRUST_G] ? v[C_THRUST_G] * 1e-3 * RS_AF_G0 *
                                        (isnan(opt->thrust_b) ? 1.0 : opt->thrust_b / opt->thrust_h)
                                  : NAN;
    col[4][n] = has[C_TORQUE]     ? v[C_TORQUE]
                : has[C_TORQUE_G] ? v[C_TORQUE_G] * 1e-3 * RS_AF_G0 * opt->torque_arm
                                  : NAN;
    n++;
  }
  if (oom)
    st = rs_af_fail(err, RS_AF_ERR_NO_MEMORY, "out of memory reading the log");
  else if (got < 0)
    st = rs_af_fail_text(err, RS_AF_ERR_NOT_FINITE, &ce, NULL);
  else if (n == 0)
    st = rs_af_fail(err, RS_AF_ERR_TOO_FEW, "the log has a header but no rows");
  rs_csv_close(r);

  rs_af_throttle_unit unit = opt->throttle_unit;
  if (st == RS_AF_OK && unit == RS_AF_THROTTLE_AUTO) {
    double mx = -INFINITY;
    for (size_t i = 0; i < n; i++)
      mx = fmax(mx, col[5][i]);
    unit = rs_af_throttle_detect(mx);
    if (unit == RS_AF_THROTTLE_AUTO)
      st = rs_af_fail(err, RS_AF_ERR_RANGE,
                      "cannot tell the throttle unit from its largest value %.6g (fraction up to "
                      "1, percent up to 100, pulse width 800..2500 us): give the unit",
                      mx);
  }
  if (st != RS_AF_OK) {
    free(lines);
    for (int c = 0; c < 6; c++)
      free(col[c]);
    return st;
  }
  for (size_t i = 0; i < n; i++)
    col[1][i] = rs_af_throttle_to_fraction(col[5][i], unit);

  /* one block for all columns, so the log is freed in one go */
  double *store = malloc(6 * n * sizeof *store);
  if (!store) {
    free(lines);
    for (int c = 0; c < 6; c++)
      free(col[c]);
    return rs_af_fail(err, RS_AF_ERR_NO_MEMORY, "out of memory reading the log");
  }
  for (int c = 0; c < 6; c++) {
    memcpy(store + (size_t)c * n, col[c], n * sizeof *store);
    free(col[c]);
  }
  out->store = store;
  out->lines = lines;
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
  log->line = lines;
  return RS_AF_OK;
}
