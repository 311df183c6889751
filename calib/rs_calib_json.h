/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Calibrations as JSON, the form the CLI prints, files hold and the store's
 * calibrations table keeps. docs/calibration.md describes every field.
 *
 * Writing never fails on a valid record (NaN metrics become null). Reading
 * checks the format name and version, the kind, and that offset and matrix
 * are there, finite and sensible; unknown fields are ignored so newer
 * writers stay readable.
 */
#pragma once

#include <stdbool.h>
#include <stddef.h>

#include "rs_calib.h"
#include "rs_error.h"
#include "rs_strbuf.h"

#define RS_CALIB_FORMAT "rigscope-calibration"
#define RS_CALIB_VERSION 1

/* Append c as a JSON object to out (pretty: indented, with a final
 * newline). False only when out ran out of memory. */
bool rs_calib_to_json(const rs_calib *c, rs_strbuf *out, bool pretty);

/* Parse a calibration. On failure returns false with err filled: the JSON
 * reader's error (RS_ERR_SYNTAX, line and column), or RS_ERR_INVALID and a
 * sentence such as "calibration: \"offset\" must be an array of 3
 * numbers". */
bool rs_calib_from_json(const char *text, size_t len, rs_calib *out, rs_error *err);
