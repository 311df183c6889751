/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "sim_ihex.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int hexval(char c) {
  if (c >= '0' && c <= '9')
    return c - '0';
  if (c >= 'a' && c <= 'f')
    return c - 'a' + 10;
  if (c >= 'A' && c <= 'F')
    return c - 'A' + 10;
  return -1;
}

/* n bytes of hex digits at p into out; -1 on a non-hex digit */
static int bytes(const char *p, int n, uint8_t *out) {
  for (int i = 0; i < n; i++) {
    int h = hexval(p[2 * i]), l = hexval(p[2 * i + 1]);
    if (h < 0 || l < 0)
      return -1;
    out[i] = (uint8_t)(h << 4 | l);
  }
  return 0;
}

int sim_ihex_parse(const char *text, uint8_t *flash, size_t cap, uint32_t *lo, uint32_t *hi,
                   char *err, size_t errlen) {
  uint32_t base = 0, first = UINT32_MAX, last = 0;
  int line = 0, ended = 0;
  const char *p = text;
  while (*p && !ended) {
    line++;
    const char *eol = strchr(p, '\n');
    size_t len = eol ? (size_t)(eol - p) : strlen(p);
    while (len && (p[len - 1] == '\r' || p[len - 1] == ' '))
      len--;
    if (len == 0) {
      p = eol ? eol + 1 : p + strlen(p);
      continue;
    }
    uint8_t rec[5 + 255];
    if (p[0] != ':' || len < 11 || (len - 1) % 2 || bytes(p + 1, 1, rec)) {
      snprintf(err, errlen, "line %d is not an Intel hex record", line);
      return -1;
    }
    int n = rec[0];
    if (len != (size_t)(11 + 2 * n) || bytes(p + 1, 5 + n, rec)) {
      snprintf(err, errlen, "line %d: the record's length does not match its data", line);
      return -1;
    }
    uint8_t sum = 0;
    for (int i = 0; i < 5 + n; i++)
      sum = (uint8_t)(sum + rec[i]);
    if (sum != 0) {
      snprintf(err, errlen, "line %d: checksum error", line);
      return -1;
    }
    uint32_t addr = (uint32_t)rec[1] << 8 | rec[2];
    const uint8_t *data = rec + 4;
    switch (rec[3]) {
    case 0x00: /* data */
      if (base + addr + (uint32_t)n > cap) {
        snprintf(err, errlen, "line %d: data at 0x%05lx is past the flash's %zu bytes", line,
                 (unsigned long)(base + addr), cap);
        return -1;
      }
      memcpy(flash + base + addr, data, (size_t)n);
      if (n && base + addr < first)
        first = base + addr;
      if (n && base + addr + (uint32_t)n > last)
        last = base + addr + (uint32_t)n;
      break;
    case 0x01: ended = 1; break;
    case 0x02: base = ((uint32_t)data[0] << 8 | data[1]) << 4; break;  /* segment */
    case 0x04: base = ((uint32_t)data[0] << 8 | data[1]) << 16; break; /* linear */
    case 0x03:
    case 0x05: break; /* start addresses: an AVR starts at its reset vector */
    default: snprintf(err, errlen, "line %d: unknown record type %02x", line, rec[3]); return -1;
    }
    p = eol ? eol + 1 : p + len;
  }
  if (first == UINT32_MAX) {
    snprintf(err, errlen, "no data in the file");
    return -1;
  }
  *lo = first;
  *hi = last;
  return 0;
}

int sim_ihex_load(const char *path, uint8_t *flash, size_t cap, uint32_t *lo, uint32_t *hi,
                  char *err, size_t errlen) {
  FILE *f = fopen(path, "rb");
  if (!f) {
    snprintf(err, errlen, "cannot open %s", path);
    return -1;
  }
  size_t size = 0, got;
  char *text = NULL, chunk[8192];
  while ((got = fread(chunk, 1, sizeof chunk, f)) > 0) {
    char *t = realloc(text, size + got + 1);
    if (!t || size + got > (8u << 20)) { /* no program image is that large */
      free(t ? t : text);
      fclose(f);
      snprintf(err, errlen, "%s is too large for a flash image", path);
      return -1;
    }
    text = t;
    memcpy(text + size, chunk, got);
    size += got;
  }
  fclose(f);
  if (!text) {
    snprintf(err, errlen, "%s is empty", path);
    return -1;
  }
  text[size] = 0;
  int r = sim_ihex_parse(text, flash, cap, lo, hi, err, errlen);
  free(text);
  return r;
}
