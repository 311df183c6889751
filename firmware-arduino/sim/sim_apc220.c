/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "sim_apc220.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void sim_apc220_init(sim_apc220 *m) {
  memset(m, 0, sizeof *m);
  rs_apc220_default(&m->ground.s);
  m->ground.uart_auto = 1;
  m->rig = m->ground;
}

static int parse_u32(const char *p, const char *end, uint32_t *v) {
  if (p == end)
    return -1;
  uint32_t x = 0;
  for (; p < end; p++) {
    if (*p < '0' || *p > '9' || x > 100000000u)
      return -1;
    x = x * 10 + (uint32_t)(*p - '0');
  }
  *v = x;
  return 0;
}

int sim_apc220_parse_spec(const char *spec, sim_apc220_module *out, char *why, size_t cap) {
  const char *f[5], *e[5], *p = spec;
  for (int i = 0; i < 5; i++) {
    f[i] = p;
    const char *c = strchr(p, ',');
    e[i] = c ? c : p + strlen(p);
    if (i < 4 && !c) {
      snprintf(why, cap,
               "expected FREQ_KHZ,AIR_BPS,POWER,UART_BAUD,PARITY "
               "(e.g. 434000,9600,9,9600,none)");
      return -1;
    }
    p = c ? c + 1 : e[i];
  }
  if (*e[4]) {
    snprintf(why, cap, "expected five comma-separated values");
    return -1;
  }
  sim_apc220_module m = {.uart_auto = 0};
  uint32_t power = 0;
  char parity[8] = "";
  size_t plen = (size_t)(e[4] - f[4]);
  if (plen < sizeof parity)
    memcpy(parity, f[4], plen);
  uint8_t par = 0;
  if (parse_u32(f[0], e[0], &m.s.freq_khz) || parse_u32(f[1], e[1], &m.s.air_bps) ||
      parse_u32(f[2], e[2], &power) || !rs_apc220_parity_parse(parity, &par)) {
    snprintf(why, cap,
             "expected numbers for the frequency, air rate and power, and none, "
             "even or odd for the parity");
    return -1;
  }
  m.s.power = power > 255 ? 255 : (uint8_t)power;
  m.s.parity = par;
  if ((size_t)(e[3] - f[3]) == 4 && !strncmp(f[3], "auto", 4)) {
    m.uart_auto = 1;
    m.s.uart_baud = 9600;
  } else if (parse_u32(f[3], e[3], &m.s.uart_baud)) {
    snprintf(why, cap, "expected a UART rate in baud or 'auto'");
    return -1;
  }
  rs_error bad;
  if (!rs_apc220_check(&m.s, &bad)) {
    snprintf(why, cap, "%s", bad.message);
    return -1;
  }
  *out = m;
  return 0;
}

void sim_apc220_spec(const sim_apc220_module *m, char *out, size_t cap) {
  char uart[16];
  if (m->uart_auto)
    snprintf(uart, sizeof uart, "auto");
  else
    snprintf(uart, sizeof uart, "%lu", (unsigned long)m->s.uart_baud);
  snprintf(out, cap, "%lu,%lu,%u,%s,%s", (unsigned long)m->s.freq_khz, (unsigned long)m->s.air_bps,
           (unsigned)m->s.power, uart, rs_apc220_parity_name(m->s.parity));
}

void sim_apc220_set(sim_apc220 *m, int low) {
  if (low && !m->config)
    m->entries++;
  m->config = low != 0;
  m->len = 0;
  m->overlong = 0;
}

size_t sim_apc220_config_byte(sim_apc220 *m, uint8_t byte, char *out, size_t cap) {
  if (byte != '\n') {
    if (byte == '\r')
      return 0;
    if (m->len + 1 < sizeof m->line)
      m->line[m->len++] = (char)byte;
    else
      m->overlong = 1;
    return 0;
  }
  m->line[m->len] = 0;
  int overlong = m->overlong;
  size_t len = m->len;
  m->len = 0;
  m->overlong = 0;
  if (len == 0)
    return 0;
  rs_apc220_settings s;
  rs_apc220_cmd c = overlong ? RS_APC220_CMD_NONE : rs_apc220_parse_command(m->line, &s);
  if (c == RS_APC220_CMD_NONE) {
    m->bad_lines++; /* the module's answer to those is not documented: none */
    return 0;
  }
  if (c == RS_APC220_CMD_WRITE) {
    m->ground.s = s;
    m->ground.uart_auto = 0;
    m->writes++;
  } else {
    m->reads++;
  }
  return rs_apc220_format_para(&m->ground.s, out, cap);
}

const char *sim_apc220_link_problem(const sim_apc220 *m, double firmware_baud, char *why,
                                    size_t cap) {
  const rs_apc220_settings *g = &m->ground.s, *r = &m->rig.s;
  if (m->config)
    snprintf(why, cap, "the ground radio is in configuration mode (SET low)");
  else if (g->freq_khz != r->freq_khz)
    snprintf(why, cap, "the radios are on different frequencies: ground %lu kHz, rig %lu kHz",
             (unsigned long)g->freq_khz, (unsigned long)r->freq_khz);
  else if (g->air_bps != r->air_bps)
    snprintf(why, cap, "the radios' air rates differ: ground %lu bps, rig %lu bps",
             (unsigned long)g->air_bps, (unsigned long)r->air_bps);
  else if (!m->rig.uart_auto && firmware_baud > 0 &&
           fabs(r->uart_baud - firmware_baud) > 0.03 * firmware_baud)
    snprintf(why, cap, "the rig radio's UART runs at %lu baud, the firmware's at %.0f",
             (unsigned long)r->uart_baud, firmware_baud);
  else
    return NULL;
  return why;
}
