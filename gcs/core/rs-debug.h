/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * RIGSCOPE_DEBUG: the one environment variable behind the hooks that tests
 * and demos use, a comma-separated list of key=value (or bare key) items:
 *
 *   RIGSCOPE_DEBUG=quit-after=5,screenshot=/tmp/live.png rigscope --sim
 *
 *   quit-after=S   rigscope quits after S seconds (saving the screenshot
 *                  first, and printing the frames painted and its state)
 *   screenshot=F   with quit-after: the window saved to F (a PNG)
 *   max-pages=N    a recorder's library may not grow past N pages of 4 KiB
 *                  (PRAGMA max_page_count): the disk-full path, on demand
 *
 * Values cannot contain commas. The variable is read at each call (tests
 * set and clear it within one process); README.md lists the keys too.
 */
#pragma once

#include <glib.h>

G_BEGIN_DECLS

/* The value of key in $RIGSCOPE_DEBUG (newly allocated; "" for a bare
 * key), or NULL when the variable or the key is not there. */
char *rs_debug_get(const char *key);

/* Warns once on stderr about each key in $RIGSCOPE_DEBUG that is none of
 * the above, naming the known ones. For programs' start-up. */
void rs_debug_check(void);

G_END_DECLS
