/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rigscope-cli: the options and files `calibrate`, `heading` and `model`
 * share around calib/'s input (rs_calib_input.h reads the sensor CSV):
 * --columns, the axis options, a sensor file, a calibration file.
 */
#pragma once

#include <glib.h>

#include "rs_axes.h"
#include "rs_calib.h"
#include "rs_calib_input.h"

/* The default column names, then --columns "key=NAME,..." (spec may be
 * NULL). FALSE after saying what is wrong (a usage error). */
gboolean rs_cli_columns_option(const char *spec, rs_calib_columns *c);

/* An axis option: spec, or fallback when spec is NULL. FALSE with a message
 * (a usage error) when the spec is bad. */
gboolean rs_cli_axes_option(const char *option, const char *spec, const rs_axes *fallback,
                            rs_axes *out, GError **error);

/* Read a sensor CSV file ("-" for standard input) with
 * rs_calib_vectors_read. FALSE with the message (naming the file, line and
 * column) on any problem. */
gboolean rs_cli_read_vectors(const char *path, const rs_calib_columns *cols, unsigned need,
                             unsigned want, const rs_axes *mag_axes, const rs_axes *accel_axes,
                             const rs_axes *gyro_axes, rs_calib_vectors *out, GError **error);

/* A calibration file from 'calibrate' (JSON); want: the kind it must be,
 * or -1 for any. FALSE after saying what is wrong. */
gboolean rs_cli_read_calib(const char *path, int want, rs_calib *c);

/* A calibration given on the command line (path, read into c) is one to
 * apply: accepted when fitted, or force; the first of its kind (seen[kind]
 * holds the path of one already given). RS_EXIT_OK, else the exit code
 * after saying what to do. */
int rs_cli_calib_check(const char *path, const rs_calib *c, gboolean force, const char *seen[3]);
