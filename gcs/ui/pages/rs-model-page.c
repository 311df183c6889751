/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-model-page.h"

#include <math.h>
#include <string.h>

#include "rs-banner.h"
#include "rs-model-charts.h"
#include "rs-session-input.h"
#include "rs-store.h"
#include "rs_model_run.h"

/* What a run works on, shared by the page and its worker thread (atomic
 * reference-counted boxes: a run keeps what it started with). */
typedef struct {
  rs_model_input in;
  double truth_shift; /* s: the session's t = 0 on the truth's clock */
} InputBox;

static void
input_box_clear (gpointer p)
{
  rs_model_input_free (&((InputBox *) p)->in);
}

static void
truth_box_clear (gpointer p)
{
  rs_model_truth_free (p);
}

/* One run in the worker thread: the session read when the page has not
 * read it yet, the estimator, the charts' series. */
typedef struct {
  char *db_path; /* what to read, when input is NULL */
  gint64 session;
  RsEstCalibs calibs;
  InputBox *input;       /* references (read: the worker's) */
  gboolean read;         /* the worker read input */
  rs_model_truth *truth; /* may be NULL */
  char *truth_path;      /* a truth to read first (truth NULL), or NULL */
  GError *truth_error;   /* why it could not be (the run goes on without) */
  rs_est_kind kind;
  rs_model_result res;
  RsModelCharts charts;
  gboolean ok;
  GError *error;
  /* the progress bar: the fraction done in per mille, written by the
   * worker (atomic), read by a timer; [p0, p1) the current step's share */
  gint *permille;
  double p0, p1;
  GCancellable *cancel;
} RunJob;

struct _RsModelPage {
  GtkWidget parent_instance;
  GtkWidget *box, *session_spin, *estimator, *truth_label, *status, *table, *charts;
  GtkWidget *progress, *cancel;
  RsBanner *banner;
  RsStripChart *chart[3];
  RsTimeAxis *axis;

  char *db_path;
  gint64 session;        /* the session chosen, 0 for none */
  RsEstCalibs calibs;    /* the library's, applied to it */
  InputBox *input;       /* the session read, or NULL (read by the next run) */
  char *truth_path;      /* the truth file chosen, or NULL */
  rs_model_truth *truth; /* it read, or NULL (read by the next run) */
  gboolean have_mag;     /* a magnetometer calibration applied */
  gboolean ran, ran_truth;
  rs_residual_summary vs_meas, vs_truth;
  /* the run in progress */
  GCancellable *run_cancel;
  gint run_permille;
  guint progress_timer;
  gboolean running, rerun;
  double progress_shown; /* the bar's fraction while running, else 0 */
  gboolean disposed;     /* a run finishing after the page went */
};

enum {
  PROP_0,
  PROP_RUNNING,
  PROP_PROGRESS,
  PROP_ESTIMATOR,
  PROP_SUMMARY,
  PROP_TRUTH_SUMMARY,
  N_PROPS
};
static GParamSpec *props[N_PROPS];

G_DEFINE_FINAL_TYPE (RsModelPage, rs_model_page, GTK_TYPE_WIDGET)

G_DEFINE_ENUM_TYPE (RsEstKind, rs_est_kind, G_DEFINE_ENUM_VALUE (RS_EST_STRAPDOWN, "strapdown"),
                    G_DEFINE_ENUM_VALUE (RS_EST_ACCMAG, "accmag"),
                    G_DEFINE_ENUM_VALUE (RS_EST_MAHONY, "mahony"),
                    G_DEFINE_ENUM_VALUE (RS_EST_MADGWICK, "madgwick"),
                    G_DEFINE_ENUM_VALUE (RS_EST_ROBUST, "robust"),
                    G_DEFINE_ENUM_VALUE (RS_EST_OFFLINE, "offline"))

static RsResidualSummary *
summary_copy (const RsResidualSummary *s)
{
  return g_memdup2 (s, sizeof *s);
}

G_DEFINE_BOXED_TYPE (RsResidualSummary, rs_residual_summary, summary_copy, g_free)

static rs_est_kind
estimator (RsModelPage *self)
{
  guint k = gtk_drop_down_get_selected (GTK_DROP_DOWN (self->estimator));
  return k < RS_EST_COUNT ? (rs_est_kind) k : RS_EST_ROBUST;
}

/* The residuals of the last run, or none (the table shows dashes). */
static void
set_ran (RsModelPage *self, gboolean ran, gboolean ran_truth)
{
  gboolean was = self->ran, was_truth = self->ran_truth;
  self->ran = ran;
  self->ran_truth = ran_truth;
  /* each run has its own residuals: notified when there were or are any */
  if (was || ran)
    g_object_notify_by_pspec (G_OBJECT (self), props[PROP_SUMMARY]);
  if (was_truth || ran_truth)
    g_object_notify_by_pspec (G_OBJECT (self), props[PROP_TRUTH_SUMMARY]);
}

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
  static const char *const heads[]
      = { "", "RMS vs measured", "max", "drift", "RMS vs truth", "max", "drift" };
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

static void start_run (RsModelPage *self);

static void
job_progress (RunJob *job, double fraction)
{
  g_atomic_int_set (job->permille, (gint) (1000 * (job->p0 + fraction * (job->p1 - job->p0))));
}

static bool
run_progress (void *user, double fraction)
{
  RunJob *job = user;
  job_progress (job, fraction);
  return !g_cancellable_is_cancelled (job->cancel);
}

static gboolean
read_progress (double fraction, gpointer user)
{
  return run_progress (user, fraction);
}

static void
charts_progress (double fraction, gpointer user)
{
  job_progress (user, fraction);
}

static void
run_job_free (gpointer p)
{
  RunJob *job = p;
  rs_model_result_free (&job->res);
  rs_model_charts_clear (&job->charts);
  if (job->input)
    g_atomic_rc_box_release_full (job->input, input_box_clear);
  if (job->truth)
    g_atomic_rc_box_release_full (job->truth, truth_box_clear);
  g_clear_error (&job->error);
  g_clear_error (&job->truth_error);
  g_clear_object (&job->cancel);
  g_free (job->db_path);
  g_free (job->truth_path);
  g_free (job);
}

/* The session, as rigscope-cli model reads it (the core's session input
 * with the library's accepted calibrations). */
static gboolean
read_session (RunJob *job)
{
  g_autoptr (RsStore) store = rs_store_open (job->db_path, RS_STORE_OPEN_READ_ONLY, &job->error);
  if (!store)
    return FALSE;
  InputBox *box = g_atomic_rc_box_new0 (InputBox);
  if (!rs_session_est_input_progress (store, job->session, &job->calibs, &box->in,
                                      &box->truth_shift, read_progress, job, &job->error))
    {
      g_atomic_rc_box_release_full (box, input_box_clear);
      return FALSE;
    }
  if (isnan (box->truth_shift))
    box->truth_shift = 0;
  job->input = box;
  job->read = TRUE;
  return TRUE;
}

/* The truth file, as rigscope-cli model --truth reads it (gcs/model's
 * reader). In the worker: a day's truth is hundreds of megabytes. */
static void
read_truth (RunJob *job)
{
  g_autofree char *text = NULL;
  gsize len;
  if (!g_file_get_contents (job->truth_path, &text, &len, &job->truth_error))
    return;
  rs_model_truth *tr = g_atomic_rc_box_new0 (rs_model_truth);
  rs_error err;
  if (!rs_model_truth_parse (text, len, false, tr, &err))
    {
      g_atomic_rc_box_release_full (tr, truth_box_clear);
      g_set_error (&job->truth_error, G_IO_ERROR, G_IO_ERROR_INVALID_DATA,
                   "%s: %s (a truth file comes from rig-sim --truth F.csv)", job->truth_path,
                   err.message);
      return;
    }
  job->truth = tr;
}

/* The worker: gcs/model's run path, exactly as rigscope-cli model runs it,
 * then the charts' series (a day's run charted on the main thread froze
 * the window). The shares of the progress bar are about the steps' times
 * for a day. */
static void
run_in_thread (GTask *task, gpointer source, gpointer task_data, GCancellable *cancel)
{
  RunJob *job = task_data;
  if (job->truth_path)
    read_truth (job);
  if (g_cancellable_is_cancelled (job->cancel))
    {
      job->res.cancelled = TRUE;
      g_task_return_boolean (task, FALSE);
      return;
    }
  double read_end = job->input ? 0 : 0.45, run_end = job->input ? 0.7 : 0.85;
  job->p0 = 0;
  job->p1 = read_end;
  if (!job->input && !read_session (job))
    {
      g_task_return_boolean (task, FALSE);
      return;
    }
  rs_model_run_opts o;
  rs_model_run_opts_default (&o);
  o.truth_shift = job->input->truth_shift;
  o.progress = run_progress;
  o.progress_user = job;
  job->p0 = read_end;
  job->p1 = run_end;
  job->ok = rs_model_run (&job->input->in, job->truth, job->kind, &o, TRUE, &job->res);
  if (job->ok)
    {
      job->p0 = run_end;
      job->p1 = 1;
      job->ok = rs_model_charts_build (
          &job->charts, &job->input->in, (const double (*)[4]) job->res.q, job->truth,
          job->input->truth_shift, RS_MODEL_CHART_POINTS, job->cancel, charts_progress, job);
      job->res.cancelled = !job->ok;
    }
  /* the estimates are in the charts now */
  g_clear_pointer (&job->res.q, free);
  g_task_return_boolean (task, job->ok);
}

static void
set_progress (RsModelPage *self, double fraction)
{
  gtk_progress_bar_set_fraction (GTK_PROGRESS_BAR (self->progress), fraction);
  if (self->progress_shown == fraction)
    return;
  self->progress_shown = fraction;
  g_object_notify_by_pspec (G_OBJECT (self), props[PROP_PROGRESS]);
}

static void
set_running (RsModelPage *self, gboolean running)
{
  if (self->running == running)
    return;
  self->running = running;
  if (!running)
    set_progress (self, 0);
  gtk_widget_set_visible (self->progress, running);
  gtk_widget_set_visible (self->cancel, running);
  g_object_notify_by_pspec (G_OBJECT (self), props[PROP_RUNNING]);
}

static gboolean
progress_tick (gpointer user_data)
{
  RsModelPage *self = user_data;
  set_progress (self, g_atomic_int_get (&self->run_permille) / 1000.0);
  return G_SOURCE_CONTINUE;
}

/* Back on the main thread: the charts' series in place (built in the
 * worker), the residuals shown. */
static void
run_done (GObject *source, GAsyncResult *result, gpointer user_data)
{
  RsModelPage *self = RS_MODEL_PAGE (source);
  RunJob *job = g_task_get_task_data (G_TASK (result));
  if (self->disposed)
    return;
  g_clear_handle_id (&self->progress_timer, g_source_remove);
  g_clear_object (&self->run_cancel);
  set_running (self, FALSE);
  if (job->read && job->session == self->session && !self->input)
    self->input = g_atomic_rc_box_acquire (job->input); /* read once per session */
  if (job->truth_path && !g_strcmp0 (job->truth_path, self->truth_path))
    {
      if (job->truth && !self->truth)
        self->truth = g_atomic_rc_box_acquire (job->truth); /* read once */
      else if (job->truth_error)
        {
          /* the run went on without it */
          rs_banner_show (self->banner, RS_BANNER_ERROR, job->truth_error->message, NULL, NULL);
          g_clear_pointer (&self->truth_path, g_free);
          gtk_label_set_text (GTK_LABEL (self->truth_label), "no truth");
        }
    }
  if (self->rerun)
    {
      self->rerun = FALSE;
      start_run (self);
      return;
    }
  if (!job->ok)
    {
      gboolean stopped
          = job->res.cancelled || g_error_matches (job->error, G_IO_ERROR, G_IO_ERROR_CANCELLED);
      if (job->error && !stopped)
        rs_banner_show (self->banner, RS_BANNER_ERROR, job->error->message, NULL, NULL);
      gtk_label_set_text (GTK_LABEL (self->status), stopped ? "Stopped: press Run to start again"
                                                    : job->error
                                                        ? "The session could not be read"
                                                        : "Out of memory running the session");
      show_table (self);
      return;
    }
  for (int a = 0; a < 3; a++)
    for (int s = 0; s < RS_MODEL_N_SER; s++)
      rs_strip_chart_take_series_data (self->chart[a], s, g_steal_pointer (&job->charts.s[a][s]));
  double t_end = job->charts.t_end;
  const rs_model_truth *tr = job->truth;
  self->vs_meas = job->res.vs_measured;
  self->vs_truth = job->res.vs_truth;
  set_ran (self, job->res.vs_measured.n_total > 0,
           job->res.has_truth && job->res.vs_truth.n_total > 0);
  rs_time_axis_set_view (self->axis, t_end, MAX (t_end, 1));
  show_table (self);
  g_autofree char *msg = g_strdup_printf (
      "Session %" G_GINT64_FORMAT ", %s estimator%s%s", self->session, rs_est_name (job->kind),
      self->have_mag ? ""
                     : " — no accepted magnetometer calibration in the library: yaw is "
                       "the gyro's alone and not compared with a measured heading",
      tr && !self->ran_truth ? " — the truth does not overlap this session" : "");
  gtk_label_set_text (GTK_LABEL (self->status), msg);
}

/* Run the chosen estimator over the session in a worker thread (a day's
 * recording takes seconds), the window live meanwhile. */
static void
start_run (RsModelPage *self)
{
  if (self->running)
    {
      /* the settings changed under a run: stop it and start again */
      self->rerun = TRUE;
      g_cancellable_cancel (self->run_cancel);
      return;
    }
  for (int i = 0; i < 3; i++)
    rs_strip_chart_clear (self->chart[i]);
  set_ran (self, FALSE, FALSE);
  if (!self->session)
    {
      show_table (self);
      return;
    }
  RunJob *job = g_new0 (RunJob, 1);
  if (self->input)
    job->input = g_atomic_rc_box_acquire (self->input);
  else
    {
      job->db_path = rs_store_resolve_path (self->db_path);
      job->session = self->session;
      job->calibs = self->calibs;
    }
  job->truth = self->truth ? g_atomic_rc_box_acquire (self->truth) : NULL;
  if (!self->truth && self->truth_path)
    job->truth_path = g_strdup (self->truth_path);
  job->kind = estimator (self);
  job->permille = &self->run_permille;
  g_atomic_int_set (&self->run_permille, 0);
  self->run_cancel = g_cancellable_new ();
  job->cancel = g_object_ref (self->run_cancel);
  GTask *task = g_task_new (self, NULL, run_done, NULL);
  g_task_set_task_data (task, job, run_job_free);
  set_running (self, TRUE);
  set_progress (self, 0);
  gtk_label_set_text (GTK_LABEL (self->status), job->input ? "Running…" : "Reading the session…");
  self->progress_timer = g_timeout_add (100, progress_tick, self);
  g_task_run_in_thread (task, run_in_thread);
  g_object_unref (task);
}

void
rs_model_page_cancel (RsModelPage *self)
{
  g_return_if_fail (RS_IS_MODEL_PAGE (self));
  self->rerun = FALSE;
  if (self->run_cancel)
    g_cancellable_cancel (self->run_cancel);
}

gboolean
rs_model_page_load_session (RsModelPage *self, gint64 session, GError **error)
{
  g_autofree char *path = rs_store_resolve_path (self->db_path);
  g_autoptr (RsStore) store = rs_store_open (path, RS_STORE_OPEN_READ_ONLY, error);
  if (!store)
    return FALSE;
  /* here what tells at once (no such session, an unreadable calibration);
   * the samples are read in the worker thread (a day's take seconds) */
  g_autoptr (RsSessionInfo) info = rs_store_get_session (store, session, error);
  if (!info)
    return FALSE;
  RsEstCalibs calibs;
  if (!rs_est_calibs_from_store (store, &calibs, error))
    return FALSE;
  if (self->input)
    g_atomic_rc_box_release_full (self->input, input_box_clear);
  self->input = NULL;
  self->calibs = calibs;
  self->have_mag = calibs.have[RS_CALIB_MAG];
  self->session = session;
  gtk_spin_button_set_value (GTK_SPIN_BUTTON (self->session_spin), (double) session);
  rs_banner_hide (self->banner);
  start_run (self);
  return TRUE;
}

/* The truth is read by the run (in the worker thread); what tells at
 * once, a file that is not there, is said here. */
gboolean
rs_model_page_load_truth (RsModelPage *self, const char *csv_path, GError **error)
{
  g_return_val_if_fail (RS_IS_MODEL_PAGE (self), FALSE);
  if (csv_path && !g_file_test (csv_path, G_FILE_TEST_IS_REGULAR))
    {
      g_set_error (error, G_IO_ERROR, G_IO_ERROR_NOT_FOUND,
                   "%s is not a file: choose the truth file rig-sim --truth F.csv wrote", csv_path);
      return FALSE;
    }
  g_autofree char *base = csv_path ? g_path_get_basename (csv_path) : NULL;
  gtk_label_set_text (GTK_LABEL (self->truth_label), base ? base : "no truth");
  g_free (self->truth_path);
  self->truth_path = g_strdup (csv_path);
  if (self->truth)
    g_atomic_rc_box_release_full (self->truth, truth_box_clear);
  self->truth = NULL;
  start_run (self);
  return TRUE;
}

void
rs_model_page_set_estimator (RsModelPage *self, rs_est_kind kind)
{
  g_return_if_fail (RS_IS_MODEL_PAGE (self));
  g_return_if_fail ((unsigned) kind < RS_EST_COUNT);
  gtk_drop_down_set_selected (GTK_DROP_DOWN (self->estimator), kind);
}

RsStripChart *
rs_model_page_get_chart (RsModelPage *self, guint axis)
{
  g_return_val_if_fail (axis < 3, NULL);
  return self->chart[axis];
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
  g_object_notify_by_pspec (G_OBJECT (self), props[PROP_ESTIMATOR]);
  start_run (self);
}

static void
on_cancel (GtkButton *b, RsModelPage *self)
{
  rs_model_page_cancel (self);
}

static void
on_load (GtkButton *b, RsModelPage *self)
{
  g_autoptr (GError) err = NULL;
  if (!rs_model_page_load_session (
          self, (gint64) gtk_spin_button_get_value (GTK_SPIN_BUTTON (self->session_spin)), &err))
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
  GtkFileChooserNative *fc
      = gtk_file_chooser_native_new ("Truth of the Emulated Session (rig-sim --truth)",
                                     GTK_WINDOW (gtk_widget_get_root (GTK_WIDGET (self))),
                                     GTK_FILE_CHOOSER_ACTION_OPEN, "_Open", "_Cancel");
  g_signal_connect (fc, "response", G_CALLBACK (on_truth_response), self);
  gtk_native_dialog_show (GTK_NATIVE_DIALOG (fc));
}

/* ---- object -------------------------------------------------------------------- */

static void
rs_model_page_dispose (GObject *obj)
{
  RsModelPage *self = RS_MODEL_PAGE (obj);
  gtk_widget_dispose_template (GTK_WIDGET (self), RS_TYPE_MODEL_PAGE);
  self->box = NULL;
  self->disposed = TRUE;
  if (self->run_cancel)
    g_cancellable_cancel (self->run_cancel);
  g_clear_object (&self->run_cancel);
  g_clear_handle_id (&self->progress_timer, g_source_remove);
  if (self->input)
    g_atomic_rc_box_release_full (self->input, input_box_clear);
  if (self->truth)
    g_atomic_rc_box_release_full (self->truth, truth_box_clear);
  self->input = NULL;
  self->truth = NULL;
  g_clear_pointer (&self->truth_path, g_free);
  g_clear_pointer (&self->db_path, g_free);
  g_clear_object (&self->axis);
  G_OBJECT_CLASS (rs_model_page_parent_class)->dispose (obj);
}

static void
rs_model_page_get_property (GObject *obj, guint id, GValue *v, GParamSpec *ps)
{
  RsModelPage *self = RS_MODEL_PAGE (obj);
  switch (id)
    {
    case PROP_RUNNING: g_value_set_boolean (v, self->running); break;
    case PROP_PROGRESS: g_value_set_double (v, self->progress_shown); break;
    case PROP_ESTIMATOR: g_value_set_enum (v, estimator (self)); break;
    case PROP_SUMMARY: g_value_set_boxed (v, self->ran ? &self->vs_meas : NULL); break;
    case PROP_TRUTH_SUMMARY: g_value_set_boxed (v, self->ran_truth ? &self->vs_truth : NULL); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (obj, id, ps);
    }
}

static void
rs_model_page_set_property (GObject *obj, guint id, const GValue *v, GParamSpec *ps)
{
  RsModelPage *self = RS_MODEL_PAGE (obj);
  switch (id)
    {
    case PROP_ESTIMATOR: rs_model_page_set_estimator (self, g_value_get_enum (v)); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (obj, id, ps);
    }
}

static void
rs_model_page_class_init (RsModelPageClass *klass)
{
  G_OBJECT_CLASS (klass)->dispose = rs_model_page_dispose;
  G_OBJECT_CLASS (klass)->get_property = rs_model_page_get_property;
  G_OBJECT_CLASS (klass)->set_property = rs_model_page_set_property;
  const GParamFlags ro = G_PARAM_READABLE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS;
  /* a run in the worker thread is in progress */
  props[PROP_RUNNING] = g_param_spec_boolean ("running", NULL, NULL, FALSE, ro);
  /* the progress bar's fraction of the run (reading, estimating,
   * charting), 0 when not running */
  props[PROP_PROGRESS] = g_param_spec_double ("progress", NULL, NULL, 0, 1, 0, ro);
  /* the estimator chosen (choosing another runs it) */
  props[PROP_ESTIMATOR]
      = g_param_spec_enum ("estimator", NULL, NULL, RS_TYPE_EST_KIND, RS_EST_ROBUST,
                           G_PARAM_READWRITE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  /* the last run's residuals against the measured attitude and against
   * the truth; NULL when there are none (no run, no truth) */
  props[PROP_SUMMARY] = g_param_spec_boxed ("summary", NULL, NULL, RS_TYPE_RESIDUAL_SUMMARY, ro);
  props[PROP_TRUTH_SUMMARY]
      = g_param_spec_boxed ("truth-summary", NULL, NULL, RS_TYPE_RESIDUAL_SUMMARY, ro);
  g_object_class_install_properties (G_OBJECT_CLASS (klass), N_PROPS, props);
  GtkWidgetClass *wc = GTK_WIDGET_CLASS (klass);
  gtk_widget_class_set_layout_manager_type (wc, GTK_TYPE_BIN_LAYOUT);
  gtk_widget_class_set_css_name (wc, "rs-model-page");
  g_type_ensure (RS_TYPE_BANNER);
  gtk_widget_class_set_template_from_resource (wc,
                                               "/io/github/rigscope/Rigscope/ui/rs-model-page.ui");
#define CHILD(n) gtk_widget_class_bind_template_child (wc, RsModelPage, n)
  CHILD (box);
  CHILD (banner);
  CHILD (session_spin);
  CHILD (estimator);
  CHILD (truth_label);
  CHILD (progress);
  CHILD (cancel);
  CHILD (status);
  CHILD (charts);
  CHILD (table);
#undef CHILD
  gtk_widget_class_bind_template_callback (wc, on_load);
  gtk_widget_class_bind_template_callback (wc, on_truth);
  gtk_widget_class_bind_template_callback (wc, on_cancel);
}

static void
rs_model_page_init (RsModelPage *self)
{
  gtk_widget_init_template (GTK_WIDGET (self));
  const char *names[RS_EST_COUNT + 1];
  for (int k = 0; k < RS_EST_COUNT; k++)
    names[k] = rs_est_name (k);
  names[RS_EST_COUNT] = NULL;
  g_autoptr (GtkStringList) estimators = gtk_string_list_new (names);
  gtk_drop_down_set_model (GTK_DROP_DOWN (self->estimator), G_LIST_MODEL (estimators));
  gtk_drop_down_set_selected (GTK_DROP_DOWN (self->estimator), RS_EST_ROBUST);
  g_signal_connect (self->estimator, "notify::selected", G_CALLBACK (on_estimator), self);

  self->axis = rs_time_axis_new (60);
  rs_time_axis_set_follow (self->axis, FALSE);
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
      gtk_box_append (GTK_BOX (self->charts), GTK_WIDGET (self->chart[i]));
    }
  show_table (self);
}
