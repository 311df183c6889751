/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rigscope-cli: the session library as the subcommands open it (built with
 * the ground-station core). Each prints what went wrong itself. */
#pragma once

#include "rs-store.h"
#include "rs_json.h"

/* Open the library of the --db option (NULL: $RIGSCOPE_DB, else the XDG
 * default); NULL after saying why. */
RsStore *rs_cli_open_library(const char *db, RsStoreOpenFlags flags);

/* The session spec names (a number or 'last'); 0 after saying why, with
 * *exit_code RS_EXIT_USAGE when spec is not a session name at all, else
 * RS_EXIT_RUNTIME. */
gint64 rs_cli_find_session(RsStore *store, const char *spec, int *exit_code);

/* Both at once: the library (unref it) with *id the session, or NULL after
 * saying why, with the exit code in *exit_code. */
RsStore *rs_cli_open_session(const char *db, const char *spec, RsStoreOpenFlags flags, gint64 *id,
                             int *exit_code);

/* A session's description as JSON members (inside an object): id, start and
 * end (ISO 8601, UTC; end null while unfinished), duration_s, origin, port,
 * baud, usb_serial, fw_version, notes, axes, raw_bytes. */
void rs_cli_session_json(rs_json_writer *w, const RsSessionInfo *s);
