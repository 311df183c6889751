/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Protocol figures: decoder throughput, encoded bytes per sample for each
 * message, and the link budget tables of docs/protocol.md (--budget), for
 * MAVLink, version 1 and version 2 side by side; --budget CAPTURE... adds
 * what version 2 took in rig captures (rig-sim --capture).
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
#define MAV_RAW_IMU (MAV_OVERHEAD + 29) /* one 9-axis sample */
#define MAV_DISTANCE_SENSOR (MAV_OVERHEAD + 14)
#define MAV_HEARTBEAT (MAV_OVERHEAD + 9)
#define MAV_SYS_STATUS (MAV_OVERHEAD + 31)

static size_t imu_frame(unsigned k) {
  return RS_FRAME_SIZE(RS_IMU_HEAD_LEN + k * RS_IMU_BLOCK_LEN);
}
static size_t mag_frame(unsigned k) {
  return RS_FRAME_SIZE(RS_MAG_HEAD_LEN + k * RS_MAG_SAMPLE_LEN);
}
static size_t range_frame(unsigned k) {
  return RS_FRAME_SIZE(RS_RANGE_HEAD_LEN + k * RS_RANGE_SAMPLE_LEN);
}
/* version 2: the largest frames, what the budget counts */
static size_t imu_frame2(unsigned k) { return rs_v2_frame_size_max(RS_MSG_IMU, (uint8_t)k); }
static size_t mag_frame2(unsigned k) { return rs_v2_frame_size_max(RS_MSG_MAG, (uint8_t)k); }

/* Bytes per IMU block and per MAG sample of the version 2 frames in
 * captures; 0 when none. */
static int measured_v2(int n, char **paths, double *per_block, double *per_sample, double *blocks) {
  double bytes[2] = {0}, elems[2] = {0};
  for (int i = 0; i < n; i++) {
    FILE *f = fopen(paths[i], "rb");
    if (!f) {
      fprintf(stderr, "bench-proto: cannot open %s\n", paths[i]);
      exit(1);
    }
    static uint8_t frame[RS_FRAME_INNER_MAX];
    size_t len = 0;
    int c, over = 0;
    while ((c = getc(f)) != EOF) {
      if (c) {
        if (len < sizeof frame)
          frame[len++] = (uint8_t)c;
        else
          over = 1;
        continue;
      }
      rs_msg m;
      if (!over && len && rs_frame_version(frame, len) == RS_PROTO_V2 &&
          rs_frame_decode(frame, len, &m) == RS_FRAME_OK &&
          (m.type == RS_MSG_IMU || m.type == RS_MSG_MAG)) {
        int imu = m.type == RS_MSG_IMU;
        bytes[!imu] += (double)len + 1;
        elems[!imu] += imu ? m.u.imu.count : m.u.mag.count;
      }
      len = 0;
      over = 0;
    }
    fclose(f);
  }
  if (!elems[0] || !elems[1])
    return 0;
  *per_block = bytes[0] / elems[0];
  *per_sample = bytes[1] / elems[1];
  *blocks = elems[0];
  return 1;
}

/* Mean length of one 9-axis sample as an ASCII CSV line ("t,ax,...,mz\r\n")
 * with realistic raw values, and the same with an NMEA-style "*hh"
 * checksum (which detects far less than our CRC). */
static double csv_line_len(gen_rng *r) {
  double total = 0;
  const int n = 10000;
  for (int i = 0; i < n; i++) {
    char line[160];
    int len = snprintf(line, sizeof line, "%u,%d,%d,%d,%d,%d,%d,%d,%d,%d\r\n",
                       (unsigned)(100000 + gen_below(r, 900000)), (int)gen_below(r, 2000) - 1000,
                       (int)gen_below(r, 2000) - 1000, -16384 + (int)gen_below(r, 600) - 300,
                       (int)gen_below(r, 400) - 200, (int)gen_below(r, 400) - 200,
                       (int)gen_below(r, 400) - 200, (int)gen_below(r, 800) - 400,
                       (int)gen_below(r, 800) - 400, (int)gen_below(r, 800) - 400);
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
  double def_bps2 = rs_rates_dbytes_per_s_v(&def, RS_IMU_PERIOD_US_DEFAULT, RS_PROTO_V2) / 10.0;
  double nine = (double)imu_frame(8) / 8 + (double)mag_frame(8) / 8; /* B per 9-axis sample */
  double nine2 = (double)imu_frame2(8) / 8 + (double)mag_frame2(8) / 8;
  double imu = (double)imu_frame(8) / 8, imu2 = (double)imu_frame2(8) / 8;
  printf("\n## What each air rate allows\n\n");
  printf(
      "The radio's UART at the same rate as its air rate; the link carries the smaller of the "
      "UART's\n"
      "baud/10 and what the air carries in packets (rig-sim's model of the APC-220). 9-axis = one\n"
      "IMU block and one MAG sample, 8 to a frame; IMU only = IMU blocks, 8 to a frame (one STATUS "
      "a\n"
      "second is left out of both); version 2 at its largest frames. The default rates send %.0f "
      "B/s\n"
      "in version 1, %.0f B/s at most in version 2.\n\n",
      def_bps, def_bps2);
  printf("| air rate | UART B/s | air B/s | link B/s | 80 %% of it | default rates v1 | v2 | "
         "9-axis samples/s "
         "v1 (frames/s) | v2 | IMU blocks/s v1 (frames/s) | v2 "
         "|\n|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (int i = 0; i < 4; i++) {
    sim_radio_cfg c;
    sim_radio_cfg_default(&c);
    c.air_bps = air[i];
    double uart = air[i] / 10.0, on_air = sim_radio_capacity(&c);
    double link = uart < on_air ? uart : on_air, budget80 = 0.8 * link;
    double s9 = budget80 / nine, si = budget80 / imu, s92 = budget80 / nine2, si2 = budget80 / imu2;
    const char *verdict = def_bps <= budget80 ? "fits"
                          : def_bps <= link   ? "over 80 %"
                                              : "frames lost";
    const char *verdict2 = def_bps2 <= budget80 ? "fits"
                           : def_bps2 <= link   ? "over 80 %"
                                                : "frames lost";
    printf("| %u bps | %.0f | %.0f | %.0f | %.0f | %.0f %% (%s) | %.0f %% (%s) | %.1f (%.1f) | "
           "%.1f (%.1f) "
           "| %.1f (%.1f) | %.1f (%.1f) |\n",
           air[i], uart, on_air, link, budget80, 100 * def_bps / link, verdict,
           100 * def_bps2 / link, verdict2, s9, 2 * s9 / 8, s92, 2 * s92 / 8, si, si / 8, si2,
           si2 / 8);
  }
}

static void budget(int ncap, char **caps) {
  gen_rng r = {5};
  double csv = csv_line_len(&r);
  static const unsigned bauds[2] = {9600, 19200};
  printf("## Frame sizes (bytes on the wire, delimiter included)\n\n");
  printf("Version 2's IMU and MAG frames are their largest, every channel at its cap; the other\n"
         "messages are the same in both versions.\n\n");
  printf("| message | samples per frame | frame bytes v1 | bytes per sample v1 | frame bytes v2 "
         "(largest) "
         "| bytes per sample v2 |\n|---|---|---|---|---|---|\n");
  for (unsigned k = 1; k <= RS_IMU_BLOCKS_MAX; k *= 2)
    printf("| IMU block (accel mean + gyro delta-angle) | %u | %zu | %.1f | %zu | %.1f |\n", k,
           imu_frame(k), (double)imu_frame(k) / k, imu_frame2(k), (double)imu_frame2(k) / k);
  for (unsigned k = 1; k <= RS_MAG_SAMPLES_MAX; k *= 2)
    printf("| MAG | %u | %zu | %.1f | %zu | %.1f |\n", k, mag_frame(k), (double)mag_frame(k) / k,
           mag_frame2(k), (double)mag_frame2(k) / k);
  for (unsigned k = 1; k <= RS_RANGE_SAMPLES_MAX; k *= 2)
    printf("| RANGE | %u | %zu | %.1f | %zu | %.1f |\n", k, range_frame(k),
           (double)range_frame(k) / k, range_frame(k), (double)range_frame(k) / k);
  printf("| STATUS | 1 | %u | | %u | |\n| ACK | 1 | %u | | %u | |\n| CMD ping / set rates | 1 | %u "
         "/ %u | | %u / %u | |\n",
         (unsigned)RS_FRAME_SIZE(RS_STATUS_LEN), (unsigned)RS_FRAME_SIZE(RS_STATUS_LEN),
         (unsigned)RS_FRAME_SIZE(RS_ACK_LEN), (unsigned)RS_FRAME_SIZE(RS_ACK_LEN),
         (unsigned)RS_FRAME_SIZE(5), (unsigned)RS_FRAME_SIZE(8), (unsigned)RS_FRAME_SIZE(5),
         (unsigned)RS_FRAME_SIZE(8));

  printf("\n## 9-axis samples per second in 80 %% of the link\n\n");
  printf("One 9-axis sample = one IMU block + one MAG sample (ours), one RAW_IMU message (MAVLink "
         "v2),\n"
         "or one CSV text line. Bytes per second at 8N1: baud / 10.\n\n");
  printf("| format | bytes per 9-axis sample | at 9600 bps | at 19200 bps | vs MAVLink "
         "|\n|---|---|---|---|---|\n");
  printf("| MAVLink v2 RAW_IMU | %d | %.1f /s | %.1f /s | 1.00 |\n", MAV_RAW_IMU,
         0.8 * 960 / MAV_RAW_IMU, 0.8 * 1920 / MAV_RAW_IMU);
  printf("| CSV line, no check | %.1f | %.1f /s | %.1f /s | %.2f |\n", csv, 0.8 * 960 / csv,
         0.8 * 1920 / csv, MAV_RAW_IMU / csv);
  printf("| CSV line + NMEA *hh checksum | %.1f | %.1f /s | %.1f /s | %.2f |\n", csv + 3,
         0.8 * 960 / (csv + 3), 0.8 * 1920 / (csv + 3), MAV_RAW_IMU / (csv + 3));
  for (unsigned k = 1; k <= 8; k++) {
    double per = (double)imu_frame(k) / k + (double)mag_frame(k) / k;
    printf("| rigscope v1, %u per frame | %.2f | %.1f /s | %.1f /s | %.2f |\n", k, per,
           0.8 * 960 / per, 0.8 * 1920 / per, MAV_RAW_IMU / per);
  }
  for (unsigned k = 1; k <= 8; k++) {
    double per = (double)imu_frame2(k) / k + (double)mag_frame2(k) / k;
    printf("| rigscope v2 (largest frames), %u per frame | %.2f | %.1f /s | %.1f /s | %.2f |\n", k,
           per, 0.8 * 960 / per, 0.8 * 1920 / per, MAV_RAW_IMU / per);
  }
  double pb, ps, nb;
  if (ncap && measured_v2(ncap, caps, &pb, &ps, &nb)) {
    double per = pb + ps;
    printf("| rigscope v2 as the rig sent it (%d captures, %.0f blocks) | %.2f | %.1f /s | %.1f /s "
           "| %.2f |\n",
           ncap, nb, per, 0.8 * 960 / per, 0.8 * 1920 / per, MAV_RAW_IMU / per);
  }

  printf("\nSide by side, 8 per frame at 9600 bps: MAVLink v2 %.1f /s, rigscope v1 %.1f /s, "
         "v2 at least %.1f /s (%.2f x MAVLink)",
         0.8 * 960 / MAV_RAW_IMU, 0.8 * 960 / ((double)imu_frame(8) / 8 + (double)mag_frame(8) / 8),
         0.8 * 960 / ((double)imu_frame2(8) / 8 + (double)mag_frame2(8) / 8),
         MAV_RAW_IMU / ((double)imu_frame2(8) / 8 + (double)mag_frame2(8) / 8));
  if (ncap && measured_v2(ncap, caps, &pb, &ps, &nb))
    printf(", %.1f /s as the rig sent it", 0.8 * 960 / (pb + ps));
  printf(".\n");

  printf("\n## Rate settings\n\n");
  printf("Version 2 at its largest frames, as rs_rates_check counts it.\n\n");
  printf("| setting | IMU blocks/s (per frame) | MAG /s (per frame) | RANGE /s (per frame) | "
         "STATUS /s | bytes/s v1 | load at 9600 v1 | at 19200 v1 | bytes/s v2 | load at 9600 v2 | "
         "at 19200 v2 |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
  rs_rates set[5];
  const char *names[5] = {"default (9600)", "fast 19200", "IMU only, 9600", "max 9-axis v1, 9600",
                          "max 9-axis v2, 9600"};
  rs_rates_default(&set[0]);
  set[1] = (rs_rates){.imu_n = 4,
                      .imu_k = 5,
                      .mag_period_ms = 33,
                      .mag_k = 5,
                      .range_period_ms = 60,
                      .range_k = 4,
                      .status_period_ds = 10};
  set[2] = (rs_rates){.imu_n = 5,
                      .imu_k = 8,
                      .mag_period_ms = 0,
                      .mag_k = 0,
                      .range_period_ms = 0,
                      .range_k = 0,
                      .status_period_ds = 10};
  set[3] = (rs_rates){.imu_n = 7,
                      .imu_k = 8,
                      .mag_period_ms = 35,
                      .mag_k = 8,
                      .range_period_ms = 0,
                      .range_k = 0,
                      .status_period_ds = 50};
  set[4] = (rs_rates){.imu_n = 5,
                      .imu_k = 8,
                      .mag_period_ms = 25,
                      .mag_k = 8,
                      .range_period_ms = 0,
                      .range_k = 0,
                      .status_period_ds = 50};
  for (int i = 0; i < 5; i++) {
    const rs_rates *s = &set[i];
    double imu = s->imu_k ? 1e6 / (RS_IMU_PERIOD_US_DEFAULT * (double)s->imu_n) : 0;
    double mag = s->mag_period_ms ? 1000.0 / s->mag_period_ms : 0;
    double rng = s->range_period_ms ? 1000.0 / s->range_period_ms : 0;
    double bps = rs_rates_dbytes_per_s(s, RS_IMU_PERIOD_US_DEFAULT) / 10.0;
    double bps2 = rs_rates_dbytes_per_s_v(s, RS_IMU_PERIOD_US_DEFAULT, RS_PROTO_V2) / 10.0;
    printf("| %s | %.1f (%u) | %.1f (%u) | %.1f (%u) | %.1f | %.0f | %.1f %% | %.1f %% | %.0f | "
           "%.1f %% | %.1f %% |\n",
           names[i], imu, s->imu_k, mag, s->mag_k, rng, s->range_k, 10.0 / s->status_period_ds, bps,
           rs_rates_load_pm(s, RS_IMU_PERIOD_US_DEFAULT, bauds[0]) / 10.0,
           rs_rates_load_pm(s, RS_IMU_PERIOD_US_DEFAULT, bauds[1]) / 10.0, bps2,
           rs_rates_load_pm_v(s, RS_IMU_PERIOD_US_DEFAULT, bauds[0], RS_PROTO_V2) / 10.0,
           rs_rates_load_pm_v(s, RS_IMU_PERIOD_US_DEFAULT, bauds[1], RS_PROTO_V2) / 10.0);
  }
  /* the default content as MAVLink: RAW_IMU carries the mag, at the IMU rate */
  double mav = 20.0 * MAV_RAW_IMU + 10.0 * MAV_DISTANCE_SENSOR + MAV_HEARTBEAT + MAV_SYS_STATUS;
  printf("\nThe default content as MAVLink v2 (RAW_IMU at 20 Hz, DISTANCE_SENSOR at 10 Hz, "
         "HEARTBEAT and\n"
         "SYS_STATUS at 1 Hz): %.0f bytes/s, %.0f %% of 9600 bps.\n",
         mav, mav / 960 * 100);
  air_rates();
}

/* decoding speed of IMU and MAG frames in a version (2: a rig's smooth
 * motion, so the frames are the sizes a rig sends) */
static void throughput(uint8_t version) {
  gen_rng r = {99};
  const size_t cap = 16u << 20;
  uint8_t *s = malloc(cap);
  if (!s)
    exit(1);
  size_t len = 0;
  uint32_t frames = 0;
  while (len + RS_FRAME_MAX < cap) {
    rs_msg m;
    uint8_t type = frames % 3 == 2 ? RS_MSG_MAG : RS_MSG_IMU;
    if (version == RS_PROTO_V2)
      gen_msg_smooth(&r, &m, type, (uint16_t)frames, 100);
    else
      gen_msg(&r, &m, type, (uint16_t)frames);
    len += rs_encode_v(&m, version, s + len, cap - len);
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
  printf("decoder, version %u: %.1f MB/s (%.2f Mframes/s; %zu bytes of IMU and MAG frames, best of "
         "5)\n",
         version, (double)len / best / 1e6, frames / best / 1e6, len);
  free(s);
}

int main(int argc, char **argv) {
  if (argc > 1 && !strcmp(argv[1], "--budget")) {
    budget(argc - 2, argv + 2);
    return 0;
  }
  throughput(RS_PROTO_V1);
  throughput(RS_PROTO_V2);
  budget(0, NULL);
  return 0;
}
