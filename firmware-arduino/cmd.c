/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "cmd.h"
#include "fw_config.h"

uint8_t cmd_handle(const rs_msg *cmd, uint16_t imu_period_us, uint32_t baud, rs_msg *ack,
                   rs_rates *rates) {
  /* cmd and ack may be one message (RAM is short): read, then write */
  uint8_t actions = 0;
  uint16_t seq = cmd->seq;
  uint8_t id = cmd->u.cmd.cmd;
  uint32_t token = cmd->u.cmd.token;
  rs_rates want = cmd->u.cmd.rates;
  rs_ack *a = &ack->u.ack;
  ack->type = RS_MSG_ACK;
  a->cmd_seq = seq;
  a->cmd = id;
  a->token = 0;
  a->result = RS_ACK_OK;
  switch (id) {
  case RS_CMD_PING: a->token = token; break;
  case RS_CMD_SET_RATES:
    a->result = rs_rates_check_v(&want, imu_period_us, baud, RS_LINK_MAX_LOAD_PM, RS_FW_PROTO);
    if (a->result == RS_ACK_OK) {
      *rates = want;
      actions = CMD_DO_SET_RATES;
    }
    break;
  case RS_CMD_RESET_COUNTERS: actions = CMD_DO_RESET_COUNTERS; break;
  case RS_CMD_IDENTIFY: actions = CMD_DO_IDENTIFY; break;
  default: a->result = RS_ACK_UNKNOWN; break;
  }
  return actions;
}
