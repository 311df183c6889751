/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rs_error: how every plain-C library below the core says why it refused
 * something (common, calib, model, airframe; proto keeps its own small
 * return codes, shared with the firmware). The GLib layers above use
 * GError and copy the message across.
 *
 * A function that can refuse its input takes an `rs_error *err` last
 * (NULL: the caller does not want the reason), returns false (or NULL, or
 * its library's failure code) and fills err: a code the program can test,
 * and a whole sentence for the user that says what is wrong and what to
 * do. Errors about text (CSV, JSON, a coefficient file) also carry where:
 * the line and the column, and the named field (a CSV column) when there
 * is one; the message then starts with them ("line 3, column 'my': ...").
 */
#pragma once

#include <stdarg.h>
#include <stdbool.h>

/* Codes every library uses; a library's own codes start at RS_ERR_LIBRARY
 * (rs_af_status in gcs/airframe). */
enum {
  RS_ERR_NONE = 0,
  RS_ERR_SYNTAX,  /* the text is not in the format (CSV, JSON, an axis spec) */
  RS_ERR_MISSING, /* a required column, key or value is absent */
  RS_ERR_INVALID, /* a value of the right form that is out of range or makes no sense */
  RS_ERR_READ,    /* the input could not be read (the caller's callback failed) */
  RS_ERR_NO_MEMORY,
  RS_ERR_LIBRARY = 100
};

#define RS_ERROR_MESSAGE_LEN 400

typedef struct {
  int code;                           /* RS_ERR_* or the library's own; RS_ERR_NONE when no error */
  unsigned long line;                 /* 1-based input line, 0 when not about one line */
  unsigned long column;               /* 1-based byte column in that line, 0 when none */
  char field[64];                     /* the named field concerned (a CSV column), "" when none */
  char message[RS_ERROR_MESSAGE_LEN]; /* a whole sentence for the user */
} rs_error;

/* No error: code RS_ERR_NONE, everything empty. err may be NULL. */
void rs_error_clear(rs_error *err);

/* Fill err (when not NULL) with code and the printf-style message, no
 * place; returns false so a refusing function can `return rs_error_set(...)`. */
bool rs_error_set(rs_error *err, int code, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
bool rs_error_vset(rs_error *err, int code, const char *fmt, va_list ap)
    __attribute__((format(printf, 3, 0)));

/* Put "prefix: " (printf-style) before the message, keeping code and
 * place: a caller adding what it was reading ("calibration: ..."). */
void rs_error_prefix(rs_error *err, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
