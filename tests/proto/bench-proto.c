/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Protocol figures: decoder throughput, encoded bytes per sample for each
 * message, and the link budget table of docs/protocol.md (--budget).
 * A benchmark, not a test: it prints figures and fails only if decoding
 * itself goes wrong.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "proto-gen.h"
#include "sim_radio.h"

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

/* MAVLink v2 frame sizes (12 bytes of header and CRC, unsigned) */
#define MAV_OVERHEAD 12
#define MAV_RAW_IMU (MAV_OVERHEAD + 29)        /* one 9-axis sample */
#define MAV_DISTANCE_SENSOR (MAV_OVERHEAD + 14)
#define MAV_HEARTBEAT (MAV_OVERHEAD + 9)
#define MAV_SYS_STATUS (MAV_OVERHEAD + 31)

static size_t imu_frame(unsigned k) { return RS_FRAME_SIZE(RS_IMU_HEAD_LEN + k * RS_IMU_BLOCK_LEN); }
static size_t mag_frame(unsigned k) { return RS_FRAME_SIZE(RS_MAG_HEAD_LEN + k * RS_MAG_SAMPLE_LEN); }
static size_t range_frame(unsigned k) { return RS_FRAME_SIZE(RS_RANGE_HEAD_LEN + k * RS_RANGE_SAMPLE_LEN); }

/* Mean length of one 9-axis sample as an ASCII CSV line ("t,ax,...,mz\r\n")
 * with realistic raw values, and the same with an NMEA-style "*hh"
 * checksum (which detects far less than our CRC). */
static double csv_line_len(gen_rng *r) {
  double total = 0;
  const int n = 10000;
  for (int i = 0; i < n; i++) {
    char line[160];
    int len = snprintf(line, sizeof line, "%u,%d,%d,%d,%d,%d,%d,%d,%d,%d\r\n",
                       (unsigned)(100000 + gen_below(r, 900000)),
                       (int)gen_below(r, 2000) - 1000, (int)gen_below(r, 2000) - 1000,
                       -16384 + (int)gen_below(r, 600) - 300, (int)gen_below(r, 400) - 200,
                       (int)gen_below(r, 400) - 200, (int)gen_below(r, 400) - 200,
                       (int)gen_below(r, 800) - 400, (int)gen_below(r, 800) - 400,
                       (int)gen_below(r, 800) - 400);
    total += len;
  }
  return total / n;
}

/* What each APC-220 air rate carries (its UART at the same rate), by
 * rig-sim's model of the module (sim_radio: 64-byte packets, 8 bytes of
 * preamble, sync and CRC each, 1 ms between packets), and what fits in 80 %
 * of it. */
static void air_rates(void) {
  static const unsigned air[4] = {2400, 4800, 9600, 19200};
  rs_rates def;
  rs_rates_default(&def);
  double def_bps = rs_rates_dbytes_per_s(&def, RS_IMU_PERIOD_US_DEFAULT) / 10.0;
  double nine = (double)imu_frame(8) / 8 + (double)mag_frame(8) / 8; /* B per 9-axis sample */
  double imu = (double)imu_frame(8) / 8;
  printf("\n## What each air rate allows\n\n");
  printf("The radio's UART at the same rate as its air rate; the link carries the smaller of the UART's\n"
         "baud/10 and what the air carries in packets (rig-sim's model of the APC-220). 9-axis = one\n"
         "IMU block and one MAG sample, 8 to a frame; IMU only = IMU blocks, 8 to a frame (one STATUS a\n"
         "second is left out of both). The default rates send %.0f B/s.\n\n", def_bps);
  printf("| air rate | UART B/s | air B/s | link B/s | 80 %% of it | default rates | 9-axis samples/s "
         "(frames/s) | IMU blocks/s (frames/s) |\n|---|---|---|---|---|---|---|---|\n");
  for (int i = 0; i < 4; i++) {
    sim_radio_cfg c;
    sim_radio_cfg_default(&c);
    c.air_bps = air[i];
    double uart = air[i] / 10.0, on_air = sim_radio_capacity(&c);
    double link = uart < on_air ? uart : on_air, budget80 = 0.8 * link;
    double s9 = budget80 / nine, si = budget80 / imu;
    const char *verdict = def_bps <= budget80 ? "fits" : def_bps <= link ? "over 80 %" : "frames lost";
    printf("| %u bps | %.0f | %.0f | %.0f | %.0f | %.0f %% (%s) | %.1f (%.1f) | %.1f (%.1f) |\n",
           air[i], uart, on_air, link, budget80, 100 * def_bps / link, verdict, s9, 2 * s9 / 8,
           si, si / 8);
  }
}

static void budget(void) {
  gen_rng r = {5};
  double csv = csv_line_len(&r);
  static const unsigned bauds[2] = {9600, 19200};
  printf("## Frame sizes (bytes on the wire, delimiter included)\n\n");
  printf("| message | samples per frame | frame bytes | bytes per sample |\n|---|---|---|---|\n");
  for (unsigned k = 1; k <= RS_IMU_BLOCKS_MAX; k *= 2)
    printf("| IMU block (accel mean + gyro delta-angle) | %u | %zu | %.1f |\n", k, imu_frame(k), (double)imu_frame(k) / k);
  for (unsigned k = 1; k <= RS_MAG_SAMPLES_MAX; k *= 2)
    printf("| MAG | %u | %zu | %.1f |\n", k, mag_frame(k), (double)mag_frame(k) / k);
  for (unsigned k = 1; k <= RS_RANGE_SAMPLES_MAX; k *= 2)
    printf("| RANGE | %u | %zu | %.1f |\n", k, range_frame(k), (double)range_frame(k) / k);
  printf("| STATUS | 1 | %u | |\n| ACK | 1 | %u | |\n| CMD ping / set rates | 1 | %u / %u | |\n",
         (unsigned)RS_FRAME_SIZE(RS_STATUS_LEN), (unsigned)RS_FRAME_SIZE(RS_ACK_LEN),
         (unsigned)RS_FRAME_SIZE(5), (unsigned)RS_FRAME_SIZE(8));

  printf("\n## 9-axis samples per second in 80 %% of the link\n\n");
  printf("One 9-axis sample = one IMU block + one MAG sample (ours), one RAW_IMU message (MAVLink v2),\n"
         "or one CSV text line. Bytes per second at 8N1: baud / 10.\n\n");
  printf("| format | bytes per 9-axis sample | at 9600 bps | at 19200 bps | vs MAVLink |\n|---|---|---|---|---|\n");
  printf("| MAVLink v2 RAW_IMU | %d | %.1f /s | %.1f /s | 1.00 |\n", MAV_RAW_IMU,
         0.8 * 960 / MAV_RAW_IMU, 0.8 * 1920 / MAV_RAW_IMU);
  printf("| CSV line, no check | %.1f | %.1f /s | %.1f /s | %.2f |\n", csv, 0.8 * 960 / csv,
         0.8 * 1920 / csv, MAV_RAW_IMU / csv);
  printf("| CSV line + NMEA *hh checksum | %.1f | %.1f /s | %.1f /s | %.2f |\n", csv + 3,
         0.8 * 960 / (csv + 3), 0.8 * 1920 / (csv + 3), MAV_RAW_IMU / (csv + 3));
  for (unsigned k = 1; k <= 8; k++) {
    double per = (double)imu_frame(k) / k + (double)mag_frame(k) / k;
    printf("| rigscope, %u per frame | %.2f | %.1f /s | %.1f /s | %.2f |\n", k, per, 0.8 * 960 / per,
           0.8 * 1920 / per, MAV_RAW_IMU / per);
  }

  printf("\n## Rate settings\n\n");
  printf("| setting | IMU blocks/s (per frame) | MAG /s (per frame) | RANGE /s (per frame) | STATUS /s | bytes/s | load at 9600 | at 19200 |\n|---|---|---|---|---|---|---|---|\n");
  rs_rates set[4];
  const char *names[4] = {"default (9600)", "fast 19200", "IMU only, 9600", "max 9-axis, 9600"};
  rs_rates_default(&set[0]);
  set[1] = (rs_rates){.imu_n = 4, .imu_k = 5, .mag_period_ms = 33, .mag_k = 5, .range_period_ms = 60, .range_k = 4, .status_period_ds = 10};
  set[2] = (rs_rates){.imu_n = 5, .imu_k = 8, .mag_period_ms = 0, .mag_k = 0, .range_period_ms = 0, .range_k = 0, .status_period_ds = 10};
  set[3] = (rs_rates){.imu_n = 7, .imu_k = 8, .mag_period_ms = 35, .mag_k = 8, .range_period_ms = 0, .range_k = 0, .status_period_ds = 50};
  for (int i = 0; i < 4; i++) {
    const rs_rates *s = &set[i];
    double imu = s->imu_k ? 1e6 / (RS_IMU_PERIOD_US_DEFAULT * (double)s->imu_n) : 0;
    double mag = s->mag_period_ms ? 1000.0 / s->mag_period_ms : 0;
    double rng = s->range_period_ms ? 1000.0 / s->range_period_ms : 0;
    double bps = rs_rates_dbytes_per_s(s, RS_IMU_PERIOD_US_DEFAULT) / 10.0;
    printf("| %s | %.1f (%u) | %.1f (%u) | %.1f (%u) | %.1f | %.0f | %.1f %% | %.1f %% |\n", names[i], imu,
           s->imu_k, mag, s->mag_k, rng, s->range_k, 10.0 / s->status_period_ds, bps,
           rs_rates_load_pm(s, RS_IMU_PERIOD_US_DEFAULT, bauds[0]) / 10.0,
           rs_rates_load_pm(s, RS_IMU_PERIOD_US_DEFAULT, bauds[1]) / 10.0);
  }
  /* the default content as MAVLink: RAW_IMU carries the mag, at the IMU rate */
  double mav = 20.0 * MAV_RAW_IMU + 10.0 * MAV_DISTANCE_SENSOR + MAV_HEARTBEAT + MAV_SYS_STATUS;
  printf("\nThe default content as MAVLink v2 (RAW_IMU at 20 Hz, DISTANCE_SENSOR at 10 Hz, HEARTBEAT and\n"
         "SYS_STATUS at 1 Hz): %.0f bytes/s, %.0f %% of 9600 bps.\n", mav, mav / 960 * 100);
  air_rates();
}

static void throughput(void) {
  gen_rng r = {99};
  const size_t cap = 16u << 20;
  uint8_t *s = malloc(cap);
  if (!s)
    exit(1);
  size_t len = 0;
  uint32_t frames = 0;
  while (len + RS_FRAME_MAX < cap) {
    rs_msg m;
    gen_msg(&r, &m, frames % 3 == 2 ? RS_MSG_MAG : RS_MSG_IMU, (uint16_t)frames);
    len += rs_encode(&m, s + len, cap - len);
    frames++;
  }
  double best = 1e9;
  for (int rep = 0; rep < 5; rep++) {
    rs_decoder d;
    static uint8_t dbuf[RS_FRAME_INNER_MAX];
    rs_decoder_init(&d, dbuf, sizeof dbuf);
    double t0 = now_s();
    size_t at = 0;
    while (at < len) {
      rs_msg m;
      int got;
      at += rs_decoder_feed(&d, s + at, len - at, &m, &got);
    }
    double dt = now_s() - t0;
    if (d.c.frames_ok != frames) {
      fprintf(stderr, "decoded %u of %u frames\n", d.c.frames_ok, frames);
      exit(1);
    }
    if (dt < best)
      best = dt;
  }
  printf("decoder: %.1f MB/s (%.2f Mframes/s; %zu bytes of IMU and MAG frames, best of 5)\n",
         (double)len / best / 1e6, frames / best / 1e6, len);
  free(s);
}

int main(int argc, char **argv) {
  if (argc > 1 && !strcmp(argv[1], "--budget")) {
    budget();
    return 0;
  }
  throughput();
  budget();
  return 0;
}
