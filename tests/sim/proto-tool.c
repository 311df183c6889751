/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Protocol helpers for tests and for the figures of docs/protocol.md:
 *   proto-tool transcode IN OUT 1|2 [--coarse-ok]   a capture's frames
 *       re-encoded in a version, in order, seq kept; exit 1 when a message
 *       does not come back exactly (version 2 coarsens only beyond its
 *       caps), unless --coarse-ok
 *   proto-tool set-rates N,K,MP,MK,RP,RK,SD > F   a SET_RATES frame (for
 *       rig-sim --uplink-file F --uplink-at S)
 *   proto-tool codes CAPTURE...   version 2 IMU and MAG frames: bytes per
 *       element and how often each channel was coarsened
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rs_proto.h"

static int same(const rs_msg *a, const rs_msg *b) {
  uint8_t fa[RS_FRAME_MAX], fb[RS_FRAME_MAX];
  size_t na = rs_encode(a, fa, sizeof fa), nb = rs_encode(b, fb, sizeof fb);
  return na && na == nb && !memcmp(fa, fb, na);
}

static uint8_t *slurp(const char *path, size_t *len) {
  FILE *f = fopen(path, "rb");
  if (!f) {
    fprintf(stderr, "proto-tool: cannot open %s\n", path);
    exit(1);
  }
  size_t cap = 1 << 16, n = 0, r;
  uint8_t *b = malloc(cap);
  while (b && (r = fread(b + n, 1, cap - n, f)) > 0)
    if ((n += r) == cap)
      b = realloc(b, cap *= 2);
  fclose(f);
  if (!b)
    exit(1);
  *len = n;
  return b;
}

static int transcode(const char *inp, const char *outp, uint8_t version, int coarse_ok) {
  size_t len, frames = 0, bytes_out = 0, inexact = 0;
  uint8_t *b = slurp(inp, &len);
  FILE *out = fopen(outp, "wb");
  if (!out) {
    fprintf(stderr, "proto-tool: cannot write %s\n", outp);
    return 1;
  }
  static uint8_t dbuf[RS_FRAME_INNER_MAX];
  rs_decoder d;
  rs_decoder_init(&d, dbuf, sizeof dbuf);
  for (size_t at = 0; at < len;) {
    rs_msg m, back;
    int got;
    at += rs_decoder_feed(&d, b + at, len - at, &m, &got);
    if (!got)
      continue;
    uint8_t f[RS_FRAME_MAX];
    size_t n = rs_encode_v(&m, version, f, sizeof f);
    if (!n || rs_frame_decode(f, n - 1, &back) != RS_FRAME_OK) {
      fprintf(stderr, "proto-tool: frame %zu does not encode in version %u\n", frames, version);
      return 1;
    }
    inexact += !same(&m, &back);
    if (fwrite(f, 1, n, out) != n)
      break;
    bytes_out += n;
    frames++;
  }
  free(b);
  if (fclose(out) || bytes_out == 0) {
    fprintf(stderr, "proto-tool: nothing written to %s\n", outp);
    return 1;
  }
  printf("%zu frames, %zu bytes in, %zu bytes out in version %u, %zu not exact\n", frames, len,
         bytes_out, version, inexact);
  return inexact && !coarse_ok ? 1 : 0;
}

static int set_rates(const char *list) {
  unsigned v[7];
  char tail;
  if (sscanf(list, "%u,%u,%u,%u,%u,%u,%u%c", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5], &v[6],
             &tail) != 7) {
    fprintf(stderr, "proto-tool: set-rates takes seven numbers, e.g. 5,8,25,8,0,0,50\n");
    return 2;
  }
  rs_msg m;
  memset(&m, 0, sizeof m);
  m.type = RS_MSG_CMD;
  m.seq = 1;
  m.restart = 1;
  m.u.cmd.cmd = RS_CMD_SET_RATES;
  m.u.cmd.rates = (rs_rates){(uint8_t)v[0], (uint8_t)v[1], (uint8_t)v[2], (uint8_t)v[3],
                             (uint8_t)v[4], (uint8_t)v[5], (uint8_t)v[6]};
  uint8_t f[RS_FRAME_MAX + 1];
  f[0] = 0; /* a delimiter first: the radio's receiver may hold junk */
  size_t n = 1 + rs_encode(&m, f + 1, RS_FRAME_MAX);
  return fwrite(f, 1, n, stdout) == n && fflush(stdout) == 0 ? 0 : 1;
}

/* COBS-decode a frame's body (docs/protocol.md, section 1.3) */
static size_t unstuff(const uint8_t *in, size_t n, uint8_t *out) {
  size_t o = 0;
  for (size_t i = 0; i < n;) {
    uint8_t code = in[i++];
    for (uint8_t j = 1; j < code && i < n; j++)
      out[o++] = in[i++];
    if (code < 0xFF && i < n)
      out[o++] = 0;
  }
  return o;
}

/* bytes per element of version 2 IMU and MAG frames, and how often each
 * kind of channel (acc, gyro sum, magnetometer) was coarsened */
static int codes(int argc, char **argv) {
  static const char *const kind[3] = {"acc", "gyro", "mag"};
  double bytes[2] = {0}, elems[2] = {0};
  unsigned long chans[3] = {0}, coarse[3] = {0}, shifts[3][16] = {{0}};
  for (int i = 0; i < argc; i++) {
    size_t len;
    uint8_t *b = slurp(argv[i], &len);
    for (size_t at = 0, start = 0; at < len; at++) {
      if (b[at])
        continue;
      size_t n = at - start;
      const uint8_t *f = b + start;
      rs_msg m;
      start = at + 1;
      if (!n || rs_frame_decode(f, n, &m) != RS_FRAME_OK || rs_frame_version(f, n) != RS_PROTO_V2 ||
          (m.type != RS_MSG_IMU && m.type != RS_MSG_MAG))
        continue;
      int imu = m.type == RS_MSG_IMU, k = imu ? m.u.imu.count : m.u.mag.count;
      bytes[!imu] += (double)n + 1;
      elems[!imu] += k;
      if (k < 2)
        continue;
      uint8_t body[RS_FRAME_MAX];
      unstuff(f + 2, n - 6, body);
      size_t at_count =
          3 + (imu ? RS_IMU_HEAD_LEN + RS_IMU_BLOCK_LEN : RS_MAG_HEAD_LEN + RS_MAG_SAMPLE_LEN);
      for (int c = 0; c < (imu ? 6 : 3); c++) {
        int kd = imu ? c / 3 : 2;
        unsigned s = body[at_count + 1 + c] >> 4;
        chans[kd]++;
        coarse[kd] += s > 0;
        shifts[kd][s]++;
      }
    }
    free(b);
  }
  double bi = elems[0] ? bytes[0] / elems[0] : 0, bm = elems[1] ? bytes[1] / elems[1] : 0;
  printf("IMU %.0f blocks, %.2f B each; MAG %.0f samples, %.2f B each: %.2f B per nine-axis "
         "sample, %.1f a second in 80 %% of 9600 bps\n",
         elems[0], bi, elems[1], bm, bi + bm, bi + bm > 0 ? 768 / (bi + bm) : 0);
  for (int kd = 0; kd < 3; kd++) {
    printf("%s channels: %lu, coarsened %lu (%.2f %%)", kind[kd], chans[kd], coarse[kd],
           chans[kd] ? 100.0 * coarse[kd] / chans[kd] : 0);
    for (int s = 1; s < 16; s++)
      if (shifts[kd][s])
        printf(", shift %d: %lu", s, shifts[kd][s]);
    printf("\n");
  }
  return 0;
}

int main(int argc, char **argv) {
  if ((argc == 5 || (argc == 6 && !strcmp(argv[5], "--coarse-ok"))) &&
      !strcmp(argv[1], "transcode") && (!strcmp(argv[4], "1") || !strcmp(argv[4], "2")))
    return transcode(argv[2], argv[3], (uint8_t)atoi(argv[4]), argc == 6);
  if (argc == 3 && !strcmp(argv[1], "set-rates"))
    return set_rates(argv[2]);
  if (argc >= 3 && !strcmp(argv[1], "codes"))
    return codes(argc - 2, argv + 2);
  fprintf(stderr,
          "usage: proto-tool transcode IN OUT 1|2 [--coarse-ok] | set-rates N,K,MP,MK,RP,RK,SD | "
          "codes CAPTURE...\n");
  return 2;
}
