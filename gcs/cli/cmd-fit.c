/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rigscope-cli fit motor: propulsion parameters from a motor-test CSV
 * (the fits are gcs/airframe's; this reads the file and prints). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "rs_af_io.h"
#include "rs_af_motor.h"

/* "1.148e+03 ± 0.9" with the error's digits */
static void print_param(const rs_af_fit *f, size_t j) {
  printf("%s = %.6g", f->name[j], f->value[j]);
  if (isfinite(f->se[j]) && f->se[j] > 0.0)
    printf(" ± %.2g", f->se[j]);
  printf(" %s", f->unit[j]);
}

static void print_throttle(double sigma, rs_af_throttle_unit u) {
  double v = rs_af_throttle_from_fraction(sigma, u);
  switch (u) {
  case RS_AF_THROTTLE_PERCENT: printf("%.4g %%", v); break;
  case RS_AF_THROTTLE_US: printf("%.4g us", v); break;
  default: printf("%.4g", v); break;
  }
}

static void print_run(const rs_af_fit_run *r, rs_af_throttle_unit u) {
  printf("%-12s ", rs_af_fit_kind_name(r->kind));
  if (r->skipped) {
    printf("skipped: %s\n", r->reason);
    return;
  }
  if (r->status != RS_AF_OK) {
    printf("failed (the reason is on stderr)\n");
    return;
  }
  const rs_af_fit *f = &r->fit;
  for (size_t j = 0; j < f->nparams; j++) {
    printf(j ? ", " : "");
    print_param(f, j);
  }
  printf("\n%-12s R² %.6f, RMS %.4g, %zu points, %zu %s, throttle ", "", f->r2, f->rms, f->npoints,
         f->levels, f->kind == RS_AF_FIT_STEP ? "steps" : "levels");
  print_throttle(f->low, u);
  printf(" .. ");
  print_throttle(f->high, u);
  printf("\n");
  if (f->note[0])
    printf("%-12s note: %s\n", "", f->note);
}

typedef struct {
  char *input, *out, *unit, *lever;
  char **kinds;
  gboolean json, points, quadratic, no_delay;
  double low, high, settle, min_step, torque_arm, level_tol;
} opts;

static void opts_clear(opts *o) {
  g_free(o->input);
  g_free(o->out);
  g_free(o->unit);
  g_free(o->lever);
  g_strfreev(o->kinds);
}

static gboolean parse_options(int *argc, char ***argv, opts *o) {
  GOptionEntry entries[] = {
      {"input", 'i', 0, G_OPTION_ARG_FILENAME, &o->input,
       "motor-test log (CSV: t, throttle, rpm or omega, [thrust|thrust_g], [torque|torque_g])",
       "F.csv"},
      {"kind", 'k', 0, G_OPTION_ARG_STRING_ARRAY, &o->kinds,
       "fit only these (repeat or comma-separate): speed, thrust, torque, step, speed_duty, "
       "thrust_duty",
       "KIND"},
      {"json", 0, 0, G_OPTION_ARG_NONE, &o->json,
       "print the fits as JSON (the file 'airframe --fit' reads)", NULL},
      {"out", 'o', 0, G_OPTION_ARG_FILENAME, &o->out, "also write the fits JSON to this file",
       "FITS.json"},
      {"points", 0, 0, G_OPTION_ARG_NONE, &o->points, "include each fit's data points in the JSON",
       NULL},
      {"low", 0, 0, G_OPTION_ARG_DOUBLE, &o->low,
       "low throttle cut-off, in the log's throttle unit (default: lowest non-zero level)", "X"},
      {"high", 0, 0, G_OPTION_ARG_DOUBLE, &o->high,
       "high throttle cut-off (default: highest level)", "Y"},
      {"settle", 0, 0, G_OPTION_ARG_DOUBLE, &o->settle,
       "seconds after each throttle change left out of steady fits (default 0.5)", "S"},
      {"throttle-unit", 0, 0, G_OPTION_ARG_STRING, &o->unit,
       "fraction, percent or us (default: detected)", "U"},
      {"thrust-lever", 0, 0, G_OPTION_ARG_STRING, &o->lever,
       "thrust rig lever for thrust_g: b (pin to scale) and h (pin to motor axis) in metres",
       "B,H"},
      {"torque-arm", 0, 0, G_OPTION_ARG_DOUBLE, &o->torque_arm,
       "torque rig lever arm L in metres for torque_g", "L"},
      {"quadratic", 0, 0, G_OPTION_ARG_NONE, &o->quadratic,
       "also fit the quadratic duty curves (seed 004)", NULL},
      {"no-delay", 0, 0, G_OPTION_ARG_NONE, &o->no_delay, "no dead time in the step fit", NULL},
      {"min-step", 0, 0, G_OPTION_ARG_DOUBLE, &o->min_step,
       "smallest throttle step the step fit uses, in the log's unit (default 5 %)", "X"},
      {"level-tol", 0, 0, G_OPTION_ARG_DOUBLE, &o->level_tol,
       "throttle change still counted as the same level, in the log's unit (default 0.2 %)", "X"},
      {NULL},
  };
  return rs_cli_parse_options(
      argc, argv, "motor - fit propulsion parameters from a motor-test log", entries,
      "Fits: speed (C_R, omega_b: omega = C_R sigma + omega_b), thrust (c_T: T = c_T omega^2),\n"
      "torque (c_M), step (T_m, first-order response with dead time), and with --quadratic\n"
      "the duty curves a u^2 + b u + c of the throttle as logged. Without --kind, every fit\n"
      "the log's columns support. Exit status: 0 all fits done, 1 a fit or the input failed,\n"
      "2 usage error.");
}

/* How to read the log: its throttle unit and the rig's levers. */
static int csv_options(const opts *o, rs_af_csv_options *copt) {
  rs_af_csv_options_init(copt);
  if (o->unit && !rs_af_throttle_unit_parse(o->unit, &copt->throttle_unit)) {
    rs_cli_error("--throttle-unit must be fraction, percent or us, not '%s'", o->unit);
    return RS_EXIT_USAGE;
  }
  if (o->lever) {
    char *end = NULL;
    copt->thrust_b = g_ascii_strtod(o->lever, &end);
    if (!end || *end != ',' || (copt->thrust_h = g_ascii_strtod(end + 1, &end), *end)) {
      rs_cli_error("--thrust-lever takes two lengths in metres, B,H (e.g. 0.1,0.2)");
      return RS_EXIT_USAGE;
    }
  }
  copt->torque_arm = o->torque_arm;
  return RS_EXIT_OK;
}

/* The fits --kind asks for (repeated or comma-separated): *nwant of them. */
static int wanted_kinds(const opts *o, rs_af_fit_kind *want, size_t cap, size_t *nwant) {
  *nwant = 0;
  for (size_t i = 0; o->kinds && o->kinds[i]; i++) {
    g_auto(GStrv) parts = g_strsplit(o->kinds[i], ",", -1);
    for (size_t j = 0; parts[j]; j++) {
      rs_af_fit_kind k;
      if (!rs_af_fit_kind_parse(g_strstrip(parts[j]), &k)) {
        rs_cli_error("unknown --kind '%s': speed, thrust, torque, step, speed_duty or thrust_duty",
                     parts[j]);
        return RS_EXIT_USAGE;
      }
      if (*nwant < cap)
        want[(*nwant)++] = k;
    }
  }
  return RS_EXIT_OK;
}

static int read_log(const char *input, const rs_af_csv_options *copt, rs_af_motor_data *data) {
  g_autofree char *text = NULL;
  gsize len = 0;
  if (!rs_cli_read_file(input, &text, &len))
    return RS_EXIT_RUNTIME;
  rs_error err;
  if (rs_af_motor_csv_parse(text, len, copt, data, &err) != RS_AF_OK) {
    rs_cli_error("%s: %s", input, err.message);
    rs_af_motor_data_free(data);
    return RS_EXIT_RUNTIME;
  }
  return RS_EXIT_OK;
}

/* The fits' options, the throttles given in the log's unit u as fractions. */
static void fit_options(const opts *o, rs_af_throttle_unit u, rs_af_motor_options *opt) {
  rs_af_motor_options_init(opt);
  opt->low = isnan(o->low) ? NAN : rs_af_throttle_to_fraction(o->low, u);
  opt->high = isnan(o->high) ? NAN : rs_af_throttle_to_fraction(o->high, u);
  opt->settle_s = o->settle;
  opt->quadratic = o->quadratic;
  opt->fit_delay = !o->no_delay;
  opt->min_step = isnan(o->min_step) ? NAN : rs_af_throttle_span_to_fraction(o->min_step, u);
  opt->level_tol = isnan(o->level_tol) ? NAN : rs_af_throttle_span_to_fraction(o->level_tol, u);
}

static gboolean run_failed(const rs_af_fit_run *r) { return r->status != RS_AF_OK && !r->skipped; }

/* The fits as JSON, to standard output with --json and to --out. */
static int write_json(const opts *o, const rs_af_motor_data *data, const rs_af_fit_run *runs,
                      size_t nrun) {
  int rc = RS_EXIT_OK;
  rs_af_fit_entry entries_out[RS_AF_FIT_KINDS];
  for (size_t i = 0; i < nrun; i++)
    entries_out[i] = (rs_af_fit_entry){runs[i].kind, runs[i].status ? NULL : &runs[i].fit,
                                       runs[i].status ? runs[i].reason : NULL};
  rs_strbuf js = RS_STRBUF_INIT;
  rs_af_fits_meta meta = {o->input, data->throttle_unit, o->points};
  if (!rs_af_fits_write(&js, entries_out, nrun, &meta)) {
    rs_cli_error("out of memory writing the fits");
    rc = RS_EXIT_RUNTIME;
  }
  if (o->out && js.data && !rs_cli_write_file(o->out, js.data, js.len))
    rc = RS_EXIT_RUNTIME;
  if (o->json)
    fputs(rs_strbuf_str(&js), stdout);
  rs_strbuf_free(&js);
  return rc;
}

static void print_text(const char *input, const rs_af_motor_data *data, const rs_af_fit_run *runs,
                       size_t nrun) {
  rs_af_throttle_unit u = data->throttle_unit;
  printf("%s: %zu rows, throttle in %s, speed from %s", input, data->log.n,
         rs_af_throttle_unit_name(u), data->speed_column);
  if (data->thrust_column)
    printf(", thrust from %s", data->thrust_column);
  if (data->torque_column)
    printf(", torque from %s", data->torque_column);
  printf("\n");
  for (size_t i = 0; i < nrun; i++)
    print_run(&runs[i], u);
}

/* Read, fit and report; the options are checked. */
static int fit_motor(const opts *o, const rs_af_csv_options *copt, const rs_af_fit_kind *want,
                     size_t nwant) {
  rs_af_motor_data data;
  int rc = read_log(o->input, copt, &data);
  if (rc != RS_EXIT_OK)
    return rc;
  rs_af_motor_options opt;
  fit_options(o, data.throttle_unit, &opt);
  rs_af_fit_run runs[RS_AF_FIT_KINDS];
  size_t nrun = rs_af_motor_fit_many(&data.log, want, nwant, &opt, runs);
  for (size_t i = 0; i < nrun; i++)
    if (run_failed(&runs[i]))
      rc = RS_EXIT_RUNTIME;
  if ((o->json || o->out) && write_json(o, &data, runs, nrun) != RS_EXIT_OK)
    rc = RS_EXIT_RUNTIME;
  if (!o->json)
    print_text(o->input, &data, runs, nrun);
  for (size_t i = 0; i < nrun; i++)
    if (run_failed(&runs[i]))
      rs_cli_error("%s fit failed: %s", rs_af_fit_kind_name(runs[i].kind), runs[i].reason);
  rs_af_fit_runs_clear(runs, nrun);
  rs_af_motor_data_free(&data);
  return rc;
}

int rs_cli_fit(int argc, char **argv) {
  opts o = {
      .low = NAN, .high = NAN, .settle = NAN, .min_step = NAN, .torque_arm = NAN, .level_tol = NAN};
  rs_af_csv_options copt;
  rs_af_fit_kind want[RS_AF_FIT_KINDS * 2];
  size_t nwant = 0;
  int rc = RS_EXIT_USAGE;
  if (!parse_options(&argc, &argv, &o)) {
  } else if (argc != 2 || strcmp(argv[1], "motor")) {
    rs_cli_error(
        "say what to fit: 'rigscope-cli fit motor --input F.csv' (see 'rigscope-cli fit --help')");
  } else if (!o.input) {
    rs_cli_error("fit motor needs --input F.csv");
  } else if (csv_options(&o, &copt) == RS_EXIT_OK &&
             wanted_kinds(&o, want, G_N_ELEMENTS(want), &nwant) == RS_EXIT_OK) {
    rc = fit_motor(&o, &copt, want, nwant);
  }
  opts_clear(&o);
  return rc;
}
