/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The wizard's table of quality checks: for each of calib's gates its
 * measured value, the limit from calib's options, and pass / fail / not
 * checked as calib decided (its failed bits). Words and numbers only.
 */
#pragma once

#include <glib.h>

#include "rs_accel.h"
#include "rs_gyro.h"
#include "rs_mag.h"

G_BEGIN_DECLS

typedef enum { RS_GATE_PASS, RS_GATE_FAIL, RS_GATE_NOT_CHECKED } RsGateVerdict;

#define RS_CALIB_MAX_GATES 14

typedef struct {
  const char *name;
  char value[64];
  char limit[64];
  RsGateVerdict verdict;
} RsCalibGate;

const char *rs_calib_gate_verdict_name (RsGateVerdict v); /* "pass", "fail", "not checked" */

guint rs_calib_mag_gates (const rs_mag_quality *q, const rs_mag_options *o, RsCalibGate *out);
guint rs_calib_accel_gates (const rs_accel6 *c, const rs_calib *result, RsCalibGate *out);
guint rs_calib_gyro_gates (const rs_gyro_bias *c, const rs_calib *result, RsCalibGate *out);

/* The calibration's numbers as a few lines of text (q may be NULL). */
char *rs_calib_describe (const rs_calib *c, const rs_mag_quality *q);

G_END_DECLS
