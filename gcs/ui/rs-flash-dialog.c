/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-flash-dialog.h"

#include "rs-flash.h"

struct _RsFlashDialog {
  GtkWindow parent_instance;
  GtkWidget *port, *file, *flash_button, *bar, *status;
  char *hex;
  gboolean busy, succeeded;
  GCancellable *cancel;
};

G_DEFINE_FINAL_TYPE (RsFlashDialog, rs_flash_dialog, GTK_TYPE_WINDOW)

enum { PROP_0, PROP_BUSY, PROP_FRACTION, PROP_STATUS, PROP_SUCCEEDED, N_PROPS };
static GParamSpec *props[N_PROPS];

/* The bar and the status line, each notified when it changes. */
static void
set_fraction (RsFlashDialog *self, double fraction)
{
  GtkProgressBar *bar = GTK_PROGRESS_BAR (self->bar);
  if (gtk_progress_bar_get_fraction (bar) == fraction)
    return;
  gtk_progress_bar_set_fraction (bar, fraction);
  g_object_notify_by_pspec (G_OBJECT (self), props[PROP_FRACTION]);
}

static void
set_succeeded (RsFlashDialog *self, gboolean succeeded)
{
  if (self->succeeded == succeeded)
    return;
  self->succeeded = succeeded;
  g_object_notify_by_pspec (G_OBJECT (self), props[PROP_SUCCEEDED]);
}

static void
set_status (RsFlashDialog *self, const char *text)
{
  GtkLabel *status = GTK_LABEL (self->status);
  if (g_strcmp0 (gtk_label_get_text (status), text) == 0)
    return;
  gtk_label_set_text (status, text);
  g_object_notify_by_pspec (G_OBJECT (self), props[PROP_STATUS]);
}

typedef struct {
  RsFlashDialog *self; /* a reference */
  RsFlashOptions o;
  char *port, *hex, *answer;
} job;

static void
job_free (gpointer p)
{
  job *j = p;
  g_object_unref (j->self);
  g_free (j->port);
  g_free (j->hex);
  g_free (j->answer);
  g_free (j);
}

typedef struct {
  RsFlashDialog *self;
  double fraction;
  char *text;
} step;

static gboolean
show_step (gpointer p)
{
  step *s = p;
  if (s->self->busy)
    {
      set_fraction (s->self, s->fraction);
      set_status (s->self, s->text);
    }
  g_object_unref (s->self);
  g_free (s->text);
  g_free (s);
  return G_SOURCE_REMOVE;
}

/* rs-flash's progress, from the worker thread to the bar */
static void
on_progress (RsFlashStage stage, double fraction, const char *message, gpointer user_data)
{
  job *j = user_data;
  step *s = g_new (step, 1);
  s->self = g_object_ref (j->self);
  s->fraction = fraction;
  s->text = g_strdup (message);
  g_main_context_invoke (NULL, show_step, s);
}

static void
work (GTask *task, gpointer source, gpointer data, GCancellable *cancel)
{
  job *j = data;
  GError *error = NULL;
  if (rs_flash_run (&j->o, &j->answer, &error))
    g_task_return_boolean (task, TRUE);
  else
    g_task_return_error (task, error);
}

static void
set_busy (RsFlashDialog *self, gboolean busy)
{
  if (self->busy != busy)
    {
      self->busy = busy;
      g_object_notify_by_pspec (G_OBJECT (self), props[PROP_BUSY]);
    }
  gtk_widget_set_sensitive (self->flash_button, !busy);
  /* not insensitive: the entry may have the focus (GTK warns then) */
  gtk_editable_set_editable (GTK_EDITABLE (self->port), !busy);
}

static void
done (GObject *source, GAsyncResult *res, gpointer data)
{
  RsFlashDialog *self = RS_FLASH_DIALOG (source);
  job *j = g_task_get_task_data (G_TASK (res));
  g_autoptr (GError) error = NULL;
  set_busy (self, FALSE);
  if (!g_task_propagate_boolean (G_TASK (res), &error))
    {
      set_status (self, error->message);
      gtk_widget_add_css_class (self->status, "error");
      return;
    }
  set_succeeded (self, TRUE);
  set_fraction (self, 1);
  g_autofree char *t = g_strdup_printf ("Flashed and verified. The rig answers: %s", j->answer);
  set_status (self, t);
}

gboolean
rs_flash_dialog_start (RsFlashDialog *self)
{
  if (self->busy)
    return FALSE;
  const char *port = gtk_editable_get_text (GTK_EDITABLE (self->port));
  if (!*port)
    {
      set_status (self, "Give the Uno's port.");
      return FALSE;
    }
  if (!self->hex)
    {
      set_status (self, "No firmware to flash: build it (ninja -C build) or install rigscope.");
      return FALSE;
    }
  job *j = g_new0 (job, 1);
  j->self = g_object_ref (self);
  j->port = g_strdup (port);
  j->hex = g_strdup (self->hex);
  j->o = (RsFlashOptions){ .port = j->port,
                           .hex = j->hex,
                           .progress = on_progress,
                           .user_data = j,
                           .cancellable = self->cancel };
  set_succeeded (self, FALSE);
  gtk_widget_remove_css_class (self->status, "error");
  set_fraction (self, 0);
  set_status (self, "Starting avrdude…");
  set_busy (self, TRUE);
  GTask *task = g_task_new (self, self->cancel, done, NULL);
  g_task_set_task_data (task, j, job_free);
  g_task_run_in_thread (task, work);
  g_object_unref (task);
  return TRUE;
}

static void
on_flash (GtkButton *b, gpointer self)
{
  rs_flash_dialog_start (self);
}

static void
rs_flash_dialog_dispose (GObject *obj)
{
  RsFlashDialog *self = RS_FLASH_DIALOG (obj);
  if (self->cancel)
    g_cancellable_cancel (self->cancel);
  g_clear_object (&self->cancel);
  G_OBJECT_CLASS (rs_flash_dialog_parent_class)->dispose (obj);
}

static void
rs_flash_dialog_finalize (GObject *obj)
{
  g_free (RS_FLASH_DIALOG (obj)->hex);
  G_OBJECT_CLASS (rs_flash_dialog_parent_class)->finalize (obj);
}

static void
rs_flash_dialog_get_property (GObject *obj, guint id, GValue *value, GParamSpec *pspec)
{
  RsFlashDialog *self = RS_FLASH_DIALOG (obj);
  switch (id)
    {
    case PROP_BUSY: g_value_set_boolean (value, self->busy); break;
    case PROP_FRACTION:
      g_value_set_double (value, gtk_progress_bar_get_fraction (GTK_PROGRESS_BAR (self->bar)));
      break;
    case PROP_STATUS:
      g_value_set_string (value, gtk_label_get_text (GTK_LABEL (self->status)));
      break;
    case PROP_SUCCEEDED: g_value_set_boolean (value, self->succeeded); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (obj, id, pspec);
    }
}

static void
rs_flash_dialog_class_init (RsFlashDialogClass *klass)
{
  GObjectClass *oc = G_OBJECT_CLASS (klass);
  oc->dispose = rs_flash_dialog_dispose;
  oc->finalize = rs_flash_dialog_finalize;
  oc->get_property = rs_flash_dialog_get_property;
  const GParamFlags ro = G_PARAM_READABLE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS;
  props[PROP_BUSY] = g_param_spec_boolean ("busy", NULL, NULL, FALSE, ro);
  /* the progress bar's */
  props[PROP_FRACTION] = g_param_spec_double ("fraction", NULL, NULL, 0, 1, 0, ro);
  /* the status line: progress, the result or the error in words */
  props[PROP_STATUS] = g_param_spec_string ("status", NULL, NULL, "", ro);
  /* the last flashing written, verified and identified */
  props[PROP_SUCCEEDED] = g_param_spec_boolean ("succeeded", NULL, NULL, FALSE, ro);
  g_object_class_install_properties (oc, N_PROPS, props);
}

static GtkWidget *
label (const char *text, gboolean dim)
{
  GtkWidget *l = gtk_label_new (text);
  gtk_label_set_xalign (GTK_LABEL (l), 0);
  gtk_label_set_wrap (GTK_LABEL (l), TRUE);
  gtk_label_set_max_width_chars (GTK_LABEL (l), 70);
  if (dim)
    gtk_widget_add_css_class (l, "dim-label");
  return l;
}

static void
rs_flash_dialog_init (RsFlashDialog *self)
{
  self->cancel = g_cancellable_new ();
  gtk_window_set_title (GTK_WINDOW (self), "Update rig firmware");
  gtk_window_set_default_size (GTK_WINDOW (self), 620, -1);
  GtkGrid *grid = GTK_GRID (gtk_grid_new ());
  gtk_grid_set_row_spacing (grid, 10);
  gtk_grid_set_column_spacing (grid, 12);
  gtk_widget_set_margin_start (GTK_WIDGET (grid), 18);
  gtk_widget_set_margin_end (GTK_WIDGET (grid), 18);
  gtk_widget_set_margin_top (GTK_WIDGET (grid), 18);
  gtk_widget_set_margin_bottom (GTK_WIDGET (grid), 18);
  gtk_grid_attach (grid,
                   label ("Plug the Uno in by USB and take the APC-220 off D0/D1 (the "
                          "bootloader uses the same UART). Disconnect rigscope from the port. "
                          "The firmware is written through the Uno's bootloader with avrdude, "
                          "verified, and the new firmware is asked who it is.",
                          TRUE),
                   0, 0, 3, 1);
  gtk_grid_attach (grid, label ("Uno's port", FALSE), 0, 1, 1, 1);
  self->port = gtk_entry_new ();
  gtk_entry_set_placeholder_text (GTK_ENTRY (self->port), "/dev/ttyACM0");
  gtk_widget_set_hexpand (self->port, TRUE);
  gtk_grid_attach (grid, self->port, 1, 1, 1, 1);
  self->flash_button = gtk_button_new_with_mnemonic ("_Flash");
  gtk_widget_add_css_class (self->flash_button, "suggested-action");
  g_signal_connect (self->flash_button, "clicked", G_CALLBACK (on_flash), self);
  gtk_grid_attach (grid, self->flash_button, 2, 1, 1, 1);
  gtk_grid_attach (grid, label ("Firmware", FALSE), 0, 2, 1, 1);
  self->file = label ("", TRUE);
  gtk_label_set_selectable (GTK_LABEL (self->file), TRUE);
  gtk_grid_attach (grid, self->file, 1, 2, 2, 1);
  self->bar = gtk_progress_bar_new ();
  gtk_progress_bar_set_show_text (GTK_PROGRESS_BAR (self->bar), TRUE);
  gtk_grid_attach (grid, self->bar, 0, 3, 3, 1);
  self->status = label ("", FALSE);
  gtk_label_set_selectable (GTK_LABEL (self->status), TRUE);
  gtk_grid_attach (grid, self->status, 0, 4, 3, 1);
  gtk_window_set_child (GTK_WINDOW (self), GTK_WIDGET (grid));
}

RsFlashDialog *
rs_flash_dialog_new (GtkWindow *parent, const char *port, const char *hex)
{
  RsFlashDialog *self = g_object_new (RS_TYPE_FLASH_DIALOG, NULL);
  if (parent)
    gtk_window_set_transient_for (GTK_WINDOW (self), parent);
  rs_flash_dialog_set_port (self, port);
  const char *file = hex ? hex : rs_flash_default_hex ();
  self->hex = g_strdup (file);
  gtk_label_set_text (GTK_LABEL (self->file),
                      file ? file : "none found: build it (ninja -C build) or install rigscope");
  return self;
}

void
rs_flash_dialog_set_port (RsFlashDialog *self, const char *port)
{
  gtk_editable_set_text (GTK_EDITABLE (self->port), port ? port : "");
}
