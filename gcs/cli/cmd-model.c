/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rigscope-cli model: run an attitude estimator over a CSV or a recorded
 * session, write its attitude, report the residuals against the measured
 * attitude and a truth; or make synthetic data with truth. The work is
 * gcs/model's; this reads and writes the files. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "calib-input.h"
#include "cli-location.h"
#include "cli.h"
#include "rs_airframe.h"
#include "rs_calib_json.h"
#include "rs_model_io.h"
#include "rs_model_run.h"
#include "rs_maths.h"
#include "rs_synth.h"
#ifdef RS_HAVE_CORE
#include "cli-store.h"
#include "rs-session-input.h"
#endif

static gboolean write_text(const char *path, const rs_strbuf *b) {
  if (!rs_strbuf_ok(b)) {
    rs_cli_error("out of memory writing %s", path);
    return FALSE;
  }
  return rs_cli_write_file(path, b->data, b->len);
}

static void print_summary(FILE *to, const char *name, const char *what,
                          const rs_residual_summary *s) {
  static const char *const axis[3] = {"roll", "pitch", "yaw"};
  fprintf(to, "%s %s (%zu samples), deg:\n           rms      max  drift/min\n", name, what,
          s->n_total);
  for (int k = 0; k < 3; k++)
    fprintf(to, "  %-5s %8.3f %8.3f %+10.3f\n", axis[k], s->rms_deg[k], s->max_deg[k],
            s->drift_deg_min[k]);
  fprintf(to, "  total %8.3f rms (heading %.3f, inclination %.3f)\n", s->total_rms_deg,
          s->heading_rms_deg, s->inclination_rms_deg);
}

#ifdef RS_HAVE_CORE
/* A session as the estimators' input (the core's conversion, which the
 * GUI's Model page uses too), with the library's accepted calibrations. */
static int read_session(const char *db, const char *which, gboolean use_calib, rs_model_input *in,
                        double *clock_offset) {
  g_autoptr(GError) error = NULL;
  gint64 id;
  int rc;
  g_autoptr(RsStore) store = rs_cli_open_session(db, which, RS_STORE_OPEN_READ_ONLY, &id, &rc);
  if (!store)
    return rc;
  RsEstCalibs calibs;
  if (use_calib && !rs_est_calibs_from_store(store, &calibs, &error)) {
    rs_cli_error("%s (--no-calib skips it)", error->message);
    return RS_EXIT_RUNTIME;
  }
  if (!rs_session_est_input(store, id, use_calib ? &calibs : NULL, in, clock_offset, &error)) {
    rs_cli_error("%s", error->message);
    return RS_EXIT_RUNTIME;
  }
  static const rs_calib_kind order[3] = {RS_CALIB_GYRO, RS_CALIB_ACCEL, RS_CALIB_MAG};
  static const char *const names[3] = {"mag", "accel", "gyro"};
  for (int k = 0; use_calib && k < 3; k++)
    if (calibs.have[order[k]])
      fprintf(stderr, "applied the library's %s calibration %" G_GINT64_FORMAT "\n",
              names[order[k]], calibs.id[order[k]]);
  return RS_EXIT_OK;
}
#endif

static int simulate(const char *kind_name, double seconds, guint64 seed, const char *airframe,
                    const char *out, const char *truth_out) {
  rs_motion_kind kind;
  if (!rs_motion_kind_parse(kind_name, &kind)) {
    rs_cli_error("--simulate takes tumble, flight or still, not '%s'", kind_name);
    return RS_EXIT_USAGE;
  }
  if (!out || !(seconds > 0) || seconds > 24 * 3600) {
    rs_cli_error("--simulate needs --out F.csv and --seconds between 0 and 86400");
    return RS_EXIT_USAGE;
  }
  rs_airframe af;
  if (airframe) {
    g_autofree char *text = NULL;
    gsize len;
    rs_error err;
    if (!rs_cli_read_file(airframe, &text, &len))
      return RS_EXIT_RUNTIME;
    if (!rs_airframe_from_json(text, len, &af, NULL, &err)) {
      rs_cli_error("%s: %s", airframe, err.message);
      return RS_EXIT_RUNTIME;
    }
  }
  rs_sensor_params p;
  rs_sensor_params_default(&p);
  p.seed = (unsigned long)seed;
  size_t cap = (size_t)(seconds * p.rate) + 2;
  g_autofree rs_est_sample *s = g_try_new(rs_est_sample, cap);
  g_autofree rs_truth_sample *tr = g_try_new(rs_truth_sample, cap);
  if (!s || !tr) {
    rs_cli_error("out of memory for %.0f s of samples", seconds);
    return RS_EXIT_RUNTIME;
  }
  size_t n = rs_synth_run(kind, &p, airframe ? &af : NULL, seconds, s, tr, cap);
  rs_strbuf b = RS_STRBUF_INIT;
  rs_model_samples_csv(&b, s, n);
  gboolean ok = write_text(out, &b);
  rs_strbuf_clear(&b);
  if (ok && truth_out) {
    rs_model_truth_csv(&b, tr, n);
    ok = write_text(truth_out, &b);
  }
  rs_strbuf_free(&b);
  if (ok && !rs_cli_names_stdout(out))
    printf("%zu sample sets of %s (%.0f s) written to %s%s%s\n", n, kind_name, seconds, out,
           truth_out ? ", truth to " : "", truth_out ? truth_out : "");
  return ok ? RS_EXIT_OK : RS_EXIT_RUNTIME;
}

static int airframe_summary(const char *path) {
  g_autofree char *text = NULL;
  gsize len;
  rs_error err;
  if (!rs_cli_read_file(path, &text, &len))
    return RS_EXIT_RUNTIME;
  rs_airframe af;
  unsigned absent;
  if (!rs_airframe_from_json(text, len, &af, &absent, &err)) {
    rs_cli_error("%s: %s", path, err.message);
    return RS_EXIT_RUNTIME;
  }
  g_autofree char *name = rs_cli_printable(af.name);
  printf("airframe \"%s\": %d rotors (%s), mass %.4g kg, J %.4g %.4g %.4g kg m^2\n", name,
         af.n_rotors, rs_airframe_frame_name(af.frame), af.mass, af.J[0], af.J[1], af.J[2]);
  printf("  hover: %.2f rad/s per rotor, throttle %.4f\n", rs_airframe_hover_speed(&af),
         rs_airframe_hover_throttle(&af));
  unsigned defaulted = rs_airframe_defaulted_keys(absent);
  for (int k = 0; rs_airframe_json_keys[k]; k++)
    if (defaulted & (1u << k))
      printf("  %s not in the file: the lesson's default\n", rs_airframe_json_keys[k]);
  return RS_EXIT_OK;
}

typedef struct {
  char *input, *out, *filter, *truth, *axes, *session, *db, *truth_frame, *sim;
  char *airframe, *truth_out, *truth_shift, *location, *date;
  char **calibs;
  gboolean no_calib, madgwick_xio, force, json;
  double decl_deg, skip, seconds, beta, kp, ki;
  gint64 seed;
} opts;

static void opts_clear(opts *o) {
  g_free(o->input);
  g_free(o->out);
  g_free(o->filter);
  g_free(o->truth);
  g_free(o->axes);
  g_free(o->session);
  g_free(o->db);
  g_free(o->truth_frame);
  g_free(o->sim);
  g_free(o->airframe);
  g_free(o->truth_out);
  g_free(o->truth_shift);
  g_free(o->location);
  g_free(o->date);
  g_strfreev(o->calibs);
}

static gboolean parse_options(int *argc, char ***argv, opts *o) {
  GOptionEntry entries[] = {
      {"input", 'i', 0, G_OPTION_ARG_FILENAME, &o->input,
       "samples CSV (t, gx.., ax.., mx..; see --help)", "F.csv"},
      {"session", 's', 0, G_OPTION_ARG_STRING, &o->session,
       "a recorded session instead ('last' or a number)", "N"},
      {"db", 0, 0, G_OPTION_ARG_FILENAME, &o->db,
       "session library (default $RIGSCOPE_DB, else XDG data)", "F"},
      {"out", 'o', 0, G_OPTION_ARG_FILENAME, &o->out,
       "attitude CSV to write ('-': standard output)", "O.csv"},
      {"filter", 'f', 0, G_OPTION_ARG_STRING, &o->filter,
       "strapdown, accmag, mahony, madgwick, robust (default), offline (the whole recording) or "
       "all",
       "NAME"},
      {"json", 'j', 0, G_OPTION_ARG_NONE, &o->json, "print the residual summary as JSON", NULL},
      {"truth", 't', 0, G_OPTION_ARG_FILENAME, &o->truth,
       "truth CSV (t, qw,qx,qy,qz) to compare with", "T.csv"},
      {"truth-frame", 0, 0, G_OPTION_ARG_STRING, &o->truth_frame,
       "the truth's earth frame: ned (default) or enu (BROAD)", "F"},
      {"declination-deg", 0, 0, G_OPTION_ARG_DOUBLE, &o->decl_deg,
       "magnetic declination, east positive, to compare with a true-north truth (default: the "
       "World Magnetic Model's at the location)",
       "D"},
      {"location", 'l', 0, G_OPTION_ARG_STRING, &o->location,
       "where the rig was (default: the session's, else $RIGSCOPE_LOCATION)", "LAT,LON[,H]"},
      {"date", 0, 0, G_OPTION_ARG_STRING, &o->date,
       "when, for the declination: YYYY-MM-DD or a decimal year (default: the session's start, "
       "else today)",
       "DATE"},
      {"truth-shift", 0, 0, G_OPTION_ARG_STRING, &o->truth_shift,
       "the truth's time of sample time t is t + S; 'auto': a session's rig uptime, else found "
       "from the gyro",
       "S|auto"},
      {"skip", 0, 0, G_OPTION_ARG_DOUBLE, &o->skip, "seconds at the start not scored", "S"},
      {"beta", 0, 0, G_OPTION_ARG_DOUBLE, &o->beta,
       "Madgwick's gain (default 0.12 rad/s, BROAD's TAGP)", "B"},
      {"madgwick-xio", 0, 0, G_OPTION_ARG_NONE, &o->madgwick_xio,
       "Madgwick with the x-io code's half-strength field reference (BROAD's published figures; "
       "docs/model.md)",
       NULL},
      {"kp", 0, 0, G_OPTION_ARG_DOUBLE, &o->kp, "Mahony's proportional gain (default 0.74)", "K"},
      {"ki", 0, 0, G_OPTION_ARG_DOUBLE, &o->ki, "Mahony's integral gain (default 0.0012)", "K"},
      {"axes", 'a', 0, G_OPTION_ARG_STRING, &o->axes,
       "axis mapping applied to the CSV's vectors (e.g. x,-y,-z)", "MAP"},
      {"calib", 'c', 0, G_OPTION_ARG_FILENAME_ARRAY, &o->calibs,
       "apply a calibration from 'calibrate' (mag, accel or gyro; repeat)", "C.json"},
      {"no-calib", 0, 0, G_OPTION_ARG_NONE, &o->no_calib,
       "with --session: do not apply the library's calibrations", NULL},
      {"force", 0, 0, G_OPTION_ARG_NONE, &o->force,
       "apply a --calib that was not accepted when fitted", NULL},
      {"simulate", 0, 0, G_OPTION_ARG_STRING, &o->sim,
       "write synthetic samples instead: tumble, flight or still", "KIND"},
      {"seconds", 0, 0, G_OPTION_ARG_DOUBLE, &o->seconds, "length of --simulate (default 60)", "S"},
      {"seed", 0, 0, G_OPTION_ARG_INT64, &o->seed, "noise seed of --simulate (default 1)", "N"},
      {"truth-out", 0, 0, G_OPTION_ARG_FILENAME, &o->truth_out, "where --simulate writes its truth",
       "T.csv"},
      {"airframe", 0, 0, G_OPTION_ARG_FILENAME, &o->airframe,
       "airframe file (docs/model.md): the one --simulate flight flies; alone: print its hover "
       "point",
       "A.json"},
      {NULL},
  };
  return rs_cli_parse_options(
      argc, argv, "- attitude estimation and the multicopter model", entries,
      "Input CSV columns by header name, any order, others ignored: t [s]; gx,gy,gz [rad/s]\n"
      "and/or dtheta_x,dtheta_y,dtheta_z [rad] with dt [s]; ax,ay,az [m/s^2, specific force];\n"
      "mx,my,mz [uT, calibrated; empty where no field sample]. BROAD's column names work too.\n"
      "Output: t,qw,qx,qy,qz,roll_deg,pitch_deg,yaw_deg; q rotates body vectors into NED\n"
      "with north the magnetic field's horizontal direction.\n"
      "Residuals: against the attitude the accelerometer and magnetometer measure alone,\n"
      "and against --truth when given (BROAD: --truth the trial itself --truth-frame enu).\n"
      "docs/model.md describes the estimators and the airframe file.\n"
      "Exit status: 0 done, 1 bad input, 2 usage error.");
}

/* What the checked options choose. */
typedef struct {
  rs_est_kind kind; /* the estimator whose attitude --out writes */
  bool all;         /* run every estimator */
  bool enu;         /* the truth's earth frame is ENU */
  rs_axes map;      /* applied to the input CSV's vectors */
} choice;

/* The options of an estimation run, checked together; the exit status. */
static int check_options(const opts *o, choice *ch) {
  if (!o->input == !o->session) {
    rs_cli_error(
        "model needs one of --input F.csv or --session N (see 'rigscope-cli model --help')");
    return RS_EXIT_USAGE;
  }
  if (o->out && o->json && rs_cli_names_stdout(o->out)) {
    rs_cli_error("--out - and --json both want standard output: write the CSV to a file");
    return RS_EXIT_USAGE;
  }
  if ((!isnan(o->beta) && !(o->beta >= 0)) || (!isnan(o->kp) && !(o->kp >= 0)) ||
      (!isnan(o->ki) && !(o->ki >= 0))) {
    rs_cli_error("--beta, --kp and --ki must not be negative");
    return RS_EXIT_USAGE;
  }
  if (!rs_cli_check_declination("--declination-deg", o->decl_deg) ||
      !rs_cli_check_range("--skip", o->skip, 0, 86400.0, "seconds"))
    return RS_EXIT_USAGE;
  ch->all = o->filter && !strcmp(o->filter, "all");
  ch->kind = RS_EST_ROBUST;
  if (o->filter && !ch->all && !rs_est_kind_parse(o->filter, &ch->kind)) {
    rs_cli_error("unknown filter '%s': strapdown, accmag, mahony, madgwick, robust, offline or all",
                 o->filter);
    return RS_EXIT_USAGE;
  }
  ch->enu = false;
  if (o->truth_frame) {
    if (!strcmp(o->truth_frame, "enu"))
      ch->enu = true;
    else if (strcmp(o->truth_frame, "ned")) {
      rs_cli_error("--truth-frame is ned or enu, not '%s'", o->truth_frame);
      return RS_EXIT_USAGE;
    }
  }
  ch->map = rs_axes_identity();
  if (o->axes) {
    rs_error err;
    if (!rs_axes_parse(o->axes, &ch->map, &err)) {
      rs_cli_error("%s", err.message);
      return RS_EXIT_USAGE;
    }
    if (o->session) {
      rs_cli_error("--axes applies to --input; a session has its own mapping "
                   "('sessions --set-axes')");
      return RS_EXIT_USAGE;
    }
  }
  return RS_EXIT_OK;
}

/* The samples from the CSV or the session; a session's rig clock at t = 0
 * (from its STATUS) in *clock_offset. */
static int read_input(const opts *o, const rs_axes *map, rs_model_input *in, double *clock_offset) {
  if (o->input) {
    g_autofree char *text = NULL;
    gsize len;
    rs_error err;
    if (!rs_cli_read_file(o->input, &text, &len))
      return RS_EXIT_RUNTIME;
    if (!rs_model_input_parse(text, len, map, in, &err)) {
      rs_cli_error("%s: %s", o->input, err.message);
      return RS_EXIT_RUNTIME;
    }
    return RS_EXIT_OK;
  }
#ifdef RS_HAVE_CORE
  return read_session(o->db, o->session, !o->no_calib && !o->calibs, in, clock_offset);
#else
  (void)clock_offset;
  rs_cli_error("--session needs the ground-station core, which this build lacks");
  return RS_EXIT_RUNTIME;
#endif
}

/* Each --calib checked (one of each kind, accepted unless --force) and applied. */
static int apply_calibs(const opts *o, rs_model_input *in) {
  const char *calib_of_kind[3] = {NULL, NULL, NULL};
  for (size_t i = 0; o->calibs && o->calibs[i]; i++) {
    rs_calib c;
    int rc = rs_cli_read_calib(o->calibs[i], -1, &c)
                 ? rs_cli_calib_check(o->calibs[i], &c, o->force, calib_of_kind)
                 : RS_EXIT_RUNTIME;
    if (rc != RS_EXIT_OK)
      return rc;
    rs_model_input_calibrate(in, &c);
  }
  return RS_EXIT_OK;
}

static int read_truth(const opts *o, bool enu, rs_model_truth *tr) {
  if (!o->truth)
    return RS_EXIT_OK;
  g_autofree char *text = NULL;
  gsize len;
  rs_error err;
  if (!rs_cli_read_file(o->truth, &text, &len))
    return RS_EXIT_RUNTIME;
  if (!rs_model_truth_parse(text, len, enu, tr, &err)) {
    rs_cli_error("%s: %s", o->truth, err.message);
    return RS_EXIT_RUNTIME;
  }
  return RS_EXIT_OK;
}

/* The estimators' gains and the start not scored, from the options. */
static void run_options(const opts *o, rs_model_run_opts *ro) {
  rs_model_run_opts_default(ro);
  if (!isnan(o->beta))
    ro->params.madgwick_beta = o->beta;
  ro->params.madgwick_xio = o->madgwick_xio;
  if (!isnan(o->kp))
    ro->params.mahony_kp = o->kp;
  if (!isnan(o->ki))
    ro->params.mahony_ki = o->ki;
  ro->skip = o->skip;
}

/* The declination: --declination-deg, else the World Magnetic Model's where
 * and when the rig was (true north), else 0 (magnetic north). */
static int declination(const opts *o, rs_model_run_opts *ro) {
  double decl_deg = o->decl_deg;
  if (isnan(decl_deg)) {
    rs_cli_location loc;
    double year = NAN;
    if (!rs_cli_location_of(o->db, o->session, o->location, &loc, &year))
      return RS_EXIT_USAGE;
    if (o->date)
      year = rs_cli_decimal_year(o->date);
    else if (isnan(year))
      year = rs_cli_decimal_year(NULL);
    if (isnan(year)) {
      rs_cli_error("--date takes YYYY-MM-DD or a decimal year such as 2027.5, not '%s'", o->date);
      return RS_EXIT_USAGE;
    }
    decl_deg = 0;
    if (loc.have) {
      rs_wmm_field fld;
      if (!rs_cli_field_at(&loc, year, &fld))
        return RS_EXIT_RUNTIME;
      char what[200];
      rs_cli_field_describe(&loc, &fld, what, sizeof what);
      decl_deg = fld.declination_deg;
      if (o->truth)
        rs_cli_error("note: the truth compared in true north: declination %+.2f deg (%s)", decl_deg,
                     what);
    } else if (o->truth) {
      rs_cli_error("note: no location: the estimates stay in magnetic north against the truth "
                   "(give --location, $RIGSCOPE_LOCATION or --declination-deg)");
    }
  }
  ro->declination = decl_deg * RS_DEG;
  return RS_EXIT_OK;
}

/* The truth's time offset: seconds given, or 'auto': a session's rig
 * uptime, else lined up with the gyro. */
static int truth_shift(const opts *o, const rs_model_input *in, const rs_model_truth *tr,
                       double clock_offset, rs_model_run_opts *ro) {
  if (!o->truth_shift || !o->truth)
    return RS_EXIT_OK;
  FILE *to = o->json ? stderr : stdout;
  if (!strcmp(o->truth_shift, "auto") && isfinite(clock_offset)) {
    ro->truth_shift = clock_offset;
    fprintf(to, "truth shifted by %+.3f s (the rig's uptime)\n", ro->truth_shift);
  } else if (!strcmp(o->truth_shift, "auto")) {
    if (!rs_model_truth_align(in, tr, 10.0, &ro->truth_shift)) {
      rs_cli_error("could not line the truth up with the gyro (too little rotation, or no "
                   "overlap within 10 s): give --truth-shift S");
      return RS_EXIT_RUNTIME;
    }
    fprintf(to, "truth shifted by %+.3f s (from the gyro)\n", ro->truth_shift);
  } else {
    char *end;
    ro->truth_shift = g_ascii_strtod(o->truth_shift, &end);
    if (*end || !isfinite(ro->truth_shift)) {
      rs_cli_error("--truth-shift takes seconds or 'auto', not '%s'", o->truth_shift);
      return RS_EXIT_USAGE;
    }
  }
  return RS_EXIT_OK;
}

/* The chosen estimator, or all of them, over the input: *nres results; only
 * the one --out writes keeps its attitude. */
static int run_estimators(const opts *o, const choice *ch, const rs_model_input *in,
                          const rs_model_truth *tr, const rs_model_run_opts *ro,
                          rs_model_result *res, size_t *nres) {
  int first = ch->all ? 0 : (int)ch->kind, end = ch->all ? RS_EST_COUNT : (int)ch->kind + 1;
  for (int k = first; k < end; k++) {
    bool keep = o->out && k == (int)ch->kind;
    if (!rs_model_run(in, o->truth ? tr : NULL, (rs_est_kind)k, ro, keep, &res[*nres])) {
      rs_cli_error("out of memory running %s", rs_est_name((rs_est_kind)k));
      return RS_EXIT_RUNTIME;
    }
    ++*nres;
  }
  return RS_EXIT_OK;
}

static int write_attitude(const char *out, const rs_model_input *in, const rs_model_result *res,
                          size_t nres) {
  const rs_model_result *r = NULL;
  for (size_t i = 0; i < nres; i++)
    if (res[i].q)
      r = &res[i];
  rs_strbuf b = RS_STRBUF_INIT;
  rs_model_output_header(&b);
  for (size_t i = 0; r && i < in->n; i++)
    rs_model_output_row(&b, in->s[i].t, r->q[i]);
  int rc = write_text(out, &b) ? RS_EXIT_OK : RS_EXIT_RUNTIME;
  rs_strbuf_free(&b);
  return rc;
}

/* The residuals, as JSON or as tables (on standard error when the attitude
 * went to standard output). */
static int report(const opts *o, const rs_model_input *in, const rs_model_result *res,
                  size_t nres) {
  if (o->json) {
    rs_strbuf b = RS_STRBUF_INIT;
    int rc = RS_EXIT_OK;
    if (!rs_model_report_json(&b, o->input ? o->input : o->session, in, res, nres)) {
      rs_cli_error("out of memory writing the report");
      rc = RS_EXIT_RUNTIME;
    } else {
      fputs(rs_strbuf_str(&b), stdout);
    }
    rs_strbuf_free(&b);
    return rc;
  }
  FILE *to = o->out && rs_cli_names_stdout(o->out) ? stderr : stdout;
  fprintf(to, "%zu sample sets over %.1f s (%zu with a field sample)\n", in->n,
          in->s[in->n - 1].t - in->s[0].t, in->n_mag);
  for (size_t i = 0; i < nres; i++) {
    const char *name = rs_est_name(res[i].kind);
    print_summary(to, name, "vs measured", &res[i].vs_measured);
    if (res[i].has_truth)
      print_summary(to, name, "vs truth", &res[i].vs_truth);
  }
  if (o->truth && nres && res[0].vs_truth.n_total == 0)
    fprintf(to, "warning: no sample fell inside the truth's time span (check its t column "
                "and --skip)\n");
  return RS_EXIT_OK;
}

/* Read, run, write and report; the options are checked. */
static int estimate(const opts *o, const choice *ch) {
  rs_model_input in = {0};
  rs_model_truth tr = {0};
  rs_model_result res[RS_EST_COUNT];
  size_t nres = 0;
  double clock_offset = NAN;
  rs_model_run_opts ro;
  run_options(o, &ro);
  int rc = read_input(o, &ch->map, &in, &clock_offset);
  if (rc == RS_EXIT_OK)
    rc = apply_calibs(o, &in);
  if (rc == RS_EXIT_OK)
    rc = read_truth(o, ch->enu, &tr);
  if (rc == RS_EXIT_OK)
    rc = declination(o, &ro);
  if (rc == RS_EXIT_OK)
    rc = truth_shift(o, &in, &tr, clock_offset, &ro);
  if (rc == RS_EXIT_OK)
    rc = run_estimators(o, ch, &in, &tr, &ro, res, &nres);
  if (rc == RS_EXIT_OK && o->out)
    rc = write_attitude(o->out, &in, res, nres);
  if (rc == RS_EXIT_OK)
    rc = report(o, &in, res, nres);
  for (size_t i = 0; i < nres; i++)
    rs_model_result_free(&res[i]);
  rs_model_truth_free(&tr);
  rs_model_input_free(&in);
  return rc;
}

int rs_cli_model(int argc, char **argv) {
  opts o = {.decl_deg = NAN, .seconds = 60.0, .beta = NAN, .kp = NAN, .ki = NAN, .seed = 1};
  int rc;
  choice ch;
  if (!parse_options(&argc, &argv, &o) || !rs_cli_no_arguments(argc, argv) ||
      !rs_cli_check_db(o.db))
    rc = RS_EXIT_USAGE;
  else if (o.sim)
    rc = simulate(o.sim, o.seconds, (guint64)o.seed, o.airframe, o.out, o.truth_out);
  else if (o.airframe && !o.input && !o.session)
    rc = airframe_summary(o.airframe);
  else if ((rc = check_options(&o, &ch)) == RS_EXIT_OK)
    rc = estimate(&o, &ch);
  opts_clear(&o);
  return rc;
}
