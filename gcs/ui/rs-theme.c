/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-theme.h"

/* ---- following the desktop -------------------------------------------- */

static GDBusProxy *portal;
static GSettings *user_settings;
static GSettings *gnome_interface;
static int portal_pref = -1; /* -1: no portal answer */

static int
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
  g_autofree char *choice = user_settings ? g_settings_get_string (user_settings, "color-scheme")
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
portal_changed (GDBusProxy *proxy, const char *sender, const char *signal, GVariant *params,
                gpointer data)
{
  if (g_strcmp0 (signal, "SettingChanged") != 0)
    return;
  const char *ns, *key;
  g_autoptr (GVariant) value = NULL;
  g_variant_get (params, "(&s&sv)", &ns, &key, &value);
  if (g_strcmp0 (ns, "org.freedesktop.appearance") == 0 && g_strcmp0 (key, "color-scheme") == 0)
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
  g_autoptr (GSettingsSchema) schema
      = src ? g_settings_schema_source_lookup (src, "org.gnome.desktop.interface", TRUE) : NULL;
  if (schema && g_settings_schema_has_key (schema, "color-scheme") && !gnome_interface)
    {
      gnome_interface = g_settings_new ("org.gnome.desktop.interface");
      g_signal_connect (gnome_interface, "changed::color-scheme", G_CALLBACK (apply), NULL);
    }
  /* no session bus (tests, ssh): the portal is skipped quietly */
  if (!portal && g_getenv ("DBUS_SESSION_BUS_ADDRESS"))
    g_dbus_proxy_new_for_bus (G_BUS_TYPE_SESSION,
                              G_DBUS_PROXY_FLAGS_DO_NOT_AUTO_START_AT_CONSTRUCTION, NULL,
                              "org.freedesktop.portal.Desktop", "/org/freedesktop/portal/desktop",
                              "org.freedesktop.portal.Settings", NULL, portal_ready, NULL);
  apply ();
}
