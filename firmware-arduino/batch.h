/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * MAG and RANGE samples batched into frames. A frame states the time of its
 * first sample and one interval, so its samples must be evenly spaced: a
 * missed sample (a failed read) ends the frame early instead. Pure logic.
 */
#ifndef BATCH_H
#define BATCH_H

#include <stdint.h>

#include "fw_proto.h"

typedef struct {
  rs_mag m;
  uint8_t k; /* samples per frame */
} mag_batch;

typedef struct {
  rs_range r;
  uint8_t k;
} range_batch;

void mag_batch_init(mag_batch *b, uint8_t period_ms, uint8_t k, uint8_t chip, uint8_t gain,
                    uint8_t rate);
/* Add a sample (chip axes X, Y, Z) taken at t_us; the caller sets
 * b->m.overflow when the part flagged one (mag_parse). Returns 1 when the
 * frame is full: send it, then mag_batch_clear. */
uint8_t mag_batch_add(mag_batch *b, uint32_t t_us, const int16_t xyz[3]);
void mag_batch_clear(mag_batch *b);

void range_batch_init(range_batch *b, uint8_t period_ms, uint8_t k);
/* Add an echo (RS_RANGE_NO_ECHO / RS_RANGE_NO_SENSOR or the pulse in us)
 * for the trigger at t_us; temp_cC/measured describe the temperature
 * known now. Returns 1 when the frame is full. */
uint8_t range_batch_add(range_batch *b, uint32_t t_us, uint16_t echo_us, int16_t temp_cC,
                        uint8_t measured);
void range_batch_clear(range_batch *b);

#endif
