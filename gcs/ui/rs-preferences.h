/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The preferences window: units, the location (true north and the
 * Earth's field from the World Magnetic Model), chart window and history,
 * light or dark, the library file; bound straight to the settings. */
#pragma once

#include <gtk/gtk.h>

G_BEGIN_DECLS

GtkWindow *rs_preferences_new (GSettings *settings, GtkWindow *parent);

G_END_DECLS
