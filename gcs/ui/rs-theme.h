/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Light and dark: follows the desktop's colour-scheme preference (the
 * freedesktop settings portal, else GNOME's interface setting) unless the
 * user chose one. The widgets' drawing colours for the theme in use are
 * widgets/rs-palette.h's.
 */
#pragma once

#include <gtk/gtk.h>

G_BEGIN_DECLS

/*
 * Keep gtk-application-prefer-dark-theme in step with the desktop and with
 * the "color-scheme" key of settings ("default" follows the desktop).
 * settings may be NULL (then the desktop alone decides).
 */
void rs_theme_follow_desktop (GSettings *settings);

G_END_DECLS
