/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The sensor readings of a calibration, from CSV text (rs_calib_input.h). */
#include "rs_calib_input.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rs_csv.h"

static const char *const KEYS[RS_CALIB_IN_COLUMNS] = {"t",  "mx", "my", "mz", "ax",
                                                      "ay", "az", "gx", "gy", "gz"};
/* by default each column is also found under the name `export` gives it */
static const char *const DEFAULT_NAMES[RS_CALIB_IN_COLUMNS] = {
    "t|t_s",      "mx|mx_uT",   "my|my_uT",    "mz|mz_uT",    "ax|ax_m_s2",
    "ay|ay_m_s2", "az|az_m_s2", "gx|gx_rad_s", "gy|gy_rad_s", "gz|gz_rad_s"};

void rs_calib_columns_default(rs_calib_columns *c) {
  for (int i = 0; i < RS_CALIB_IN_COLUMNS; i++)
    snprintf(c->name[i], sizeof c->name[i], "%s", DEFAULT_NAMES[i]);
}

static size_t trimmed(const char **s, size_t n) {
  while (n && (**s == ' ' || **s == '\t')) {
    (*s)++;
    n--;
  }
  while (n && ((*s)[n - 1] == ' ' || (*s)[n - 1] == '\t'))
    n--;
  return n;
}

bool rs_calib_columns_rename(rs_calib_columns *c, const char *spec, rs_error *err) {
  if (!spec || !*spec)
    return true;
  rs_calib_columns out = *c;
  for (const char *item = spec;; item++) {
    size_t n = strcspn(item, ","); /* the item: item[0..n) */
    const char *eq = memchr(item, '=', n);
    const char *key = item, *name = eq ? eq + 1 : NULL;
    size_t kl = trimmed(&key, eq ? (size_t)(eq - item) : n);
    size_t nl = name ? trimmed(&name, n - (size_t)(name - item)) : 0;
    int k = -1;
    for (int i = 0; eq && i < RS_CALIB_IN_COLUMNS; i++)
      if (kl == strlen(KEYS[i]) && !strncmp(key, KEYS[i], kl))
        k = i;
    if (k < 0 || nl == 0)
      return rs_error_set(err, RS_ERR_SYNTAX,
                          "give items like mx=NAME, with one of t, mx, my, mz, ax, ay, az, gx, "
                          "gy, gz before the '=' (got '%.*s')",
                          (int)(n < 80 ? n : 80), item);
    if (nl >= sizeof out.name[k])
      return rs_error_set(err, RS_ERR_INVALID, "the column name for %s is longer than %zu bytes",
                          KEYS[k], sizeof out.name[k] - 1);
    memcpy(out.name[k], name, nl);
    out.name[k][nl] = '\0';
    item += n;
    if (!*item)
      break;
  }
  *c = out;
  return true;
}

void rs_calib_vectors_free(rs_calib_vectors *v) {
  free(v->t);
  free(v->m);
  free(v->a);
  free(v->g);
  free(v->line);
  memset(v, 0, sizeof *v);
}

static const char *const SENSOR[3] = {"magnetometer", "accelerometer", "gyro"};

bool rs_calib_vectors_read(const char *text, size_t len, const rs_calib_columns *cols,
                           unsigned need, unsigned want, const rs_axes *mag_axes,
                           const rs_axes *accel_axes, const rs_axes *gyro_axes,
                           rs_calib_vectors *out, rs_error *err) {
  memset(out, 0, sizeof *out);
  unsigned groups = need | want;
  rs_csv_column spec[RS_CALIB_IN_COLUMNS];
  for (int i = 0; i < RS_CALIB_IN_COLUMNS; i++) {
    spec[i].name = cols->name[i];
    unsigned group = i == RS_CALIB_IN_T ? 0 : 1u << ((i - 1) / 3);
    /* a column of a sensor this does not use is left unread: it may be
     * empty or hold anything (gyro readings beside an empty mx) */
    spec[i].flags = !group || (groups & group) ? (need & group ? RS_CSV_REQUIRED : 0) : RS_CSV_TEXT;
  }
  rs_csv_table t;
  if (!rs_csv_load_text(text, len, spec, RS_CALIB_IN_COLUMNS, &t, err)) {
    rs_csv_table_free(&t);
    return false;
  }
  bool have[3], ok = false;
  for (int gi = 0; gi < 3; gi++) {
    int base = 1 + 3 * gi, present = 0;
    for (int k = 0; k < 3; k++)
      present += t.present[base + k];
    have[gi] = present == 3 && (groups & (1u << gi));
    if ((groups & (1u << gi)) && present > 0 && present < 3) {
      rs_error_set(err, RS_ERR_MISSING,
                   "the %s needs all three columns %s, %s, %s (the header has only some)",
                   SENSOR[gi], cols->name[base], cols->name[base + 1], cols->name[base + 2]);
      goto done;
    }
  }
  if (t.nrows == 0) {
    rs_error_set(err, RS_ERR_MISSING, "no data rows after the header");
    goto done;
  }
  double(**dst[3])[3] = {&out->m, &out->a, &out->g};
  const rs_axes *ax[3] = {mag_axes, accel_axes, gyro_axes};
  out->line = malloc(t.nrows * sizeof *out->line);
  bool oom = !out->line;
  if (t.present[RS_CALIB_IN_T])
    oom |= !(out->t = malloc(t.nrows * sizeof *out->t));
  for (int gi = 0; gi < 3; gi++)
    if (have[gi])
      oom |= !(*dst[gi] = malloc(t.nrows * sizeof(double[3])));
  if (oom) {
    rs_error_set(err, RS_ERR_NO_MEMORY, "out of memory for %zu readings", t.nrows);
    goto done;
  }
  out->n = out->cap = t.nrows;
  for (size_t i = 0; i < t.nrows; i++) {
    out->line[i] = t.line[i];
    if (out->t)
      out->t[i] = rs_csv_at(&t, i, RS_CALIB_IN_T);
    for (int gi = 0; gi < 3; gi++) {
      if (!have[gi])
        continue;
      size_t base = 1 + 3 * (size_t)gi;
      double v[3] = {rs_csv_at(&t, i, base), rs_csv_at(&t, i, base + 1),
                     rs_csv_at(&t, i, base + 2)};
      rs_axes_apply(ax[gi], v, (*dst[gi])[i]);
    }
  }
  ok = true;
done:
  rs_csv_table_free(&t);
  if (!ok)
    rs_calib_vectors_free(out);
  return ok;
}

/* *p resized to cap elements of size bytes; false (p unchanged) when out of memory */
static bool resize(void **p, size_t cap, size_t size) {
  void *q = realloc(*p, cap * size);
  if (!q)
    return false;
  *p = q;
  return true;
}

bool rs_calib_vectors_append(rs_calib_vectors *v, double t, const double m[3], const double a[3],
                             const double g[3]) {
  if (v->n == v->cap) {
    size_t cap = v->cap ? 2 * v->cap : 4096;
    if (!resize((void **)&v->t, cap, sizeof *v->t) || !resize((void **)&v->m, cap, sizeof *v->m) ||
        !resize((void **)&v->a, cap, sizeof *v->a) || !resize((void **)&v->g, cap, sizeof *v->g) ||
        !resize((void **)&v->line, cap, sizeof *v->line))
      return false; /* the arrays resized so far are only larger */
    v->cap = cap;
  }
  v->t[v->n] = t;
  v->line[v->n] = 0;
  for (int k = 0; k < 3; k++) {
    v->m[v->n][k] = m ? m[k] : NAN;
    v->a[v->n][k] = a ? a[k] : NAN;
    v->g[v->n][k] = g ? g[k] : NAN;
  }
  v->n++;
  return true;
}
