/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * libFuzzer harness for the airframe files: the model's airframe file
 * (`model --airframe`, gcs/model), and the airframe tools' parts file and
 * fits file (`airframe --parts --fit`, gcs/airframe). Every input goes to
 * all three readers. Each refuses with a sentence, or reads a value that
 * passes its own checks and writes out and reads back to the same text;
 * a parts file also goes through the inertia and the airframe build.
 */
#include "fuzz-common.h"
#include "rs_af_airframe.h"
#include "rs_airframe.h"

static void model_airframe(const char *text, size_t len) {
  rs_airframe af;
  unsigned absent = 0;
  rs_error err;
  if (!rs_airframe_from_json(text, len, &af, &absent, &err)) {
    FUZZ_CHECK(err.message[0] != '\0');
    return;
  }
  FUZZ_CHECK(rs_airframe_check(&af, &err));
  (void)rs_airframe_defaulted_keys(absent);
  (void)rs_airframe_hover_speed(&af);
  (void)rs_airframe_hover_throttle(&af);
  rs_strbuf a = RS_STRBUF_INIT, b = RS_STRBUF_INIT;
  FUZZ_CHECK(rs_airframe_to_json(&af, &a));
  rs_airframe af2;
  bool again = rs_airframe_from_json(rs_strbuf_str(&a), a.len, &af2, NULL, &err);
  if (!again)
    fprintf(stderr, "written:\n%s\nread back: %s\n", rs_strbuf_str(&a), err.message);
  FUZZ_CHECK(again);
  FUZZ_CHECK(rs_airframe_to_json(&af2, &b));
  FUZZ_CHECK(strcmp(rs_strbuf_str(&a), rs_strbuf_str(&b)) == 0);
  rs_strbuf_free(&a);
  rs_strbuf_free(&b);
}

static void parts_file(const char *text, size_t len, rs_af_propulsion *fitted) {
  rs_af_parts_file pf;
  rs_error e;
  memset(&e, 0, sizeof e);
  if (rs_af_parts_parse(text, len, &pf, &e) != RS_AF_OK) {
    FUZZ_CHECK(e.message[0] != '\0');
    return;
  }
  rs_af_inertia in;
  memset(&e, 0, sizeof e);
  if (rs_af_inertia_compute(&pf.parts, &in, &e) != RS_AF_OK)
    FUZZ_CHECK(e.message[0] != '\0');
  rs_af_airframe af;
  memset(&e, 0, sizeof e);
  if (rs_af_airframe_build(&pf, fitted, &af, &e) != RS_AF_OK) {
    FUZZ_CHECK(e.message[0] != '\0');
    return;
  }
  rs_strbuf out = RS_STRBUF_INIT;
  FUZZ_CHECK(rs_af_airframe_write(&out, &af));
  /* what the tools write, the model reads */
  rs_airframe model;
  rs_error err;
  bool ok = rs_airframe_from_json(rs_strbuf_str(&out), out.len, &model, NULL, &err);
  if (!ok)
    fprintf(stderr, "built:\n%s\nmodel: %s\n", rs_strbuf_str(&out), err.message);
  FUZZ_CHECK(ok);
  rs_strbuf_free(&out);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  char *text = fuzz_exact(data, size);
  model_airframe(text, size);
  rs_af_propulsion fitted;
  rs_af_propulsion_init(&fitted);
  rs_error e;
  memset(&e, 0, sizeof e);
  if (rs_af_fits_read(text, size, &fitted, &e) != RS_AF_OK) {
    FUZZ_CHECK(e.message[0] != '\0');
    rs_af_propulsion_init(&fitted);
  }
  parts_file(text, size, &fitted);
  free(text);
  return 0;
}
