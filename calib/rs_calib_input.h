/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rs_calib_input: the sensor readings a calibration or a heading is made
 * from, read from CSV text (common/rs_csv.h, columns by header name): t,
 * mx, my, mz, ax, ay, az, gx, gy, gz, each also found under the name
 * `rigscope-cli export` gives it (mx_uT, ax_m_s2...) and renamed with a
 * spec such as "mx=mag_x_gauss,my=mag_y_gauss,mz=mag_z_gauss"; each
 * sensor's vectors mapped into the body frame with its axis mapping.
 * No I/O: the caller hands the text in.
 */
#pragma once

#include <stdbool.h>
#include <stddef.h>

#include "rs_axes.h"
#include "rs_error.h"

enum {
  RS_CALIB_IN_T = 0,
  RS_CALIB_IN_MX,
  RS_CALIB_IN_MY,
  RS_CALIB_IN_MZ,
  RS_CALIB_IN_AX,
  RS_CALIB_IN_AY,
  RS_CALIB_IN_AZ,
  RS_CALIB_IN_GX,
  RS_CALIB_IN_GY,
  RS_CALIB_IN_GZ,
  RS_CALIB_IN_COLUMNS
};

/* the sensors (groups of three columns) a reading of the input asks for */
enum { RS_CALIB_IN_MAG = 1u << 0, RS_CALIB_IN_ACCEL = 1u << 1, RS_CALIB_IN_GYRO = 1u << 2 };

#define RS_CALIB_IN_NAME_LEN 128

/* The header name of each column ("mx|mx_uT": either). */
typedef struct {
  char name[RS_CALIB_IN_COLUMNS][RS_CALIB_IN_NAME_LEN];
} rs_calib_columns;

/* The default names. */
void rs_calib_columns_default(rs_calib_columns *c);
/* Rename columns with a spec "key=NAME,..." (key one of t, mx, ... gz);
 * NULL or "" renames none. False with err filled (RS_ERR_SYNTAX) on a bad
 * item, c then unchanged. */
bool rs_calib_columns_rename(rs_calib_columns *c, const char *spec, rs_error *err);

/* Readings, row by row; arrays malloc'ed, NULL when absent. */
typedef struct {
  size_t n;
  double *t;      /* NULL when there is no t column */
  double (*m)[3]; /* body frame */
  double (*a)[3];
  double (*g)[3];
  unsigned long *line; /* input line of each row (0: not from text) */
  size_t cap;          /* rows allocated (rs_calib_vectors_append) */
} rs_calib_vectors;

/*
 * Read CSV text: the sensors in `need` must be there (all three columns),
 * those in `want` are read when they are; a column of a sensor in neither
 * is not read at all (it may hold anything). Vectors are mapped with
 * mag_axes, accel_axes, gyro_axes. False with err filled (the CSV reader's
 * line and column; RS_ERR_MISSING for a sensor with only some of its
 * columns or no rows) and out empty; free out with rs_calib_vectors_free
 * either way.
 */
bool rs_calib_vectors_read(const char *text, size_t len, const rs_calib_columns *cols,
                           unsigned need, unsigned want, const rs_axes *mag_axes,
                           const rs_axes *accel_axes, const rs_axes *gyro_axes,
                           rs_calib_vectors *out, rs_error *err);

/* Append one row of readings at time t (NULL vectors: NAN), for readings
 * not from text (a recorded session); every array is then kept. False when
 * out of memory (v unchanged). */
bool rs_calib_vectors_append(rs_calib_vectors *v, double t, const double m[3], const double a[3],
                             const double g[3]);

void rs_calib_vectors_free(rs_calib_vectors *v);
