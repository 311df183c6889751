/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Uplink commands: what a CMD frame asks for, the ACK to send and what the
 * main loop must then do. Pure logic.
 */
#ifndef CMD_H
#define CMD_H

#include <stdint.h>

#include "fw_proto.h"

enum {
  CMD_DO_SET_RATES = 0x01,      /* apply *rates (from the next IMU block) */
  CMD_DO_RESET_COUNTERS = 0x02, /* zero the STATUS counters */
  CMD_DO_IDENTIFY = 0x04        /* send the identity TEXT and a STATUS */
};

/*
 * cmd: a decoded CMD message. Fills ack (an ACK message answering it, seq
 * left to the sender) and, for SET_RATES accepted, *rates. Returns the
 * CMD_DO_* actions. imu_period_us and baud are the rig's, for the budget.
 * cmd and ack may point to the same message.
 */
uint8_t cmd_handle(const rs_msg *cmd, uint16_t imu_period_us, uint32_t baud, rs_msg *ack,
                   rs_rates *rates);

#endif
