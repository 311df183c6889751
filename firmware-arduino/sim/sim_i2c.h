/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The emulated I2C bus, one level above the wires: START with an address,
 * bytes written and read with their acknowledge bits, STOP. Each part is a
 * sim_i2c_dev; the bus routes a transfer to the part whose address matched
 * and that is reachable now (the HMC5883L of a GY-87 answers only through
 * the MPU6050's bypass). No simavr here: the parts can be tested alone.
 */
#ifndef SIM_I2C_H
#define SIM_I2C_H

#include <stdint.h>

typedef struct {
  const char *name;
  uint8_t addr; /* 7-bit */
  void *ctx;
  /* NULL: always reachable; called with reach_ctx */
  int (*reachable)(void *reach_ctx);
  void *reach_ctx;
  /* addressed and acknowledged; read: SLA+R */
  void (*start)(void *ctx, double t, int read);
  /* a byte from the master; returns 1 to acknowledge */
  int (*write)(void *ctx, double t, uint8_t b);
  /* the next byte to the master; ack: the master will acknowledge it
   * (wants more) */
  uint8_t (*read)(void *ctx, double t, int ack);
  void (*stop)(void *ctx, double t);
} sim_i2c_dev;

#define SIM_I2C_DEVS_MAX 4

typedef struct {
  const sim_i2c_dev *dev[SIM_I2C_DEVS_MAX];
  int ndev;
  const sim_i2c_dev *sel; /* the addressed part, NULL when none */
  int sel_read;
  int silent; /* every part ignores the bus (NACKs everything) */
  /* counters, for the board's summary */
  uint32_t starts, nacks, bytes_w, bytes_r;
} sim_i2c_bus;

void sim_i2c_init(sim_i2c_bus *b);
/* 0 on success, -1 when the table is full */
int sim_i2c_attach(sim_i2c_bus *b, const sim_i2c_dev *d);
/* START (or repeated START) and the address byte sla (8-bit: addr<<1|R).
 * Returns 1 when a part acknowledged. */
int sim_i2c_start(sim_i2c_bus *b, double t, uint8_t sla);
int sim_i2c_write(sim_i2c_bus *b, double t, uint8_t byte);
/* nobody driving the bus reads 0xFF */
uint8_t sim_i2c_read(sim_i2c_bus *b, double t, int ack);
void sim_i2c_stop(sim_i2c_bus *b, double t);

#endif
