/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * A compass rose, north up, with the rig's heading as a needle: magnetic
 * and true (with the declination) read out, and a warning when the
 * heading cannot be trusted (no calibration, a disturbed field, too much
 * tilt). The heading and its flags come from calib. Properties (read-only,
 * notified on change): "magnetic" and "true-heading" (radians clockwise
 * from north), "flags" (RsCompassFlags), "text" (the read-out, e.g.
 * "61.2° true · 59.1° magnetic · declination +2.1°") and "warning" (the
 * warning shown, NULL when none).
 */
#pragma once

#include <gtk/gtk.h>

G_BEGIN_DECLS

typedef enum {
  RS_COMPASS_OK = 0,
  RS_COMPASS_UNCALIBRATED = 1 << 0,
  RS_COMPASS_DISTURBED = 1 << 1,
  RS_COMPASS_TILTED = 1 << 2,
} RsCompassFlags;

#define RS_TYPE_COMPASS_FLAGS (rs_compass_flags_get_type ())
GType rs_compass_flags_get_type (void);

#define RS_TYPE_COMPASS (rs_compass_get_type ())
G_DECLARE_FINAL_TYPE (RsCompass, rs_compass, RS, COMPASS, GtkWidget)

GtkWidget *rs_compass_new (void);
/* Headings in radians clockwise from north; flags say what is wrong. */
void rs_compass_set_heading (RsCompass *self, double magnetic, double true_heading,
                             RsCompassFlags flags);
void rs_compass_clear (RsCompass *self);
/* Which north the heading has: true_north with the declination used (from
 * the location), or magnetic (no location), which the read-out says. */
void rs_compass_set_north (RsCompass *self, gboolean true_north, double declination_deg);

G_END_DECLS
