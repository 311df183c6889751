/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The other rigscope program the GUI runs: the emulated board (rig-sim,
 * for --sim; the CSV export is the core's rs_export_async, in-process).
 * Found next to this program in a build tree, then in the build tree it
 * was built in, then on PATH.
 */
#pragma once

#include <gio/gio.h>

G_BEGIN_DECLS

/* Full path of the program, or NULL with an error saying how to get it. */
char *rs_find_helper (const char *name, GError **error);

/*
 * RsSim: the emulated board running as a child process with its link at
 * a pty path. "ready" when the link appears, "exited" (const char *why)
 * when the process ends.
 */
#define RS_TYPE_SIM (rs_sim_get_type ())
G_DECLARE_FINAL_TYPE (RsSim, rs_sim, RS, SIM, GObject)

/* Start rig-sim --scenario SCENARIO --link LINK (extra args appended). */
RsSim *rs_sim_start (const char *link, const char *scenario, const char *const *extra,
                     GError **error);
const char *rs_sim_get_link (RsSim *self);
/* Ask it to stop (SIGTERM) and forget it. */
void rs_sim_stop (RsSim *self);

G_END_DECLS
