/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-banner.h"

struct _RsBanner {
  GtkWidget parent_instance;
  GtkWidget *revealer, *box, *icon, *label, *button, *close;
  RsBannerLevel level;
  char *action_label; /* NULL when there is no button */
};

G_DEFINE_FINAL_TYPE (RsBanner, rs_banner, GTK_TYPE_WIDGET)

G_DEFINE_ENUM_TYPE (RsBannerLevel, rs_banner_level, G_DEFINE_ENUM_VALUE (RS_BANNER_INFO, "info"),
                    G_DEFINE_ENUM_VALUE (RS_BANNER_WARNING, "warning"),
                    G_DEFINE_ENUM_VALUE (RS_BANNER_ERROR, "error"))

enum { PROP_0, PROP_LEVEL, PROP_ACTION_LABEL, N_PROPS };
static GParamSpec *props[N_PROPS];

static void
on_close (GtkButton *b, RsBanner *self)
{
  rs_banner_hide (self);
}

static void
rs_banner_dispose (GObject *obj)
{
  RsBanner *self = RS_BANNER (obj);
  g_clear_pointer (&self->revealer, gtk_widget_unparent);
  G_OBJECT_CLASS (rs_banner_parent_class)->dispose (obj);
}

static void
rs_banner_finalize (GObject *obj)
{
  g_free (RS_BANNER (obj)->action_label);
  G_OBJECT_CLASS (rs_banner_parent_class)->finalize (obj);
}

static void
rs_banner_get_property (GObject *obj, guint id, GValue *value, GParamSpec *pspec)
{
  RsBanner *self = RS_BANNER (obj);
  switch (id)
    {
    case PROP_LEVEL: g_value_set_enum (value, self->level); break;
    case PROP_ACTION_LABEL: g_value_set_string (value, self->action_label); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (obj, id, pspec);
    }
}

static void
rs_banner_class_init (RsBannerClass *klass)
{
  GObjectClass *oclass = G_OBJECT_CLASS (klass);
  oclass->dispose = rs_banner_dispose;
  oclass->finalize = rs_banner_finalize;
  oclass->get_property = rs_banner_get_property;
  /* the last message's level, kept while hidden */
  props[PROP_LEVEL]
      = g_param_spec_enum ("level", NULL, NULL, RS_TYPE_BANNER_LEVEL, RS_BANNER_INFO,
                           G_PARAM_READABLE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  /* the button's label, NULL when the message has no button */
  props[PROP_ACTION_LABEL]
      = g_param_spec_string ("action-label", NULL, NULL, NULL,
                             G_PARAM_READABLE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  g_object_class_install_properties (oclass, N_PROPS, props);
  gtk_widget_class_set_layout_manager_type (GTK_WIDGET_CLASS (klass), GTK_TYPE_BIN_LAYOUT);
  gtk_widget_class_set_css_name (GTK_WIDGET_CLASS (klass), "rs-banner");
}

static void
rs_banner_init (RsBanner *self)
{
  self->revealer = gtk_revealer_new ();
  gtk_revealer_set_transition_type (GTK_REVEALER (self->revealer),
                                    GTK_REVEALER_TRANSITION_TYPE_SLIDE_DOWN);
  self->box = gtk_box_new (GTK_ORIENTATION_HORIZONTAL, 10);
  gtk_widget_add_css_class (self->box, "rs-banner-box");
  self->icon = gtk_image_new ();
  self->label = gtk_label_new (NULL);
  gtk_label_set_wrap (GTK_LABEL (self->label), TRUE);
  gtk_label_set_xalign (GTK_LABEL (self->label), 0);
  gtk_widget_set_hexpand (self->label, TRUE);
  self->button = gtk_button_new ();
  gtk_widget_set_valign (self->button, GTK_ALIGN_CENTER);
  self->close = gtk_button_new_from_icon_name ("window-close-symbolic");
  gtk_widget_set_valign (self->close, GTK_ALIGN_CENTER);
  gtk_widget_add_css_class (self->close, "flat");
  gtk_widget_set_tooltip_text (self->close, "Dismiss");
  g_signal_connect (self->close, "clicked", G_CALLBACK (on_close), self);
  gtk_box_append (GTK_BOX (self->box), self->icon);
  gtk_box_append (GTK_BOX (self->box), self->label);
  gtk_box_append (GTK_BOX (self->box), self->button);
  gtk_box_append (GTK_BOX (self->box), self->close);
  gtk_revealer_set_child (GTK_REVEALER (self->revealer), self->box);
  gtk_widget_set_parent (self->revealer, GTK_WIDGET (self));
}

void
rs_banner_show (RsBanner *self, RsBannerLevel level, const char *message, const char *action_label,
                const char *action_name)
{
  g_return_if_fail (RS_IS_BANNER (self));
  static const char *icons[]
      = { "dialog-information-symbolic", "dialog-warning-symbolic", "dialog-error-symbolic" };
  static const char *classes[] = { "rs-info", "rs-warn", "rs-bad" };
  for (guint i = 0; i < G_N_ELEMENTS (classes); i++)
    gtk_widget_remove_css_class (self->box, classes[i]);
  gtk_widget_add_css_class (self->box, classes[level]);
  if (self->level != level)
    {
      self->level = level;
      g_object_notify_by_pspec (G_OBJECT (self), props[PROP_LEVEL]);
    }
  if (g_strcmp0 (self->action_label, action_label) != 0)
    {
      g_free (self->action_label);
      self->action_label = g_strdup (action_label);
      g_object_notify_by_pspec (G_OBJECT (self), props[PROP_ACTION_LABEL]);
    }
  gtk_image_set_from_icon_name (GTK_IMAGE (self->icon), icons[level]);
  gtk_label_set_text (GTK_LABEL (self->label), message);
  gtk_widget_set_visible (self->button, action_label != NULL);
  if (action_label)
    {
      gtk_button_set_label (GTK_BUTTON (self->button), action_label);
      gtk_actionable_set_action_name (GTK_ACTIONABLE (self->button), action_name);
    }
  gtk_revealer_set_reveal_child (GTK_REVEALER (self->revealer), TRUE);
}

void
rs_banner_hide (RsBanner *self)
{
  g_return_if_fail (RS_IS_BANNER (self));
  gtk_revealer_set_reveal_child (GTK_REVEALER (self->revealer), FALSE);
}

gboolean
rs_banner_is_shown (RsBanner *self)
{
  return gtk_revealer_get_reveal_child (GTK_REVEALER (self->revealer));
}

const char *
rs_banner_get_message (RsBanner *self)
{
  return gtk_label_get_text (GTK_LABEL (self->label));
}
