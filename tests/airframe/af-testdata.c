/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Test data for the airframe tools, and a check of what they recovered.
 *
 *   af-testdata log lesson|rig|duty004 [SEED]   simulated motor-test CSV on stdout
 *   af-testdata parts                          the test quad's parts file (g/cm) on stdout
 *   af-testdata check FITS.json [SEED]          compare fits with the simulation's truth,
 *                                              print the table, exit 1 if off
 *
 * lesson: the seed lesson's propulsor (000_…: C_R 1148, ϖ_b -141.4, c_T
 * 1.105e-5, c_M 1.779e-7) with T_m 0.062 s (004_…), throttle 0..1, omega
 * in rad/s, thrust in N, torque in N m. rig: the same motor logged as the
 * seed 003 rig does: throttle in %, rpm, raw scale grams on a thrust lever
 * b/h = 0.1/0.2 and a torque arm L = 0.05 m. duty004: seed 004's quadratic
 * duty curves with the throttle as ESC pulse width in µs.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "motor-sim.h"
#include "rs_af_io.h"
#include "rs_csv.h"

static int usage(void) {
  fprintf(stderr,
          "usage: af-testdata log lesson|rig|duty004 [SEED] | parts | check FITS.json [SEED]\n");
  return 2;
}

static void emit(const sim_log *l, const char *const *names, size_t nc,
                 void (*row)(const sim_log *, size_t, double *)) {
  rs_strbuf b = RS_STRBUF_INIT;
  rs_csv_writer w;
  rs_csv_writer_init(&w, &b);
  rs_csv_write_header(&w, names, nc);
  for (size_t i = 0; i < l->n; i++) {
    double v[8];
    row(l, i, v);
    rs_csv_write_row(&w, v, nc);
  }
  fputs(rs_strbuf_str(&b), stdout);
  rs_strbuf_free(&b);
}

static void row_lesson(const sim_log *l, size_t i, double *v) {
  v[0] = l->t[i];
  v[1] = l->raw[i];
  v[2] = l->omega[i];
  v[3] = l->thrust[i];
  v[4] = l->torque[i];
}

static void row_rig(const sim_log *l, size_t i, double *v) {
  v[0] = l->t[i];
  v[1] = l->raw[i];
  v[2] = l->omega[i] * 60.0 / (2.0 * M_PI);
  v[3] = l->thrust[i] / (1e-3 * RS_AF_G0) * (0.2 / 0.1); /* scale reads F = T h / b */
  v[4] = l->torque[i] / (1e-3 * RS_AF_G0 * 0.05);        /* F = M / L */
}

static void row_duty(const sim_log *l, size_t i, double *v) {
  v[0] = l->t[i];
  v[1] = l->raw[i];
  v[2] = l->omega[i];
  v[3] = l->thrust[i];
}

static int cmd_log(const char *variant, unsigned long long seed) {
  sim_motor m = sim_lesson();
  m.seed = seed;
  sim_segment seg[40];
  size_t n = sim_lesson_schedule(seg, 40);
  if (!strcmp(variant, "lesson")) {
    sim_log l = sim_run(&m, seg, n);
    const char *names[] = {"t", "throttle", "omega", "thrust", "torque"};
    emit(&l, names, 5, row_lesson);
    sim_free(&l);
  } else if (!strcmp(variant, "rig")) {
    m.unit = RS_AF_THROTTLE_PERCENT;
    sim_log l = sim_run(&m, seg, n);
    const char *names[] = {"t", "throttle", "rpm", "thrust_g", "torque_g"};
    emit(&l, names, 5, row_rig);
    sim_free(&l);
  } else if (!strcmp(variant, "duty004")) {
    m.unit = RS_AF_THROTTLE_US;
    m.use_quad = true;
    m.quad[0] = -0.00023;
    m.quad[1] = 1.5;
    m.quad[2] = -1200.0;
    m.thrust_quad = true;
    m.tq[0] = 5.86e-6;
    m.tq[1] = 0.0027;
    m.tq[2] = -10.0;
    n = 0;
    seg[n++] = (sim_segment){0.0, 1.0};
    for (int d = 1200; d <= 2000; d += 100)
      seg[n++] = (sim_segment){(d - 1000) / 1000.0, 2.0};
    sim_log l = sim_run(&m, seg, n);
    const char *names[] = {"t", "throttle", "omega", "thrust"};
    emit(&l, names, 4, row_duty);
    sim_free(&l);
  } else {
    return usage();
  }
  return 0;
}

static int cmd_parts(void) {
  fputs("{\n"
        "  \"name\": \"test quad\",\n"
        "  \"units\": \"g_cm\",\n"
        "  \"frame\": \"x\",\n"
        "  \"rotors\": 4,\n"
        "  \"motor\": {\"mass\": 50, \"distance\": 20, \"height\": 3, \"radius\": 1.4},\n"
        "  \"esc\": {\"mass\": 20, \"width\": 2.5, \"length\": 4.5, \"distance\": 10},\n"
        "  \"hub\": {\"radius\": 6, \"height\": 4},\n"
        "  \"arm\": {\"mass\": 30, \"radius\": 0.8, \"length\": 14},\n"
        "  \"total_mass\": 1200\n"
        "}\n",
        stdout);
  return 0;
}

static int cmd_check(const char *path) {
  FILE *f = fopen(path, "rb");
  if (!f) {
    perror(path);
    return 1;
  }
  rs_strbuf b = RS_STRBUF_INIT;
  char chunk[4096];
  size_t got;
  while ((got = fread(chunk, 1, sizeof chunk, f)) > 0)
    rs_strbuf_append(&b, chunk, got);
  fclose(f);
  rs_af_propulsion p;
  rs_af_propulsion_init(&p);
  rs_error err;
  if (rs_af_fits_read(rs_strbuf_str(&b), b.len, &p, &err) != RS_AF_OK) {
    fprintf(stderr, "%s: %s\n", path, err.message);
    rs_strbuf_free(&b);
    return 1;
  }
  rs_strbuf_free(&b);
  sim_motor m = sim_lesson();
  const struct {
    rs_af_param p;
    double truth, rel; /* allowed relative error */
  } rows[] = {
      {RS_AF_P_C_R, m.C_R, 0.005}, {RS_AF_P_OMEGA_B, m.omega_b, 0.03}, {RS_AF_P_C_T, m.c_T, 0.005},
      {RS_AF_P_C_M, m.c_M, 0.01},  {RS_AF_P_T_M, m.T_m, 0.03},
  };
  int bad = 0;
  printf("| parameter | true | recovered | std. error | error | error / s.e. |\n");
  printf("| --- | --- | --- | --- | --- | --- |\n");
  for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
    double v = p.value[rows[i].p], se = p.se[rows[i].p], t = rows[i].truth;
    double e = v - t;
    bool ok = isfinite(v) && fabs(e) <= 4.0 * se && fabs(e) <= rows[i].rel * fabs(t);
    printf("| %s [%s] | %.6g | %.6g | %.2g | %+.3f %% | %+.2f |%s\n", rs_af_param_name(rows[i].p),
           rs_af_param_unit(rows[i].p), t, v, se, 100.0 * e / fabs(t), e / se, ok ? "" : " OFF");
    bad |= !ok;
  }
  return bad;
}

int main(int argc, char **argv) {
  if (argc >= 3 && !strcmp(argv[1], "log"))
    return cmd_log(argv[2], argc > 3 ? strtoull(argv[3], NULL, 10) : 1);
  if (argc == 2 && !strcmp(argv[1], "parts"))
    return cmd_parts();
  if (argc >= 3 && !strcmp(argv[1], "check"))
    return cmd_check(argv[2]);
  return usage();
}
