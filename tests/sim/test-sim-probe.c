/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rig-sim running the probe firmware (firmware-arduino/sim/test-fw): the
 * parts as an ATmega328P sees them through simavr's TWI, UART, timer and
 * pins, with the board's workarounds for simavr 1.6. Usage:
 *   test-sim-probe RIG_SIM PROBE_ELF CASE
 */
#include "sim-harness.h"
#include "sim-test.h"
#include "sim_world.h"

static const char *rig_sim, *probe;
static sim_proc P;

/* P until OK, then let any late answers pass */
static int sync_probe(void) {
  for (int i = 0; i < 10; i++) {
    if (harness_write(&P, "P\n", 2))
      return -1;
    const char *l;
    while ((l = harness_line(&P, 2)) != NULL)
      if (!strcmp(l, "OK")) {
        while (harness_line(&P, 0.3))
          ;
        return 0;
      }
  }
  return -1;
}

static int start(const char *tag, const char *extra[]) {
  if (harness_tmpdir(&P, tag))
    return -1;
  const char *argv[40] = {rig_sim,   "--firmware", probe,  "--speed",    "0",
                          "--quiet", "--link",     P.link, "--duration", "600"};
  int n = 10;
  for (int i = 0; extra && extra[i] && n < 38; i++)
    argv[n++] = extra[i];
  argv[n] = NULL;
  if (harness_spawn(&P, (char *const *)argv) || harness_open(&P, 10))
    return -1;
  /* the probe is up when it answers (its boot line may come first) */
  if (sync_probe() == 0)
    return 0;
  fprintf(stderr, "the probe firmware does not answer\n");
  return -1;
}

#define EXPECT(cmd, want)                                                                          \
  do {                                                                                             \
    const char *l_ = harness_cmd(&P, cmd, 10);                                                     \
    if (!l_ || strcmp(l_, want)) {                                                                 \
      fprintf(stderr, "%s:%d: '%s' answered '%s', expected '%s'\n", __FILE__, __LINE__, cmd,       \
              l_ ? l_ : "(nothing)", want);                                                        \
      sim_test_failures++;                                                                         \
    }                                                                                              \
  } while (0)

/* "D xx xx ..." -> bytes; returns the count */
static int data(const char *cmd, uint8_t *out, int cap) {
  const char *l = harness_cmd(&P, cmd, 10);
  if (!l || l[0] != 'D') {
    fprintf(stderr, "'%s' answered '%s'\n", cmd, l ? l : "(nothing)");
    sim_test_failures++;
    return 0;
  }
  int n = 0;
  for (const char *p = l + 1; *p && n < cap;) {
    char *end;
    long v = strtol(p, &end, 16);
    if (end == p)
      break;
    out[n++] = (uint8_t)v;
    p = end;
  }
  return n;
}

static void case_mpu(void) {
  const char *x[] = {"--no-noise", NULL};
  if (start("mpu", x))
    goto fail;
  EXPECT("R 68 75 1", "D 68");
  /* START 0x08, SLA+W acknowledged 0x18 (simavr 1.6 alone says 0x28) */
  EXPECT("X 68", "X 08 18");
  EXPECT("X 69", "X 08 20"); /* nobody at 0x69: SLA+W NACK */
  EXPECT("R 68 6b 1", "D 40");
  /* asleep: no data */
  uint8_t b[14];
  CHECK_EQ_INT(data("R 68 3b 14", b, 14), 14);
  CHECK_EQ_INT(be16(b + 4), 0);
  EXPECT("W 68 6b 01", "ACK");
  EXPECT("W 68 1a 03", "ACK");
  EXPECT("S 20", "OK");
  CHECK_EQ_INT(data("R 68 3b 14", b, 14), 14);
  /* level, still, no noise: the defaults' biases exactly */
  CHECK_EQ_INT(be16(b + 0), 410);   /* 25 mg */
  CHECK_EQ_INT(be16(b + 2), -295);  /* -18 mg */
  CHECK_EQ_INT(be16(b + 4), 16957); /* 1 g + 35 mg */
  CHECK_EQ_INT(be16(b + 6), -5620); /* 20 C */
  CHECK_EQ_INT(be16(b + 8), 170);   /* 1.3 deg/s */
  CHECK_EQ_INT(be16(b + 10), -105);
  CHECK_EQ_INT(be16(b + 12), 59);
  /* multi-byte write with auto-increment: GYRO_CONFIG and ACCEL_CONFIG */
  EXPECT("W 68 1b 18 08", "ACK");
  EXPECT("R 68 1b 2", "D 18 08");
  EXPECT("S 20", "OK");
  CHECK_EQ_INT(data("R 68 3f 2", b, 2), 2);
  CHECK_EQ_INT(be16(b), 8479); /* 1.035 g at 8192 LSB/g: 8478.7 */
  return;
fail:
  sim_test_failures++;
}

static void case_mag(const char *wiring) {
  const char *x[] = {"--no-noise", "--mag-wiring", wiring, NULL};
  if (start("mag", x))
    goto fail;
  int gy87 = !strcmp(wiring, "gy87"), direct = !strcmp(wiring, "direct");
  int qmc = !strcmp(wiring, "qmc");
  if (gy87) {
    EXPECT("R 1e 0a 3", "NAK 20"); /* behind the MPU6050: bypass off */
    EXPECT("W 68 37 02", "ACK");
  }
  if (gy87 || direct) {
    EXPECT("R 1e 0a 3", "D 48 34 33");
    EXPECT("X 0d", "X 08 20");
    EXPECT("W 1e 00 70 20 00", "ACK"); /* 8 avg, 15 Hz; gain 1; continuous */
    EXPECT("S 100", "OK");
    uint8_t b[6];
    CHECK_EQ_INT(data("R 1e 03 6", b, 6), 6);
    /* the truth: default field and distortion, level, heading north */
    sim_world_cfg w;
    sim_world_cfg_default(&w);
    sim_truth tr;
    sim_world_truth(&w, 1, &tr);
    double chip[3];
    sim_body_to_chip(tr.mag_meas, chip);
    CHECK_NEAR(be16(b), chip[0] / 100 * 1090, 0.5001);
    CHECK_NEAR(be16(b + 2), chip[2] / 100 * 1090, 0.5001); /* Z second */
    CHECK_NEAR(be16(b + 4), chip[1] / 100 * 1090, 0.5001);
    if (gy87) { /* turning the bypass off hides it again */
      EXPECT("W 68 37 00", "ACK");
      EXPECT("R 1e 0a 3", "NAK 20");
    }
  } else {
    EXPECT("X 1e", "X 08 20");
    EXPECT("W 68 37 02", "ACK");
    EXPECT("X 1e", "X 08 20");
  }
  if (qmc) {
    EXPECT("W 0d 0a 80", "ACK");
    EXPECT("S 20", "OK");
    EXPECT("R 0d 0d 1", "D ff");
    EXPECT("R 0d 09 1", "D 00");
  } else {
    EXPECT("X 0d", "X 08 20");
  }
  return;
fail:
  sim_test_failures++;
}

static long echo_us(void) {
  const char *l = harness_cmd(&P, "E", 10);
  if (!l || strncmp(l, "E ", 2)) {
    fprintf(stderr, "E answered '%s'\n", l ? l : "(nothing)");
    sim_test_failures++;
    return -2;
  }
  if (!strcmp(l + 2, "none"))
    return -1;
  return strtol(l + 2, NULL, 10);
}

static void case_range(void) {
  const char *x[] = {"--range-m", "0.85", "--temp", "30", NULL};
  if (start("range", x))
    goto fail;
  double c = 331.3 + 0.606 * 30;
  long us = echo_us();
  CHECK_NEAR(us, 2 * 0.85 / c * 1e6, 4); /* 4 µs timer ticks */
  harness_stop(&P);
  harness_cleanup(&P);
  const char *far[] = {"--range-m", "4.5", NULL};
  if (start("range", far))
    goto fail;
  CHECK_NEAR(echo_us(), 38000, 4); /* no target: the 38 ms pulse */
  harness_stop(&P);
  harness_cleanup(&P);
  const char *none[] = {"--no-range", NULL};
  if (start("range", none))
    goto fail;
  CHECK_EQ_INT(echo_us(), -1); /* disconnected: never rises */
  return;
fail:
  sim_test_failures++;
}

/* simavr 1.6 cleared every pending Timer1 flag on any TIFR1 write; the
 * board restores those not written as 1 */
static void case_timer_flags(void) {
  if (start("timer-flags", NULL))
    goto fail;
  EXPECT("F", "F kept cleared");
  EXPECT("F", "F kept cleared");
  return;
fail:
  sim_test_failures++;
}

static void case_clone(void) {
  const char *x[] = {"--mpu-whoami", "0x70", NULL};
  if (start("clone", x))
    goto fail;
  EXPECT("R 68 75 1", "D 70");
  return;
fail:
  sim_test_failures++;
}

/* The probe's clock in ms (the rig's time since boot), -1 without an answer */
static long probe_ms(void) {
  const char *l = harness_cmd(&P, "T", 10);
  if (!l || strncmp(l, "T ", 2)) {
    fprintf(stderr, "'T' answered '%s'\n", l ? l : "(nothing)");
    return -1;
  }
  return strtol(l + 2, NULL, 10);
}

/* Waits on the rig's clock until ms. At --speed 0 the rig runs several times
 * faster than the wall clock, and on its own while this process waits to be
 * scheduled: fault times are rig times, so waits are too. A failed wait
 * counts as a failed check. */
static int wait_until(long ms) {
  long now = probe_ms();
  if (now < 0)
    return -1;
  if (now >= ms) {
    fprintf(stderr, "the rig's clock is at %ld ms, already past %ld ms\n", now, ms);
    return -1;
  }
  char cmd[32];
  snprintf(cmd, sizeof cmd, "S %ld", ms - now);
  /* the rig runs faster than the wall clock, unless the machine is very busy */
  const char *l = harness_cmd(&P, cmd, 20 + (ms - now) * 1e-3);
  if (!l || strcmp(l, "OK")) {
    fprintf(stderr, "'%s' answered '%s', expected 'OK'\n", cmd, l ? l : "(nothing)");
    return -1;
  }
  return 0;
}

/* The hangs start 20 s of rig time in (about 2.5 s of wall time at --speed 0):
 * the reads before them need that margin on a busy machine */
static void case_hang(const char *mode) {
  const char *x[] = {"--hang-twi-at", "20", "--hang-twi-mode", mode, NULL};
  if (start("hang", x))
    goto fail;
  EXPECT("R 68 75 1", "D 68");
  if (wait_until(20100)) /* past the hang */
    goto fail;
  if (!strcmp(mode, "hold")) {
    EXPECT("R 68 75 1", "TMO"); /* TWINT never comes */
    EXPECT("R 68 75 1", "TMO");
    EXPECT("C", "OK"); /* nine SCL clocks free the bus */
    EXPECT("R 68 75 1", "D 68");
  } else {
    EXPECT("R 68 75 1", "NAK 20");
  }
  return;
fail:
  sim_test_failures++;
}

/* A hang of 20 s of rig time (about 2.5 s of wall time on an idle machine):
 * long enough that the reads inside it are inside it however slowly this
 * process is scheduled */
static void case_hang_timed(void) {
  const char *x[] = {"--hang-twi-at", "10", "--hang-twi-for", "20", NULL};
  if (start("hang", x))
    goto fail;
  if (wait_until(10100))
    goto fail;
  EXPECT("R 68 75 1", "TMO");
  EXPECT("C", "OK"); /* recovery does not help while the part holds on */
  EXPECT("R 68 75 1", "TMO");
  long t = probe_ms();
  if (t < 0 || t >= 30000) {
    fprintf(stderr, "the reads took until %ld ms of rig time, past the hang's end\n", t);
    goto fail;
  }
  if (wait_until(30100))
    goto fail;
  EXPECT("R 68 75 1", "D 68");
  return;
fail:
  sim_test_failures++;
}

static void case_unplug(void) {
  char alt[200];
  if (harness_tmpdir(&P, "unplug"))
    goto fail;
  snprintf(alt, sizeof alt, "%s/rig1", P.dir);
  const char *argv[] = {rig_sim, "--firmware",    probe, "--speed",    "0",   "--quiet", "--link",
                        P.link,  "--replug-link", alt,   "--duration", "600", NULL};
  if (harness_spawn(&P, (char *const *)argv) || harness_open(&P, 10))
    goto fail;
  CHECK(sync_probe() == 0);
  /* SIGUSR1 pulls the adapter: the path goes, the open port is dead */
  kill(P.pid, SIGUSR1);
  CHECK(harness_wait_path(P.link, 0, 5) == 0);
  struct stat st;
  CHECK(lstat(alt, &st) != 0);
  close(P.fd);
  P.fd = -1;
  /* plugged back in under the other name */
  kill(P.pid, SIGUSR1);
  CHECK(harness_wait_path(alt, 1, 5) == 0);
  CHECK(lstat(P.link, &st) != 0);
  snprintf(P.link, sizeof P.link, "%s", alt);
  CHECK(harness_open(&P, 5) == 0);
  CHECK(sync_probe() == 0);
  CHECK_EQ_INT(harness_stop(&P), 0);
  CHECK(lstat(alt, &st) != 0); /* rig-sim removes its link on exit */
  return;
fail:
  sim_test_failures++;
}

/* --unplug-every: the path comes and goes on the simulated clock */
static void case_unplug_every(void) {
  if (harness_tmpdir(&P, "unplug"))
    goto fail;
  const char *argv[] = {
      rig_sim, "--firmware",     probe, "--speed",      "4", "--quiet",    "--link",
      P.link,  "--unplug-every", "2",   "--unplug-for", "1", "--duration", "600",
      NULL};
  if (harness_spawn(&P, (char *const *)argv))
    goto fail;
  for (int round = 0; round < 2; round++) {
    CHECK(harness_wait_path(P.link, 1, 5) == 0);
    CHECK(harness_wait_path(P.link, 0, 5) == 0); /* unplugged */
  }
  CHECK(harness_open(&P, 5) == 0); /* and back */
  CHECK(sync_probe() == 0);
  return;
fail:
  sim_test_failures++;
}

int main(int argc, char **argv) {
  if (argc != 4) {
    fprintf(stderr, "usage: test-sim-probe RIG_SIM PROBE_ELF CASE\n");
    return 2;
  }
  rig_sim = argv[1];
  probe = argv[2];
  if (harness_need_built((const char *const[]){rig_sim, probe}, 2))
    return 1;
  signal(SIGPIPE, SIG_IGN);
  const char *c = argv[3];
  if (!strcmp(c, "mpu"))
    case_mpu();
  else if (!strncmp(c, "mag-", 4))
    case_mag(c + 4);
  else if (!strcmp(c, "range"))
    case_range();
  else if (!strcmp(c, "clone"))
    case_clone();
  else if (!strcmp(c, "timer-flags"))
    case_timer_flags();
  else if (!strcmp(c, "hang-hold"))
    case_hang("hold");
  else if (!strcmp(c, "hang-silent"))
    case_hang("silent");
  else if (!strcmp(c, "hang-timed"))
    case_hang_timed();
  else if (!strcmp(c, "unplug"))
    case_unplug();
  else if (!strcmp(c, "unplug-every"))
    case_unplug_every();
  else {
    fprintf(stderr, "unknown case %s\n", c);
    return 2;
  }
  int st = P.pid > 0 ? harness_stop(&P) : 0;
  if (st != 0 && st != -1) {
    fprintf(stderr, "rig-sim exited with %d\n", st);
    sim_test_failures++;
  }
  harness_cleanup(&P);
  return sim_test_done(c);
}
