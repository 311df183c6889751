/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Two builds of the rig firmware (meson's and the Arduino IDE's) run in
 * rig-sim with the same seed and a still, noise-free rig must stream the
 * same frames: the same messages in the same order with the same numbers
 * and the same measurements. Only what follows from the two compilers'
 * code taking different times may differ: the boot takes a few hundred us
 * more or less, so each stream's clock (t_us, uptime) is offset by a
 * constant; an echo time may read 1 us apart (the trigger lands at another
 * phase of the 0.5 us timer); and the STATUS timing fields (CPU load,
 * longest loop pass, ring peak) are the code's own. The messages are
 * compared, not the bytes: a version 1 and a version 2 build stream the
 * same ones; --b-version V also requires every frame of B in version V.
 * usage: fw-same-frames A.bin B.bin [--b-version 1|2]   (rig-sim --capture files)
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim-data.h"

/* each stream's clock offset, B - A, from its first frame */
static int64_t offset[RS_MSG_TYPE_COUNT];
static int have_offset[RS_MSG_TYPE_COUNT];

static int same_clock(int type, uint32_t ta, uint32_t tb, int64_t slack) {
  int64_t d = (int64_t)tb - (int64_t)ta;
  if (!have_offset[type]) {
    have_offset[type] = 1;
    offset[type] = d;
  }
  return d >= offset[type] - slack && d <= offset[type] + slack;
}

static int same_status(const rs_status *a, const rs_status *b) {
  /* frames_sent counts the other streams' frames too, which may fall on
   * either side of this one when the IMU stream's phase differs */
  long sent = (long)a->frames_sent - (long)b->frames_sent;
  return same_clock(RS_MSG_STATUS, a->uptime_ms, b->uptime_ms, 1) && labs(sent) <= 1 &&
         a->fw_major == b->fw_major && a->fw_minor == b->fw_minor && a->fw_patch == b->fw_patch &&
         a->sensors == b->sensors && a->mpu_whoami == b->mpu_whoami && a->mag_id == b->mag_id &&
         a->accel_fs == b->accel_fs && a->gyro_fs == b->gyro_fs && a->dlpf == b->dlpf &&
         a->mag_gain == b->mag_gain && a->mag_rate == b->mag_rate &&
         a->imu_period_us == b->imu_period_us && !memcmp(&a->rates, &b->rates, sizeof a->rates) &&
         a->tx_dropped == b->tx_dropped && a->twi_errors == b->twi_errors &&
         a->twi_recoveries == b->twi_recoveries && a->imu_held == b->imu_held &&
         a->mag_overflows == b->mag_overflows && a->range_timeouts == b->range_timeouts &&
         a->rx_frames == b->rx_frames && a->rx_bad == b->rx_bad &&
         a->reset_cause == b->reset_cause && a->mpu_temp_cC == b->mpu_temp_cC;
}

/* a and b are the same stream's i-th frames (seq numbers may differ) */
static int same_msg(const rs_msg *a, const rs_msg *b) {
  switch (a->type) {
  case RS_MSG_IMU: {
    const rs_imu *x = &a->u.imu, *y = &b->u.imu;
    if (!same_clock(RS_MSG_IMU, x->t_us, y->t_us, 0) || x->period_us != y->period_us ||
        x->n != y->n || x->accel_fs != y->accel_fs || x->gyro_fs != y->gyro_fs ||
        x->dlpf != y->dlpf || x->held != y->held || x->count != y->count)
      return 0;
    for (unsigned i = 0; i < x->count; i++)
      for (int k = 0; k < 3; k++)
        if (x->block[i].acc[k] != y->block[i].acc[k] ||
            x->block[i].gyr_sum[k] != y->block[i].gyr_sum[k])
          return 0;
    return 1;
  }
  case RS_MSG_MAG: {
    const rs_mag *x = &a->u.mag, *y = &b->u.mag;
    if (!same_clock(RS_MSG_MAG, x->t_us, y->t_us, 0) || x->period_ms != y->period_ms ||
        x->gain != y->gain || x->rate != y->rate || x->overflow != y->overflow ||
        x->chip != y->chip || x->count != y->count)
      return 0;
    for (unsigned i = 0; i < x->count; i++)
      for (int k = 0; k < 3; k++)
        if (x->xyz[i][k] != y->xyz[i][k])
          return 0;
    return 1;
  }
  case RS_MSG_RANGE: {
    const rs_range *x = &a->u.range, *y = &b->u.range;
    if (!same_clock(RS_MSG_RANGE, x->t_us, y->t_us, 0) || x->period_ms != y->period_ms ||
        x->temp_cC != y->temp_cC || x->flags != y->flags || x->count != y->count)
      return 0;
    for (unsigned i = 0; i < x->count; i++)
      if (abs(x->echo_us[i] - y->echo_us[i]) > 1)
        return 0;
    return 1;
  }
  case RS_MSG_STATUS: return same_status(&a->u.status, &b->u.status);
  case RS_MSG_TEXT:
    return a->u.text.level == b->u.text.level && a->u.text.len == b->u.text.len &&
           !memcmp(a->u.text.text, b->u.text.text, a->u.text.len);
  default: return 1;
  }
}

/* frames of a capture by the protocol version their descriptor states
 * (index 0: none readable) */
static int count_versions(const char *path, size_t by_version[4]) {
  size_t len;
  uint8_t *b = (uint8_t *)data_slurp(path, &len);
  if (!b)
    return -1;
  for (size_t at = 0, start = 0; at < len; at++) {
    if (b[at])
      continue;
    if (at > start)
      by_version[rs_frame_version(b + start, at - start) & 3u]++;
    start = at + 1;
  }
  free(b);
  return 0;
}

int main(int argc, char **argv) {
  int b_version = 0;
  if (argc == 5 && !strcmp(argv[3], "--b-version") &&
      (!strcmp(argv[4], "1") || !strcmp(argv[4], "2")))
    b_version = atoi(argv[4]);
  else if (argc != 3) {
    fprintf(stderr, "usage: fw-same-frames A.bin B.bin [--b-version 1|2]\n");
    return 2;
  }
  sim_frames a, b;
  if (frames_load(argv[1], &a) || frames_load(argv[2], &b)) {
    fprintf(stderr, "fw-same-frames: cannot read %s or %s\n", argv[1], argv[2]);
    return 1;
  }
  /* stream by stream: the i-th frame of each type against the other's */
  size_t count_a[RS_MSG_TYPE_COUNT] = {0}, count_b[RS_MSG_TYPE_COUNT] = {0};
  size_t compared = 0, diff = 0, seq_order = 0;
  for (size_t i = 0; i < a.n; i++)
    count_a[a.m[i].type & RS_TYPE_MASK]++;
  for (size_t i = 0; i < b.n; i++)
    count_b[b.m[i].type & RS_TYPE_MASK]++;
  int ok = a.n >= 100;
  for (int t = 1; t < RS_MSG_TYPE_COUNT; t++) {
    size_t n = count_a[t] < count_b[t] ? count_a[t] : count_b[t];
    for (size_t i = 0; i < n; i++) {
      const rs_msg *x = frames_nth(&a, t, i), *y = frames_nth(&b, t, i);
      compared++;
      if (!same_msg(x, y) && diff++ < 5)
        fprintf(stderr, "fw-same-frames: frame %zu of type %d differs (seq %u / %u)\n", i, t,
                x->seq, y->seq);
    }
    /* the runs stop at the same simulated time: at most the frame in
     * flight at the end may be missing from one of them */
    if ((count_a[t] > count_b[t] ? count_a[t] - count_b[t] : count_b[t] - count_a[t]) > 1) {
      fprintf(stderr, "fw-same-frames: %zu and %zu frames of type %d\n", count_a[t], count_b[t], t);
      ok = 0;
    }
  }
  /* one sequence for all frames, no gaps, in both */
  for (size_t i = 1; i < a.n; i++)
    seq_order += a.m[i].seq != (uint16_t)(a.m[i - 1].seq + 1);
  for (size_t i = 1; i < b.n; i++)
    seq_order += b.m[i].seq != (uint16_t)(b.m[i - 1].seq + 1);
  printf("fw-same-frames: %zu and %zu frames (IMU %zu, MAG %zu, RANGE %zu, STATUS %zu, TEXT %zu "
         "in the first); %zu compared stream by stream: %zu differ; %zu sequence gaps\n",
         a.n, b.n, count_a[RS_MSG_IMU], count_a[RS_MSG_MAG], count_a[RS_MSG_RANGE],
         count_a[RS_MSG_STATUS], count_a[RS_MSG_TEXT], compared, diff, seq_order);
  printf("fw-same-frames: clock offsets B - A: IMU %lld us, MAG %lld us, RANGE %lld us, "
         "STATUS %lld ms\n",
         (long long)offset[RS_MSG_IMU], (long long)offset[RS_MSG_MAG],
         (long long)offset[RS_MSG_RANGE], (long long)offset[RS_MSG_STATUS]);
  size_t va[4] = {0}, vb[4] = {0};
  if (count_versions(argv[1], va) || count_versions(argv[2], vb)) {
    fprintf(stderr, "fw-same-frames: cannot read %s or %s\n", argv[1], argv[2]);
    return 1;
  }
  printf("fw-same-frames: protocol versions: A %zu v1, %zu v2; B %zu v1, %zu v2\n", va[1], va[2],
         vb[1], vb[2]);
  if (b_version && (vb[b_version] != b.n || vb[0] || vb[3] || vb[3 - b_version])) {
    fprintf(stderr, "fw-same-frames: B does not send every frame in version %d\n", b_version);
    ok = 0;
  }
  ok = ok && diff == 0 && seq_order == 0 && count_a[RS_MSG_IMU] && count_a[RS_MSG_MAG] &&
       count_a[RS_MSG_RANGE] && count_a[RS_MSG_STATUS] && count_a[RS_MSG_TEXT];
  if (!ok)
    fprintf(stderr, "fw-same-frames: the two builds do not stream the same frames\n");
  frames_free(&a);
  frames_free(&b);
  return ok ? 0 : 1;
}
