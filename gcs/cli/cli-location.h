/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rigscope-cli: where the rig is and what the Earth's field is there, as
 * the subcommands take it: --location, else a session's stored location,
 * else $RIGSCOPE_LOCATION; the World Magnetic Model's field at that place
 * on a date (gcs/core/rs-field-model.h reads the model, calib evaluates).
 */
#pragma once

#include <glib.h>

#include "rs_wmm.h"

typedef struct {
  gboolean have;
  rs_geo_location where;
  char source[64]; /* "--location", "session 3", "$RIGSCOPE_LOCATION" */
} rs_cli_location;

/* The location from the option or the environment; FALSE after saying
 * what is wrong (a usage error). */
gboolean rs_cli_location_get(const char *option, rs_cli_location *out);

/* The same, a session's stored location (when it has one) coming before
 * the environment. store is an RsStore (void: this header needs no core). */
gboolean rs_cli_location_for_session(const char *option, void *store, gint64 session,
                                     rs_cli_location *out);

/* --date: YYYY-MM-DD or a decimal year; NAN when it is neither. NULL:
 * today (UTC). */
double rs_cli_decimal_year(const char *date);

/* The field at loc on decimal_year; FALSE after saying why (no model
 * file). Warnings (outside the model's dates, near the poles) are printed
 * as notes. */
gboolean rs_cli_field_at(const rs_cli_location *loc, double decimal_year, rs_wmm_field *out);

/* "WMM-2025 at 51.5000° N, 0.1000° W, 0 m (--location), 2025.50" */
void rs_cli_field_describe(const rs_cli_location *loc, const rs_wmm_field *f, char *out, gsize cap);

/* For a command reading a session (db, spec as --db, --session) or a file
 * (spec NULL): the location (option, else the session's, else the
 * environment) and the decimal year of the session's start (NAN for a
 * file). FALSE after saying what is wrong. */
gboolean rs_cli_location_of(const char *db, const char *spec, const char *option,
                            rs_cli_location *out, double *start_year);
