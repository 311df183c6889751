/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Fixture sessions for the GUI tests, made the way real ones are: proto
 * frames (rs_encode) of a synthetic motion go through the core's ingest and
 * its recorder into a library file. The motion and sensor noise are the
 * model's synthetic data (rs_synth); the magnetometer can be given hard and
 * soft iron so the calibration wizard has something to fit.
 */
#pragma once

#include <glib.h>

typedef struct {
  double seconds;
  gboolean planar;        /* turn about the vertical only (bad calibration data) */
  double hard_iron[3];    /* µT, body frame */
  double soft_iron[3][3]; /* reading = soft_iron · field + hard_iron */
  double range_m;         /* mean distance to the floor */
  unsigned long seed;
  const char *truth_csv; /* also write the truth here, as rig-sim --truth does */
} UiFixtureSpec;

void ui_fixture_spec_default (UiFixtureSpec *spec);
/* A new session in the library at db_path; returns its id, 0 on error. */
gint64 ui_fixture_make_session (const char *db_path, const UiFixtureSpec *spec, GError **error);
/* A fresh temporary library path (in a new temporary folder). */
char *ui_fixture_temp_db (void);
