/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The radios dialog: reads the APC-220 on each end of the link (through
 * the USB adapter each is plugged into, or one after the other through the
 * same adapter), shows both settings side by side, warns when they differ
 * (they must share frequency and air rate to hear each other), and writes
 * the settings in the form to either. The work is gcs/core's rs-radio, in
 * a worker thread. Properties (read-only, notified on change): "busy",
 * "status" (the status line: progress, instructions or the last error)
 * "warning" (shown when both radios are read and differ, "" when
 * none), "ground-settings" and "rig-settings" (RsApc220Settings: what was
 * last read from each radio, NULL until then).
 */
#pragma once

#include <gtk/gtk.h>

#include "rs_apc220.h"

G_BEGIN_DECLS

/* A radio's settings as a boxed type, for the properties. */
typedef rs_apc220_settings RsApc220Settings;
#define RS_TYPE_APC220_SETTINGS (rs_apc220_settings_get_type ())
GType rs_apc220_settings_get_type (void) G_GNUC_CONST;

#define RS_TYPE_RADIO_DIALOG (rs_radio_dialog_get_type ())
G_DECLARE_FINAL_TYPE (RsRadioDialog, rs_radio_dialog, RS, RADIO_DIALOG, GtkWindow)

enum { RS_RADIO_GROUND = 0, RS_RADIO_RIG = 1 };

/* port: the adapter to start with for both radios (may be NULL) */
RsRadioDialog *rs_radio_dialog_new (GtkWindow *parent, const char *port);
void rs_radio_dialog_set_port (RsRadioDialog *self, int which, const char *port);
/* Starts reading radio which (the Read button); FALSE when busy. */
gboolean rs_radio_dialog_read (RsRadioDialog *self, int which);
/* Starts writing the form's settings to radio which; FALSE when busy or
 * when the form holds a value out of range (said in the dialog). */
gboolean rs_radio_dialog_write (RsRadioDialog *self, int which);

G_END_DECLS
