/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-application.h"

#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <epoxy/gl.h>
#include <glib-unix.h>

#include "rs-debug.h"
#include "rs-preferences.h"
#include "rs-render.h"
#include "rs-theme.h"
#include "rs-window.h"
#include "sim_scenarios.h"

#define RESOURCE_BASE "/io/github/rigscope/Rigscope"

/* rig-sim's scenarios, from its list: a typo is said here rather than as
 * the emulated rig's exit status */
#define SCENARIO_NAME(e, name, what) name,
static const char *const sim_scenarios[] = { SIM_SCENARIO_LIST (SCENARIO_NAME) NULL };
#undef SCENARIO_NAME

static const char *
scenario_names (void)
{
  static char *text;
  if (!text)
    text = g_strjoinv (", ", (char **) sim_scenarios);
  return text;
}

struct _RsApplication {
  GtkApplication parent_instance;
  GSettings *settings;
  gboolean sim;
  char *scenario, *port, *db, *session, *page;
  int baud;
};

G_DEFINE_FINAL_TYPE (RsApplication, rs_application, GTK_TYPE_APPLICATION)

static GSettings *
rs_settings_new (void)
{
  GSettingsSchemaSource *def = g_settings_schema_source_get_default ();
  g_autoptr (GSettingsSchema) schema
      = def ? g_settings_schema_source_lookup (def, RS_APP_ID, TRUE) : NULL;
#ifdef RS_SCHEMA_BUILD_DIR
  if (!schema && g_file_test (RS_SCHEMA_BUILD_DIR "/gschemas.compiled", G_FILE_TEST_EXISTS))
    {
      g_autoptr (GSettingsSchemaSource) src
          = g_settings_schema_source_new_from_directory (RS_SCHEMA_BUILD_DIR, def, FALSE, NULL);
      if (src)
        schema = g_settings_schema_source_lookup (src, RS_APP_ID, FALSE);
    }
#endif
  if (!schema)
    {
      g_warning ("The settings schema %s is not installed: settings will not be kept "
                 "(install rigscope, or set GSETTINGS_SCHEMA_DIR to the build's gcs/ui/data)",
                 RS_APP_ID);
      return NULL;
    }
  return g_settings_new_full (schema, NULL, NULL);
}

/* Whether GL here is drawn by the CPU (Mesa's llvmpipe, softpipe). */
static gboolean
gl_is_software (GdkDisplay *display)
{
  g_autoptr (GError) err = NULL;
  g_autoptr (GdkGLContext) ctx = gdk_display_create_gl_context (display, &err);
  if (!ctx || !gdk_gl_context_realize (ctx, &err))
    return FALSE; /* no GL at all: the cairo renderer is used anyway */
  gdk_gl_context_make_current (ctx);
  const char *r = (const char *) glGetString (GL_RENDERER);
  gboolean sw = r && (strstr (r, "llvmpipe") || strstr (r, "softpipe") || strstr (r, "swrast"));
  g_debug ("GL renderer: %s%s", r ? r : "?", sw ? " (software)" : "");
  gdk_gl_context_clear_current ();
  return sw;
}

void
rs_application_load_style (void)
{
  static gboolean done;
  GdkDisplay *display = gdk_display_get_default ();
  if (done || !display)
    return;
  done = TRUE;
  GtkCssProvider *css = gtk_css_provider_new ();
  gtk_css_provider_load_from_resource (css, RESOURCE_BASE "/style.css");
  gtk_style_context_add_provider_for_display (display, GTK_STYLE_PROVIDER (css),
                                              GTK_STYLE_PROVIDER_PRIORITY_APPLICATION);
  g_object_unref (css);
  if (gl_is_software (display))
    {
      /* and GTK's cairo renderer repaints only what changed, where the GL
       * one on llvmpipe repaints the whole window: a third of the CPU. GL
       * views (the attitude) still draw with GL. GSK_RENDERER overrides. */
      if (!g_getenv ("GSK_RENDERER"))
        g_setenv ("GSK_RENDERER", "cairo", FALSE);
      GtkCssProvider *sw = gtk_css_provider_new ();
      gtk_css_provider_load_from_resource (sw, RESOURCE_BASE "/software-gl.css");
      gtk_style_context_add_provider_for_display (display, GTK_STYLE_PROVIDER (sw),
                                                  GTK_STYLE_PROVIDER_PRIORITY_APPLICATION + 1);
      g_object_unref (sw);
    }
  gtk_icon_theme_add_resource_path (gtk_icon_theme_get_for_display (display),
                                    RESOURCE_BASE "/icons");
  gtk_window_set_default_icon_name (RS_APP_ID);
}

static void
on_quit (GSimpleAction *a, GVariant *p, gpointer app)
{
  /* a copy, each window held: closing one destroys it and takes its node
   * out of the application's own list while this walks it */
  GList *windows = NULL;
  for (GList *l = gtk_application_get_windows (GTK_APPLICATION (app)); l; l = l->next)
    windows = g_list_prepend (windows, g_object_ref (l->data));
  for (GList *l = windows; l; l = l->next)
    gtk_window_close (GTK_WINDOW (l->data));
  g_list_free_full (windows, g_object_unref);
}

/* SIGTERM, SIGINT (Ctrl-C in the terminal) and SIGHUP (the terminal
 * closed) close the windows as the close button does: the recording ends
 * cleanly and the emulated rig is stopped, not left running orphaned. */
static gboolean
on_signal (gpointer app)
{
  on_quit (NULL, NULL, app);
  return G_SOURCE_CONTINUE;
}

static void
on_about (GSimpleAction *a, GVariant *p, gpointer app)
{
  static const char *authors[] = { "The rigscope developers", NULL };
  gtk_show_about_dialog (gtk_application_get_active_window (GTK_APPLICATION (app)), "program-name",
                         "rigscope", "logo-icon-name", RS_APP_ID, "version", RIGSCOPE_VERSION,
                         "comments",
                         "Ground station for an Arduino sensor rig: live telemetry, "
                         "recording, replay, calibration and model comparison",
                         "license-type", GTK_LICENSE_GPL_3_0, "authors", authors, NULL);
}

static void
on_preferences (GSimpleAction *a, GVariant *p, gpointer data)
{
  RsApplication *self = data;
  if (!self->settings)
    return;
  GtkWindow *w = rs_preferences_new (self->settings,
                                     gtk_application_get_active_window (GTK_APPLICATION (self)));
  gtk_window_present (w);
}

/* The charts' tiles and GTK's cairo renderer allocate and free buffers of
 * a few hundred kB to a few MB every frame. glibc serves such sizes by
 * mmap until it has seen some freed, and hands the heap's top back to the
 * system past a small threshold, so a jump of the timeline (every tile
 * new at once) paid a page fault and a clearing by the kernel for each
 * page: the first drags took 3 to 5 times as long as later ones. In the
 * heap, freed buffers are reused. */
static void
keep_frame_buffers_in_heap (void)
{
#ifdef __GLIBC__
  mallopt (M_MMAP_THRESHOLD, 16 << 20);
  mallopt (M_TRIM_THRESHOLD, 64 << 20);
#endif
}

static void
rs_application_startup (GApplication *app)
{
  keep_frame_buffers_in_heap ();
  RsApplication *self = RS_APPLICATION (app);
  G_APPLICATION_CLASS (rs_application_parent_class)->startup (app);
  rs_application_load_style ();
  self->settings = rs_settings_new ();
  rs_theme_follow_desktop (self->settings);

  static const GActionEntry entries[] = {
    { "quit", on_quit, NULL, NULL, NULL, { 0 } },
    { "about", on_about, NULL, NULL, NULL, { 0 } },
    { "preferences", on_preferences, NULL, NULL, NULL, { 0 } },
  };
  g_action_map_add_action_entries (G_ACTION_MAP (app), entries, G_N_ELEMENTS (entries), app);
  static const int stop_signals[] = { SIGTERM, SIGINT, SIGHUP };
  for (guint i = 0; i < G_N_ELEMENTS (stop_signals); i++)
    g_unix_signal_add (stop_signals[i], on_signal, app);
  static const struct {
    const char *action;
    const char *accels[3];
  } accels[] = {
    { "app.quit", { "<Control>q", NULL } },
    { "app.preferences", { "<Control>comma", NULL } },
    { "win.connect", { "<Control>k", NULL } },
    { "win.record", { "<Control>r", NULL } },
    { "win.page::live", { "<Alt>1", NULL } },
    { "win.page::replay", { "<Alt>2", NULL } },
    { "win.page::calibrate", { "<Alt>3", NULL } },
    { "win.page::model", { "<Alt>4", NULL } },
    { "win.page::airframe", { "<Alt>5", NULL } },
    { "win.pause-charts", { "<Control>space", NULL } },
    { "win.replay-play", { "<Control>p", NULL } },
    { "win.replay-step(-1)", { "<Control>bracketleft", NULL } },
    { "win.replay-step(1)", { "<Control>bracketright", NULL } },
    { "win.export-csv", { "<Control>e", NULL } },
  };
  for (guint i = 0; i < G_N_ELEMENTS (accels); i++)
    gtk_application_set_accels_for_action (GTK_APPLICATION (app), accels[i].action,
                                           accels[i].accels);
}

/* For end-to-end tests of the real program (the sim test, demos): with
 * RIGSCOPE_DEBUG=quit-after=S (rs-debug.h) it quits after S seconds,
 * saving the window to the debug key screenshot=F (a PNG) first when that
 * is set, and says which renderer drew how many frames (the CPU benchmark). */
static guint frames_painted;
static gint64 first_paint_us;

static void
count_frame (GdkFrameClock *clock, gpointer data)
{
  if (!frames_painted++)
    first_paint_us = g_get_monotonic_time ();
}

static gboolean
quit_after (gpointer data)
{
  RsApplication *self = data;
  GtkWindow *w = gtk_application_get_active_window (GTK_APPLICATION (self));
  if (w && frames_painted > 1)
    g_print ("renderer: %s\nframes painted: %u, %.1f a second\n",
             G_OBJECT_TYPE_NAME (gtk_native_get_renderer (GTK_NATIVE (w))), frames_painted,
             (frames_painted - 1) / ((g_get_monotonic_time () - first_paint_us) * 1e-6));
  g_autofree char *shot = rs_debug_get ("screenshot");
  if (w && shot && *shot)
    {
      g_autoptr (GError) err = NULL;
      if (!rs_widget_save_png (GTK_WIDGET (w), shot, &err))
        g_printerr ("rigscope: screenshot: %s\n", err->message);
      else
        g_print ("rigscope: window saved to %s\n", shot);
      if (RS_IS_WINDOW (w))
        rs_window_print_state (RS_WINDOW (w));
    }
  on_quit (NULL, NULL, self);
  return G_SOURCE_REMOVE;
}

static void
rs_application_activate (GApplication *app)
{
  RsApplication *self = RS_APPLICATION (app);
  GtkWindow *existing = gtk_application_get_active_window (GTK_APPLICATION (app));
  if (existing)
    {
      gtk_window_present (existing);
      return;
    }
  RsWindow *win = rs_window_new (self, self->settings);
  if (self->db)
    rs_window_set_library (win, self->db);
  gtk_window_present (GTK_WINDOW (win));
  if (self->sim)
    rs_window_start_sim (win, self->scenario ? self->scenario : "tumble");
  else if (self->port)
    rs_window_connect (win, self->port, self->baud > 0 ? (guint) self->baud : 0);
  if (self->session)
    rs_window_open_session (win, self->session);
  /* last: connecting shows Live and a session Replay, unless a page is asked for */
  if (self->page)
    rs_window_show_page (win, self->page);
  g_autofree char *quit = rs_debug_get ("quit-after");
  if (quit && *quit)
    {
      g_signal_connect (gtk_widget_get_frame_clock (GTK_WIDGET (win)), "after-paint",
                        G_CALLBACK (count_frame), NULL);
      g_timeout_add ((guint) (g_ascii_strtod (quit, NULL) * 1000), quit_after, self);
    }
}

static int
rs_application_handle_local_options (GApplication *app, GVariantDict *opts)
{
  RsApplication *self = RS_APPLICATION (app);
  if (g_variant_dict_contains (opts, "version"))
    {
      g_print ("rigscope %s\n", RIGSCOPE_VERSION);
      return 0;
    }
  rs_debug_check ();
  g_variant_dict_lookup (opts, "sim", "b", &self->sim);
  g_variant_dict_lookup (opts, "scenario", "s", &self->scenario);
  g_variant_dict_lookup (opts, "port", "s", &self->port);
  g_variant_dict_lookup (opts, "baud", "i", &self->baud);
  g_variant_dict_lookup (opts, "db", "^ay", &self->db); /* a file name: bytes */
  g_variant_dict_lookup (opts, "session", "s", &self->session);
  g_variant_dict_lookup (opts, "page", "s", &self->page);
  if (self->page
      && !g_strv_contains (
          (const char *[]){ "live", "replay", "calibrate", "model", "airframe", NULL }, self->page))
    {
      g_printerr ("rigscope: unknown page '%s': use live, replay, calibrate, model or airframe\n",
                  self->page);
      return 2;
    }
  if (self->scenario && !g_strv_contains (sim_scenarios, self->scenario))
    {
      g_printerr ("rigscope: unknown scenario '%s': use one of %s\n", self->scenario,
                  scenario_names ());
      return 2;
    }
  if (self->baud < 0)
    {
      g_printerr ("rigscope: --baud must be positive (9600 for the APC-220)\n");
      return 2;
    }
  return -1;
}

static void
rs_application_finalize (GObject *obj)
{
  RsApplication *self = RS_APPLICATION (obj);
  g_clear_object (&self->settings);
  g_free (self->scenario);
  g_free (self->port);
  g_free (self->db);
  g_free (self->session);
  g_free (self->page);
  G_OBJECT_CLASS (rs_application_parent_class)->finalize (obj);
}

static void
rs_application_class_init (RsApplicationClass *klass)
{
  G_OBJECT_CLASS (klass)->finalize = rs_application_finalize;
  G_APPLICATION_CLASS (klass)->startup = rs_application_startup;
  G_APPLICATION_CLASS (klass)->activate = rs_application_activate;
  G_APPLICATION_CLASS (klass)->handle_local_options = rs_application_handle_local_options;
}

static void
rs_application_init (RsApplication *self)
{
  static char *scenario_help;
  if (!scenario_help)
    scenario_help
        = g_strdup_printf ("The emulated rig's motion (default tumble): %s", scenario_names ());
  const GOptionEntry options[] = {
    { "sim", 0, 0, G_OPTION_ARG_NONE, NULL, "Start the emulated rig (rig-sim) and connect to it",
      NULL },
    { "scenario", 0, 0, G_OPTION_ARG_STRING, NULL, scenario_help, "NAME" },
    { "port", 'p', 0, G_OPTION_ARG_STRING, NULL, "Connect to this serial port at start", "PATH" },
    { "baud", 'b', 0, G_OPTION_ARG_INT, NULL, "Baud rate (default: the last one, 9600)", "BAUD" },
    { "db", 0, 0, G_OPTION_ARG_FILENAME, NULL,
      "The recordings library (default: $RIGSCOPE_DB or ~/.local/share/rigscope/rigscope.db)",
      "FILE" },
    { "session", 's', 0, G_OPTION_ARG_STRING, NULL,
      "Open this recorded session in the Replay page (an id or 'last')", "ID" },
    { "page", 0, 0, G_OPTION_ARG_STRING, NULL,
      "Page to show first: live, replay, calibrate, model, airframe", "NAME" },
    { "version", 0, 0, G_OPTION_ARG_NONE, NULL, "Print the version and exit", NULL },
    { NULL }
  };
  g_application_add_main_option_entries (G_APPLICATION (self), options);
  g_application_set_option_context_summary (G_APPLICATION (self),
                                            "Ground station for the rigscope sensor rig.\n\n"
                                            "  rigscope --sim        the emulated rig, live\n"
                                            "  rigscope -p /dev/ttyUSB0\n"
                                            "  rigscope --session last --page replay");
}

RsApplication *
rs_application_new (void)
{
  return g_object_new (RS_TYPE_APPLICATION, "application-id", RS_APP_ID, "flags",
                       G_APPLICATION_NON_UNIQUE, "resource-base-path", RESOURCE_BASE, NULL);
}
