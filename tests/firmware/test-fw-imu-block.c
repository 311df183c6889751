/* SPDX-License-Identifier: GPL-3.0-or-later */
/* IMU block accumulation: averages, delta-angle sums, held samples, frame
 * timing and rate changes at block boundaries. */
#include <string.h>

#include "fw-test.h"
#include "imu_block.h"

static void sample(int16_t raw[IMU_RAW_COUNT], int i) {
  raw[IMU_AX] = (int16_t)(100 + i);
  raw[IMU_AY] = (int16_t)(-100 - 3 * i);
  raw[IMU_AZ] = 8192;
  raw[IMU_TEMP] = -1600;
  raw[IMU_GX] = (int16_t)(10 * i);
  raw[IMU_GY] = -32768;
  raw[IMU_GZ] = 32767;
}

static void test_rounding(void) {
  CHECK_EQ(imu_block_round_div(10, 4), 3);   /* 2.5 -> 3 */
  CHECK_EQ(imu_block_round_div(-10, 4), -3); /* -2.5 -> -3 */
  CHECK_EQ(imu_block_round_div(9, 4), 2);    /* 2.25 -> 2 */
  CHECK_EQ(imu_block_round_div(-9, 4), -2);
  CHECK_EQ(imu_block_round_div(-32768L * 255, 255), -32768);
  CHECK_EQ(imu_block_round_div(32767L * 255, 255), 32767);
}

static void test_blocks_and_frames(void) {
  imu_block b;
  int16_t raw[IMU_RAW_COUNT];
  const uint8_t n = 10, k = 4;
  imu_block_init(&b, 1000000u, 5000, n, k, 1, 1, 3);
  int frames = 0, i = 0;
  uint32_t expect_t = 1000000u;
  while (frames < 3) {
    sample(raw, i % n);
    i++;
    if (!imu_block_add(&b, raw))
      continue;
    const rs_imu *m = &b.msg.u.imu;
    CHECK_EQ(m->count, k);
    CHECK_EQ(m->n, n);
    CHECK_EQ(m->held, 0);
    CHECK_EQ(m->t_us, expect_t); /* frames are contiguous */
    for (int blk = 0; blk < k; blk++) {
      /* mean of 100..109 = 104.5 -> 105; of -100..-127 step 3: -113.5 -> -114 */
      CHECK_EQ(m->block[blk].acc[0], 105);
      CHECK_EQ(m->block[blk].acc[1], -114);
      CHECK_EQ(m->block[blk].acc[2], 8192);
      CHECK_EQ(m->block[blk].gyr_sum[0], 450); /* 10 * (0 + ... + 9) */
      CHECK_EQ(m->block[blk].gyr_sum[1], -327680);
      CHECK_EQ(m->block[blk].gyr_sum[2], 327670);
    }
    rs_msg copy = b.msg;
    copy.seq = 7;
    uint8_t wire[RS_FRAME_MAX];
    CHECK(rs_encode(&copy, wire, sizeof wire) ==
          RS_FRAME_SIZE(RS_IMU_HEAD_LEN + k * RS_IMU_BLOCK_LEN));
    imu_block_next_frame(&b);
    expect_t += (uint32_t)n * k * 5000u;
    frames++;
  }
  CHECK_EQ(b.msg.u.imu.t_us, expect_t);
}

static void test_held(void) {
  imu_block b;
  int16_t raw[IMU_RAW_COUNT];
  imu_block_init(&b, 0, 5000, 4, 1, 0, 0, 0);
  /* a failure before any good sample repeats zeros */
  CHECK_EQ(imu_block_add(&b, NULL), 0);
  sample(raw, 0);
  raw[IMU_GZ] = 1000;
  CHECK_EQ(imu_block_add(&b, raw), 0);
  CHECK_EQ(imu_block_add(&b, NULL), 0); /* repeats the last good sample */
  CHECK_EQ(imu_block_add(&b, raw), 1);
  CHECK_EQ(b.msg.u.imu.held, 1);
  CHECK_EQ(b.msg.u.imu.block[0].gyr_sum[2], 3000);
  CHECK_EQ(b.msg.u.imu.block[0].acc[2], 6144); /* (0 + 3 * 8192) / 4 */
  imu_block_next_frame(&b);
  CHECK_EQ(b.msg.u.imu.held, 0); /* a new frame starts clean */
  CHECK_EQ(b.msg.u.imu.t_us, 20000);
}

static void test_rate_change(void) {
  imu_block b;
  int16_t raw[IMU_RAW_COUNT];
  sample(raw, 0);
  imu_block_init(&b, 0, 5000, 5, 4, 0, 0, 0);
  CHECK(imu_block_at_boundary(&b));
  for (int i = 0; i < 7; i++)
    imu_block_add(&b, raw);
  CHECK(!imu_block_at_boundary(&b));
  for (int i = 0; i < 3; i++)
    imu_block_add(&b, raw);
  CHECK(imu_block_at_boundary(&b));
  CHECK_EQ(imu_block_count(&b), 2);
  /* flush the partial frame, then the new rates from the next sample */
  imu_block_next_frame(&b);
  imu_block_set_rates(&b, 2, 1);
  CHECK_EQ(b.msg.u.imu.t_us, 50000);
  CHECK_EQ(imu_block_add(&b, raw), 0);
  CHECK_EQ(imu_block_add(&b, raw), 1);
  CHECK_EQ(b.msg.u.imu.n, 2);
  CHECK_EQ(b.msg.u.imu.t_us, 50000);
}

/* the largest block: 255 samples at full scale still fit 24 bits */
static void test_extremes(void) {
  imu_block b;
  int16_t raw[IMU_RAW_COUNT];
  sample(raw, 0);
  imu_block_init(&b, 0, 5000, 255, RS_IMU_BLOCKS_MAX, 3, 3, 0);
  int done = 0;
  for (int i = 0; i < 255 * (int)RS_IMU_BLOCKS_MAX; i++)
    done = imu_block_add(&b, raw);
  CHECK_EQ(done, 1);
  CHECK_EQ(b.msg.u.imu.block[7].gyr_sum[1], -32768L * 255);
  rs_msg copy = b.msg;
  uint8_t wire[RS_FRAME_MAX];
  CHECK(rs_encode(&copy, wire, sizeof wire) > 0);
}

int main(void) {
  test_rounding();
  test_blocks_and_frames();
  test_held();
  test_rate_change();
  test_extremes();
  return fw_test_done("fw-imu-block");
}
