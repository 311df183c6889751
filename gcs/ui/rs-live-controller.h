/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The live side of the window: the port list (the core's port monitor,
 * plus pseudo-terminals such as the emulated rig's link), one RsLinkSource
 * at a time, and its recording. The window shows what this reports; the
 * link, the store and the ports themselves are the core's.
 */
#pragma once

#include <gtk/gtk.h>

#include "rs-link.h"

G_BEGIN_DECLS

#define RS_TYPE_LIVE_CONTROLLER (rs_live_controller_get_type ())
G_DECLARE_FINAL_TYPE (RsLiveController, rs_live_controller, RS, LIVE_CONTROLLER, GObject)

/*
 * Signals:
 *   "samples" (gpointer samples, guint n)   the link's batches
 *   "health"  ()                           about once a second
 *   "changed" ()                           connected, state, recording, error
 *   "ports-changing" ()                    the port list is about to change
 *   "ports-changed" ()                     the port list changed
 */

RsLiveController *rs_live_controller_new (void);

/* Labels for a drop-down ("ttyUSB0 — CP2102 … (10c4:ea60)") and the path
 * of each. */
GListModel *rs_live_controller_get_port_labels (RsLiveController *self);
const char *rs_live_controller_get_port_path (RsLiveController *self, guint index);
/* Index of path in the list, or G_MAXUINT. */
guint rs_live_controller_find_port (RsLiveController *self, const char *path);
/* A path not found by listing (a pty, a symlink) to offer as well. */
void rs_live_controller_add_port (RsLiveController *self, const char *path, const char *label);
void rs_live_controller_refresh_ports (RsLiveController *self);

gboolean rs_live_controller_connect (RsLiveController *self, const char *path, guint baud,
                                     GError **error);
void rs_live_controller_disconnect (RsLiveController *self);
RsLinkSource *rs_live_controller_get_link (RsLiveController *self);
/* Nothing shows the live data now (the window in the background, the
 * Live page paused): the link reads and hands over samples less often
 * (every 50 ms and 250 ms instead of 20 and 50), sparing wake-ups. */
void rs_live_controller_set_background (RsLiveController *self, gboolean background);
gboolean rs_live_controller_is_connected (RsLiveController *self);
RsSourceState rs_live_controller_get_state (RsLiveController *self);
/* FALSE when not connected. */
gboolean rs_live_controller_get_health (RsLiveController *self, RsLinkHealth *out);
/* The link's last runtime error (NULL when none). */
const GError *rs_live_controller_get_error (RsLiveController *self);

/* db_path NULL: the default library. */
/* Where the rig is (NULL: nowhere known): stored with the recordings. */
void rs_live_controller_set_location (RsLiveController *self, const RsLocation *where);
gboolean rs_live_controller_start_recording (RsLiveController *self, const char *db_path,
                                             const char *notes, GError **error);
gboolean rs_live_controller_stop_recording (RsLiveController *self, GError **error);
gboolean rs_live_controller_is_recording (RsLiveController *self);
/* Seconds since the recording started (0 when not recording). */
double rs_live_controller_get_recording_time (RsLiveController *self);
gint64 rs_live_controller_get_session (RsLiveController *self);
const char *rs_live_controller_get_db_path (RsLiveController *self);

G_END_DECLS
