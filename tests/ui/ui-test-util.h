/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Helpers for the GUI tests: show a widget in a window under Xvfb, wait
 * for it to be drawn, save screenshots, count pixels of a colour. */
#pragma once

#include <gtk/gtk.h>

/* A window of the given size holding child, presented and drawn. */
GtkWindow *ui_test_window (GtkWidget *child, int width, int height);
/* How long a wait for something to happen may take before the test fails:
 * far more than an idle machine needs, so a busy one is not read as a
 * fault (the waits return as soon as the thing has happened). */
#define UI_TEST_WAIT_MS 30000

/* Run the main loop for ms milliseconds. A sleep: for waiting on
 * something, wait on it (below); this is for a scenario's own pauses. */
void ui_test_wait (guint ms);
/* Run the main loop until *flag is TRUE or timeout_ms passes. */
gboolean ui_test_wait_for (const gboolean *flag, guint timeout_ms);
/* Run what is queued on the main loop now (idle callbacks, what worker
 * threads handed over), without waiting for anything new. */
void ui_test_drain (void);
typedef gboolean (*UiTestCondition) (gpointer data);
/* Run the main loop until cond (data) is TRUE or timeout_ms passes; the
 * condition's last value. */
gboolean ui_test_wait_until (UiTestCondition cond, gpointer data, guint timeout_ms);
/* Run the main loop until widget is mapped and its window has painted a
 * frame since this call (it is then laid out and drawn as it is now);
 * fails the test when that does not happen within UI_TEST_WAIT_MS. */
void ui_test_wait_drawn (GtkWidget *widget);
/* Render widget and save it as screenshots/NAME.png in the build's test
 * directory; returns the texture for pixel checks (unref it). */
GdkTexture *ui_test_screenshot (GtkWidget *widget, const char *name);
/* Pixels inside rect (widget coordinates) of texture within tol (0..255
 * per channel) of colour. */
guint ui_test_count_colour (GdkTexture *tex, const graphene_rect_t *rect, const GdkRGBA *colour,
                            int tol);
/* Pixels inside rect that differ from the pixel at (bx, by) by more than
 * tol: "something was drawn here". */
guint ui_test_count_not_like (GdkTexture *tex, const graphene_rect_t *rect, int bx, int by,
                              int tol);
/* The path meson gave in environment variable `env` for a part it built
 * for this test (rig-sim, firmware.elf, fake-rig, ...); NULL, with a
 * message naming the variable or the missing file, when it is not there:
 * the caller fails (a built part that cannot be found is a fault, not a
 * reason to skip). */
const char *ui_test_built_part (const char *env, const char *what);
/* The rig-sim meson built for this test, as rigscope finds it (checked
 * with its firmware); NULL, with a message, when it is not there. */
char *ui_test_rig_sim (void);
/* Remove a test's temporary folder and the files in it (one level). */
void ui_test_remove_dir (const char *dir);
/* The widget's bounds inside ancestor. */
void ui_test_bounds_in (GtkWidget *widget, GtkWidget *ancestor, graphene_rect_t *out);

/* A property's value, read with g_object_get as anyone outside the widget
 * would; enums and flags read as int and guint. */
gboolean ui_test_get_boolean (gpointer object, const char *property);
int ui_test_get_int (gpointer object, const char *property);
guint ui_test_get_uint (gpointer object, const char *property);
double ui_test_get_double (gpointer object, const char *property);
/* The copy is kept on the object until it is finalized or the same
 * property is read again; NULL when the property is NULL. */
const char *ui_test_get_string (gpointer object, const char *property);
/* The same for a boxed or a GVariant property (NULL when it is NULL). */
gconstpointer ui_test_get_boxed (gpointer object, const char *property);
GVariant *ui_test_get_variant (gpointer object, const char *property);
/* Run the main loop until object notifies property or timeout_ms passes;
 * TRUE when it notified. */
gboolean ui_test_wait_notify (gpointer object, const char *property, guint timeout_ms);
