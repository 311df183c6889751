/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * A message across the top of the window, where the user is looking, with
 * the action that fixes the problem as a button (a GAction name such as
 * "win.reconnect"). Errors stay until resolved or dismissed.
 * Properties (read-only, notified on change): "level" (RsBannerLevel) and
 * "action-label" (the button's label, NULL without a button).
 */
#pragma once

#include <gtk/gtk.h>

G_BEGIN_DECLS

typedef enum {
  RS_BANNER_INFO,
  RS_BANNER_WARNING,
  RS_BANNER_ERROR,
} RsBannerLevel;

#define RS_TYPE_BANNER_LEVEL (rs_banner_level_get_type ())
GType rs_banner_level_get_type (void);

#define RS_TYPE_BANNER (rs_banner_get_type ())
G_DECLARE_FINAL_TYPE (RsBanner, rs_banner, RS, BANNER, GtkWidget)
/* action_label and action_name may be NULL (no button). */
void rs_banner_show (RsBanner *self, RsBannerLevel level, const char *message,
                     const char *action_label, const char *action_name);
void rs_banner_hide (RsBanner *self);
gboolean rs_banner_is_shown (RsBanner *self);
const char *rs_banner_get_message (RsBanner *self);

G_END_DECLS
