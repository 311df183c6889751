/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * RsApplication: options (--sim, --port, --baud, --db, --session, --page),
 * settings, style and icon, shortcuts, the about and preferences windows.
 */
#pragma once

#include <gtk/gtk.h>

G_BEGIN_DECLS

#define RS_TYPE_APPLICATION (rs_application_get_type ())
G_DECLARE_FINAL_TYPE (RsApplication, rs_application, RS, APPLICATION, GtkApplication)

RsApplication *rs_application_new (void);

/* Style sheet, icon and light/dark following, for the application and the
 * tests alike. Safe to call more than once. */
void rs_application_load_style (void);

G_END_DECLS
