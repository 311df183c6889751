/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Running estimators over a recording and comparing: the work behind
 * `rigscope-cli model` and the GUI's model page, as pure functions.
 *
 * Each estimator is compared with the attitude the sensors measure alone
 * (accelerometer + magnetometer, rs_measured_attitude: "vs measured") and,
 * when a truth series is given, with the truth at the same instants
 * ("vs truth"; BROAD's total / heading / inclination errors come with it).
 */
#pragma once

#include <stdbool.h>

#include "rs_compare.h"
#include "rs_estimator.h"
#include "rs_model_io.h"
#include "rs_strbuf.h"

typedef struct {
  rs_est_params params;
  double declination;   /* rad, east positive: turns magnetic-north estimates
                           to true north before comparing with the truth */
  double skip;          /* s from the first sample not scored (convergence) */
  double truth_max_gap; /* s, truth interpolation bridges at most this */
  double truth_shift;   /* s: the truth of sample time t is at t + truth_shift */
  /* may be NULL: called now and then with the fraction done (a worker
   * thread's progress bar); returning false stops the run */
  rs_est_progress_fn progress;
  void *progress_user;
} rs_model_run_opts;

typedef struct {
  rs_est_kind kind;
  size_t n;
  double (*q)[4]; /* the estimate after each input sample set (NULL unless kept) */
  rs_residual_summary vs_measured;
  bool has_truth;
  rs_residual_summary vs_truth;
  unsigned long restarts;
  double bias[3]; /* rad/s at the end */
  bool cancelled; /* the progress function stopped it */
} rs_model_result;

void rs_model_run_opts_default(rs_model_run_opts *o);
/* Run one estimator over in. truth may be NULL. keep_q: store every
 * estimate (for the output CSV, the Model page's charts). False when out of
 * memory or stopped by the progress function (res->cancelled). */
bool rs_model_run(const rs_model_input *in, const rs_model_truth *truth, rs_est_kind kind,
                  const rs_model_run_opts *o, bool keep_q, rs_model_result *res);
void rs_model_result_free(rs_model_result *res);

/* The truth's clock against the samples' (a recorded session counts from
 * its first frame, the emulator's truth from power-on): the shift within
 * +-max_shift seconds that best matches the gyro to the body rates the
 * truth's attitude implies (least squares, 1 ms resolution). Returns false
 * when there is too little overlap or rotation to tell. */
bool rs_model_truth_align(const rs_model_input *in, const rs_model_truth *truth, double max_shift,
                          double *shift);

/* The residual summary of one or more runs as a JSON object. */
bool rs_model_report_json(rs_strbuf *out, const char *input_name, const rs_model_input *in,
                          const rs_model_result *res, size_t n);
