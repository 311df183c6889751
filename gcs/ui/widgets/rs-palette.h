/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Drawing colours that match the GTK theme in use (light or dark), read
 * from a widget's own style: what the widgets draw with. Below the
 * widgets; rs-theme.h (the application's) chooses light or dark.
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

G_END_DECLS
