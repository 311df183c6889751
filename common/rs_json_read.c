/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rs_json: the reader (rs_json.h has the contract). */
#include "rs_json.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rs_num.h"

struct rs_json {
  rs_json_type type;
  union {
    bool b;
    double num;
    struct {
      char *s;
      size_t len;
    } str;
    struct {
      rs_json **items;
      char **keys; /* objects only */
      size_t n, cap;
    } c;
  } u;
};

typedef struct {
  const char *start, *p, *end;
  int depth;
  bool failed;
  rs_error *err;
} parser;

static void fail_code_at(parser *ps, int code, const char *at, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

static void fail_code_at(parser *ps, int code, const char *at, const char *fmt, ...) {
  if (ps->failed)
    return;
  ps->failed = true;
  if (!ps->err)
    return;
  unsigned line = 1, col = 1;
  for (const char *q = ps->start; q < at && q < ps->end; q++) {
    if (*q == '\n') {
      line++;
      col = 1;
    } else {
      col++;
    }
  }
  char what[200];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(what, sizeof what, fmt, ap);
  va_end(ap);
  rs_error_set(ps->err, code, "line %u, column %u: %s", line, col, what);
  ps->err->line = line;
  ps->err->column = col;
}

/* text that is not JSON */
#define fail_at(ps, at, ...) fail_code_at(ps, RS_ERR_SYNTAX, at, __VA_ARGS__)

static void skip_ws(parser *ps) {
  while (ps->p < ps->end && (*ps->p == ' ' || *ps->p == '\t' || *ps->p == '\n' || *ps->p == '\r'))
    ps->p++;
}

static rs_json *node(parser *ps, rs_json_type t) {
  rs_json *v = calloc(1, sizeof *v);
  if (!v)
    fail_code_at(ps, RS_ERR_NO_MEMORY, ps->p, "out of memory");
  else
    v->type = t;
  return v;
}

static void describe(char out[32], const char *p, const char *end) {
  if (p >= end)
    snprintf(out, 32, "the end of the input");
  else if ((unsigned char)*p >= 0x20 && (unsigned char)*p < 0x7F)
    snprintf(out, 32, "'%c'", *p);
  else
    snprintf(out, 32, "byte 0x%02X", (unsigned char)*p);
}

static rs_json *parse_value(parser *ps);

static unsigned hex4(parser *ps, const char *at) {
  if (ps->end - at < 4) {
    fail_at(ps, at, "\\u needs four hex digits");
    return 0;
  }
  unsigned v = 0;
  for (int i = 0; i < 4; i++) {
    char c = at[i];
    v <<= 4;
    if (c >= '0' && c <= '9')
      v |= (unsigned)(c - '0');
    else if (c >= 'a' && c <= 'f')
      v |= (unsigned)(c - 'a' + 10);
    else if (c >= 'A' && c <= 'F')
      v |= (unsigned)(c - 'A' + 10);
    else {
      fail_at(ps, at + i, "\\u needs four hex digits");
      return 0;
    }
  }
  return v;
}

static void put_utf8(rs_strbuf *b, unsigned cp) {
  char o[4];
  size_t n;
  if (cp < 0x80) {
    o[0] = (char)cp;
    n = 1;
  } else if (cp < 0x800) {
    o[0] = (char)(0xC0 | (cp >> 6));
    o[1] = (char)(0x80 | (cp & 0x3F));
    n = 2;
  } else if (cp < 0x10000) {
    o[0] = (char)(0xE0 | (cp >> 12));
    o[1] = (char)(0x80 | ((cp >> 6) & 0x3F));
    o[2] = (char)(0x80 | (cp & 0x3F));
    n = 3;
  } else {
    o[0] = (char)(0xF0 | (cp >> 18));
    o[1] = (char)(0x80 | ((cp >> 12) & 0x3F));
    o[2] = (char)(0x80 | ((cp >> 6) & 0x3F));
    o[3] = (char)(0x80 | (cp & 0x3F));
    n = 4;
  }
  rs_strbuf_append(b, o, n);
}

/* Length of the well-formed UTF-8 sequence at p, or 0. */
static size_t utf8_len(const unsigned char *p, const unsigned char *end) {
  unsigned c = p[0];
  size_t n;
  unsigned cp, min;
  if (c >= 0xC2 && c <= 0xDF)
    n = 2, cp = c & 0x1F, min = 0x80;
  else if (c >= 0xE0 && c <= 0xEF)
    n = 3, cp = c & 0x0F, min = 0x800;
  else if (c >= 0xF0 && c <= 0xF4)
    n = 4, cp = c & 0x07, min = 0x10000;
  else
    return 0;
  if ((size_t)(end - p) < n)
    return 0;
  for (size_t k = 1; k < n; k++) {
    if ((p[k] & 0xC0) != 0x80)
      return 0;
    cp = (cp << 6) | (p[k] & 0x3Fu);
  }
  if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
    return 0;
  return n;
}

/* A string starting at the opening quote; decoded into b. */
static bool parse_string_into(parser *ps, rs_strbuf *b) {
  const char *open = ps->p;
  ps->p++;
  for (;;) {
    if (ps->p >= ps->end) {
      fail_at(ps, open, "the string has no closing quote");
      return false;
    }
    unsigned char c = (unsigned char)*ps->p;
    if (c == '"') {
      ps->p++;
      break;
    }
    if (c < 0x20) {
      fail_at(ps, ps->p, "control character in a string (write it as \\n, \\t or \\u%04x)", c);
      return false;
    }
    if (c == '\\') {
      const char *esc = ps->p;
      if (ps->p + 1 >= ps->end) {
        fail_at(ps, esc, "the string has no closing quote");
        return false;
      }
      char e = ps->p[1];
      ps->p += 2;
      switch (e) {
      case '"': rs_strbuf_putc(b, '"'); break;
      case '\\': rs_strbuf_putc(b, '\\'); break;
      case '/': rs_strbuf_putc(b, '/'); break;
      case 'b': rs_strbuf_putc(b, '\b'); break;
      case 'f': rs_strbuf_putc(b, '\f'); break;
      case 'n': rs_strbuf_putc(b, '\n'); break;
      case 'r': rs_strbuf_putc(b, '\r'); break;
      case 't': rs_strbuf_putc(b, '\t'); break;
      case 'u': {
        unsigned cp = hex4(ps, ps->p);
        if (ps->failed)
          return false;
        ps->p += 4;
        if (cp >= 0xDC00 && cp <= 0xDFFF) {
          fail_at(ps, esc, "a low surrogate \\u%04x without a high one before it", cp);
          return false;
        }
        if (cp >= 0xD800 && cp <= 0xDBFF) {
          if (ps->end - ps->p < 6 || ps->p[0] != '\\' || ps->p[1] != 'u') {
            fail_at(ps, esc, "a high surrogate \\u%04x must be followed by a low one", cp);
            return false;
          }
          unsigned lo = hex4(ps, ps->p + 2);
          if (ps->failed)
            return false;
          if (lo < 0xDC00 || lo > 0xDFFF) {
            fail_at(ps, esc, "a high surrogate \\u%04x must be followed by a low one", cp);
            return false;
          }
          ps->p += 6;
          cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
        }
        put_utf8(b, cp);
        break;
      }
      default: fail_at(ps, esc, "unknown escape '\\%c' in a string", e); return false;
      }
      continue;
    }
    if (c < 0x80) {
      rs_strbuf_putc(b, (char)c);
      ps->p++;
      continue;
    }
    size_t n = utf8_len((const unsigned char *)ps->p, (const unsigned char *)ps->end);
    if (!n) {
      fail_at(ps, ps->p, "invalid UTF-8 in a string");
      return false;
    }
    rs_strbuf_append(b, ps->p, n);
    ps->p += n;
  }
  if (!rs_strbuf_ok(b)) {
    fail_code_at(ps, RS_ERR_NO_MEMORY, open, "out of memory");
    return false;
  }
  return true;
}

static rs_json *parse_string(parser *ps) {
  rs_strbuf b = RS_STRBUF_INIT;
  if (!parse_string_into(ps, &b)) {
    rs_strbuf_free(&b);
    return NULL;
  }
  rs_json *v = node(ps, RS_JSON_STRING);
  if (!v) {
    rs_strbuf_free(&b);
    return NULL;
  }
  v->u.str.len = b.len;
  v->u.str.s = rs_strbuf_steal(&b);
  if (!v->u.str.s) {
    free(v);
    fail_code_at(ps, RS_ERR_NO_MEMORY, ps->p, "out of memory");
    return NULL;
  }
  return v;
}

static bool is_digit(char c) { return c >= '0' && c <= '9'; }

static rs_json *parse_number(parser *ps) {
  const char *s = ps->p, *q = s;
  if (q < ps->end && *q == '-')
    q++;
  if (q >= ps->end || !is_digit(*q)) {
    fail_at(ps, q, "a digit must follow '-'");
    return NULL;
  }
  if (*q == '0') {
    q++;
    if (q < ps->end && is_digit(*q)) {
      fail_at(ps, s, "numbers must not have leading zeros");
      return NULL;
    }
  } else {
    while (q < ps->end && is_digit(*q))
      q++;
  }
  if (q < ps->end && *q == '.') {
    q++;
    if (q >= ps->end || !is_digit(*q)) {
      fail_at(ps, q, "a digit must follow the decimal point");
      return NULL;
    }
    while (q < ps->end && is_digit(*q))
      q++;
  }
  if (q < ps->end && (*q == 'e' || *q == 'E')) {
    q++;
    if (q < ps->end && (*q == '+' || *q == '-'))
      q++;
    if (q >= ps->end || !is_digit(*q)) {
      fail_at(ps, q, "a digit must follow the exponent");
      return NULL;
    }
    while (q < ps->end && is_digit(*q))
      q++;
  }
  double d = 0;
  rs_num_status st = rs_num_parse(s, (size_t)(q - s), &d);
  if (st != RS_NUM_OK) {
    fail_at(ps, s, "the number %s", rs_num_status_phrase(st));
    return NULL;
  }
  ps->p = q;
  rs_json *v = node(ps, RS_JSON_NUMBER);
  if (v)
    v->u.num = d;
  return v;
}

static bool push(parser *ps, rs_json *c, rs_json *item, char *key) {
  if (c->u.c.n == c->u.c.cap) {
    size_t cap = c->u.c.cap ? c->u.c.cap * 2 : 4;
    rs_json **items = realloc(c->u.c.items, cap * sizeof *items);
    if (items)
      c->u.c.items = items;
    char **keys = NULL;
    if (c->type == RS_JSON_OBJECT) {
      keys = realloc(c->u.c.keys, cap * sizeof *keys);
      if (keys)
        c->u.c.keys = keys;
    }
    if (!items || (c->type == RS_JSON_OBJECT && !keys)) {
      fail_code_at(ps, RS_ERR_NO_MEMORY, ps->p, "out of memory");
      return false;
    }
    c->u.c.cap = cap;
  }
  c->u.c.items[c->u.c.n] = item;
  if (c->type == RS_JSON_OBJECT)
    c->u.c.keys[c->u.c.n] = key;
  c->u.c.n++;
  return true;
}

static rs_json *parse_container(parser *ps, bool object) {
  const char *open = ps->p;
  if (++ps->depth > RS_JSON_MAX_DEPTH) {
    fail_code_at(ps, RS_ERR_INVALID, open, "nesting is deeper than %d levels", RS_JSON_MAX_DEPTH);
    return NULL;
  }
  ps->p++;
  rs_json *c = node(ps, object ? RS_JSON_OBJECT : RS_JSON_ARRAY);
  if (!c)
    return NULL;
  char close = object ? '}' : ']';
  skip_ws(ps);
  if (ps->p < ps->end && *ps->p == close) {
    ps->p++;
    ps->depth--;
    return c;
  }
  for (;;) {
    char *key = NULL;
    skip_ws(ps);
    if (object) {
      if (ps->p >= ps->end || *ps->p != '"') {
        char what[32];
        describe(what, ps->p, ps->end);
        fail_at(ps, ps->p, "expected a key in double quotes, found %s", what);
        break;
      }
      const char *kat = ps->p;
      rs_strbuf kb = RS_STRBUF_INIT;
      if (!parse_string_into(ps, &kb)) {
        rs_strbuf_free(&kb);
        break;
      }
      key = rs_strbuf_steal(&kb);
      if (!key) {
        fail_code_at(ps, RS_ERR_NO_MEMORY, kat, "out of memory");
        break;
      }
      for (size_t i = 0; i < c->u.c.n; i++) {
        if (!strcmp(c->u.c.keys[i], key)) {
          fail_at(ps, kat, "the key \"%.60s\" appears twice in this object", key);
          break;
        }
      }
      if (ps->failed) {
        free(key);
        break;
      }
      skip_ws(ps);
      if (ps->p >= ps->end || *ps->p != ':') {
        char what[32];
        describe(what, ps->p, ps->end);
        fail_at(ps, ps->p, "expected ':' after the key, found %s", what);
        free(key);
        break;
      }
      ps->p++;
    }
    rs_json *item = parse_value(ps);
    if (!item) {
      free(key);
      break;
    }
    if (!push(ps, c, item, key)) {
      rs_json_free(item);
      free(key);
      break;
    }
    skip_ws(ps);
    if (ps->p < ps->end && *ps->p == ',') {
      ps->p++;
      skip_ws(ps);
      if (ps->p < ps->end && *ps->p == close) {
        fail_at(ps, ps->p, "a trailing comma before '%c' is not allowed", close);
        break;
      }
      continue;
    }
    if (ps->p < ps->end && *ps->p == close) {
      ps->p++;
      ps->depth--;
      return c;
    }
    char what[32];
    describe(what, ps->p, ps->end);
    if (ps->p >= ps->end)
      fail_at(ps, open, "this %s is never closed with '%c'", object ? "object" : "array", close);
    else
      fail_at(ps, ps->p, "expected ',' or '%c', found %s", close, what);
    break;
  }
  rs_json_free(c);
  return NULL;
}

static bool literal(parser *ps, const char *word) {
  size_t n = strlen(word);
  if ((size_t)(ps->end - ps->p) >= n && !memcmp(ps->p, word, n)) {
    ps->p += n;
    return true;
  }
  return false;
}

static rs_json *parse_value(parser *ps) {
  skip_ws(ps);
  if (ps->p >= ps->end) {
    fail_at(ps, ps->p, "unexpected end of the input: a value is missing");
    return NULL;
  }
  char c = *ps->p;
  if (c == '{')
    return parse_container(ps, true);
  if (c == '[')
    return parse_container(ps, false);
  if (c == '"')
    return parse_string(ps);
  if (c == '-' || is_digit(c))
    return parse_number(ps);
  rs_json *v;
  if (literal(ps, "true")) {
    if ((v = node(ps, RS_JSON_BOOL)))
      v->u.b = true;
    return v;
  }
  if (literal(ps, "false"))
    return node(ps, RS_JSON_BOOL);
  if (literal(ps, "null"))
    return node(ps, RS_JSON_NULL);
  char what[32];
  describe(what, ps->p, ps->end);
  fail_at(ps, ps->p,
          "expected a value (object, array, string, number, true, false or null), found %s", what);
  return NULL;
}

rs_json *rs_json_parse(const char *text, size_t len, rs_error *err) {
  parser ps = {
      text ? text : "", text ? text : "", (text ? text : "") + (text ? len : 0), 0, false, err};
  rs_error_clear(err);
  rs_json *v = parse_value(&ps);
  if (!v)
    return NULL;
  skip_ws(&ps);
  if (ps.p < ps.end) {
    fail_at(&ps, ps.p, "unexpected text after the JSON value");
    rs_json_free(v);
    return NULL;
  }
  return v;
}

void rs_json_free(rs_json *v) {
  if (!v)
    return;
  if (v->type == RS_JSON_STRING) {
    free(v->u.str.s);
  } else if (v->type == RS_JSON_ARRAY || v->type == RS_JSON_OBJECT) {
    for (size_t i = 0; i < v->u.c.n; i++) {
      rs_json_free(v->u.c.items[i]);
      if (v->u.c.keys)
        free(v->u.c.keys[i]);
    }
    free(v->u.c.items);
    free(v->u.c.keys);
  }
  free(v);
}

rs_json_type rs_json_type_of(const rs_json *v) { return v ? v->type : RS_JSON_NULL; }

const char *rs_json_type_name(rs_json_type t) {
  switch (t) {
  case RS_JSON_NULL: return "null";
  case RS_JSON_BOOL: return "boolean";
  case RS_JSON_NUMBER: return "number";
  case RS_JSON_STRING: return "string";
  case RS_JSON_ARRAY: return "array";
  case RS_JSON_OBJECT: return "object";
  }
  return "value";
}

const rs_json *rs_json_get(const rs_json *v, const char *key) {
  if (!v || v->type != RS_JSON_OBJECT || !key)
    return NULL;
  for (size_t i = 0; i < v->u.c.n; i++)
    if (!strcmp(v->u.c.keys[i], key))
      return v->u.c.items[i];
  return NULL;
}

const rs_json *rs_json_at(const rs_json *v, size_t i) {
  if (!v || (v->type != RS_JSON_ARRAY && v->type != RS_JSON_OBJECT) || i >= v->u.c.n)
    return NULL;
  return v->u.c.items[i];
}

const char *rs_json_key_at(const rs_json *v, size_t i) {
  if (!v || v->type != RS_JSON_OBJECT || i >= v->u.c.n)
    return NULL;
  return v->u.c.keys[i];
}

size_t rs_json_count(const rs_json *v) {
  if (!v || (v->type != RS_JSON_ARRAY && v->type != RS_JSON_OBJECT))
    return 0;
  return v->u.c.n;
}

bool rs_json_number(const rs_json *v, double *out) {
  if (!v || v->type != RS_JSON_NUMBER)
    return false;
  *out = v->u.num;
  return true;
}

bool rs_json_bool(const rs_json *v, bool *out) {
  if (!v || v->type != RS_JSON_BOOL)
    return false;
  *out = v->u.b;
  return true;
}

const char *rs_json_string(const rs_json *v, size_t *len) {
  if (!v || v->type != RS_JSON_STRING)
    return NULL;
  if (len)
    *len = v->u.str.len;
  return v->u.str.s;
}

bool rs_json_numbers(const rs_json *v, double *out, size_t n) {
  if (!v || v->type != RS_JSON_ARRAY || v->u.c.n != n)
    return false;
  for (size_t i = 0; i < n; i++)
    if (!rs_json_number(v->u.c.items[i], &out[i]))
      return false;
  return true;
}
