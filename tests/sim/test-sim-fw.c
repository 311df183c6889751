/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The rig firmware on the emulated board (issue 3, part 3), its sensors:
 * it boots and streams frames that decode; the decoded values are the
 * emulated truth within quantisation and noise; delta angles over a yaw
 * sweep and in flight add up to the truth rotation; a missing
 * magnetometer, a missing or blind range sensor and a hung TWI bus behave
 * as specified.
 *   test-sim-fw RIG_SIM FIRMWARE_ELF CASE
 * Fails when rig-sim or the firmware is not there (meson builds both).
 */
#include "sim-fwrun.h"

/* ---- cases -------------------------------------------------------------------- */

static void case_boot(void) {
  if (run("boot", 8, NULL))
    goto fail;
  check_clean_link();
  CHECK(frames_text(&R.f, "boot") != NULL);
  CHECK(frames_text(&R.f, "WHO_AM_I 0x68") != NULL);
  CHECK(frames_text(&R.f, "H43 via bypass") != NULL);
  CHECK(frames_text(&R.f, "self-test pass") != NULL);
  const rs_status *s = last_status();
  if (!s)
    goto fail;
  uint8_t want = RS_SENSOR_MPU | RS_SENSOR_MAG | RS_SENSOR_MAG_BYPASS | RS_SENSOR_MAG_SELFTEST |
                 RS_SENSOR_RANGE;
  CHECK_EQ_INT(s->sensors, want);
  CHECK_EQ_INT(s->mpu_whoami, 0x68);
  CHECK_EQ_INT(s->mag_id, 'H');
  CHECK_EQ_INT(s->tx_dropped, 0);
  CHECK_EQ_INT(s->twi_errors, 0);
  /* a STATUS says how many frames went before it: its own seq */
  const rs_msg *m = frames_last(&R.f, RS_MSG_STATUS);
  CHECK_EQ_INT(s->frames_sent, m->seq);
  CHECK(s->cpu_load_pm > 0 && s->cpu_load_pm <= 500);
  /* the default rates: 5 IMU, 5 MAG, 5 RANGE frames and 1 STATUS a second */
  CHECK_NEAR(count_between(RS_MSG_IMU, 2, 7), 25, 1);
  CHECK_NEAR(count_between(RS_MSG_MAG, 2, 7), 25, 1);
  CHECK_NEAR(count_between(RS_MSG_RANGE, 2, 7), 25, 1);
  CHECK_NEAR(count_between(RS_MSG_STATUS, 2, 7), 5, 1);
  return;
fail:
  sim_test_failures++;
}

static void case_values(void) {
  const char *x[] = {"--seed", "2", "--range-m", "0.9", "--temp", "25", NULL};
  if (run("values", 8, x))
    goto fail;
  check_clean_link();
  double gb[3], ab[3];
  biases(gb, ab);
  /* IMU: every block, against truth + bias at the block's middle */
  double sum_ea[3] = {0}, sum_eg[3] = {0};
  int blocks = 0;
  for (size_t i = 0; i < R.f.n; i++) {
    const rs_msg *m = &R.f.m[i];
    if (m->type != RS_MSG_IMU)
      continue;
    const rs_imu *u = &m->u.imu;
    CHECK_EQ_INT(u->held, 0);
    double la = accel_lsb_per_ms2(u->accel_fs), lg = gyro_lsb_per_rads(u->gyro_fs);
    for (int k = 0; k < u->count; k++) {
      double t = (u->t_us + (k + 0.5) * u->n * u->period_us) * 1e-6;
      double ac[3], gc[3], a[3], g[3];
      for (int j = 0; j < 3; j++) {
        ac[j] = u->block[k].acc[j] / la;
        gc[j] = (double)u->block[k].gyr_sum[j] / u->n / lg;
      }
      chip_to_body(ac, a);
      chip_to_body(gc, g);
      for (int j = 0; j < 3; j++) {
        double ea = a[j] - (truth_at(&R.t, T_FX + j, t) + ab[j]);
        double eg = g[j] - (truth_at(&R.t, T_P + j, t) + gb[j]);
        /* 6 sigma of a 10-sample average at DLPF 3, plus a quantum */
        CHECK_NEAR(ea, 0, 0.09);
        CHECK_NEAR(eg, 0, 0.0025);
        sum_ea[j] += ea;
        sum_eg[j] += eg;
      }
      blocks++;
    }
  }
  CHECK(blocks > 100);
  for (int j = 0; j < 3 && blocks; j++) {
    CHECK_NEAR(sum_ea[j] / blocks, 0, 0.005); /* m/s^2 */
    CHECK_NEAR(sum_eg[j] / blocks, 0, 2e-4);  /* rad/s */
  }
  /* MAG: each sample against the distorted truth field */
  int samples = 0;
  for (size_t i = 0; i < R.f.n; i++) {
    const rs_msg *m = &R.f.m[i];
    if (m->type != RS_MSG_MAG)
      continue;
    const rs_mag *g = &m->u.mag;
    CHECK_EQ_INT(g->overflow, 0);
    double l = mag_lsb_per_ut(g);
    for (int k = 0; k < g->count; k++) {
      double t = (g->t_us + k * g->period_ms * 1000.0) * 1e-6;
      double c[3] = {g->xyz[k][0] / l, g->xyz[k][1] / l, g->xyz[k][2] / l}, b[3];
      chip_to_body(c, b);
      int bad = 0;
      for (int j = 0; j < 3; j++)
        bad += fabs(b[j] - truth_at(&R.t, T_MMX + j, t)) > 6 * 0.2 + 1 / l;
      if (bad)
        fprintf(stderr,
                "MAG sample %d (frame seq %u, sample %d, t %.3f s): %.2f %.2f %.2f uT, "
                "truth %.2f %.2f %.2f\n",
                samples, m->seq, k, t, b[0], b[1], b[2], truth_at(&R.t, T_MMX, t),
                truth_at(&R.t, T_MMY, t), truth_at(&R.t, T_MMZ, t));
      CHECK(!bad);
      samples++;
    }
  }
  CHECK(samples > 50);
  /* RANGE: the echo is the round trip at the speed of sound at 25 C */
  double c25 = 331.3 + 0.606 * 25;
  int echoes = 0;
  for (size_t i = 0; i < R.f.n; i++) {
    const rs_msg *m = &R.f.m[i];
    if (m->type != RS_MSG_RANGE)
      continue;
    for (int k = 0; k < m->u.range.count; k++) {
      CHECK_NEAR(m->u.range.echo_us[k], 2 * 0.9 / c25 * 1e6, 5);
      echoes++;
    }
  }
  CHECK(echoes > 50);
  /* the MPU6050's die temperature reaches STATUS */
  const rs_status *s = last_status();
  if (s)
    CHECK_NEAR(s->mpu_temp_cC, 2500, 2);
  return;
fail:
  sim_test_failures++;
}

static void case_yaw(void) {
  const char *x[] = {"--scenario", "yaw-sweep", "--seed", "3", NULL};
  if (run("yaw", 26, x))
    goto fail;
  check_clean_link();
  double gb[3], ab[3];
  biases(gb, ab);
  double total[3] = {0}, t_first = -1, t_last = 0;
  int frames = 0;
  double worst = 0;
  for (size_t i = 0; i < R.f.n; i++) {
    const rs_msg *m = &R.f.m[i];
    if (m->type != RS_MSG_IMU)
      continue;
    const rs_imu *u = &m->u.imu;
    CHECK_EQ_INT(u->held, 0);
    double lg = gyro_lsb_per_rads(u->gyro_fs), dt = u->period_us * 1e-6;
    /* the samples lag the motion by the DLPF's delay (datasheet, gyro) */
    static const double delay_ms[8] = {0.98, 1.9, 2.8, 4.8, 8.3, 13.4, 18.6, 0.98};
    double a = u->t_us * 1e-6 - delay_ms[u->dlpf & 7] * 1e-3, b = a + u->count * u->n * dt;
    double d[3] = {0};
    for (int k = 0; k < u->count; k++)
      for (int j = 0; j < 3; j++)
        d[j] += (double)u->block[k].gyr_sum[j] / lg * dt;
    double body[3];
    chip_to_body(d, body);
    /* each frame's delta angle: the truth rotation over its span */
    double want = truth_integral(T_R, a, b) + gb[2] * (b - a);
    double e = fabs(body[2] - want);
    if (e > worst)
      worst = e;
    for (int j = 0; j < 3; j++)
      total[j] += body[j];
    if (t_first < 0)
      t_first = a;
    t_last = b;
    frames++;
  }
  CHECK(frames > 100);
  CHECK(worst < 0.05 * M_PI / 180);
  /* the whole sweep: more than 500 degrees, matched within 0.1 degree */
  double turn = truth_integral(T_R, t_first, t_last);
  CHECK(fabs(turn) > 500 * M_PI / 180);
  CHECK_NEAR(total[2] - gb[2] * (t_last - t_first), turn, 0.1 * M_PI / 180);
  /* no rotation about the level axes: only the biases add up */
  CHECK_NEAR(total[0], gb[0] * (t_last - t_first), 0.2 * M_PI / 180);
  CHECK_NEAR(total[1], gb[1] * (t_last - t_first), 0.2 * M_PI / 180);
  fprintf(stderr, "yaw sweep: %.3f deg measured, %.3f deg true, worst frame %.4f deg\n",
          (total[2] - gb[2] * (t_last - t_first)) * 180 / M_PI, turn * 180 / M_PI,
          worst * 180 / M_PI);
  return;
fail:
  sim_test_failures++;
}

/* flying gcs/model's multicopter: every axis turns and the specific force
 * changes; the IMU frames follow it */
static void case_flight(void) {
  const char *x[] = {"--scenario", "flight", "--seed", "4", NULL};
  if (run("flight", 30, x))
    goto fail;
  check_clean_link();
  double gb[3], ab[3];
  biases(gb, ab);
  static const double delay_ms[8] = {0.98, 1.9, 2.8, 4.8, 8.3, 13.4, 18.6, 0.98};
  double worst_angle = 0, worst_acc = 0, most = 0;
  int frames = 0;
  for (size_t i = 0; i < R.f.n; i++) {
    const rs_msg *m = &R.f.m[i];
    if (m->type != RS_MSG_IMU)
      continue;
    const rs_imu *u = &m->u.imu;
    CHECK_EQ_INT(u->held, 0);
    double lg = gyro_lsb_per_rads(u->gyro_fs), la = accel_lsb_per_ms2(u->accel_fs);
    double dt = u->period_us * 1e-6, lag = delay_ms[u->dlpf & 7] * 1e-3;
    double a = u->t_us * 1e-6 - lag, span = u->n * dt;
    double d[3] = {0}, body[3];
    for (int k = 0; k < u->count; k++) {
      double ac[3], ab_[3];
      for (int j = 0; j < 3; j++) {
        d[j] += (double)u->block[k].gyr_sum[j] / lg * dt;
        ac[j] = u->block[k].acc[j] / la;
      }
      chip_to_body(ac, ab_);
      double t0 = a + k * span;
      for (int j = 0; j < 3; j++) {
        double want = truth_integral(T_FX + j, t0, t0 + span) / span + ab[j];
        double e = fabs(ab_[j] - want);
        if (e > worst_acc)
          worst_acc = e;
      }
    }
    chip_to_body(d, body);
    double b = a + u->count * span;
    for (int j = 0; j < 3; j++) {
      double want = truth_integral(T_P + j, a, b) + gb[j] * (b - a);
      double e = fabs(body[j] - want);
      if (e > worst_angle)
        worst_angle = e;
      if (fabs(want) > most)
        most = fabs(want);
    }
    frames++;
  }
  CHECK(frames > 140);
  CHECK(most > 2 * M_PI / 180);          /* it does manoeuvre */
  CHECK(worst_angle < 0.2 * M_PI / 180); /* per 200 ms frame */
  CHECK(worst_acc < 0.1);                /* m/s^2, per block */
  fprintf(stderr,
          "flight: %d IMU frames, largest frame rotation %.2f deg, worst delta-angle "
          "error %.4f deg, worst block specific-force error %.4f m/s^2\n",
          frames, most * 180 / M_PI, worst_angle * 180 / M_PI, worst_acc);
  return;
fail:
  sim_test_failures++;
}

static void case_mag_wiring(const char *wiring) {
  const char *x[] = {"--mag-wiring", wiring, NULL};
  if (run("wiring", 7, x))
    goto fail;
  check_clean_link();
  const rs_status *s = last_status();
  if (!s)
    goto fail;
  CHECK(s->sensors & RS_SENSOR_MPU);
  CHECK(s->sensors & RS_SENSOR_RANGE);
  /* the rest keeps streaming whatever the magnetometer */
  CHECK_NEAR(count_between(RS_MSG_IMU, 2, 6), 20, 1);
  CHECK_NEAR(count_between(RS_MSG_RANGE, 2, 6), 20, 1);
  if (!strcmp(wiring, "none")) {
    CHECK_EQ_INT(s->sensors & (RS_SENSOR_MAG | RS_SENSOR_MAG_QMC | RS_SENSOR_MAG_BYPASS), 0);
    CHECK_EQ_INT(s->mag_id, 0);
    CHECK_EQ_INT(frames_count(&R.f, RS_MSG_MAG), 0);
    CHECK(frames_text(&R.f, "no magnetometer") != NULL);
    return;
  }
  CHECK(s->sensors & RS_SENSOR_MAG);
  CHECK_NEAR(count_between(RS_MSG_MAG, 2, 6), 20, 1);
  const rs_msg *m = frames_last(&R.f, RS_MSG_MAG);
  if (!strcmp(wiring, "qmc")) {
    CHECK(s->sensors & RS_SENSOR_MAG_QMC);
    CHECK_EQ_INT(s->mag_id, 0xFF);
    CHECK(m && m->u.mag.chip == RS_MAG_CHIP_QMC5883L);
  } else {
    CHECK_EQ_INT(s->sensors & RS_SENSOR_MAG_BYPASS, 0); /* direct: no bypass needed */
    CHECK(s->sensors & RS_SENSOR_MAG_SELFTEST);
    CHECK(m && m->u.mag.chip == RS_MAG_CHIP_HMC5883L);
  }
  /* the values are the field, on either chip */
  if (m) {
    double l = mag_lsb_per_ut(&m->u.mag), t = m->u.mag.t_us * 1e-6;
    double c[3] = {m->u.mag.xyz[0][0] / l, m->u.mag.xyz[0][1] / l, m->u.mag.xyz[0][2] / l}, b[3];
    chip_to_body(c, b);
    for (int j = 0; j < 3; j++)
      CHECK_NEAR(b[j], truth_at(&R.t, T_MMX + j, t), 1.5 + 1 / l);
  }
  return;
fail:
  sim_test_failures++;
}

static void case_range(const char *how) {
  int none = !strcmp(how, "none");
  const char *x_none[] = {"--no-range", NULL};
  const char *x_far[] = {"--range-m", "6", NULL};
  if (run("range", 6, none ? x_none : x_far))
    goto fail;
  check_clean_link();
  int n = 0;
  for (size_t i = 0; i < R.f.n; i++) {
    const rs_msg *m = &R.f.m[i];
    if (m->type != RS_MSG_RANGE)
      continue;
    for (int k = 0; k < m->u.range.count; k++, n++)
      CHECK_EQ_INT(m->u.range.echo_us[k], none ? RS_RANGE_NO_SENSOR : RS_RANGE_NO_ECHO);
  }
  CHECK(n >= 30);
  const rs_status *s = last_status();
  if (!s)
    goto fail;
  if (none) {
    CHECK_EQ_INT(s->sensors & RS_SENSOR_RANGE, 0);
  } else {
    CHECK(s->sensors & RS_SENSOR_RANGE); /* it answers: nothing in range */
    CHECK(s->range_timeouts >= 30);
  }
  /* the rest streams on */
  CHECK_NEAR(count_between(RS_MSG_IMU, 2, 5), 15, 1);
  return;
fail:
  sim_test_failures++;
}

static void case_hang(int timed) {
  const char *x_timed[] = {"--hang-twi-at", "4", "--hang-twi-for", "2", NULL};
  const char *x_clock[] = {"--hang-twi-at", "4", NULL};
  if (run("hang", 10, timed ? x_timed : x_clock))
    goto fail;
  check_clean_link();
  double hung_end = timed ? 6.0 : 4.0;
  int held_in = 0, held_after = 0, held_before = 0, flagged = 0;
  for (size_t i = 0; i < R.f.n; i++) {
    const rs_msg *m = &R.f.m[i];
    if (m->type == RS_MSG_IMU) {
      double t = m->u.imu.t_us * 1e-6;
      if (t < 3.8)
        held_before += m->u.imu.held;
      else if (t > 4.2 && t < hung_end - 0.2)
        held_in += !m->u.imu.held;
      else if (t > hung_end + 0.8)
        held_after += m->u.imu.held;
    }
    if (m->type == RS_MSG_STATUS && (m->u.status.sensors & RS_SENSOR_TWI_HUNG))
      flagged++;
  }
  CHECK_EQ_INT(held_before, 0);
  CHECK_EQ_INT(held_in, 0);    /* every frame in the hang is marked held */
  CHECK_EQ_INT(held_after, 0); /* and the samples are real again after it */
  if (timed)
    CHECK(flagged > 0); /* STATUS reports the hung bus */
  /* the loop never hangs: STATUS and RANGE go on through the fault */
  CHECK_NEAR(count_between(RS_MSG_STATUS, 3, 9), 6, 1);
  CHECK_NEAR(count_between(RS_MSG_RANGE, 3, 9), 30, 2);
  CHECK_NEAR(count_between(RS_MSG_IMU, 3, 9), 30, 2);
  const rs_status *s = last_status();
  if (s) {
    CHECK(s->twi_errors > 0);
    CHECK(s->twi_recoveries > 0);
    if (!timed) /* the timed hang's flag: case hang-flag */
      CHECK_EQ_INT(s->sensors & RS_SENSOR_TWI_HUNG, 0);
  }
  CHECK_EQ_INT(stats_num(R.st, "twi.hang_released"), 1);
  /* the IMU is right again afterwards */
  const rs_msg *m = frames_last(&R.f, RS_MSG_IMU);
  if (m)
    CHECK_NEAR(m->u.imu.block[0].acc[2] / accel_lsb_per_ms2(m->u.imu.accel_fs), 9.81, 0.5);
  return;
fail:
  sim_test_failures++;
}

/*
 * Two faults the firmware once had, each with its diagnosis should it
 * come back.
 */
/* The first MAG sample after boot must be a fresh measurement at the
 * gain its frame states. */
static void case_mag_first_sample(void) {
  if (run("firstmag", 3, NULL))
    goto fail;
  const rs_msg *m = frames_nth(&R.f, RS_MSG_MAG, 0);
  CHECK(m != NULL);
  if (!m)
    return;
  const rs_mag *g = &m->u.mag;
  double l = mag_lsb_per_ut(g), t = g->t_us * 1e-6, b[3], c[3];
  for (int j = 0; j < 3; j++)
    c[j] = g->xyz[0][j] / l;
  chip_to_body(c, b);
  int ok = 1, stale = 1;
  for (int j = 0; j < 3; j++) {
    double want = truth_at(&R.t, T_MMX + j, t);
    ok &= fabs(b[j] - want) < 1.5 + 1 / l;
    /* the measurement taken at the self-test gain 5 (390 LSB/Ga), read
     * again as if at the stated gain */
    stale &= fabs(b[j] * (l * 100) / 390 - want) < 1.5 + 2.6;
  }
  if (!ok && stale) {
    fprintf(stderr,
            "the first MAG sample (seq %u, t %.3f s) is the "
            "measurement mag_boot() meant to discard: still at the self-test gain 5 "
            "(the HMC5883L applies a new gain from the second measurement), read "
            "again before the next one landed (no RDY check). Discard two, or wait "
            "for RDY before the first stream read.\n",
            m->seq, t);
  }
  CHECK(ok);
  return;
fail:
  sim_test_failures++;
}

/* RS_SENSOR_TWI_HUNG means "bus is being recovered": it must clear once
 * transfers work again. */
static void case_hang_flag(void) {
  const char *x[] = {"--hang-twi-at", "3", "--hang-twi-for", "1.5", NULL};
  if (run("hangflag", 8, x))
    goto fail;
  int during = 0;
  for (size_t i = 0; i < R.f.n; i++) {
    const rs_msg *m = &R.f.m[i];
    if (m->type == RS_MSG_STATUS && m->u.status.uptime_ms > 3200 && m->u.status.uptime_ms < 4400)
      during += (m->u.status.sensors & RS_SENSOR_TWI_HUNG) != 0;
  }
  CHECK(during > 0);
  const rs_msg *m = frames_last(&R.f, RS_MSG_STATUS);
  const rs_msg *imu = frames_last(&R.f, RS_MSG_IMU);
  CHECK(m && imu && !imu->u.imu.held); /* the bus works again */
  if (m && (m->u.status.sensors & RS_SENSOR_TWI_HUNG)) {
    fprintf(stderr,
            "STATUS at %u ms, %.1f s after the bus came back "
            "and with the IMU reading again, still reports RS_SENSOR_TWI_HUNG: "
            "twi_count.hung is only updated by recover(); clear it when a transfer "
            "completes.\n",
            m->u.status.uptime_ms, m->u.status.uptime_ms * 1e-3 - 4.5);
    sim_test_failures++;
  }
  return;
fail:
  sim_test_failures++;
}

static void dispatch(const char *c) {
  if (!strcmp(c, "boot"))
    case_boot();
  else if (!strcmp(c, "values"))
    case_values();
  else if (!strcmp(c, "yaw-sweep"))
    case_yaw();
  else if (!strcmp(c, "flight"))
    case_flight();
  else if (!strcmp(c, "first-mag-sample"))
    case_mag_first_sample();
  else if (!strcmp(c, "hang-flag"))
    case_hang_flag();
  else if (!strncmp(c, "mag-", 4))
    case_mag_wiring(c + 4);
  else if (!strncmp(c, "range-", 6))
    case_range(c + 6);
  else if (!strcmp(c, "hang-timed"))
    case_hang(1);
  else if (!strcmp(c, "hang-recover"))
    case_hang(0);
  else {
    fprintf(stderr, "unknown case %s\n", c);
    exit(2);
  }
}

int main(int argc, char **argv) { return fwrun_main(argc, argv, "test-sim-fw", dispatch); }
