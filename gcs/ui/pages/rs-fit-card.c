/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-fit-card.h"

#include <math.h>
#include <string.h>

#define MAX_ROWS RS_AF_MAX_PARAMS

struct _RsFitCard {
  GtkWidget parent_instance;
  GtkWidget *frame, *title, *plot, *table, *goodness, *note, *reason, *step_box, *step_spin,
      *step_label;
  GtkWidget *value[MAX_ROWS];
  char **values; /* their texts, for the property */
  const rs_af_fit_run *run;
  gboolean updating;
};

G_DEFINE_FINAL_TYPE (RsFitCard, rs_fit_card, GTK_TYPE_WIDGET)

enum { PROP_0, PROP_VALUES, PROP_GOODNESS, PROP_REASON, N_PROPS };
static GParamSpec *props[N_PROPS];

/* The value column as shown, notified when it changed. */
static void
update_values (RsFitCard *self)
{
  GStrvBuilder *b = g_strv_builder_new ();
  for (guint i = 0; i < MAX_ROWS && self->value[i]; i++)
    g_strv_builder_add (b, gtk_label_get_text (GTK_LABEL (self->value[i])));
  g_auto (GStrv) values = g_strv_builder_end (b);
  g_strv_builder_unref (b);
  if (self->values
      && g_strv_equal ((const char *const *) values, (const char *const *) self->values))
    return;
  g_strfreev (self->values);
  self->values = g_steal_pointer (&values);
  g_object_notify_by_pspec (G_OBJECT (self), props[PROP_VALUES]);
}

/* the labels say when their text changes: the card's properties with them */
static void
on_label (GObject *label, GParamSpec *pspec, RsFitCard *self)
{
  g_object_notify_by_pspec (
      G_OBJECT (self), props[label == G_OBJECT (self->goodness) ? PROP_GOODNESS : PROP_REASON]);
}

static const char *
kind_title (rs_af_fit_kind k)
{
  switch (k)
    {
    case RS_AF_FIT_SPEED: return "Steady speed: ϖ = C_R σ + ϖ_b";
    case RS_AF_FIT_THRUST: return "Thrust: T = c_T ϖ²";
    case RS_AF_FIT_TORQUE: return "Reaction torque: M = c_M ϖ²";
    case RS_AF_FIT_STEP: return "Rotor response to a throttle step: T_m";
    case RS_AF_FIT_SPEED_DUTY: return "Speed duty curve: ϖ = a u² + b u + c";
    case RS_AF_FIT_THRUST_DUTY: return "Thrust duty curve: T = a u² + b u + c";
    }
  return "Fit";
}

/* "rad/s" out of "omega [rad/s]"; the whole label when it has no unit. */
static void
unit_of (const char *label, char *out, gsize len)
{
  const char *a = label ? strchr (label, '[') : NULL, *b = a ? strchr (a, ']') : NULL;
  if (a && b && b > a + 1)
    g_snprintf (out, len, "%.*s", (int) (b - a - 1), a + 1);
  else
    g_snprintf (out, len, "%s", label ? label : "");
}

static GtkWidget *
cell (GtkWidget *grid, int col, int row, const char *text, const char *css, float xalign)
{
  GtkWidget *l = gtk_label_new (text);
  gtk_label_set_xalign (GTK_LABEL (l), xalign);
  if (css)
    gtk_widget_add_css_class (l, css);
  gtk_grid_attach (GTK_GRID (grid), l, col, row, 1, 1);
  return l;
}

static void
clear_table (RsFitCard *self)
{
  GtkWidget *c;
  while ((c = gtk_widget_get_first_child (self->table)))
    gtk_grid_remove (GTK_GRID (self->table), c);
  memset (self->value, 0, sizeof self->value);
}

static void
show_table (RsFitCard *self, const rs_af_fit *f)
{
  clear_table (self);
  cell (self->table, 0, 0, "Parameter", "heading", 0);
  cell (self->table, 1, 0, "Value", "heading", 1);
  cell (self->table, 2, 0, "± s.e.", "heading", 1);
  cell (self->table, 3, 0, "Unit", "heading", 0);
  char buf[64];
  for (size_t i = 0; i < f->nparams && i < MAX_ROWS; i++)
    {
      cell (self->table, 0, (int) i + 1, f->name[i] ? f->name[i] : "", NULL, 0);
      g_snprintf (buf, sizeof buf, "%.6g", f->value[i]);
      self->value[i] = cell (self->table, 1, (int) i + 1, buf, "numeric", 1);
      g_snprintf (buf, sizeof buf, isfinite (f->se[i]) ? "%.2g" : "—", f->se[i]);
      cell (self->table, 2, (int) i + 1, buf, "numeric", 1);
      cell (self->table, 3, (int) i + 1, f->unit[i] ? f->unit[i] : "", "dim-label", 0);
    }
}

static void
show_step (RsFitCard *self)
{
  const rs_af_fit *f = &self->run->fit;
  guint i = (guint) gtk_spin_button_get_value_as_int (GTK_SPIN_BUTTON (self->step_spin)) - 1;
  if (!f->nsub || i >= f->nsub)
    return;
  const rs_af_fit *s = &f->sub[i];
  rs_fit_plot_set_fit (RS_FIT_PLOT (self->plot), s);
  char buf[256];
  g_snprintf (buf, sizeof buf,
              "of %zu: throttle %.3g → %.3g, ϖ %.5g → %.5g rad/s, T_m %.4g s, delay %.3g s, "
              "R² %.5f",
              f->nsub, s->low, s->high, rs_af_fit_param (s, "omega_0", NULL),
              rs_af_fit_param (s, "omega_1", NULL), rs_af_fit_param (s, "T_m", NULL),
              rs_af_fit_param (s, "delay", NULL), s->r2);
  gtk_label_set_text (GTK_LABEL (self->step_label), buf);
}

static void
on_step_changed (GtkSpinButton *b, RsFitCard *self)
{
  if (!self->updating && self->run && self->run->status == RS_AF_OK)
    show_step (self);
}

void
rs_fit_card_set_run (RsFitCard *self, const rs_af_fit_run *run)
{
  g_return_if_fail (RS_IS_FIT_CARD (self));
  self->run = run;
  rs_fit_plot_set_fit (RS_FIT_PLOT (self->plot), NULL);
  clear_table (self);
  gtk_label_set_text (GTK_LABEL (self->goodness), "");
  gtk_label_set_text (GTK_LABEL (self->note), "");
  gtk_label_set_text (GTK_LABEL (self->reason), "");
  gtk_widget_set_visible (self->step_box, FALSE);
  update_values (self);
  if (!run)
    return;
  gtk_label_set_text (GTK_LABEL (self->title), kind_title (run->kind));
  gboolean ok = run->status == RS_AF_OK;
  gtk_widget_set_visible (self->plot, ok);
  gtk_widget_set_visible (self->table, ok);
  gtk_widget_set_visible (self->reason, !ok);
  if (!ok)
    {
      g_autofree char *why = g_strdup_printf ("Not fitted: %s", run->reason);
      gtk_label_set_text (GTK_LABEL (self->reason), why);
      return;
    }
  const rs_af_fit *f = &run->fit;
  show_table (self, f);
  update_values (self);
  char unit[32], buf[320];
  unit_of (f->y_label, unit, sizeof unit);
  if (f->kind == RS_AF_FIT_STEP)
    g_snprintf (buf, sizeof buf, "R² %.5f · RMS residual %.4g %s · %zu points over %zu steps",
                f->r2, f->rms, unit, f->npoints, f->levels);
  else
    g_snprintf (buf, sizeof buf,
                "R² %.5f · RMS residual %.4g %s · %zu points at %zu throttle "
                "levels · throttle window %.3g–%.3g of full",
                f->r2, f->rms, unit, f->npoints, f->levels, f->low, f->high);
  gtk_label_set_text (GTK_LABEL (self->goodness), buf);
  gtk_label_set_text (GTK_LABEL (self->note), f->note);
  gtk_widget_set_visible (self->note, f->note[0] != 0);
  if (f->kind == RS_AF_FIT_STEP && f->nsub)
    {
      self->updating = TRUE;
      gtk_spin_button_set_range (GTK_SPIN_BUTTON (self->step_spin), 1, (double) f->nsub);
      gtk_spin_button_set_value (GTK_SPIN_BUTTON (self->step_spin), 1);
      self->updating = FALSE;
      gtk_widget_set_visible (self->step_box, TRUE);
      show_step (self);
    }
  else
    rs_fit_plot_set_fit (RS_FIT_PLOT (self->plot), f);
}

void
rs_fit_card_set_step (RsFitCard *self, guint step)
{
  gtk_spin_button_set_value (GTK_SPIN_BUTTON (self->step_spin), step + 1);
}

RsFitPlot *
rs_fit_card_get_plot (RsFitCard *self)
{
  return RS_FIT_PLOT (self->plot);
}

static void
rs_fit_card_dispose (GObject *obj)
{
  g_clear_pointer (&RS_FIT_CARD (obj)->frame, gtk_widget_unparent);
  G_OBJECT_CLASS (rs_fit_card_parent_class)->dispose (obj);
}

static void
rs_fit_card_finalize (GObject *obj)
{
  g_strfreev (RS_FIT_CARD (obj)->values);
  G_OBJECT_CLASS (rs_fit_card_parent_class)->finalize (obj);
}

static void
rs_fit_card_get_property (GObject *obj, guint id, GValue *value, GParamSpec *pspec)
{
  RsFitCard *self = RS_FIT_CARD (obj);
  switch (id)
    {
    case PROP_VALUES: g_value_set_boxed (value, self->values); break;
    case PROP_GOODNESS:
      g_value_set_string (value, gtk_label_get_text (GTK_LABEL (self->goodness)));
      break;
    case PROP_REASON:
      g_value_set_string (value, gtk_label_get_text (GTK_LABEL (self->reason)));
      break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (obj, id, pspec);
    }
}

static void
rs_fit_card_class_init (RsFitCardClass *klass)
{
  GObjectClass *oc = G_OBJECT_CLASS (klass);
  oc->dispose = rs_fit_card_dispose;
  oc->finalize = rs_fit_card_finalize;
  oc->get_property = rs_fit_card_get_property;
  const GParamFlags ro = G_PARAM_READABLE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS;
  /* the parameters' Value column ("1147.21"), one a parameter */
  props[PROP_VALUES] = g_param_spec_boxed ("values", NULL, NULL, G_TYPE_STRV, ro);
  /* the goodness line (R², RMS residual, points, throttle window) */
  props[PROP_GOODNESS] = g_param_spec_string ("goodness", NULL, NULL, "", ro);
  /* why the fit failed, "" when it did not */
  props[PROP_REASON] = g_param_spec_string ("reason", NULL, NULL, "", ro);
  g_object_class_install_properties (oc, N_PROPS, props);
  gtk_widget_class_set_layout_manager_type (GTK_WIDGET_CLASS (klass), GTK_TYPE_BIN_LAYOUT);
  gtk_widget_class_set_css_name (GTK_WIDGET_CLASS (klass), "rs-fit-card");
}

static GtkWidget *
wrapped_label (const char *css)
{
  GtkWidget *l = gtk_label_new (NULL);
  gtk_label_set_xalign (GTK_LABEL (l), 0);
  gtk_label_set_wrap (GTK_LABEL (l), TRUE);
  gtk_label_set_selectable (GTK_LABEL (l), TRUE);
  gtk_label_set_max_width_chars (GTK_LABEL (l), 50); /* wraps instead of widening the card */
  if (css)
    gtk_widget_add_css_class (l, css);
  return l;
}

static void
rs_fit_card_init (RsFitCard *self)
{
  GtkWidget *box = gtk_box_new (GTK_ORIENTATION_VERTICAL, 6);
  gtk_widget_set_margin_start (box, 8);
  gtk_widget_set_margin_end (box, 8);
  gtk_widget_set_margin_top (box, 6);
  gtk_widget_set_margin_bottom (box, 8);
  self->title = gtk_label_new (NULL);
  gtk_label_set_xalign (GTK_LABEL (self->title), 0);
  gtk_widget_add_css_class (self->title, "heading");
  self->plot = rs_fit_plot_new ();
  gtk_widget_set_hexpand (self->plot, TRUE);
  gtk_widget_set_vexpand (self->plot, TRUE);
  self->step_box = gtk_box_new (GTK_ORIENTATION_HORIZONTAL, 6);
  gtk_box_append (GTK_BOX (self->step_box), gtk_label_new ("Step"));
  self->step_spin = gtk_spin_button_new_with_range (1, 1, 1);
  g_signal_connect (self->step_spin, "value-changed", G_CALLBACK (on_step_changed), self);
  gtk_box_append (GTK_BOX (self->step_box), self->step_spin);
  self->step_label = wrapped_label ("dim-label");
  gtk_box_append (GTK_BOX (self->step_box), self->step_label);
  self->table = gtk_grid_new ();
  gtk_grid_set_column_spacing (GTK_GRID (self->table), 14);
  self->goodness = wrapped_label (NULL);
  self->note = wrapped_label ("dim-label");
  self->reason = wrapped_label ("rs-gate-fail");
  gtk_box_append (GTK_BOX (box), self->title);
  gtk_box_append (GTK_BOX (box), self->plot);
  gtk_box_append (GTK_BOX (box), self->step_box);
  gtk_box_append (GTK_BOX (box), self->table);
  gtk_box_append (GTK_BOX (box), self->goodness);
  gtk_box_append (GTK_BOX (box), self->note);
  gtk_box_append (GTK_BOX (box), self->reason);
  g_signal_connect (self->goodness, "notify::label", G_CALLBACK (on_label), self);
  g_signal_connect (self->reason, "notify::label", G_CALLBACK (on_label), self);
  self->values = g_new0 (char *, 1);
  self->frame = gtk_frame_new (NULL);
  gtk_frame_set_child (GTK_FRAME (self->frame), box);
  gtk_widget_set_parent (self->frame, GTK_WIDGET (self));
}

GtkWidget *
rs_fit_card_new (void)
{
  return g_object_new (RS_TYPE_FIT_CARD, NULL);
}
