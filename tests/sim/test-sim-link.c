/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The rig firmware on the emulated board (issue 3, part 3), its link: an
 * uplink rate change takes effect and an over-budget one is refused; the
 * link model's losses, corruption and overflow match the decoder's
 * counters exactly; the pty carries the uplink as a ground station uses it;
 * protocol version 2 carries 40 nine-axis samples a second at 9600 bps,
 * none lost, which a version 1 rig refuses.
 *   test-sim-link RIG_SIM FIRMWARE_ELF CASE
 * Fails when rig-sim or the firmware is not there (meson builds both).
 */
#include "sim-fwrun.h"

static size_t cmd_frame(uint16_t seq, const rs_cmd *c, uint8_t *out) {
  rs_msg m;
  memset(&m, 0, sizeof m);
  m.type = RS_MSG_CMD;
  m.seq = seq;
  m.restart = 1;
  m.u.cmd = *c;
  out[0] = 0; /* a delimiter first: the radio's receiver may hold junk */
  return 1 + rs_encode(&m, out + 1, RS_FRAME_MAX);
}

static const rs_msg *find_ack(uint16_t seq) {
  for (size_t i = 0; i < R.f.n; i++)
    if (R.f.m[i].type == RS_MSG_ACK && R.f.m[i].u.ack.cmd_seq == seq)
      return &R.f.m[i];
  return NULL;
}

static void case_rates(void) {
  char path[400];
  uint8_t buf[3 * RS_FRAME_MAX];
  size_t n = 0;
  rs_cmd c;
  memset(&c, 0, sizeof c);
  /* within the budget (715 B/s of 768): 10 IMU frames of 2 blocks a
   * second, the magnetometer off, RANGE every 200 ms alone, STATUS twice a
   * second */
  c.cmd = RS_CMD_SET_RATES;
  c.rates = (rs_rates){.imu_n = 10,
                       .imu_k = 2,
                       .mag_period_ms = 0,
                       .mag_k = 0,
                       .range_period_ms = 200,
                       .range_k = 1,
                       .status_period_ds = 5};
  n += cmd_frame(1, &c, buf + n);
  /* far beyond it: refused, nothing changes */
  rs_cmd big = c;
  big.rates.imu_n = 1;
  big.rates.imu_k = 1;
  n += cmd_frame(2, &big, buf + n);
  if (harness_tmpdir(&R.p, "cmd"))
    goto fail;
  snprintf(path, sizeof path, "%s/cmd.bin", R.p.dir);
  FILE *f = fopen(path, "wb");
  if (!f || fwrite(buf, 1, n, f) != n || fclose(f))
    goto fail;
  /* run() makes its own directory; keep this one's name for the file */
  const char *x[] = {"--uplink-file", path, "--uplink-at", "4", NULL};
  sim_proc keep = R.p;
  if (run("rates", 10, x))
    goto fail;
  check_clean_link();
  const rs_msg *a1 = find_ack(1), *a2 = find_ack(2);
  CHECK(a1 && a1->u.ack.result == RS_ACK_OK && a1->u.ack.cmd == RS_CMD_SET_RATES);
  CHECK(a2 && a2->u.ack.result == RS_ACK_OVER_BUDGET);
  const rs_status *s = last_status();
  if (s) {
    CHECK_EQ_INT(s->rates.imu_k, 2);
    CHECK_EQ_INT(s->rates.mag_period_ms, 0);
    CHECK_EQ_INT(s->rates.range_period_ms, 200);
    CHECK_EQ_INT(s->rates.status_period_ds, 5);
    CHECK_EQ_INT(s->rx_frames, 2);
    CHECK_EQ_INT(s->rx_bad, 0);
  }
  /* before: the defaults; after: the new rates */
  CHECK_NEAR(count_between(RS_MSG_IMU, 1.5, 3.5), 10, 1);
  CHECK_NEAR(count_between(RS_MSG_IMU, 5, 9), 40, 1);
  CHECK_NEAR(count_between(RS_MSG_MAG, 1.5, 3.5), 10, 1);
  CHECK_EQ_INT(count_between(RS_MSG_MAG, 5, 9), 0);
  CHECK_NEAR(count_between(RS_MSG_RANGE, 5, 9), 20, 1);
  CHECK_NEAR(count_between(RS_MSG_STATUS, 5, 9), 8, 1);
  CHECK_EQ_INT(stats_num(R.st, "radio.up.frames_intact"), 2);
  harness_cleanup(&keep);
  return;
fail:
  sim_test_failures++;
}

/* frames of the capture that decode, by the version their descriptor states */
static void count_versions(const char *path, uint32_t by_version[4], uint32_t *imu_mag_v2) {
  size_t len;
  uint8_t *b = (uint8_t *)data_slurp(path, &len);
  CHECK(b != NULL);
  memset(by_version, 0, 4 * sizeof *by_version);
  *imu_mag_v2 = 0;
  for (size_t at = 0, start = 0; b && at < len; at++) {
    if (b[at] != 0)
      continue;
    rs_msg m;
    if (at > start && rs_frame_decode(b + start, at - start, &m) == RS_FRAME_OK) {
      uint8_t v = rs_frame_version(b + start, at - start);
      by_version[v & 3]++;
      *imu_mag_v2 += v == RS_PROTO_V2 && (m.type == RS_MSG_IMU || m.type == RS_MSG_MAG);
    }
    start = at + 1;
  }
  free(b);
}

/* elements (IMU blocks or magnetometer samples) whose time is in [a, b) s */
static size_t elements_between(int type, double a, double b) {
  size_t k = 0;
  for (size_t i = 0; i < R.f.n; i++) {
    const rs_msg *m = &R.f.m[i];
    if (m->type != type)
      continue;
    int n = type == RS_MSG_IMU ? m->u.imu.count : m->u.mag.count;
    for (int j = 0; j < n; j++) {
      double t = type == RS_MSG_IMU
                     ? (m->u.imu.t_us + (double)j * m->u.imu.n * m->u.imu.period_us) * 1e-6
                     : (m->u.mag.t_us + (double)j * m->u.mag.period_ms * 1000.0) * 1e-6;
      k += t >= a && t < b;
    }
  }
  return k;
}

/*
 * 40 IMU blocks (5 samples each) and 40 magnetometer samples a second, 8 to
 * a frame, STATUS every 5 s: version 2's rate for nine-axis data at 80 % of
 * 9600 bps. The version 2 rig accepts it and every frame arrives through
 * the radio model; a version 1 rig (v1) refuses it as over the budget.
 */
static void case_nine_axis(int v1) {
  char path[400];
  uint8_t buf[RS_FRAME_MAX + 1];
  rs_cmd c;
  memset(&c, 0, sizeof c);
  c.cmd = RS_CMD_SET_RATES;
  c.rates = (rs_rates){.imu_n = 5,
                       .imu_k = 8,
                       .mag_period_ms = 25,
                       .mag_k = 8,
                       .range_period_ms = 0,
                       .range_k = 0,
                       .status_period_ds = 50};
  size_t n = cmd_frame(1, &c, buf);
  if (harness_tmpdir(&R.p, "nine"))
    goto fail;
  snprintf(path, sizeof path, "%s/cmd.bin", R.p.dir);
  FILE *f = fopen(path, "wb");
  if (!f || fwrite(buf, 1, n, f) != n || fclose(f))
    goto fail;
  const char *x[] = {"--uplink-file", path, "--uplink-at", "2", "--scenario", "flight", NULL};
  sim_proc keep = R.p;
  const double end = 32;
  if (run("nine", end, x))
    goto fail;
  check_clean_link();
  const rs_msg *a = find_ack(1);
  CHECK(a && a->u.ack.result == (v1 ? RS_ACK_OVER_BUDGET : RS_ACK_OK));
  uint32_t ver[4], coded;
  count_versions(R.cap, ver, &coded);
  CHECK_EQ_INT(ver[v1 ? RS_PROTO_V1 : RS_PROTO_V2], R.f.c.frames_ok); /* every frame */
  const rs_status *s = last_status();
  if (!s)
    goto fail;
  CHECK_EQ_INT(s->tx_dropped, 0);
  CHECK_EQ_INT(s->imu_held, 0);
  double span = end - 6; /* from 6 s, well after the change */
  double imu = elements_between(RS_MSG_IMU, 6, end) / span,
         mag = elements_between(RS_MSG_MAG, 6, end) / span;
  if (v1) {
    CHECK_EQ_INT(s->rates.imu_n, 10); /* the defaults stay */
    CHECK_NEAR(imu, 20, 0.5);
  } else {
    CHECK_EQ_INT(s->rates.imu_n, 5);
    CHECK_EQ_INT(s->rates.mag_period_ms, 25);
    /* the last frames may still be in the radio at the end */
    CHECK(imu >= 39 && imu <= 40.01);
    CHECK(mag >= 39 && mag <= 40.01);
    CHECK_EQ_INT(coded, R.f.c.per_type[RS_MSG_IMU] + R.f.c.per_type[RS_MSG_MAG]);
  }
  CHECK_EQ_INT(stats_num(R.st, "radio.down.overflow_bytes"), 0);
  CHECK(s->cpu_load_pm <= 500);
  double bps = stats_num(R.st, "radio.down.uart_in_bytes") / end;
  fprintf(stderr,
          "nine-axis, version %d rig: %.1f IMU blocks/s, %.1f MAG samples/s, %u frames, "
          "%u lost, %.0f B/s (%.1f %% of 9600 bps), radio buffer peak %.0f B, CPU %.1f %%, "
          "longest loop pass %u us\n",
          v1 ? 1 : 2, imu, mag, R.f.c.frames_ok, R.f.c.lost_frames, bps, bps / 9.6,
          stats_num(R.st, "radio.down.peak_fill_bytes"), s->cpu_load_pm / 10.0, s->max_loop_us);
  harness_cleanup(&keep);
  return;
fail:
  sim_test_failures++;
}

/* the link model's errors and the decoder's counters, exactly */
static void case_link(const char *kind) {
  const char *x_err[] = {"--seed",          "5", "--byte-loss",   "0.002", "--ber", "3e-5",
                         "--dropout-every", "6", "--dropout-len", "0.4",   NULL};
  const char *x_ovf[] = {"--seed", "6", "--air-bps", "4800", NULL};
  int ovf = !strcmp(kind, "overflow");
  if (run("link", 20, ovf ? x_ovf : x_err))
    goto fail;
  double intact = stats_num(R.st, "radio.down.frames_intact");
  double span = stats_num(R.st, "radio.down.frames_span");
  CHECK_EQ_INT(R.f.c.frames_ok, intact);
  CHECK_EQ_INT(R.f.c.frames_ok + R.f.c.lost_frames, span);
  CHECK(R.f.c.integrity_failures > 0);
  double per[RS_MSG_TYPE_COUNT];
  const rs_json *pt =
      rs_json_get(rs_json_get(rs_json_get(R.st, "radio"), "down"), "frames_intact_by_type");
  CHECK(rs_json_numbers(pt, per, RS_MSG_TYPE_COUNT));
  for (int i = 0; i < RS_MSG_TYPE_COUNT; i++)
    CHECK_EQ_INT(R.f.c.per_type[i], per[i]);
  if (ovf) {
    CHECK(stats_num(R.st, "radio.down.overflow_bytes") > 0);
  } else {
    CHECK(stats_num(R.st, "radio.down.lost_bytes") > 0);
    CHECK(stats_num(R.st, "radio.down.corrupted_bytes") > 0);
    CHECK(stats_num(R.st, "radio.down.dropout_packets") > 0);
  }
  /* the rig counts its frames in STATUS: they all entered the radio */
  const rs_msg *m = frames_last(&R.f, RS_MSG_STATUS);
  if (m) {
    CHECK_EQ_INT(m->u.status.frames_sent, m->seq);
    CHECK(stats_num(R.st, "radio.down.frames_in") >= m->u.status.frames_sent + 1);
    CHECK_EQ_INT(m->u.status.tx_dropped, 0);
  }
  fprintf(stderr,
          "link %s: %zu frames decoded, %u lost, %u rejected; radio: %.0f in, %.0f intact\n", kind,
          R.f.n, R.f.c.lost_frames, R.f.c.integrity_failures,
          stats_num(R.st, "radio.down.frames_in"), intact);
  return;
fail:
  sim_test_failures++;
}

/* the pty uplink as a ground station uses it: PING, ACK with the token */
static void case_pty(void) {
  if (harness_tmpdir(&R.p, "pty"))
    goto fail;
  const char *argv[] = {rig_sim,  "--firmware", firmware,     "--speed", "0", "--quiet",
                        "--link", R.p.link,     "--duration", "600",     NULL};
  if (harness_spawn(&R.p, (char *const *)argv) || harness_open(&R.p, 10))
    goto fail;
  static uint8_t dbuf[RS_FRAME_INNER_MAX];
  rs_decoder d;
  rs_decoder_init(&d, dbuf, sizeof dbuf);
  int got_status = 0, got_ack = 0;
  double end = harness_now() + 30;
  uint8_t b[512];
  rs_cmd c = {.cmd = RS_CMD_PING, .token = 0xC0FFEE42u};
  uint8_t fr[RS_FRAME_MAX + 1];
  size_t fl = cmd_frame(7, &c, fr);
  while (harness_now() < end && !got_ack) {
    long n = harness_read(&R.p, b, sizeof b, 100);
    for (long i = 0; i < n; i++) {
      rs_msg m;
      if (!rs_decoder_push(&d, b[i], &m))
        continue;
      if (m.type == RS_MSG_STATUS && !got_status++)
        CHECK(harness_write(&R.p, fr, fl) == 0); /* booted: ask */
      if (m.type == RS_MSG_ACK && m.u.ack.cmd_seq == 7) {
        CHECK_EQ_INT(m.u.ack.token, 0xC0FFEE42u);
        CHECK_EQ_INT(m.u.ack.result, RS_ACK_OK);
        got_ack = 1;
      }
    }
  }
  CHECK(got_status);
  CHECK(got_ack);
  CHECK_EQ_INT(d.c.integrity_failures, 0);
  CHECK_EQ_INT(harness_stop(&R.p), 0);
  harness_cleanup(&R.p);
  return;
fail:
  sim_test_failures++;
}

static void dispatch(const char *c) {
  if (!strcmp(c, "rates"))
    case_rates();
  else if (!strcmp(c, "nine-axis"))
    case_nine_axis(0);
  else if (!strcmp(c, "nine-axis-v1"))
    case_nine_axis(1);
  else if (!strncmp(c, "link-", 5))
    case_link(c + 5);
  else if (!strcmp(c, "pty"))
    case_pty();
  else {
    fprintf(stderr, "unknown case %s\n", c);
    exit(2);
  }
}

int main(int argc, char **argv) { return fwrun_main(argc, argv, "test-sim-link", dispatch); }
