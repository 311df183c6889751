/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The HC-SR04 reading: the distance large, a bar over the sensor's 4 m,
 * and what is wrong when there is no distance (no echo, no sensor). The
 * text shown is the read-only property "text" (notified on change). */
#pragma once

#include <gtk/gtk.h>

G_BEGIN_DECLS

typedef enum {
  RS_RANGE_STATE_NONE, /* nothing received yet */
  RS_RANGE_STATE_OK,
  RS_RANGE_STATE_NO_ECHO,   /* nothing within reach, or a soft target */
  RS_RANGE_STATE_NO_SENSOR, /* the echo line never rose */
} RsRangeState;

#define RS_TYPE_RANGE_READOUT (rs_range_readout_get_type ())
G_DECLARE_FINAL_TYPE (RsRangeReadout, rs_range_readout, RS, RANGE_READOUT, GtkWidget)

GtkWidget *rs_range_readout_new (void);
/* distance in m (ignored unless state is OK); temperature used for the
 * speed of sound in °C (NAN when unknown) */
void rs_range_readout_set (RsRangeReadout *self, RsRangeState state, double distance_m,
                           double temperature_c);
/* "practical" units show centimetres */
void rs_range_readout_set_centimetres (RsRangeReadout *self, gboolean cm);

G_END_DECLS
