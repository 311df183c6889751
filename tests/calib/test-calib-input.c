/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The sensor CSV of a calibration: names, renames, axis mapping, refusals. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "../common/check.h"
#include "rs_calib_input.h"

static bool read_text(const char *text, const rs_calib_columns *c, unsigned need, unsigned want,
                      rs_calib_vectors *v, rs_error *err) {
  rs_axes id = rs_axes_identity();
  return rs_calib_vectors_read(text, strlen(text), c, need, want, &id, &id, &id, v, err);
}

int main(void) {
  rs_calib_columns c;
  rs_calib_columns_default(&c);
  rs_calib_vectors v;
  rs_error err;

  /* the names `export` writes are found by default; other sensors' columns
   * are not read (the empty gyro field is no error) */
  const char *exported = "t_s,mx_uT,my_uT,mz_uT,gx\n0.5,1,2,3,\n# a comment\n1.0,4,5,6,\n";
  CHECK(read_text(exported, &c, RS_CALIB_IN_MAG, 0, &v, &err));
  CHECK(v.n == 2 && v.t && v.m && !v.a && !v.g);
  CHECK(v.t[1] == 1.0 && v.m[1][0] == 4 && v.m[1][2] == 6 && v.line[0] == 2 && v.line[1] == 4);
  rs_calib_vectors_free(&v);
  CHECK(v.n == 0 && v.m == NULL);

  /* each sensor through its own mapping */
  rs_axes id = rs_axes_identity(), flip;
  CHECK(rs_axes_parse("x,-y,-z", &flip, NULL));
  const char *both = "mx,my,mz,ax,ay,az\n1,2,3,4,5,6\n";
  CHECK(rs_calib_vectors_read(both, strlen(both), &c, RS_CALIB_IN_MAG, RS_CALIB_IN_ACCEL, &id,
                              &flip, &id, &v, &err));
  CHECK(!v.t && v.m[0][1] == 2 && v.a[0][1] == -5 && v.a[0][2] == -6);
  rs_calib_vectors_free(&v);

  /* renamed columns */
  CHECK(rs_calib_columns_rename(&c, " mx = mag_x , my=mag_y,mz=mag_z", &err));
  CHECK_STR(c.name[RS_CALIB_IN_MX], "mag_x");
  CHECK_STR(c.name[RS_CALIB_IN_AX], "ax|ax_m_s2");
  CHECK(read_text("mag_x,mag_y,mag_z\n1,2,3\n", &c, RS_CALIB_IN_MAG, 0, &v, &err));
  rs_calib_vectors_free(&v);
  rs_calib_columns before = c;
  CHECK(!rs_calib_columns_rename(&c, "mx=a,qq=b", &err));
  CHECK(err.code == RS_ERR_SYNTAX);
  CHECK_HAS(err.message, "got 'qq=b'");
  CHECK(!memcmp(&c, &before, sizeof c)); /* unchanged */
  CHECK(!rs_calib_columns_rename(&c, "mx=", &err));
  CHECK(!rs_calib_columns_rename(&c, "mx=a,", &err));
  rs_calib_columns_default(&c);

  /* refusals: the CSV reader's place, a sensor with only some columns, no rows */
  CHECK(!read_text("mx,my,mz\n1,x,3\n", &c, RS_CALIB_IN_MAG, 0, &v, &err));
  CHECK(err.line == 2 && !strcmp(err.field, "my") && v.n == 0 && v.m == NULL);
  CHECK(!read_text("mx,my\n1,2\n", &c, RS_CALIB_IN_MAG, 0, &v, &err));
  CHECK(err.code == RS_ERR_MISSING);
  CHECK(!read_text("mx,my,mz,ax\n1,2,3,4\n", &c, RS_CALIB_IN_MAG, RS_CALIB_IN_ACCEL, &v, &err));
  CHECK_HAS(err.message, "the accelerometer needs all three columns");
  CHECK(!read_text("mx,my,mz\n", &c, RS_CALIB_IN_MAG, 0, &v, &err));
  CHECK_HAS(err.message, "no data rows");

  /* readings from elsewhere, appended */
  rs_calib_vectors s = {0};
  double m[3] = {1, 2, 3};
  for (int i = 0; i < 5000; i++)
    CHECK(rs_calib_vectors_append(&s, i * 0.01, i % 2 ? m : NULL, NULL, m));
  CHECK(s.n == 5000 && s.cap >= 5000 && s.m[1][2] == 3 && isnan(s.m[0][0]) && isnan(s.a[7][1]));
  CHECK(s.g[4999][0] == 1 && s.line[4999] == 0 && s.t[4999] == 4999 * 0.01);
  rs_calib_vectors_free(&s);
  printf("calib-input: all checks passed\n");
  return 0;
}
