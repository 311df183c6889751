/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The APC-220 radio's configuration protocol, as text (no I/O): with the
 * module's SET pin low it talks 9600 8N1 whatever its own UART rate, takes
 *   WR <frequency kHz> <air code> <power> <uart code> <parity code>\r\n
 * (air 1..4 = 2400/4800/9600/19200 bps, power 0..9 with 9 = 20 mW, UART
 * 0..6 = 1200..57600 baud, parity 0 none, 1 even, 2 odd, frequency
 * 418000..455000 kHz), answers both WR and RD\r\n with
 *   PARA <frequency> <air> <power> <uart> <parity>\r\n
 * and applies the settings when SET goes high again. The ground station
 * and the emulated module (rig-sim) share this code.
 */
#ifndef RS_APC220_H
#define RS_APC220_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "rs_error.h"

#define RS_APC220_FREQ_MIN_KHZ 418000u
#define RS_APC220_FREQ_MAX_KHZ 455000u
#define RS_APC220_POWER_MAX 9u
#define RS_APC220_CONFIG_BAUD 9600u /* the configuration link, always */
#define RS_APC220_LINE_MAX 64u      /* longer than any command or answer */

typedef enum {
  RS_APC220_PARITY_NONE = 0,
  RS_APC220_PARITY_EVEN = 1,
  RS_APC220_PARITY_ODD = 2
} rs_apc220_parity;

typedef struct {
  uint32_t freq_khz;
  uint32_t air_bps;   /* 2400, 4800, 9600 or 19200 */
  uint8_t power;      /* 0..9 */
  uint32_t uart_baud; /* 1200 .. 57600 */
  uint8_t parity;     /* rs_apc220_parity */
} rs_apc220_settings;

/* The modules' factory setting (and the rig's): 434 MHz, 9600 bps on the
 * air and on the UART, full power, no parity. */
void rs_apc220_default(rs_apc220_settings *s);

/* Codes <-> rates; -1 for a rate the module does not have. */
int rs_apc220_air_code(uint32_t air_bps);
int rs_apc220_uart_code(uint32_t baud);
uint32_t rs_apc220_air_bps(int code);          /* 0 for a bad code */
uint32_t rs_apc220_uart_baud(int code);        /* 0 for a bad code */
const char *rs_apc220_parity_name(int parity); /* "none", "even", "odd", NULL */
/* "none", "even", "odd" -> *out (0, 1, 2); false (*out untouched) otherwise */
bool rs_apc220_parity_parse(const char *name, uint8_t *out);
/* True when s is a setting the module takes; else false with err (may be
 * NULL) saying what is wrong with the allowed range: RS_ERR_INVALID,
 * "power 12 is out of range: 0 to 9". */
bool rs_apc220_check(const rs_apc220_settings *s, rs_error *err);

/* The WR command for s with its CR LF; returns its length, or 0 when s
 * does not pass rs_apc220_check (nothing written to out then). */
size_t rs_apc220_format_write(const rs_apc220_settings *s, char *out, size_t cap);
/* "RD\r\n" */
const char *rs_apc220_read_command(void);
/* The PARA answer for s, CR LF included; returns its length. */
size_t rs_apc220_format_para(const rs_apc220_settings *s, char *out, size_t cap);

/* One line (no CR LF) of what the module sent: true and *s set when it is
 * a PARA answer with values the module can have. */
bool rs_apc220_parse_para(const char *line, rs_apc220_settings *s);

typedef enum { RS_APC220_CMD_NONE = 0, RS_APC220_CMD_READ, RS_APC220_CMD_WRITE } rs_apc220_cmd;
/* One command line (no CR LF) as the module reads it: RD, or WR with its
 * five values (into *s; RS_APC220_CMD_NONE when they are out of range or
 * missing), else RS_APC220_CMD_NONE. */
rs_apc220_cmd rs_apc220_parse_command(const char *line, rs_apc220_settings *s);

/* 1 when every setting is the same */
int rs_apc220_equal(const rs_apc220_settings *a, const rs_apc220_settings *b);

/* 1 when two modules with these settings hear each other (same frequency,
 * same air rate); the UART rate and power are each module's own. */
int rs_apc220_compatible(const rs_apc220_settings *a, const rs_apc220_settings *b);

/* One line describing s for people, e.g. "434000 kHz, air 9600 bps, power
 * 9 of 9 (20 mW), UART 9600 baud, parity none" (the vendor gives the
 * power only for 9, the maximum). */
size_t rs_apc220_describe(const rs_apc220_settings *s, char *out, size_t cap);

#endif
