/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The Live page: the telemetry of the connected rig as it arrives, with
 * the rig's own report (firmware, sensors found, its messages). */
#pragma once

#include <gtk/gtk.h>

#include "rs-chart-toolbar.h"
#include "rs-telemetry-view.h"

G_BEGIN_DECLS

#define RS_TYPE_LIVE_PAGE (rs_live_page_get_type ())
G_DECLARE_FINAL_TYPE (RsLivePage, rs_live_page, RS, LIVE_PAGE, GtkWidget)

GtkWidget *rs_live_page_new (void);
RsTelemetryView *rs_live_page_get_view (RsLivePage *self);
RsChartToolbar *rs_live_page_get_toolbar (RsLivePage *self);
/* A batch from the live source (STATUS and TEXT update the rig line). */
void rs_live_page_push (RsLivePage *self, const rs_sample *samples, guint n);
void rs_live_page_clear (RsLivePage *self);
/* The line about the rig (for tests). */
const char *rs_live_page_get_rig_text (RsLivePage *self);
/* Which calibrations the views use (rs_calibration_set_describe), shown
 * beside the toggle for calibrated charts; read back as the read-only
 * property "calibration-text" (notified on change). */
void rs_live_page_set_calibration_text (RsLivePage *self, const char *text, gboolean any);

G_END_DECLS
