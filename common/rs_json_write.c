/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rs_json: the writer (rs_json.h has the contract). */
#include "rs_json.h"

#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "rs_num.h"

void rs_json_writer_init(rs_json_writer *w, rs_strbuf *out, bool pretty) {
  memset(w, 0, sizeof *w);
  w->out = out;
  w->pretty = pretty;
}

static void newline_indent(rs_json_writer *w, int depth) {
  rs_strbuf_putc(w->out, '\n');
  for (int i = 0; i < depth; i++)
    rs_strbuf_puts(w->out, "  ");
}

static bool in_inline(const rs_json_writer *w) { return w->depth > 0 && w->inline_[w->depth - 1]; }

/* Separator and indentation before a value; false when a value is not
 * allowed here. */
static bool value_prefix(rs_json_writer *w) {
  if (w->done || w->misuse) {
    w->misuse = true;
    return false;
  }
  if (w->depth == 0)
    return true;
  int top = w->depth - 1;
  if (w->kind[top] == 'o') {
    if (!w->after_key) {
      w->misuse = true;
      return false;
    }
    w->after_key = false;
    return true;
  }
  if (w->has_items[top])
    rs_strbuf_puts(w->out, w->pretty && w->inline_[top] ? ", " : ",");
  if (w->pretty && !w->inline_[top])
    newline_indent(w, w->depth);
  w->has_items[top] = true;
  return true;
}

static void value_done(rs_json_writer *w) {
  if (w->depth == 0)
    w->done = true;
}

static void put_escaped(rs_strbuf *b, const char *s) {
  rs_strbuf_putc(b, '"');
  const unsigned char *p = (const unsigned char *)s;
  while (*p) {
    unsigned c = *p;
    if (c == '"' || c == '\\') {
      rs_strbuf_putc(b, '\\');
      rs_strbuf_putc(b, (char)c);
      p++;
    } else if (c < 0x20) {
      switch (c) {
      case '\n': rs_strbuf_puts(b, "\\n"); break;
      case '\t': rs_strbuf_puts(b, "\\t"); break;
      case '\r': rs_strbuf_puts(b, "\\r"); break;
      case '\b': rs_strbuf_puts(b, "\\b"); break;
      case '\f': rs_strbuf_puts(b, "\\f"); break;
      default: rs_strbuf_printf(b, "\\u%04x", c); break;
      }
      p++;
    } else if (c < 0x80) {
      rs_strbuf_putc(b, (char)c);
      p++;
    } else {
      /* copy a well-formed UTF-8 sequence; replace a broken one with U+FFFD
       * so the output is always valid JSON */
      size_t n = c >= 0xF0 && c <= 0xF4 ? 4 : c >= 0xE0 ? 3 : c >= 0xC2 && c <= 0xDF ? 2 : 0;
      bool ok = n > 0 && c < 0xF5;
      for (size_t k = 1; ok && k < n; k++)
        ok = (p[k] & 0xC0) == 0x80;
      if (ok && n == 3) {
        unsigned cp = ((c & 0x0Fu) << 12) | ((p[1] & 0x3Fu) << 6) | (p[2] & 0x3Fu);
        ok = cp >= 0x800 && (cp < 0xD800 || cp > 0xDFFF);
      } else if (ok && n == 4) {
        unsigned cp =
            ((c & 0x07u) << 18) | ((p[1] & 0x3Fu) << 12) | ((p[2] & 0x3Fu) << 6) | (p[3] & 0x3Fu);
        ok = cp >= 0x10000 && cp <= 0x10FFFF;
      }
      if (ok) {
        rs_strbuf_append(b, (const char *)p, n);
        p += n;
      } else {
        rs_strbuf_puts(b, "\xEF\xBF\xBD");
        p++;
      }
    }
  }
  rs_strbuf_putc(b, '"');
}

static void begin(rs_json_writer *w, char kind, bool inl) {
  if (!value_prefix(w))
    return;
  if (w->depth >= RS_JSON_MAX_DEPTH) {
    w->misuse = true;
    return;
  }
  bool parent_inline = in_inline(w);
  w->kind[w->depth] = kind;
  w->has_items[w->depth] = false;
  w->inline_[w->depth] = inl || parent_inline;
  w->depth++;
  rs_strbuf_putc(w->out, kind == 'o' ? '{' : '[');
}

static void end(rs_json_writer *w, char kind) {
  if (w->misuse || w->depth == 0 || w->kind[w->depth - 1] != kind || w->after_key) {
    w->misuse = true;
    return;
  }
  int top = w->depth - 1;
  if (w->pretty && w->has_items[top] && !w->inline_[top])
    newline_indent(w, top);
  w->depth--;
  rs_strbuf_putc(w->out, kind == 'o' ? '}' : ']');
  value_done(w);
}

void rs_json_begin_object(rs_json_writer *w) { begin(w, 'o', false); }
void rs_json_end_object(rs_json_writer *w) { end(w, 'o'); }
void rs_json_begin_array(rs_json_writer *w) { begin(w, 'a', false); }
void rs_json_begin_array_inline(rs_json_writer *w) { begin(w, 'a', true); }
void rs_json_end_array(rs_json_writer *w) { end(w, 'a'); }

void rs_json_key(rs_json_writer *w, const char *key) {
  if (w->misuse || w->depth == 0 || w->kind[w->depth - 1] != 'o' || w->after_key) {
    w->misuse = true;
    return;
  }
  int top = w->depth - 1;
  if (w->has_items[top])
    rs_strbuf_puts(w->out, w->pretty && w->inline_[top] ? ", " : ",");
  if (w->pretty && !w->inline_[top])
    newline_indent(w, w->depth);
  w->has_items[top] = true;
  put_escaped(w->out, key);
  rs_strbuf_puts(w->out, w->pretty ? ": " : ":");
  w->after_key = true;
}

void rs_json_write_number(rs_json_writer *w, double v) {
  if (!value_prefix(w))
    return;
  if (!isfinite(v)) {
    rs_strbuf_puts(w->out, "null");
  } else {
    char buf[RS_NUM_BUF];
    size_t n = rs_num_format(buf, v, 0);
    rs_strbuf_append(w->out, buf, n);
  }
  value_done(w);
}

void rs_json_write_int(rs_json_writer *w, int64_t v) {
  if (!value_prefix(w))
    return;
  rs_strbuf_printf(w->out, "%" PRId64, v);
  value_done(w);
}

void rs_json_write_string(rs_json_writer *w, const char *s) {
  if (!value_prefix(w))
    return;
  put_escaped(w->out, s ? s : "");
  value_done(w);
}

void rs_json_write_bool(rs_json_writer *w, bool v) {
  if (!value_prefix(w))
    return;
  rs_strbuf_puts(w->out, v ? "true" : "false");
  value_done(w);
}

void rs_json_write_null(rs_json_writer *w) {
  if (!value_prefix(w))
    return;
  rs_strbuf_puts(w->out, "null");
  value_done(w);
}

void rs_json_write_string_or_null(rs_json_writer *w, const char *s) {
  if (s)
    rs_json_write_string(w, s);
  else
    rs_json_write_null(w);
}

void rs_json_write_numbers(rs_json_writer *w, const double *v, size_t n) {
  rs_json_begin_array_inline(w);
  for (size_t i = 0; i < n; i++)
    rs_json_write_number(w, v[i]);
  rs_json_end_array(w);
}

bool rs_json_writer_finish(rs_json_writer *w) {
  bool ok = w->done && !w->misuse && w->depth == 0 && rs_strbuf_ok(w->out);
  if (ok && w->pretty)
    rs_strbuf_putc(w->out, '\n');
  return ok && rs_strbuf_ok(w->out);
}
