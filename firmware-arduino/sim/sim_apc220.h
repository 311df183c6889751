/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The APC-220 modules' settings and the ground module's configuration mode
 * (no I/O, no simavr). While its SET pin is low the module talks 9600 8N1
 * on its UART and answers RD and WR lines with PARA (rs_apc220.h); nothing
 * goes on the air meanwhile. The settings apply when SET goes high: the
 * two modules hear each other only with the same frequency and air rate,
 * and each module's UART must run at the rate of what is wired to it.
 */
#ifndef SIM_APC220_H
#define SIM_APC220_H

#include <stddef.h>
#include <stdint.h>

#include "rs_apc220.h"

#define SIM_APC220_ANSWER_DELAY_S 0.030 /* line end to answer (not in the datasheet) */

typedef struct {
  rs_apc220_settings s;
  int uart_auto; /* the UART rate follows the rig firmware's (no setting given yet) */
} sim_apc220_module;

typedef struct {
  sim_apc220_module ground, rig;
  int config; /* the ground module's SET is low */
  char line[RS_APC220_LINE_MAX];
  size_t len;
  int overlong; /* the current line did not fit: it is ignored */
  uint32_t entries, reads, writes, bad_lines;
} sim_apc220;

/* Both modules at the factory setting, UART following the firmware. */
void sim_apc220_init(sim_apc220 *m);
/* "434000,9600,9,9600,none" (UART may be "auto"): 0, or -1 with why set */
int sim_apc220_parse_spec(const char *spec, sim_apc220_module *out, char *why, size_t cap);
/* The same form, for the stats */
void sim_apc220_spec(const sim_apc220_module *m, char *out, size_t cap);
/* One byte of the ground UART in configuration mode; when it ends a line
 * that needs an answer, the answer (CR LF included) goes to out and its
 * length is returned, else 0. */
size_t sim_apc220_config_byte(sim_apc220 *m, uint8_t byte, char *out, size_t cap);
/* SET going low (1) or high (0) */
void sim_apc220_set(sim_apc220 *m, int low);
/* Whether a link works with the current settings: NULL, or why not.
 * firmware_baud is the rig UART's rate. */
const char *sim_apc220_link_problem(const sim_apc220 *m, double firmware_baud, char *why,
                                    size_t cap);

#endif
