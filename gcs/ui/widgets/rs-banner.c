/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-banner.h"

struct _RsBanner {
  GtkWidget parent_instance;
  GtkWidget *revealer, *box, *icon, *label, *button, *close;
  RsBannerLevel level;
};

G_DEFINE_FINAL_TYPE (RsBanner, rs_banner, GTK_TYPE_WIDGET)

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
rs_banner_class_init (RsBannerClass *klass)
{
  G_OBJECT_CLASS (klass)->dispose = rs_banner_dispose;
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

GtkWidget *
rs_banner_new (void)
{
  return g_object_new (RS_TYPE_BANNER, NULL);
}

void
rs_banner_show (RsBanner *self, RsBannerLevel level, const char *message,
                const char *action_label, const char *action_name)
{
  g_return_if_fail (RS_IS_BANNER (self));
  static const char *icons[] = { "dialog-information-symbolic", "dialog-warning-symbolic",
                                 "dialog-error-symbolic" };
  static const char *classes[] = { "rs-info", "rs-warn", "rs-bad" };
  for (guint i = 0; i < G_N_ELEMENTS (classes); i++)
    gtk_widget_remove_css_class (self->box, classes[i]);
  gtk_widget_add_css_class (self->box, classes[level]);
  self->level = level;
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

RsBannerLevel
rs_banner_get_level (RsBanner *self)
{
  return self->level;
}

const char *
rs_banner_get_action_label (RsBanner *self)
{
  return gtk_widget_get_visible (self->button) ? gtk_button_get_label (GTK_BUTTON (self->button))
                                               : NULL;
}
