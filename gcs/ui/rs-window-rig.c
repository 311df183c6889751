/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The main window's rig tools (the menu's "Configure radios…" and
 * "Update rig firmware…"): dialogs on the port chosen in the header bar. */
#include "rs-flash-dialog.h"
#include "rs-radio-dialog.h"
#include "rs-window-private.h"

/* the port chosen in the header bar, or NULL */
static const char *
chosen_port (RsWindow *self)
{
  guint i = gtk_drop_down_get_selected (GTK_DROP_DOWN (self->port_dropdown));
  return i == GTK_INVALID_LIST_POSITION ? NULL : rs_live_controller_get_port_path (self->live, i);
}

GtkWindow *
rs_window_open_radios (RsWindow *self)
{
  RsRadioDialog *d = rs_radio_dialog_new (GTK_WINDOW (self), chosen_port (self));
  gtk_window_present (GTK_WINDOW (d));
  return GTK_WINDOW (d);
}

GtkWindow *
rs_window_open_flash (RsWindow *self)
{
  RsFlashDialog *d = rs_flash_dialog_new (GTK_WINDOW (self), chosen_port (self), NULL);
  gtk_window_present (GTK_WINDOW (d));
  return GTK_WINDOW (d);
}

static void
act_radios (GSimpleAction *a, GVariant *p, gpointer data)
{
  rs_window_open_radios (RS_WINDOW (data));
}

static void
act_flash (GSimpleAction *a, GVariant *p, gpointer data)
{
  rs_window_open_flash (RS_WINDOW (data));
}

void
_rs_window_rig_init (RsWindow *self)
{
  static const GActionEntry entries[] = {
    { "radios", act_radios, NULL, NULL, NULL, { 0 } },
    { "flash", act_flash, NULL, NULL, NULL, { 0 } },
  };
  g_action_map_add_action_entries (G_ACTION_MAP (self), entries, G_N_ELEMENTS (entries), self);
}
