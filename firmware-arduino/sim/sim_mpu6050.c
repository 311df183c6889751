/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "sim_mpu6050.h"

#include <math.h>
#include <string.h>

/* DLPF_CFG 0..7 bandwidths (Hz): accelerometer, gyroscope (datasheet
 * register map, CONFIG); 7 is reserved and behaves like 0 here */
static const double accel_bw[8] = {260, 184, 94, 44, 21, 10, 5, 260};
static const double gyro_bw[8] = {256, 188, 98, 42, 20, 10, 5, 256};
static const double gyro_lsb_dps[4] = {131.0, 65.5, 32.8, 16.4};

void sim_mpu6050_cfg_default(sim_mpu6050_cfg *c) {
  memset(c, 0, sizeof *c);
  c->whoami = 0x68;
  /* inside the datasheet's typical zero-rate (+-20 deg/s) and zero-g
   * (+-50 mg X/Y, +-80 mg Z) offsets */
  rs_v3_set(c->gyro_bias, 1.3 * RS_DEG, -0.8 * RS_DEG, 0.45 * RS_DEG);
  rs_v3_set(c->accel_bias, 0.025 * SIM_G, -0.018 * SIM_G, 0.035 * SIM_G);
  c->gyro_nd = 0.005 * RS_DEG;
  c->accel_nd = 400e-6 * SIM_G;
  c->die_temp_offset_c = 0;
}

static int dlpf(const sim_mpu6050 *m) { return m->reg[SIM_MPU_REG_CONFIG] & 7; }

double sim_mpu6050_internal_hz(const sim_mpu6050 *m) {
  int d = dlpf(m);
  return (d == 0 || d == 7) ? 8000.0 : 1000.0;
}

double sim_mpu6050_output_hz(const sim_mpu6050 *m) {
  return sim_mpu6050_internal_hz(m) / (1 + m->reg[SIM_MPU_REG_SMPLRT_DIV]);
}

double sim_mpu6050_accel_lsb_per_ms2(const sim_mpu6050 *m) {
  int fs = (m->reg[SIM_MPU_REG_ACCEL_CONFIG] >> 3) & 3;
  return (16384 >> fs) / SIM_G;
}

double sim_mpu6050_gyro_lsb_per_rads(const sim_mpu6050 *m) {
  int fs = (m->reg[SIM_MPU_REG_GYRO_CONFIG] >> 3) & 3;
  return gyro_lsb_dps[fs] / RS_DEG;
}

int sim_mpu6050_bypass(const sim_mpu6050 *m) {
  return (m->reg[SIM_MPU_REG_INT_PIN_CFG] & 0x02) && !(m->reg[SIM_MPU_REG_USER_CTRL] & 0x20);
}

static int asleep(const sim_mpu6050 *m) { return (m->reg[SIM_MPU_REG_PWR_MGMT_1] & 0x40) != 0; }

void sim_mpu6050_reset(sim_mpu6050 *m) {
  memset(m->reg, 0, sizeof m->reg);
  m->reg[SIM_MPU_REG_PWR_MGMT_1] = 0x40;
  m->reg[SIM_MPU_REG_WHO_AM_I] = m->cfg.whoami;
  memset(m->latch, 0, sizeof m->latch);
  m->filt_init = 0;
  m->tick = 0;
  m->pending_latch = 0;
}

static int16_t sat16(double v) {
  double r = floor(v + 0.5);
  if (r > 32767)
    return 32767;
  if (r < -32768)
    return -32768;
  return (int16_t)r;
}

static void put16(uint8_t *p, int16_t v) {
  p[0] = (uint8_t)((uint16_t)v >> 8);
  p[1] = (uint8_t)((uint16_t)v & 0xFF);
}

/* one internal sample at time t */
static void sample(sim_mpu6050 *m, double t) {
  sim_truth tr;
  sim_world_truth(m->world, t, &tr);
  double a[3], g[3];
  sim_body_to_chip(tr.f_body, a);
  sim_body_to_chip(tr.rate, g);
  double fs = sim_mpu6050_internal_hz(m);
  /* white noise whose density is the datasheet's over the Nyquist band */
  double sa, sg = m->cfg.gyro_nd * sqrt(fs / 2);
  int d = dlpf(m);
  double ka;
  double kg = 1 - exp(-2 * RS_PI * gyro_bw[d] / fs);
  /* the accelerometer converts at 1 kHz even when the gyro runs at 8 */
  int accel_now = fs <= 1000 || m->tick % 8 == 0 || !m->filt_init;
  double fa_s = fs <= 1000 ? fs : 1000;
  sa = m->cfg.accel_nd * sqrt(fa_s / 2);
  ka = 1 - exp(-2 * RS_PI * accel_bw[d] / fa_s);
  for (int i = 0; i < 3; i++) {
    double xg = g[i] + m->cfg.gyro_bias[i] + sg * sim_rng_gauss(&m->rng);
    if (!m->filt_init)
      m->fg[i] = xg;
    else
      m->fg[i] += kg * (xg - m->fg[i]);
    if (!accel_now)
      continue;
    double xa = a[i] + m->cfg.accel_bias[i] + sa * sim_rng_gauss(&m->rng);
    if (!m->filt_init)
      m->fa[i] = xa;
    else
      m->fa[i] += ka * (xa - m->fa[i]);
  }
  m->filt_init = 1;
  if (m->tick++ % (uint64_t)(1 + m->reg[SIM_MPU_REG_SMPLRT_DIV]) != 0)
    return;
  uint8_t out[14];
  double la = sim_mpu6050_accel_lsb_per_ms2(m), lg = sim_mpu6050_gyro_lsb_per_rads(m);
  for (int i = 0; i < 3; i++) {
    put16(out + 2 * i, sat16(m->fa[i] * la));
    put16(out + 8 + 2 * i, sat16(m->fg[i] * lg));
  }
  double temp = m->world->air_temp_c + m->cfg.die_temp_offset_c;
  put16(out + 6, sat16((temp - 36.53) * 340.0));
  m->samples_latched++;
  m->reg[SIM_MPU_REG_INT_STATUS] |= 0x01; /* DATA_RDY_INT */
  if (m->reading) {
    memcpy(m->pend, out, sizeof out);
    m->pending_latch = 1;
  } else {
    memcpy(m->latch, out, sizeof out);
  }
}

void sim_mpu6050_advance(sim_mpu6050 *m, double t) {
  double dt = 1.0 / sim_mpu6050_internal_hz(m);
  if (asleep(m)) {
    m->t_last = t; /* a sleeping chip converts nothing */
    return;
  }
  /* catch up sample by sample: the noise sequence does not depend on
   * when the firmware reads */
  while (m->t_last + dt <= t) {
    m->t_last += dt;
    sample(m, m->t_last);
  }
}

static void reg_write(sim_mpu6050 *m, double t, uint8_t r, uint8_t v) {
  switch (r) {
  case SIM_MPU_REG_WHO_AM_I:
  case SIM_MPU_REG_INT_STATUS: return; /* read-only */
  case SIM_MPU_REG_PWR_MGMT_1:
    if (v & 0x80) { /* DEVICE_RESET: back to power-on, bit clears itself */
      sim_mpu6050_reset(m);
      m->t_last = t;
      return;
    }
    if (asleep(m) && !(v & 0x40)) { /* waking: the filters start afresh */
      m->t_last = t;
      m->filt_init = 0;
      m->tick = 0;
    }
    m->reg[r] = v;
    return;
  case SIM_MPU_REG_SIGNAL_PATH_RESET:
    if (v & 0x07)
      m->filt_init = 0;
    return;
  case SIM_MPU_REG_USER_CTRL:
    m->reg[r] = v & 0x77; /* reset bits 0..2 clear themselves */
    if (v & 0x01)
      m->filt_init = 0;
    return;
  default:
    if (r >= SIM_MPU_REG_ACCEL_XOUT_H && r < SIM_MPU_REG_ACCEL_XOUT_H + 14)
      return;
    m->reg[r] = v;
  }
}

static uint8_t reg_read(sim_mpu6050 *m, uint8_t r) {
  if (r >= SIM_MPU_REG_ACCEL_XOUT_H && r < SIM_MPU_REG_ACCEL_XOUT_H + 14)
    return m->latch[r - SIM_MPU_REG_ACCEL_XOUT_H];
  uint8_t v = m->reg[r];
  if (r == SIM_MPU_REG_INT_STATUS)
    m->reg[r] = 0; /* cleared by reading */
  return v;
}

static void end_read(sim_mpu6050 *m) {
  if (m->reading && m->pending_latch)
    memcpy(m->latch, m->pend, sizeof m->latch);
  m->reading = 0;
  m->pending_latch = 0;
}

static void dev_start(void *ctx, double t, int read) {
  sim_mpu6050 *m = ctx;
  sim_mpu6050_advance(m, t);
  end_read(m); /* a repeated start ends the previous read */
  m->have_ptr = 0;
  m->reading = read;
}

static int dev_write(void *ctx, double t, uint8_t b) {
  sim_mpu6050 *m = ctx;
  sim_mpu6050_advance(m, t);
  if (!m->have_ptr) {
    m->ptr = b & 0x7F;
    m->have_ptr = 1;
  } else {
    reg_write(m, t, m->ptr, b);
    m->ptr = (uint8_t)((m->ptr + 1) & 0x7F);
  }
  return 1;
}

static uint8_t dev_read(void *ctx, double t, int ack) {
  sim_mpu6050 *m = ctx;
  (void)ack;
  sim_mpu6050_advance(m, t);
  uint8_t v = reg_read(m, m->ptr);
  m->ptr = (uint8_t)((m->ptr + 1) & 0x7F);
  return v;
}

static void dev_stop(void *ctx, double t) {
  sim_mpu6050 *m = ctx;
  sim_mpu6050_advance(m, t);
  end_read(m);
}

void sim_mpu6050_init(sim_mpu6050 *m, const sim_mpu6050_cfg *cfg, const sim_world_cfg *world,
                      uint64_t seed) {
  memset(m, 0, sizeof *m);
  m->cfg = *cfg;
  m->world = world;
  sim_rng_seed(&m->rng, seed, 1);
  sim_mpu6050_reset(m);
  m->dev.name = "MPU6050";
  m->dev.addr = SIM_MPU_ADDR;
  m->dev.ctx = m;
  m->dev.start = dev_start;
  m->dev.write = dev_write;
  m->dev.read = dev_read;
  m->dev.stop = dev_stop;
}
