/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rigscope-cli: sensor CSV input for calibrate and heading. */
#include "calib-input.h"

#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "rs_calib_json.h"
#include "rs_csv.h"

static const char *const KEYS[RS_IN_COLUMNS] = {"t",  "mx", "my", "mz", "ax",
                                                "ay", "az", "gx", "gy", "gz"};
/* by default each column is also found under the name `export` gives it */
static const char *const DEFAULT_NAMES[RS_IN_COLUMNS] = {
    "t|t_s",      "mx|mx_uT",   "my|my_uT",    "mz|mz_uT",    "ax|ax_m_s2",
    "ay|ay_m_s2", "az|az_m_s2", "gx|gx_rad_s", "gy|gy_rad_s", "gz|gz_rad_s"};

gboolean rs_cli_columns_init(rs_cli_columns *c, const char *spec, GError **error) {
  for (int i = 0; i < RS_IN_COLUMNS; i++)
    c->name[i] = g_strdup(DEFAULT_NAMES[i]);
  if (!spec || !*spec)
    return TRUE;
  g_auto(GStrv) items = g_strsplit(spec, ",", -1);
  for (char **it = items; *it; it++) {
    char *eq = strchr(*it, '=');
    int k = -1;
    if (eq) {
      *eq = '\0';
      g_strstrip(*it);
      for (int i = 0; i < RS_IN_COLUMNS; i++)
        if (!strcmp(*it, KEYS[i]))
          k = i;
    }
    if (k < 0 || !*g_strstrip(eq + 1)) {
      g_set_error(error, G_OPTION_ERROR, G_OPTION_ERROR_BAD_VALUE,
                  "--columns wants items like mx=NAME, with one of t, mx, my, mz, ax, ay, az, "
                  "gx, gy, gz before the '=' (got '%s')",
                  *it);
      rs_cli_columns_clear(c);
      return FALSE;
    }
    g_free(c->name[k]);
    c->name[k] = g_strdup(eq + 1);
  }
  return TRUE;
}

void rs_cli_columns_clear(rs_cli_columns *c) {
  for (int i = 0; i < RS_IN_COLUMNS; i++)
    g_clear_pointer(&c->name[i], g_free);
}

gboolean rs_cli_axes_option(const char *option, const char *spec, const rs_axes *fallback,
                            rs_axes *out, GError **error) {
  if (!spec) {
    *out = *fallback;
    return TRUE;
  }
  rs_error why;
  if (!rs_axes_parse(spec, out, &why)) {
    g_set_error(error, G_OPTION_ERROR, G_OPTION_ERROR_BAD_VALUE, "%s: %s", option, why.message);
    return FALSE;
  }
  return TRUE;
}

gboolean rs_cli_read_vectors(const char *path, const rs_cli_columns *cols, unsigned need,
                             unsigned want, const rs_axes *mag_axes, const rs_axes *accel_axes,
                             const rs_axes *gyro_axes, rs_cli_vectors *out, GError **error) {
  memset(out, 0, sizeof *out);
  g_autofree char *text = NULL;
  gsize len = 0;
  if (!rs_cli_load(path, &text, &len, error))
    return FALSE;
  unsigned groups = need | want;
  rs_csv_column spec[RS_IN_COLUMNS];
  for (int i = 0; i < RS_IN_COLUMNS; i++) {
    spec[i].name = cols->name[i];
    unsigned group = i == RS_IN_T ? 0 : 1u << ((i - 1) / 3);
    /* a column of a sensor this does not use is left unread: it may be
     * empty or hold anything (gyro readings beside an empty mx) */
    spec[i].flags = !group || (groups & group) ? (need & group ? RS_CSV_REQUIRED : 0) : RS_CSV_TEXT;
  }
  rs_csv_table t;
  rs_error e;
  if (!rs_csv_load_text(text, len, spec, RS_IN_COLUMNS, &t, &e)) {
    g_set_error(error, G_FILE_ERROR, G_FILE_ERROR_INVAL, "%s: %s", path, e.message);
    return FALSE;
  }
  static const char *const GROUP[3] = {"magnetometer", "accelerometer", "gyro"};
  bool have[3];
  for (int gi = 0; gi < 3; gi++) {
    int base = 1 + 3 * gi, present = 0;
    for (int k = 0; k < 3; k++)
      present += t.present[base + k];
    have[gi] = present == 3 && (groups & (1u << gi));
    if ((groups & (1u << gi)) && present > 0 && present < 3) {
      g_set_error(error, G_FILE_ERROR, G_FILE_ERROR_INVAL,
                  "%s: the %s needs all three columns %s, %s, %s (the header has only some)", path,
                  GROUP[gi], cols->name[base], cols->name[base + 1], cols->name[base + 2]);
      rs_csv_table_free(&t);
      return FALSE;
    }
  }
  if (t.nrows == 0) {
    g_set_error(error, G_FILE_ERROR, G_FILE_ERROR_INVAL, "%s: no data rows after the header", path);
    rs_csv_table_free(&t);
    return FALSE;
  }
  out->n = t.nrows;
  out->line = g_new(gulong, t.nrows);
  if (t.present[RS_IN_T])
    out->t = g_new(double, t.nrows);
  double(**dst[3])[3] = {&out->m, &out->a, &out->g};
  const rs_axes *ax[3] = {mag_axes, accel_axes, gyro_axes};
  for (int gi = 0; gi < 3; gi++)
    if (have[gi])
      *dst[gi] = g_malloc(t.nrows * sizeof(double[3]));
  for (size_t i = 0; i < t.nrows; i++) {
    out->line[i] = t.line[i];
    if (out->t)
      out->t[i] = rs_csv_at(&t, i, RS_IN_T);
    for (int gi = 0; gi < 3; gi++) {
      if (!have[gi])
        continue;
      int base = 1 + 3 * gi;
      double v[3] = {rs_csv_at(&t, i, (size_t)base), rs_csv_at(&t, i, (size_t)base + 1),
                     rs_csv_at(&t, i, (size_t)base + 2)};
      rs_axes_apply(ax[gi], v, (*dst[gi])[i]);
    }
  }
  rs_csv_table_free(&t);
  return TRUE;
}

void rs_cli_vectors_clear(rs_cli_vectors *v) {
  g_free(v->t);
  g_free(v->m);
  g_free(v->a);
  g_free(v->g);
  g_free(v->line);
  memset(v, 0, sizeof *v);
}

gboolean rs_cli_read_calib(const char *path, int want, rs_calib *c) {
  g_autofree char *text = NULL;
  gsize len = 0;
  if (!rs_cli_read_file(path, &text, &len))
    return FALSE;
  rs_error err;
  if (!rs_calib_from_json(text, len, c, &err)) {
    rs_cli_error("%s: %s", path, err.message);
    return FALSE;
  }
  if (want >= 0 && c->kind != (rs_calib_kind)want) {
    rs_cli_error("%s holds a calibration of kind %s where one of kind %s is needed", path,
                 rs_calib_kind_name(c->kind), rs_calib_kind_name((rs_calib_kind)want));
    return FALSE;
  }
  return TRUE;
}

int rs_cli_calib_check(const char *path, const rs_calib *c, gboolean force, const char *seen[3]) {
  if (seen[c->kind]) {
    if (!strcmp(seen[c->kind], path))
      rs_cli_error("--calib %s is given twice: give each calibration once", path);
    else
      rs_cli_error("--calib %s and %s are both %s calibrations: give one of each kind",
                   seen[c->kind], path, rs_calib_kind_name(c->kind));
    return RS_EXIT_USAGE;
  }
  seen[c->kind] = path;
  if (!c->accepted && !force) {
    rs_cli_error("%s was not accepted when fitted%s%s; use --force to use it anyway", path,
                 c->reasons.n ? ": " : "", c->reasons.n ? c->reasons.text[0] : "");
    return RS_EXIT_RUNTIME;
  }
  return RS_EXIT_OK;
}
