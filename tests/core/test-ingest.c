/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Bytes to timed frames: chunking, clock across a wrap, restarts, losses. */
#include <string.h>

#include "../common/check.h"
#include "rs-ingest.h"

#define MAX_FRAMES 4096

typedef struct {
  int n;
  rs_msg msg[MAX_FRAMES];
  int64_t t[MAX_FRAMES], host[MAX_FRAMES];
  int restart[MAX_FRAMES];
} got_t;

static void on_frame(void *ud, const rs_frame_event *f) {
  got_t *g = ud;
  CHECK(g->n < MAX_FRAMES);
  g->msg[g->n] = *f->msg;
  g->t[g->n] = f->t_us;
  g->host[g->n] = f->host_us;
  g->restart[g->n] = f->restart;
  g->n++;
}

static size_t put_imu(uint8_t *out, uint16_t seq, int restart, uint32_t t_us) {
  rs_msg m;
  memset(&m, 0, sizeof m);
  m.type = RS_MSG_IMU;
  m.seq = seq;
  m.restart = (uint8_t)restart;
  m.u.imu.t_us = t_us;
  m.u.imu.period_us = 5000;
  m.u.imu.n = 10;
  m.u.imu.count = 4;
  m.u.imu.block[0].acc[2] = 16384;
  size_t n = rs_encode(&m, out, RS_FRAME_MAX);
  CHECK(n > 0);
  return n;
}

static size_t put_status(uint8_t *out, uint16_t seq, int restart) {
  rs_msg m;
  memset(&m, 0, sizeof m);
  m.type = RS_MSG_STATUS;
  m.seq = seq;
  m.restart = (uint8_t)restart;
  m.u.status.rates.status_period_ds = 10;
  size_t n = rs_encode(&m, out, RS_FRAME_MAX);
  CHECK(n > 0);
  return n;
}

static uint8_t stream[1 << 20];

/* 1000 IMU frames of 200 ms crossing the 32-bit wrap, a STATUS every 5th
 * frame, fed in odd chunk sizes with host times; then a rig restart. */
static void stream_times(void) {
  size_t len = 0;
  uint32_t t = 0xFFFFFFFFu - 100u * 200000u; /* wraps after 100 frames */
  uint16_t seq = 300;
  for (int i = 0; i < 1000; i++) {
    len += put_imu(stream + len, seq++, 0, t);
    t += 200000u;
    if (i % 5 == 4)
      len += put_status(stream + len, seq++, 0);
  }
  /* reboot: sequence from 0 with the restart flag, rig time from ~0 */
  size_t restart_at = len;
  len += put_status(stream + len, 0, 1);
  len += put_imu(stream + len, 1, 1, 500000u);
  len += put_imu(stream + len, 2, 1, 700000u);

  rs_ingest in;
  rs_ingest_init(&in);
  static got_t g;
  memset(&g, 0, sizeof g);
  size_t off = 0, chunk = 1;
  int64_t host = 5000000;
  while (off < restart_at) {
    size_t c = chunk < restart_at - off ? chunk : restart_at - off;
    rs_ingest_feed(&in, stream + off, c, host, on_frame, &g);
    off += c;
    chunk = chunk * 7 % 61 + 1;
    host += 1000;
  }
  rs_ingest_feed(&in, stream + off, len - off, 900000000, on_frame, &g);
  CHECK(g.n == 1000 + 200 + 3);
  CHECK(in.dec.c.frames_ok == 1203 && in.dec.c.lost_frames == 0);
  CHECK(in.dec.c.integrity_failures == 0);
  /* first frame at its host time, then exactly the rig clock */
  int k = 0;
  int64_t t0 = g.t[0];
  CHECK(t0 == g.host[0]);
  for (int i = 0; i < 1200; i++) {
    if (g.msg[i].type == RS_MSG_IMU) {
      CHECK(g.t[i] == t0 + (int64_t)k * 200000);
      k++;
    } else {
      /* STATUS: at the newest rig time */
      CHECK(g.msg[i].type == RS_MSG_STATUS && g.t[i] == g.t[i - 1]);
    }
    CHECK(!g.restart[i]);
  }
  CHECK(k == 1000);
  /* the restart: flagged on the STATUS; the clock re-anchors on the next
   * timed frame at its host time */
  CHECK(g.restart[1200] && !g.restart[1201]);
  CHECK(g.t[1201] == 900000000 && g.t[1202] == 900200000);
  CHECK(in.dec.c.restarts == 1);
}

/* no host clock: host time follows rig time, a restart continues */
static void no_host(void) {
  size_t len = 0;
  len += put_imu(stream + len, 10, 0, 1000000);
  len += put_imu(stream + len, 11, 0, 1200000);
  len += put_imu(stream + len, 0, 1, 300000);
  len += put_imu(stream + len, 1, 1, 500000);
  rs_ingest in;
  rs_ingest_init(&in);
  static got_t g;
  memset(&g, 0, sizeof g);
  rs_ingest_feed(&in, stream, len, -1, on_frame, &g);
  CHECK(g.n == 4);
  CHECK(g.t[0] == 0 && g.t[1] == 200000);
  CHECK(g.t[2] == 200000 && g.t[3] == 400000);
  for (int i = 0; i < 4; i++)
    CHECK(g.host[i] == g.t[i]);
}

/* lost frames and garbage are counted; a new link drops the old partial
 * frame instead of gluing it to the new stream */
static void losses(void) {
  size_t len = 0;
  uint8_t f[RS_FRAME_MAX];
  len += put_imu(stream + len, 100, 0, 0);
  size_t n = put_imu(f, 101, 0, 200000); /* lost */
  (void)n;
  len += put_imu(stream + len, 102, 0, 400000);
  size_t cut = put_imu(f, 103, 0, 600000);
  memcpy(stream + len, f, cut / 2); /* half a frame, then the link drops */
  size_t half = len + cut / 2;
  rs_ingest in;
  rs_ingest_init(&in);
  static got_t g;
  memset(&g, 0, sizeof g);
  rs_ingest_feed(&in, stream, half, 0, on_frame, &g);
  CHECK(g.n == 2 && in.dec.c.lost_frames == 1);
  rs_ingest_new_link(&in);
  /* the new link starts mid-frame: the tail of 103 then 104 */
  len = 0;
  memcpy(stream, f + cut / 2, cut - cut / 2);
  len = cut - cut / 2;
  len += put_imu(stream + len, 104, 0, 800000);
  rs_ingest_feed(&in, stream, len, 1000000, on_frame, &g);
  CHECK(g.n == 3 && g.msg[2].seq == 104);
  CHECK(in.dec.c.integrity_failures == 1); /* the tail of 103, alone */
  CHECK(in.dec.c.lost_frames == 2);        /* 101 and 103 */
  /* garbage is an integrity failure, the next frame still decodes */
  static const uint8_t junk[] = {0x55, 0x12, 0x99, 0x00};
  rs_ingest_feed(&in, junk, sizeof junk, 1100000, on_frame, &g);
  len = put_imu(stream, 105, 0, 1000000);
  rs_ingest_feed(&in, stream, len, 1200000, on_frame, &g);
  CHECK(g.n == 4 && in.dec.c.integrity_failures == 2);
  /* a new link right after a whole frame loses nothing */
  rs_ingest_new_link(&in);
  len = put_imu(stream, 106, 0, 1200000);
  rs_ingest_feed(&in, stream, len, 1300000, on_frame, &g);
  CHECK(g.n == 5 && in.dec.c.integrity_failures == 2 && in.dec.c.lost_frames == 2);
}

int main(void) {
  stream_times();
  no_host();
  losses();
  return 0;
}
