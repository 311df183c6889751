/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The walk-through on the emulated rig (rig-sim, with its default
 * hard and soft iron): live telemetry, the magnetometer calibrated through
 * the wizard while the rig tumbles, applied to the live heading; then the
 * rig set down still at a known heading, and the compass settles on it;
 * and the accelerometer calibrated on six faces through the wizard, which
 * takes the rig's bias out of the live attitude and heading. Defined by
 * meson only when it builds rig-sim; fails when rig-sim or its firmware
 * cannot be found.
 */
#include <math.h>

#include "rs-application.h"
#include "rs-calib-page.h"
#include "rs-helpers.h"
#include "rs-window.h"
#include "ui-test-util.h"

static RsApplication *app;

static gboolean
wait_state (RsWindow *win, RsSourceState want, guint ms)
{
  gint64 end = g_get_monotonic_time () + (gint64) ms * 1000;
  while (g_get_monotonic_time () < end)
    {
      if (rs_live_controller_get_state (rs_window_get_controller (win)) == want)
        return TRUE;
      ui_test_wait (50); /* polled */
    }
  return FALSE;
}

typedef struct {
  RsTelemetryView *view;
  double until;
} RigTime;

static gboolean
rig_time_past (gpointer data)
{
  RigTime *r = data;
  return ui_test_get_double (r->view, "latest") >= r->until;
}

/* Wait until the live data reach `seconds` of rig time past the newest
 * now: the estimator has had that long to settle, however slowly a busy
 * machine runs the emulated rig. */
static void
wait_rig_seconds (RsWindow *win, double seconds)
{
  RsTelemetryView *view = rs_live_page_get_view (rs_window_get_live_page (win));
  RigTime r = { view, ui_test_get_double (view, "latest") + seconds };
  if (!ui_test_wait_until (rig_time_past, &r, 2 * UI_TEST_WAIT_MS))
    g_error ("the live data did not reach rig time %.1f s (at %.1f s)", r.until,
             ui_test_get_double (view, "latest"));
}

static double
angle_diff_deg (double a, double b)
{
  double d = fmod (a - b + 540, 360) - 180;
  return fabs (d);
}

/* A window on a library of its own, the emulated rig's link in the same
 * scratch folder (*dir, removed by the test). */
static RsWindow *
sim_window (char **dir)
{
  *dir = g_dir_make_tmp ("rigscope-ui-sim-XXXXXX", NULL);
  g_autofree char *link = g_build_filename (*dir, "rig0", NULL);
  g_autofree char *db = g_build_filename (*dir, "lib.db", NULL);
  g_setenv ("RIGSCOPE_LINK", link, TRUE);
  RsWindow *win = rs_window_new (app, NULL);
  rs_window_set_library (win, db);
  gtk_window_set_default_size (GTK_WINDOW (win), 1280, 860);
  gtk_window_present (GTK_WINDOW (win));
  return win;
}

static void
test_calibrate_then_heading (void)
{
  g_autofree char *dir = NULL;
  RsWindow *win = sim_window (&dir);

  /* tumbling, ten times real time (as fast as the emulator goes), while the
   * wizard collects */
  static const char *const fast[] = { "--speed", "10", "--settle", "0.5", NULL };
  rs_window_start_sim_full (win, "tumble", fast);
  g_assert_true (wait_state (win, RS_SOURCE_STATE_LIVE, UI_TEST_WAIT_MS));
  RsCalibPage *calib = RS_CALIB_PAGE (rs_window_get_page (win, "calibrate"));
  rs_window_show_page (win, "calibrate");
  rs_calib_page_start_live (calib, RS_CALIB_STEP_MAG);
  gint64 end = g_get_monotonic_time () + 40 * G_USEC_PER_SEC;
  gboolean accepted = FALSE;
  while (!accepted && g_get_monotonic_time () < end)
    {
      ui_test_wait (2000); /* polled: readings come in while it tumbles */
      if (ui_test_get_uint (calib, "n-readings") < 300)
        continue;
      rs_calib_page_fit (calib);
      /* refused (coverage still short): the readings keep coming in */
      const rs_calib *r = ui_test_get_boxed (calib, "result");
      accepted = r->accepted;
      g_test_message ("%u readings: %s", ui_test_get_uint (calib, "n-readings"),
                      accepted ? "accepted" : "not yet");
    }
  const rs_calib *c = ui_test_get_boxed (calib, "result");
  g_assert_nonnull (c);
  for (guint i = 0; i < c->reasons.n; i++)
    g_test_message ("reason: %s", c->reasons.text[i]);
  g_assert_true (accepted);
  g_test_message ("offset (%.2f, %.2f, %.2f) µT, field %.2f µT, residual %.2f %%", c->offset[0],
                  c->offset[1], c->offset[2], c->reference, c->residual_rms_pct);
  /* rig-sim's default hard iron is (12, -7, 4) µT */
  g_assert_cmpfloat_with_epsilon (c->offset[0], 12, 2);
  g_assert_cmpfloat_with_epsilon (c->offset[1], -7, 2);
  g_assert_cmpfloat_with_epsilon (c->offset[2], 4, 2);
  g_autoptr (GdkTexture) shot = ui_test_screenshot (GTK_WIDGET (win), "sim-calib-result");
  g_assert_true (ui_test_get_boolean (calib, "can-apply"));
  g_signal_emit_by_name (calib, "apply", c, (gint64) 0);

  /* set down still, heading 60° true (rig-sim's declination is 2° east);
   * its accelerometer bias left out: 25 mg of it would tilt the heading
   * by 2-3° at this field's 64° dip, which the accelerometer calibration,
   * not this one, removes */
  rs_window_stop_sim (win);
  static const char *const still[]
      = { "--speed", "2", "--heading-deg", "60", "--accel-bias-mg", "0,0,0", NULL };
  rs_window_start_sim_full (win, "static", still);
  g_assert_true (wait_state (win, RS_SOURCE_STATE_LIVE, UI_TEST_WAIT_MS));
  wait_rig_seconds (win, 8); /* 4 s at --speed 2 */
  RsCompass *compass
      = rs_telemetry_view_get_compass (rs_live_page_get_view (rs_window_get_live_page (win)));
  /* settled: the readings over two seconds agree */
  double lo = 1e9, hi = -1e9, mag = 0;
  for (int k = 0; k < 10; k++)
    {
      ui_test_wait (200); /* the measurement: a reading every 200 ms */
      mag = ui_test_get_double (compass, "magnetic") * 180 / G_PI;
      lo = MIN (lo, mag);
      hi = MAX (hi, mag);
    }
  g_test_message ("compass over 2 s: %.2f..%.2f°", lo, hi);
  g_assert_cmpfloat (hi - lo, <, 1.5);
  const char *warning = ui_test_get_string (compass, "warning");
  g_test_message ("compass: %.1f° magnetic, flags %x, warning %s", mag,
                  ui_test_get_uint (compass, "flags"), warning ? warning : "none");
  g_assert_cmpint (ui_test_get_uint (compass, "flags"), ==, RS_COMPASS_OK);
  g_assert_null (warning);
  g_assert_cmpfloat (angle_diff_deg (mag, 58), <, 1.5);
  g_autoptr (GdkTexture) live = ui_test_screenshot (GTK_WIDGET (win), "sim-heading-settled");
  rs_window_stop_sim (win);
  gtk_window_destroy (GTK_WINDOW (win));
  ui_test_remove_dir (dir);
}

/* Settled readings of the live views over two seconds: the compass's
 * magnetic heading and the attitude's roll and pitch, in degrees. */
typedef struct {
  double heading, roll, pitch;
} Settled;

static Settled
settle (RsWindow *win, const char *const *sim_args)
{
  rs_window_stop_sim (win);
  rs_window_start_sim_full (win, "static", sim_args);
  g_assert_true (wait_state (win, RS_SOURCE_STATE_LIVE, UI_TEST_WAIT_MS));
  wait_rig_seconds (win, 8); /* 4 s at --speed 2 */
  RsTelemetryView *view = rs_live_page_get_view (rs_window_get_live_page (win));
  Settled s = { 0, 0, 0 };
  const int n = 10;
  for (int k = 0; k < n; k++)
    {
      ui_test_wait (200); /* the measurement: a reading every 200 ms */
      double r, p, y;
      g_object_get (rs_telemetry_view_get_attitude (view), "roll", &r, "pitch", &p, "yaw", &y,
                    NULL);
      double h = ui_test_get_double (rs_telemetry_view_get_compass (view), "magnetic") * 180 / G_PI;
      /* near 58°: no wrap to handle */
      s.heading += h / n;
      s.roll += r * 180 / G_PI / n;
      s.pitch += p * 180 / G_PI / n;
    }
  return s;
}

static int
faces_done (RsCalibPage *calib)
{
  gsize n_faces;
  const double *progress = g_variant_get_fixed_array (ui_test_get_variant (calib, "face-progress"),
                                                      &n_faces, sizeof (double));
  g_assert_cmpuint (n_faces, ==, 6);
  int n = 0;
  for (gsize f = 0; f < n_faces; f++)
    n += progress[f] >= 1;
  return n;
}

/*
 * rig-sim's accelerometer bias (its default 25, -18, 35 mg) tilts the
 * attitude by a degree or so and, through the tilt compensation at this
 * field's 64° dip, the heading by more. The wizard's six faces, on the
 * emulated rig put down on each face in turn, fit it; applied, it brings
 * the settled attitude and heading closer to the truth (level, 58°
 * magnetic) than without it.
 */
static void
test_accel_calibration_levels_the_heading (void)
{
  g_autofree char *dir = NULL;
  RsWindow *win = sim_window (&dir);
  RsCalibPage *calib = RS_CALIB_PAGE (rs_window_get_page (win, "calibrate"));

  /* an undistorted field (--no-distortion): the identity is its calibration */
  rs_calib ident;
  rs_calib_init (&ident, RS_CALIB_MAG);
  g_strlcpy (ident.unit, "uT", sizeof ident.unit);
  ident.accepted = TRUE;
  g_signal_emit_by_name (calib, "apply", &ident, (gint64) 0);

  /* the six faces, each held still until the wizard has it */
  static const char *const faces[6][2]
      = { { "--roll-deg", "0" },   { "--roll-deg", "180" }, { "--roll-deg", "90" },
          { "--roll-deg", "-90" }, { "--pitch-deg", "89" }, { "--pitch-deg", "-89" } };
  rs_window_show_page (win, "calibrate");
  rs_calib_page_start_live (calib, RS_CALIB_STEP_ACCEL);
  for (int f = 0; f < 6; f++)
    {
      const char *args[] = { "--speed", "10", "--no-distortion", faces[f][0], faces[f][1], NULL };
      rs_window_stop_sim (win);
      rs_window_start_sim_full (win, "static", args);
      g_assert_true (wait_state (win, RS_SOURCE_STATE_LIVE, UI_TEST_WAIT_MS));
      rs_window_show_page (win, "calibrate");
      gint64 end = g_get_monotonic_time () + 20 * G_USEC_PER_SEC;
      while (faces_done (calib) < f + 1 && g_get_monotonic_time () < end)
        ui_test_wait_notify (calib, "face-progress", 1000);
      g_test_message ("%s %s: %d faces measured", faces[f][0], faces[f][1], faces_done (calib));
      g_assert_cmpint (faces_done (calib), ==, f + 1);
    }
  rs_calib_page_fit (calib);
  const rs_calib *c = ui_test_get_boxed (calib, "result");
  for (guint i = 0; i < c->reasons.n; i++)
    g_test_message ("reason: %s", c->reasons.text[i]);
  g_assert_true (c->accepted);
  g_test_message ("accelerometer offset (%.3f, %.3f, %.3f) m/s²", c->offset[0], c->offset[1],
                  c->offset[2]);
  /* 25, -18, 35 mg on the chip's x, y, z is 25, 18, -35 mg in the body frame */
  const double mg = 9.80665e-3;
  g_assert_cmpfloat_with_epsilon (c->offset[0], 25 * mg, 0.05);
  g_assert_cmpfloat_with_epsilon (c->offset[1], 18 * mg, 0.05);
  g_assert_cmpfloat_with_epsilon (c->offset[2], -35 * mg, 0.05);
  g_autoptr (GdkTexture) shot = ui_test_screenshot (GTK_WIDGET (win), "sim-accel-calib-result");
  rs_calib fitted = *c;

  /* level at 60° true (58° magnetic), with the bias: first without the
   * accelerometer calibration, then with it */
  static const char *const still[]
      = { "--speed", "2", "--heading-deg", "60", "--no-distortion", NULL };
  Settled raw = settle (win, still);
  g_assert_true (ui_test_get_boolean (calib, "can-apply"));
  g_signal_emit_by_name (calib, "apply", &fitted, (gint64) 0);
  RsLivePage *live = rs_window_get_live_page (win);
  g_assert_nonnull (
      strstr (ui_test_get_string (live, "calibration-text"), "accelerometer (wizard)"));
  Settled cal = settle (win, still);
  double tilt_raw = hypot (raw.roll, raw.pitch), tilt_cal = hypot (cal.roll, cal.pitch);
  double head_raw = angle_diff_deg (raw.heading, 58), head_cal = angle_diff_deg (cal.heading, 58);
  g_test_message ("without: heading %.2f° magnetic (%.2f° off), roll %.2f° pitch %.2f°",
                  raw.heading, head_raw, raw.roll, raw.pitch);
  g_test_message ("with:    heading %.2f° magnetic (%.2f° off), roll %.2f° pitch %.2f°",
                  cal.heading, head_cal, cal.roll, cal.pitch);
  g_autoptr (GdkTexture) after = ui_test_screenshot (GTK_WIDGET (win), "sim-accel-calibrated-live");
  /* the bias shows without it (over a degree of tilt, a few degrees of
   * heading) and mostly goes with it (what is left is the gyro bias the
   * estimator is still learning) */
  g_assert_cmpfloat (tilt_raw, >, 0.8);
  g_assert_cmpfloat (tilt_cal, <, tilt_raw / 2);
  g_assert_cmpfloat (head_cal, <, head_raw / 2);
  g_assert_cmpfloat (head_cal, <, 1.0);
  rs_window_stop_sim (win);
  gtk_window_destroy (GTK_WINDOW (win));
  ui_test_remove_dir (dir);
}

int
main (int argc, char **argv)
{
  gtk_test_init (&argc, &argv, NULL);
  rs_application_load_style ();
  g_object_set (gtk_settings_get_default (), "gtk-enable-animations", FALSE, NULL);
  /* meson defines this test only when it builds rig-sim: without it, fail */
  g_autofree char *sim = ui_test_rig_sim ();
  if (!sim)
    return 1;
  app = rs_application_new ();
  g_application_register (G_APPLICATION (app), NULL, NULL);
  g_test_add_func ("/sim/calibrate-then-heading", test_calibrate_then_heading);
  g_test_add_func ("/sim/accel-calibration-levels-the-heading",
                   test_accel_calibration_levels_the_heading);
  int rc = g_test_run ();
  g_object_unref (app);
  return rc;
}
