/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The Live page's compass while the rig is carried: the emulated rig
 * (rig-sim --scenario carry) held at 60° true, swaying a little, walked
 * back and forth along its heading (up to a quarter g of acceleration).
 * The recording is pushed through the telemetry view the Live page shows;
 * the compass's magnetic heading against the truth (60° − the simulated 2°
 * of declination), its tilt from the accelerometer alone (before) and from
 * the attitude estimate while the rig accelerates (now). And the window's
 * compass with a location in the settings: true north with the World
 * Magnetic Model's declination there, magnetic (and saying so) without.
 *   test-compass-motion RIG-SIM CLI
 */
#include <math.h>
#include <string.h>

#include "rs-application.h"
#include "rs-calibration-set.h"
#include "rs-field-model.h"
#include "rs-live-page.h"
#include "rs-store.h"
#include "rs-telemetry-view.h"
#include "rs-window.h"
#include "ui-test-util.h"

static const char *rig_sim, *cli;
static char *dir;
static RsApplication *app;

static void
run (const char *const *argv)
{
  g_autoptr (GError) err = NULL;
  int status = 0;
  g_autofree char *out = NULL, *errs = NULL;
  gboolean ok = g_spawn_sync (NULL, (char **) argv, NULL, G_SPAWN_DEFAULT, NULL, NULL, &out, &errs,
                              &status, &err);
  g_assert_no_error (err);
  if (!ok || !g_spawn_check_wait_status (status, NULL))
    g_error ("%s failed: %s", argv[0], errs ? errs : "");
}

typedef struct {
  double rms, max;
  guint n;
} HeadingError;

/* Push the session through a telemetry view and compare its compass with
 * the truth after every batch of 50 ms, over the walking part. */
static HeadingError
carried (GArray *samples, gboolean tilt_from_attitude, double truth_deg)
{
  RsTelemetryView *view = RS_TELEMETRY_VIEW (rs_telemetry_view_new ());
  GtkWindow *win = ui_test_window (GTK_WIDGET (view), 900, 600);
  RsCalibrationSet set;
  rs_calibration_set_init (&set);
  rs_calib mag;
  rs_calib_init (&mag, RS_CALIB_MAG); /* rig-sim --no-distortion: the identity */
  g_strlcpy (mag.unit, "uT", sizeof mag.unit);
  mag.reference = 48;
  mag.accepted = TRUE;
  g_assert_true (rs_calibration_set_use (&set, &mag, 0, "test", NULL));
  rs_telemetry_view_set_heading_func (view, rs_calibration_set_heading_func, &set);
  rs_telemetry_view_set_tilt_from_attitude (view, tilt_from_attitude);
  RsCompass *compass = rs_telemetry_view_get_compass (view);
  HeadingError e = { 0, 0, 0 };
  guint i = 0;
  double s2 = 0;
  while (i < samples->len)
    {
      double t0 = g_array_index (samples, rs_sample, i).t;
      guint j = i;
      while (j < samples->len && g_array_index (samples, rs_sample, j).t < t0 + 0.05)
        j++;
      rs_telemetry_view_push (view, &g_array_index (samples, rs_sample, i), j - i);
      rs_telemetry_view_flush (view); /* as the batch's frame would show it */
      i = j;
      /* walking from 2 s (settled from 3 s on) to the end */
      if (t0 < 5 || (ui_test_get_uint (compass, "flags") & RS_COMPASS_UNCALIBRATED))
        continue;
      double mag_deg = ui_test_get_double (compass, "magnetic") * 180 / G_PI;
      double d = fmod (mag_deg - truth_deg + 540, 360) - 180;
      s2 += d * d;
      e.max = MAX (e.max, fabs (d));
      e.n++;
    }
  e.rms = e.n ? sqrt (s2 / e.n) : NAN;
  gtk_window_destroy (win);
  return e;
}

static void
test_carried (void)
{
  g_autofree char *cap = g_build_filename (dir, "carry.bin", NULL);
  g_autofree char *db = g_build_filename (dir, "carry.db", NULL);
  const char *sim[] = {
    rig_sim,   "--scenario", "carry", "--heading-deg", "60", "--no-distortion", "--accel-bias-mg",
    "0,0,0",   "--speed",    "0",     "--duration",    "60", "--capture",       cap,
    "--quiet", NULL
  };
  run (sim);
  const char *imp[] = { cli, "import", cap, "--db", db, NULL };
  run (imp);
  g_autoptr (GError) err = NULL;
  g_autoptr (RsStore) store = rs_store_open (db, RS_STORE_OPEN_READ_ONLY, &err);
  g_assert_no_error (err);
  g_autoptr (GArray) s = rs_store_read_samples_array (
      store, 1, -INFINITY, INFINITY, RS_KIND (RS_SAMPLE_IMU) | RS_KIND (RS_SAMPLE_MAG), &err);
  g_assert_no_error (err);
  g_assert_cmpuint (s->len, >, 1000);
  /* the truth: 60° true, 2° of declination east */
  HeadingError before = carried (s, FALSE, 58), after = carried (s, TRUE, 58);
  g_test_message ("heading error while carried (%u compass readings): tilt from the "
                  "accelerometer RMS %.2f°, largest %.2f°; from the attitude estimate RMS %.2f°, "
                  "largest %.2f°",
                  after.n, before.rms, before.max, after.rms, after.max);
  g_print ("# FIG compass while carried (rig-sim carry, 0.26 g): heading error RMS %.2f deg "
           "(max %.2f) with the accelerometer's tilt, %.2f deg (max %.2f) with the estimate's\n",
           before.rms, before.max, after.rms, after.max);
  g_assert_cmpuint (after.n, >, 300);
  g_assert_cmpfloat (before.rms, >, 3);
  /* what is left is the estimate's own tilt while carried (gcs/model) */
  g_assert_cmpfloat (after.rms, <, 2);
  g_assert_cmpfloat (after.rms, <, before.rms / 5);
}

/* A still, level rig at heading_true in the field of where: one IMU block
 * and one field reading pushed into the window's live view. */
static void
push_still (RsWindow *win, double t, const rs_wmm_field *f, double heading_true_deg)
{
  double psi = heading_true_deg * G_PI / 180, c = cos (psi), s = sin (psi);
  rs_sample x[2];
  memset (x, 0, sizeof x);
  x[0].kind = RS_SAMPLE_IMU;
  x[0].t = t;
  x[0].u.imu.f[2] = -RS_G0;
  x[0].u.imu.dt = 0.05;
  x[1].kind = RS_SAMPLE_MAG;
  x[1].t = t + 0.01;
  /* NED into the body of a level rig turned by psi */
  x[1].u.mag.b[0] = c * f->north_uT + s * f->east_uT;
  x[1].u.mag.b[1] = -s * f->north_uT + c * f->east_uT;
  x[1].u.mag.b[2] = f->down_uT;
  RsTelemetryView *view = rs_live_page_get_view (rs_window_get_live_page (win));
  rs_telemetry_view_push (view, x, 2);
  rs_telemetry_view_flush (view); /* shown now, not at the next paced frame */
}

static void
test_location (void)
{
  g_autoptr (GSettings) settings = g_settings_new ("io.github.rigscope.Rigscope");
  g_autofree char *db = g_build_filename (dir, "none.db", NULL);
  g_settings_set_string (settings, "library", db);
  g_settings_set_boolean (settings, "location-set", TRUE);
  g_settings_set_double (settings, "latitude-deg", -33.9);
  g_settings_set_double (settings, "longitude-deg", 151.2);
  RsWindow *win = rs_window_new (app, settings);
  gtk_window_present (GTK_WINDOW (win));
  rs_geo_location w = { -33.9, 151.2, 0 };
  rs_wmm_field f;
  g_assert_true (rs_field_at (&w, g_get_real_time (), &f, NULL));
  /* an identity magnetometer calibration, applied as the wizard does */
  rs_calib mag;
  rs_calib_init (&mag, RS_CALIB_MAG);
  g_strlcpy (mag.unit, "uT", sizeof mag.unit);
  mag.accepted = TRUE;
  mag.reference = f.total_uT;
  g_signal_emit_by_name (rs_window_get_page (win, "calibrate"), "apply", &mag, (gint64) 0);
  RsCompass *compass
      = rs_telemetry_view_get_compass (rs_live_page_get_view (rs_window_get_live_page (win)));
  for (int k = 0; k < 20; k++)
    push_still (win, 0.05 * k, &f, 100);
  double tru = ui_test_get_double (compass, "true-heading") * 180 / G_PI;
  double mg = ui_test_get_double (compass, "magnetic") * 180 / G_PI;
  g_test_message ("Sydney: %s (declination %.2f°)", ui_test_get_string (compass, "text"),
                  f.declination_deg);
  g_assert_cmpfloat (fabs (tru - 100), <, 0.05);
  g_assert_cmpfloat (fabs (mg - (100 - f.declination_deg)), <, 0.05);
  char want[64];
  g_snprintf (want, sizeof want, "declination %+.1f°", f.declination_deg);
  g_assert_nonnull (strstr (ui_test_get_string (compass, "text"), want));
  g_assert_nonnull (strstr (ui_test_get_string (compass, "text"), "100.0° true"));
  g_autoptr (GdkTexture) shot = ui_test_screenshot (GTK_WIDGET (win), "compass-true-north");
  /* no location: magnetic, and it says so */
  g_settings_set_boolean (settings, "location-set", FALSE);
  for (int k = 20; k < 30; k++)
    push_still (win, 0.05 * k, &f, 100);
  g_test_message ("no location: %s", ui_test_get_string (compass, "text"));
  g_assert_cmpfloat (fabs (ui_test_get_double (compass, "true-heading")
                           - ui_test_get_double (compass, "magnetic")),
                     <, 1e-9);
  g_assert_nonnull (strstr (ui_test_get_string (compass, "text"), "magnetic (no location"));
  gtk_window_destroy (GTK_WINDOW (win));
}

int
main (int argc, char **argv)
{
  gtk_test_init (&argc, &argv, NULL);
  rs_application_load_style ();
  dir = g_dir_make_tmp ("rs-compass-motion-XXXXXX", NULL);
  app = rs_application_new ();
  g_application_register (G_APPLICATION (app), NULL, NULL);
  g_test_add_func ("/compass/location", test_location);
  if (argc >= 3)
    {
      rig_sim = argv[1];
      cli = argv[2];
      g_test_add_func ("/compass/carried", test_carried);
    }
  int rc = g_test_run ();
  g_object_unref (app);
  ui_test_remove_dir (dir);
  g_free (dir);
  return rc;
}
