/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * "Update rig firmware…": the firmware written to the Uno through its
 * bootloader, verified, and its IDENTIFY answer checked (gcs/core's
 * rs-flash, in a worker thread), with a progress bar and each failure in
 * words. Properties (read-only, notified on change): "busy", "fraction"
 * (the progress bar's), "status" (the status line: progress, the result
 * or the error in words) and "succeeded" (the last flashing was written,
 * verified and identified; FALSE again when another starts).
 */
#pragma once

#include <gtk/gtk.h>

G_BEGIN_DECLS

#define RS_TYPE_FLASH_DIALOG (rs_flash_dialog_get_type ())
G_DECLARE_FINAL_TYPE (RsFlashDialog, rs_flash_dialog, RS, FLASH_DIALOG, GtkWindow)

/* port: the Uno's (may be NULL); hex: the firmware (NULL: rigscope's own) */
RsFlashDialog *rs_flash_dialog_new (GtkWindow *parent, const char *port, const char *hex);
void rs_flash_dialog_set_port (RsFlashDialog *self, const char *port);
/* Starts flashing (the Flash button); FALSE when busy or without a file. */
gboolean rs_flash_dialog_start (RsFlashDialog *self);

G_END_DECLS
