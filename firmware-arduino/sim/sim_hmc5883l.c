/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "sim_hmc5883l.h"

#include <math.h>
#include <string.h>

static const double lsb_per_ga[8] = {1370, 1090, 820, 660, 440, 390, 330, 230};
static const double rate_hz[8] = {0.75, 1.5, 3, 7.5, 15, 30, 75, 15 /* 7: reserved */};
static const double selftest_ga[3] = {1.16, 1.16, 1.08}; /* X, Y, Z */

void sim_mag_cfg_default(sim_mag_cfg *c) {
  c->noise_ut = 0.2; /* 2 mG, the datasheet's noise floor */
}

double sim_hmc5883l_lsb_per_ga(int gain) { return lsb_per_ga[gain & 7]; }
double sim_hmc5883l_rate_hz(int code) { return rate_hz[code & 7]; }

static void power_on(sim_hmc5883l *h) {
  h->cra = 0x10;
  h->crb = 0x20;
  h->mr = 0x01;
  memset(h->out, 0, sizeof h->out);
  h->read_mask = 0;
  h->lock_mr = 0;
  h->rdy = 0;
  h->gain = 1;
  h->gain_pending = -1;
  h->gain_skip = 0;
  h->mode = 2; /* idle until the mode register is written */
  h->ptr = 0;
  h->have_ptr = 0;
}

static int locked(const sim_hmc5883l *h) {
  return h->lock_mr || (h->read_mask != 0 && h->read_mask != 0x3F);
}

static int16_t count(double ga, int gain) {
  double c = floor(ga * lsb_per_ga[gain] + 0.5);
  if (c < -2048 || c > 2047)
    return -4096;
  return (int16_t)c;
}

static void measure(sim_hmc5883l *h, double t) {
  h->measurements++;
  int gain = h->gain;
  if (h->gain_pending >= 0) {
    if (h->gain_skip > 0) {
      h->gain_skip--;
    } else {
      gain = h->gain = h->gain_pending;
      h->gain_pending = -1;
    }
  }
  sim_truth tr;
  sim_world_truth(h->world, t, &tr);
  double chip[3];
  sim_body_to_chip(tr.mag_meas, chip);
  int avg = 1 << ((h->cra >> 5) & 3);
  double sigma = h->cfg.noise_ut / sqrt(avg);
  int bias = h->cra & 3;
  int16_t v[3];
  for (int i = 0; i < 3; i++) {
    double ga = (chip[i] + sigma * sim_rng_gauss(&h->rng)) / 100.0; /* µT -> Ga */
    /* bias modes: the chip measures the field without, then with the
     * offset strap current and outputs the difference: the strap's field */
    if (bias == 1)
      ga = selftest_ga[i] + sigma * sim_rng_gauss(&h->rng) / 100.0;
    else if (bias == 2)
      ga = -selftest_ga[i] + sigma * sim_rng_gauss(&h->rng) / 100.0;
    v[i] = count(ga, gain);
    if (v[i] == -4096)
      h->overflows++;
  }
  if (locked(h))
    return;                       /* the registers keep the old measurement */
  const int order[3] = {0, 2, 1}; /* registers hold X, Z, Y */
  for (int k = 0; k < 3; k++) {
    uint16_t u = (uint16_t)v[order[k]];
    h->out[2 * k] = (uint8_t)(u >> 8);
    h->out[2 * k + 1] = (uint8_t)(u & 0xFF);
  }
  h->read_mask = 0;
  h->rdy = 1;
  h->latched++;
}

void sim_hmc5883l_advance(sim_hmc5883l *h, double t) {
  while (h->mode != 2 && h->t_next <= t) {
    double tm = h->t_next;
    measure(h, tm);
    if (h->mode == 1)
      h->mode = 2; /* single: back to idle */
    else
      h->t_next = tm + 1.0 / rate_hz[(h->cra >> 2) & 7];
  }
}

static void set_mode(sim_hmc5883l *h, double t, uint8_t v) {
  h->mr = v;
  h->lock_mr = 0;
  h->read_mask = 0;
  switch (v & 3) {
  case 0: /* continuous: first result after one measurement time */
    h->mode = 0;
    h->t_next = t + SIM_HMC_MEAS_S;
    break;
  case 1:
    h->mode = 1;
    h->t_next = t + SIM_HMC_MEAS_S;
    break;
  default: h->mode = 2;
  }
}

static void reg_write(sim_hmc5883l *h, double t, uint8_t r, uint8_t v) {
  switch (r) {
  case 0:
    h->cra = v & 0x7F;
    h->lock_mr = 0;
    h->read_mask = 0;
    break;
  case 1:
    h->crb = v & 0xE0;
    if (((v >> 5) & 7) != h->gain || h->gain_pending >= 0) {
      h->gain_pending = (v >> 5) & 7;
      h->gain_skip = 1;
    }
    break;
  case 2: set_mode(h, t, v & 0x83); break;
  default: break; /* data, status and identification are read-only */
  }
}

static uint8_t reg_read(sim_hmc5883l *h, uint8_t r) {
  switch (r) {
  case 0: return h->cra;
  case 1: return h->crb;
  case 2: h->lock_mr = 1; return h->mr;
  case 3:
  case 4:
  case 5:
  case 6:
  case 7:
  case 8: {
    uint8_t v = h->out[r - 3];
    h->read_mask |= (uint8_t)(1u << (r - 3));
    if (h->read_mask == 0x3F) {
      h->rdy = 0;
      h->lock_mr = 0;
    }
    return v;
  }
  case 9: return (uint8_t)((locked(h) ? 2 : 0) | (h->rdy ? 1 : 0));
  case 10: return 'H';
  case 11: return '4';
  case 12: return '3';
  default: return 0;
  }
}

static uint8_t next_ptr(uint8_t p) {
  if (p == 8)
    return 3;
  if (p >= 12)
    return 0;
  return (uint8_t)(p + 1);
}

static void dev_start(void *ctx, double t, int read) {
  sim_hmc5883l *h = ctx;
  sim_hmc5883l_advance(h, t);
  (void)read;
  h->have_ptr = 0;
}

static int dev_write(void *ctx, double t, uint8_t b) {
  sim_hmc5883l *h = ctx;
  sim_hmc5883l_advance(h, t);
  if (!h->have_ptr) {
    h->ptr = b;
    h->have_ptr = 1;
  } else {
    reg_write(h, t, h->ptr, b);
    h->ptr = next_ptr(h->ptr);
  }
  return 1;
}

static uint8_t dev_read(void *ctx, double t, int ack) {
  sim_hmc5883l *h = ctx;
  (void)ack;
  sim_hmc5883l_advance(h, t);
  uint8_t v = reg_read(h, h->ptr);
  h->ptr = next_ptr(h->ptr);
  return v;
}

void sim_hmc5883l_init(sim_hmc5883l *h, const sim_mag_cfg *cfg, const sim_world_cfg *world,
                       uint64_t seed) {
  memset(h, 0, sizeof *h);
  h->cfg = *cfg;
  h->world = world;
  sim_rng_seed(&h->rng, seed, 2);
  power_on(h);
  h->dev.name = "HMC5883L";
  h->dev.addr = SIM_HMC_ADDR;
  h->dev.ctx = h;
  h->dev.start = dev_start;
  h->dev.write = dev_write;
  h->dev.read = dev_read;
}
