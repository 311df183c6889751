/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rigscope-cli calibrate mag|accel|gyro: fit a calibration from a CSV file
 * or a recorded session and judge it (the fits and gates are calib/'s;
 * this reads, prints and saves).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "calib-input.h"
#include "cli-location.h"
#include "cli.h"
#include "rs_accel.h"
#include "rs_calib_json.h"
#include "rs_gyro.h"
#include "rs_mag.h"
#ifdef RS_HAVE_CORE
#include "cli-store.h"
#endif

typedef struct {
  char *input, *db, *method, *unit, *axes, *accel_axes, *gyro_axes, *columns, *output;
  char *session, *accel_calib, *location, *date;
  gboolean json, save, no_thin, align, no_align;
  double min_sep;
  int per_face, samples;
} opts;

static void opts_clear(opts *o) {
  g_free(o->input);
  g_free(o->db);
  g_free(o->method);
  g_free(o->unit);
  g_free(o->axes);
  g_free(o->accel_axes);
  g_free(o->gyro_axes);
  g_free(o->columns);
  g_free(o->output);
  g_free(o->session);
  g_free(o->accel_calib);
  g_free(o->location);
  g_free(o->date);
}

/* ---- readings from a file or a session -------------------------------------- */

static int read_csv(const opts *o, rs_calib_kind kind, rs_calib_vectors *v) {
  g_autoptr(GError) error = NULL;
  rs_calib_columns cols;
  if (!rs_cli_columns_option(o->columns, &cols))
    return RS_EXIT_USAGE;
  rs_axes id = rs_axes_identity(), m_ax, a_ax, g_ax;
  if (!rs_cli_axes_option("--axes", o->axes, &id, &m_ax, &error) ||
      !rs_cli_axes_option("--accel-axes", o->accel_axes, &m_ax, &a_ax, &error) ||
      !rs_cli_axes_option("--gyro-axes", o->gyro_axes, &a_ax, &g_ax, &error)) {
    rs_cli_error("%s", error->message);
    return RS_EXIT_USAGE;
  }
  unsigned need = kind == RS_CALIB_MAG     ? RS_CALIB_IN_MAG
                  : kind == RS_CALIB_ACCEL ? RS_CALIB_IN_ACCEL
                                           : RS_CALIB_IN_GYRO;
  unsigned want = kind == RS_CALIB_MAG     ? RS_CALIB_IN_ACCEL
                  : kind == RS_CALIB_ACCEL ? RS_CALIB_IN_GYRO
                                           : RS_CALIB_IN_ACCEL;
  gboolean ok = rs_cli_read_vectors(o->input, &cols, need, want, &m_ax, &a_ax, &g_ax, v, &error);
  if (!ok) {
    rs_cli_error("%s", error->message);
    return RS_EXIT_RUNTIME;
  }
  return RS_EXIT_OK;
}

#ifdef RS_HAVE_CORE
typedef struct {
  rs_calib_vectors *v;
  rs_calib_kind kind;
  GArray *imu_t, *imu_f; /* mag: the IMU blocks' mid times and specific forces */
} session_reader;

static void push(session_reader *r, double t, const double *m, const double *a, const double *g) {
  if (!rs_calib_vectors_append(r->v, t, m, a, g))
    g_error("out of memory for %zu readings", r->v->n + 1); /* as g_malloc would */
}

/* Magnetometer readings (their accelerometer paired afterwards); or the
 * IMU blocks for accel and gyro. */
static gboolean on_sample(const rs_sample *s, gpointer user_data) {
  session_reader *r = user_data;
  if (s->kind == RS_SAMPLE_IMU) {
    if (r->kind != RS_CALIB_MAG) {
      push(r, s->t, NULL, s->u.imu.f, s->u.imu.w);
    } else {
      /* a block's mean force belongs to its middle */
      double tm = s->t + s->u.imu.dt / 2;
      if (!r->imu_t->len || tm > g_array_index(r->imu_t, double, r->imu_t->len - 1)) {
        g_array_append_val(r->imu_t, tm);
        g_array_append_vals(r->imu_f, s->u.imu.f, 3);
      }
    }
  } else if (s->kind == RS_SAMPLE_MAG && r->kind == RS_CALIB_MAG && !s->u.mag.overflow) {
    push(r, s->t, s->u.mag.b, NULL, NULL);
  }
  return TRUE;
}

static int read_session(const opts *o, rs_calib_kind kind, rs_calib_vectors *v, gint64 *id_out,
                        RsStore **store_out) {
  g_autoptr(GError) error = NULL;
  gint64 id;
  int rc;
  RsStore *store = rs_cli_open_session(
      o->db, o->session, o->save ? RS_STORE_OPEN_NO_CREATE : RS_STORE_OPEN_READ_ONLY, &id, &rc);
  if (!store)
    return rc;
  memset(v, 0, sizeof *v);
  session_reader r = {v, kind, g_array_new(FALSE, FALSE, sizeof(double)),
                      g_array_new(FALSE, FALSE, sizeof(double))};
  gboolean read =
      rs_store_read_samples(store, id, -INFINITY, INFINITY,
                            RS_KIND(RS_SAMPLE_IMU) | RS_KIND(RS_SAMPLE_MAG), on_sample, &r, &error);
  if (read && kind == RS_CALIB_MAG && v->n) {
    /* each field reading with the force at its time; none across a gap */
    rs_mag_pair_accel(v->t, v->n, (const double *)(void *)r.imu_t->data,
                      (const double(*)[3])(void *)r.imu_f->data, r.imu_t->len, 0.2, v->a);
    if (!r.imu_t->len) {
      free(v->a);
      v->a = NULL;
    }
  }
  g_array_unref(r.imu_t);
  g_array_unref(r.imu_f);
  if (!read) {
    rs_cli_error("%s", error->message);
    g_object_unref(store);
    return RS_EXIT_RUNTIME;
  }
  if (v->n == 0) {
    rs_cli_error("session %" G_GINT64_FORMAT " has no %s readings", id,
                 kind == RS_CALIB_MAG ? "magnetometer" : "IMU");
    g_object_unref(store);
    return RS_EXIT_RUNTIME;
  }
  *id_out = id;
  *store_out = store;
  return RS_EXIT_OK;
}
#endif

/* ---- the fits ------------------------------------------------------------------ */

static int fit_mag(const opts *o, const rs_calib_vectors *v, gboolean accel_calibrated,
                   const rs_wmm_field *earth, rs_calib *c, rs_mag_quality *q, size_t *kept) {
  rs_mag_options mo;
  rs_mag_options_default(&mo);
  if (earth) {
    mo.earth_field_uT = earth->total_uT;
    mo.earth_inclination_deg = earth->inclination_deg;
  }
  /* the alignment needs a calibrated accelerometer (rs_mag.h says why) */
  mo.align = (accel_calibrated || o->align) && !o->no_align;
  if (o->method)
    rs_mag_method_parse(o->method, &mo.method);
  mo.unit = o->unit && strcmp(o->unit, "counts") ? o->unit : NULL;
  rs_mag_collect_config cfg = {isnan(o->min_sep) ? 0 : o->min_sep, v->n > 20000 ? v->n : 20000,
                               100};
  if (o->no_thin)
    cfg.min_separation = 1e-300;
  rs_mag_collector *col = rs_mag_collector_new(&cfg);
  if (!col) {
    rs_cli_error("out of memory");
    return RS_EXIT_RUNTIME;
  }
  for (size_t i = 0; i < v->n; i++)
    rs_mag_collector_add(col, v->m[i], v->a ? v->a[i] : NULL);
  *kept = rs_mag_collector_count(col);
  rs_mag_collector_calibrate(col, &mo, c, q);
  rs_mag_collector_free(col);
  snprintf(c->unit, sizeof c->unit, "%s", o->unit ? o->unit : "");
  if (v->a && !mo.align && !o->no_align)
    rs_calib_text_add(&c->notes, "no magnetometer-to-accelerometer alignment: the "
                                 "accelerometer's readings are not calibrated (give "
                                 "--accel-calib, or --align to fit it anyway)");
  return RS_EXIT_OK;
}

/* The accelerometer readings that come with the magnetometer's, corrected
 * by an accelerometer calibration: --accel-calib, else for a session the
 * library's newest accepted one. TRUE when they were corrected; FALSE
 * with *rc set after saying what is wrong, or with *rc OK when there is
 * none to apply. */
static gboolean calibrate_accel_readings(const opts *o, rs_calib_vectors *v, void *store_ptr,
                                         rs_calib *c_mag_notes, int *rc) {
  *rc = RS_EXIT_OK;
  if (!v->a)
    return FALSE;
  rs_calib acc;
  char from[64] = "";
  if (o->accel_calib) {
    if (!rs_cli_read_calib(o->accel_calib, RS_CALIB_ACCEL, &acc)) {
      *rc = RS_EXIT_RUNTIME;
      return FALSE;
    }
  } else {
#ifdef RS_HAVE_CORE
    RsStore *store = store_ptr;
    if (!store)
      return FALSE;
    g_autoptr(GError) error = NULL;
    g_autoptr(RsCalibration) rc_acc = rs_store_latest_calibration(store, "accel", TRUE, &error);
    rs_error err;
    if (!rc_acc || !rs_calib_from_json(rc_acc->json, strlen(rc_acc->json), &acc, &err))
      return FALSE;
    g_snprintf(from, sizeof from, " #%" G_GINT64_FORMAT " from the library", rc_acc->id);
#else
    (void)store_ptr;
    return FALSE;
#endif
  }
  if (store_ptr && acc.unit[0] && strcmp(acc.unit, "m/s2")) {
    rs_cli_error("the accelerometer calibration is in %s, but a session's readings are in m/s2: "
                 "fit it again from a session (calibrate accel --session N)",
                 acc.unit);
    *rc = RS_EXIT_RUNTIME;
    return FALSE;
  }
  for (size_t i = 0; i < v->n; i++)
    rs_calib_apply(&acc, v->a[i], v->a[i]);
  rs_calib_text_add(&c_mag_notes->notes,
                    "the accelerometer's readings were corrected by its "
                    "calibration%s",
                    o->accel_calib ? "" : from);
  return TRUE;
}

static int fit_accel(const opts *o, const rs_calib_vectors *v, rs_calib *c, rs_accel6 *st) {
  rs_accel6_config cfg;
  rs_accel6_config_default(&cfg);
  cfg.unit = o->unit ? o->unit : "m/s2";
  if (o->per_face > 0)
    cfg.samples_per_face = (size_t)o->per_face;
  rs_accel6_init(st, &cfg);
  for (size_t i = 0; i < v->n; i++)
    rs_accel6_add(st, v->a[i], v->g ? v->g[i] : NULL);
  rs_accel6_fit(st, c);
  return RS_EXIT_OK;
}

static int fit_gyro(const opts *o, const rs_calib_vectors *v, rs_calib *c) {
  rs_gyro_config cfg;
  rs_gyro_config_default(&cfg);
  cfg.unit = o->unit ? o->unit : "rad/s";
  if (o->samples > 0)
    cfg.samples = (size_t)o->samples;
  rs_gyro_bias g;
  rs_gyro_bias_init(&g, &cfg);
  for (size_t i = 0; i < v->n; i++)
    rs_gyro_bias_add(&g, v->g[i], v->a ? v->a[i] : NULL);
  rs_gyro_bias_fit(&g, c);
  return RS_EXIT_OK;
}

/* ---- output ----------------------------------------------------------------------- */

static void print_vec(const char *label, const double v[3], const char *unit) {
  printf("  %-16s %12.6g %12.6g %12.6g %s\n", label, v[0], v[1], v[2], unit);
}

static void print_summary(const rs_calib *c, const rs_mag_quality *q, const rs_accel6 *a6,
                          size_t offered, size_t kept, const char *from) {
  static const char *const what[3] = {"magnetometer", "accelerometer", "gyro"};
  printf("%s calibration (%s) from %s\n", what[c->kind], c->method, from);
  const char *unit = c->unit[0] ? c->unit : "(input units)";
  if (c->kind == RS_CALIB_MAG)
    printf("  %-16s %zu kept of %zu (near-duplicates dropped)%s\n", "readings", kept, offered,
           c->outliers ? ", some left out as not fitting" : "");
  else
    printf("  %-16s %zu still readings of %zu\n", "readings", c->samples, offered);
  bool fitted = c->kind == RS_CALIB_MAG ? q->fitted : c->samples > 0;
  if (fitted) {
    print_vec("offset", c->offset, unit);
    for (int i = 0; i < 3; i++)
      print_vec(i ? "" : "matrix", c->matrix[i], "");
  } else {
    printf("  %-16s none: the data cannot give one (see below)\n", "calibration");
  }
  if (c->kind == RS_CALIB_MAG && q->fitted) {
    printf("  %-16s %.6g %s", "field strength", c->reference, unit);
    if (isfinite(q->field_strength_uT))
      printf(" (%.1f uT)", q->field_strength_uT);
    printf("\n  %-16s %.3f %% of the field\n", "residual", q->residual_rms_pct);
    printf("  %-16s %.0f %% of %zu regions\n", "coverage", q->coverage_pct, q->regions);
    printf("  %-16s %.3f %% of the field\n", "centre wobble", q->wobble_pct);
    printf("  %-16s %.3f\n", "axis ratio", q->axis_ratio);
    /* min/max fits solve no system: no condition number to show */
    if (isfinite(q->condition))
      printf("  %-16s %.3g\n", "condition", q->condition);
    if (isfinite(q->inclination_deg))
      printf("  %-16s %.1f deg (spread %.2f deg)\n", "inclination", q->inclination_deg,
             q->inclination_std_deg);
    if (isfinite(q->earth_field_uT))
      printf("  %-16s %.1f uT, dip %.1f deg: the fit %+.1f %%, the dip %+.2f deg\n", "Earth's here",
             q->earth_field_uT, q->earth_inclination_deg, q->field_error_pct, q->dip_error_deg);
    if (q->alignment.status == RS_ALIGN_OK)
      printf("  %-16s %.2f deg (dip spread %.2f deg without it)\n", "alignment",
             q->alignment.angle_deg, q->inclination_std_before_deg);
  }
  if (c->kind == RS_CALIB_ACCEL) {
    for (int k = 0; k < RS_FACE_COUNT; k++)
      printf("  %-16s %-16s %3.0f %%\n", k ? "" : "faces", rs_face_name((rs_face)k),
             100 * rs_accel6_progress(a6, (rs_face)k));
  }
  if (c->kind != RS_CALIB_MAG && c->samples)
    print_vec("noise (rms)", c->noise_rms, unit);
  printf("  %-16s %s\n", "accepted", c->accepted ? "yes" : "no");
  for (size_t i = 0; i < c->notes.n; i++)
    printf("  note: %s\n", c->notes.text[i]);
  for (size_t i = 0; i < c->reasons.n; i++)
    printf("  not accepted: %s\n", c->reasons.text[i]);
}

/* Options that depend on the kind; FALSE after saying what is wrong. */
static gboolean valid_for(const opts *o, rs_calib_kind kind) {
  rs_mag_method m;
  if (o->method && (kind != RS_CALIB_MAG || !rs_mag_method_parse(o->method, &m))) {
    rs_cli_error(kind == RS_CALIB_MAG ? "--method must be ellipsoid, sphere or minmax (got '%s')"
                                      : "--method applies to mag only (got '%s')",
                 o->method);
    return FALSE;
  }
  if (!o->unit)
    return TRUE;
  if (kind == RS_CALIB_MAG && !isfinite(rs_mag_unit_to_uT(o->unit)) && strcmp(o->unit, "counts")) {
    rs_cli_error("--unit must be uT, nT, mT, T, gauss, mG or counts for mag (got '%s')", o->unit);
    return FALSE;
  }
  if (kind == RS_CALIB_ACCEL && strcmp(o->unit, "g") && strcmp(o->unit, "m/s2")) {
    rs_cli_error("--unit must be g or m/s2 for accel (got '%s')", o->unit);
    return FALSE;
  }
  if (kind == RS_CALIB_GYRO && strcmp(o->unit, "rad/s") && strcmp(o->unit, "dps")) {
    rs_cli_error("--unit must be rad/s or dps for gyro (got '%s')", o->unit);
    return FALSE;
  }
  return TRUE;
}

/* Where the readings came from. */
typedef struct {
  gint64 session; /* the session's id; 0 for a CSV */
  char *from;     /* the CSV's name or "session N", for the notes */
#ifdef RS_HAVE_CORE
  RsStore *store; /* the session's library */
#endif
} source;

static void source_clear(source *src) {
  g_free(src->from);
#ifdef RS_HAVE_CORE
  g_clear_object(&src->store);
#endif
}

/* The library the readings came from, NULL for a CSV (or without the core). */
static void *source_store(const source *src) {
#ifdef RS_HAVE_CORE
  return src->store;
#else
  (void)src;
  return NULL;
#endif
}

/* The readings of the kind from the CSV or the session; a session's are in
 * the body frame already, and in uT and m/s2 unless --unit says otherwise. */
static int read_readings(opts *o, rs_calib_kind kind, rs_calib_vectors *v, source *src) {
  int rc;
  if (o->input) {
    rc = read_csv(o, kind, v);
    src->from = g_strdup(o->input);
  } else {
#ifdef RS_HAVE_CORE
    if (o->axes || o->accel_axes || o->gyro_axes || o->columns) {
      rs_cli_error("--axes and --columns apply to CSV input; a session is read with its own "
                   "axis mapping");
      return RS_EXIT_USAGE;
    }
    rc = read_session(o, kind, v, &src->session, &src->store);
    src->from = g_strdup_printf("session %" G_GINT64_FORMAT, src->session);
    if (kind == RS_CALIB_MAG && !o->unit)
      o->unit = g_strdup("uT");
    if (kind == RS_CALIB_ACCEL && !o->unit)
      o->unit = g_strdup("m/s2");
#else
    rs_cli_error("--session needs the ground-station core (GLib, SQLite, libserialport), which "
                 "this build lacks; export the session to CSV and use --input");
    rc = RS_EXIT_RUNTIME;
#endif
  }
  if (rc != RS_EXIT_OK)
    return rc;
  if ((kind == RS_CALIB_ACCEL && !v->a) || (kind == RS_CALIB_GYRO && !v->g)) {
    rs_cli_error("the input has no %s readings", kind == RS_CALIB_ACCEL ? "accelerometer" : "gyro");
    return RS_EXIT_RUNTIME;
  }
  return RS_EXIT_OK;
}

/* The Earth's field where (and when) the readings were taken: --location,
 * else the session's, else $RIGSCOPE_LOCATION; at --date, else the
 * session's start, else today. *have FALSE without a location. */
static int earth_field(const opts *o, rs_cli_location *loc, rs_wmm_field *earth, gboolean *have) {
  double year = o->date ? rs_cli_decimal_year(o->date) : NAN;
  if (o->date && isnan(year)) {
    rs_cli_error("--date takes YYYY-MM-DD or a decimal year such as 2027.5, not '%s'", o->date);
    return RS_EXIT_USAGE;
  }
  double start = NAN; /* a session's date, unless --date says otherwise */
  if (!rs_cli_location_of(o->db, o->session, o->location, loc, &start))
    return RS_EXIT_USAGE;
  if (!o->date)
    year = start;
  *have = FALSE;
  if (!loc->have)
    return RS_EXIT_OK;
  if (isnan(year))
    year = rs_cli_decimal_year(NULL);
  if (!rs_cli_field_at(loc, year, earth))
    return RS_EXIT_RUNTIME;
  *have = TRUE;
  return RS_EXIT_OK;
}

/* The magnetometer's calibration, with the accelerometer's readings
 * corrected first and the fit checked against the Earth's field here. */
static int calibrate_mag(const opts *o, rs_calib_vectors *v, const source *src, rs_calib *c,
                         rs_mag_quality *q, size_t *kept) {
  rs_calib notes;
  rs_calib_init(&notes, RS_CALIB_MAG);
  int rc;
  gboolean acc_cal = calibrate_accel_readings(o, v, source_store(src), &notes, &rc);
  rs_cli_location loc = {0};
  rs_wmm_field earth;
  gboolean have_earth = FALSE;
  if (rc == RS_EXIT_OK)
    rc = earth_field(o, &loc, &earth, &have_earth);
  if (rc == RS_EXIT_OK)
    rc = fit_mag(o, v, acc_cal, have_earth ? &earth : NULL, c, q, kept);
  if (rc != RS_EXIT_OK)
    return rc;
  if (have_earth) {
    char what[200];
    rs_cli_field_describe(&loc, &earth, what, sizeof what);
    rs_calib_text_add(&c->notes,
                      "checked against the Earth's field here: %.1f \xC2\xB5T, dip "
                      "%.1f\xC2\xB0 (%s)",
                      earth.total_uT, earth.inclination_deg, what);
  } else {
    rs_calib_text_add(&c->notes, "no location (--location, $RIGSCOPE_LOCATION): the field "
                                 "checked against the Earth's range only");
  }
  for (size_t i = 0; i < notes.notes.n; i++)
    rs_calib_text_add(&c->notes, "%s", notes.notes.text[i]);
  return RS_EXIT_OK;
}

/* How the calibration's raw readings reach the body frame: through the
 * CSV's mapping, or a session's (already applied). */
static void record_mapping(const opts *o, rs_calib_kind kind, const source *src, rs_calib *c) {
  if (!o->input) {
    rs_calib_text_add(&c->notes, "readings from %s, already in the body frame", src->from);
    return;
  }
  rs_axes id = rs_axes_identity();
  const char *spec = o->axes;
  if (kind != RS_CALIB_MAG && o->accel_axes)
    spec = o->accel_axes;
  if (kind == RS_CALIB_GYRO && o->gyro_axes)
    spec = o->gyro_axes;
  rs_cli_axes_option("--axes", spec, &id, &c->axes, NULL);
}

#ifdef RS_HAVE_CORE
/* An accepted calibration stored in the session's library; FALSE when
 * storing failed (said why). */
static gboolean save_in_library(const opts *o, rs_calib_kind kind, const source *src,
                                const rs_calib *c, const rs_strbuf *js) {
  if (!c->accepted) {
    rs_cli_error("not saved: the calibration was not accepted");
    return TRUE;
  }
  g_autoptr(GError) error = NULL;
  gint64 id = rs_store_add_calibration(src->store, rs_calib_kind_name(kind), rs_strbuf_str(js),
                                       src->session, c->accepted, &error);
  if (!id) {
    rs_cli_error("%s", error->message);
    return FALSE;
  }
  if (!o->json)
    printf("  %-16s calibration %" G_GINT64_FORMAT " in %s\n", "saved as", id,
           rs_store_get_path(src->store));
  return TRUE;
}
#endif

/* The calibration printed (JSON or a summary), why it was not accepted,
 * written to --output, stored with --save; RS_EXIT_OK when accepted. */
static int report(const opts *o, rs_calib_kind kind, const source *src, const rs_calib *c,
                  const rs_mag_quality *q, const rs_accel6 *a6, size_t offered, size_t kept) {
  rs_strbuf js = RS_STRBUF_INIT;
  rs_calib_to_json(c, &js, TRUE);
  if (o->json)
    fputs(rs_strbuf_str(&js), stdout);
  else
    print_summary(c, q, a6, offered, kept, src->from);
  fflush(stdout);
  if (!c->accepted)
    for (size_t i = 0; i < c->reasons.n; i++)
      rs_cli_error("not accepted: %s", c->reasons.text[i]);
  int rc = c->accepted ? RS_EXIT_OK : RS_EXIT_RUNTIME;
  if (o->output && !rs_cli_write_file(o->output, rs_strbuf_str(&js), js.len))
    rc = RS_EXIT_RUNTIME;
#ifdef RS_HAVE_CORE
  if (o->save && src->store && !save_in_library(o, kind, src, c, &js))
    rc = RS_EXIT_RUNTIME;
#else
  (void)kind;
#endif
  rs_strbuf_free(&js);
  return rc;
}

/* Read, fit, print, save; the options are valid. */
static int run(opts *o, rs_calib_kind kind) {
  rs_calib_vectors v;
  memset(&v, 0, sizeof v);
  source src = {0};
  rs_calib c;
  rs_mag_quality q;
  memset(&q, 0, sizeof q);
  static rs_accel6 a6; /* large (stillness windows): not on the stack */
  memset(&a6, 0, sizeof a6);
  size_t kept = 0;
  int rc = read_readings(o, kind, &v, &src);
  if (rc == RS_EXIT_OK && kind == RS_CALIB_MAG)
    rc = calibrate_mag(o, &v, &src, &c, &q, &kept);
  else if (rc == RS_EXIT_OK && kind == RS_CALIB_ACCEL)
    rc = fit_accel(o, &v, &c, &a6);
  else if (rc == RS_EXIT_OK)
    rc = fit_gyro(o, &v, &c);
  size_t offered = v.n;
  rs_calib_vectors_free(&v);
  if (rc == RS_EXIT_OK) {
    record_mapping(o, kind, &src, &c);
    rc = report(o, kind, &src, &c, &q, &a6, offered, kept);
  }
  source_clear(&src);
  return rc;
}

int rs_cli_calibrate(int argc, char **argv) {
  opts o = {0};
  /* not given: calib's defaults */
  o.min_sep = NAN;
  o.per_face = o.samples = G_MININT;
  GOptionEntry entries[] = {
      {"input", 'i', 0, G_OPTION_ARG_FILENAME, &o.input,
       "CSV file of readings ('-': standard input)", "F.csv"},
      {"session", 's', 0, G_OPTION_ARG_STRING, &o.session,
       "Read a recorded session instead (a number or 'last')", "N"},
      {"db", 0, 0, G_OPTION_ARG_FILENAME, &o.db,
       "Library file (default $RIGSCOPE_DB, else $XDG_DATA_HOME/rigscope/rigscope.db)", "F"},
      {"method", 'm', 0, G_OPTION_ARG_STRING, &o.method,
       "mag: ellipsoid (default), sphere or minmax", "M"},
      {"unit", 'u', 0, G_OPTION_ARG_STRING, &o.unit,
       "Unit of the readings: mag uT, gauss, mG, nT or counts; accel g or m/s2 (default); "
       "gyro rad/s (default) or dps",
       "U"},
      {"axes", 0, 0, G_OPTION_ARG_STRING, &o.axes,
       "Sensor to body axis mapping of the CSV, e.g. x,-y,-z (default x,y,z)", "SPEC"},
      {"accel-axes", 0, 0, G_OPTION_ARG_STRING, &o.accel_axes,
       "The accelerometer's own mapping (default: --axes)", "SPEC"},
      {"gyro-axes", 0, 0, G_OPTION_ARG_STRING, &o.gyro_axes,
       "The gyro's own mapping (default: --accel-axes)", "SPEC"},
      {"columns", 0, 0, G_OPTION_ARG_STRING, &o.columns,
       "Other column names, e.g. mx=mag_x_gauss,my=mag_y_gauss,mz=mag_z_gauss", "K=NAME,..."},
      {"min-sep", 0, 0, G_OPTION_ARG_DOUBLE, &o.min_sep,
       "mag: drop readings closer than this to a kept one (default 1 % of the first)", "X"},
      {"no-thin", 0, 0, G_OPTION_ARG_NONE, &o.no_thin, "mag: keep every reading", NULL},
      {"per-face", 0, 0, G_OPTION_ARG_INT, &o.per_face,
       "accel: still readings averaged per face (default 100)", "N"},
      {"samples", 0, 0, G_OPTION_ARG_INT, &o.samples, "gyro: still readings averaged (default 200)",
       "N"},
      {"accel-calib", 0, 0, G_OPTION_ARG_FILENAME, &o.accel_calib,
       "mag: correct the accelerometer's readings first (JSON from 'calibrate accel'; a "
       "session: default the library's newest accepted)",
       "A.json"},
      {"location", 'l', 0, G_OPTION_ARG_STRING, &o.location,
       "mag: where the readings were taken, to check the field and the dip against the "
       "Earth's (default: the session's, else $RIGSCOPE_LOCATION)",
       "LAT,LON[,H]"},
      {"date", 0, 0, G_OPTION_ARG_STRING, &o.date,
       "mag: when (YYYY-MM-DD or a decimal year; default: the session's start, else today)",
       "DATE"},
      {"align", 0, 0, G_OPTION_ARG_NONE, &o.align,
       "mag: fit the magnetometer-to-accelerometer alignment even without --accel-calib", NULL},
      {"no-align", 0, 0, G_OPTION_ARG_NONE, &o.no_align, "mag: do not fit the alignment", NULL},
      {"json", 0, 0, G_OPTION_ARG_NONE, &o.json, "Print the calibration as JSON", NULL},
      {"output", 'o', 0, G_OPTION_ARG_FILENAME, &o.output, "Also write the JSON to this file",
       "C.json"},
      {"save", 0, 0, G_OPTION_ARG_NONE, &o.save,
       "Store an accepted calibration in the library (with --session)", NULL},
      {NULL}};
  gboolean ok = rs_cli_parse_options(
      &argc, &argv, "mag|accel|gyro - fit a sensor calibration", entries,
      "CSV columns are found by header name: t (optional), mx,my,mz (mag), ax,ay,az\n"
      "(accelerometer: specific force, level at rest az = -9.81 m/s2 or -1 g),\n"
      "gx,gy,gz (gyro). Vectors are in the body frame (x forward, y right, z down)\n"
      "unless --axes maps them. mag: readings in any one unit; with the accelerometer\n"
      "the field's inclination is measured too. accel: rest the rig still on each of\n"
      "its six faces in turn. gyro: leave the rig still on a table.\n"
      "The quality gates decide 'accepted'; each failure says what to do.\n"
      "Exit status: 0 accepted, 1 not accepted or bad data, 2 usage error.\n"
      "docs/calibration.md describes the JSON.");
  int rc = RS_EXIT_USAGE;
  rs_calib_kind kind = RS_CALIB_MAG;
  if (!ok) {
  } else if (argc != 2 || !rs_calib_kind_parse(argv[1], &kind)) {
    rs_cli_error(
        "calibrate needs what to calibrate: mag, accel or gyro (see 'rigscope-cli calibrate "
        "--help')");
  } else if (!o.input == !o.session) {
    rs_cli_error("calibrate needs either --input F.csv or --session N");
  } else if ((o.accel_calib || o.align || o.no_align || o.location || o.date) &&
             kind != RS_CALIB_MAG) {
    rs_cli_error("--accel-calib, --align, --no-align, --location and --date apply to calibrate "
                 "mag");
  } else if (o.align && o.no_align) {
    rs_cli_error("--align and --no-align contradict each other: give one");
  } else if (o.save && !o.session) {
    rs_cli_error("--save stores a session's calibration: use it with --session (write a file "
                 "with --output)");
  } else if (!rs_cli_check_count("--samples", o.samples, o.samples != G_MININT) ||
             !rs_cli_check_count("--per-face", o.per_face, o.per_face != G_MININT) ||
             !rs_cli_check_db(o.db)) {
  } else if (!isnan(o.min_sep) && !(o.min_sep > 0 && isfinite(o.min_sep))) {
    rs_cli_error("--min-sep takes a distance greater than 0 in the readings' unit, not %g "
                 "(--no-thin keeps every reading)",
                 o.min_sep);
  } else if (valid_for(&o, kind)) {
    rc = run(&o, kind);
  }
  opts_clear(&o);
  return rc;
}
