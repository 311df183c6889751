/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The BROAD benchmark (shared/data/broad, CC BY 4.0: Laidig, Caruso,
 * Cereatti, Seel, Data 6(7):72, 2021), scored with BROAD's own measures on
 * every trial in the shared data (plain or gzip-compressed CSV), against
 * the state of the art's figures in reference_results_vqf.json (VQF,
 * Laidig & Seel 2023, causal and offline).
 *
 * Requirements checked (one parameter set for all trials):
 *   - the default causal filter never above 6 deg total RMSE on any trial;
 *   - its mean at or below VQF's, and no trial more than 0.3 deg above
 *     VQF's figure for it;
 *   - the offline estimator's mean at or below offline VQF's;
 *   - our Madgwick and Mahony at BROAD's one-for-all ("TAGP") parameters
 *     near the published values on trials 02 and 10, and Madgwick with the
 *     x-io code's halved field reference (what the benchmark ran) on the
 *     published figures to within 0.5 %: the scoring is BROAD's.
 *
 * With --table it only prints the table (the benchmark model-broad-table),
 * with the CPU time per hour of 100 Hz data of both estimators.
 * Skipped (exit 77) when the shared data are not there.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <zlib.h>

#include "model-check.h"
#include "rs_json.h"
#include "rs_model_io.h"
#include "rs_model_run.h"
#include "rs_synth.h"

/* A whole file, gzip-compressed or not (zlib reads both). */
static char *slurp(const char *path, size_t *len) {
  gzFile f = gzopen(path, "rb");
  if (!f)
    return NULL;
  size_t cap = 1 << 20, n = 0;
  char *buf = malloc(cap + 1);
  for (;;) {
    if (!buf)
      break;
    if (n == cap) {
      char *b = realloc(buf, 2 * cap + 1);
      if (!b) {
        free(buf);
        buf = NULL;
        break;
      }
      buf = b;
      cap *= 2;
    }
    int got = gzread(f, buf + n, (unsigned)(cap - n));
    if (got < 0) {
      free(buf);
      buf = NULL;
      break;
    }
    if (got == 0)
      break;
    n += (size_t)got;
  }
  gzclose(f);
  if (buf) {
    buf[n] = 0;
    *len = n;
  }
  return buf;
}

static char *slurp_trial(const char *dir, const char *trial, size_t *len) {
  char path[1024];
  snprintf(path, sizeof path, "%s/%s.csv", dir, trial);
  char *t = slurp(path, len);
  if (t)
    return t;
  snprintf(path, sizeof path, "%s/%s.csv.gz", dir, trial);
  return slurp(path, len);
}

static char *slurp_in(const char *dir, const char *name, size_t *len) {
  char path[1024];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  return slurp(path, len);
}

static double num(const rs_json *j, const char *a, const char *b, const char *c) {
  double v = NAN;
  const rs_json *x = rs_json_get(rs_json_get(j, a), b);
  rs_json_number(c ? rs_json_get(x, c) : x, &v);
  return v;
}

static double cpu_s(void) { return (double)clock() / CLOCKS_PER_SEC; }

/* CPU seconds per hour of 100 Hz data (a synthetic hand-held tumble) */
static void cpu_per_hour(double *causal, double *offline) {
  const double seconds = 3600.0;
  rs_sensor_params p;
  rs_sensor_params_default(&p);
  size_t cap = (size_t)(seconds * p.rate) + 10;
  rs_est_sample *s = malloc(cap * sizeof *s);
  double(*q)[4] = malloc(cap * sizeof *q);
  *causal = *offline = NAN;
  if (s && q) {
    size_t n = rs_synth_run(RS_MOTION_TUMBLE, &p, NULL, seconds, s, NULL, cap);
    rs_est e;
    rs_est_init(&e, RS_EST_ROBUST, NULL);
    double t0 = cpu_s();
    for (size_t i = 0; i < n; i++) {
      rs_est_update(&e, &s[i]);
      rs_est_quat(&e, q[i]);
    }
    *causal = cpu_s() - t0;
    t0 = cpu_s();
    if (rs_est_offline(s, n, NULL, q, NULL))
      *offline = cpu_s() - t0;
  }
  free(s);
  free(q);
}

typedef struct {
  double total, heading, inclination;
} figs;

static figs of(const rs_model_result *r) {
  return (figs){r->vs_truth.total_rms_deg, r->vs_truth.heading_rms_deg,
                r->vs_truth.inclination_rms_deg};
}

/* Madgwick and Mahony reproduce the benchmark's published figures. */
static void check_references(const char *dir, const char *trial, const rs_model_input *in,
                             const rs_model_truth *tr, const rs_model_run_opts *o) {
  size_t len;
  char *mj = slurp_in(dir, "reference_results_madgwick_average_rmse.json", &len);
  rs_error je;
  rs_json *mad = mj ? rs_json_parse(mj, len, &je) : NULL;
  free(mj);
  char *hj = slurp_in(dir, "reference_results_mahony_average_rmse.json", &len);
  rs_json *mah = hj ? rs_json_parse(hj, len, &je) : NULL;
  free(hj);
  CHECK(mad && mah);
  if (mad && mah) {
    rs_model_result mg, mx, mh;
    rs_model_run_opts ox = *o;
    ox.params.madgwick_xio = true;
    CHECK(rs_model_run(in, tr, RS_EST_MADGWICK, o, false, &mg));
    CHECK(rs_model_run(in, tr, RS_EST_MADGWICK, &ox, false, &mx));
    CHECK(rs_model_run(in, tr, RS_EST_MAHONY, o, false, &mh));
    const rs_json *mt = rs_json_get(mad, "trials"), *ht = rs_json_get(mah, "trials");
    double mad_tagp = num(mt, trial, "tagp_parameters", "total_rmse_deg");
    double mah_tagp = num(ht, trial, "tagp_parameters", "total_rmse_deg");
    printf("  %s: Madgwick TAGP %.3f, with x-io's field reference %.3f (published %.3f); "
           "Mahony TAGP %.3f (published %.3f)\n",
           trial, mg.vs_truth.total_rms_deg, mx.vs_truth.total_rms_deg, mad_tagp,
           mh.vs_truth.total_rms_deg, mah_tagp);
    CHECK(fabs(mg.vs_truth.total_rms_deg - mad_tagp) < 0.2 * mad_tagp);
    CHECK(fabs(mh.vs_truth.total_rms_deg - mah_tagp) < 0.2 * mah_tagp);
    CHECK(fabs(mx.vs_truth.total_rms_deg - mad_tagp) < 0.005 * mad_tagp);
    rs_model_result_free(&mg);
    rs_model_result_free(&mx);
    rs_model_result_free(&mh);
  }
  rs_json_free(mad);
  rs_json_free(mah);
}

int main(int argc, char **argv) {
  const char *dir = "../shared/data/broad";
  bool table_only = false;
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--table"))
      table_only = true;
    else
      dir = argv[i];
  }
  size_t len;
  char *vj = slurp_in(dir, "reference_results_vqf.json", &len);
  if (!vj) {
    printf("SKIP: the BROAD trials are not at %s (give meson -Dshared_data=...)\n", dir);
    return 77;
  }
  rs_error je;
  rs_json *vqf = rs_json_parse(vj, len, &je);
  free(vj);
  const rs_json *trials = rs_json_get(vqf, "trials");
  CHECK(trials != NULL);
  size_t nt = trials ? rs_json_count(trials) : 0;
  CHECK(nt >= 12);
  printf("BROAD total / heading / inclination RMSE, deg (ours: the default robust filter and the "
         "offline estimator; VQF's from reference_results_vqf.json)\n");
  printf("%-46s %-20s %-20s | %-20s %-20s\n", "trial", "ours causal", "ours offline", "VQF",
         "offline VQF");
  double sum[4] = {0, 0, 0, 0};
  size_t done = 0;
  double worst_over = -INFINITY, worst = 0;
  for (size_t k = 0; k < nt; k++) {
    const char *trial = rs_json_key_at(trials, k);
    char *text = slurp_trial(dir, trial, &len);
    CHECK(text != NULL);
    if (!text) {
      fprintf(stderr, "%s: not found in %s\n", trial, dir);
      continue;
    }
    rs_model_input in;
    rs_model_truth tr;
    rs_error err;
    bool ok_in = rs_model_input_parse(text, len, NULL, &in, &err);
    if (!ok_in)
      fprintf(stderr, "%s: %s\n", trial, err.message);
    bool ok_tr = rs_model_truth_parse(text, len, true, &tr, &err);
    if (!ok_tr)
      fprintf(stderr, "%s: %s\n", trial, err.message);
    free(text);
    CHECK(ok_in && ok_tr);
    if (!ok_in || !ok_tr)
      continue;
    rs_model_run_opts o;
    rs_model_run_opts_default(&o);
    rs_model_result rob, off;
    CHECK(rs_model_run(&in, &tr, RS_EST_ROBUST, &o, false, &rob));
    CHECK(rs_model_run(&in, &tr, RS_EST_OFFLINE, &o, false, &off));
    const rs_json *t = rs_json_get(trials, trial);
    figs v = {num(t, "vqf", "total", NULL), num(t, "vqf", "heading", NULL),
              num(t, "vqf", "inclination", NULL)};
    figs vo = {num(t, "offline_vqf", "total", NULL), num(t, "offline_vqf", "heading", NULL),
               num(t, "offline_vqf", "inclination", NULL)};
    figs c = of(&rob), f = of(&off);
    printf("%-46s %5.2f %5.2f %5.2f    %5.2f %5.2f %5.2f    | %5.2f %5.2f %5.2f    %5.2f %5.2f "
           "%5.2f\n",
           trial, c.total, c.heading, c.inclination, f.total, f.heading, f.inclination, v.total,
           v.heading, v.inclination, vo.total, vo.heading, vo.inclination);
    if (!table_only) {
      CHECK(rob.vs_truth.n_total > 20000);
      CHECK(c.total <= 6.0);
      CHECK(c.total <= v.total + 0.3);
      CHECK(f.total <= 6.0);
    }
    if (c.total - v.total > worst_over)
      worst_over = c.total - v.total;
    if (c.total > worst)
      worst = c.total;
    sum[0] += c.total;
    sum[1] += f.total;
    sum[2] += v.total;
    sum[3] += vo.total;
    done++;
    if (!table_only && (!strncmp(trial, "02_", 3) || !strncmp(trial, "10_", 3)))
      check_references(dir, trial, &in, &tr, &o);
    rs_model_result_free(&rob);
    rs_model_result_free(&off);
    rs_model_input_free(&in);
    rs_model_truth_free(&tr);
  }
  CHECK(done == nt);
  if (done) {
    for (int i = 0; i < 4; i++)
      sum[i] /= (double)done;
    printf("%-46s %5.2f                %5.2f                | %5.2f                %5.2f\n", "mean",
           sum[0], sum[1], sum[2], sum[3]);
    printf("worst trial (causal) %.2f deg; most above VQF's figure: %+.2f deg\n", worst,
           worst_over);
    if (!table_only) {
      CHECK(sum[0] <= sum[2]);
      CHECK(sum[1] <= sum[3]);
    }
  }
  if (table_only) {
    double c, f;
    cpu_per_hour(&c, &f);
    printf("CPU per hour of 100 Hz data: causal %.2f s (goal <= 1 s), offline %.2f s (goal <= 3 "
           "s)\n",
           c, f);
  }
  rs_json_free(vqf);
  CHECK_DONE();
}
