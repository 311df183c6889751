/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * libFuzzer harness for the CSV reader (common/rs_csv) and the readers on
 * top of it that take sensor tables (gcs/model's input and truth CSV).
 * For each of a few column sets, as the CLI's commands ask for them:
 *   - a whole load and a stream pulled in chunks of every size agree on
 *     every row, value, line and error message;
 *   - what loads writes back (17 digits) and loads again to the same values;
 *   - every refusal has a message naming a line.
 */
#include "fuzz-common.h"
#include "rs_csv.h"
#include "rs_model_io.h"

/* calibrate's and heading's columns (calib/rs_calib_input.c), a generic set
 * with every flag, and fit motor's speed columns */
static const rs_csv_column SET_CALIB[] = {{"t|t_s", 0},
                                          {"mx|mx_uT", RS_CSV_REQUIRED},
                                          {"my|my_uT", RS_CSV_REQUIRED},
                                          {"mz|mz_uT", RS_CSV_REQUIRED},
                                          {"ax|ax_m_s2", 0},
                                          {"ay|ay_m_s2", 0},
                                          {"az|az_m_s2", 0},
                                          {"gx|gx_rad_s", 0},
                                          {"gy|gy_rad_s", 0},
                                          {"gz|gz_rad_s", 0}};
static const rs_csv_column SET_FLAGS[] = {{"a", RS_CSV_REQUIRED},
                                          {"b|bb", 0},
                                          {"c", RS_CSV_TEXT},
                                          {"d", RS_CSV_EMPTY_OK},
                                          {"e", RS_CSV_REQUIRED | RS_CSV_EMPTY_OK}};
static const rs_csv_column SET_MOTOR[] = {{"t", RS_CSV_REQUIRED},
                                          {"throttle", RS_CSV_REQUIRED},
                                          {"rpm|omega", 0},
                                          {"thrust|thrust_g", RS_CSV_EMPTY_OK},
                                          {"torque|torque_g", RS_CSV_EMPTY_OK}};

static const struct {
  const rs_csv_column *cols;
  size_t n;
} SETS[] = {{SET_CALIB, 10}, {SET_FLAGS, 5}, {SET_MOTOR, 5}};

typedef struct {
  const char *text;
  size_t len, at;
  uint32_t rng;
} chunked;

static size_t read_chunk(void *ctx, char *buf, size_t cap) {
  chunked *c = ctx;
  size_t n = 1 + fuzz_next(&c->rng) % 300;
  if (n > cap)
    n = cap;
  if (n > c->len - c->at)
    n = c->len - c->at;
  memcpy(buf, c->text + c->at, n);
  c->at += n;
  return n;
}

/* the first alternative of "a|b" */
static void first_name(const char *spec, char *out, size_t cap) {
  size_t k = strcspn(spec, "|");
  if (k >= cap)
    k = cap - 1;
  memcpy(out, spec, k);
  out[k] = '\0';
}

static void check_stream_equals_load(const char *text, size_t len, const rs_csv_column *cols,
                                     size_t ncols, const rs_csv_table *t, bool loaded,
                                     const rs_error *load_err, uint32_t seed) {
  chunked c = {text, len, 0, seed};
  rs_error e;
  memset(&e, 0, sizeof e);
  rs_csv_reader *r = rs_csv_open(read_chunk, &c, cols, ncols, &e);
  if (!r) {
    FUZZ_CHECK(!loaded && t->nrows == 0);
    FUZZ_CHECK(strcmp(e.message, load_err->message) == 0 && e.line == load_err->line);
    return;
  }
  double v[16];
  size_t row = 0;
  int got;
  while ((got = rs_csv_next(r, v, &e)) == 1) {
    if (loaded) {
      FUZZ_CHECK(row < t->nrows);
      FUZZ_CHECK(rs_csv_line(r) == t->line[row]);
      for (size_t k = 0; k < ncols; k++)
        FUZZ_CHECK(fuzz_same(v[k], rs_csv_at(t, row, k)));
    }
    row++;
  }
  if (got == -1) {
    FUZZ_CHECK(!loaded);
    FUZZ_CHECK(strcmp(e.message, load_err->message) == 0 && e.line == load_err->line);
    FUZZ_CHECK(rs_csv_next(r, v, &e) == -1); /* stays at the error */
  } else {
    FUZZ_CHECK(loaded && row == t->nrows);
  }
  rs_csv_close(r);
}

/* write the numeric columns back and read them again */
static void check_roundtrip(const rs_csv_column *cols, size_t ncols, const rs_csv_table *t) {
  char names[16][64];
  const char *hdr[16];
  rs_csv_column back[16];
  size_t map[16], nb = 0;
  for (size_t k = 0; k < ncols; k++) {
    if (!t->present[k] || (cols[k].flags & RS_CSV_TEXT))
      continue;
    first_name(cols[k].name, names[nb], sizeof names[nb]);
    hdr[nb] = names[nb];
    back[nb] = (rs_csv_column){names[nb], RS_CSV_REQUIRED | RS_CSV_EMPTY_OK};
    map[nb++] = k;
  }
  if (nb == 0)
    return;
  rs_strbuf out = RS_STRBUF_INIT;
  rs_csv_writer w;
  rs_csv_writer_init(&w, &out);
  w.digits = 17;
  rs_csv_write_header(&w, hdr, nb);
  for (size_t i = 0; i < t->nrows; i++) {
    double row[16];
    for (size_t j = 0; j < nb; j++)
      row[j] = rs_csv_at(t, i, map[j]);
    rs_csv_write_row(&w, row, nb);
  }
  FUZZ_CHECK(rs_strbuf_ok(&out));
  rs_csv_table t2;
  rs_error e;
  bool ok = rs_csv_load_text(rs_strbuf_str(&out), out.len, back, nb, &t2, &e);
  if (!ok)
    fprintf(stderr, "written back:\n%s\nerror: %s\n", rs_strbuf_str(&out), e.message);
  FUZZ_CHECK(ok);
  FUZZ_CHECK(t2.nrows == t->nrows);
  for (size_t i = 0; i < t->nrows; i++)
    for (size_t j = 0; j < nb; j++)
      FUZZ_CHECK(fuzz_same(rs_csv_at(&t2, i, j), rs_csv_at(t, i, map[j])));
  rs_csv_table_free(&t2);
  rs_strbuf_free(&out);
}

static void model_readers(const char *text, size_t len) {
  rs_error err;
  rs_model_input in;
  if (rs_model_input_parse(text, len, NULL, &in, &err)) {
    FUZZ_CHECK(in.n > 0);
    for (size_t i = 1; i < in.n; i++)
      FUZZ_CHECK(in.line[i] > 0);
  } else {
    FUZZ_CHECK(err.message[0] != '\0');
  }
  rs_model_input_free(&in);
  for (int enu = 0; enu < 2; enu++) {
    rs_model_truth tr;
    if (!rs_model_truth_parse(text, len, enu, &tr, &err))
      FUZZ_CHECK(err.message[0] != '\0');
    rs_model_truth_free(&tr);
  }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  char *text = fuzz_exact(data, size);
  uint32_t seed = fuzz_hash(data, size);
  for (size_t s = 0; s < sizeof SETS / sizeof *SETS; s++) {
    rs_csv_table t;
    rs_error e;
    memset(&e, 0, sizeof e);
    bool ok = rs_csv_load_text(text, size, SETS[s].cols, SETS[s].n, &t, &e);
    if (!ok) {
      FUZZ_CHECK(t.nrows == 0 && t.v == NULL);
      FUZZ_CHECK(e.message[0] != '\0');
    }
    check_stream_equals_load(text, size, SETS[s].cols, SETS[s].n, &t, ok, &e, seed + (uint32_t)s);
    if (ok)
      check_roundtrip(SETS[s].cols, SETS[s].n, &t);
    rs_csv_table_free(&t);
  }
  model_readers(text, size);
  free(text);
  return 0;
}
