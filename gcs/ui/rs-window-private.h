/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What the window's two halves share: rs-window.c (pages, actions,
 * settings, the object) and rs-window-link.c (the header bar: ports, baud,
 * connect, record, link health, banner messages, the emulated rig). */
#pragma once

#include "rs-window.h"

#include "rs-airframe-page.h"
#include "rs-calib-page.h"
#include "rs-calibration-set.h"
#include "rs-helpers.h"
#include "rs-model-page.h"
#include "rs-replay-page.h"

G_BEGIN_DECLS

struct _RsWindow {
  GtkApplicationWindow parent_instance;

  /* template */
  GtkWidget *header, *port_dropdown, *baud_dropdown, *connect_button, *record_button, *record_label,
      *switcher, *menu_button, *stack;
  RsHealthIndicator *health;
  RsBanner *banner;
  RsLivePage *live_page;
  RsReplayPage *replay_page;
  RsCalibPage *calib_page;
  RsModelPage *model_page;

  GSettings *settings;
  RsLiveController *live;
  RsSim *sim;
  RsCalibrationSet calibs; /* what the live views are corrected with */
  char *library;
  char *want_port; /* select this port when it appears */
  guint record_timer, countdown_timer;
  double retry_in_s;
  gint64 retry_at_us;
  gint64 health_shown_us; /* the header's link health last shown */
  gboolean updating_ports;
  RsSourceState last_state;
};

/* rs-window-link.c */
void _rs_window_link_init (RsWindow *self);
void _rs_window_rig_init (RsWindow *self);
void _rs_window_select_port (RsWindow *self, const char *path);
void _rs_window_select_baud (RsWindow *self, guint baud);

G_END_DECLS
