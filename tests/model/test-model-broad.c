/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The BROAD benchmark (shared/data/broad, CC BY 4.0: Laidig, Caruso,
 * Cereatti, Seel, Data 6(7):72, 2021): with its default parameters the
 * robust filter beats Madgwick's best per-trial result on both trials, and
 * our Madgwick and Mahony at the benchmark's one-for-all ("TAGP")
 * parameters land near the published values, which checks the scoring.
 * Madgwick with the x-io code's halved field reference (what the benchmark
 * ran) gives the published figures to within 0.5 %.
 * The published figures are read from the benchmark's own result files.
 * Skipped (exit 77) when the shared data are not there.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model-check.h"
#include "rs_json.h"
#include "rs_model_io.h"
#include "rs_model_run.h"

static char *slurp(const char *dir, const char *name, size_t *len) {
  char path[1024];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  FILE *f = fopen(path, "rb");
  if (!f)
    return NULL;
  fseek(f, 0, SEEK_END);
  long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  char *buf = n >= 0 ? malloc((size_t)n + 1) : NULL;
  if (buf && fread(buf, 1, (size_t)n, f) != (size_t)n) {
    free(buf);
    buf = NULL;
  }
  fclose(f);
  if (buf) {
    buf[n] = 0;
    *len = (size_t)n;
  }
  return buf;
}

/* published total RMSE (deg) of a trial: which = "tagp_parameters" or
 * "minimum_value" */
static double published(const rs_json *ref, const char *trial, const char *which) {
  double v = NAN;
  rs_json_number(rs_json_get(rs_json_get(rs_json_get(rs_json_get(ref, "trials"), trial), which),
                             "total_rmse_deg"),
                 &v);
  return v;
}

int main(int argc, char **argv) {
  const char *dir = argc > 1 ? argv[1] : "../shared/data/broad";
  static const char *const trials[2] = {"02_undisturbed_slow_rotation_B",
                                        "10_undisturbed_slow_translation_A"};
  size_t len;
  char *mj = slurp(dir, "reference_results_madgwick_average_rmse.json", &len);
  if (!mj) {
    printf("SKIP: the BROAD trials are not at %s (give meson -Dshared_data=...)\n", dir);
    return 77;
  }
  rs_json_error je;
  rs_json *mad = rs_json_parse(mj, len, &je);
  free(mj);
  char *hj = slurp(dir, "reference_results_mahony_average_rmse.json", &len);
  rs_json *mah = hj ? rs_json_parse(hj, len, &je) : NULL;
  free(hj);
  CHECK(mad && mah);
  for (int i = 0; i < 2; i++) {
    char name[128];
    snprintf(name, sizeof name, "%s.csv", trials[i]);
    char *text = slurp(dir, name, &len);
    CHECK(text != NULL);
    if (!text)
      continue;
    rs_model_input in;
    rs_model_truth tr;
    char err[600];
    bool ok_in = rs_model_input_parse(text, len, NULL, &in, err, sizeof err);
    if (!ok_in)
      fprintf(stderr, "%s\n", err);
    bool ok_tr = rs_model_truth_parse(text, len, true, &tr, err, sizeof err);
    if (!ok_tr)
      fprintf(stderr, "%s\n", err);
    free(text);
    CHECK(ok_in && ok_tr);
    if (!ok_in || !ok_tr)
      continue;
    rs_model_run_opts o;
    rs_model_run_opts_default(&o);
    rs_model_result rob, mg, mx, mh;
    CHECK(rs_model_run(&in, &tr, RS_EST_ROBUST, &o, false, &rob));
    CHECK(rs_model_run(&in, &tr, RS_EST_MADGWICK, &o, false, &mg));
    CHECK(rs_model_run(&in, &tr, RS_EST_MAHONY, &o, false, &mh));
    rs_model_run_opts ox = o;
    ox.params.madgwick_xio = true;
    CHECK(rs_model_run(&in, &tr, RS_EST_MADGWICK, &ox, false, &mx));
    double mad_min = published(mad, trials[i], "minimum_value");
    double mad_tagp = published(mad, trials[i], "tagp_parameters");
    double mah_tagp = published(mah, trials[i], "tagp_parameters");
    printf("%s: robust %.3f deg (heading %.3f, inclination %.3f); Madgwick TAGP %.3f, "
           "x-io field reference %.3f (published %.3f, best %.3f); Mahony TAGP %.3f "
           "(published %.3f)\n",
           trials[i], rob.vs_truth.total_rms_deg, rob.vs_truth.heading_rms_deg,
           rob.vs_truth.inclination_rms_deg, mg.vs_truth.total_rms_deg,
           mx.vs_truth.total_rms_deg, mad_tagp, mad_min, mh.vs_truth.total_rms_deg, mah_tagp);
    CHECK(rob.vs_truth.n_total > 30000);
    CHECK(rob.vs_truth.total_rms_deg < mad_min);
    /* our references within 20 % of the published: the scoring is BROAD's */
    CHECK(fabs(mg.vs_truth.total_rms_deg - mad_tagp) < 0.2 * mad_tagp);
    CHECK(fabs(mh.vs_truth.total_rms_deg - mah_tagp) < 0.2 * mah_tagp);
    /* the benchmark's own Madgwick, reproduced */
    CHECK(fabs(mx.vs_truth.total_rms_deg - mad_tagp) < 0.005 * mad_tagp);
    rs_model_result_free(&rob);
    rs_model_result_free(&mg);
    rs_model_result_free(&mx);
    rs_model_result_free(&mh);
    rs_model_input_free(&in);
    rs_model_truth_free(&tr);
  }
  rs_json_free(mad);
  rs_json_free(mah);
  CHECK_DONE();
}
