/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-airframe-page.h"

#include <math.h>
#include <string.h>

#include "rs-banner.h"
#include "rs_af_airframe.h"
#include "rs_af_io.h"
#include "rs_num.h"

struct _RsAirframePage {
  GtkWidget parent_instance;
  GtkWidget *box, *log_label, *low_entry, *high_entry, *unit_label, *quadratic_check, *cards,
      *parts_label, *summary, *save_button, *empty;
  RsBanner *banner;
  RsFitCard *card[RS_AF_FIT_KINDS];

  char *log_name;
  gboolean have_log;
  rs_af_motor_data data;
  double low, high; /* the window as typed, in the log's unit (NAN: auto) */
  gboolean quadratic;
  rs_af_fit_run runs[RS_AF_FIT_KINDS];
  guint n_runs;

  gboolean have_parts, have_airframe;
  rs_af_parts_file parts;
  rs_af_airframe airframe;
};

G_DEFINE_FINAL_TYPE (RsAirframePage, rs_airframe_page, GTK_TYPE_WIDGET)

enum { PROP_0, PROP_SUMMARY, PROP_CAN_SAVE, N_PROPS };
static GParamSpec *props[N_PROPS];

/* ---- the airframe ----------------------------------------------------------- */

/* What the fits give an airframe: written as the fits file and read back
 * by the library's own reader, as `rigscope-cli airframe --fit` does. */
static gboolean
fitted_propulsion (RsAirframePage *self, rs_af_propulsion *p, rs_error *err)
{
  rs_af_propulsion_init (p);
  if (!self->have_log)
    return TRUE;
  rs_af_fit_entry e[RS_AF_FIT_KINDS];
  size_t n = 0;
  for (guint i = 0; i < self->n_runs; i++)
    if (!self->runs[i].skipped)
      e[n++] = (rs_af_fit_entry){ self->runs[i].kind,
                                  self->runs[i].status == RS_AF_OK ? &self->runs[i].fit : NULL,
                                  self->runs[i].reason };
  rs_af_fits_meta meta = { self->log_name, self->data.throttle_unit, FALSE };
  rs_strbuf b = RS_STRBUF_INIT;
  gboolean ok = rs_af_fits_write (&b, e, n, &meta)
                && rs_af_fits_read (rs_strbuf_str (&b), b.len, p, err) == RS_AF_OK;
  rs_strbuf_free (&b);
  return ok;
}

static void
build_airframe (RsAirframePage *self)
{
  gboolean had = self->have_airframe;
  self->have_airframe = FALSE;
  GString *s = g_string_new (NULL);
  rs_af_propulsion prop;
  rs_error err = { 0 };
  if (!self->have_parts)
    g_string_append (s, "Open a parts file (the masses and sizes of motors, ESCs, hub and arms) "
                        "to build the airframe; the fits above give its propulsion.");
  else if (!fitted_propulsion (self, &prop, &err)
           || rs_af_airframe_build (&self->parts, &prop, &self->airframe, &err) != RS_AF_OK)
    g_string_append_printf (s, "No airframe: %s", err.message);
  else
    {
      const rs_af_airframe *af = &self->airframe;
      self->have_airframe = TRUE;
      g_string_append_printf (s,
                              "“%s”: %u rotors, %s frame, arm %.4g m, mass %.4g kg, "
                              "J = %.4g, %.4g, %.4g kg m² (xx, yy, zz), hover throttle %.3f\n",
                              af->name, af->rotors, rs_af_frame_name (af->frame), af->arm, af->mass,
                              af->J[0], af->J[1], af->J[2], af->hover_throttle);
      for (int k = 0; k < RS_AF_PARAMS; k++)
        {
          g_string_append_printf (s, "%s %.6g %s", rs_af_param_name ((rs_af_param) k),
                                  af->prop.value[k], rs_af_param_unit ((rs_af_param) k));
          if (isfinite (af->prop.se[k]))
            g_string_append_printf (s, " ± %.2g", af->prop.se[k]);
          g_string_append_printf (s, " (%s)%s", rs_af_origin_name (af->origin[k]),
                                  k + 1 < RS_AF_PARAMS ? " · " : "");
        }
    }
  if (strcmp (gtk_label_get_text (GTK_LABEL (self->summary)), s->str) != 0)
    {
      gtk_label_set_text (GTK_LABEL (self->summary), s->str);
      g_object_notify_by_pspec (G_OBJECT (self), props[PROP_SUMMARY]);
    }
  gtk_widget_set_sensitive (self->save_button, self->have_airframe);
  if (self->have_airframe != had)
    g_object_notify_by_pspec (G_OBJECT (self), props[PROP_CAN_SAVE]);
  g_string_free (s, TRUE);
}

/* ---- the fits --------------------------------------------------------------- */

static void
clear_cards (RsAirframePage *self)
{
  for (int k = 0; k < RS_AF_FIT_KINDS; k++)
    if (self->card[k])
      {
        gtk_grid_remove (GTK_GRID (self->cards), GTK_WIDGET (self->card[k]));
        self->card[k] = NULL;
      }
}

static void
run_fits (RsAirframePage *self)
{
  clear_cards (self); /* they point into the runs */
  rs_af_fit_runs_clear (self->runs, self->n_runs);
  self->n_runs = 0;
  gtk_widget_set_visible (self->empty, !self->have_log);
  if (self->have_log)
    {
      rs_af_motor_options opt;
      rs_af_motor_options_init (&opt);
      rs_af_throttle_unit u = self->data.throttle_unit;
      opt.low = isnan (self->low) ? NAN : rs_af_throttle_to_fraction (self->low, u);
      opt.high = isnan (self->high) ? NAN : rs_af_throttle_to_fraction (self->high, u);
      opt.quadratic = self->quadratic;
      self->n_runs = (guint) rs_af_motor_fit_many (&self->data.log, NULL, 0, &opt, self->runs);
      int shown = 0;
      for (guint i = 0; i < self->n_runs; i++)
        {
          const rs_af_fit_run *r = &self->runs[i];
          if (r->skipped)
            continue;
          RsFitCard *c = RS_FIT_CARD (rs_fit_card_new ());
          rs_fit_card_set_run (c, r);
          /* two a row */
          gtk_grid_attach (GTK_GRID (self->cards), GTK_WIDGET (c), shown % 2, shown / 2, 1, 1);
          shown++;
          self->card[r->kind] = c;
        }
    }
  build_airframe (self);
}

gboolean
rs_airframe_page_load_log (RsAirframePage *self, const char *csv_path, GError **error)
{
  g_return_val_if_fail (RS_IS_AIRFRAME_PAGE (self), FALSE);
  g_autofree char *text = NULL;
  gsize len = 0;
  if (!g_file_get_contents (csv_path, &text, &len, error))
    return FALSE;
  rs_af_csv_options copt;
  rs_af_csv_options_init (&copt);
  rs_af_motor_data data;
  rs_error err;
  if (rs_af_motor_csv_parse (text, len, &copt, &data, &err) != RS_AF_OK)
    {
      rs_af_motor_data_free (&data);
      g_set_error (error, G_IO_ERROR, G_IO_ERROR_INVALID_DATA, "%s: %s", csv_path, err.message);
      return FALSE;
    }
  clear_cards (self);
  if (self->have_log)
    rs_af_motor_data_free (&self->data);
  self->data = data;
  self->have_log = TRUE;
  g_free (self->log_name);
  self->log_name = g_path_get_basename (csv_path);
  g_autofree char *label = g_strdup_printf (
      "%s: %zu rows, throttle in %s, speed from %s%s%s", self->log_name, data.log.n,
      rs_af_throttle_unit_name (data.throttle_unit), data.speed_column,
      data.thrust_column ? ", thrust" : "", data.torque_column ? ", torque" : "");
  gtk_label_set_text (GTK_LABEL (self->log_label), label);
  static const char *const unit_words[] = { "", "(fraction)", "(%)", "(µs)" };
  gtk_label_set_text (GTK_LABEL (self->unit_label), unit_words[MIN (data.throttle_unit, 3)]);
  run_fits (self);
  return TRUE;
}

void
rs_airframe_page_set_window (RsAirframePage *self, double low, double high)
{
  self->low = low;
  self->high = high;
  run_fits (self);
}

static void
rs_airframe_page_set_quadratic (RsAirframePage *self, gboolean quadratic)
{
  self->quadratic = quadratic; /* first: the check's "toggled" then changes nothing */
  gtk_check_button_set_active (GTK_CHECK_BUTTON (self->quadratic_check), quadratic);
  run_fits (self);
}

guint
rs_airframe_page_get_n_runs (RsAirframePage *self)
{
  return self->n_runs;
}

const rs_af_fit_run *
rs_airframe_page_get_run (RsAirframePage *self, guint i)
{
  return i < self->n_runs ? &self->runs[i] : NULL;
}

RsFitCard *
rs_airframe_page_get_card (RsAirframePage *self, rs_af_fit_kind kind)
{
  return kind < RS_AF_FIT_KINDS ? self->card[kind] : NULL;
}

gboolean
rs_airframe_page_load_parts (RsAirframePage *self, const char *json_path, GError **error)
{
  g_autofree char *text = NULL;
  gsize len = 0;
  if (!g_file_get_contents (json_path, &text, &len, error))
    return FALSE;
  rs_error err;
  rs_af_parts_file pf;
  if (rs_af_parts_parse (text, len, &pf, &err) != RS_AF_OK)
    {
      g_set_error (error, G_IO_ERROR, G_IO_ERROR_INVALID_DATA, "%s: %s", json_path, err.message);
      return FALSE;
    }
  self->parts = pf;
  self->have_parts = TRUE;
  g_autofree char *base = g_path_get_basename (json_path);
  gtk_label_set_text (GTK_LABEL (self->parts_label), base);
  build_airframe (self);
  return TRUE;
}

gboolean
rs_airframe_page_save_airframe (RsAirframePage *self, const char *path, GError **error)
{
  if (!self->have_airframe)
    {
      g_set_error (error, G_IO_ERROR, G_IO_ERROR_FAILED,
                   "Nothing to save yet: open a motor-test log and a parts file first");
      return FALSE;
    }
  rs_strbuf js = RS_STRBUF_INIT;
  gboolean ok = rs_af_airframe_write (&js, &self->airframe);
  if (!ok)
    g_set_error (error, G_IO_ERROR, G_IO_ERROR_FAILED, "Out of memory writing the airframe");
  else
    ok = g_file_set_contents (path, js.data, (gssize) js.len, error);
  rs_strbuf_free (&js);
  return ok;
}

/* ---- the bar ----------------------------------------------------------------- */

/* An entry's number in the log's unit, NAN when empty; FALSE when it is
 * not a number. */
static gboolean
entry_value (GtkWidget *entry, double *out)
{
  const char *s = gtk_editable_get_text (GTK_EDITABLE (entry));
  while (*s == ' ')
    s++;
  *out = NAN;
  return !*s || rs_num_parse (s, strlen (s), out) == RS_NUM_OK;
}

static void
on_window_changed (GtkWidget *entry, RsAirframePage *self)
{
  double lo, hi;
  if (!entry_value (self->low_entry, &lo) || !entry_value (self->high_entry, &hi))
    {
      rs_banner_show (self->banner, RS_BANNER_WARNING,
                      "The throttle window takes numbers in the log's unit (empty: the lowest "
                      "and highest levels)",
                      NULL, NULL);
      return;
    }
  rs_banner_hide (self->banner);
  rs_airframe_page_set_window (self, lo, hi);
}

static void
on_quadratic (GtkCheckButton *b, RsAirframePage *self)
{
  if (gtk_check_button_get_active (b) != self->quadratic)
    rs_airframe_page_set_quadratic (self, gtk_check_button_get_active (b));
}

typedef gboolean (*LoadFn) (RsAirframePage *, const char *, GError **);

static void
on_open_response (GtkNativeDialog *d, int response, RsAirframePage *self)
{
  LoadFn load = g_object_get_data (G_OBJECT (d), "load");
  if (response == GTK_RESPONSE_ACCEPT)
    {
      g_autoptr (GFile) file = gtk_file_chooser_get_file (GTK_FILE_CHOOSER (d));
      g_autofree char *path = g_file_get_path (file);
      g_autoptr (GError) err = NULL;
      if (!load (self, path, &err))
        rs_banner_show (self->banner, RS_BANNER_ERROR, err->message, NULL, NULL);
      else
        rs_banner_hide (self->banner);
    }
  g_object_unref (d);
}

static void
open_file (RsAirframePage *self, const char *title, LoadFn load)
{
  GtkFileChooserNative *fc
      = gtk_file_chooser_native_new (title, GTK_WINDOW (gtk_widget_get_root (GTK_WIDGET (self))),
                                     GTK_FILE_CHOOSER_ACTION_OPEN, "_Open", "_Cancel");
  g_object_set_data (G_OBJECT (fc), "load", load);
  g_signal_connect (fc, "response", G_CALLBACK (on_open_response), self);
  gtk_native_dialog_show (GTK_NATIVE_DIALOG (fc));
}

static void
on_open_log (GtkButton *b, RsAirframePage *self)
{
  open_file (self, "Motor-Test Log (CSV: t, throttle, rpm or omega, thrust, torque)",
             rs_airframe_page_load_log);
}

static void
on_open_parts (GtkButton *b, RsAirframePage *self)
{
  open_file (self, "Parts File (JSON: masses and sizes)", rs_airframe_page_load_parts);
}

static void
on_save_response (GtkNativeDialog *d, int response, RsAirframePage *self)
{
  if (response == GTK_RESPONSE_ACCEPT)
    {
      g_autoptr (GFile) file = gtk_file_chooser_get_file (GTK_FILE_CHOOSER (d));
      g_autofree char *path = g_file_get_path (file);
      g_autoptr (GError) err = NULL;
      if (!rs_airframe_page_save_airframe (self, path, &err))
        rs_banner_show (self->banner, RS_BANNER_ERROR, err->message, NULL, NULL);
      else
        {
          g_autofree char *msg = g_strdup_printf ("Saved %s: 'rigscope-cli model --airframe %s' "
                                                  "flies it",
                                                  path, path);
          rs_banner_show (self->banner, RS_BANNER_INFO, msg, NULL, NULL);
        }
    }
  g_object_unref (d);
}

static void
on_save (GtkButton *b, RsAirframePage *self)
{
  GtkFileChooserNative *fc = gtk_file_chooser_native_new (
      "Save Airframe", GTK_WINDOW (gtk_widget_get_root (GTK_WIDGET (self))),
      GTK_FILE_CHOOSER_ACTION_SAVE, "_Save", "_Cancel");
  gtk_file_chooser_set_current_name (GTK_FILE_CHOOSER (fc), "airframe.json");
  g_signal_connect (fc, "response", G_CALLBACK (on_save_response), self);
  gtk_native_dialog_show (GTK_NATIVE_DIALOG (fc));
}

/* ---- object ------------------------------------------------------------------ */

static void
rs_airframe_page_dispose (GObject *obj)
{
  RsAirframePage *self = RS_AIRFRAME_PAGE (obj);
  if (self->box)
    clear_cards (self);
  gtk_widget_dispose_template (GTK_WIDGET (self), RS_TYPE_AIRFRAME_PAGE);
  self->box = NULL;
  rs_af_fit_runs_clear (self->runs, self->n_runs);
  self->n_runs = 0;
  if (self->have_log)
    rs_af_motor_data_free (&self->data);
  self->have_log = FALSE;
  g_clear_pointer (&self->log_name, g_free);
  G_OBJECT_CLASS (rs_airframe_page_parent_class)->dispose (obj);
}

static void
rs_airframe_page_get_property (GObject *obj, guint id, GValue *value, GParamSpec *pspec)
{
  RsAirframePage *self = RS_AIRFRAME_PAGE (obj);
  switch (id)
    {
    case PROP_SUMMARY:
      g_value_set_string (value, gtk_label_get_text (GTK_LABEL (self->summary)));
      break;
    case PROP_CAN_SAVE: g_value_set_boolean (value, self->have_airframe); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (obj, id, pspec);
    }
}

static void
rs_airframe_page_class_init (RsAirframePageClass *klass)
{
  GtkWidgetClass *wc = GTK_WIDGET_CLASS (klass);
  G_OBJECT_CLASS (klass)->dispose = rs_airframe_page_dispose;
  G_OBJECT_CLASS (klass)->get_property = rs_airframe_page_get_property;
  const GParamFlags ro = G_PARAM_READABLE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS;
  /* what the airframe is (mass, inertia, every propulsion value and where
   * it came from), or what is still needed */
  props[PROP_SUMMARY] = g_param_spec_string ("summary", NULL, NULL, NULL, ro);
  /* an airframe is built: Save writes it */
  props[PROP_CAN_SAVE] = g_param_spec_boolean ("can-save", NULL, NULL, FALSE, ro);
  g_object_class_install_properties (G_OBJECT_CLASS (klass), N_PROPS, props);
  gtk_widget_class_set_layout_manager_type (wc, GTK_TYPE_BIN_LAYOUT);
  gtk_widget_class_set_css_name (wc, "rs-airframe-page");
  g_type_ensure (RS_TYPE_BANNER);
  gtk_widget_class_set_template_from_resource (
      wc, "/io/github/rigscope/Rigscope/ui/rs-airframe-page.ui");
#define CHILD(n) gtk_widget_class_bind_template_child (wc, RsAirframePage, n)
  CHILD (box);
  CHILD (banner);
  CHILD (log_label);
  CHILD (low_entry);
  CHILD (high_entry);
  CHILD (unit_label);
  CHILD (quadratic_check);
  CHILD (cards);
  CHILD (empty);
  CHILD (parts_label);
  CHILD (save_button);
  CHILD (summary);
#undef CHILD
  gtk_widget_class_bind_template_callback (wc, on_open_log);
  gtk_widget_class_bind_template_callback (wc, on_window_changed);
  gtk_widget_class_bind_template_callback (wc, on_quadratic);
  gtk_widget_class_bind_template_callback (wc, on_open_parts);
  gtk_widget_class_bind_template_callback (wc, on_save);
}

static void
rs_airframe_page_init (RsAirframePage *self)
{
  self->low = self->high = NAN;
  gtk_widget_init_template (GTK_WIDGET (self));
  build_airframe (self);
}

GtkWidget *
rs_airframe_page_new (void)
{
  return g_object_new (RS_TYPE_AIRFRAME_PAGE, NULL);
}
