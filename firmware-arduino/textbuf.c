/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "textbuf.h"

void text_start(rs_msg *m, uint8_t level) {
  m->type = RS_MSG_TEXT;
  m->u.text.level = level;
  m->u.text.len = 0;
}

void text_char(rs_msg *m, char c) {
  if (m->u.text.len < RS_TEXT_MAX)
    m->u.text.text[m->u.text.len++] = c;
}

void text_str(rs_msg *m, const char *s) {
  char c;
  while ((c = (char)fw_pgm_byte(s++)) != 0)
    text_char(m, c);
}

void text_hex8(rs_msg *m, uint8_t v) {
  text_char(m, '0');
  text_char(m, 'x');
  for (uint8_t shift = 4;; shift = 0) {
    uint8_t d = (uint8_t)((v >> shift) & 15u);
    text_char(m, (char)(d < 10 ? '0' + d : 'a' + d - 10));
    if (shift == 0)
      break;
  }
}

void text_dec(rs_msg *m, int16_t v) {
  char tmp[5];
  uint8_t n = 0;
  uint16_t u = v < 0 ? (uint16_t)(0u - (uint16_t)v) : (uint16_t)v;
  if (v < 0)
    text_char(m, '-');
  do {
    tmp[n++] = (char)('0' + u % 10u);
    u /= 10u;
  } while (u);
  while (n)
    text_char(m, tmp[--n]);
}
