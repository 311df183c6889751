/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-theme.h"

static void
rgba (GdkRGBA *c, guint32 hex, float alpha)
{
  c->red = ((hex >> 16) & 0xff) / 255.f;
  c->green = ((hex >> 8) & 0xff) / 255.f;
  c->blue = (hex & 0xff) / 255.f;
  c->alpha = alpha;
}

void
rs_palette_for_widget (GtkWidget *widget, RsPalette *p)
{
  GdkRGBA fg;
  gtk_style_context_get_color (gtk_widget_get_style_context (widget), &fg);
  /* light text means a dark theme */
  float luma = 0.2126f * fg.red + 0.7152f * fg.green + 0.0722f * fg.blue;
  p->dark = luma > 0.5f;
  p->fg = fg;
  p->fg_dim = fg;
  p->fg_dim.alpha = 0.6f;
  if (p->dark)
    {
      rgba (&p->plot_bg, 0x1e1e1e, 1);
      rgba (&p->grid, 0xffffff, 0.12f);
      rgba (&p->cursor, 0xf6f5f4, 0.7f);
      rgba (&p->ok, 0x57e389, 1);
      rgba (&p->warn, 0xf8e45c, 1);
      rgba (&p->bad, 0xff7b63, 1);
      rgba (&p->sky, 0x1a4a7a, 1);
      rgba (&p->ground, 0x5c3e20, 1);
      static const guint32 s[RS_PALETTE_N_SERIES] = {
        0xff7b63, 0x8ff0a4, 0x99c1f1, 0xffbe6f, 0xdc8add, 0xf6f5f4 };
      for (guint i = 0; i < RS_PALETTE_N_SERIES; i++)
        rgba (&p->series[i], s[i], 1);
    }
  else
    {
      rgba (&p->plot_bg, 0xffffff, 1);
      rgba (&p->grid, 0x000000, 0.10f);
      rgba (&p->cursor, 0x241f31, 0.6f);
      rgba (&p->ok, 0x26a269, 1);
      rgba (&p->warn, 0xc64600, 1);
      rgba (&p->bad, 0xc01c28, 1);
      rgba (&p->sky, 0x62a0ea, 1);
      rgba (&p->ground, 0x986a44, 1);
      static const guint32 s[RS_PALETTE_N_SERIES] = {
        0xc01c28, 0x26a269, 0x1c71d8, 0xe66100, 0x813d9c, 0x3d3846 };
      for (guint i = 0; i < RS_PALETTE_N_SERIES; i++)
        rgba (&p->series[i], s[i], 1);
    }
}

/* ---- following the desktop -------------------------------------------- */

static GDBusProxy *portal;
static GSettings *user_settings;
static GSettings *gnome_interface;
static int portal_pref = -1; /* -1: no portal answer */

int
rs_theme_desktop_preference (void)
{
  if (portal_pref >= 0)
    return portal_pref;
  if (gnome_interface)
    {
      g_autofree char *s = g_settings_get_string (gnome_interface, "color-scheme");
      if (g_strcmp0 (s, "prefer-dark") == 0)
        return 1;
      if (g_strcmp0 (s, "prefer-light") == 0)
        return 2;
    }
  return 0;
}

static void
apply (void)
{
  GtkSettings *gs = gtk_settings_get_default ();
  if (!gs)
    return;
  g_autofree char *choice = user_settings
    ? g_settings_get_string (user_settings, "color-scheme")
    : g_strdup ("default");
  gboolean dark;
  if (g_strcmp0 (choice, "dark") == 0)
    dark = TRUE;
  else if (g_strcmp0 (choice, "light") == 0)
    dark = FALSE;
  else
    dark = rs_theme_desktop_preference () == 1;
  g_object_set (gs, "gtk-application-prefer-dark-theme", dark, NULL);
}

static void
portal_value (GVariant *v)
{
  if (!v)
    return;
  /* Read() wraps the value in one or two variants, depending on version */
  g_autoptr (GVariant) cur = g_variant_ref (v);
  while (g_variant_is_of_type (cur, G_VARIANT_TYPE_VARIANT))
    {
      GVariant *inner = g_variant_get_variant (cur);
      g_variant_unref (cur);
      cur = inner;
    }
  if (g_variant_is_of_type (cur, G_VARIANT_TYPE_UINT32))
    portal_pref = (int) g_variant_get_uint32 (cur);
}

static void
portal_changed (GDBusProxy *proxy, const char *sender, const char *signal,
                GVariant *params, gpointer data)
{
  if (g_strcmp0 (signal, "SettingChanged") != 0)
    return;
  const char *ns, *key;
  g_autoptr (GVariant) value = NULL;
  g_variant_get (params, "(&s&sv)", &ns, &key, &value);
  if (g_strcmp0 (ns, "org.freedesktop.appearance") == 0
      && g_strcmp0 (key, "color-scheme") == 0)
    {
      portal_value (value);
      apply ();
    }
}

static void
portal_read_done (GObject *src, GAsyncResult *res, gpointer data)
{
  g_autoptr (GVariant) ret = g_dbus_proxy_call_finish (G_DBUS_PROXY (src), res, NULL);
  if (ret)
    {
      g_autoptr (GVariant) v = NULL;
      g_variant_get (ret, "(v)", &v);
      portal_value (v);
      apply ();
    }
}

static void
portal_ready (GObject *src, GAsyncResult *res, gpointer data)
{
  portal = g_dbus_proxy_new_for_bus_finish (res, NULL);
  if (!portal)
    return;
  g_signal_connect (portal, "g-signal", G_CALLBACK (portal_changed), NULL);
  g_dbus_proxy_call (portal, "Read",
                     g_variant_new ("(ss)", "org.freedesktop.appearance", "color-scheme"),
                     G_DBUS_CALL_FLAGS_NONE, 2000, NULL, portal_read_done, NULL);
}

void
rs_theme_follow_desktop (GSettings *settings)
{
  if (settings && !user_settings)
    {
      user_settings = g_object_ref (settings);
      g_signal_connect (settings, "changed::color-scheme", G_CALLBACK (apply), NULL);
    }
  GSettingsSchemaSource *src = g_settings_schema_source_get_default ();
  g_autoptr (GSettingsSchema) schema = src
    ? g_settings_schema_source_lookup (src, "org.gnome.desktop.interface", TRUE)
    : NULL;
  if (schema && g_settings_schema_has_key (schema, "color-scheme") && !gnome_interface)
    {
      gnome_interface = g_settings_new ("org.gnome.desktop.interface");
      g_signal_connect (gnome_interface, "changed::color-scheme", G_CALLBACK (apply), NULL);
    }
  /* no session bus (tests, ssh): the portal is skipped quietly */
  if (!portal && g_getenv ("DBUS_SESSION_BUS_ADDRESS"))
    g_dbus_proxy_new_for_bus (G_BUS_TYPE_SESSION,
                              G_DBUS_PROXY_FLAGS_DO_NOT_AUTO_START_AT_CONSTRUCTION,
                              NULL, "org.freedesktop.portal.Desktop",
                              "/org/freedesktop/portal/desktop",
                              "org.freedesktop.portal.Settings", NULL,
                              portal_ready, NULL);
  apply ();
}
