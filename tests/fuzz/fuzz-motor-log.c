/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * libFuzzer harness for motor-test logs (`fit motor`, gcs/airframe): the
 * CSV reader with the lever-rig options, the log check and every fit.
 * A log is refused with a sentence or read into arrays of its row count;
 * each fit either fails with a reason or gives finite parameters and
 * standard errors, an R² of at most 1, and a fits file the airframe
 * command reads back (refused, with a reason, when no fit it uses came
 * out).
 */
#include "fuzz-common.h"
#include "rs_af_io.h"

static void fit_all(const rs_af_motor_data *d, bool quadratic) {
  rs_error e;
  memset(&e, 0, sizeof e);
  if (rs_af_motor_check(&d->log, &e) != RS_AF_OK) {
    FUZZ_CHECK(e.message[0] != '\0');
    return;
  }
  rs_af_motor_options o;
  rs_af_motor_options_init(&o);
  o.quadratic = quadratic;
  static rs_af_fit_run runs[RS_AF_FIT_KINDS];
  size_t n = rs_af_motor_fit_many(&d->log, NULL, 0, &o, runs);
  FUZZ_CHECK(n <= RS_AF_FIT_KINDS);
  rs_af_fit_entry ent[RS_AF_FIT_KINDS];
  size_t ne = 0;
  bool useful = false; /* a fit the airframe command can use */
  for (size_t i = 0; i < n; i++) {
    if (runs[i].skipped)
      continue;
    if (runs[i].status != RS_AF_OK) {
      FUZZ_CHECK(runs[i].reason[0] != '\0');
      ent[ne++] = (rs_af_fit_entry){runs[i].kind, NULL, runs[i].reason};
      continue;
    }
    const rs_af_fit *f = &runs[i].fit;
    for (size_t k = 0; k < f->nparams; k++)
      FUZZ_CHECK(isfinite(f->value[k]));
    FUZZ_CHECK(!(f->r2 > 1 + 1e-9));
    (void)rs_af_fit_eval(f, 0.5);
    ent[ne++] = (rs_af_fit_entry){runs[i].kind, f, NULL};
    useful |= runs[i].kind <= RS_AF_FIT_STEP;
  }
  rs_strbuf out = RS_STRBUF_INIT;
  rs_af_fits_meta meta = {"fuzz.csv", d->throttle_unit, true};
  FUZZ_CHECK(rs_af_fits_write(&out, ent, ne, &meta));
  rs_af_propulsion p;
  rs_af_propulsion_init(&p);
  memset(&e, 0, sizeof e);
  rs_af_status st = rs_af_fits_read(rs_strbuf_str(&out), out.len, &p, &e);
  /* read back; a file of failures only is refused, with a reason */
  if ((st == RS_AF_OK) != useful)
    fprintf(stderr, "fits:\n%s\nread back: %s\n", rs_strbuf_str(&out), e.message);
  FUZZ_CHECK((st == RS_AF_OK) == useful);
  FUZZ_CHECK(st == RS_AF_OK || e.message[0] != '\0');
  rs_strbuf_free(&out);
  rs_af_fit_runs_clear(runs, n);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  char *text = fuzz_exact(data, size);
  uint32_t h = fuzz_hash(data, size);
  /* as logged, and as a lever rig in a throttle unit the input picks */
  for (int pass = 0; pass < 2; pass++) {
    rs_af_csv_options opt;
    rs_af_csv_options_init(&opt);
    if (pass == 1) {
      opt.throttle_unit = (rs_af_throttle_unit)(h % 4);
      opt.thrust_b = 0.1;
      opt.thrust_h = 0.2;
      opt.torque_arm = 0.05;
    }
    rs_af_motor_data d;
    rs_error e;
    memset(&e, 0, sizeof e);
    if (rs_af_motor_csv_parse(text, size, &opt, &d, &e) != RS_AF_OK) {
      FUZZ_CHECK(e.message[0] != '\0');
      rs_af_motor_data_free(&d);
      continue;
    }
    FUZZ_CHECK(d.log.n > 0 && d.log.t && d.log.throttle && d.log.omega);
    fit_all(&d, pass == 1 || (h & 16));
    rs_af_motor_data_free(&d);
  }
  free(text);
  return 0;
}
