/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * libFuzzer harness for calibration files (calib/rs_calib_json): what
 * `heading --calib`, `model --calib` and the library's calibrations table
 * read. A file is refused with a sentence, or read into a calibration
 * that writes out and reads back to the same text, and that can be
 * applied and drive a heading (within 0..360° or flagged) without
 * undefined behaviour.
 */
#include "fuzz-common.h"
#include "rs_calib_json.h"
#include "rs_heading.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  char *text = fuzz_exact(data, size);
  rs_calib c;
  rs_error err;
  bool ok = rs_calib_from_json(text, size, &c, &err);
  free(text);
  if (!ok) {
    FUZZ_CHECK(err.message[0] != '\0');
    return 0;
  }
  /* written, read back and written again: the same text */
  rs_strbuf a = RS_STRBUF_INIT, b = RS_STRBUF_INIT;
  FUZZ_CHECK(rs_calib_to_json(&c, &a, true));
  rs_calib c2;
  bool again = rs_calib_from_json(rs_strbuf_str(&a), a.len, &c2, &err);
  if (!again)
    fprintf(stderr, "written:\n%s\nread back: %s\n", rs_strbuf_str(&a), err.message);
  FUZZ_CHECK(again);
  FUZZ_CHECK(rs_calib_to_json(&c2, &b, true));
  if (strcmp(rs_strbuf_str(&a), rs_strbuf_str(&b)) != 0)
    fprintf(stderr, "first:\n%s\nsecond:\n%s\n", rs_strbuf_str(&a), rs_strbuf_str(&b));
  FUZZ_CHECK(strcmp(rs_strbuf_str(&a), rs_strbuf_str(&b)) == 0);
  FUZZ_CHECK(c2.kind == c.kind && c2.accepted == c.accepted);
  for (int i = 0; i < 3; i++) {
    FUZZ_CHECK(c2.offset[i] == c.offset[i]);
    for (int j = 0; j < 3; j++)
      FUZZ_CHECK(c2.matrix[i][j] == c.matrix[i][j]);
  }
  rs_strbuf_free(&a);
  rs_strbuf_free(&b);

  /* applied to readings of every direction, and a heading from them */
  static const double dirs[][3] = {{1, 0, 0},        {0, 1, 0},    {0, 0, 1},
                                   {-0.5, 0.3, 0.8}, {20, -5, 40}, {0, 0, 0}};
  const double f[3] = {0.1, -0.2, 9.7};
  rs_heading_options o;
  rs_heading_options_default(&o);
  for (size_t k = 0; k < sizeof dirs / sizeof *dirs; k++) {
    double out[3], body[3];
    rs_calib_apply(&c, dirs[k], out);
    rs_calib_apply_sensor(&c, dirs[k], body);
    if (c.kind != RS_CALIB_MAG)
      continue;
    rs_heading h;
    rs_heading_from_raw(&c, dirs[k], f, &o, &h);
    FUZZ_CHECK(isnan(h.magnetic_heading_deg) ||
               (h.magnetic_heading_deg >= 0 && h.magnetic_heading_deg <= 360));
    FUZZ_CHECK(isnan(h.heading_deg) || (h.heading_deg >= 0 && h.heading_deg <= 360));
    char flags[128];
    rs_heading_flags_text(h.flags, flags, sizeof flags);
  }
  return 0;
}
