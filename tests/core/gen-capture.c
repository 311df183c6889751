/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A generated raw capture (see gen-capture.h). */
#include "gen-capture.h"

#include <math.h>
#include <string.h>

#include "rs_proto.h"

static uint32_t next_rand(uint32_t *s) {
  *s = *s * 1664525u + 1013904223u;
  return *s >> 8;
}

int gen_capture_write(FILE *f, const gen_capture_opts *o, gen_capture_stats *st) {
  memset(st, 0, sizeof *st);
  rs_rates r;
  rs_rates_default(&r);
  const int64_t period = RS_IMU_PERIOD_US_DEFAULT;
  const int64_t every[4] = {period * r.imu_n * r.imu_k, (int64_t)r.mag_period_ms * 1000 * r.mag_k,
                            (int64_t)r.range_period_ms * 1000 * r.range_k,
                            (int64_t)r.status_period_ds * 100000};
  int64_t next[4] = {0, 13000, 29000, 500000};
  const int64_t end = (int64_t)(o->seconds * 1e6);
  uint32_t rng = o->seed ? o->seed : 1;
  uint16_t seq = 0;
  uint8_t buf[RS_FRAME_MAX];
  for (;;) {
    int k = -1;
    for (int i = 0; i < 4; i++)
      if (next[i] < end && (k < 0 || next[i] < next[k]))
        k = i;
    if (k < 0)
      break;
    int64_t t = next[k];
    next[k] += every[k];
    rs_msg m;
    memset(&m, 0, sizeof m);
    m.seq = seq;
    m.restart = seq < RS_RESTART_WINDOW && st->frames < RS_RESTART_WINDOW;
    uint32_t tr = o->t0_us + (uint32_t)t;
    double ang = t * 1e-6 * 0.3;
    switch (k) {
    case 0:
      m.type = RS_MSG_IMU;
      m.u.imu.t_us = tr;
      m.u.imu.period_us = (uint16_t)period;
      m.u.imu.n = r.imu_n;
      m.u.imu.count = r.imu_k;
      for (int b = 0; b < r.imu_k; b++) {
        m.u.imu.block[b].acc[0] = (int16_t)((int)(next_rand(&rng) % 81) - 40);
        m.u.imu.block[b].acc[1] = (int16_t)((int)(next_rand(&rng) % 81) - 40);
        m.u.imu.block[b].acc[2] = (int16_t)(16384 + (int)(next_rand(&rng) % 81) - 40);
        m.u.imu.block[b].gyr_sum[2] = 131 * r.imu_n * 17 / 10;
      }
      st->imu_blocks += r.imu_k;
      break;
    case 1:
      m.type = RS_MSG_MAG;
      m.u.mag.t_us = tr;
      m.u.mag.period_ms = r.mag_period_ms;
      m.u.mag.gain = 1;
      m.u.mag.count = r.mag_k;
      for (int i = 0; i < r.mag_k; i++) {
        m.u.mag.xyz[i][0] = (int16_t)(240 * cos(ang));
        m.u.mag.xyz[i][1] = (int16_t)(-240 * sin(ang));
        m.u.mag.xyz[i][2] = -420;
      }
      st->mag_samples += r.mag_k;
      break;
    case 2:
      m.type = RS_MSG_RANGE;
      m.u.range.t_us = tr;
      m.u.range.period_ms = r.range_period_ms;
      m.u.range.temp_cC = 2000;
      m.u.range.count = r.range_k;
      for (int i = 0; i < r.range_k; i++)
        m.u.range.echo_us[i] = (uint16_t)(6988 + next_rand(&rng) % 50);
      st->range_samples += r.range_k;
      break;
    default:
      m.type = RS_MSG_STATUS;
      m.u.status.uptime_ms = tr / 1000;
      m.u.status.frames_sent = (uint32_t)st->frames;
      m.u.status.fw_major = 0;
      m.u.status.fw_minor = 9;
      m.u.status.rates = r;
      m.u.status.imu_period_us = (uint16_t)period;
      st->status_frames++;
      break;
    }
    seq++;
    st->frames++;
    if (o->drop_every && st->frames % o->drop_every == 0) {
      st->dropped++;
      /* what was dropped is not in the counts of what the capture holds */
      if (k == 0)
        st->imu_blocks -= r.imu_k;
      else if (k == 1)
        st->mag_samples -= r.mag_k;
      else if (k == 2)
        st->range_samples -= r.range_k;
      else
        st->status_frames--;
      continue;
    }
    size_t len = rs_encode(&m, buf, sizeof buf);
    if (!len || fwrite(buf, 1, len, f) != len)
      return -1;
    st->written++;
    st->bytes += len;
  }
  return 0;
}
