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

int rs_cli_fit(int argc, char **argv) {
  g_autofree char *input = NULL, *out = NULL, *unit = NULL, *lever = NULL;
  g_auto(GStrv) kinds = NULL;
  gboolean json = FALSE, points = FALSE, quadratic = FALSE, no_delay = FALSE;
  double low = NAN, high = NAN, settle = NAN, min_step = NAN, torque_arm = NAN, level_tol = NAN;
  GOptionEntry entries[] = {
      {"input", 'i', 0, G_OPTION_ARG_FILENAME, &input,
       "motor-test log (CSV: t, throttle, rpm or omega, [thrust|thrust_g], [torque|torque_g])",
       "F.csv"},
      {"kind", 'k', 0, G_OPTION_ARG_STRING_ARRAY, &kinds,
       "fit only these (repeat or comma-separate): speed, thrust, torque, step, speed_duty, "
       "thrust_duty",
       "KIND"},
      {"json", 0, 0, G_OPTION_ARG_NONE, &json,
       "print the fits as JSON (the file 'airframe --fit' reads)", NULL},
      {"out", 'o', 0, G_OPTION_ARG_FILENAME, &out, "also write the fits JSON to this file",
       "FITS.json"},
      {"points", 0, 0, G_OPTION_ARG_NONE, &points, "include each fit's data points in the JSON",
       NULL},
      {"low", 0, 0, G_OPTION_ARG_DOUBLE, &low,
       "low throttle cut-off, in the log's throttle unit (default: lowest non-zero level)", "X"},
      {"high", 0, 0, G_OPTION_ARG_DOUBLE, &high, "high throttle cut-off (default: highest level)",
       "Y"},
      {"settle", 0, 0, G_OPTION_ARG_DOUBLE, &settle,
       "seconds after each throttle change left out of steady fits (default 0.5)", "S"},
      {"throttle-unit", 0, 0, G_OPTION_ARG_STRING, &unit,
       "fraction, percent or us (default: detected)", "U"},
      {"thrust-lever", 0, 0, G_OPTION_ARG_STRING, &lever,
       "thrust rig lever for thrust_g: b (pin to scale) and h (pin to motor axis) in metres",
       "B,H"},
      {"torque-arm", 0, 0, G_OPTION_ARG_DOUBLE, &torque_arm,
       "torque rig lever arm L in metres for torque_g", "L"},
      {"quadratic", 0, 0, G_OPTION_ARG_NONE, &quadratic,
       "also fit the quadratic duty curves (seed 004)", NULL},
      {"no-delay", 0, 0, G_OPTION_ARG_NONE, &no_delay, "no dead time in the step fit", NULL},
      {"min-step", 0, 0, G_OPTION_ARG_DOUBLE, &min_step,
       "smallest throttle step the step fit uses, in the log's unit (default 5 %)", "X"},
      {"level-tol", 0, 0, G_OPTION_ARG_DOUBLE, &level_tol,
       "throttle change still counted as the same level, in the log's unit (default 0.2 %)", "X"},
      {NULL},
  };
  gboolean ok = rs_cli_parse_options(
      &argc, &argv, "motor - fit propulsion parameters from a motor-test log", entries,
      "Fits: speed (C_R, omega_b: omega = C_R sigma + omega_b), thrust (c_T: T = c_T omega^2),\n"
      "torque (c_M), step (T_m, first-order response with dead time), and with --quadratic\n"
      "the duty curves a u^2 + b u + c of the throttle as logged. Without --kind, every fit\n"
      "the log's columns support. Exit status: 0 all fits done, 1 a fit or the input failed,\n"
      "2 usage error.");
  if (!ok)
    return RS_EXIT_USAGE;
  if (argc != 2 || strcmp(argv[1], "motor")) {
    rs_cli_error(
        "say what to fit: 'rigscope-cli fit motor --input F.csv' (see 'rigscope-cli fit --help')");
    return RS_EXIT_USAGE;
  }
  if (!input) {
    rs_cli_error("fit motor needs --input F.csv");
    return RS_EXIT_USAGE;
  }
  rs_af_csv_options copt;
  rs_af_csv_options_init(&copt);
  if (unit && !rs_af_throttle_unit_parse(unit, &copt.throttle_unit)) {
    rs_cli_error("--throttle-unit must be fraction, percent or us, not '%s'", unit);
    return RS_EXIT_USAGE;
  }
  if (lever) {
    char *end = NULL;
    copt.thrust_b = g_ascii_strtod(lever, &end);
    if (!end || *end != ',' || (copt.thrust_h = g_ascii_strtod(end + 1, &end), *end)) {
      rs_cli_error("--thrust-lever takes two lengths in metres, B,H (e.g. 0.1,0.2)");
      return RS_EXIT_USAGE;
    }
  }
  copt.torque_arm = torque_arm;
  rs_af_fit_kind want[RS_AF_FIT_KINDS * 2];
  size_t nwant = 0;
  for (size_t i = 0; kinds && kinds[i]; i++) {
    g_auto(GStrv) parts = g_strsplit(kinds[i], ",", -1);
    for (size_t j = 0; parts[j]; j++) {
      rs_af_fit_kind k;
      if (!rs_af_fit_kind_parse(g_strstrip(parts[j]), &k)) {
        rs_cli_error("unknown --kind '%s': speed, thrust, torque, step, speed_duty or thrust_duty",
                     parts[j]);
        return RS_EXIT_USAGE;
      }
      if (nwant < G_N_ELEMENTS(want))
        want[nwant++] = k;
    }
  }

  g_autofree char *text = NULL;
  gsize len = 0;
  if (!rs_cli_read_file(input, &text, &len))
    return RS_EXIT_RUNTIME;
  rs_af_motor_data data;
  rs_error err;
  if (rs_af_motor_csv_parse(text, len, &copt, &data, &err) != RS_AF_OK) {
    rs_cli_error("%s: %s", input, err.message);
    rs_af_motor_data_free(&data);
    return RS_EXIT_RUNTIME;
  }
  rs_af_throttle_unit u = data.throttle_unit;
  rs_af_motor_options opt;
  rs_af_motor_options_init(&opt);
  opt.low = isnan(low) ? NAN : rs_af_throttle_to_fraction(low, u);
  opt.high = isnan(high) ? NAN : rs_af_throttle_to_fraction(high, u);
  opt.settle_s = settle;
  opt.quadratic = quadratic;
  opt.fit_delay = !no_delay;
  opt.min_step = isnan(min_step) ? NAN : rs_af_throttle_span_to_fraction(min_step, u);
  opt.level_tol = isnan(level_tol) ? NAN : rs_af_throttle_span_to_fraction(level_tol, u);

  rs_af_fit_run runs[RS_AF_FIT_KINDS];
  size_t nrun = rs_af_motor_fit_many(&data.log, want, nwant, &opt, runs);
  int rc = RS_EXIT_OK;
  rs_af_fit_entry entries_out[RS_AF_FIT_KINDS];
  for (size_t i = 0; i < nrun; i++) {
    entries_out[i] = (rs_af_fit_entry){runs[i].kind, runs[i].status ? NULL : &runs[i].fit,
                                       runs[i].status ? runs[i].reason : NULL};
    if (runs[i].status != RS_AF_OK && !runs[i].skipped)
      rc = RS_EXIT_RUNTIME;
  }
  rs_strbuf js = RS_STRBUF_INIT;
  if (json || out) {
    rs_af_fits_meta meta = {input, u, points};
    if (!rs_af_fits_write(&js, entries_out, nrun, &meta)) {
      rs_cli_error("out of memory writing the fits");
      rc = RS_EXIT_RUNTIME;
    }
  }
  if (out && js.data && !rs_cli_write_file(out, js.data, js.len))
    rc = RS_EXIT_RUNTIME;
  if (json) {
    fputs(rs_strbuf_str(&js), stdout);
  } else {
    printf("%s: %zu rows, throttle in %s, speed from %s", input, data.log.n,
           rs_af_throttle_unit_name(u), data.speed_column);
    if (data.thrust_column)
      printf(", thrust from %s", data.thrust_column);
    if (data.torque_column)
      printf(", torque from %s", data.torque_column);
    printf("\n");
    for (size_t i = 0; i < nrun; i++)
      print_run(&runs[i], u);
  }
  for (size_t i = 0; i < nrun; i++)
    if (runs[i].status != RS_AF_OK && !runs[i].skipped)
      rs_cli_error("%s fit failed: %s", rs_af_fit_kind_name(runs[i].kind), runs[i].reason);
  rs_strbuf_free(&js);
  rs_af_fit_runs_clear(runs, nrun);
  rs_af_motor_data_free(&data);
  return rc;
}
