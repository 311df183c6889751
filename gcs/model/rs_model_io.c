/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs_model_io.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rs_compare.h"
#include "rs_csv.h"
#include "rs_num.h"
#include "rs_maths.h"

/* Each quantity under each of its spellings: ours, BROAD's, and the
 * session export's names with units. The export's delta angle (dthx_rad,
 * dt_s) covers the dt after t (t is a block's first sample); ours
 * (dtheta_x, dt) the dt before t. */
enum {
  Q_T,
  Q_GX,
  Q_GY,
  Q_GZ,
  Q_AX,
  Q_AY,
  Q_AZ,
  Q_MX,
  Q_MY,
  Q_MZ,
  Q_DX,
  Q_DY,
  Q_DZ,
  Q_DT,
  Q_EX,
  Q_EY,
  Q_EZ,
  Q_ET,
  Q_COUNT
};
#define SPELL_MAX 3
static const char *const spelling[Q_COUNT][SPELL_MAX] = {
    [Q_T] = {"t", "t_s"},
    [Q_GX] = {"gx", "gyr_x_rad_s", "gx_rad_s"},
    [Q_GY] = {"gy", "gyr_y_rad_s", "gy_rad_s"},
    [Q_GZ] = {"gz", "gyr_z_rad_s", "gz_rad_s"},
    [Q_AX] = {"ax", "acc_x_m_s2", "ax_m_s2"},
    [Q_AY] = {"ay", "acc_y_m_s2", "ay_m_s2"},
    [Q_AZ] = {"az", "acc_z_m_s2", "az_m_s2"},
    [Q_MX] = {"mx", "mag_x_uT", "mx_uT"},
    [Q_MY] = {"my", "mag_y_uT", "my_uT"},
    [Q_MZ] = {"mz", "mag_z_uT", "mz_uT"},
    [Q_DX] = {"dtheta_x"},
    [Q_DY] = {"dtheta_y"},
    [Q_DZ] = {"dtheta_z"},
    [Q_DT] = {"dt"},
    [Q_EX] = {"dthx_rad"},
    [Q_EY] = {"dthy_rad"},
    [Q_EZ] = {"dthz_rad"},
    [Q_ET] = {"dt_s"},
};

typedef struct {
  rs_csv_column cols[Q_COUNT * SPELL_MAX];
  int col[Q_COUNT][SPELL_MAX]; /* index into cols, -1 when unused */
  size_t n;
  int use[Q_COUNT]; /* the column read for each quantity, -1 absent */
} input_columns;

static void columns_init(input_columns *ic) {
  ic->n = 0;
  for (int q = 0; q < Q_COUNT; q++)
    for (int s = 0; s < SPELL_MAX; s++) {
      ic->col[q][s] = -1;
      if (!spelling[q][s])
        continue;
      bool optional_empty = (q >= Q_MX && q <= Q_MZ) || q >= Q_DX;
      ic->cols[ic->n].name = spelling[q][s];
      ic->cols[ic->n].flags = optional_empty ? RS_CSV_EMPTY_OK : 0;
      ic->col[q][s] = (int)ic->n++;
    }
}

/* Pick each quantity's spelling; a triple must use one spelling for all
 * three. Returns the first quantity of a half-given triple, or -1. */
static int columns_pick(input_columns *ic, const rs_csv_reader *r) {
  for (int q = 0; q < Q_COUNT; q++) {
    ic->use[q] = -1;
    for (int s = 0; s < SPELL_MAX && ic->use[q] < 0; s++)
      if (ic->col[q][s] >= 0 && rs_csv_has(r, (size_t)ic->col[q][s]))
        ic->use[q] = ic->col[q][s];
  }
  static const int triples[] = {Q_GX, Q_AX, Q_MX, Q_DX, Q_EX};
  for (size_t i = 0; i < sizeof triples / sizeof triples[0]; i++) {
    int q = triples[i], k = (ic->use[q] >= 0) + (ic->use[q + 1] >= 0) + (ic->use[q + 2] >= 0);
    if (k == 1 || k == 2)
      return q;
  }
  return -1;
}

void rs_model_input_free(rs_model_input *in) {
  free(in->s);
  free(in->line);
  memset(in, 0, sizeof *in);
}

static bool grow(void **p, size_t *cap, size_t n, size_t size) {
  if (n < *cap)
    return true;
  size_t nc = *cap ? *cap * 2 : 1024;
  void *q = realloc(*p, nc * size);
  if (!q)
    return false;
  *p = q;
  *cap = nc;
  return true;
}

/* A delta angle and its interval: all four given, or all empty. */
static int delta_angle(const double *v, const input_columns *ic, int q0, double d[3], double *dt) {
  int nan = 0;
  for (int k = 0; k < 4; k++)
    nan += isnan(v[ic->use[q0 + k]]);
  if (nan == 4)
    return 0;
  if (nan)
    return -1;
  for (int k = 0; k < 3; k++)
    d[k] = v[ic->use[q0 + k]];
  *dt = v[ic->use[q0 + 3]];
  return *dt > 0 ? 1 : -2;
}

/* The CSV reader's error as the caller's, with what was read before it. */
static bool pass_on(rs_error *err, const rs_error *ce, const char *what) {
  if (err) {
    *err = *ce;
    if (what)
      rs_error_prefix(err, "%s", what);
  }
  return false;
}

/* A refusal about the row r is on (its line goes into err as well as into
 * the message). */
static bool fail_row(rs_error *err, int code, const rs_csv_reader *r, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

static bool fail_row(rs_error *err, int code, const rs_csv_reader *r, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  rs_error_vset(err, code, fmt, ap);
  va_end(ap);
  if (err)
    err->line = rs_csv_line(r);
  return false;
}

bool rs_model_input_parse(const char *text, size_t len, const rs_axes *axes, rs_model_input *out,
                          rs_error *err) {
  memset(out, 0, sizeof *out);
  input_columns ic;
  columns_init(&ic);
  rs_error ce;
  rs_csv_reader *r = rs_csv_open_text(text, len, ic.cols, ic.n, &ce);
  if (!r)
    return pass_on(err, &ce, NULL);
  bool ok = false;
  int half = columns_pick(&ic, r);
  if (half >= 0) {
    rs_error_set(err, RS_ERR_MISSING, "input: the header has only some of %s,%s,%s: give all three",
                 spelling[half][0], spelling[half + 1][0], spelling[half + 2][0]);
    goto out;
  }
  bool own_d = ic.use[Q_DX] >= 0 && ic.use[Q_DT] >= 0;
  bool exp_d = !own_d && ic.use[Q_EX] >= 0 && ic.use[Q_ET] >= 0;
  bool gyro = ic.use[Q_GX] >= 0, acc = ic.use[Q_AX] >= 0, mag = ic.use[Q_MX] >= 0;
  if (ic.use[Q_T] < 0 || !acc || (!gyro && !own_d && !exp_d)) {
    fail_row(err, RS_ERR_MISSING, r,
             "input: the header (line %lu) needs t [s], ax,ay,az [m/s^2] and gx,gy,gz "
             "[rad/s] or dtheta_x,dtheta_y,dtheta_z [rad] with dt [s]; mx,my,mz [uT] "
             "are optional",
             rs_csv_line(r));
    goto out;
  }
  out->has_gyro = gyro;
  out->has_dangle = own_d || exp_d;
  out->has_mag = mag;
  size_t cap_s = 0, cap_l = 0;
  double v[Q_COUNT * SPELL_MAX];
  for (;;) {
    int st = rs_csv_next(r, v, &ce);
    if (st == 0)
      break;
    if (st < 0) {
      pass_on(err, &ce, NULL);
      goto out;
    }
    if (!grow((void **)&out->s, &cap_s, out->n, sizeof *out->s) ||
        !grow((void **)&out->line, &cap_l, out->n, sizeof *out->line)) {
      fail_row(err, RS_ERR_NO_MEMORY, r, "input: out of memory at line %lu", rs_csv_line(r));
      goto out;
    }
    rs_est_sample *s = &out->s[out->n];
    memset(s, 0, sizeof *s);
    s->t = v[ic.use[Q_T]];
    s->has_accel = true;
    for (int k = 0; k < 3; k++)
      s->accel[k] = v[ic.use[Q_AX + k]];
    if (gyro) {
      s->has_gyro = true;
      for (int k = 0; k < 3; k++)
        s->gyro[k] = v[ic.use[Q_GX + k]];
    }
    if (own_d || exp_d) {
      int q0 = own_d ? Q_DX : Q_EX;
      int got = delta_angle(v, &ic, q0, s->dangle, &s->dangle_dt);
      if (got == -1) {
        fail_row(err, RS_ERR_INVALID, r,
                 "input line %lu: %s,%s,%s,%s must be all given or all empty", rs_csv_line(r),
                 spelling[q0][0], spelling[q0 + 1][0], spelling[q0 + 2][0], spelling[q0 + 3][0]);
        goto out;
      }
      if (got == -2) {
        fail_row(err, RS_ERR_INVALID, r,
                 "input line %lu: column %s must be positive (the delta angle's "
                 "interval in seconds)",
                 rs_csv_line(r), spelling[q0 + 3][0]);
        goto out;
      }
      s->has_dangle = got == 1;
      if (s->has_dangle && exp_d)
        s->t += s->dangle_dt; /* the block ends dt after its first sample */
    }
    if (mag) {
      int nan = isnan(v[ic.use[Q_MX]]) + isnan(v[ic.use[Q_MY]]) + isnan(v[ic.use[Q_MZ]]);
      if (nan == 1 || nan == 2) {
        fail_row(err, RS_ERR_INVALID, r, "input line %lu: %s,%s,%s must be all given or all empty",
                 rs_csv_line(r), ic.cols[ic.use[Q_MX]].name, ic.cols[ic.use[Q_MY]].name,
                 ic.cols[ic.use[Q_MZ]].name);
        goto out;
      }
      if (!nan) {
        s->has_mag = true;
        for (int k = 0; k < 3; k++)
          s->mag[k] = v[ic.use[Q_MX + k]];
        out->n_mag++;
      }
    }
    /* the estimators integrate over t: a step back or a repeated time would
     * be scored as an instant (or as nothing at all) */
    if (!isfinite(s->t) || (out->n > 0 && !(s->t > out->s[out->n - 1].t))) {
      if (!isfinite(s->t))
        fail_row(err, RS_ERR_INVALID, r, "input line %lu: t is not a finite number",
                 rs_csv_line(r));
      else
        fail_row(err, RS_ERR_INVALID, r,
                 "input line %lu: time %.6g s does not follow the previous "
                 "row's %.6g s (line %lu); the samples must be in time order "
                 "without repeated times",
                 rs_csv_line(r), s->t, out->s[out->n - 1].t, out->line[out->n - 1]);
      goto out;
    }
    if (axes) {
      rs_axes_apply(axes, s->gyro, s->gyro);
      rs_axes_apply(axes, s->dangle, s->dangle);
      rs_axes_apply(axes, s->accel, s->accel);
      rs_axes_apply(axes, s->mag, s->mag);
    }
    out->line[out->n] = rs_csv_line(r);
    out->n++;
  }
  if (out->n == 0) {
    rs_error_set(err, RS_ERR_MISSING, "input: no data rows after the header");
    goto out;
  }
  ok = true;
out:
  rs_csv_close(r);
  if (!ok)
    rs_model_input_free(out);
  return ok;
}

/* ---- truth --------------------------------------------------------------- */

enum { T_T, T_TS, T_QW, T_QX, T_QY, T_QZ, T_OQW, T_OQX, T_OQY, T_OQZ, T_MOV, T_COUNT };
static const rs_csv_column truth_cols[T_COUNT] = {
    {"t", 0},
    {"t_s", 0},
    {"qw", RS_CSV_TEXT},
    {"qx", RS_CSV_TEXT},
    {"qy", RS_CSV_TEXT},
    {"qz", RS_CSV_TEXT},
    {"opt_qw", RS_CSV_TEXT},
    {"opt_qx", RS_CSV_TEXT},
    {"opt_qy", RS_CSV_TEXT},
    {"opt_qz", RS_CSV_TEXT},
    {"movement", RS_CSV_EMPTY_OK},
};

void rs_model_truth_free(rs_model_truth *tr) {
  free(tr->t);
  free(tr->q);
  free(tr->mask);
  memset(tr, 0, sizeof *tr);
}

/* A quaternion field: a number, or "nan"/empty for no truth. */
static bool q_field(const char *s, double *out) {
  size_t n = strlen(s);
  if (n == 0 || !strcmp(s, "nan") || !strcmp(s, "NaN") || !strcmp(s, "NAN")) {
    *out = NAN;
    return true;
  }
  return rs_num_parse(s, n, out) == RS_NUM_OK;
}

bool rs_model_truth_parse(const char *text, size_t len, bool truth_enu, rs_model_truth *out,
                          rs_error *err) {
  memset(out, 0, sizeof *out);
  rs_error ce;
  rs_csv_reader *r = rs_csv_open_text(text, len, truth_cols, T_COUNT, &ce);
  if (!r)
    return pass_on(err, &ce, "truth");
  bool ok = false;
  int ct = rs_csv_has(r, T_T) ? T_T : rs_csv_has(r, T_TS) ? T_TS : -1;
  int cq = -1;
  if (rs_csv_has(r, T_QW) && rs_csv_has(r, T_QX) && rs_csv_has(r, T_QY) && rs_csv_has(r, T_QZ))
    cq = T_QW;
  else if (rs_csv_has(r, T_OQW) && rs_csv_has(r, T_OQX) && rs_csv_has(r, T_OQY) &&
           rs_csv_has(r, T_OQZ))
    cq = T_OQW;
  if (ct < 0 || cq < 0) {
    rs_error_set(err, RS_ERR_MISSING,
                 "truth: the header needs t (or t_s) and qw,qx,qy,qz (or opt_qw,...)");
    goto out;
  }
  bool mov = rs_csv_has(r, T_MOV);
  size_t cap_t = 0, cap_q = 0, cap_m = 0;
  double v[T_COUNT];
  for (;;) {
    int st = rs_csv_next(r, v, &ce);
    if (st == 0)
      break;
    if (st < 0) {
      pass_on(err, &ce, "truth");
      goto out;
    }
    if (!grow((void **)&out->t, &cap_t, out->n, sizeof *out->t) ||
        !grow((void **)&out->q, &cap_q, out->n, sizeof *out->q) ||
        (mov && !grow((void **)&out->mask, &cap_m, out->n, sizeof *out->mask))) {
      fail_row(err, RS_ERR_NO_MEMORY, r, "truth: out of memory at line %lu", rs_csv_line(r));
      goto out;
    }
    double q[4];
    for (int k = 0; k < 4; k++)
      if (!q_field(rs_csv_text(r, (size_t)(cq + k)), &q[k])) {
        fail_row(err, RS_ERR_SYNTAX, r,
                 "truth line %lu, column %s: \"%s\" is not a number (nan or empty "
                 "mark a row without truth)",
                 rs_csv_line(r), truth_cols[cq + k].name, rs_csv_text(r, (size_t)(cq + k)));
        goto out;
      }
    if (out->n > 0 && !(v[ct] >= out->t[out->n - 1])) {
      fail_row(err, RS_ERR_INVALID, r,
               "truth line %lu: time goes back (%.6g after %.6g): sort the file by t",
               rs_csv_line(r), v[ct], out->t[out->n - 1]);
      goto out;
    }
    if (rs_q_finite(q)) {
      if (fabs(rs_q_norm(q) - 1.0) > 0.01) {
        fail_row(err, RS_ERR_INVALID, r, "truth line %lu: the quaternion's norm is %.4g, not 1",
                 rs_csv_line(r), rs_q_norm(q));
        goto out;
      }
      rs_q_normalize(q);
      if (truth_enu) {
        double n[4];
        rs_q_enu_to_ned(n, q);
        rs_q_copy(q, n);
      }
    }
    out->t[out->n] = v[ct];
    rs_q_copy(out->q[out->n], q);
    if (mov)
      out->mask[out->n] = v[T_MOV];
    out->n++;
  }
  if (out->n == 0) {
    rs_error_set(err, RS_ERR_MISSING, "truth: no data rows after the header");
    goto out;
  }
  ok = true;
out:
  rs_csv_close(r);
  if (!ok)
    rs_model_truth_free(out);
  return ok;
}

/* ---- output -------------------------------------------------------------- */

void rs_model_output_header(rs_strbuf *out) {
  rs_strbuf_puts(out, "t,qw,qx,qy,qz,roll_deg,pitch_deg,yaw_deg\n");
}

void rs_model_output_row(rs_strbuf *out, double t, const double q[4]) {
  double roll, pitch, yaw;
  rs_q_to_euler(&roll, &pitch, &yaw, q);
  const double v[8] = {t, q[0], q[1], q[2], q[3], roll / RS_DEG, pitch / RS_DEG, yaw / RS_DEG};
  rs_csv_writer w;
  rs_csv_writer_init(&w, out);
  rs_csv_write_row(&w, v, 8);
}

/* ---- building and writing ------------------------------------------------ */

static size_t cap_of(size_t n) {
  size_t c = 1024;
  while (c < n)
    c *= 2;
  return c;
}

bool rs_model_input_append(rs_model_input *in, const rs_est_sample *s) {
  size_t cap = in->n ? cap_of(in->n) : 0;
  size_t cap_l = cap;
  if (!grow((void **)&in->s, &cap, in->n, sizeof *in->s) ||
      !grow((void **)&in->line, &cap_l, in->n, sizeof *in->line))
    return false;
  in->s[in->n] = *s;
  in->line[in->n] = 0;
  if (s->has_gyro)
    in->has_gyro = true;
  if (s->has_dangle)
    in->has_dangle = true;
  if (s->has_mag) {
    in->has_mag = true;
    in->n_mag++;
  }
  in->n++;
  return true;
}

/* Insertion sort: sessions arrive almost in order (a block's end time
 * against the magnetometer's sample time), so this is linear in practice
 * and stable. */
void rs_model_input_sort(rs_model_input *in) {
  for (size_t i = 1; i < in->n; i++) {
    if (!(in->s[i].t < in->s[i - 1].t))
      continue;
    rs_est_sample s = in->s[i];
    unsigned long l = in->line[i];
    size_t j = i;
    while (j > 0 && s.t < in->s[j - 1].t) {
      in->s[j] = in->s[j - 1];
      in->line[j] = in->line[j - 1];
      j--;
    }
    in->s[j] = s;
    in->line[j] = l;
  }
}

void rs_model_samples_csv(rs_strbuf *out, const rs_est_sample *s, size_t n) {
  rs_csv_writer w;
  rs_csv_writer_init(&w, out);
  static const char *const head[] = {"t", "gx", "gy", "gz", "ax", "ay", "az", "mx", "my", "mz"};
  rs_csv_write_header(&w, head, 10);
  for (size_t i = 0; i < n; i++) {
    double v[10] = {s[i].t, NAN, NAN, NAN, NAN, NAN, NAN, NAN, NAN, NAN};
    for (int k = 0; k < 3; k++) {
      if (s[i].has_gyro)
        v[1 + k] = s[i].gyro[k];
      if (s[i].has_accel)
        v[4 + k] = s[i].accel[k];
      if (s[i].has_mag)
        v[7 + k] = s[i].mag[k];
    }
    rs_csv_write_row(&w, v, 10);
  }
}

void rs_model_truth_csv(rs_strbuf *out, const rs_truth_sample *tr, size_t n) {
  rs_csv_writer w;
  rs_csv_writer_init(&w, out);
  static const char *const head[] = {"t", "qw", "qx", "qy", "qz"};
  rs_csv_write_header(&w, head, 5);
  for (size_t i = 0; i < n; i++) {
    const double v[5] = {tr[i].t, tr[i].q[0], tr[i].q[1], tr[i].q[2], tr[i].q[3]};
    rs_csv_write_row(&w, v, 5);
  }
}

void rs_model_input_calibrate(rs_model_input *in, const rs_calib *c) {
  for (size_t i = 0; i < in->n; i++) {
    rs_est_sample *s = &in->s[i];
    switch (c->kind) {
    case RS_CALIB_MAG:
      if (s->has_mag)
        rs_calib_apply(c, s->mag, s->mag);
      break;
    case RS_CALIB_ACCEL:
      if (s->has_accel)
        rs_calib_apply(c, s->accel, s->accel);
      break;
    case RS_CALIB_GYRO:
      if (s->has_gyro)
        rs_calib_apply(c, s->gyro, s->gyro);
      if (s->has_dangle && s->dangle_dt > 0) {
        double w[3];
        rs_v3_scale(w, s->dangle, 1.0 / s->dangle_dt);
        rs_calib_apply(c, w, w);
        rs_v3_scale(s->dangle, w, s->dangle_dt);
      }
      break;
    }
  }
}
