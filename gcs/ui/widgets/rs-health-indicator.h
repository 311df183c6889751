/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The link's health in the header bar: frames per second, lost frames,
 * integrity failures and round-trip time from the core's RsLinkHealth;
 * amber or red with the reason first when something is wrong, the details
 * in the tooltip. Properties (read-only, notified on change): "level"
 * (RsHealthLevel) and "reason" (why it is amber or red, with what to do;
 * NULL when fine).
 */
#pragma once

#include <gtk/gtk.h>

#include "rs-source.h"

G_BEGIN_DECLS

typedef enum {
  RS_HEALTH_OFF, /* not connected */
  RS_HEALTH_OK,
  RS_HEALTH_WARN, /* amber */
  RS_HEALTH_BAD,  /* red */
} RsHealthLevel;

#define RS_TYPE_HEALTH_LEVEL (rs_health_level_get_type ())
GType rs_health_level_get_type (void);

#define RS_TYPE_HEALTH_INDICATOR (rs_health_indicator_get_type ())
G_DECLARE_FINAL_TYPE (RsHealthIndicator, rs_health_indicator, RS, HEALTH_INDICATOR, GtkWidget)
/* state: the source's; h: its health (NULL when there is no source). */
void rs_health_indicator_set (RsHealthIndicator *self, RsSourceState state, const RsLinkHealth *h);
const char *rs_health_indicator_get_text (RsHealthIndicator *self);

G_END_DECLS
