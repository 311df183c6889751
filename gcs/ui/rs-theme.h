/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Light and dark: follows the desktop's colour-scheme preference (the
 * freedesktop settings portal, else GNOME's interface setting) unless the
 * user chose one, and gives widgets drawing colours that match the theme
 * actually in use.
 */
#pragma once

#include <gtk/gtk.h>

G_BEGIN_DECLS

typedef struct {
  gboolean dark;
  GdkRGBA fg, fg_dim, plot_bg, grid, cursor;
  GdkRGBA ok, warn, bad;
  GdkRGBA sky, ground;
  GdkRGBA series[6];
} RsPalette;

#define RS_PALETTE_N_SERIES 6

/* Colours for drawing in widget, chosen by how light its text colour is,
 * so they follow whichever theme is active. */
void rs_palette_for_widget (GtkWidget *widget, RsPalette *out);

/*
 * Keep gtk-application-prefer-dark-theme in step with the desktop and with
 * the "color-scheme" key of settings ("default" follows the desktop).
 * settings may be NULL (then the desktop alone decides).
 */
void rs_theme_follow_desktop (GSettings *settings);

/* What the desktop asks for: 0 no preference, 1 dark, 2 light. */
int rs_theme_desktop_preference (void);

G_END_DECLS
