/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-preferences.h"

static GtkWidget *
row (GtkGrid *grid, int y, const char *label, GtkWidget *w, const char *hint)
{
  GtkWidget *l = gtk_label_new (label);
  gtk_label_set_xalign (GTK_LABEL (l), 1);
  gtk_grid_attach (grid, l, 0, y, 1, 1);
  gtk_widget_set_hexpand (w, TRUE);
  gtk_grid_attach (grid, w, 1, y, 1, 1);
  if (hint)
    {
      GtkWidget *h = gtk_label_new (hint);
      gtk_label_set_xalign (GTK_LABEL (h), 0);
      gtk_label_set_wrap (GTK_LABEL (h), TRUE);
      gtk_label_set_max_width_chars (GTK_LABEL (h), 48);
      gtk_widget_add_css_class (h, "dim-label");
      gtk_grid_attach (grid, h, 1, y + 1, 1, 1);
    }
  return w;
}

/* enum key <-> drop-down index */
static gboolean
enum_to_index (GValue *value, GVariant *v, gpointer nicks)
{
  const char *s = g_variant_get_string (v, NULL);
  const char *const *n = nicks;
  for (guint i = 0; n[i]; i++)
    if (g_str_equal (n[i], s))
      {
        g_value_set_uint (value, i);
        return TRUE;
      }
  return FALSE;
}

static GVariant *
index_to_enum (const GValue *value, const GVariantType *t, gpointer nicks)
{
  const char *const *n = nicks;
  guint i = g_value_get_uint (value);
  return i < g_strv_length ((char **) n) ? g_variant_new_string (n[i]) : NULL;
}

GtkWindow *
rs_preferences_new (GSettings *settings, GtkWindow *parent)
{
  GtkWindow *win = GTK_WINDOW (gtk_window_new ());
  gtk_window_set_title (win, "Preferences");
  gtk_window_set_transient_for (win, parent);
  gtk_window_set_modal (win, TRUE);
  gtk_window_set_default_size (win, 520, -1);
  GtkGrid *grid = GTK_GRID (gtk_grid_new ());
  gtk_grid_set_row_spacing (grid, 8);
  gtk_grid_set_column_spacing (grid, 12);
  gtk_widget_set_margin_start (GTK_WIDGET (grid), 18);
  gtk_widget_set_margin_end (GTK_WIDGET (grid), 18);
  gtk_widget_set_margin_top (GTK_WIDGET (grid), 18);
  gtk_widget_set_margin_bottom (GTK_WIDGET (grid), 18);

  static const char *const unit_nicks[] = { "si", "practical", NULL };
  static const char *const unit_names[] = { "SI (m/s², rad/s, µT, m)", "Practical (g, °/s, µT, cm)", NULL };
  GtkWidget *units = gtk_drop_down_new_from_strings (unit_names);
  g_settings_bind_with_mapping (settings, "units", units, "selected", G_SETTINGS_BIND_DEFAULT,
                                enum_to_index, index_to_enum, (gpointer) unit_nicks, NULL);
  row (grid, 0, "Units", units, "Recordings and exports are always SI; this is only what is shown.");

  GtkWidget *decl = gtk_spin_button_new_with_range (-180, 180, 0.1);
  gtk_spin_button_set_digits (GTK_SPIN_BUTTON (decl), 1);
  g_settings_bind (settings, "declination-deg", decl, "value", G_SETTINGS_BIND_DEFAULT);
  row (grid, 2, "Declination (°, east +)", decl,
       "Added to the magnetic heading for the true heading. Look it up for your place "
       "(a world magnetic model calculator).");

  GtkWidget *window = gtk_spin_button_new_with_range (1, 3600, 1);
  g_settings_bind (settings, "chart-window-s", window, "value", G_SETTINGS_BIND_DEFAULT);
  row (grid, 4, "Chart window (s)", window, NULL);

  GtkWidget *history = gtk_spin_button_new_with_range (1, 240, 1);
  g_settings_bind (settings, "chart-history-min", history, "value", G_SETTINGS_BIND_DEFAULT);
  row (grid, 5, "Chart history (min)", history, "How far back the live charts can scroll.");

  static const char *const scheme_nicks[] = { "default", "light", "dark", NULL };
  static const char *const scheme_names[] = { "Follow the desktop", "Light", "Dark", NULL };
  GtkWidget *scheme = gtk_drop_down_new_from_strings (scheme_names);
  g_settings_bind_with_mapping (settings, "color-scheme", scheme, "selected",
                                G_SETTINGS_BIND_DEFAULT, enum_to_index, index_to_enum,
                                (gpointer) scheme_nicks, NULL);
  row (grid, 7, "Appearance", scheme, NULL);

  GtkWidget *lib = gtk_entry_new ();
  gtk_entry_set_placeholder_text (GTK_ENTRY (lib), "default: ~/.local/share/rigscope/rigscope.db");
  g_settings_bind (settings, "library", lib, "text", G_SETTINGS_BIND_DEFAULT);
  row (grid, 8, "Recordings library", lib, "An SQLite file; $RIGSCOPE_DB and --db override it.");

  gtk_window_set_child (win, GTK_WIDGET (grid));
  return win;
}
