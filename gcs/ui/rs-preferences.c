/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-preferences.h"

#include "rs-field-model.h"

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

static char *
rs_preferences_field_text (GSettings *settings)
{
  if (!g_settings_get_boolean (settings, "location-set"))
    return g_strdup ("Without a location the compass shows magnetic north, and the "
                     "calibration's field is checked against the Earth's range only.");
  rs_geo_location w = { g_settings_get_double (settings, "latitude-deg"),
                        g_settings_get_double (settings, "longitude-deg"),
                        g_settings_get_double (settings, "height-m") };
  rs_wmm_field f;
  g_autoptr (GError) err = NULL;
  if (!rs_field_at (&w, g_get_real_time (), &f, &err))
    return g_strdup_printf ("%s: headings stay magnetic.", err->message);
  const rs_wmm_model *m = rs_field_model_get (NULL);
  char warn[600];
  rs_wmm_flags_text (m, &f, warn, sizeof warn);
  return g_strdup_printf ("%s here today: declination %+.2f° (true = magnetic %+.2f°), "
                          "inclination %.2f°, field %.1f µT.%s%s",
                          m->name, f.declination_deg, f.declination_deg, f.inclination_deg,
                          f.total_uT, *warn ? " " : "", warn);
}

static void
show_field (GSettings *settings, const char *key, GtkLabel *label)
{
  if (key && !g_str_equal (key, "location-set") && !g_str_has_suffix (key, "-deg")
      && !g_str_equal (key, "height-m"))
    return;
  g_autofree char *text = rs_preferences_field_text (settings);
  gtk_label_set_text (label, text);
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
  static const char *const unit_names[]
      = { "SI (m/s², rad/s, µT, m)", "Practical (g, °/s, µT, cm)", NULL };
  GtkWidget *units = gtk_drop_down_new_from_strings (unit_names);
  g_settings_bind_with_mapping (settings, "units", units, "selected", G_SETTINGS_BIND_DEFAULT,
                                enum_to_index, index_to_enum, (gpointer) unit_nicks, NULL);
  row (grid, 0, "Units", units,
       "Recordings and exports are always SI; this is only what is shown.");

  /* the location: true north and the Earth's field from the World
   * Magnetic Model (the core reads it, calib evaluates it) */
  GtkWidget *place = gtk_box_new (GTK_ORIENTATION_HORIZONTAL, 6);
  GtkWidget *use = gtk_switch_new ();
  gtk_widget_set_valign (use, GTK_ALIGN_CENTER);
  gtk_widget_set_tooltip_text (use, "Use a location: true north and the Earth's field there");
  gtk_accessible_update_property (GTK_ACCESSIBLE (use), GTK_ACCESSIBLE_PROPERTY_LABEL,
                                  "Use a location", -1);
  g_settings_bind (settings, "location-set", use, "active", G_SETTINGS_BIND_DEFAULT);
  gtk_box_append (GTK_BOX (place), use);
  static const struct {
    const char *key, *tip;
    double lo, hi, step;
    int digits;
  } spins[] = {
    { "latitude-deg", "Latitude, degrees north (south negative)", -90, 90, 0.01, 4 },
    { "longitude-deg", "Longitude, degrees east (west negative)", -180, 180, 0.01, 4 },
    { "height-m", "Height above the WGS84 ellipsoid, metres", -1000, 100000, 10, 0 },
  };
  for (guint i = 0; i < G_N_ELEMENTS (spins); i++)
    {
      GtkWidget *s = gtk_spin_button_new_with_range (spins[i].lo, spins[i].hi, spins[i].step);
      gtk_spin_button_set_digits (GTK_SPIN_BUTTON (s), (guint) spins[i].digits);
      gtk_widget_set_tooltip_text (s, spins[i].tip);
      gtk_accessible_update_property (GTK_ACCESSIBLE (s), GTK_ACCESSIBLE_PROPERTY_LABEL,
                                      spins[i].tip, -1);
      g_settings_bind (settings, spins[i].key, s, "value", G_SETTINGS_BIND_DEFAULT);
      g_settings_bind (settings, "location-set", s, "sensitive", G_SETTINGS_BIND_GET);
      gtk_widget_set_hexpand (s, TRUE);
      gtk_box_append (GTK_BOX (place), s);
    }
  row (grid, 2, "Location (lat °, lon °, height m)", place, NULL);
  GtkWidget *field = gtk_label_new (NULL);
  gtk_label_set_xalign (GTK_LABEL (field), 0);
  gtk_label_set_wrap (GTK_LABEL (field), TRUE);
  gtk_label_set_max_width_chars (GTK_LABEL (field), 48);
  gtk_widget_add_css_class (field, "dim-label");
  gtk_widget_set_name (field, "location-field");
  gtk_grid_attach (grid, field, 1, 3, 1, 1);
  g_signal_connect_object (settings, "changed", G_CALLBACK (show_field), field, 0);
  show_field (settings, NULL, GTK_LABEL (field));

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
