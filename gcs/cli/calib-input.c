/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rigscope-cli: the options and files around calib/'s input. */
#include "calib-input.h"

#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "rs_calib_json.h"

gboolean rs_cli_columns_option(const char *spec, rs_calib_columns *c) {
  rs_calib_columns_default(c);
  rs_error err;
  if (!rs_calib_columns_rename(c, spec, &err)) {
    rs_cli_error("--columns: %s", err.message);
    return FALSE;
  }
  return TRUE;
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

gboolean rs_cli_read_vectors(const char *path, const rs_calib_columns *cols, unsigned need,
                             unsigned want, const rs_axes *mag_axes, const rs_axes *accel_axes,
                             const rs_axes *gyro_axes, rs_calib_vectors *out, GError **error) {
  memset(out, 0, sizeof *out);
  g_autofree char *text = NULL;
  gsize len = 0;
  if (!rs_cli_load(path, &text, &len, error))
    return FALSE;
  rs_error err;
  if (!rs_calib_vectors_read(text, len, cols, need, want, mag_axes, accel_axes, gyro_axes, out,
                             &err)) {
    g_set_error(error, G_FILE_ERROR, G_FILE_ERROR_INVAL, "%s: %s", path, err.message);
    return FALSE;
  }
  return TRUE;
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
