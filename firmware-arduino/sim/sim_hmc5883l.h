/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * HMC5883L register model (I2C 0x1E), after the Honeywell datasheet:
 * CRA (averaging, output rate, bias mode), CRB (gain; a new gain applies
 * from the second measurement after the change), mode (continuous,
 * single: one measurement ~6 ms later then idle, idle). Data X, Z, Y big
 * endian, -4096 on an axis that overflows -2048..2047. Status RDY is set
 * when a measurement is latched and cleared once all six data bytes have
 * been read; LOCK is set while some but not all of them have been read
 * (or after the mode register was read) and then no new measurement is
 * latched until all six are read or CRA/mode are written. The register
 * pointer steps 3..8 then back to 3, and 12 back to 0. In positive or
 * negative bias mode the chip subtracts a plain measurement from one with
 * the offset straps on, so the output is the self-test field alone
 * (+-1.16 Ga X/Y, +-1.08 Ga Z: 452/421 counts at gain 5).
 */
#ifndef SIM_HMC5883L_H
#define SIM_HMC5883L_H

#include <stdint.h>

#include "sim_i2c.h"
#include "sim_rng.h"
#include "sim_world.h"

#define SIM_HMC_ADDR 0x1E
#define SIM_HMC_MEAS_S 0.006 /* single measurement time */

typedef struct {
  double noise_ut; /* rms per axis per measurement without averaging */
} sim_mag_cfg;

typedef struct {
  sim_mag_cfg cfg;
  const sim_world_cfg *world;
  sim_rng rng;
  sim_i2c_dev dev;
  uint8_t cra, crb, mr;
  uint8_t out[6];    /* registers 3..8 */
  uint8_t read_mask; /* data bytes read since the last latch */
  int lock_mr;       /* mode register read: locked */
  int rdy;
  int gain;         /* gain in use by measurements */
  int gain_pending; /* CRB written: -1 none */
  int gain_skip;    /* measurements still at the old gain */
  int mode;         /* 0 continuous, 1 single pending, 2 idle */
  double t_next;    /* next measurement completes */
  uint8_t ptr;
  int have_ptr;
  uint32_t measurements, latched, overflows;
} sim_hmc5883l;

void sim_mag_cfg_default(sim_mag_cfg *c);
void sim_hmc5883l_init(sim_hmc5883l *h, const sim_mag_cfg *cfg, const sim_world_cfg *world,
                       uint64_t seed);
void sim_hmc5883l_advance(sim_hmc5883l *h, double t);
/* LSB per gauss of gain code 0..7 */
double sim_hmc5883l_lsb_per_ga(int gain);
/* output rate of CRA rate code 0..6, Hz */
double sim_hmc5883l_rate_hz(int code);

#endif
