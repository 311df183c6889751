/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-calib-page.h"

#include <math.h>
#include <string.h>

#include "rs-banner.h"
#include "rs-calib-gates.h"
#include "rs-point-cloud.h"
#include "rs-projection-plot.h"
#include "rs-store.h"
#include "rs_accel.h"
#include "rs_calib_json.h"
#include "rs_gyro.h"
#include "rs_mag.h"

struct _RsCalibPage {
  GtkWidget parent_instance;

  /* template */
  GtkWidget *root, *steps, *kind_dropdown, *explain_label, *start_live_button, *session_spin,
      *start_session_button, *cloud_box, *collect_title, *coverage_title, *instruction_label,
      *coverage_bar, *coverage_label, *residual_title, *residual_bar, *residual_label, *faces_box,
      *count_label, *restart_button, *fit_button, *verdict_label, *plots_box, *numbers_label,
      *gates_grid, *reasons_label, *back_button, *again_button, *export_button, *save_button,
      *apply_button;
  RsBanner *banner;

  RsPointCloud *cloud;
  RsProjectionPlot *plot[3];
  GtkWidget *face_bar[RS_FACE_COUNT];

  char *db_path;
  RsCalibStep step;
  gboolean collecting, live;
  gint64 session;
  guint refresh_id;
  gint64 last_quick_fit_us;

  rs_mag_collector *coll;
  rs_mag_options mag_opts;
  /* large (stillness windows): on the heap, the instance must stay
   * under GObject's 64 KB */
  rs_accel6 *acc6;
  rs_gyro_bias *gyro;
  double last_f[3], last_w[3];
  gboolean have_imu;
  gboolean have_acc_cal;
  rs_calib acc_cal; /* corrects the accelerometer for the magnetometer step */
  rs_accel6_status acc_status;
  rs_gyro_status gyro_status;

  gboolean have_result;
  rs_calib result;
  rs_mag_quality quality;
  RsCalibGate gates[RS_CALIB_MAX_GATES];
  guint n_gates;
  /* what the page shows, for its properties */
  GVariant *gates_shown; /* a(ssss), empty without a result */
  double face_progress[RS_FACE_COUNT];
  gboolean can_apply;
};

G_DEFINE_FINAL_TYPE (RsCalibPage, rs_calib_page, GTK_TYPE_WIDGET)

static RsCalib *
calib_copy (const RsCalib *c)
{
  return g_memdup2 (c, sizeof *c);
}

G_DEFINE_BOXED_TYPE (RsCalib, rs_calib, calib_copy, g_free)

enum {
  PROP_0,
  PROP_STEP,
  PROP_VERDICT,
  PROP_N_READINGS,
  PROP_RESULT,
  PROP_GATES,
  PROP_CAN_APPLY,
  PROP_FACE_PROGRESS,
  N_PROPS
};
static GParamSpec *props[N_PROPS];

enum { SIG_APPLY, N_SIGNALS };
static guint signals[N_SIGNALS];

static const char *const explain_text[] = {
  "Hard iron (magnets and magnetised steel on the rig) shifts every magnetometer reading; soft "
  "iron (nearby steel) stretches them into an ellipsoid. The fit finds both, so the heading is "
  "right whichever way the rig points.\n\n"
  "Hold the rig away from metal, magnets, motors and wires carrying current. Turn it slowly "
  "through every direction — nose up and down, rolled to each side, upside down — until the "
  "sphere is covered. The fit is accepted only when every quality check passes; each one that "
  "fails says what to do.",
  "The accelerometer's offset and scale come from six still poses, one per face: level, upside "
  "down, nose down, nose up, right side down and left side down. Put the rig on each face on a "
  "flat table and hold it still for a few seconds; the bars fill as each face is measured.",
  "The gyroscope's bias is its reading at rest. Put the rig down and leave it still for a few "
  "seconds: moving readings are not counted.",
};

/* ---- what the page shows, as its properties -------------------------------------- */

static GVariant *
no_gates (void)
{
  return g_variant_new_array (G_VARIANT_TYPE ("(ssss)"), NULL, 0);
}

/* The result, its gates' table and whether it can be applied: after a fit
 * and when the result goes. */
static void
result_changed (RsCalibPage *self)
{
  GVariantBuilder b;
  g_variant_builder_init (&b, G_VARIANT_TYPE ("a(ssss)"));
  for (guint i = 0; self->have_result && i < self->n_gates; i++)
    {
      const RsCalibGate *g = &self->gates[i];
      g_variant_builder_add (&b, "(ssss)", g->name, g->value, g->limit,
                             rs_calib_gate_verdict_name (g->verdict));
    }
  GVariant *gates = g_variant_ref_sink (g_variant_builder_end (&b));
  gboolean can_apply = self->have_result && self->result.accepted;
  GObject *obj = G_OBJECT (self);
  g_object_freeze_notify (obj);
  g_object_notify_by_pspec (obj, props[PROP_RESULT]);
  if (!g_variant_equal (gates, self->gates_shown))
    {
      g_clear_pointer (&self->gates_shown, g_variant_unref);
      self->gates_shown = g_steal_pointer (&gates);
      g_object_notify_by_pspec (obj, props[PROP_GATES]);
    }
  g_clear_pointer (&gates, g_variant_unref);
  if (self->can_apply != can_apply)
    {
      self->can_apply = can_apply;
      g_object_notify_by_pspec (obj, props[PROP_CAN_APPLY]);
    }
  g_object_thaw_notify (obj);
}

static void
update_face_progress (RsCalibPage *self)
{
  gboolean changed = FALSE;
  for (int f = 0; f < RS_FACE_COUNT; f++)
    {
      double p = rs_accel6_progress (self->acc6, (rs_face) f);
      changed |= p != self->face_progress[f];
      self->face_progress[f] = p;
    }
  if (changed)
    g_object_notify_by_pspec (G_OBJECT (self), props[PROP_FACE_PROGRESS]);
}

/* ---- collecting --------------------------------------------------------------- */

static void
reset_collectors (RsCalibPage *self)
{
  if (self->coll && rs_mag_collector_count (self->coll) > 0)
    {
      rs_mag_collector_reset (self->coll);
      g_object_notify_by_pspec (G_OBJECT (self), props[PROP_N_READINGS]);
    }
  rs_accel6_init (self->acc6, NULL);
  rs_gyro_bias_init (self->gyro, NULL);
  memset (&self->acc_status, 0, sizeof self->acc_status);
  memset (&self->gyro_status, 0, sizeof self->gyro_status);
  self->acc_status.face = -1;
  self->have_imu = FALSE;
  update_face_progress (self);
  if (self->have_result)
    {
      self->have_result = FALSE;
      result_changed (self);
    }
  rs_point_cloud_clear (self->cloud);
  rs_point_cloud_set_sphere (self->cloud, (double[3]){ 0, 0, 0 }, 0);
  rs_point_cloud_set_coverage (self->cloud, 0, NULL, NULL);
}

static void
feed (RsCalibPage *self, const rs_sample *samples, guint n)
{
  size_t was = rs_mag_collector_count (self->coll);
  for (guint i = 0; i < n; i++)
    {
      const rs_sample *s = &samples[i];
      if (s->kind == RS_SAMPLE_IMU)
        {
          memcpy (self->last_f, s->u.imu.f, sizeof self->last_f);
          if (self->have_acc_cal)
            rs_calib_apply (&self->acc_cal, self->last_f, self->last_f);
          memcpy (self->last_w, s->u.imu.w, sizeof self->last_w);
          self->have_imu = TRUE;
          if (self->step == RS_CALIB_STEP_ACCEL)
            self->acc_status = rs_accel6_add (self->acc6, s->u.imu.f, s->u.imu.w);
          else if (self->step == RS_CALIB_STEP_GYRO)
            self->gyro_status = rs_gyro_bias_add (self->gyro, s->u.imu.w, s->u.imu.f);
        }
      else if (s->kind == RS_SAMPLE_MAG && self->step == RS_CALIB_STEP_MAG && !s->u.mag.overflow)
        {
          if (rs_mag_collector_add (self->coll, s->u.mag.b, self->have_imu ? self->last_f : NULL)
              == RS_MAG_ADDED)
            rs_point_cloud_add (self->cloud, s->u.mag.b);
        }
    }
  if (rs_mag_collector_count (self->coll) != was)
    g_object_notify_by_pspec (G_OBJECT (self), props[PROP_N_READINGS]);
  if (self->step == RS_CALIB_STEP_ACCEL)
    update_face_progress (self);
}

/* Live gauges: coverage from the collector's running centre, the residual
 * from a quick fit now and then, the faces' and the bias's progress. */
static void
refresh_collect (RsCalibPage *self)
{
  char buf[256];
  if (self->step == RS_CALIB_STEP_MAG)
    {
      unsigned counts[RS_SPHERE_MAX_REGIONS] = { 0 };
      double centre[3] = { 0, 0, 0 };
      double cov = rs_mag_collector_coverage (self->coll, counts, centre);
      const rs_sphere_grid *g = rs_mag_collector_grid (self->coll);
      double (*centres)[3] = g_malloc_n (g->n, sizeof *centres);
      gboolean *covered = g_new (gboolean, g->n);
      for (size_t k = 0; k < g->n; k++)
        {
          rs_sphere_region r;
          rs_sphere_grid_region (g, k, &r);
          memcpy (centres[k], r.centre, sizeof centres[k]);
          covered[k] = counts[k] > 0;
        }
      rs_point_cloud_set_coverage (self->cloud, (guint) g->n, (const double (*)[3]) centres,
                                   covered);
      g_free (centres);
      g_free (covered);
      gtk_level_bar_set_value (GTK_LEVEL_BAR (self->coverage_bar), cov);
      g_snprintf (buf, sizeof buf, "%.0f %% of %zu directions (%.0f %% needed)", cov, g->n,
                  self->mag_opts.min_coverage_pct);
      gtk_label_set_text (GTK_LABEL (self->coverage_label), buf);
      size_t kept = rs_mag_collector_count (self->coll);
      g_snprintf (buf, sizeof buf, "%zu readings kept, %zu near-duplicates dropped", kept,
                  rs_mag_collector_duplicates (self->coll));
      gtk_label_set_text (GTK_LABEL (self->count_label), buf);
      gint64 now = g_get_monotonic_time ();
      if (kept >= self->mag_opts.min_samples && now - self->last_quick_fit_us > G_USEC_PER_SEC)
        {
          rs_calib c;
          rs_mag_quality q;
          self->last_quick_fit_us = now;
          rs_mag_collector_calibrate (self->coll, &self->mag_opts, &c, &q);
          if (q.fitted)
            {
              gtk_level_bar_set_value (GTK_LEVEL_BAR (self->residual_bar),
                                       MIN (q.residual_rms_pct, 5));
              g_snprintf (buf, sizeof buf, "%.2f %% of the field (%.1f %% at most) · field %.1f µT",
                          q.residual_rms_pct, self->mag_opts.max_residual_pct, q.field_strength_uT);
              rs_point_cloud_set_sphere (self->cloud, c.offset, q.field_strength);
            }
          else
            g_snprintf (buf, sizeof buf, "no fit yet: %s", c.reasons.n ? c.reasons.text[0] : "");
          gtk_label_set_text (GTK_LABEL (self->residual_label), buf);
        }
      else if (kept < self->mag_opts.min_samples)
        {
          g_snprintf (buf, sizeof buf, "after %zu readings", self->mag_opts.min_samples);
          gtk_label_set_text (GTK_LABEL (self->residual_label), buf);
        }
      gtk_widget_set_sensitive (self->fit_button, kept > 0);
    }
  else if (self->step == RS_CALIB_STEP_ACCEL)
    {
      for (int f = 0; f < RS_FACE_COUNT; f++)
        gtk_level_bar_set_value (GTK_LEVEL_BAR (self->face_bar[f]),
                                 rs_accel6_progress (self->acc6, f));
      int face = self->acc_status.face;
      int next = -1;
      for (int f = 0; f < RS_FACE_COUNT && next < 0; f++)
        if (rs_accel6_progress (self->acc6, f) < 1)
          next = f;
      if (self->acc_status.complete)
        g_snprintf (buf, sizeof buf, "All six faces measured: press Fit.");
      else if (face >= 0 && !self->acc_status.still)
        g_snprintf (buf, sizeof buf, "On the %s face: hold it still…", rs_face_name (face));
      else if (face >= 0 && rs_accel6_progress (self->acc6, face) >= 1)
        g_snprintf (buf, sizeof buf, "The %s face is done. Next: %s", rs_face_name (face),
                    next >= 0 ? rs_face_instruction (next) : "");
      else if (face >= 0)
        g_snprintf (buf, sizeof buf, "Measuring the %s face…", rs_face_name (face));
      else
        g_snprintf (buf, sizeof buf, "Between faces. %s",
                    next >= 0 ? rs_face_instruction (next) : "");
      gtk_label_set_text (GTK_LABEL (self->instruction_label), buf);
      gtk_widget_set_sensitive (self->fit_button, self->acc_status.complete);
    }
  else
    {
      gtk_level_bar_set_value (GTK_LEVEL_BAR (self->coverage_bar),
                               100 * self->gyro_status.progress);
      g_snprintf (buf, sizeof buf, "%.0f %% of the still readings needed%s",
                  100 * self->gyro_status.progress,
                  self->gyro_status.still ? "" : " — moving: keep it still");
      gtk_label_set_text (GTK_LABEL (self->coverage_label), buf);
      gtk_widget_set_sensitive (self->fit_button, self->gyro_status.complete);
    }
}

static gboolean
on_refresh_tick (gpointer data)
{
  RsCalibPage *self = data;
  if (!self->collecting)
    {
      self->refresh_id = 0;
      return G_SOURCE_REMOVE;
    }
  refresh_collect (self);
  return G_SOURCE_CONTINUE;
}

static void
show_collect (RsCalibPage *self)
{
  static const char *titles[] = { "Turn the rig through every direction",
                                  "Six faces, each held still", "Keep the rig still" };
  gboolean mag = self->step == RS_CALIB_STEP_MAG;
  static const char *gauges[] = { "Coverage", "Faces", "Still readings" };
  gtk_label_set_text (GTK_LABEL (self->collect_title), titles[self->step]);
  gtk_label_set_text (GTK_LABEL (self->coverage_title), gauges[self->step]);
  gtk_label_set_text (GTK_LABEL (self->instruction_label),
                      mag ? "The dots are the readings; the sphere's patches turn green as "
                            "directions are covered. Drag the view to turn it."
                          : "");
  gtk_widget_set_visible (self->cloud_box, mag);
  gtk_widget_set_visible (self->residual_title, mag);
  gtk_widget_set_visible (self->residual_bar, mag);
  gtk_widget_set_visible (self->residual_label, mag);
  gtk_widget_set_visible (self->faces_box, self->step == RS_CALIB_STEP_ACCEL);
  gtk_widget_set_visible (self->coverage_bar, self->step != RS_CALIB_STEP_ACCEL);
  gtk_widget_set_visible (self->coverage_label, self->step != RS_CALIB_STEP_ACCEL);
  gtk_stack_set_visible_child_name (GTK_STACK (self->steps), "collect");
  refresh_collect (self);
}

void
rs_calib_page_start_live (RsCalibPage *self, RsCalibStep step)
{
  self->step = step;
  gtk_drop_down_set_selected (GTK_DROP_DOWN (self->kind_dropdown), step);
  reset_collectors (self);
  self->collecting = TRUE;
  self->live = TRUE;
  self->session = 0;
  show_collect (self);
  if (!self->refresh_id)
    self->refresh_id = g_timeout_add (250, on_refresh_tick, self);
}

void
rs_calib_page_push_live (RsCalibPage *self, const rs_sample *samples, guint n)
{
  if (self->collecting && self->live)
    feed (self, samples, n);
}

gboolean
rs_calib_page_use_session (RsCalibPage *self, RsCalibStep step, gint64 session, GError **error)
{
  g_autofree char *path = rs_store_resolve_path (self->db_path);
  g_autoptr (RsStore) store = rs_store_open (path, RS_STORE_OPEN_READ_ONLY, error);
  if (!store)
    return FALSE;
  g_autoptr (GArray) a
      = rs_store_read_samples_array (store, session, -INFINITY, INFINITY,
                                     RS_KIND (RS_SAMPLE_IMU) | RS_KIND (RS_SAMPLE_MAG), error);
  if (!a)
    return FALSE;
  if (a->len == 0)
    {
      g_set_error (error, G_IO_ERROR, G_IO_ERROR_INVALID_DATA,
                   "Session %" G_GINT64_FORMAT
                   " has no IMU or magnetometer samples to calibrate with",
                   session);
      return FALSE;
    }
  self->step = step;
  gtk_drop_down_set_selected (GTK_DROP_DOWN (self->kind_dropdown), step);
  reset_collectors (self);
  self->live = FALSE;
  self->collecting = TRUE;
  self->session = session;
  feed (self, (const rs_sample *) a->data, a->len);
  show_collect (self);
  rs_calib_page_fit (self);
  return TRUE;
}

/* ---- the result ---------------------------------------------------------------- */

static void
clear_grid (GtkWidget *grid)
{
  GtkWidget *c;
  while ((c = gtk_widget_get_first_child (grid)))
    gtk_grid_remove (GTK_GRID (grid), c);
}

static void
grid_label (GtkWidget *grid, int col, int row, const char *text, const char *css)
{
  GtkWidget *l = gtk_label_new (text);
  gtk_label_set_xalign (GTK_LABEL (l), 0);
  gtk_label_set_wrap (GTK_LABEL (l), TRUE);
  if (css)
    gtk_widget_add_css_class (l, css);
  gtk_grid_attach (GTK_GRID (grid), l, col, row, 1, 1);
}

static void
show_gates (RsCalibPage *self)
{
  clear_grid (self->gates_grid);
  grid_label (self->gates_grid, 0, 0, "Check", "heading");
  grid_label (self->gates_grid, 1, 0, "Measured", "heading");
  grid_label (self->gates_grid, 2, 0, "Needed", "heading");
  grid_label (self->gates_grid, 3, 0, "Result", "heading");
  for (guint i = 0; i < self->n_gates; i++)
    {
      const RsCalibGate *g = &self->gates[i];
      grid_label (self->gates_grid, 0, i + 1, g->name, NULL);
      grid_label (self->gates_grid, 1, i + 1, g->value, NULL);
      grid_label (self->gates_grid, 2, i + 1, g->limit, "dim-label");
      grid_label (self->gates_grid, 3, i + 1, rs_calib_gate_verdict_name (g->verdict),
                  g->verdict == RS_GATE_PASS   ? "rs-gate-pass"
                  : g->verdict == RS_GATE_FAIL ? "rs-gate-fail"
                                               : "dim-label");
    }
}

static void
show_result (RsCalibPage *self)
{
  const rs_calib *c = &self->result;
  gboolean mag = self->step == RS_CALIB_STEP_MAG;
  const char *verdict = c->accepted ? "Accepted: every check passed."
                                    : "Not accepted: see the checks below and what to do.";
  if (strcmp (gtk_label_get_text (GTK_LABEL (self->verdict_label)), verdict) != 0)
    {
      gtk_label_set_text (GTK_LABEL (self->verdict_label), verdict);
      g_object_notify_by_pspec (G_OBJECT (self), props[PROP_VERDICT]);
    }
  gtk_widget_remove_css_class (self->verdict_label, c->accepted ? "rs-gate-fail" : "rs-gate-pass");
  gtk_widget_add_css_class (self->verdict_label, c->accepted ? "rs-gate-pass" : "rs-gate-fail");

  /* before/after: the readings as they came and as calibrated */
  gtk_widget_set_visible (self->plots_box, mag);
  if (mag)
    {
      size_t n = rs_mag_collector_count (self->coll);
      const double (*raw)[3] = rs_mag_collector_samples (self->coll);
      double (*cal)[3] = g_malloc_n (MAX (n, 1), sizeof *cal);
      for (size_t i = 0; i < n; i++)
        rs_calib_apply (c, raw[i], cal[i]);
      for (int p = 0; p < 3; p++)
        {
          rs_projection_plot_set_points (self->plot[p], 0, (guint) n, raw);
          rs_projection_plot_set_points (self->plot[p], 1, self->quality.fitted ? (guint) n : 0,
                                         (const double (*)[3]) cal);
          rs_projection_plot_set_reference (self->plot[p], self->quality.fitted ? c->reference : 0);
        }
      g_free (cal);
    }

  g_autofree char *numbers = rs_calib_describe (c, mag ? &self->quality : NULL);
  gtk_label_set_text (GTK_LABEL (self->numbers_label), numbers);
  show_gates (self);

  GString *why = g_string_new (NULL);
  for (size_t i = 0; i < c->reasons.n; i++)
    g_string_append_printf (why, "• %s\n", c->reasons.text[i]);
  for (size_t i = 0; i < c->notes.n; i++)
    g_string_append_printf (why, "Note: %s\n", c->notes.text[i]);
  if (why->len)
    g_string_truncate (why, why->len - 1);
  gtk_label_set_text (GTK_LABEL (self->reasons_label), why->str);
  g_string_free (why, TRUE);

  static const char *const applies_to[] = {
    "Use it for the live heading",
    "Use it for the live attitude, the compass's tilt compensation and the charts",
    "Use it for the live attitude and the gyroscope chart",
  };
  gtk_widget_set_sensitive (self->apply_button, self->can_apply);
  gtk_widget_set_tooltip_text (self->apply_button,
                               c->accepted
                                   ? applies_to[MIN (c->kind, 2)]
                                   : "Only an accepted calibration can be used for the live views");
  gtk_widget_set_sensitive (self->back_button, self->live);
  gtk_stack_set_visible_child_name (GTK_STACK (self->steps), "result");
}

void
rs_calib_page_fit (RsCalibPage *self)
{
  switch (self->step)
    {
    case RS_CALIB_STEP_MAG:
      rs_mag_collector_calibrate (self->coll, &self->mag_opts, &self->result, &self->quality);
      self->n_gates = rs_calib_mag_gates (&self->quality, &self->mag_opts, self->gates);
      break;
    case RS_CALIB_STEP_ACCEL:
      rs_accel6_fit (self->acc6, &self->result);
      self->n_gates = rs_calib_accel_gates (self->acc6, &self->result, self->gates);
      break;
    case RS_CALIB_STEP_GYRO:
      rs_gyro_bias_fit (self->gyro, &self->result);
      self->n_gates = rs_calib_gyro_gates (self->gyro, &self->result, self->gates);
      break;
    }
  self->have_result = TRUE;
  result_changed (self);
  show_result (self);
}

void
rs_calib_page_set_accel_calibration (RsCalibPage *self, const rs_calib *acc)
{
  self->have_acc_cal = acc != NULL;
  if (acc)
    self->acc_cal = *acc;
  /* the alignment needs a calibrated accelerometer (calib/rs_mag.h) */
  self->mag_opts.align = acc != NULL;
}

void
rs_calib_page_set_earth_field (RsCalibPage *self, const rs_wmm_field *f)
{
  self->mag_opts.earth_field_uT = f ? f->total_uT : NAN;
  self->mag_opts.earth_inclination_deg = f ? f->inclination_deg : NAN;
}

static void
rs_calib_page_restart (RsCalibPage *self)
{
  self->collecting = FALSE;
  reset_collectors (self);
  rs_banner_hide (self->banner);
  gtk_stack_set_visible_child_name (GTK_STACK (self->steps), "explain");
}

char *
rs_calib_page_to_json (RsCalibPage *self)
{
  if (!self->have_result)
    return NULL;
  rs_strbuf b = RS_STRBUF_INIT;
  rs_calib_to_json (&self->result, &b, TRUE);
  char *s = g_strdup (rs_strbuf_str (&b));
  free (b.data);
  return s;
}

static gint64
rs_calib_page_save (RsCalibPage *self, GError **error)
{
  if (!self->have_result)
    {
      g_set_error (error, G_IO_ERROR, G_IO_ERROR_FAILED, "Fit first: there is nothing to save");
      return 0;
    }
  g_autofree char *json = rs_calib_page_to_json (self);
  g_autofree char *path = rs_store_resolve_path (self->db_path);
  g_autoptr (RsStore) store = rs_store_open (path, RS_STORE_OPEN_DEFAULT, error);
  if (!store)
    return 0;
  return rs_store_add_calibration (store, rs_calib_kind_name (self->result.kind), json,
                                   self->session, self->result.accepted, error);
}

/* ---- buttons -------------------------------------------------------------------- */

static void
on_kind_changed (GObject *dd, GParamSpec *ps, RsCalibPage *self)
{
  guint k = gtk_drop_down_get_selected (GTK_DROP_DOWN (dd));
  gtk_label_set_text (GTK_LABEL (self->explain_label), explain_text[MIN (k, 2)]);
}

static void
on_start_live (GtkButton *b, RsCalibPage *self)
{
  rs_calib_page_start_live (self, gtk_drop_down_get_selected (GTK_DROP_DOWN (self->kind_dropdown)));
}

static void
on_start_session (GtkButton *b, RsCalibPage *self)
{
  g_autoptr (GError) err = NULL;
  gint64 id = (gint64) gtk_spin_button_get_value (GTK_SPIN_BUTTON (self->session_spin));
  if (!rs_calib_page_use_session (
          self, gtk_drop_down_get_selected (GTK_DROP_DOWN (self->kind_dropdown)), id, &err))
    rs_banner_show (self->banner, RS_BANNER_ERROR, err->message, NULL, NULL);
}

static void
on_fit (GtkButton *b, RsCalibPage *self)
{
  rs_calib_page_fit (self);
}

static void
on_restart (GtkButton *b, RsCalibPage *self)
{
  if (self->live)
    rs_calib_page_start_live (self, self->step);
  else
    rs_calib_page_restart (self);
}

static void
on_back (GtkButton *b, RsCalibPage *self)
{
  if (self->live)
    show_collect (self);
}

static void
on_again (GtkButton *b, RsCalibPage *self)
{
  rs_calib_page_restart (self);
}

static void
on_save (GtkButton *b, RsCalibPage *self)
{
  g_autoptr (GError) err = NULL;
  gint64 id = rs_calib_page_save (self, &err);
  if (!id)
    {
      rs_banner_show (self->banner, RS_BANNER_ERROR, err->message, NULL, NULL);
      return;
    }
  g_autofree char *msg = g_strdup_printf (
      "Saved as calibration %" G_GINT64_FORMAT "%s", id,
      self->result.accepted ? "" : " (marked not accepted: the live views will not use it)");
  rs_banner_show (self->banner, RS_BANNER_INFO, msg, NULL, NULL);
}

static void
on_export_response (GtkNativeDialog *d, int response, RsCalibPage *self)
{
  if (response == GTK_RESPONSE_ACCEPT)
    {
      g_autoptr (GFile) file = gtk_file_chooser_get_file (GTK_FILE_CHOOSER (d));
      g_autofree char *json = rs_calib_page_to_json (self);
      g_autoptr (GError) err = NULL;
      if (!json
          || !g_file_replace_contents (file, json, strlen (json), NULL, FALSE,
                                       G_FILE_CREATE_REPLACE_DESTINATION, NULL, NULL, &err))
        rs_banner_show (self->banner, RS_BANNER_ERROR, err ? err->message : "Nothing to export",
                        NULL, NULL);
      else
        {
          g_autofree char *p = g_file_get_parse_name (file);
          g_autofree char *msg = g_strdup_printf ("Exported to %s", p);
          rs_banner_show (self->banner, RS_BANNER_INFO, msg, NULL, NULL);
        }
    }
  g_object_unref (d);
}

static void
on_export (GtkButton *b, RsCalibPage *self)
{
  GtkFileChooserNative *fc = gtk_file_chooser_native_new (
      "Export Calibration", GTK_WINDOW (gtk_widget_get_root (GTK_WIDGET (self))),
      GTK_FILE_CHOOSER_ACTION_SAVE, "_Export", "_Cancel");
  g_autofree char *name
      = g_strdup_printf ("%s-calibration.json", rs_calib_kind_name (self->result.kind));
  gtk_file_chooser_set_current_name (GTK_FILE_CHOOSER (fc), name);
  g_signal_connect (fc, "response", G_CALLBACK (on_export_response), self);
  gtk_native_dialog_show (GTK_NATIVE_DIALOG (fc));
}

static void
on_apply (GtkButton *b, RsCalibPage *self)
{
  if (!self->can_apply)
    return;
  g_autoptr (GError) err = NULL;
  gint64 id = rs_calib_page_save (self, &err);
  if (!id)
    rs_banner_show (self->banner, RS_BANNER_WARNING, err->message, NULL, NULL);
  g_signal_emit (self, signals[SIG_APPLY], 0, &self->result, id);
}

/* ---- object --------------------------------------------------------------------- */

static void
rs_calib_page_dispose (GObject *obj)
{
  RsCalibPage *self = RS_CALIB_PAGE (obj);
  g_clear_handle_id (&self->refresh_id, g_source_remove);
  g_clear_pointer (&self->coll, rs_mag_collector_free);
  g_clear_pointer (&self->db_path, g_free);
  gtk_widget_dispose_template (GTK_WIDGET (self), RS_TYPE_CALIB_PAGE);
  G_OBJECT_CLASS (rs_calib_page_parent_class)->dispose (obj);
}

static void
rs_calib_page_finalize (GObject *obj)
{
  RsCalibPage *self = RS_CALIB_PAGE (obj);
  g_free (self->acc6);
  g_free (self->gyro);
  g_clear_pointer (&self->gates_shown, g_variant_unref);
  G_OBJECT_CLASS (rs_calib_page_parent_class)->finalize (obj);
}

static void
rs_calib_page_get_property (GObject *obj, guint id, GValue *value, GParamSpec *pspec)
{
  RsCalibPage *self = RS_CALIB_PAGE (obj);
  switch (id)
    {
    case PROP_STEP:
      g_value_set_string (value, gtk_stack_get_visible_child_name (GTK_STACK (self->steps)));
      break;
    case PROP_VERDICT:
      g_value_set_string (value, gtk_label_get_text (GTK_LABEL (self->verdict_label)));
      break;
    case PROP_N_READINGS:
      g_value_set_uint (value, (guint) rs_mag_collector_count (self->coll));
      break;
    case PROP_RESULT: g_value_set_boxed (value, self->have_result ? &self->result : NULL); break;
    case PROP_GATES: g_value_set_variant (value, self->gates_shown); break;
    case PROP_CAN_APPLY: g_value_set_boolean (value, self->can_apply); break;
    case PROP_FACE_PROGRESS:
      g_value_take_variant (value,
                            g_variant_new_fixed_array (G_VARIANT_TYPE_DOUBLE, self->face_progress,
                                                       RS_FACE_COUNT, sizeof (double)));
      break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (obj, id, pspec);
    }
}

/* the stack says when its page changes: the page's "step" with it */
static void
on_stack_page (GObject *stack, GParamSpec *pspec, RsCalibPage *self)
{
  g_object_notify_by_pspec (G_OBJECT (self), props[PROP_STEP]);
}

static void
rs_calib_page_class_init (RsCalibPageClass *klass)
{
  GObjectClass *oc = G_OBJECT_CLASS (klass);
  GtkWidgetClass *wc = GTK_WIDGET_CLASS (klass);
  oc->dispose = rs_calib_page_dispose;
  oc->finalize = rs_calib_page_finalize;
  oc->get_property = rs_calib_page_get_property;
  const GParamFlags ro = G_PARAM_READABLE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS;
  /* the wizard's page shown: "explain", "collect", "result" */
  props[PROP_STEP] = g_param_spec_string ("step", NULL, NULL, NULL, ro);
  /* the result's headline: accepted or not */
  props[PROP_VERDICT] = g_param_spec_string ("verdict", NULL, NULL, NULL, ro);
  /* magnetometer readings collected so far */
  props[PROP_N_READINGS] = g_param_spec_uint ("n-readings", NULL, NULL, 0, G_MAXUINT, 0, ro);
  /* the last fit, NULL before one (and once restarted); notified with each fit */
  props[PROP_RESULT] = g_param_spec_boxed ("result", NULL, NULL, RS_TYPE_CALIB, ro);
  /* the table of quality checks, a row (check, measured, needed, result:
   * "pass", "fail" or "not checked") a gate; empty without a result */
  props[PROP_GATES]
      = g_param_spec_variant ("gates", NULL, NULL, G_VARIANT_TYPE ("a(ssss)"), no_gates (), ro);
  /* the result is accepted: Use it for the live views */
  props[PROP_CAN_APPLY] = g_param_spec_boolean ("can-apply", NULL, NULL, FALSE, ro);
  /* how far the accelerometer step got on each face (0..1, rs_face order) */
  static const double none[RS_FACE_COUNT] = { 0 };
  props[PROP_FACE_PROGRESS] = g_param_spec_variant (
      "face-progress", NULL, NULL, G_VARIANT_TYPE ("ad"),
      g_variant_new_fixed_array (G_VARIANT_TYPE_DOUBLE, none, RS_FACE_COUNT, sizeof (double)), ro);
  g_object_class_install_properties (oc, N_PROPS, props);
  g_type_ensure (RS_TYPE_BANNER);
  gtk_widget_class_set_layout_manager_type (wc, GTK_TYPE_BIN_LAYOUT);
  gtk_widget_class_set_template_from_resource (wc,
                                               "/io/github/rigscope/Rigscope/ui/rs-calib-page.ui");
#define CHILD(n) gtk_widget_class_bind_template_child (wc, RsCalibPage, n)
  CHILD (root);
  CHILD (steps);
  CHILD (kind_dropdown);
  CHILD (explain_label);
  CHILD (start_live_button);
  CHILD (session_spin);
  CHILD (start_session_button);
  CHILD (cloud_box);
  CHILD (collect_title);
  CHILD (coverage_title);
  CHILD (instruction_label);
  CHILD (coverage_bar);
  CHILD (coverage_label);
  CHILD (residual_title);
  CHILD (residual_bar);
  CHILD (residual_label);
  CHILD (faces_box);
  CHILD (count_label);
  CHILD (restart_button);
  CHILD (fit_button);
  CHILD (verdict_label);
  CHILD (plots_box);
  CHILD (numbers_label);
  CHILD (gates_grid);
  CHILD (reasons_label);
  CHILD (back_button);
  CHILD (again_button);
  CHILD (export_button);
  CHILD (save_button);
  CHILD (apply_button);
  CHILD (banner);
#undef CHILD
  signals[SIG_APPLY] = g_signal_new ("apply", G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST, 0, NULL,
                                     NULL, NULL, G_TYPE_NONE, 2, G_TYPE_POINTER, G_TYPE_INT64);
}

static void
rs_calib_page_init (RsCalibPage *self)
{
  self->acc6 = g_new0 (rs_accel6, 1);
  self->gyro = g_new0 (rs_gyro_bias, 1);
  self->gates_shown = g_variant_ref_sink (no_gates ());
  gtk_widget_init_template (GTK_WIDGET (self));
  g_signal_connect_object (self->steps, "notify::visible-child-name", G_CALLBACK (on_stack_page),
                           self, G_CONNECT_DEFAULT);
  rs_mag_options_default (&self->mag_opts);
  self->mag_opts.unit = "uT"; /* the core's field is in µT: the field gate applies */
  self->coll = rs_mag_collector_new (NULL);
  self->cloud = RS_POINT_CLOUD (rs_point_cloud_new ());
  gtk_widget_set_vexpand (GTK_WIDGET (self->cloud), TRUE);
  gtk_box_append (GTK_BOX (self->cloud_box), GTK_WIDGET (self->cloud));
  for (int p = 0; p < 3; p++)
    {
      self->plot[p] = RS_PROJECTION_PLOT (rs_projection_plot_new ((RsPlane) p));
      gtk_box_append (GTK_BOX (self->plots_box), GTK_WIDGET (self->plot[p]));
    }
  for (int f = 0; f < RS_FACE_COUNT; f++)
    {
      GtkWidget *row = gtk_box_new (GTK_ORIENTATION_HORIZONTAL, 8);
      GtkWidget *l = gtk_label_new (rs_face_name (f));
      gtk_label_set_width_chars (GTK_LABEL (l), 16);
      gtk_label_set_xalign (GTK_LABEL (l), 0);
      self->face_bar[f] = gtk_level_bar_new_for_interval (0, 1);
      gtk_widget_set_hexpand (self->face_bar[f], TRUE);
      gtk_widget_set_valign (self->face_bar[f], GTK_ALIGN_CENTER);
      gtk_box_append (GTK_BOX (row), l);
      gtk_box_append (GTK_BOX (row), self->face_bar[f]);
      gtk_box_append (GTK_BOX (self->faces_box), row);
    }
  gtk_level_bar_add_offset_value (GTK_LEVEL_BAR (self->coverage_bar), GTK_LEVEL_BAR_OFFSET_LOW, 40);
  gtk_level_bar_add_offset_value (GTK_LEVEL_BAR (self->coverage_bar), GTK_LEVEL_BAR_OFFSET_HIGH,
                                  70);
  g_signal_connect (self->kind_dropdown, "notify::selected", G_CALLBACK (on_kind_changed), self);
  on_kind_changed (G_OBJECT (self->kind_dropdown), NULL, self);
  g_signal_connect (self->start_live_button, "clicked", G_CALLBACK (on_start_live), self);
  g_signal_connect (self->start_session_button, "clicked", G_CALLBACK (on_start_session), self);
  g_signal_connect (self->fit_button, "clicked", G_CALLBACK (on_fit), self);
  g_signal_connect (self->restart_button, "clicked", G_CALLBACK (on_restart), self);
  g_signal_connect (self->back_button, "clicked", G_CALLBACK (on_back), self);
  g_signal_connect (self->again_button, "clicked", G_CALLBACK (on_again), self);
  g_signal_connect (self->save_button, "clicked", G_CALLBACK (on_save), self);
  g_signal_connect (self->export_button, "clicked", G_CALLBACK (on_export), self);
  g_signal_connect (self->apply_button, "clicked", G_CALLBACK (on_apply), self);
  reset_collectors (self);
}

void
rs_calib_page_set_library (RsCalibPage *self, const char *db_path)
{
  g_free (self->db_path);
  self->db_path = g_strdup (db_path);
}
