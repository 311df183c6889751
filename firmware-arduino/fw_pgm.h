/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Strings in flash on the AVR (RAM is 2 KB), plain strings on the host. */
#ifndef FW_PGM_H
#define FW_PGM_H
#ifdef __AVR__
#include <avr/pgmspace.h>
#define FW_STR(s) PSTR(s)
#define fw_pgm_byte(p) pgm_read_byte(p)
#else
#define FW_STR(s) (s)
#define fw_pgm_byte(p) (*(const char *)(p))
#endif
#endif
