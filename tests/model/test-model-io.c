/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The model's text formats: input, truth and output CSV; the airframe file. */
#include <stdlib.h>
#include <string.h>

#include "model-check.h"
#include "rs_airframe.h"
#include "rs_compare.h"
#include "rs_model_io.h"
#include "rs_maths.h"

static bool parse(const char *text, rs_model_input *in, rs_error *err) {
  return rs_model_input_parse(text, strlen(text), NULL, in, err);
}

static void test_input(void) {
  rs_model_input in;
  rs_error err;
  /* any order, extra columns, comments; empty field = no field sample */
  CHECK(parse("# a comment\nax,t,extra,gz,gy,gx,ay,az,mx,my,mz\n"
              "0.1,0.00,7,0.3,0.2,0.1,0.2,-9.8,20,1,43\n"
              "0.1,0.01,7,0.3,0.2,0.1,0.2,-9.8,,,\n",
              &in, &err));
  CHECK(in.n == 2 && in.n_mag == 1 && in.has_gyro && in.has_mag && !in.has_dangle);
  CHECK(in.s[0].has_mag && !in.s[1].has_mag);
  CHECK_NEAR(in.s[1].t, 0.01, 0);
  CHECK_NEAR(in.s[0].gyro[0], 0.1, 0);
  CHECK_NEAR(in.s[0].gyro[2], 0.3, 0);
  CHECK_NEAR(in.s[0].accel[2], -9.8, 0);
  CHECK(in.line[1] == 4);
  rs_model_input_free(&in);
  /* BROAD's names */
  CHECK(parse("t_s,gyr_x_rad_s,gyr_y_rad_s,gyr_z_rad_s,acc_x_m_s2,acc_y_m_s2,acc_z_m_s2,"
              "mag_x_uT,mag_y_uT,mag_z_uT,opt_qw\n0,1,2,3,4,5,6,7,8,9,nan\n",
              &in, &err));
  CHECK(in.n == 1 && in.s[0].gyro[1] == 2 && in.s[0].accel[0] == 4 && in.s[0].mag[2] == 9);
  rs_model_input_free(&in);
  /* our delta angle ends at t; the export's starts there */
  CHECK(parse("t,dtheta_x,dtheta_y,dtheta_z,dt,ax,ay,az\n1.0,0.01,0,0,0.04,0,0,-9.8\n", &in, &err));
  CHECK(in.s[0].has_dangle && !in.s[0].has_gyro && in.s[0].t == 1.0 && in.s[0].dangle_dt == 0.04);
  rs_model_input_free(&in);
  CHECK(parse("t_s,ax_m_s2,ay_m_s2,az_m_s2,gx_rad_s,gy_rad_s,gz_rad_s,dt_s,dthx_rad,dthy_rad,"
              "dthz_rad,n,held\n1.0,0,0,-9.8,0.25,0,0,0.04,0.01,0,0,4,0\n",
              &in, &err));
  CHECK(in.s[0].has_dangle && in.s[0].has_gyro);
  CHECK_NEAR(in.s[0].t, 1.04, 1e-12);
  CHECK_NEAR(in.s[0].dangle[0], 0.01, 0);
  rs_model_input_free(&in);
  /* the axis mapping applies to every vector */
  rs_axes ax;
  CHECK(rs_axes_parse("x,-y,-z", &ax, NULL));
  const char *t1 = "t,gx,gy,gz,ax,ay,az,mx,my,mz\n0,1,2,3,4,5,6,7,8,9\n";
  CHECK(rs_model_input_parse(t1, strlen(t1), &ax, &in, &err));
  CHECK(in.s[0].gyro[1] == -2 && in.s[0].accel[2] == -6 && in.s[0].mag[1] == -8);
  rs_model_input_free(&in);
  /* errors name the line and what to do */
  CHECK(!parse("t,gx,gy,gz,ax,ay,az\n0,0,0,0,0,0,-9.8\n0.01,0,x,0,0,0,-9.8\n", &in, &err));
  CHECK(strstr(err.message, "line 3") && strstr(err.message, "gy"));
  CHECK(err.line == 3 && !strcmp(err.field, "gy") && err.code == RS_ERR_SYNTAX);
  CHECK(!parse("t,gx,gy,ax,ay,az\n0,0,0,0,0,-9.8\n", &in, &err));
  CHECK(strstr(err.message, "gx,gy,gz"));
  CHECK(!parse("t,gx,gy,gz\n0,0,0,0\n", &in, &err));
  CHECK(strstr(err.message, "ax,ay,az"));
  CHECK(!parse("t,gx,gy,gz,ax,ay,az,mx,my,mz\n0,0,0,0,0,0,-9.8,1,,3\n", &in, &err));
  CHECK(strstr(err.message, "line 2") && strstr(err.message, "all given or all empty"));
  CHECK(!parse("t,dtheta_x,dtheta_y,dtheta_z,dt,ax,ay,az\n0,0,0,0,0,0,0,-9.8\n", &in, &err));
  CHECK(strstr(err.message, "positive"));
  CHECK(!parse("t,gx,gy,gz,ax,ay,az\n", &in, &err));
  CHECK(strstr(err.message, "no data rows"));
  CHECK(in.n == 0 && in.s == NULL);
}

static void test_truth(void) {
  rs_model_truth tr;
  rs_error err;
  const char *t = "t,qw,qx,qy,qz,movement\n0,1,0,0,0,0\n0.1,nan,nan,nan,nan,1\n"
                  "0.2,0.70710678,0,0,0.70710678,1\n";
  CHECK(rs_model_truth_parse(t, strlen(t), false, &tr, &err));
  CHECK(tr.n == 3 && tr.mask && tr.mask[0] == 0 && tr.mask[2] == 1);
  CHECK(!rs_q_finite(tr.q[1]));
  rs_model_truth_free(&tr);
  /* ENU: the identity (x east, y north) is a yaw of 90 deg in NED */
  const char *e = "t_s,opt_qw,opt_qx,opt_qy,opt_qz\n0,1,0,0,0\n";
  CHECK(rs_model_truth_parse(e, strlen(e), true, &tr, &err));
  double roll, pitch, yaw;
  rs_q_to_euler(&roll, &pitch, &yaw, tr.q[0]);
  CHECK_NEAR(yaw, 90 * RS_DEG, 1e-9);
  CHECK_NEAR(fabs(roll), 180 * RS_DEG, 1e-9); /* ENU's z is up: the body turns over */
  rs_model_truth_free(&tr);
  const char *back = "t,qw,qx,qy,qz\n1,1,0,0,0\n0.5,1,0,0,0\n";
  CHECK(!rs_model_truth_parse(back, strlen(back), false, &tr, &err));
  CHECK(strstr(err.message, "line 3") && strstr(err.message, "time goes back"));
  CHECK(err.line == 3);
  const char *bad = "t,qw,qx,qy,qz\n1,1,0,0,abc\n";
  CHECK(!rs_model_truth_parse(bad, strlen(bad), false, &tr, &err));
  CHECK(strstr(err.message, "line 2") && strstr(err.message, "qz"));
  /* interpolation between truth samples */
  const char *two = "t,qw,qx,qy,qz\n0,1,0,0,0\n1,0.70710678,0,0,0.70710678\n";
  CHECK(rs_model_truth_parse(two, strlen(two), false, &tr, &err));
  double q[4];
  size_t hint = 0;
  CHECK(rs_series_at(tr.t, (const double(*)[4])tr.q, tr.n, 0.5, 2.0, &hint, q));
  rs_q_to_euler(NULL, NULL, &yaw, q);
  CHECK_NEAR(yaw, 45 * RS_DEG, 1e-6);
  CHECK(!rs_series_at(tr.t, (const double(*)[4])tr.q, tr.n, 0.5, 0.5, &hint, q)); /* gap */
  CHECK(!rs_series_at(tr.t, (const double(*)[4])tr.q, tr.n, 1.5, 2.0, &hint, q)); /* after */
  rs_model_truth_free(&tr);
}

static void test_output(void) {
  rs_strbuf b = RS_STRBUF_INIT;
  rs_model_output_header(&b);
  double q[4];
  rs_q_from_euler(q, 10 * RS_DEG, -20 * RS_DEG, 30 * RS_DEG);
  rs_model_output_row(&b, 1.5, q);
  const char *s = rs_strbuf_str(&b);
  const char *head = "t,qw,qx,qy,qz,roll_deg,pitch_deg,yaw_deg\n1.5,";
  CHECK(!strncmp(s, head, strlen(head)));
  CHECK(strstr(s, ",10,-20,30\n") != NULL);
  rs_strbuf_free(&b);
}

static void test_airframe_file(void) {
  rs_airframe a, b;
  rs_error err;
  unsigned absent;
  rs_airframe_default(&a);
  a.mass = 1.7;
  a.J[2] = 0.05;
  rs_strbuf s = RS_STRBUF_INIT;
  CHECK(rs_airframe_to_json(&a, &s));
  CHECK(rs_airframe_from_json(s.data, s.len, &b, &absent, &err));
  CHECK(b.mass == a.mass && b.J[2] == a.J[2] && b.c_T == a.c_T && b.w_b == a.w_b);
  CHECK(b.n_rotors == 4 && b.frame == RS_AIRFRAME_X && b.rotor[2].spin == -1);
  CHECK(absent == 0 || absent == (1u << 9)); /* only "rotors" (a custom layout) left out */
  rs_strbuf_free(&s);
  /* a custom hexacopter survives a round trip */
  CHECK(rs_airframe_layout(&a, RS_AIRFRAME_X, 6, 0.3));
  a.frame = RS_AIRFRAME_CUSTOM;
  a.rotor[0].angle = 33 * RS_DEG;
  CHECK(rs_airframe_to_json(&a, &s));
  CHECK(rs_airframe_from_json(s.data, s.len, &b, NULL, &err));
  CHECK(b.n_rotors == 6 && b.frame == RS_AIRFRAME_CUSTOM);
  CHECK_NEAR(b.rotor[0].angle, 33 * RS_DEG, 1e-12);
  CHECK(b.rotor[1].spin == -1);
  rs_strbuf_free(&s);
  /* the airframe tool's keys, the rest from the lesson */
  const char *tool = "{\"name\": \"q\", \"mass_kg\": 2.0, \"gravity_m_s2\": 9.8, "
                     "\"inertia_kg_m2\": [0.02, 0.02, 0.04], \"frame\": \"plus\", "
                     "\"rotor_count\": 4, \"arm_m\": 0.2, \"c_T_N_s2\": 1.105e-5}";
  CHECK(rs_airframe_from_json(tool, strlen(tool), &b, &absent, &err));
  CHECK(b.frame == RS_AIRFRAME_PLUS && b.rotor[1].angle == 90 * RS_DEG && b.arm == 0.2);
  CHECK_NEAR(rs_airframe_hover_throttle(&b), 0.7032, 5e-5);
  CHECK(absent & (1u << 10)); /* C_R_rad_s came from the lesson */
  /* what the defaults filled in: a plus frame has no use for "rotors" */
  unsigned used = rs_airframe_defaulted_keys(absent);
  CHECK(used & (1u << 10));
  CHECK(!(used & (1u << 9)) && (absent & (1u << 9)));
  CHECK(!(used & 7u)); /* format, version (absent), name (given) */
  /* an explicit rotor list: frame, rotor_count and arm_m are not read */
  const char *listed = "{\"rotors\": [{\"angle_deg\": 0, \"arm_m\": 0.2, \"spin\": 1},"
                       " {\"angle_deg\": 120, \"arm_m\": 0.2, \"spin\": -1},"
                       " {\"angle_deg\": 240, \"arm_m\": 0.2, \"spin\": 1}]}";
  bool listed_ok = rs_airframe_from_json(listed, strlen(listed), &b, &absent, &err);
  if (!listed_ok)
    fprintf(stderr, "%s\n", err.message);
  CHECK(listed_ok);
  used = rs_airframe_defaulted_keys(absent);
  CHECK(!(used & (1u << 6 | 1u << 7 | 1u << 8 | 1u << 9)) && (used & (1u << 3)));
  /* errors */
  const char *bad[] = {
      "{\"mass\": 1.4}",             /* unknown key */
      "{\"mass_kg\": \"heavy\"}",    /* wrong type */
      "{\"inertia_kg_m2\": [1, 2]}", /* wrong length */
      "{\"frame\": \"h\"}",          /* unknown frame */
      "{\"frame\": \"custom\"}",     /* no rotor list */
      "{\"rotor_count\": 4.5}",      /* not whole */
      "{\"mass_kg\": 30}",           /* cannot lift */
      "{\"throttle_max\": 1.5}",     /* out of range */
      "[1, 2]",                      /* not an object */
      "{\"mass_kg\": 1.4,}",         /* syntax */
      "{\"rotors\": [{\"angle_deg\": 0, \"arm_m\": 0.2, \"spin\": 2}, {\"angle_deg\": 180, "
      "\"arm_m\": 0.2, \"spin\": -1}]}", /* spin 2 */
  };
  const char *why[] = {"unknown key \"mass\"",
                       "must be a number",
                       "inertia_kg_m2",
                       "\"frame\"",
                       "rotors",
                       "whole number",
                       "full throttle",
                       "throttle_min",
                       "one JSON object",
                       "line 1",
                       "spin"};
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    bool ok = rs_airframe_from_json(bad[i], strlen(bad[i]), &b, NULL, &err);
    CHECK(!ok);
    if (ok || !strstr(err.message, why[i]))
      fprintf(stderr, "case %zu: \"%s\" -> %s\n", i, bad[i], ok ? "accepted" : err.message);
    CHECK(!ok && strstr(err.message, why[i]));
  }
}

int main(void) {
  test_input();
  test_truth();
  test_output();
  test_airframe_file();
  CHECK_DONE();
}
