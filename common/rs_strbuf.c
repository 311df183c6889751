/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs_strbuf.h"

#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static bool reserve(rs_strbuf *b, size_t extra) {
  if (b->failed)
    return false;
  if (extra > SIZE_MAX - b->len - 1) {
    b->failed = true;
    return false;
  }
  size_t need = b->len + extra + 1;
  if (need <= b->cap)
    return true;
  size_t cap = b->cap ? b->cap : 64;
  while (cap < need)
    cap = cap > SIZE_MAX / 2 ? need : cap * 2;
  char *p = realloc(b->data, cap);
  if (!p) {
    b->failed = true;
    return false;
  }
  b->data = p;
  b->cap = cap;
  return true;
}

void rs_strbuf_append(rs_strbuf *b, const char *s, size_t n) {
  if (!reserve(b, n))
    return;
  if (n)
    memcpy(b->data + b->len, s, n);
  b->len += n;
  b->data[b->len] = '\0';
}

void rs_strbuf_puts(rs_strbuf *b, const char *s) { rs_strbuf_append(b, s, strlen(s)); }

void rs_strbuf_putc(rs_strbuf *b, char c) { rs_strbuf_append(b, &c, 1); }

void rs_strbuf_printf(rs_strbuf *b, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  char small[256];
  int n = vsnprintf(small, sizeof small, fmt, ap);
  va_end(ap);
  if (n < 0) {
    b->failed = true;
    return;
  }
  if ((size_t)n < sizeof small) {
    rs_strbuf_append(b, small, (size_t)n);
    return;
  }
  if (!reserve(b, (size_t)n))
    return;
  va_start(ap, fmt);
  vsnprintf(b->data + b->len, (size_t)n + 1, fmt, ap);
  va_end(ap);
  b->len += (size_t)n;
}

const char *rs_strbuf_str(const rs_strbuf *b) { return b->data ? b->data : ""; }

bool rs_strbuf_ok(const rs_strbuf *b) { return !b->failed; }

void rs_strbuf_clear(rs_strbuf *b) {
  b->len = 0;
  b->failed = false;
  if (b->data)
    b->data[0] = '\0';
}

void rs_strbuf_free(rs_strbuf *b) {
  free(b->data);
  *b = (rs_strbuf)RS_STRBUF_INIT;
}

char *rs_strbuf_steal(rs_strbuf *b) {
  char *p = NULL;
  if (!b->failed) {
    p = b->data ? b->data : calloc(1, 1);
    b->data = NULL;
  }
  rs_strbuf_free(b);
  return p;
}
