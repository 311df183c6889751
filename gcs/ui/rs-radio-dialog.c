/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-radio-dialog.h"

#include "rs-radio.h"

struct _RsRadioDialog {
  GtkWindow parent_instance;
  GtkWidget *port[2], *read_button[2], *write_button[2], *shown[2];
  GtkWidget *set_line, *freq, *air, *power, *uart, *parity;
  GtkWidget *status, *warning;
  gboolean have[2];
  rs_apc220_settings read[2];
  gboolean busy;
  GCancellable *cancel;
};

G_DEFINE_FINAL_TYPE (RsRadioDialog, rs_radio_dialog, GTK_TYPE_WINDOW)

static RsApc220Settings *
settings_copy (const RsApc220Settings *s)
{
  return g_memdup2 (s, sizeof *s);
}

G_DEFINE_BOXED_TYPE (RsApc220Settings, rs_apc220_settings, settings_copy, g_free)

enum {
  PROP_0,
  PROP_BUSY,
  PROP_STATUS,
  PROP_WARNING,
  PROP_GROUND_SETTINGS,
  PROP_RIG_SETTINGS,
  N_PROPS
};
static GParamSpec *props[N_PROPS];

/* A label's text, the property showing it notified when it changes. */
static void
set_label (RsRadioDialog *self, GtkWidget *label, guint prop, const char *text)
{
  if (g_strcmp0 (gtk_label_get_text (GTK_LABEL (label)), text) == 0)
    return;
  gtk_label_set_text (GTK_LABEL (label), text);
  g_object_notify_by_pspec (G_OBJECT (self), props[prop]);
}

static const char *const which_name[2] = { "ground radio", "rig radio" };
static const char *const air_names[] = { "2400", "4800", "9600", "19200", NULL };
static const char *const uart_names[]
    = { "1200", "2400", "4800", "9600", "19200", "38400", "57600", NULL };
static const char *const parity_names[] = { "none", "even", "odd", NULL };
static const char *const line_names[]
    = { "by hand (SET to GND)", "adapter's RTS", "adapter's DTR", NULL };

/* ---- the worker ------------------------------------------------------------ */

typedef struct {
  RsRadioDialog *self; /* a reference */
  int which;
  gboolean write;
  RsRadioOptions o;
  char *port;
  rs_apc220_settings want, got;
} job;

static void
job_free (gpointer p)
{
  job *j = p;
  g_object_unref (j->self);
  g_free (j->port);
  g_free (j);
}

typedef struct {
  RsRadioDialog *self;
  char *text;
} note;

static gboolean
show_note (gpointer p)
{
  note *n = p;
  set_label (n->self, n->self->status, PROP_STATUS, n->text);
  g_object_unref (n->self);
  g_free (n->text);
  g_free (n);
  return G_SOURCE_REMOVE;
}

/* rs-radio's messages, from the worker thread to the status line */
static void
on_notify (const char *message, gpointer user_data)
{
  job *j = user_data;
  note *n = g_new (note, 1);
  n->self = g_object_ref (j->self);
  n->text = g_strdup_printf ("%s: %s", which_name[j->which], message);
  g_main_context_invoke (NULL, show_note, n);
}

static void
work (GTask *task, gpointer source, gpointer data, GCancellable *cancel)
{
  job *j = data;
  GError *error = NULL;
  gboolean ok = j->write ? rs_radio_write (&j->o, &j->want, RS_RADIO_ALL, NULL, &j->got, &error)
                         : rs_radio_read (&j->o, &j->got, &error);
  if (ok)
    g_task_return_boolean (task, TRUE);
  else
    g_task_return_error (task, error);
}

static void
update_warning (RsRadioDialog *self)
{
  const rs_apc220_settings *g = &self->read[0], *r = &self->read[1];
  g_autofree char *text = NULL;
  if (self->have[0] && self->have[1])
    {
      if (g->freq_khz != r->freq_khz)
        text = g_strdup_printf ("The radios are on different frequencies (%u and %u kHz): they "
                                "will not hear each other. Write the same settings to both.",
                                g->freq_khz, r->freq_khz);
      else if (g->air_bps != r->air_bps)
        text = g_strdup_printf ("The radios' air rates differ (%u and %u bps): they will not "
                                "hear each other. Write the same settings to both.",
                                g->air_bps, r->air_bps);
      else if (!rs_apc220_equal (g, r))
        text = g_strdup ("The radios hear each other, but their other settings differ: each "
                         "one's UART rate must be that of what it is wired to (rigscope's baud, "
                         "the rig firmware's).");
    }
  set_label (self, self->warning, PROP_WARNING, text ? text : "");
  gtk_widget_set_visible (self->warning, text != NULL);
}

static void
set_busy (RsRadioDialog *self, gboolean busy)
{
  if (self->busy == busy)
    return;
  self->busy = busy;
  g_object_notify_by_pspec (G_OBJECT (self), props[PROP_BUSY]);
  for (int i = 0; i < 2; i++)
    {
      gtk_widget_set_sensitive (self->read_button[i], !busy);
      gtk_widget_set_sensitive (self->write_button[i], !busy);
      /* not insensitive: the entry may have the focus (GTK warns then) */
      gtk_editable_set_editable (GTK_EDITABLE (self->port[i]), !busy);
    }
}

static void
form_from (RsRadioDialog *self, const rs_apc220_settings *s)
{
  gtk_spin_button_set_value (GTK_SPIN_BUTTON (self->freq), s->freq_khz);
  gtk_drop_down_set_selected (GTK_DROP_DOWN (self->air),
                              (guint) (rs_apc220_air_code (s->air_bps) - 1));
  gtk_spin_button_set_value (GTK_SPIN_BUTTON (self->power), s->power);
  gtk_drop_down_set_selected (GTK_DROP_DOWN (self->uart),
                              (guint) rs_apc220_uart_code (s->uart_baud));
  gtk_drop_down_set_selected (GTK_DROP_DOWN (self->parity), s->parity);
}

static void
done (GObject *source, GAsyncResult *res, gpointer data)
{
  RsRadioDialog *self = RS_RADIO_DIALOG (source);
  job *j = g_task_get_task_data (G_TASK (res));
  g_autoptr (GError) error = NULL;
  set_busy (self, FALSE);
  if (!g_task_propagate_boolean (G_TASK (res), &error))
    {
      g_autofree char *t = g_strdup_printf ("%s: %s", which_name[j->which], error->message);
      set_label (self, self->status, PROP_STATUS, t);
      return;
    }
  if (!self->have[j->which] || !rs_apc220_equal (&self->read[j->which], &j->got))
    {
      self->have[j->which] = TRUE;
      self->read[j->which] = j->got;
      g_object_notify_by_pspec (G_OBJECT (self), props[PROP_GROUND_SETTINGS + j->which]);
    }
  char d[160];
  rs_apc220_describe (&j->got, d, sizeof d);
  gtk_label_set_text (GTK_LABEL (self->shown[j->which]), d);
  g_autofree char *t = g_strdup_printf (
      j->write ? "%s written and read back the same: %s" : "%s read: %s", which_name[j->which], d);
  set_label (self, self->status, PROP_STATUS, t);
  if (!j->write && !self->have[1 - j->which])
    form_from (self, &j->got); /* a starting point for the other one */
  update_warning (self);
}

static gboolean
start (RsRadioDialog *self, int which, gboolean write)
{
  if (self->busy || which < 0 || which > 1)
    return FALSE;
  const char *port = gtk_editable_get_text (GTK_EDITABLE (self->port[which]));
  if (!*port)
    {
      set_label (self, self->status, PROP_STATUS,
                 "Give the port of the adapter the radio is plugged into.");
      return FALSE;
    }
  job *j = g_new0 (job, 1);
  j->self = g_object_ref (self);
  j->which = which;
  j->write = write;
  j->port = g_strdup (port);
  j->o = (RsRadioOptions){ .port = j->port,
                           .set_line = (RsRadioSetLine) gtk_drop_down_get_selected (
                               GTK_DROP_DOWN (self->set_line)),
                           .wait_s = 60,
                           .notify = on_notify,
                           .user_data = j,
                           .cancellable = self->cancel };
  if (write)
    {
      j->want.freq_khz = (uint32_t) gtk_spin_button_get_value_as_int (GTK_SPIN_BUTTON (self->freq));
      j->want.air_bps
          = rs_apc220_air_bps ((int) gtk_drop_down_get_selected (GTK_DROP_DOWN (self->air)) + 1);
      j->want.power = (uint8_t) gtk_spin_button_get_value_as_int (GTK_SPIN_BUTTON (self->power));
      j->want.uart_baud
          = rs_apc220_uart_baud ((int) gtk_drop_down_get_selected (GTK_DROP_DOWN (self->uart)));
      j->want.parity = (uint8_t) gtk_drop_down_get_selected (GTK_DROP_DOWN (self->parity));
      rs_error why;
      if (!rs_apc220_check (&j->want, &why))
        {
          g_autofree char *t = g_strdup_printf ("%s; nothing was written", why.message);
          set_label (self, self->status, PROP_STATUS, t);
          job_free (j);
          return FALSE;
        }
    }
  g_autofree char *t = g_strdup_printf ("%s the %s on %s…", write ? "Writing" : "Reading",
                                        which_name[which], port);
  set_label (self, self->status, PROP_STATUS, t);
  set_busy (self, TRUE);
  GTask *task = g_task_new (self, self->cancel, done, NULL);
  g_task_set_task_data (task, j, job_free);
  g_task_run_in_thread (task, work);
  g_object_unref (task);
  return TRUE;
}

/* ---- the window -------------------------------------------------------------- */

static void
on_read0 (GtkButton *b, gpointer self)
{
  start (self, 0, FALSE);
}
static void
on_read1 (GtkButton *b, gpointer self)
{
  start (self, 1, FALSE);
}
static void
on_write0 (GtkButton *b, gpointer self)
{
  start (self, 0, TRUE);
}
static void
on_write1 (GtkButton *b, gpointer self)
{
  start (self, 1, TRUE);
}

static GtkWidget *
label (const char *text, gboolean dim)
{
  GtkWidget *l = gtk_label_new (text);
  gtk_label_set_xalign (GTK_LABEL (l), 0);
  gtk_label_set_wrap (GTK_LABEL (l), TRUE);
  if (dim)
    gtk_widget_add_css_class (l, "dim-label");
  return l;
}

static void
rs_radio_dialog_dispose (GObject *obj)
{
  RsRadioDialog *self = RS_RADIO_DIALOG (obj);
  if (self->cancel)
    g_cancellable_cancel (self->cancel);
  g_clear_object (&self->cancel);
  G_OBJECT_CLASS (rs_radio_dialog_parent_class)->dispose (obj);
}

static void
rs_radio_dialog_get_property (GObject *obj, guint id, GValue *value, GParamSpec *pspec)
{
  RsRadioDialog *self = RS_RADIO_DIALOG (obj);
  switch (id)
    {
    case PROP_BUSY: g_value_set_boolean (value, self->busy); break;
    case PROP_STATUS:
      g_value_set_string (value, gtk_label_get_text (GTK_LABEL (self->status)));
      break;
    case PROP_WARNING:
      g_value_set_string (value, gtk_label_get_text (GTK_LABEL (self->warning)));
      break;
    case PROP_GROUND_SETTINGS:
    case PROP_RIG_SETTINGS:
      {
        guint which = id - PROP_GROUND_SETTINGS;
        g_value_set_boxed (value, self->have[which] ? &self->read[which] : NULL);
        break;
      }
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (obj, id, pspec);
    }
}

static void
rs_radio_dialog_class_init (RsRadioDialogClass *klass)
{
  GObjectClass *oc = G_OBJECT_CLASS (klass);
  oc->dispose = rs_radio_dialog_dispose;
  oc->get_property = rs_radio_dialog_get_property;
  const GParamFlags ro = G_PARAM_READABLE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS;
  props[PROP_BUSY] = g_param_spec_boolean ("busy", NULL, NULL, FALSE, ro);
  /* the status line: progress, instructions or the last error */
  props[PROP_STATUS] = g_param_spec_string ("status", NULL, NULL, "", ro);
  /* shown when both radios are read and differ, "" when none */
  props[PROP_WARNING] = g_param_spec_string ("warning", NULL, NULL, "", ro);
  /* what was last read from (or written to and read back from) each
   * radio; NULL until then */
  props[PROP_GROUND_SETTINGS]
      = g_param_spec_boxed ("ground-settings", NULL, NULL, RS_TYPE_APC220_SETTINGS, ro);
  props[PROP_RIG_SETTINGS]
      = g_param_spec_boxed ("rig-settings", NULL, NULL, RS_TYPE_APC220_SETTINGS, ro);
  g_object_class_install_properties (oc, N_PROPS, props);
}

static void
rs_radio_dialog_init (RsRadioDialog *self)
{
  self->cancel = g_cancellable_new ();
  gtk_window_set_title (GTK_WINDOW (self), "Radios");
  gtk_window_set_default_size (GTK_WINDOW (self), 720, -1);
  GtkGrid *grid = GTK_GRID (gtk_grid_new ());
  gtk_grid_set_row_spacing (grid, 8);
  gtk_grid_set_column_spacing (grid, 12);
  for (int m = 0; m < 4; m++)
    {
      void (*set) (GtkWidget *, int) = m == 0   ? gtk_widget_set_margin_start
                                       : m == 1 ? gtk_widget_set_margin_end
                                       : m == 2 ? gtk_widget_set_margin_top
                                                : gtk_widget_set_margin_bottom;
      set (GTK_WIDGET (grid), 18);
    }
  int y = 0;
  GtkWidget *intro = label ("Each APC-220 takes its settings in its configuration mode (SET "
                            "low). Plug one radio into its USB adapter, read it, then the other "
                            "(or give each its own adapter). Both must share frequency and air "
                            "rate. Disconnect rigscope from an adapter before using it here.",
                            TRUE);
  gtk_grid_attach (grid, intro, 0, y++, 4, 1);
  gtk_grid_attach (grid, label ("SET pin", FALSE), 0, y, 1, 1);
  self->set_line = gtk_drop_down_new_from_strings (line_names);
  gtk_grid_attach (grid, self->set_line, 1, y++, 3, 1);
  void (*reads[2]) (GtkButton *, gpointer) = { on_read0, on_read1 };
  void (*writes[2]) (GtkButton *, gpointer) = { on_write0, on_write1 };
  static const char *const titles[2] = { "Ground radio", "Rig radio" };
  for (int i = 0; i < 2; i++)
    {
      GtkWidget *t = label (titles[i], FALSE);
      gtk_widget_add_css_class (t, "heading");
      gtk_grid_attach (grid, t, 0, y, 1, 1);
      self->port[i] = gtk_entry_new ();
      gtk_entry_set_placeholder_text (GTK_ENTRY (self->port[i]), "/dev/ttyUSB0");
      gtk_widget_set_hexpand (self->port[i], TRUE);
      gtk_grid_attach (grid, self->port[i], 1, y, 1, 1);
      self->read_button[i] = gtk_button_new_with_mnemonic ("_Read");
      g_signal_connect (self->read_button[i], "clicked", G_CALLBACK (reads[i]), self);
      gtk_grid_attach (grid, self->read_button[i], 2, y, 1, 1);
      self->write_button[i] = gtk_button_new_with_label ("Write the form");
      g_signal_connect (self->write_button[i], "clicked", G_CALLBACK (writes[i]), self);
      gtk_grid_attach (grid, self->write_button[i], 3, y++, 1, 1);
      self->shown[i] = label ("not read yet", TRUE);
      gtk_grid_attach (grid, self->shown[i], 1, y++, 3, 1);
    }
  self->warning = label ("", FALSE);
  gtk_widget_add_css_class (self->warning, "error");
  gtk_widget_set_visible (self->warning, FALSE);
  gtk_grid_attach (grid, self->warning, 0, y++, 4, 1);

  GtkWidget *form = label ("Settings to write", FALSE);
  gtk_widget_add_css_class (form, "heading");
  gtk_grid_attach (grid, form, 0, y++, 4, 1);
  self->freq = gtk_spin_button_new_with_range (RS_APC220_FREQ_MIN_KHZ, RS_APC220_FREQ_MAX_KHZ, 1);
  self->air = gtk_drop_down_new_from_strings (air_names);
  self->power = gtk_spin_button_new_with_range (0, RS_APC220_POWER_MAX, 1);
  self->uart = gtk_drop_down_new_from_strings (uart_names);
  self->parity = gtk_drop_down_new_from_strings (parity_names);
  struct {
    const char *name;
    GtkWidget *w;
  } rows[] = {
    { "Frequency (kHz)", self->freq },    { "Air rate (bps)", self->air },
    { "Power (9 = 20 mW)", self->power }, { "UART (baud)", self->uart },
    { "Parity", self->parity },
  };
  for (guint i = 0; i < G_N_ELEMENTS (rows); i++)
    {
      gtk_grid_attach (grid, label (rows[i].name, FALSE), 0, y, 1, 1);
      gtk_grid_attach (grid, rows[i].w, 1, y++, 3, 1);
    }
  rs_apc220_settings def;
  rs_apc220_default (&def);
  form_from (self, &def);
  self->status = label ("", TRUE);
  gtk_label_set_selectable (GTK_LABEL (self->status), TRUE);
  gtk_grid_attach (grid, self->status, 0, y++, 4, 1);
  gtk_window_set_child (GTK_WINDOW (self), GTK_WIDGET (grid));
}

RsRadioDialog *
rs_radio_dialog_new (GtkWindow *parent, const char *port)
{
  RsRadioDialog *self = g_object_new (RS_TYPE_RADIO_DIALOG, NULL);
  if (parent)
    gtk_window_set_transient_for (GTK_WINDOW (self), parent);
  for (int i = 0; i < 2; i++)
    rs_radio_dialog_set_port (self, i, port);
  return self;
}

void
rs_radio_dialog_set_port (RsRadioDialog *self, int which, const char *port)
{
  g_return_if_fail (which == 0 || which == 1);
  gtk_editable_set_text (GTK_EDITABLE (self->port[which]), port ? port : "");
}

gboolean
rs_radio_dialog_read (RsRadioDialog *self, int which)
{
  return start (self, which, FALSE);
}

gboolean
rs_radio_dialog_write (RsRadioDialog *self, int which)
{
  return start (self, which, TRUE);
}
