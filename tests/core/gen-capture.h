/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Test helper: a raw byte capture of the rig's link at its default rates,
 * generated with proto's rs_encode (no GLib). */
#pragma once

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

typedef struct {
  double seconds;      /* rig time covered */
  unsigned drop_every; /* leave out every k-th frame (0: none) */
  uint32_t t0_us;      /* rig clock at the start */
  uint32_t seed;
} gen_capture_opts;

typedef struct {
  uint64_t frames;  /* frames generated (seq used) */
  uint64_t written; /* frames in the capture */
  uint64_t dropped;
  uint64_t imu_blocks, mag_samples, range_samples, status_frames;
  uint64_t bytes;
} gen_capture_stats;

/* Write the capture to f; returns 0, or -1 on a write error. */
int gen_capture_write(FILE *f, const gen_capture_opts *o, gen_capture_stats *st);
