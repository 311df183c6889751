/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "sim_flight.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

#include <math.h>
#include <stdlib.h>

#include "rs_flight.h"
#include "rs_maths.h"

#define STEP_S 0.001
#define KEEP 4096 /* samples kept: 4 s */

typedef struct {
  double q[4];
  double w[3], f[3], p[3];
} sample;

struct sim_flight {
  rs_flight fl;
  sample s[KEEP];
  long n; /* samples made; sample i is at time i * STEP_S */
};

static void take(sim_flight *f) {
  rs_flight_truth tr;
  rs_flight_truth_get(&f->fl, &tr);
  sample *s = &f->s[f->n % KEEP];
  rs_q_copy(s->q, tr.q);
  for (int i = 0; i < 3; i++) {
    s->w[i] = tr.w[i];
    s->f[i] = tr.specific_force[i];
    s->p[i] = tr.p[i];
  }
  f->n++;
}

/* An airframe file (docs/model.md) read over the lesson's defaults. */
static int load_airframe(const char *path, rs_airframe *af, char *err, size_t err_len) {
  FILE *in = fopen(path, "rb");
  if (!in) {
    snprintf(err, err_len, "cannot read the airframe file %s: %s", path, strerror(errno));
    return -1;
  }
  char *text = NULL;
  size_t len = 0, cap = 0;
  for (;;) {
    if (len + 4096 > cap) {
      char *t = realloc(text, cap = cap * 2 + 8192);
      if (!t)
        break;
      text = t;
    }
    size_t n = fread(text + len, 1, cap - len, in);
    len += n;
    if (n == 0)
      break;
  }
  fclose(in);
  rs_error why = {0};
  int ok = text && rs_airframe_from_json(text, len, af, NULL, &why);
  free(text);
  if (!ok) {
    snprintf(err, err_len, "the airframe file %s: %s", path,
             why.message[0] ? why.message : "out of memory");
    return -1;
  }
  return 0;
}

int sim_flight_check_airframe(const char *path, char *err, size_t err_len) {
  rs_airframe af;
  return load_airframe(path, &af, err, err_len);
}

sim_flight *sim_flight_new(double altitude, const char *airframe_path) {
  rs_airframe af;
  char err[400];
  if (airframe_path && load_airframe(airframe_path, &af, err, sizeof err) != 0) {
    fprintf(stderr, "rig-sim: %s\n", err);
    return NULL;
  }
  sim_flight *f = calloc(1, sizeof *f);
  if (!f || !rs_flight_init(&f->fl, airframe_path ? &af : NULL)) {
    free(f);
    return NULL;
  }
  rs_manoeuvre_params mp;
  rs_manoeuvre_params_default(&mp);
  mp.altitude = altitude;
  f->fl.mc.x.p[2] = -altitude; /* rs_flight_init hovers at its default */
  rs_flight_set_manoeuvre(&f->fl, RS_MANOEUVRE_ATTITUDE_STEPS, &mp);
  take(f);
  return f;
}

void sim_flight_free(sim_flight *f) { free(f); }

void sim_flight_truth(sim_flight *f, double t, double q[4], double rate[3], double f_body[3],
                      double p_ned[3]) {
  if (t < 0)
    t = 0;
  long want = (long)floor(t / STEP_S) + 1; /* need samples up to i+1 */
  while (f->n <= want) {
    rs_flight_step(&f->fl, STEP_S);
    take(f);
  }
  long i = (long)floor(t / STEP_S);
  if (i < f->n - KEEP + 1)
    i = f->n - KEEP + 1; /* older than what is kept: the oldest */
  double x = t / STEP_S - (double)i;
  if (x < 0)
    x = 0;
  if (x > 1)
    x = 1;
  const sample *a = &f->s[i % KEEP], *b = &f->s[(i + 1) % KEEP];
  /* between the two samples, on the same side of the double cover */
  double sign = a->q[0] * b->q[0] + a->q[1] * b->q[1] + a->q[2] * b->q[2] + a->q[3] * b->q[3] < 0
                    ? -1.0
                    : 1.0;
  for (int k = 0; k < 4; k++)
    q[k] = a->q[k] + (sign * b->q[k] - a->q[k]) * x;
  rs_q_normalize(q);
  rs_q_make_positive(q);
  for (int k = 0; k < 3; k++) {
    rate[k] = a->w[k] + (b->w[k] - a->w[k]) * x;
    f_body[k] = a->f[k] + (b->f[k] - a->f[k]) * x;
    p_ned[k] = a->p[k] + (b->p[k] - a->p[k]) * x;
  }
}
