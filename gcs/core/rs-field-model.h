/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The Earth's field where the rig is: the World Magnetic Model's
 * coefficients read from their file (calib/rs_wmm.h evaluates them), and
 * the user's location from text or $RIGSCOPE_LOCATION. The CLI and the GUI
 * both get the model and the location here; the maths is calib's.
 *
 * The coefficient file: $RIGSCOPE_WMM when set, else the source tree's
 * calib/data/WMM2025.COF when this build was not installed, else
 * share/rigscope/WMM2025.COF under the install prefix.
 */
#pragma once

#include <glib.h>

#include "rs_wmm.h"

G_BEGIN_DECLS

#define RS_FIELD_ERROR (rs_field_error_quark())
GQuark rs_field_error_quark(void);

typedef enum {
  RS_FIELD_ERROR_NO_MODEL,  /* the coefficient file is missing or unreadable */
  RS_FIELD_ERROR_BAD_MODEL, /* it is not a coefficient file */
  RS_FIELD_ERROR_LOCATION,  /* a location that does not parse */
} RsFieldError;

/* The model, read once per process (thread-safe); NULL with an error that
 * names the file and what to do. The result lives as long as the process. */
const rs_wmm_model *rs_field_model_get(GError **error);

/* A location from text "φ,λ[,h]"; FALSE with RS_FIELD_ERROR_LOCATION
 * naming `what` ("--location", "$RIGSCOPE_LOCATION"). */
gboolean rs_field_location_parse(const char *text, const char *what, rs_geo_location *out,
                                 GError **error);
/* The location the user gave: option (when not NULL) else
 * $RIGSCOPE_LOCATION. Returns TRUE with *have FALSE when neither is set;
 * FALSE with an error when the text is bad. */
gboolean rs_field_location_default(const char *option, rs_geo_location *out, gboolean *have,
                                   GError **error);

/* Decimal year of a Unix time in µs (UTC). */
double rs_field_decimal_year(gint64 unix_us);

/* The field at a place at a Unix time (µs); FALSE with an error when the
 * model cannot be read. */
gboolean rs_field_at(const rs_geo_location *where, gint64 unix_us, rs_wmm_field *out,
                     GError **error);

G_END_DECLS
