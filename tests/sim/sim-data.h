/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * What a rig-sim run leaves behind, read back for tests: the capture
 * decoded into messages, the truth CSV (with the set-up in its header
 * comments), the --stats JSON.
 */
#ifndef SIM_DATA_H
#define SIM_DATA_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rs_csv.h"
#include "rs_json.h"
#include "rs_proto.h"

static inline char *data_slurp(const char *path, size_t *len) {
  FILE *f = fopen(path, "rb");
  if (!f)
    return NULL;
  size_t cap = 1 << 16, n = 0, r;
  char *b = malloc(cap + 1);
  while (b && (r = fread(b + n, 1, cap - n, f)) > 0) {
    n += r;
    if (n == cap) {
      char *nb = realloc(b, (cap *= 2) + 1);
      if (!nb)
        free(b);
      b = nb;
    }
  }
  fclose(f);
  if (b)
    b[n] = 0;
  *len = n;
  return b;
}

/* ---- frames ----------------------------------------------------------------- */

typedef struct {
  rs_msg *m;
  size_t n;
  rs_counters c; /* the decoder's counters over the whole capture */
} sim_frames;

static inline int frames_load(const char *path, sim_frames *f) {
  memset(f, 0, sizeof *f);
  size_t len;
  uint8_t *b = (uint8_t *)data_slurp(path, &len);
  if (!b)
    return -1;
  static uint8_t buf[RS_FRAME_INNER_MAX];
  rs_decoder d;
  rs_decoder_init(&d, buf, sizeof buf);
  size_t cap = 256;
  f->m = malloc(cap * sizeof *f->m);
  size_t off = 0;
  while (f->m && off < len) {
    int got;
    rs_msg msg;
    off += rs_decoder_feed(&d, b + off, len - off, &msg, &got);
    if (!got)
      continue;
    if (f->n == cap) {
      rs_msg *nm = realloc(f->m, (cap *= 2) * sizeof *f->m);
      if (!nm)
        free(f->m);
      f->m = nm;
      if (!nm)
        break;
    }
    f->m[f->n++] = msg;
  }
  f->c = d.c;
  free(b);
  return f->m ? 0 : -1;
}

static inline void frames_free(sim_frames *f) {
  free(f->m);
  f->m = NULL;
  f->n = 0;
}

static inline size_t frames_count(const sim_frames *f, int type) {
  size_t k = 0;
  for (size_t i = 0; i < f->n; i++)
    k += f->m[i].type == type;
  return k;
}

/* the i-th message of a type, NULL when fewer */
static inline const rs_msg *frames_nth(const sim_frames *f, int type, size_t i) {
  for (size_t k = 0; k < f->n; k++)
    if (f->m[k].type == type && i-- == 0)
      return &f->m[k];
  return NULL;
}

static inline const rs_msg *frames_last(const sim_frames *f, int type) {
  for (size_t k = f->n; k-- > 0;)
    if (f->m[k].type == type)
      return &f->m[k];
  return NULL;
}

/* a TEXT message containing s, NULL if none */
static inline const rs_msg *frames_text(const sim_frames *f, const char *s) {
  for (size_t k = 0; k < f->n; k++) {
    const rs_msg *m = &f->m[k];
    if (m->type != RS_MSG_TEXT)
      continue;
    char t[RS_TEXT_MAX + 1];
    memcpy(t, m->u.text.text, m->u.text.len);
    t[m->u.text.len] = 0;
    if (strstr(t, s))
      return m;
  }
  return NULL;
}

/* ---- truth ---------------------------------------------------------------- */

enum {
  T_T,
  T_QW,
  T_QX,
  T_QY,
  T_QZ,
  T_P,
  T_Q,
  T_R,
  T_FX,
  T_FY,
  T_FZ,
  T_MX,
  T_MY,
  T_MZ,
  T_MMX,
  T_MMY,
  T_MMZ,
  T_RANGE,
  T_NCOLS
};

typedef struct {
  rs_csv_table t;
  char *text; /* the file, for its header comments */
} sim_truth_table;

static inline int truth_load(const char *path, sim_truth_table *tt) {
  static const rs_csv_column cols[T_NCOLS] = {
      {"t_s", RS_CSV_REQUIRED},        {"qw", RS_CSV_REQUIRED},
      {"qx", RS_CSV_REQUIRED},         {"qy", RS_CSV_REQUIRED},
      {"qz", RS_CSV_REQUIRED},         {"p_rad_s", RS_CSV_REQUIRED},
      {"q_rad_s", RS_CSV_REQUIRED},    {"r_rad_s", RS_CSV_REQUIRED},
      {"fx_m_s2", RS_CSV_REQUIRED},    {"fy_m_s2", RS_CSV_REQUIRED},
      {"fz_m_s2", RS_CSV_REQUIRED},    {"mx_uT", RS_CSV_REQUIRED},
      {"my_uT", RS_CSV_REQUIRED},      {"mz_uT", RS_CSV_REQUIRED},
      {"mx_meas_uT", RS_CSV_REQUIRED}, {"my_meas_uT", RS_CSV_REQUIRED},
      {"mz_meas_uT", RS_CSV_REQUIRED}, {"range_m", RS_CSV_REQUIRED | RS_CSV_EMPTY_OK},
  };
  size_t len;
  memset(tt, 0, sizeof *tt);
  tt->text = data_slurp(path, &len);
  if (!tt->text)
    return -1;
  rs_error err;
  if (!rs_csv_load_text(tt->text, len, cols, T_NCOLS, &tt->t, &err)) {
    fprintf(stderr, "%s: %s\n", path, err.message);
    return -1;
  }
  return 0;
}

static inline void truth_free(sim_truth_table *tt) {
  rs_csv_table_free(&tt->t);
  free(tt->text);
}

/* column c at time t, linear between rows */
static inline double truth_at(const sim_truth_table *tt, int c, double t) {
  const rs_csv_table *T = &tt->t;
  if (T->nrows == 0)
    return NAN;
  double t0 = rs_csv_at(T, 0, T_T), dt = T->nrows > 1 ? rs_csv_at(T, 1, T_T) - t0 : 1;
  double x = (t - t0) / dt;
  if (x <= 0)
    return rs_csv_at(T, 0, (size_t)c);
  size_t i = (size_t)x;
  if (i + 1 >= T->nrows)
    return rs_csv_at(T, T->nrows - 1, (size_t)c);
  double a = rs_csv_at(T, i, (size_t)c), b = rs_csv_at(T, i + 1, (size_t)c);
  return a + (b - a) * (x - (double)i);
}

/* "# key = a,b,c" in the header: n numbers into out; 0 when found */
static inline int truth_param(const sim_truth_table *tt, const char *key, double *out, int n) {
  char pat[96];
  snprintf(pat, sizeof pat, "# %s = ", key);
  const char *p = strstr(tt->text, pat);
  if (!p)
    return -1;
  p += strlen(pat);
  for (int i = 0; i < n; i++) {
    char *end;
    out[i] = strtod(p, &end);
    if (end == p)
      return -1;
    p = end;
    if (*p == ',' || *p == ';')
      p++;
  }
  return 0;
}

/* ---- stats --------------------------------------------------------------- */

static inline rs_json *stats_load(const char *path) {
  size_t len;
  char *t = data_slurp(path, &len);
  if (!t)
    return NULL;
  rs_error err;
  rs_json *j = rs_json_parse(t, len, &err);
  free(t);
  return j;
}

/* a number at a dotted path, e.g. "radio.down.frames_intact"; NAN if absent */
static inline double stats_num(const rs_json *j, const char *path) {
  char key[64];
  const rs_json *v = j;
  while (v && *path) {
    size_t n = strcspn(path, ".");
    snprintf(key, sizeof key, "%.*s", (int)n, path);
    v = rs_json_get(v, key);
    path += n + (path[n] == '.');
  }
  double d;
  return v && rs_json_number(v, &d) ? d : NAN;
}

#endif
