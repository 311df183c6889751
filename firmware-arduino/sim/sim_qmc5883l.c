/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "sim_qmc5883l.h"

#include <math.h>
#include <string.h>

#define R_STATUS 0x06
#define R_CTRL1 0x09
#define R_CTRL2 0x0A
#define R_SETRESET 0x0B
#define R_ID 0x0D

static const double odr_hz[4] = {10, 50, 100, 200};

static void soft_reset(sim_qmc5883l *q) {
  memset(q->reg, 0, sizeof q->reg);
  q->reg[R_ID] = 0xFF;
  q->data_unread = 0;
}

static int continuous(const sim_qmc5883l *q) { return (q->reg[R_CTRL1] & 3) == 1; }

static void measure(sim_qmc5883l *q, double t) {
  q->measurements++;
  sim_truth tr;
  sim_world_truth(q->world, t, &tr);
  double chip[3];
  sim_body_to_chip(tr.mag_meas, chip);
  double lsb = (q->reg[R_CTRL1] & 0x10) ? 3000.0 : 12000.0; /* per gauss */
  int ovl = 0;
  for (int i = 0; i < 3; i++) {
    double c = floor((chip[i] + q->cfg.noise_ut * sim_rng_gauss(&q->rng)) / 100.0 * lsb + 0.5);
    if (c > 32767 || c < -32768) {
      ovl = 1;
      c = c > 0 ? 32767 : -32768;
    }
    uint16_t u = (uint16_t)(int16_t)c;
    q->reg[2 * i] = (uint8_t)(u & 0xFF);
    q->reg[2 * i + 1] = (uint8_t)(u >> 8);
  }
  /* temperature: relative, about 100 LSB/degree, offset unknown */
  int16_t tc = (int16_t)floor(q->world->air_temp_c * 100.0);
  q->reg[7] = (uint8_t)((uint16_t)tc & 0xFF);
  q->reg[8] = (uint8_t)((uint16_t)tc >> 8);
  uint8_t st = 0x01;
  if (ovl)
    st |= 0x02;
  if (q->data_unread)
    st |= 0x04; /* the previous sample was skipped */
  q->reg[R_STATUS] = st;
  q->data_unread = 1;
}

void sim_qmc5883l_advance(sim_qmc5883l *q, double t) {
  while (continuous(q) && q->t_next <= t) {
    measure(q, q->t_next);
    q->t_next += 1.0 / odr_hz[(q->reg[R_CTRL1] >> 2) & 3];
  }
}

static void reg_write(sim_qmc5883l *q, double t, uint8_t r, uint8_t v) {
  if (r == R_CTRL2 && (v & 0x80)) {
    soft_reset(q);
    return;
  }
  if (r == R_CTRL1 || r == R_CTRL2 || r == R_SETRESET || r == 0x0C) {
    int was = continuous(q);
    q->reg[r] = v;
    if (!was && continuous(q))
      q->t_next = t + 1.0 / odr_hz[(v >> 2) & 3];
  }
}

static uint8_t reg_read(sim_qmc5883l *q, uint8_t r) {
  if (r > 0x0F)
    return 0;
  uint8_t v = q->reg[r];
  if (r <= 5) {
    q->reg[R_STATUS] &= (uint8_t)~0x05; /* DRDY and DOR clear on a data read */
    q->data_unread = 0;
  }
  return v;
}

static uint8_t next_ptr(const sim_qmc5883l *q, uint8_t p) {
  if ((q->reg[R_CTRL2] & 0x40) && p == R_STATUS)
    return 0; /* roll-over over the data and status */
  return (uint8_t)(p + 1);
}

static void dev_start(void *ctx, double t, int read) {
  sim_qmc5883l *q = ctx;
  (void)read;
  sim_qmc5883l_advance(q, t);
  q->have_ptr = 0;
}

static int dev_write(void *ctx, double t, uint8_t b) {
  sim_qmc5883l *q = ctx;
  sim_qmc5883l_advance(q, t);
  if (!q->have_ptr) {
    q->ptr = b;
    q->have_ptr = 1;
  } else {
    reg_write(q, t, q->ptr, b);
    q->ptr = next_ptr(q, q->ptr);
  }
  return 1;
}

static uint8_t dev_read(void *ctx, double t, int ack) {
  sim_qmc5883l *q = ctx;
  (void)ack;
  sim_qmc5883l_advance(q, t);
  uint8_t v = reg_read(q, q->ptr);
  q->ptr = next_ptr(q, q->ptr);
  return v;
}

void sim_qmc5883l_init(sim_qmc5883l *q, const sim_mag_cfg *cfg, const sim_world_cfg *world,
                       uint64_t seed) {
  memset(q, 0, sizeof *q);
  q->cfg = *cfg;
  q->world = world;
  sim_rng_seed(&q->rng, seed, 3);
  soft_reset(q);
  q->dev.name = "QMC5883L";
  q->dev.addr = SIM_QMC_ADDR;
  q->dev.ctx = q;
  q->dev.start = dev_start;
  q->dev.write = dev_write;
  q->dev.read = dev_read;
}
