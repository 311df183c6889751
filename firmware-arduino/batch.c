/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "batch.h"

void mag_batch_init(mag_batch *b, uint8_t period_ms, uint8_t k, uint8_t chip, uint8_t gain,
                    uint8_t rate) {
  b->m.period_ms = period_ms;
  b->m.chip = chip;
  b->m.gain = gain;
  b->m.rate = rate;
  b->k = k;
  mag_batch_clear(b);
}

void mag_batch_clear(mag_batch *b) {
  b->m.count = 0;
  b->m.overflow = 0;
}

uint8_t mag_batch_add(mag_batch *b, uint32_t t_us, const int16_t xyz[3]) {
  if (b->m.count == 0)
    b->m.t_us = t_us;
  int16_t *s = b->m.xyz[b->m.count++];
  for (uint8_t a = 0; a < 3; a++)
    s[a] = xyz[a];
  return b->m.count >= b->k || b->m.count >= RS_MAG_SAMPLES_MAX;
}

void range_batch_init(range_batch *b, uint8_t period_ms, uint8_t k) {
  b->r.period_ms = period_ms;
  b->k = k;
  range_batch_clear(b);
}

void range_batch_clear(range_batch *b) {
  b->r.count = 0;
  b->r.flags = 0;
}

uint8_t range_batch_add(range_batch *b, uint32_t t_us, uint16_t echo_us, int16_t temp_cC,
                        uint8_t measured) {
  if (b->r.count == 0)
    b->r.t_us = t_us;
  b->r.echo_us[b->r.count++] = echo_us;
  b->r.temp_cC = temp_cC;
  b->r.flags = measured ? RS_RANGE_FLAG_TEMP_MEASURED : 0u;
  return b->r.count >= b->k || b->r.count >= RS_RANGE_SAMPLES_MAX;
}
