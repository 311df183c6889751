/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Calibrations as JSON: round trips and refusals. */
#include <stdio.h>
#include <string.h>

#include "../common/check.h"
#include "rs_calib_json.h"
#include "rs_json.h"

static rs_calib sample_mag(void) {
  rs_calib c;
  rs_calib_init(&c, RS_CALIB_MAG);
  strcpy(c.method, "ellipsoid");
  strcpy(c.unit, "gauss");
  rs_axes_default(&c.axes);
  double off[3] = {0.0123456789, -0.2, 1.0 / 3};
  memcpy(c.offset, off, sizeof off);
  c.matrix[0][1] = c.matrix[1][0] = 0.0125;
  c.matrix[2][2] = 0.97;
  c.reference = 0.532;
  c.residual_rms_pct = 0.46;
  c.coverage_pct = 83;
  c.wobble_pct = 0.02;
  c.axis_ratio = 1.23;
  c.condition = 7.6;
  c.samples = 8190;
  c.outliers = 3;
  c.accepted = false;
  rs_calib_text_add(&c.reasons, "coverage is 60 %% \"quoted\"");
  rs_calib_text_add(&c.notes, "note with unicode \xC2\xB5T");
  return c;
}

static void roundtrip(const rs_calib *c) {
  rs_strbuf b = RS_STRBUF_INIT;
  CHECK(rs_calib_to_json(c, &b, true));
  rs_calib back;
  rs_error err;
  if (!rs_calib_from_json(b.data, b.len, &back, &err))
    fprintf(stderr, "%s\n%s", err.message, b.data);
  CHECK(rs_calib_from_json(b.data, b.len, &back, &err));
  CHECK(back.kind == c->kind && !strcmp(back.method, c->method) && !strcmp(back.unit, c->unit));
  CHECK(rs_axes_equal(&back.axes, &c->axes));
  CHECK(!memcmp(back.offset, c->offset, sizeof c->offset));
  CHECK(!memcmp(back.matrix, c->matrix, sizeof c->matrix));
  CHECK(back.reference == c->reference || (isnan(back.reference) && isnan(c->reference)));
  CHECK(back.samples == c->samples && back.outliers == c->outliers);
  CHECK(back.accepted == c->accepted && back.reasons.n == c->reasons.n);
  for (size_t i = 0; i < c->reasons.n; i++)
    CHECK_STR(back.reasons.text[i], c->reasons.text[i]);
  for (size_t i = 0; i < c->notes.n; i++)
    CHECK_STR(back.notes.text[i], c->notes.text[i]);
  /* applying is the same before and after */
  double raw[3] = {0.3, -0.1, 0.4}, a[3], z[3];
  rs_calib_apply(c, raw, a);
  rs_calib_apply(&back, raw, z);
  CHECK(!memcmp(a, z, sizeof a));
  rs_strbuf_free(&b);
}

static void refuse(const char *text, const char *says) {
  rs_calib c;
  rs_error err;
  CHECK(!rs_calib_from_json(text, strlen(text), &c, &err));
  CHECK_HAS(err.message, says);
}

/* A reason longer than the record holds is cut at a character boundary:
 * cut inside a UTF-8 character, it was written back with a replacement
 * character and read back different (found by fuzz-calib). */
static void long_texts(void) {
  char json[2000];
  int n = snprintf(json, sizeof json,
                   "{\"format\":\"rigscope-calibration\",\"version\":1,\"kind\":\"gyro\","
                   "\"offset\":[0,0,0],\"matrix\":[[1,0,0],[0,1,0],[0,0,1]],\"notes\":[\"xy");
  for (int i = 0; i < 300; i++) /* "µ" is 2 bytes: after "xy" the cut at 359 falls inside one */
    n += snprintf(json + n, sizeof json - (size_t)n, "\xC2\xB5");
  n += snprintf(json + n, sizeof json - (size_t)n, "\"]}");
  rs_calib c, again;
  rs_error err;
  CHECK(rs_calib_from_json(json, (size_t)n, &c, &err));
  size_t len = strlen(c.notes.text[0]);
  CHECK(len < RS_CALIB_REASON_LEN && len % 2 == 0); /* "xy" and whole characters */
  rs_strbuf a = RS_STRBUF_INIT, b = RS_STRBUF_INIT;
  CHECK(rs_calib_to_json(&c, &a, false));
  CHECK(rs_calib_from_json(a.data, a.len, &again, &err));
  CHECK(rs_calib_to_json(&again, &b, false));
  CHECK_STR(a.data, b.data);
  CHECK(strstr(a.data, "\xEF\xBF\xBD") == NULL); /* no replacement character */
  rs_strbuf_free(&a);
  rs_strbuf_free(&b);
}

int main(void) {
  long_texts();
  rs_calib mag = sample_mag();
  roundtrip(&mag);
  mag.inclination_deg = 63.25;
  roundtrip(&mag);

  /* the documented fields are there, with their names */
  rs_strbuf b = RS_STRBUF_INIT;
  CHECK(rs_calib_to_json(&mag, &b, false));
  rs_error je;
  rs_json *j = rs_json_parse(b.data, b.len, &je);
  CHECK(j);
  double off[3], fs, cov, res;
  bool acc = true;
  CHECK(rs_json_numbers(rs_json_get(j, "offset"), off, 3) && off[1] == -0.2);
  CHECK(rs_json_count(rs_json_get(j, "matrix")) == 3);
  CHECK(rs_json_number(rs_json_get(j, "field_strength"), &fs) && fs == 0.532);
  CHECK(rs_json_number(rs_json_get(j, "residual_rms_pct"), &res) && res == 0.46);
  CHECK(rs_json_number(rs_json_get(j, "coverage_pct"), &cov) && cov == 83);
  CHECK(rs_json_bool(rs_json_get(j, "accepted"), &acc) && !acc);
  CHECK(rs_json_count(rs_json_get(j, "reasons")) == 1);
  CHECK_STR(rs_json_string(rs_json_get(j, "axes"), NULL), "x,-y,-z");
  rs_json_free(j);
  rs_strbuf_free(&b);

  rs_calib acc6;
  rs_calib_init(&acc6, RS_CALIB_ACCEL);
  strcpy(acc6.method, "six-face");
  strcpy(acc6.unit, "m/s2");
  acc6.reference = 9.80665;
  acc6.offset[2] = 0.3;
  acc6.matrix[1][1] = 1.01;
  acc6.noise_rms[0] = 0.03;
  acc6.accepted = true;
  roundtrip(&acc6);
  rs_calib gyr;
  rs_calib_init(&gyr, RS_CALIB_GYRO);
  strcpy(gyr.method, "rest");
  gyr.offset[0] = 0.02;
  gyr.reference = 0;
  roundtrip(&gyr);

  const char *ok_head = "{\"format\":\"rigscope-calibration\",\"version\":1,\"kind\":\"mag\",";
  char t[600];
  refuse("[1,2]", "expected a JSON object");
  refuse("{\"format\":\"other\"}", "is this a rigscope calibration file");
  refuse("{\"format\":\"rigscope-calibration\",\"version\":2}", "newer rigscope");
  refuse("{\"format\":\"rigscope-calibration\",\"version\":1,\"kind\":\"baro\"}", "\"kind\"");
  snprintf(t, sizeof t, "%s\"offset\":[1,2],\"matrix\":[[1,0,0],[0,1,0],[0,0,1]]}", ok_head);
  refuse(t, "\"offset\" must be an array of 3 numbers");
  snprintf(t, sizeof t, "%s\"offset\":[1,2,3],\"matrix\":[[1,0,0],[0,1,0]]}", ok_head);
  refuse(t, "\"matrix\" must be an array of 3 rows");
  snprintf(t, sizeof t, "%s\"offset\":[1,2,3],\"matrix\":[[0,1,0],[1,0,0],[0,0,1]]}", ok_head);
  refuse(t, "mirrors");
  snprintf(t, sizeof t, "%s\"offset\":[1,2,3],\"matrix\":[[1,0,0],[0,1,0],[0,0,1]]}", ok_head);
  refuse(t, "\"field_strength\" must be a number above 0");
  snprintf(t, sizeof t,
           "%s\"offset\":[1,2,3],\"matrix\":[[1,0,0],[0,1,0],[0,0,1]],\"field_strength\":50,"
           "\"axes\":\"x,x,z\"}",
           ok_head);
  refuse(t, "\"axes\": bad axis mapping");
  snprintf(t, sizeof t,
           "%s\"offset\":[1,2,3],\"matrix\":[[1,0,0],[0,1,0],[0,0,1]],\"field_strength\":50,"
           "\"samples\":-3}",
           ok_head);
  refuse(t, "\"samples\" must be a whole number");
  refuse("{\"format\":", "not valid JSON: line 1, column 11");
  /* minimal and with unknown fields: accepted */
  snprintf(t, sizeof t,
           "%s\"offset\":[1,2,3],\"matrix\":[[1,0,0],[0,1,0],[0,0,1]],\"field_strength\":50,"
           "\"future_field\":{\"x\":1}}",
           ok_head);
  rs_calib c;
  rs_error err;
  CHECK(rs_calib_from_json(t, strlen(t), &c, &err));
  CHECK(c.reference == 50 && !c.accepted && isnan(c.inclination_deg) && c.offset[2] == 3);
  printf("calib json: all checks passed\n");
  return 0;
}
