/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rs_strbuf: a growable, always NUL-terminated byte buffer. The CSV and JSON
 * writers append to one; the caller decides where the bytes go (a file, a
 * socket, a widget), so the text formats do no I/O of their own.
 *
 * Out of memory does not abort: the buffer remembers the failure, further
 * appends do nothing, and rs_strbuf_ok() reports it.
 */
#pragma once

#include <stdbool.h>
#include <stddef.h>

typedef struct {
  char *data;  /* NUL-terminated text, NULL until the first append */
  size_t len;  /* bytes in data, without the NUL */
  size_t cap;  /* allocated bytes */
  bool failed; /* an allocation failed: contents are incomplete */
} rs_strbuf;

#define RS_STRBUF_INIT                                                                             \
  { NULL, 0, 0, false }

/* Append n bytes (may contain NULs). */
void rs_strbuf_append(rs_strbuf *b, const char *s, size_t n);
/* Append a NUL-terminated string. */
void rs_strbuf_puts(rs_strbuf *b, const char *s);
void rs_strbuf_putc(rs_strbuf *b, char c);
/* Append printf-formatted text. Numbers go through the current C locale:
 * use rs_num_format() for numbers that must read back anywhere. */
void rs_strbuf_printf(rs_strbuf *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* The text so far ("" when empty); valid until the next append. */
const char *rs_strbuf_str(const rs_strbuf *b);
/* False when an allocation failed at some point. */
bool rs_strbuf_ok(const rs_strbuf *b);
/* Empty the buffer, keeping its memory (and clearing the failure flag). */
void rs_strbuf_clear(rs_strbuf *b);
/* Free the memory; the buffer is empty and usable again. */
void rs_strbuf_free(rs_strbuf *b);
/* Hand the text to the caller (free() it); the buffer becomes empty.
 * Returns NULL after an allocation failure. */
char *rs_strbuf_steal(rs_strbuf *b);
