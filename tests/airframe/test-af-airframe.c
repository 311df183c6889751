/* SPDX-License-Identifier: GPL-3.0-or-later */
/* An airframe from parts and fits: where each value comes from, the
 * refusals, and the written file. */
#include <math.h>

#include "check.h"
#include "motor-sim.h"
#include "rs_af_airframe.h"
#include "rs_flight.h"
#include "rs_json.h"

static const char *quad =
    "{\"name\": \"q\", \"units\": \"g_cm\", \"frame\": \"x\", \"total_mass\": 1200,\n"
    " \"motor\": {\"mass\": 50, \"distance\": 20, \"height\": 3, \"radius\": 1.4},\n"
    " \"esc\": {\"mass\": 20, \"width\": 2.5, \"length\": 4.5, \"distance\": 10},\n"
    " \"hub\": {\"radius\": 6, \"height\": 4},\n"
    " \"arm\": {\"mass\": 30, \"radius\": 0.8, \"length\": 14}%s}";

static rs_af_parts_file parts(const char *extra) {
  char text[1024];
  /* the format is a literal above; extra is a tail of JSON members */
  size_t n = strlen(quad);
  const char *mark = strstr(quad, "%s");
  CHECK(mark && n + strlen(extra) < sizeof text);
  memcpy(text, quad, (size_t)(mark - quad));
  strcpy(text + (mark - quad), extra);
  strcat(text, mark + 2);
  rs_af_parts_file pf;
  rs_error err;
  if (rs_af_parts_parse(text, strlen(text), &pf, &err) != RS_AF_OK)
    fprintf(stderr, "%s\n", err.message);
  CHECK(rs_af_parts_parse(text, strlen(text), &pf, &err) == RS_AF_OK);
  return pf;
}

static void test_origins(void) {
  rs_af_parts_file pf = parts(", \"propulsion\": {\"J_RP\": 2e-5}");
  rs_af_propulsion fitted;
  rs_af_propulsion_init(&fitted);
  fitted.value[RS_AF_P_C_R] = 1100.0;
  fitted.se[RS_AF_P_C_R] = 1.0;
  fitted.value[RS_AF_P_OMEGA_B] = -120.0;
  fitted.value[RS_AF_P_C_T] = 1.2e-5;
  rs_af_airframe af;
  rs_error err;
  CHECK(rs_af_airframe_build(&pf, &fitted, &af, &err) == RS_AF_OK);
  CHECK(af.origin[RS_AF_P_C_R] == RS_AF_FROM_FITS && af.prop.value[RS_AF_P_C_R] == 1100.0);
  CHECK(af.prop.se[RS_AF_P_C_R] == 1.0);
  CHECK(af.origin[RS_AF_P_J_RP] == RS_AF_FROM_PARTS && af.prop.value[RS_AF_P_J_RP] == 2e-5);
  CHECK(af.origin[RS_AF_P_C_M] == RS_AF_FROM_DEFAULT && af.prop.value[RS_AF_P_C_M] == 1.779e-7);
  CHECK(af.origin[RS_AF_P_T_M] == RS_AF_FROM_DEFAULT && af.prop.value[RS_AF_P_T_M] == 0.062);
  CHECK_NEAR(af.mass, 1.2, 1e-12);
  CHECK_NEAR(af.J[2], 1.2503186667e-2, 1e-11);
  CHECK(af.frame == RS_AF_FRAME_X && af.rotors == 4 && af.arm == 0.2);
  /* σ* = (sqrt(m g / (4 c_T)) - ϖ_b) / C_R with the lesson's g = 9.8 */
  CHECK_NEAR(af.hover_throttle, (sqrt(1.2 * 9.8 / (4 * 1.2e-5)) + 120.0) / 1100.0, 1e-12);

  /* the lesson's airframe reproduces its hover throttle 0.6085 at 1.4 kg */
  pf = parts(", \"propulsion\": {}");
  pf.parts.hub.mass += 0.2; /* 1.4 kg */
  CHECK(rs_af_airframe_build(&pf, NULL, &af, &err) == RS_AF_OK);
  CHECK_NEAR(af.mass, 1.4, 1e-12);
  CHECK_NEAR(af.hover_throttle, 0.6085, 5e-5);
}

static void test_refusals(void) {
  rs_af_parts_file pf = parts(", \"propulsion\": {\"c_T\": 1e-5}");
  rs_af_propulsion fitted;
  rs_af_propulsion_init(&fitted);
  fitted.value[RS_AF_P_C_T] = 1.1e-5;
  rs_af_airframe af;
  rs_error err;
  CHECK(rs_af_airframe_build(&pf, &fitted, &af, &err) == RS_AF_ERR_OPTION);
  CHECK_HAS(err.message, "c_T is both fitted");
  /* grams typed as kilograms: 1200 kg cannot hover on these motors */
  pf = parts("");
  pf.parts.hub.mass = 1200.0;
  CHECK(rs_af_airframe_build(&pf, NULL, &af, &err) == RS_AF_ERR_RANGE);
  CHECK_HAS(err.message, "cannot hover");
  pf = parts(", \"propulsion\": {\"T_m\": -0.1}");
  CHECK(rs_af_airframe_build(&pf, NULL, &af, &err) == RS_AF_ERR_RANGE);
  CHECK_HAS(err.message, "must be positive");
}

static void test_written(void) {
  rs_af_parts_file pf = parts("");
  rs_af_airframe af;
  rs_error err;
  CHECK(rs_af_airframe_build(&pf, NULL, &af, &err) == RS_AF_OK);
  rs_strbuf b = RS_STRBUF_INIT;
  CHECK(rs_af_airframe_write(&b, &af));
  rs_error je;
  rs_json *root = rs_json_parse(b.data, b.len, &je);
  CHECK(root);
  double v, J[3];
  CHECK(rs_json_number(rs_json_get(root, "mass_kg"), &v) && v == af.mass);
  CHECK(rs_json_numbers(rs_json_get(root, "inertia_kg_m2"), J, 3) && J[0] == af.J[0] &&
        J[2] == af.J[2]);
  CHECK(rs_json_number(rs_json_get(root, "c_T_N_s2"), &v) && v == af.prop.value[RS_AF_P_C_T]);
  CHECK(rs_json_number(rs_json_get(root, "T_m_s"), &v) && v == af.prop.value[RS_AF_P_T_M]);
  CHECK(rs_json_number(rs_json_get(root, "arm_m"), &v) && v == 0.2);
  CHECK_STR(rs_json_string(rs_json_get(root, "frame"), NULL), "x");
  CHECK_STR(rs_json_string(rs_json_get(root, "format"), NULL), "rigscope-airframe");
  rs_json_free(root);

  /* the model reads back exactly what was built, every key present */
  rs_airframe back;
  unsigned absent = ~0u;
  rs_error why;
  CHECK(rs_airframe_from_json(b.data, b.len, &back, &absent, &why));
  const rs_airframe *m = &af.model;
  unsigned rotors_bit = 0; /* only "rotors", the explicit layout a custom frame needs, is absent */
  for (int k = 0; rs_airframe_json_keys[k]; k++)
    if (!strcmp(rs_airframe_json_keys[k], "rotors"))
      rotors_bit = 1u << k;
  CHECK(rotors_bit && absent == rotors_bit);
  CHECK(back.mass == m->mass && back.J[0] == m->J[0] && back.J[1] == m->J[1] &&
        back.J[2] == m->J[2]);
  CHECK(back.frame == m->frame && back.n_rotors == m->n_rotors && back.arm == m->arm);
  CHECK(back.C_R == m->C_R && back.w_b == m->w_b && back.c_T == m->c_T && back.c_M == m->c_M);
  CHECK(back.T_m == m->T_m && back.J_RP == m->J_RP && back.g == m->g);
  for (int i = 0; i < m->n_rotors; i++)
    CHECK(back.rotor[i].angle == m->rotor[i].angle && back.rotor[i].arm == m->rotor[i].arm &&
          back.rotor[i].spin == m->rotor[i].spin);
  CHECK_STR(back.name, "q");
  CHECK_NEAR(rs_airframe_hover_throttle(&back), af.hover_throttle, 1e-15);
  rs_strbuf_free(&b);

  /* a plus hexacopter too */
  pf.parts.frame = RS_AF_FRAME_PLUS;
  pf.parts.rotors = 6;
  pf.parts.hub.mass = 0.5;
  CHECK(rs_af_airframe_build(&pf, NULL, &af, &err) == RS_AF_OK);
  CHECK(rs_af_airframe_write(&b, &af));
  CHECK(rs_airframe_from_json(b.data, b.len, &back, NULL, &why));
  CHECK(back.n_rotors == 6 && back.frame == RS_AIRFRAME_PLUS && back.mass == af.mass);
  rs_strbuf_free(&b);
}

/* The whole chain: a simulated motor test of the lesson's propulsor is
 * fitted, put on the test quad, and the model's flight scenario flies it:
 * hover, then roll/pitch doublets and yaw steps, staying controlled. */
static void test_model_flies_it(void) {
  sim_motor m = sim_lesson();
  sim_segment seg[32];
  size_t nseg = sim_lesson_schedule(seg, 32);
  sim_log l = sim_run(&m, seg, nseg);
  rs_af_motor_log log = sim_as_log(&l, &m);
  rs_af_fit_run runs[RS_AF_FIT_KINDS];
  size_t n = rs_af_motor_fit_many(&log, NULL, 0, NULL, runs);
  CHECK(n == 4);
  rs_af_propulsion fitted;
  rs_af_propulsion_init(&fitted);
  for (size_t i = 0; i < n; i++) {
    CHECK(runs[i].status == RS_AF_OK);
    const rs_af_fit *f = &runs[i].fit;
    switch (runs[i].kind) {
    case RS_AF_FIT_SPEED:
      fitted.value[RS_AF_P_C_R] = rs_af_fit_param(f, "C_R", NULL);
      fitted.value[RS_AF_P_OMEGA_B] = rs_af_fit_param(f, "omega_b", NULL);
      break;
    case RS_AF_FIT_THRUST: fitted.value[RS_AF_P_C_T] = rs_af_fit_param(f, "c_T", NULL); break;
    case RS_AF_FIT_TORQUE: fitted.value[RS_AF_P_C_M] = rs_af_fit_param(f, "c_M", NULL); break;
    case RS_AF_FIT_STEP: fitted.value[RS_AF_P_T_M] = rs_af_fit_param(f, "T_m", NULL); break;
    default: CHECK(0);
    }
  }
  rs_af_fit_runs_clear(runs, n);
  sim_free(&l);

  rs_af_parts_file pf = parts("");
  rs_af_airframe af;
  rs_error err;
  CHECK(rs_af_airframe_build(&pf, &fitted, &af, &err) == RS_AF_OK);
  CHECK(af.model.n_rotors == 4 && af.model.frame == RS_AIRFRAME_X && af.model.mass == af.mass);
  CHECK(af.model.J[2] == af.J[2] && af.model.c_T == fitted.value[RS_AF_P_C_T]);
  CHECK(af.model.rotor[0].arm == 0.2);
  rs_flight fl;
  CHECK(rs_flight_init(&fl, &af.model));
  rs_flight_set_manoeuvre(&fl, RS_MANOEUVRE_ATTITUDE_STEPS, NULL);
  double max_tilt = 0.0, max_alt_err = 0.0;
  rs_flight_truth tr;
  for (int i = 0; i < 20 * 500; i++) { /* 20 s at 500 Hz */
    rs_flight_step(&fl, 0.002);
    rs_flight_truth_get(&fl, &tr);
    CHECK(isfinite(tr.roll) && isfinite(tr.pitch) && isfinite(tr.p[2]));
    max_tilt = fmax(max_tilt, fmax(fabs(tr.roll), fabs(tr.pitch)));
    max_alt_err = fmax(max_alt_err, fabs(tr.p[2] + 10.0));
  }
  /* 10° doublets: the attitude follows them without running away */
  CHECK(max_tilt > 5.0 * M_PI / 180.0 && max_tilt < 25.0 * M_PI / 180.0);
  if (getenv("RS_TEST_VERBOSE"))
    fprintf(stderr, "max tilt %.2f deg, altitude error %.3f m\n", max_tilt * 180.0 / M_PI,
            max_alt_err);
  CHECK(max_alt_err < 2.0);
  CHECK(tr.rotor[0] > 0.5 * rs_airframe_hover_speed(&af.model));

  /* at the lesson's 1.4 kg the fitted propulsion gives back its hover
   * throttle 0.6085 (000_…) */
  pf.parts.hub.mass += 0.2;
  CHECK(rs_af_airframe_build(&pf, &fitted, &af, &err) == RS_AF_OK);
  CHECK_NEAR(af.mass, 1.4, 1e-12);
  if (getenv("RS_TEST_VERBOSE"))
    fprintf(stderr, "hover throttle at 1.4 kg from the fits: %.4f\n", af.hover_throttle);
  CHECK_NEAR(af.hover_throttle, 0.6085, 0.002);
}

int main(void) {
  test_model_flies_it();
  test_origins();
  test_refusals();
  test_written();
  return 0;
}
