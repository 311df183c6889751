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
#include "rs_quat.h"

static bool fail(char *err, size_t len, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static bool fail(char *err, size_t len, const char *fmt, ...) {
  if (err && len) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, len, fmt, ap);
    va_end(ap);
  }
  return false;
}

/* Wanted columns: each quantity under its short and its BROAD name. */
enum {
  C_T, C_TS,
  C_GX, C_GY, C_GZ, C_GXL, C_GYL, C_GZL,
  C_DX, C_DY, C_DZ, C_DT,
  C_AX, C_AY, C_AZ, C_AXL, C_AYL, C_AZL,
  C_MX, C_MY, C_MZ, C_MXL, C_MYL, C_MZL,
  C_COUNT
};

#define E RS_CSV_EMPTY_OK
static const rs_csv_column input_cols[C_COUNT] = {
  {"t", 0}, {"t_s", 0},
  {"gx", 0}, {"gy", 0}, {"gz", 0}, {"gyr_x_rad_s", 0}, {"gyr_y_rad_s", 0}, {"gyr_z_rad_s", 0},
  {"dtheta_x", E}, {"dtheta_y", E}, {"dtheta_z", E}, {"dt", E},
  {"ax", 0}, {"ay", 0}, {"az", 0}, {"acc_x_m_s2", 0}, {"acc_y_m_s2", 0}, {"acc_z_m_s2", 0},
  {"mx", E}, {"my", E}, {"mz", E}, {"mag_x_uT", E}, {"mag_y_uT", E}, {"mag_z_uT", E},
};
#undef E

/* Which of a triple's two spellings the header has: base index, or -1. */
static int triple(const rs_csv_reader *r, int s, int l) {
  bool hs = rs_csv_has(r, s) && rs_csv_has(r, s + 1) && rs_csv_has(r, s + 2);
  bool hl = rs_csv_has(r, l) && rs_csv_has(r, l + 1) && rs_csv_has(r, l + 2);
  return hs ? s : hl ? l : -1;
}

static bool partial(const rs_csv_reader *r, int s) {
  int k = rs_csv_has(r, s) + rs_csv_has(r, s + 1) + rs_csv_has(r, s + 2);
  return k > 0 && k < 3;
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

bool rs_model_input_parse(const char *text, size_t len, const rs_axes *axes, rs_model_input *out,
                          char *err, size_t err_len) {
  memset(out, 0, sizeof *out);
  rs_csv_error ce;
  rs_csv_reader *r = rs_csv_open_text(text, len, input_cols, C_COUNT, &ce);
  if (!r)
    return fail(err, err_len, "%s", ce.message);
  int ct = rs_csv_has(r, C_T) ? C_T : rs_csv_has(r, C_TS) ? C_TS : -1;
  int cg = triple(r, C_GX, C_GXL), ca = triple(r, C_AX, C_AXL), cm = triple(r, C_MX, C_MXL);
  bool dangle = rs_csv_has(r, C_DX) && rs_csv_has(r, C_DY) && rs_csv_has(r, C_DZ) &&
                rs_csv_has(r, C_DT);
  bool ok = false;
  const int parts[] = {C_GX, C_GXL, C_AX, C_AXL, C_MX, C_MXL, C_DX};
  for (size_t i = 0; i < sizeof parts / sizeof parts[0]; i++)
    if (partial(r, parts[i])) {
      fail(err, err_len, "input: the header has only some of %s,%s,%s: give all three",
           input_cols[parts[i]].name, input_cols[parts[i] + 1].name, input_cols[parts[i] + 2].name);
      goto out;
    }
  if (ct < 0 || ca < 0 || (cg < 0 && !dangle)) {
    fail(err, err_len, "input: the header needs t (s), ax,ay,az (m/s^2) and gx,gy,gz (rad/s) "
                       "or dtheta_x,dtheta_y,dtheta_z,dt; mx,my,mz (µT) are optional "
                       "(line %lu has: %s%s%s...)",
         rs_csv_line(r), rs_csv_header_count(r) > 0 ? rs_csv_header_name(r, 0) : "",
         rs_csv_header_count(r) > 1 ? "," : "",
         rs_csv_header_count(r) > 1 ? rs_csv_header_name(r, 1) : "");
    goto out;
  }
  out->has_gyro = cg >= 0;
  out->has_dangle = dangle;
  out->has_mag = cm >= 0;
  size_t cap_s = 0, cap_l = 0;
  double v[C_COUNT];
  for (;;) {
    int st = rs_csv_next(r, v, &ce);
    if (st == 0)
      break;
    if (st < 0) {
      fail(err, err_len, "%s", ce.message);
      goto out;
    }
    if (!grow((void **)&out->s, &cap_s, out->n, sizeof *out->s) ||
        !grow((void **)&out->line, &cap_l, out->n, sizeof *out->line)) {
      fail(err, err_len, "input: out of memory at line %lu", rs_csv_line(r));
      goto out;
    }
    rs_est_sample *s = &out->s[out->n];
    memset(s, 0, sizeof *s);
    s->t = v[ct];
    s->has_accel = true;
    for (int k = 0; k < 3; k++)
      s->accel[k] = v[ca + k];
    if (cg >= 0) {
      s->has_gyro = true;
      for (int k = 0; k < 3; k++)
        s->gyro[k] = v[cg + k];
    }
    if (dangle) {
      int nan = isnan(v[C_DX]) + isnan(v[C_DY]) + isnan(v[C_DZ]) + isnan(v[C_DT]);
      if (nan > 0 && nan < 4) {
        fail(err, err_len, "input line %lu: dtheta_x,dtheta_y,dtheta_z,dt must be all given "
                           "or all empty", rs_csv_line(r));
        goto out;
      }
      if (!nan && !(v[C_DT] > 0)) {
        fail(err, err_len, "input line %lu: column dt must be positive (the delta angle's "
                           "interval in seconds)", rs_csv_line(r));
        goto out;
      }
      if (!nan) {
        s->has_dangle = true;
        s->dangle_dt = v[C_DT];
        for (int k = 0; k < 3; k++)
          s->dangle[k] = v[C_DX + k];
      }
    }
    if (cm >= 0) {
      int nan = isnan(v[cm]) + isnan(v[cm + 1]) + isnan(v[cm + 2]);
      if (nan == 1 || nan == 2) {
        fail(err, err_len, "input line %lu: %s,%s,%s must be all given or all empty",
             rs_csv_line(r), input_cols[cm].name, input_cols[cm + 1].name, input_cols[cm + 2].name);
        goto out;
      }
      if (!nan) {
        s->has_mag = true;
        for (int k = 0; k < 3; k++)
          s->mag[k] = v[cm + k];
        out->n_mag++;
      }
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
    fail(err, err_len, "input: no data rows after the header");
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
  {"t", 0}, {"t_s", 0},
  {"qw", RS_CSV_TEXT}, {"qx", RS_CSV_TEXT}, {"qy", RS_CSV_TEXT}, {"qz", RS_CSV_TEXT},
  {"opt_qw", RS_CSV_TEXT}, {"opt_qx", RS_CSV_TEXT}, {"opt_qy", RS_CSV_TEXT}, {"opt_qz", RS_CSV_TEXT},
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
                          char *err, size_t err_len) {
  memset(out, 0, sizeof *out);
  rs_csv_error ce;
  rs_csv_reader *r = rs_csv_open_text(text, len, truth_cols, T_COUNT, &ce);
  if (!r)
    return fail(err, err_len, "truth: %s", ce.message);
  bool ok = false;
  int ct = rs_csv_has(r, T_T) ? T_T : rs_csv_has(r, T_TS) ? T_TS : -1;
  int cq = -1;
  if (rs_csv_has(r, T_QW) && rs_csv_has(r, T_QX) && rs_csv_has(r, T_QY) && rs_csv_has(r, T_QZ))
    cq = T_QW;
  else if (rs_csv_has(r, T_OQW) && rs_csv_has(r, T_OQX) && rs_csv_has(r, T_OQY) &&
           rs_csv_has(r, T_OQZ))
    cq = T_OQW;
  if (ct < 0 || cq < 0) {
    fail(err, err_len, "truth: the header needs t (or t_s) and qw,qx,qy,qz (or opt_qw,...)");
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
      fail(err, err_len, "truth: %s", ce.message);
      goto out;
    }
    if (!grow((void **)&out->t, &cap_t, out->n, sizeof *out->t) ||
        !grow((void **)&out->q, &cap_q, out->n, sizeof *out->q) ||
        (mov && !grow((void **)&out->mask, &cap_m, out->n, sizeof *out->mask))) {
      fail(err, err_len, "truth: out of memory at line %lu", rs_csv_line(r));
      goto out;
    }
    double q[4];
    for (int k = 0; k < 4; k++)
      if (!q_field(rs_csv_text(r, (size_t)(cq + k)), &q[k])) {
        fail(err, err_len, "truth line %lu, column %s: \"%s\" is not a number (nan or empty "
                           "mark a row without truth)",
             rs_csv_line(r), truth_cols[cq + k].name, rs_csv_text(r, (size_t)(cq + k)));
        goto out;
      }
    if (out->n > 0 && !(v[ct] >= out->t[out->n - 1])) {
      fail(err, err_len, "truth line %lu: time goes back (%.6g after %.6g): sort the file by t",
           rs_csv_line(r), v[ct], out->t[out->n - 1]);
      goto out;
    }
    if (rs_q_finite(q)) {
      if (fabs(rs_q_norm(q) - 1.0) > 0.01) {
        fail(err, err_len, "truth line %lu: the quaternion's norm is %.4g, not 1",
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
    fail(err, err_len, "truth: no data rows after the header");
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
  rs_q_to_euler(q, &roll, &pitch, &yaw);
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
