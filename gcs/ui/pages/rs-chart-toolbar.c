/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-chart-toolbar.h"

struct _RsChartToolbar {
  GtkWidget parent_instance;
  GtkWidget *box, *pause, *window, *save;
  GMenu *save_menu;
  GSimpleActionGroup *actions;
  RsTimeAxis *axis;
  GPtrArray *charts;
  gulong follow_handler;
  gboolean updating;
};

static GtkBuildableIface *parent_buildable;

static void rs_chart_toolbar_buildable_init (GtkBuildableIface *iface);

G_DEFINE_FINAL_TYPE_WITH_CODE (RsChartToolbar, rs_chart_toolbar, GTK_TYPE_WIDGET,
                               G_IMPLEMENT_INTERFACE (GTK_TYPE_BUILDABLE,
                                                      rs_chart_toolbar_buildable_init))

static void rs_chart_toolbar_append (RsChartToolbar *self, GtkWidget *child);

enum { PROP_0, PROP_AXIS, N_PROPS };
static GParamSpec *props[N_PROPS];

static const double spans[] = { 5, 10, 30, 60, 120, 300, 600, 1800 };
static const char *const span_names[]
    = { "5 s", "10 s", "30 s", "1 min", "2 min", "5 min", "10 min", "30 min", NULL };

static void
sync_pause (RsChartToolbar *self)
{
  gboolean follow = rs_time_axis_get_follow (self->axis);
  self->updating = TRUE;
  gtk_toggle_button_set_active (GTK_TOGGLE_BUTTON (self->pause), !follow);
  gtk_button_set_icon_name (GTK_BUTTON (self->pause), follow ? "media-playback-pause-symbolic"
                                                             : "media-playback-start-symbolic");
  gtk_widget_set_tooltip_text (
      self->pause, follow ? "Pause the charts and the attitude, compass and range (Ctrl+Space)"
                          : "Follow the newest data (Ctrl+Space)");
  /* the span may have changed by zooming */
  double span = rs_time_axis_get_span (self->axis);
  guint best = 0;
  for (guint i = 0; i < G_N_ELEMENTS (spans); i++)
    if (ABS (spans[i] - span) < ABS (spans[best] - span))
      best = i;
  if (ABS (spans[best] - span) < 1e-6)
    gtk_drop_down_set_selected (GTK_DROP_DOWN (self->window), best);
  self->updating = FALSE;
}

static void
on_follow (GObject *axis, GParamSpec *ps, RsChartToolbar *self)
{
  sync_pause (self);
}

static void
on_pause_toggled (GtkToggleButton *b, RsChartToolbar *self)
{
  if (self->updating || !self->axis)
    return;
  gboolean paused = gtk_toggle_button_get_active (b);
  if (paused)
    {
      double t0, t1;
      rs_time_axis_get_range (self->axis, &t0, &t1);
      rs_time_axis_set_view (self->axis, t1, t1 - t0);
    }
  else
    rs_time_axis_set_follow (self->axis, TRUE);
}

static void
on_window_selected (GObject *dd, GParamSpec *ps, RsChartToolbar *self)
{
  if (self->updating || !self->axis)
    return;
  guint i = gtk_drop_down_get_selected (GTK_DROP_DOWN (dd));
  if (i < G_N_ELEMENTS (spans))
    rs_time_axis_set_span (self->axis, spans[i]);
}

void
rs_chart_toolbar_toggle_pause (RsChartToolbar *self)
{
  gtk_toggle_button_set_active (GTK_TOGGLE_BUTTON (self->pause),
                                !gtk_toggle_button_get_active (GTK_TOGGLE_BUTTON (self->pause)));
}

typedef struct {
  RsChartToolbar *self;
  guint index;
} SaveJob;

static void
on_save_response (GtkNativeDialog *dialog, int response, SaveJob *job)
{
  if (response == GTK_RESPONSE_ACCEPT)
    {
      g_autoptr (GFile) file = gtk_file_chooser_get_file (GTK_FILE_CHOOSER (dialog));
      g_autofree char *path = g_file_get_path (file);
      g_autoptr (GError) err = NULL;
      RsStripChart *chart = g_ptr_array_index (job->self->charts, job->index);
      if (!rs_strip_chart_save_png (chart, path, &err))
        {
          GtkWidget *top = GTK_WIDGET (gtk_widget_get_root (GTK_WIDGET (job->self)));
          GtkWidget *msg
              = gtk_message_dialog_new (GTK_WINDOW (top), GTK_DIALOG_MODAL, GTK_MESSAGE_ERROR,
                                        GTK_BUTTONS_CLOSE, "The chart was not saved");
          gtk_message_dialog_format_secondary_text (GTK_MESSAGE_DIALOG (msg), "%s", err->message);
          g_signal_connect (msg, "response", G_CALLBACK (gtk_window_destroy), NULL);
          gtk_window_present (GTK_WINDOW (msg));
        }
    }
  g_object_unref (dialog);
  g_free (job);
}

static void
rs_chart_toolbar_save_png (RsChartToolbar *self, guint index)
{
  g_return_if_fail (index < self->charts->len);
  RsStripChart *chart = g_ptr_array_index (self->charts, index);
  GtkWindow *top = GTK_WINDOW (gtk_widget_get_root (GTK_WIDGET (self)));
  GtkFileChooserNative *fc = gtk_file_chooser_native_new (
      "Save Chart as PNG", top, GTK_FILE_CHOOSER_ACTION_SAVE, "_Save", "_Cancel");
  g_autofree char *name = g_strdup_printf ("%s.png", rs_strip_chart_get_title (chart));
  gtk_file_chooser_set_current_name (GTK_FILE_CHOOSER (fc), name);
  SaveJob *job = g_new0 (SaveJob, 1);
  job->self = self;
  job->index = index;
  g_signal_connect (fc, "response", G_CALLBACK (on_save_response), job);
  gtk_native_dialog_show (GTK_NATIVE_DIALOG (fc));
}

static void
on_save_action (GSimpleAction *a, GVariant *param, gpointer data)
{
  rs_chart_toolbar_save_png (RS_CHART_TOOLBAR (data), g_variant_get_uint32 (param));
}

static void
rs_chart_toolbar_dispose (GObject *obj)
{
  RsChartToolbar *self = RS_CHART_TOOLBAR (obj);
  if (self->axis)
    g_clear_signal_handler (&self->follow_handler, self->axis);
  g_clear_object (&self->axis);
  g_clear_pointer (&self->box, gtk_widget_unparent);
  g_clear_object (&self->save_menu);
  g_clear_object (&self->actions);
  g_clear_pointer (&self->charts, g_ptr_array_unref);
  G_OBJECT_CLASS (rs_chart_toolbar_parent_class)->dispose (obj);
}

/* A .ui's <child> of the bar goes at its end, as rs_chart_toolbar_append. */
static void
rs_chart_toolbar_add_child (GtkBuildable *buildable, GtkBuilder *builder, GObject *child,
                            const char *type)
{
  if (GTK_IS_WIDGET (child) && !type)
    rs_chart_toolbar_append (RS_CHART_TOOLBAR (buildable), GTK_WIDGET (child));
  else
    parent_buildable->add_child (buildable, builder, child, type);
}

static void
rs_chart_toolbar_buildable_init (GtkBuildableIface *iface)
{
  parent_buildable = g_type_interface_peek_parent (iface);
  iface->add_child = rs_chart_toolbar_add_child;
}

static void
rs_chart_toolbar_get_property (GObject *obj, guint id, GValue *value, GParamSpec *pspec)
{
  RsChartToolbar *self = RS_CHART_TOOLBAR (obj);
  switch (id)
    {
    case PROP_AXIS: g_value_set_object (value, self->axis); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (obj, id, pspec);
    }
}

static void
rs_chart_toolbar_set_property (GObject *obj, guint id, const GValue *value, GParamSpec *pspec)
{
  RsChartToolbar *self = RS_CHART_TOOLBAR (obj);
  switch (id)
    {
    case PROP_AXIS: rs_chart_toolbar_set_axis (self, g_value_get_object (value)); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (obj, id, pspec);
    }
}

static void
rs_chart_toolbar_class_init (RsChartToolbarClass *klass)
{
  GObjectClass *oc = G_OBJECT_CLASS (klass);
  oc->dispose = rs_chart_toolbar_dispose;
  oc->get_property = rs_chart_toolbar_get_property;
  oc->set_property = rs_chart_toolbar_set_property;
  props[PROP_AXIS]
      = g_param_spec_object ("axis", NULL, NULL, RS_TYPE_TIME_AXIS,
                             G_PARAM_READWRITE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  g_object_class_install_properties (oc, N_PROPS, props);
  gtk_widget_class_set_layout_manager_type (GTK_WIDGET_CLASS (klass), GTK_TYPE_BIN_LAYOUT);
  gtk_widget_class_set_css_name (GTK_WIDGET_CLASS (klass), "rs-chart-toolbar");
}

static void
rs_chart_toolbar_init (RsChartToolbar *self)
{
  self->charts = g_ptr_array_new ();
  self->box = gtk_box_new (GTK_ORIENTATION_HORIZONTAL, 6);
  gtk_widget_set_margin_start (self->box, 6);
  gtk_widget_set_margin_end (self->box, 6);
  gtk_widget_set_margin_top (self->box, 4);
  gtk_widget_set_margin_bottom (self->box, 4);
  self->pause = gtk_toggle_button_new ();
  g_signal_connect (self->pause, "toggled", G_CALLBACK (on_pause_toggled), self);
  self->window = gtk_drop_down_new_from_strings (span_names);
  gtk_widget_set_tooltip_text (self->window, "Time shown (wheel on a chart zooms, drag pans, "
                                             "double click goes back to following)");
  g_signal_connect (self->window, "notify::selected", G_CALLBACK (on_window_selected), self);
  self->save_menu = g_menu_new ();
  self->save = gtk_menu_button_new ();
  gtk_menu_button_set_icon_name (GTK_MENU_BUTTON (self->save), "document-save-symbolic");
  gtk_widget_set_tooltip_text (self->save, "Save a chart as PNG");
  gtk_menu_button_set_menu_model (GTK_MENU_BUTTON (self->save), G_MENU_MODEL (self->save_menu));
  self->actions = g_simple_action_group_new ();
  GSimpleAction *a = g_simple_action_new ("save-png", G_VARIANT_TYPE_UINT32);
  g_signal_connect (a, "activate", G_CALLBACK (on_save_action), self);
  g_action_map_add_action (G_ACTION_MAP (self->actions), G_ACTION (a));
  g_object_unref (a);
  gtk_widget_insert_action_group (GTK_WIDGET (self), "chart", G_ACTION_GROUP (self->actions));
  GtkWidget *lbl = gtk_label_new ("Window");
  gtk_widget_add_css_class (lbl, "dim-label");
  gtk_box_append (GTK_BOX (self->box), self->pause);
  gtk_box_append (GTK_BOX (self->box), lbl);
  gtk_box_append (GTK_BOX (self->box), self->window);
  gtk_box_append (GTK_BOX (self->box), self->save);
  gtk_widget_set_parent (self->box, GTK_WIDGET (self));
}

void
rs_chart_toolbar_set_axis (RsChartToolbar *self, RsTimeAxis *axis)
{
  g_return_if_fail (RS_IS_CHART_TOOLBAR (self));
  if (self->axis == axis)
    return;
  if (self->axis)
    {
      g_clear_signal_handler (&self->follow_handler, self->axis);
      g_signal_handlers_disconnect_by_data (self->axis, self);
    }
  g_set_object (&self->axis, axis);
  if (axis)
    {
      self->follow_handler
          = g_signal_connect (axis, "notify::follow", G_CALLBACK (on_follow), self);
      g_signal_connect_object (axis, "notify::span", G_CALLBACK (on_follow), self, 0);
      sync_pause (self);
    }
  g_object_notify_by_pspec (G_OBJECT (self), props[PROP_AXIS]);
}

void
rs_chart_toolbar_add_chart (RsChartToolbar *self, RsStripChart *chart)
{
  g_autofree char *label = g_strdup_printf ("%s…", rs_strip_chart_get_title (chart));
  g_autoptr (GMenuItem) item = g_menu_item_new (label, NULL);
  g_menu_item_set_action_and_target_value (item, "chart.save-png",
                                           g_variant_new_uint32 (self->charts->len));
  g_menu_append_item (self->save_menu, item);
  g_ptr_array_add (self->charts, chart);
}

static void
rs_chart_toolbar_append (RsChartToolbar *self, GtkWidget *child)
{
  gtk_box_append (GTK_BOX (self->box), child);
}
