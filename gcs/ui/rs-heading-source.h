/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The live heading: the magnetometer calibration in use and the
 * declination, turned into the telemetry view's heading callback with
 * calib's tilt-compensated heading (rs_heading_from_raw). Holds no maths.
 */
#pragma once

#include <glib.h>

#include "rs_calib.h"
#include "rs-compass.h"

G_BEGIN_DECLS

typedef struct {
  gboolean have;
  rs_calib mag;
  double declination_deg;
  gint64 store_id; /* the calibration's id in the library, 0 when not stored */
} RsHeadingSource;

void     rs_heading_source_init (RsHeadingSource *h);
void     rs_heading_source_set (RsHeadingSource *h, const rs_calib *mag, gint64 store_id);
void     rs_heading_source_clear (RsHeadingSource *h);
/* Parse the calibration JSON from the store; FALSE (and nothing changed)
 * when it does not parse, with why in error. */
gboolean rs_heading_source_set_json (RsHeadingSource *h, const char *json, gint64 store_id,
                                     GError **error);
/* An RsHeadingFunc: user_data is the RsHeadingSource. */
gboolean rs_heading_source_func (gpointer user_data, const double mag_raw_uT[3],
                                 const double accel[3], double mag_cal_uT[3],
                                 double *heading_mag, double *heading_true,
                                 RsCompassFlags *flags);

G_END_DECLS
