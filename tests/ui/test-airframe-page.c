/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The Airframe page on generated motor-test data (tests/airframe's
 * af-testdata: the seed lesson's propulsor): every fit the log supports is
 * drawn, its points and its curve both on screen, with the parameters the
 * library computes from the same file; a log that cannot be fitted shows
 * the library's reason; a parts file and the fits make an airframe file
 * the model reads back with the fitted values.
 */
#include <math.h>

#include "rs-airframe-page.h"
#include "rs_af_io.h"
#include "rs_airframe.h"
#include "ui-test-util.h"

static char *tmpdir, *log_csv, *parts_json;

/* af-testdata's output (args...) saved as tmpdir/name. */
static char *
testdata (const char *name, const char *what, const char *arg)
{
  const char *exe = g_getenv ("RS_AF_TESTDATA");
  g_autoptr (GError) err = NULL;
  g_autoptr (GSubprocess) p
      = g_subprocess_new (G_SUBPROCESS_FLAGS_STDOUT_PIPE, &err, exe, what, arg, NULL);
  g_assert_no_error (err);
  g_autofree char *out = NULL;
  g_assert_true (g_subprocess_communicate_utf8 (p, NULL, NULL, &out, NULL, &err));
  g_assert_no_error (err);
  g_assert_true (g_subprocess_get_successful (p));
  char *path = g_build_filename (tmpdir, name, NULL);
  g_assert_true (g_file_set_contents (path, out, -1, NULL));
  return path;
}

/* The library's own fits of the same file, with the page's defaults. */
static size_t
library_fits (const char *path, rs_af_fit_run *runs)
{
  g_autofree char *text = NULL;
  gsize len;
  g_assert_true (g_file_get_contents (path, &text, &len, NULL));
  rs_af_csv_options copt;
  rs_af_csv_options_init (&copt);
  rs_af_motor_data d;
  rs_error err;
  g_assert_cmpint (rs_af_motor_csv_parse (text, len, &copt, &d, &err), ==, RS_AF_OK);
  rs_af_motor_options opt;
  rs_af_motor_options_init (&opt);
  size_t n = rs_af_motor_fit_many (&d.log, NULL, 0, &opt, runs);
  rs_af_motor_data_free (&d);
  return n;
}

static guint
plot_pixels (RsFitPlot *plot, GdkTexture *tex, gboolean curve)
{
  graphene_rect_t r;
  GdkRGBA pc, cc;
  rs_fit_plot_get_area (plot, &r);
  rs_fit_plot_get_colours (plot, &pc, &cc);
  return ui_test_count_colour (tex, &r, curve ? &cc : &pc, 40);
}

static void
test_fits_drawn (void)
{
  RsAirframePage *page = RS_AIRFRAME_PAGE (rs_airframe_page_new ());
  GtkWindow *win = ui_test_window (GTK_WIDGET (page), 1280, 900);
  g_autoptr (GError) err = NULL;
  g_assert_true (rs_airframe_page_load_log (page, log_csv, &err));
  g_assert_no_error (err); /* fitted and shown before it returns; the screenshot draws a frame */
  g_autoptr (GdkTexture) whole = ui_test_screenshot (GTK_WIDGET (page), "airframe-page");

  rs_af_fit_run lib[RS_AF_FIT_KINDS];
  size_t n = library_fits (log_csv, lib);
  g_assert_cmpuint (n, ==, rs_airframe_page_get_n_runs (page));
  guint drawn = 0;
  for (size_t k = 0; k < n; k++)
    {
      const rs_af_fit_run *r = &lib[k];
      RsFitCard *card = rs_airframe_page_get_card (page, r->kind);
      if (r->skipped)
        {
          g_assert_null (card);
          continue;
        }
      g_assert_nonnull (card);
      /* the lesson's log has all four: speed, thrust, torque, the steps */
      g_assert_cmpint (r->status, ==, RS_AF_OK);
      const rs_af_fit *f = &r->fit;
      const char *const *values = ui_test_get_boxed (card, "values");
      g_assert_cmpuint (g_strv_length ((char **) values), ==, f->nparams);
      for (guint i = 0; i < f->nparams; i++)
        {
          const char *shown = values[i];
          double v = g_ascii_strtod (shown, NULL);
          g_test_message ("%s %s: shown %s, library %.9g", rs_af_fit_kind_name (r->kind),
                          f->name[i], shown, f->value[i]);
          g_assert_cmpfloat (fabs (v - f->value[i]), <=, 1e-5 * fabs (f->value[i]) + 1e-12);
        }
      g_assert_nonnull (strstr (ui_test_get_string (card, "goodness"), "R²"));
      RsFitPlot *plot = rs_fit_card_get_plot (card);
      g_autofree char *name = g_strdup_printf ("airframe-fit-%s", rs_af_fit_kind_name (r->kind));
      g_autoptr (GdkTexture) tex = ui_test_screenshot (GTK_WIDGET (plot), name);
      graphene_rect_t area;
      rs_fit_plot_get_area (plot, &area);
      guint points = plot_pixels (plot, tex, FALSE), curve = plot_pixels (plot, tex, TRUE);
      g_test_message ("%s: %u point pixels, %u curve pixels", rs_af_fit_kind_name (r->kind), points,
                      curve);
      /* both there: the points under the curve and beside it, and a curve
       * across the plot */
      g_assert_cmpuint (points, >, 60);
      g_assert_cmpuint (curve, >, area.size.width / 2);
      drawn++;
    }
  g_assert_cmpuint (drawn, ==, 4);
  /* the step fit shows any of its steps */
  const rs_af_fit_run *steps = NULL;
  for (guint i = 0; i < rs_airframe_page_get_n_runs (page); i++)
    if (rs_airframe_page_get_run (page, i)->kind == RS_AF_FIT_STEP)
      steps = rs_airframe_page_get_run (page, i);
  g_assert_nonnull (steps);
  g_assert_cmpuint (steps->fit.nsub, >, 1);
  RsFitCard *step = rs_airframe_page_get_card (page, RS_AF_FIT_STEP);
  rs_fit_card_set_step (step, 1);
  g_assert_true (rs_fit_plot_get_fit (rs_fit_card_get_plot (step)) == &steps->fit.sub[1]);

  /* a narrower window gives other numbers, still the library's */
  rs_airframe_page_set_window (page, 0.4, 0.8);
  const rs_af_fit_run *sp = NULL;
  for (guint i = 0; i < rs_airframe_page_get_n_runs (page); i++)
    if (rs_airframe_page_get_run (page, i)->kind == RS_AF_FIT_SPEED)
      sp = rs_airframe_page_get_run (page, i);
  g_assert_nonnull (sp);
  g_assert_cmpint (sp->status, ==, RS_AF_OK);
  g_assert_cmpfloat_with_epsilon (sp->fit.low, 0.4, 1e-9);
  g_assert_cmpfloat_with_epsilon (sp->fit.high, 0.8, 1e-9);
  g_assert_nonnull (
      strstr (ui_test_get_string (rs_airframe_page_get_card (page, RS_AF_FIT_SPEED), "goodness"),
              "0.4–0.8"));
  rs_af_fit_runs_clear (lib, n);
  gtk_window_destroy (win);
}

/* One throttle level: the speed fit refused, with the library's sentence. */
static void
test_unfittable_log (void)
{
  GString *csv = g_string_new ("t,throttle,omega\n");
  for (int i = 0; i < 300; i++)
    g_string_append_printf (csv, "%g,0.5,%g\n", i * 0.01, 430 + 0.1 * (i % 7));
  g_autofree char *path = g_build_filename (tmpdir, "one-level.csv", NULL);
  g_assert_true (g_file_set_contents (path, csv->str, -1, NULL));
  g_string_free (csv, TRUE);
  RsAirframePage *page = RS_AIRFRAME_PAGE (rs_airframe_page_new ());
  GtkWindow *win = ui_test_window (GTK_WIDGET (page), 1000, 700);
  g_autoptr (GError) err = NULL;
  g_assert_true (rs_airframe_page_load_log (page, path, &err));
  RsFitCard *card = rs_airframe_page_get_card (page, RS_AF_FIT_SPEED);
  g_assert_nonnull (card);
  const char *why = ui_test_get_string (card, "reason");
  g_assert_cmpuint (g_strv_length ((char **) ui_test_get_boxed (card, "values")), ==, 0);
  g_test_message ("%s", why);
  rs_af_fit_run lib[RS_AF_FIT_KINDS];
  size_t n = library_fits (path, lib);
  g_assert_cmpuint (n, >, 0);
  g_assert_cmpint (lib[0].kind, ==, RS_AF_FIT_SPEED);
  g_assert_cmpint (lib[0].status, !=, RS_AF_OK);
  g_assert_nonnull (strstr (why, lib[0].reason));
  g_autoptr (GdkTexture) t = ui_test_screenshot (GTK_WIDGET (page), "airframe-page-refused");
  rs_af_fit_runs_clear (lib, n);
  /* and a file that is not a motor test: the reader's sentence */
  g_autofree char *bad = g_build_filename (tmpdir, "bad.csv", NULL);
  g_assert_true (g_file_set_contents (bad, "time,speed\n1,2\n", -1, NULL));
  g_assert_false (rs_airframe_page_load_log (page, bad, &err));
  g_test_message ("%s", err->message);
  g_assert_nonnull (strstr (err->message, "is missing"));
  gtk_window_destroy (win);
}

/* Parts + fits: the airframe file, read back by the model. */
static void
test_airframe_saved (void)
{
  RsAirframePage *page = RS_AIRFRAME_PAGE (rs_airframe_page_new ());
  GtkWindow *win = ui_test_window (GTK_WIDGET (page), 1280, 900);
  g_autoptr (GError) err = NULL;
  g_assert_false (ui_test_get_boolean (page, "can-save"));
  g_assert_true (rs_airframe_page_load_log (page, log_csv, &err));
  g_assert_true (rs_airframe_page_load_parts (page, parts_json, &err));
  g_assert_no_error (err);
  g_test_message ("%s", ui_test_get_string (page, "summary"));
  g_assert_true (ui_test_get_boolean (page, "can-save"));
  g_assert_nonnull (strstr (ui_test_get_string (page, "summary"), "C_R"));
  g_assert_nonnull (strstr (ui_test_get_string (page, "summary"), "(fit)"));
  g_autoptr (GdkTexture) t = ui_test_screenshot (GTK_WIDGET (page), "airframe-page-built");
  g_autofree char *out = g_build_filename (tmpdir, "quad.json", NULL);
  g_assert_true (rs_airframe_page_save_airframe (page, out, &err));
  g_assert_no_error (err);
  g_autofree char *text = NULL;
  gsize len;
  g_assert_true (g_file_get_contents (out, &text, &len, NULL));
  rs_airframe af;
  unsigned absent;
  rs_error msg;
  g_assert_true (rs_airframe_from_json (text, len, &af, &absent, &msg));
  /* the fitted values, as the page's fits have them */
  const rs_af_fit_run *speed = rs_airframe_page_get_run (page, 0);
  g_assert_cmpint (speed->kind, ==, RS_AF_FIT_SPEED);
  g_assert_cmpfloat_with_epsilon (af.C_R, rs_af_fit_param (&speed->fit, "C_R", NULL), 1e-6);
  g_assert_cmpfloat_with_epsilon (af.w_b, rs_af_fit_param (&speed->fit, "omega_b", NULL), 1e-6);
  g_assert_cmpfloat (af.mass, >, 0);
  g_test_message ("airframe: mass %.4g kg, C_R %.6g, c_T %.6g, T_m %.4g s", af.mass, af.C_R, af.c_T,
                  af.T_m);
  gtk_window_destroy (win);
}

int
main (int argc, char **argv)
{
  gtk_test_init (&argc, &argv, NULL);
  g_object_set (gtk_settings_get_default (), "gtk-enable-animations", FALSE, NULL);
  /* meson builds af-testdata with this test: without it, fail */
  if (!ui_test_built_part ("RS_AF_TESTDATA", "af-testdata"))
    return 1;
  tmpdir = g_dir_make_tmp ("rigscope-ui-af-XXXXXX", NULL);
  log_csv = testdata ("lesson.csv", "log", "lesson");
  parts_json = testdata ("parts.json", "parts", NULL);
  g_test_add_func ("/airframe-page/fits-drawn", test_fits_drawn);
  g_test_add_func ("/airframe-page/unfittable-log", test_unfittable_log);
  g_test_add_func ("/airframe-page/airframe-saved", test_airframe_saved);
  int rc = g_test_run ();
  ui_test_remove_dir (tmpdir);
  return rc;
}
