/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs_apc220.h"

#include <stdio.h>
#include <string.h>

static const uint32_t air_rates[] = {2400, 4800, 9600, 19200};                      /* codes 1..4 */
static const uint32_t uart_rates[] = {1200, 2400, 4800, 9600, 19200, 38400, 57600}; /* 0..6 */
static const char *const parity_names[] = {"none", "even", "odd"};

void rs_apc220_default(rs_apc220_settings *s) {
  s->freq_khz = 434000;
  s->air_bps = 9600;
  s->power = 9;
  s->uart_baud = 9600;
  s->parity = RS_APC220_PARITY_NONE;
}

int rs_apc220_air_code(uint32_t air_bps) {
  for (int i = 0; i < 4; i++)
    if (air_rates[i] == air_bps)
      return i + 1;
  return -1;
}

int rs_apc220_uart_code(uint32_t baud) {
  for (int i = 0; i < 7; i++)
    if (uart_rates[i] == baud)
      return i;
  return -1;
}

uint32_t rs_apc220_air_bps(int code) { return code >= 1 && code <= 4 ? air_rates[code - 1] : 0; }

uint32_t rs_apc220_uart_baud(int code) { return code >= 0 && code <= 6 ? uart_rates[code] : 0; }

const char *rs_apc220_parity_name(int parity) {
  return parity >= 0 && parity <= 2 ? parity_names[parity] : NULL;
}

bool rs_apc220_parity_parse(const char *name, uint8_t *out) {
  for (int i = 0; i < 3; i++)
    if (name && !strcmp(name, parity_names[i])) {
      *out = (uint8_t)i;
      return true;
    }
  return false;
}

bool rs_apc220_check(const rs_apc220_settings *s, rs_error *err) {
  if (s->freq_khz < RS_APC220_FREQ_MIN_KHZ || s->freq_khz > RS_APC220_FREQ_MAX_KHZ)
    return rs_error_set(err, RS_ERR_INVALID, "frequency %lu kHz is out of range: %u to %u kHz",
                        (unsigned long)s->freq_khz, RS_APC220_FREQ_MIN_KHZ, RS_APC220_FREQ_MAX_KHZ);
  if (rs_apc220_air_code(s->air_bps) < 0)
    return rs_error_set(err, RS_ERR_INVALID,
                        "air rate %lu bps is not one the module has: 2400, 4800, 9600 or 19200",
                        (unsigned long)s->air_bps);
  if (s->power > RS_APC220_POWER_MAX)
    return rs_error_set(err, RS_ERR_INVALID, "power %u is out of range: 0 to 9 (9 = 20 mW)",
                        (unsigned)s->power);
  if (rs_apc220_uart_code(s->uart_baud) < 0)
    return rs_error_set(err, RS_ERR_INVALID,
                        "UART rate %lu baud is not one the module has: 1200, 2400, 4800, 9600, "
                        "19200, 38400 or 57600",
                        (unsigned long)s->uart_baud);
  if (s->parity > RS_APC220_PARITY_ODD)
    return rs_error_set(err, RS_ERR_INVALID, "parity %u is not none (0), even (1) or odd (2)",
                        (unsigned)s->parity);
  return true;
}

static size_t format_values(const char *head, const rs_apc220_settings *s, char *out, size_t cap) {
  int n = snprintf(out, cap, "%s %lu %d %u %d %u\r\n", head, (unsigned long)s->freq_khz,
                   rs_apc220_air_code(s->air_bps), (unsigned)s->power,
                   rs_apc220_uart_code(s->uart_baud), (unsigned)s->parity);
  return n > 0 && (size_t)n < cap ? (size_t)n : 0;
}

size_t rs_apc220_format_write(const rs_apc220_settings *s, char *out, size_t cap) {
  if (!rs_apc220_check(s, NULL))
    return 0;
  return format_values("WR", s, out, cap);
}

const char *rs_apc220_read_command(void) { return "RD\r\n"; }

size_t rs_apc220_format_para(const rs_apc220_settings *s, char *out, size_t cap) {
  return format_values("PARA", s, out, cap);
}

/* Five unsigned numbers after the word head, separated by blanks, nothing
 * else after them but blanks. */
static bool parse_values(const char *line, const char *head, rs_apc220_settings *s) {
  size_t hl = strlen(head);
  if (strncmp(line, head, hl) != 0 || (line[hl] != ' ' && line[hl] != '\t'))
    return false;
  unsigned long v[5];
  const char *p = line + hl;
  for (int i = 0; i < 5; i++) {
    while (*p == ' ' || *p == '\t')
      p++;
    if (*p < '0' || *p > '9')
      return false;
    unsigned long x = 0;
    while (*p >= '0' && *p <= '9') {
      x = x * 10 + (unsigned long)(*p++ - '0');
      if (x > 10000000ul)
        return false;
    }
    v[i] = x;
  }
  while (*p == ' ' || *p == '\t')
    p++;
  if (*p)
    return false;
  rs_apc220_settings t = {
      .freq_khz = (uint32_t)v[0],
      .air_bps = rs_apc220_air_bps((int)v[1]),
      .power = v[2] <= 255 ? (uint8_t)v[2] : 255,
      .uart_baud = rs_apc220_uart_baud((int)v[3]),
      .parity = v[4] <= 255 ? (uint8_t)v[4] : 255,
  };
  if (!rs_apc220_check(&t, NULL))
    return false;
  *s = t;
  return true;
}

bool rs_apc220_parse_para(const char *line, rs_apc220_settings *s) {
  return parse_values(line, "PARA", s);
}

rs_apc220_cmd rs_apc220_parse_command(const char *line, rs_apc220_settings *s) {
  const char *p = line;
  while (*p == ' ' || *p == '\t')
    p++;
  if (!strcmp(p, "RD"))
    return RS_APC220_CMD_READ;
  return parse_values(p, "WR", s) ? RS_APC220_CMD_WRITE : RS_APC220_CMD_NONE;
}

int rs_apc220_equal(const rs_apc220_settings *a, const rs_apc220_settings *b) {
  return a->freq_khz == b->freq_khz && a->air_bps == b->air_bps && a->power == b->power &&
         a->uart_baud == b->uart_baud && a->parity == b->parity;
}

int rs_apc220_compatible(const rs_apc220_settings *a, const rs_apc220_settings *b) {
  return a->freq_khz == b->freq_khz && a->air_bps == b->air_bps;
}

size_t rs_apc220_describe(const rs_apc220_settings *s, char *out, size_t cap) {
  const char *par = rs_apc220_parity_name(s->parity);
  int n = snprintf(out, cap, "%lu kHz, air %lu bps, power %u of 9%s, UART %lu baud, parity %s",
                   (unsigned long)s->freq_khz, (unsigned long)s->air_bps, (unsigned)s->power,
                   s->power == 9 ? " (20 mW)" : "", (unsigned long)s->uart_baud, par ? par : "?");
  return n > 0 && (size_t)n < cap ? (size_t)n : 0;
}
