/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * QMC5883L register model (I2C 0x0D), the clone found on many GY-271
 * boards: data X, Y, Z little endian at 0x00..0x05, status 0x06 (DRDY,
 * OVL, DOR; cleared by reading the data), temperature 0x07..0x08, CTRL1
 * 0x09 (mode, rate 10/50/100/200 Hz, range 2/8 G, oversampling), CTRL2
 * 0x0A (bit 7 soft reset, bit 6 pointer roll-over), SET/RESET period
 * 0x0B, chip id 0x0D = 0xFF.
 */
#ifndef SIM_QMC5883L_H
#define SIM_QMC5883L_H

#include <stdint.h>

#include "sim_hmc5883l.h" /* sim_mag_cfg */

#define SIM_QMC_ADDR 0x0D

typedef struct {
  sim_mag_cfg cfg;
  const sim_world_cfg *world;
  sim_rng rng;
  sim_i2c_dev dev;
  uint8_t reg[16];
  uint8_t ptr;
  int have_ptr;
  double t_next;
  int data_unread; /* a latched sample nobody read yet (for DOR) */
  uint32_t measurements;
} sim_qmc5883l;

void sim_qmc5883l_init(sim_qmc5883l *q, const sim_mag_cfg *cfg, const sim_world_cfg *world,
                       uint64_t seed);
void sim_qmc5883l_advance(sim_qmc5883l *q, double t);

#endif
