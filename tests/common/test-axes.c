/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Axis mapping specs: parsing, refusals, and the algebra of all 48. */
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "rs_axes.h"

static rs_axes parsed(const char *spec) {
  rs_axes a;
  rs_error err;
  if (!rs_axes_parse(spec, &a, &err))
    fprintf(stderr, "%s\n", err.message);
  CHECK(rs_axes_parse(spec, &a, &err));
  return a;
}

static void refuse(const char *spec, const char *says) {
  rs_axes a = rs_axes_identity(), before = a;
  rs_error err;
  CHECK(!rs_axes_parse(spec, &a, &err));
  CHECK_HAS(err.message, says);
  CHECK(err.code == RS_ERR_SYNTAX);
  CHECK(!rs_axes_parse(spec, &a, NULL) && rs_axes_equal(&a, &before)); /* untouched */
}

int main(void) {
  /* the rig's default: chip x forward, y left, z up -> body x fwd, y right, z down */
  rs_axes rig = parsed(RS_AXES_DEFAULT);
  double v[3] = {1, 2, 3};
  rs_axes_apply(&rig, v, v);
  CHECK(v[0] == 1 && v[1] == -2 && v[2] == -3);
  CHECK(rs_axes_det(&rig) == 1);

  rs_axes dflt;
  rs_axes_default(&dflt);
  CHECK(rs_axes_equal(&rig, &dflt));
  rs_axes a = parsed(" +Z , x ,- Y");
  double in[3] = {10, 20, 30}, out[3];
  rs_axes_apply(&a, in, out);
  CHECK(out[0] == 30 && out[1] == 10 && out[2] == -20);
  char buf[RS_AXES_SPEC_LEN];
  rs_axes_format(&a, buf, sizeof buf);
  CHECK_STR(buf, "z,x,-y");
  rs_axes_format(&a, buf, 4); /* truncated, still terminated */
  CHECK_STR(buf, "z,x");
  rs_axes mirror = parsed("y,x,z"), flip = parsed("-x,y,z"), cyc = parsed("y,z,x");
  CHECK(rs_axes_det(&mirror) == -1 && rs_axes_det(&flip) == -1 && rs_axes_det(&cyc) == 1);

  refuse("x,x,z", "'x' is used twice");
  refuse("x,y", "three items");
  refuse("x,y,z,x", "text after the third");
  refuse("a,b,c", "item 1 is not x, y or z");
  refuse("", "item 1 is missing");
  refuse("x,-y,-", "item 3 is missing");
  refuse("xy,z,x", "three items");
  refuse("x;y;z", "three items");

  /* all 48 signed permutations: format/parse, inverse, composition, matrix */
  rs_axes all[48];
  int n = 0;
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int p = 0; p < 6; p++)
    for (int s = 0; s < 8; s++) {
      rs_axes x;
      for (int i = 0; i < 3; i++) {
        x.axis[i] = (int8_t)perms[p][i];
        x.sign[i] = (int8_t)((s >> i) & 1 ? -1 : 1);
      }
      all[n++] = x;
    }
  rs_axes id = rs_axes_identity();
  for (int i = 0; i < 48; i++) {
    rs_axes_format(&all[i], buf, sizeof buf);
    rs_axes back = parsed(buf);
    CHECK(rs_axes_equal(&back, &all[i]));
    rs_axes inv = rs_axes_invert(&all[i]);
    rs_axes c1 = rs_axes_compose(&all[i], &inv), c2 = rs_axes_compose(&inv, &all[i]);
    CHECK(rs_axes_equal(&c1, &id) && rs_axes_equal(&c2, &id));
    double m[3][3];
    rs_axes_matrix(&all[i], m);
    double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                 m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                 m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    CHECK(det == rs_axes_det(&all[i]));
    for (int j = 0; j < 48; j++) {
      /* compose(first, then) applied equals then(first(in)) */
      rs_axes c = rs_axes_compose(&all[i], &all[j]);
      double mid[3], want[3], got[3];
      rs_axes_apply(&all[i], in, mid);
      rs_axes_apply(&all[j], mid, want);
      rs_axes_apply(&c, in, got);
      CHECK(!memcmp(want, got, sizeof got));
      for (int r = 0; r < 3; r++)
        CHECK(m[r][0] * in[0] + m[r][1] * in[1] + m[r][2] * in[2] == mid[r]);
    }
  }
  printf("axes: all checks passed\n");
  return 0;
}
