/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rs_num: numbers in text, independent of the process locale. A GTK program
 * sets LC_NUMERIC from the environment, where "1.5" may not be a number and
 * printf may write "1,5"; files must read back the same on every machine,
 * so every number in CSV and JSON goes through these two functions.
 */
#pragma once

#include <stdbool.h>
#include <stddef.h>

typedef enum {
  RS_NUM_OK = 0,
  RS_NUM_EMPTY,  /* nothing but blanks */
  RS_NUM_SYNTAX, /* not a decimal number (includes "nan", "inf", hex) */
  RS_NUM_RANGE   /* too large for a double */
} rs_num_status;

/* Parse exactly the n bytes at s (no surrounding blanks allowed) as a
 * decimal number: [+-] digits [. digits] [(e|E) [+-] digits], with at least
 * one digit before or after the point. The result is finite and correctly
 * rounded. */
rs_num_status rs_num_parse(const char *s, size_t n, double *out);

/* A short phrase for a status, e.g. "is not a number". */
const char *rs_num_status_phrase(rs_num_status st);

/* Write v into buf (NUL-terminated) with `digits` significant digits, like
 * "%.<digits>g" in the C locale; digits 0 means the shortest text that reads
 * back as exactly v (at most 17 digits). Non-finite values write "nan",
 * "inf" or "-inf" (callers decide whether that is acceptable). Returns the
 * length written; buf must hold RS_NUM_BUF bytes. */
#define RS_NUM_BUF 32
size_t rs_num_format(char buf[RS_NUM_BUF], double v, int digits);
