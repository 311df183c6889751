/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-model-page.h"

#include <math.h>
#include <string.h>

#include "rs-attitude-feed.h"
#include "rs-banner.h"
#include "rs-store.h"
#include "rs_calib.h"
#include "rs_calib_json.h"
#include "rs_csv.h"
#include "rs_quat.h"

/* the model drawn last, on top of the truth it should cover */
enum { SER_MEASURED, SER_TRUTH, SER_MODEL };

struct _RsModelPage {
  GtkWidget parent_instance;
  GtkWidget *box, *session_spin, *estimator, *truth_label, *status, *table;
  RsBanner *banner;
  RsStripChart *chart[3];
  RsTimeAxis *axis;

  char *db_path;
  gint64 session;
  GArray *samples; /* rs_sample of the session (IMU, MAG, STATUS) */
  rs_calib mag;
  gboolean have_mag;
  /* truth: t [s since the rig's power-on] and q */
  GArray *truth_t, *truth_q;
  double truth_offset; /* rig uptime at the session's t = 0 */
  gboolean ran, ran_truth;
  rs_residual_summary vs_meas, vs_truth;
};

G_DEFINE_FINAL_TYPE (RsModelPage, rs_model_page, GTK_TYPE_WIDGET)

static void
table_cell (RsModelPage *self, int col, int row, const char *text, const char *css)
{
  GtkWidget *old = gtk_grid_get_child_at (GTK_GRID (self->table), col, row);
  if (old)
    gtk_grid_remove (GTK_GRID (self->table), old);
  GtkWidget *l = gtk_label_new (text);
  gtk_label_set_xalign (GTK_LABEL (l), col ? 1 : 0);
  if (css)
    gtk_widget_add_css_class (l, css);
  gtk_grid_attach (GTK_GRID (self->table), l, col, row, 1, 1);
}

static void
show_table (RsModelPage *self)
{
  static const char *const heads[] = { "", "RMS vs measured", "max", "drift",
                                       "RMS vs truth", "max", "drift" };
  static const char *const rows[] = { "roll", "pitch", "yaw" };
  for (int c = 0; c < 7; c++)
    table_cell (self, c, 0, heads[c], "heading");
  char buf[64];
  for (int a = 0; a < 3; a++)
    {
      table_cell (self, 0, a + 1, rows[a], NULL);
      for (int which = 0; which < 2; which++)
        {
          const rs_residual_summary *s = which ? &self->vs_truth : &self->vs_meas;
          gboolean have = which ? self->ran_truth : self->ran;
          have = have && s->n[a] > 0;
          int c0 = 1 + 3 * which;
          g_snprintf (buf, sizeof buf, have ? "%.2f°" : "—", s->rms_deg[a]);
          table_cell (self, c0, a + 1, buf, NULL);
          g_snprintf (buf, sizeof buf, have ? "%.2f°" : "—", s->max_deg[a]);
          table_cell (self, c0 + 1, a + 1, buf, NULL);
          g_snprintf (buf, sizeof buf, have ? "%+.2f°/min" : "—", s->drift_deg_min[a]);
          table_cell (self, c0 + 2, a + 1, buf, NULL);
        }
    }
}

static void
add_angles (RsModelPage *self, guint series, double t, const double q[4])
{
  double r, p, y;
  rs_q_to_euler (q, &r, &p, &y);
  rs_strip_chart_append (self->chart[0], series, t, r);
  rs_strip_chart_append (self->chart[1], series, t, p);
  rs_strip_chart_append (self->chart[2], series, t, y);
}

/* Run the estimator over the session; measured attitude and truth beside. */
static void
run (RsModelPage *self)
{
  for (int i = 0; i < 3; i++)
    rs_strip_chart_clear (self->chart[i]);
  self->ran = self->ran_truth = FALSE;
  if (!self->samples)
    {
      show_table (self);
      return;
    }
  rs_est est;
  rs_est_params p;
  rs_est_params_default (&p);
  rs_est_init (&est, rs_model_page_get_estimator (self), &p);
  rs_residual r_meas, r_truth;
  rs_residual_reset (&r_meas);
  rs_residual_reset (&r_truth);
  double mag[3];
  gboolean have_field = FALSE;
  gsize hint = 0, n_truth = self->truth_t ? self->truth_t->len : 0;
  double t_end = 0;
  for (guint i = 0; i < self->samples->len; i++)
    {
      const rs_sample *s = &g_array_index (self->samples, rs_sample, i);
      if (s->kind == RS_SAMPLE_MAG && self->have_mag && !s->u.mag.overflow)
        {
          rs_calib_apply (&self->mag, s->u.mag.b, mag);
          have_field = TRUE;
        }
      if (s->kind != RS_SAMPLE_IMU)
        continue;
      rs_est_sample e;
      rs_attitude_sample_from_imu (s, &e);
      if (have_field)
        {
          e.has_mag = TRUE;
          memcpy (e.mag, mag, sizeof mag);
        }
      if (!rs_est_update (&est, &e))
        continue;
      double q[4], qm[4];
      if (!rs_est_quat (&est, q))
        continue;
      add_angles (self, SER_MODEL, e.t, q);
      bool heading_valid;
      if (rs_measured_attitude (&e, q, qm, &heading_valid))
        {
          add_angles (self, SER_MEASURED, e.t, qm);
          rs_residual_add (&r_meas, e.t, q, qm, heading_valid);
          self->ran = TRUE;
        }
      double qt[4];
      if (n_truth && rs_series_at ((const double *) self->truth_t->data,
                                   (const double (*)[4]) self->truth_q->data, n_truth,
                                   e.t + self->truth_offset, 0.1, &hint, qt))
        {
          add_angles (self, SER_TRUTH, e.t, qt);
          rs_residual_add (&r_truth, e.t, q, qt, true);
          self->ran_truth = TRUE;
        }
      t_end = e.t;
    }
  rs_residual_summary_get (&r_meas, &self->vs_meas);
  rs_residual_summary_get (&r_truth, &self->vs_truth);
  rs_time_axis_set_view (self->axis, t_end, MAX (t_end, 1));
  show_table (self);
  g_autofree char *msg = g_strdup_printf (
      "Session %" G_GINT64_FORMAT ", %s estimator%s%s", self->session,
      rs_est_name (rs_model_page_get_estimator (self)),
      self->have_mag ? "" : " — no accepted magnetometer calibration in the library: yaw is "
                            "the gyro's alone and not compared with a measured heading",
      n_truth && !self->ran_truth ? " — the truth does not overlap this session" : "");
  gtk_label_set_text (GTK_LABEL (self->status), msg);
}

gboolean
rs_model_page_load_session (RsModelPage *self, gint64 session, GError **error)
{
  g_autofree char *path = rs_store_resolve_path (self->db_path);
  g_autoptr (RsStore) store = rs_store_open (path, RS_STORE_OPEN_READ_ONLY, error);
  if (!store)
    return FALSE;
  GArray *a = rs_store_read_samples_array (store, session, -INFINITY, INFINITY,
                                           RS_KIND (RS_SAMPLE_IMU) | RS_KIND (RS_SAMPLE_MAG)
                                             | RS_KIND (RS_SAMPLE_STATUS), error);
  if (!a)
    return FALSE;
  g_clear_pointer (&self->samples, g_array_unref);
  self->samples = a;
  self->session = session;
  gtk_spin_button_set_value (GTK_SPIN_BUTTON (self->session_spin), (double) session);
  /* the rig's clock at t = 0, for lining the truth (time since power-on) up */
  self->truth_offset = 0;
  for (guint i = 0; i < a->len; i++)
    {
      const rs_sample *s = &g_array_index (a, rs_sample, i);
      if (s->kind == RS_SAMPLE_STATUS)
        {
          self->truth_offset = s->u.status.uptime_ms / 1000.0 - s->t;
          break;
        }
    }
  self->have_mag = FALSE;
  g_autoptr (GError) cerr = NULL;
  g_autoptr (RsCalibration) c = rs_store_latest_calibration (store, "mag", TRUE, &cerr);
  char err[256];
  if (c && rs_calib_from_json (c->json, strlen (c->json), &self->mag, err, sizeof err))
    self->have_mag = TRUE;
  rs_banner_hide (self->banner);
  run (self);
  return TRUE;
}

gboolean
rs_model_page_load_truth (RsModelPage *self, const char *csv_path, GError **error)
{
  g_clear_pointer (&self->truth_t, g_array_unref);
  g_clear_pointer (&self->truth_q, g_array_unref);
  gtk_label_set_text (GTK_LABEL (self->truth_label), "no truth");
  if (csv_path)
    {
      g_autofree char *text = NULL;
      gsize len;
      if (!g_file_get_contents (csv_path, &text, &len, error))
        return FALSE;
      static const rs_csv_column cols[] = {
        { "t_s", RS_CSV_REQUIRED }, { "qw", RS_CSV_REQUIRED }, { "qx", RS_CSV_REQUIRED },
        { "qy", RS_CSV_REQUIRED }, { "qz", RS_CSV_REQUIRED },
      };
      rs_csv_table tab;
      rs_csv_error cerr;
      if (!rs_csv_load_text (text, len, cols, G_N_ELEMENTS (cols), &tab, &cerr))
        {
          g_set_error (error, G_IO_ERROR, G_IO_ERROR_INVALID_DATA, "%s: %s (a truth file comes "
                       "from rig-sim --truth F.csv)", csv_path, cerr.message);
          rs_csv_table_free (&tab);
          return FALSE;
        }
      self->truth_t = g_array_sized_new (FALSE, FALSE, sizeof (double), tab.nrows);
      self->truth_q = g_array_sized_new (FALSE, FALSE, 4 * sizeof (double), tab.nrows);
      for (size_t i = 0; i < tab.nrows; i++)
        {
          double t = rs_csv_at (&tab, i, 0);
          double q[4] = { rs_csv_at (&tab, i, 1), rs_csv_at (&tab, i, 2), rs_csv_at (&tab, i, 3),
                          rs_csv_at (&tab, i, 4) };
          g_array_append_val (self->truth_t, t);
          g_array_append_vals (self->truth_q, q, 1);
        }
      rs_csv_table_free (&tab);
      g_autofree char *base = g_path_get_basename (csv_path);
      gtk_label_set_text (GTK_LABEL (self->truth_label), base);
    }
  run (self);
  return TRUE;
}

void
rs_model_page_set_estimator (RsModelPage *self, rs_est_kind kind)
{
  gtk_drop_down_set_selected (GTK_DROP_DOWN (self->estimator), kind);
}

rs_est_kind
rs_model_page_get_estimator (RsModelPage *self)
{
  guint k = gtk_drop_down_get_selected (GTK_DROP_DOWN (self->estimator));
  return k < RS_EST_COUNT ? (rs_est_kind) k : RS_EST_ROBUST;
}

RsStripChart *
rs_model_page_get_chart (RsModelPage *self, guint axis)
{
  g_return_val_if_fail (axis < 3, NULL);
  return self->chart[axis];
}

gboolean
rs_model_page_get_summary (RsModelPage *self, gboolean vs_truth, rs_residual_summary *out)
{
  if (!(vs_truth ? self->ran_truth : self->ran))
    return FALSE;
  *out = vs_truth ? self->vs_truth : self->vs_meas;
  return TRUE;
}

void
rs_model_page_set_library (RsModelPage *self, const char *db_path)
{
  g_free (self->db_path);
  self->db_path = g_strdup (db_path);
}

/* ---- controls ----------------------------------------------------------------- */

static void
on_estimator (GObject *dd, GParamSpec *ps, RsModelPage *self)
{
  run (self);
}

static void
on_load (GtkButton *b, RsModelPage *self)
{
  g_autoptr (GError) err = NULL;
  if (!rs_model_page_load_session (self, (gint64) gtk_spin_button_get_value (GTK_SPIN_BUTTON (self->session_spin)), &err))
    rs_banner_show (self->banner, RS_BANNER_ERROR, err->message, NULL, NULL);
}

static void
on_truth_response (GtkNativeDialog *d, int response, RsModelPage *self)
{
  if (response == GTK_RESPONSE_ACCEPT)
    {
      g_autoptr (GFile) f = gtk_file_chooser_get_file (GTK_FILE_CHOOSER (d));
      g_autofree char *path = g_file_get_path (f);
      g_autoptr (GError) err = NULL;
      if (!rs_model_page_load_truth (self, path, &err))
        rs_banner_show (self->banner, RS_BANNER_ERROR, err->message, NULL, NULL);
    }
  g_object_unref (d);
}

static void
on_truth (GtkButton *b, RsModelPage *self)
{
  GtkFileChooserNative *fc = gtk_file_chooser_native_new (
      "Truth of the Emulated Session (rig-sim --truth)",
      GTK_WINDOW (gtk_widget_get_root (GTK_WIDGET (self))), GTK_FILE_CHOOSER_ACTION_OPEN,
      "_Open", "_Cancel");
  g_signal_connect (fc, "response", G_CALLBACK (on_truth_response), self);
  gtk_native_dialog_show (GTK_NATIVE_DIALOG (fc));
}

/* ---- object -------------------------------------------------------------------- */

static void
rs_model_page_dispose (GObject *obj)
{
  RsModelPage *self = RS_MODEL_PAGE (obj);
  g_clear_pointer (&self->box, gtk_widget_unparent);
  g_clear_pointer (&self->samples, g_array_unref);
  g_clear_pointer (&self->truth_t, g_array_unref);
  g_clear_pointer (&self->truth_q, g_array_unref);
  g_clear_pointer (&self->db_path, g_free);
  g_clear_object (&self->axis);
  G_OBJECT_CLASS (rs_model_page_parent_class)->dispose (obj);
}

static void
rs_model_page_class_init (RsModelPageClass *klass)
{
  G_OBJECT_CLASS (klass)->dispose = rs_model_page_dispose;
  gtk_widget_class_set_layout_manager_type (GTK_WIDGET_CLASS (klass), GTK_TYPE_BIN_LAYOUT);
  gtk_widget_class_set_css_name (GTK_WIDGET_CLASS (klass), "rs-model-page");
}

static void
rs_model_page_init (RsModelPage *self)
{
  self->box = gtk_box_new (GTK_ORIENTATION_VERTICAL, 4);
  self->banner = RS_BANNER (rs_banner_new ());
  GtkWidget *bar = gtk_box_new (GTK_ORIENTATION_HORIZONTAL, 8);
  gtk_widget_set_margin_start (bar, 8);
  gtk_widget_set_margin_end (bar, 8);
  gtk_widget_set_margin_top (bar, 6);
  gtk_box_append (GTK_BOX (bar), gtk_label_new ("Session"));
  self->session_spin = gtk_spin_button_new_with_range (1, 1e6, 1);
  gtk_box_append (GTK_BOX (bar), self->session_spin);
  GtkWidget *load = gtk_button_new_with_label ("Run");
  g_signal_connect (load, "clicked", G_CALLBACK (on_load), self);
  gtk_box_append (GTK_BOX (bar), load);
  gtk_box_append (GTK_BOX (bar), gtk_label_new ("Estimator"));
  const char *names[RS_EST_COUNT + 1];
  for (int k = 0; k < RS_EST_COUNT; k++)
    names[k] = rs_est_name (k);
  names[RS_EST_COUNT] = NULL;
  self->estimator = gtk_drop_down_new_from_strings (names);
  gtk_drop_down_set_selected (GTK_DROP_DOWN (self->estimator), RS_EST_ROBUST);
  g_signal_connect (self->estimator, "notify::selected", G_CALLBACK (on_estimator), self);
  gtk_box_append (GTK_BOX (bar), self->estimator);
  GtkWidget *truth = gtk_button_new_with_label ("Truth CSV…");
  gtk_widget_set_tooltip_text (truth, "For emulated sessions: the file rig-sim --truth wrote");
  g_signal_connect (truth, "clicked", G_CALLBACK (on_truth), self);
  gtk_box_append (GTK_BOX (bar), truth);
  self->truth_label = gtk_label_new ("no truth");
  gtk_widget_add_css_class (self->truth_label, "dim-label");
  gtk_box_append (GTK_BOX (bar), self->truth_label);
  self->status = gtk_label_new ("Choose a session and press Run");
  gtk_label_set_wrap (GTK_LABEL (self->status), TRUE);
  gtk_label_set_xalign (GTK_LABEL (self->status), 0);
  gtk_widget_set_hexpand (self->status, TRUE);
  gtk_box_append (GTK_BOX (bar), self->status);

  self->axis = rs_time_axis_new (60);
  rs_time_axis_set_follow (self->axis, FALSE);
  GtkWidget *charts = gtk_box_new (GTK_ORIENTATION_VERTICAL, 2);
  static const char *const titles[] = { "Roll", "Pitch", "Yaw" };
  for (int i = 0; i < 3; i++)
    {
      self->chart[i] = RS_STRIP_CHART (rs_strip_chart_new (titles[i]));
      rs_strip_chart_set_axis (self->chart[i], self->axis);
      rs_strip_chart_set_unit (self->chart[i], "°", 180 / G_PI);
      rs_strip_chart_add_series (self->chart[i], "measured", 0);
      rs_strip_chart_add_series (self->chart[i], "truth", 1);
      rs_strip_chart_add_series (self->chart[i], "model", 2);
      rs_strip_chart_set_min_span (self->chart[i], 10 * G_PI / 180);
      gtk_widget_set_vexpand (GTK_WIDGET (self->chart[i]), TRUE);
      gtk_box_append (GTK_BOX (charts), GTK_WIDGET (self->chart[i]));
    }
  self->table = gtk_grid_new ();
  gtk_grid_set_column_spacing (GTK_GRID (self->table), 18);
  gtk_widget_set_margin_start (self->table, 12);
  gtk_widget_set_margin_bottom (self->table, 8);
  gtk_box_append (GTK_BOX (self->box), GTK_WIDGET (self->banner));
  gtk_box_append (GTK_BOX (self->box), bar);
  gtk_widget_set_vexpand (charts, TRUE);
  gtk_box_append (GTK_BOX (self->box), charts);
  gtk_box_append (GTK_BOX (self->box), self->table);
  gtk_widget_set_parent (self->box, GTK_WIDGET (self));
  show_table (self);
}

GtkWidget *
rs_model_page_new (void)
{
  return g_object_new (RS_TYPE_MODEL_PAGE, NULL);
}
