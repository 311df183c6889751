/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "sim_i2c.h"

#include <string.h>

void sim_i2c_init(sim_i2c_bus *b) { memset(b, 0, sizeof *b); }

int sim_i2c_attach(sim_i2c_bus *b, const sim_i2c_dev *d) {
  if (b->ndev >= SIM_I2C_DEVS_MAX)
    return -1;
  b->dev[b->ndev++] = d;
  return 0;
}

int sim_i2c_start(sim_i2c_bus *b, double t, uint8_t sla) {
  b->starts++;
  b->sel = NULL;
  if (b->silent) {
    b->nacks++;
    return 0;
  }
  for (int i = 0; i < b->ndev; i++) {
    const sim_i2c_dev *d = b->dev[i];
    if (d->addr != (sla >> 1) || (d->reachable && !d->reachable(d->reach_ctx)))
      continue;
    b->sel = d;
    b->sel_read = sla & 1;
    if (d->start)
      d->start(d->ctx, t, b->sel_read);
    return 1;
  }
  b->nacks++;
  return 0;
}

int sim_i2c_write(sim_i2c_bus *b, double t, uint8_t byte) {
  b->bytes_w++;
  if (!b->sel || b->sel_read || b->silent || !b->sel->write) {
    b->nacks++;
    return 0;
  }
  int ack = b->sel->write(b->sel->ctx, t, byte);
  if (!ack)
    b->nacks++;
  return ack;
}

uint8_t sim_i2c_read(sim_i2c_bus *b, double t, int ack) {
  b->bytes_r++;
  if (!b->sel || !b->sel_read || b->silent || !b->sel->read)
    return 0xFF;
  return b->sel->read(b->sel->ctx, t, ack);
}

void sim_i2c_stop(sim_i2c_bus *b, double t) {
  if (b->sel && b->sel->stop)
    b->sel->stop(b->sel->ctx, t);
  b->sel = NULL;
}
