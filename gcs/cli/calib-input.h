/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rigscope-cli: the sensor CSV input shared by `calibrate` and `heading`.
 * Columns are read by header name (common/rs_csv.h): t, mx, my, mz,
 * ax, ay, az, gx, gy, gz, renamed with --columns (e.g.
 * "mx=mag_x_gauss,my=mag_y_gauss,mz=mag_z_gauss"), mapped into the body
 * frame with an axis spec per sensor.
 */
#pragma once

#include <glib.h>

#include "rs_axes.h"
#include "rs_calib.h"

enum {
  RS_IN_T = 0,
  RS_IN_MX,
  RS_IN_MY,
  RS_IN_MZ,
  RS_IN_AX,
  RS_IN_AY,
  RS_IN_AZ,
  RS_IN_GX,
  RS_IN_GY,
  RS_IN_GZ,
  RS_IN_COLUMNS
};

/* which vector groups a command needs */
enum { RS_IN_MAG = 1 << 0, RS_IN_ACCEL = 1 << 1, RS_IN_GYRO = 1 << 2 };

typedef struct {
  char *name[RS_IN_COLUMNS]; /* header names (defaults: t, mx, ...) */
} rs_cli_columns;

typedef struct {
  size_t n;
  double *t;      /* NULL when no t column */
  double (*m)[3]; /* body frame; NULL when absent */
  double (*a)[3];
  double (*g)[3];
  gulong *line; /* input line of each row */
} rs_cli_vectors;

/* Defaults, then "key=NAME,..." overrides (spec may be NULL). FALSE with
 * a message on a bad spec (a usage error). */
gboolean rs_cli_columns_init(rs_cli_columns *c, const char *spec, GError **error);
void rs_cli_columns_clear(rs_cli_columns *c);

/* An axis option: spec, or fallback when spec is NULL. FALSE with a message
 * (a usage error) when the spec is bad. */
gboolean rs_cli_axes_option(const char *option, const char *spec, const rs_axes *fallback,
                            rs_axes *out, GError **error);

/*
 * Read a CSV file ("-" for standard input): the groups in `need` must be
 * there (all three columns), the groups in `want` are read when present.
 * Vectors are mapped with mag_axes, accel_axes, gyro_axes. FALSE with the
 * message (naming the file, line and column) on any problem.
 */
gboolean rs_cli_read_vectors(const char *path, const rs_cli_columns *cols, unsigned need,
                             unsigned want, const rs_axes *mag_axes, const rs_axes *accel_axes,
                             const rs_axes *gyro_axes, rs_cli_vectors *out, GError **error);
void rs_cli_vectors_clear(rs_cli_vectors *v);

/* A calibration file from 'calibrate' (JSON); want: the kind it must be,
 * or -1 for any. FALSE after saying what is wrong. */
gboolean rs_cli_read_calib(const char *path, int want, rs_calib *c);

/* A calibration given on the command line (path, read into c) is one to
 * apply: accepted when fitted, or force; the first of its kind (seen[kind]
 * holds the path of one already given). RS_EXIT_OK, else the exit code
 * after saying what to do. */
int rs_cli_calib_check(const char *path, const rs_calib *c, gboolean force, const char *seen[3]);
