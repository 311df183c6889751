/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The preferences window: units, the location (true north and the
 * Earth's field from the World Magnetic Model), chart window and history,
 * light or dark, the library file; bound straight to the settings. */
#pragma once

#include <gtk/gtk.h>

G_BEGIN_DECLS

GtkWindow *rs_preferences_new (GSettings *settings, GtkWindow *parent);
/* What the location's line says: the model's declination, inclination and
 * field there today, or why there are none. Free it. */
char *rs_preferences_field_text (GSettings *settings);

G_END_DECLS
