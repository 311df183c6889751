/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Building TEXT messages without printf (which would cost ~1.5 KB of
 * flash): strings from flash, hex bytes and decimals appended to an
 * rs_text, truncated at RS_TEXT_MAX. Pure logic.
 */
#ifndef TEXTBUF_H
#define TEXTBUF_H

#include <stdint.h>

#include "fw_pgm.h"
#include "fw_proto.h"

void text_start(rs_msg *m, uint8_t level);
/* s: a FW_STR("...") string */
void text_str(rs_msg *m, const char *s);
void text_char(rs_msg *m, char c);
void text_hex8(rs_msg *m, uint8_t v); /* "0x68" */
void text_dec(rs_msg *m, int16_t v);

#endif
