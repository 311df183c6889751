/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "ui-test-util.h"

#include <glib/gstdio.h>
#include <stdlib.h>

#include "rs-helpers.h"
#include "rs-render.h"

static gboolean
wait_done (gpointer data)
{
  *(gboolean *) data = TRUE;
  return G_SOURCE_REMOVE;
}

void
ui_test_wait (guint ms)
{
  gboolean done = FALSE;
  g_timeout_add (ms, wait_done, &done);
  while (!done)
    g_main_context_iteration (NULL, TRUE);
}

gboolean
ui_test_wait_for (const gboolean *flag, guint timeout_ms)
{
  gint64 end = g_get_monotonic_time () + (gint64) timeout_ms * 1000;
  while (!*flag && g_get_monotonic_time () < end)
    {
      if (!g_main_context_iteration (NULL, FALSE))
        g_usleep (1000);
    }
  return *flag;
}

void
ui_test_drain (void)
{
  /* bounded: a window that keeps drawing always has something ready */
  for (int i = 0; i < 1000 && g_main_context_pending (NULL); i++)
    g_main_context_iteration (NULL, FALSE);
}

gboolean
ui_test_wait_until (UiTestCondition cond, gpointer data, guint timeout_ms)
{
  gint64 end = g_get_monotonic_time () + (gint64) timeout_ms * 1000;
  gboolean ok;
  while (!(ok = cond (data)) && g_get_monotonic_time () < end)
    {
      if (!g_main_context_iteration (NULL, FALSE))
        g_usleep (1000);
    }
  return ok;
}

static gboolean
is_mapped (gpointer widget)
{
  return gtk_widget_get_mapped (widget);
}

static void
on_after_paint (GdkFrameClock *clock, gpointer flag)
{
  *(gboolean *) flag = TRUE;
}

void
ui_test_wait_drawn (GtkWidget *widget)
{
  if (!ui_test_wait_until (is_mapped, widget, UI_TEST_WAIT_MS))
    g_error ("%s was not shown within %d s", G_OBJECT_TYPE_NAME (widget), UI_TEST_WAIT_MS / 1000);
  GdkFrameClock *clock = gtk_widget_get_frame_clock (widget);
  g_assert_nonnull (clock);
  gboolean painted = FALSE;
  gulong id = g_signal_connect (clock, "after-paint", G_CALLBACK (on_after_paint), &painted);
  gtk_widget_queue_draw (widget);
  gboolean ok = ui_test_wait_for (&painted, UI_TEST_WAIT_MS);
  g_signal_handler_disconnect (clock, id);
  if (!ok)
    g_error ("%s was not drawn within %d s", G_OBJECT_TYPE_NAME (widget), UI_TEST_WAIT_MS / 1000);
}

GtkWindow *
ui_test_window (GtkWidget *child, int width, int height)
{
  GtkWindow *win = GTK_WINDOW (gtk_window_new ());
  gtk_window_set_default_size (win, width, height);
  gtk_window_set_child (win, child);
  gtk_window_present (win);
  ui_test_wait_drawn (child);
  return win;
}

static char *
shot_dir (void)
{
  const char *build = g_getenv ("RS_TEST_SCREENSHOTS");
  char *dir = g_strdup (build ? build : "screenshots");
  g_mkdir_with_parents (dir, 0755);
  return dir;
}

GdkTexture *
ui_test_screenshot (GtkWidget *widget, const char *name)
{
  g_autoptr (GError) err = NULL;
  /* a frame drawn first: the picture is laid out as the widget is now */
  ui_test_wait_drawn (widget);
  GdkTexture *tex = rs_widget_render_texture (widget, &err);
  g_assert_no_error (err);
  g_assert_nonnull (tex);
  g_autofree char *dir = shot_dir ();
  g_autofree char *file = g_strconcat (name, ".png", NULL);
  g_autofree char *path = g_build_filename (dir, file, NULL);
  g_assert_true (gdk_texture_save_to_png (tex, path));
  g_test_message ("screenshot: %s", path);
  return tex;
}

static guchar *
pixels (GdkTexture *tex, gsize *stride)
{
  int w = gdk_texture_get_width (tex), h = gdk_texture_get_height (tex);
  *stride = (gsize) w * 4;
  guchar *data = g_malloc (*stride * h);
  gdk_texture_download (tex, data, *stride); /* cairo ARGB32: B G R A */
  return data;
}

static void
clip (GdkTexture *tex, const graphene_rect_t *r, int *x0, int *y0, int *x1, int *y1)
{
  int w = gdk_texture_get_width (tex), h = gdk_texture_get_height (tex);
  *x0 = CLAMP ((int) r->origin.x, 0, w);
  *y0 = CLAMP ((int) r->origin.y, 0, h);
  *x1 = CLAMP ((int) (r->origin.x + r->size.width), 0, w);
  *y1 = CLAMP ((int) (r->origin.y + r->size.height), 0, h);
}

guint
ui_test_count_colour (GdkTexture *tex, const graphene_rect_t *rect, const GdkRGBA *c, int tol)
{
  gsize stride;
  g_autofree guchar *d = pixels (tex, &stride);
  int x0, y0, x1, y1;
  clip (tex, rect, &x0, &y0, &x1, &y1);
  int R = (int) (c->red * 255 + 0.5), G = (int) (c->green * 255 + 0.5),
      B = (int) (c->blue * 255 + 0.5);
  guint n = 0;
  for (int y = y0; y < y1; y++)
    for (int x = x0; x < x1; x++)
      {
        const guchar *p = d + y * stride + x * 4;
        if (abs (p[2] - R) <= tol && abs (p[1] - G) <= tol && abs (p[0] - B) <= tol)
          n++;
      }
  return n;
}

guint
ui_test_count_not_like (GdkTexture *tex, const graphene_rect_t *rect, int bx, int by, int tol)
{
  gsize stride;
  g_autofree guchar *d = pixels (tex, &stride);
  int x0, y0, x1, y1;
  clip (tex, rect, &x0, &y0, &x1, &y1);
  const guchar *b = d + by * stride + bx * 4;
  guint n = 0;
  for (int y = y0; y < y1; y++)
    for (int x = x0; x < x1; x++)
      {
        const guchar *p = d + y * stride + x * 4;
        if (abs (p[0] - b[0]) > tol || abs (p[1] - b[1]) > tol || abs (p[2] - b[2]) > tol)
          n++;
      }
  return n;
}

void
ui_test_bounds_in (GtkWidget *widget, GtkWidget *ancestor, graphene_rect_t *out)
{
  g_assert_true (gtk_widget_compute_bounds (widget, ancestor, out));
}

const char *
ui_test_built_part (const char *env, const char *what)
{
  const char *path = g_getenv (env);
  if (!path || !*path)
    {
      g_printerr ("%s is not set: meson sets it to the %s it built for this test (run it with "
                  "meson test)\n",
                  env, what);
      return NULL;
    }
  if (!g_file_test (path, G_FILE_TEST_EXISTS))
    {
      g_printerr ("%s %s is not there, though meson built it for this test (%s)\n", what, path,
                  env);
      return NULL;
    }
  return path;
}

void
ui_test_remove_dir (const char *dir)
{
  if (!dir)
    return;
  GDir *d = g_dir_open (dir, 0, NULL);
  if (!d)
    return;
  for (const char *name; (name = g_dir_read_name (d));)
    {
      g_autofree char *path = g_build_filename (dir, name, NULL);
      g_remove (path);
    }
  g_dir_close (d);
  g_rmdir (dir);
}

gboolean
ui_test_get_boolean (gpointer object, const char *property)
{
  gboolean v = FALSE;
  g_object_get (object, property, &v, NULL);
  return v;
}

int
ui_test_get_int (gpointer object, const char *property)
{
  int v = 0;
  g_object_get (object, property, &v, NULL);
  return v;
}

guint
ui_test_get_uint (gpointer object, const char *property)
{
  guint v = 0;
  g_object_get (object, property, &v, NULL);
  return v;
}

double
ui_test_get_double (gpointer object, const char *property)
{
  double v = 0;
  g_object_get (object, property, &v, NULL);
  return v;
}

const char *
ui_test_get_string (gpointer object, const char *property)
{
  char *v = NULL;
  g_object_get (object, property, &v, NULL);
  g_autofree char *key = g_strconcat ("ui-test-", property, NULL);
  g_object_set_data_full (G_OBJECT (object), g_intern_string (key), v, g_free);
  return v;
}

static void
value_free (gpointer v)
{
  g_value_unset (v);
  g_free (v);
}

/* The property's value, kept on the object as ui_test_get_string's. */
static const GValue *
kept_value (gpointer object, const char *property)
{
  GValue *v = g_new0 (GValue, 1);
  g_object_get_property (G_OBJECT (object), property, v);
  g_autofree char *key = g_strconcat ("ui-test-", property, NULL);
  g_object_set_data_full (G_OBJECT (object), g_intern_string (key), v, value_free);
  return v;
}

gconstpointer
ui_test_get_boxed (gpointer object, const char *property)
{
  return g_value_get_boxed (kept_value (object, property));
}

GVariant *
ui_test_get_variant (gpointer object, const char *property)
{
  return g_value_get_variant (kept_value (object, property));
}

static void
on_notified (GObject *object, GParamSpec *pspec, gpointer data)
{
  *(gboolean *) data = TRUE;
}

gboolean
ui_test_wait_notify (gpointer object, const char *property, guint timeout_ms)
{
  gboolean notified = FALSE;
  g_autofree char *signal = g_strconcat ("notify::", property, NULL);
  gulong id = g_signal_connect (object, signal, G_CALLBACK (on_notified), &notified);
  ui_test_wait_for (&notified, timeout_ms);
  g_signal_handler_disconnect (object, id);
  return notified;
}

char *
ui_test_rig_sim (void)
{
  if (!ui_test_built_part ("RS_RIG_SIM", "rig-sim")
      || !ui_test_built_part ("RS_RIG_SIM_FIRMWARE", "firmware.elf"))
    return NULL;
  g_autoptr (GError) err = NULL;
  char *sim = rs_find_helper ("rig-sim", &err);
  if (!sim)
    g_printerr ("rigscope does not find the rig-sim meson built: %s\n", err->message);
  return sim;
}
