/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The main window: the header bar (port, baud, connect, record with its
 * time, link health), the banner where errors appear with their fix, and
 * the Live, Replay, Calibrate and Model pages. Property (read-only,
 * notified on change): "record-text", the Record button's text ("Record",
 * or the recording's time while it records).
 */
#pragma once

#include <gtk/gtk.h>

#include "rs-application.h"
#include "rs-banner.h"
#include "rs-health-indicator.h"
#include "rs-live-controller.h"
#include "rs-live-page.h"

G_BEGIN_DECLS

#define RS_TYPE_WINDOW (rs_window_get_type ())
G_DECLARE_FINAL_TYPE (RsWindow, rs_window, RS, WINDOW, GtkApplicationWindow)

RsWindow *rs_window_new (RsApplication *app, GSettings *settings);

/* The recordings library to use (NULL: settings, $RIGSCOPE_DB, default). */
void rs_window_set_library (RsWindow *self, const char *db_path);
const char *rs_window_get_library (RsWindow *self);
void rs_window_show_page (RsWindow *self, const char *name);
/* Connect to path (baud 0: the chosen one); errors go to the banner. */
gboolean rs_window_connect (RsWindow *self, const char *path, guint baud);
/* Start the emulated rig and connect to it when its link appears. */
void rs_window_start_sim (RsWindow *self, const char *scenario);
/* The same with more rig-sim options (e.g. "--speed", "4"). */
void rs_window_start_sim_full (RsWindow *self, const char *scenario, const char *const *extra);
/* Disconnect and stop the emulated rig. */
void rs_window_stop_sim (RsWindow *self);
/* Open a recorded session ("3", "last") in the Replay page. */
void rs_window_open_session (RsWindow *self, const char *spec);

/* For tests: one line each about the link, the banner and the pages on
 * stdout. */
void rs_window_print_state (RsWindow *self);
/* The menu's rig tools: the radios dialog, the firmware update dialog. */
GtkWindow *rs_window_open_radios (RsWindow *self);
GtkWindow *rs_window_open_flash (RsWindow *self);

/* For tests. */
RsBanner *rs_window_get_banner (RsWindow *self);
RsHealthIndicator *rs_window_get_health (RsWindow *self);
RsLiveController *rs_window_get_controller (RsWindow *self);
RsLivePage *rs_window_get_live_page (RsWindow *self);
GtkWidget *rs_window_get_page (RsWindow *self, const char *name);

G_END_DECLS
