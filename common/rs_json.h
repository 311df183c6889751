/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rs_json: a small JSON (RFC 8259) writer and reader for calibration files,
 * settings and reports. No I/O: the writer appends to an rs_strbuf, the
 * reader parses text in memory.
 *
 * Numbers are written in the C locale with the fewest digits that read back
 * as the same double, so a value survives a write and a read exactly.
 * JSON has no NaN or infinity: the writer writes null for them.
 *
 * The reader builds a tree (DOM). It accepts exactly one JSON value with
 * blanks around it and rejects anything else: trailing text, comments,
 * trailing commas, single quotes, leading zeros, NaN, invalid UTF-8,
 * control characters inside strings, a key repeated in one object, and
 * nesting deeper than RS_JSON_MAX_DEPTH. Errors give the line and column
 * (1-based, columns count bytes).
 */
#pragma once

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "rs_error.h"
#include "rs_strbuf.h"

#define RS_JSON_MAX_DEPTH 64

/* ---- writing ------------------------------------------------------------ */

typedef struct {
  rs_strbuf *out;
  bool pretty; /* newlines and two-space indents */
  int depth;
  /* per open container: 'o' object, 'a' array; whether it has members; whether
   * it is printed on one line; whether a key is waiting for its value */
  char kind[RS_JSON_MAX_DEPTH];
  bool has_items[RS_JSON_MAX_DEPTH];
  bool inline_[RS_JSON_MAX_DEPTH];
  bool after_key;
  bool done;   /* the top-level value is complete */
  bool misuse; /* a call out of order (value without key, unbalanced end...) */
} rs_json_writer;

void rs_json_writer_init(rs_json_writer *w, rs_strbuf *out, bool pretty);

void rs_json_begin_object(rs_json_writer *w);
void rs_json_end_object(rs_json_writer *w);
void rs_json_begin_array(rs_json_writer *w);
/* An array printed on one line even when pretty (a vector, a matrix row). */
void rs_json_begin_array_inline(rs_json_writer *w);
void rs_json_end_array(rs_json_writer *w);
/* Inside an object: the key of the next value. */
void rs_json_key(rs_json_writer *w, const char *key);

void rs_json_write_number(rs_json_writer *w, double v); /* null when not finite */
void rs_json_write_int(rs_json_writer *w, int64_t v);
void rs_json_write_string(rs_json_writer *w, const char *s); /* UTF-8, escaped */
void rs_json_write_bool(rs_json_writer *w, bool v);
void rs_json_write_null(rs_json_writer *w);
/* A string, or null when s is NULL (an optional text). */
void rs_json_write_string_or_null(rs_json_writer *w, const char *s);
/* An inline array of n numbers. */
void rs_json_write_numbers(rs_json_writer *w, const double *v, size_t n);

/* True when exactly one complete value was written with every call in
 * order and no allocation failed; adds a final newline when pretty. */
bool rs_json_writer_finish(rs_json_writer *w);

/* ---- reading ------------------------------------------------------------ */

typedef enum {
  RS_JSON_NULL,
  RS_JSON_BOOL,
  RS_JSON_NUMBER,
  RS_JSON_STRING,
  RS_JSON_ARRAY,
  RS_JSON_OBJECT
} rs_json_type;

typedef struct rs_json rs_json;

/* Parse len bytes of text. Returns the tree (free with rs_json_free) or
 * NULL with err filled: code RS_ERR_SYNTAX (RS_ERR_NO_MEMORY, RS_ERR_INVALID
 * for nesting too deep), line and column 1-based, and the message
 * "line 3, column 7: expected ',' or '}'". */
rs_json *rs_json_parse(const char *text, size_t len, rs_error *err);
void rs_json_free(rs_json *v);

/* Every lookup below accepts NULL and then returns NULL / false, so chains
 * like rs_json_get(rs_json_get(root, "a"), "b") need no checks between. */
rs_json_type rs_json_type_of(const rs_json *v); /* RS_JSON_NULL for NULL */
const char *rs_json_type_name(rs_json_type t);  /* "object", "number"... */
/* Object member by key, or NULL (also when v is not an object). */
const rs_json *rs_json_get(const rs_json *v, const char *key);
/* Element i of an array, or value of member i of an object, or NULL. */
const rs_json *rs_json_at(const rs_json *v, size_t i);
/* Key of member i of an object, or NULL. */
const char *rs_json_key_at(const rs_json *v, size_t i);
/* Elements of an array / members of an object; 0 for anything else. */
size_t rs_json_count(const rs_json *v);

bool rs_json_number(const rs_json *v, double *out);
bool rs_json_bool(const rs_json *v, bool *out);
/* The decoded UTF-8 text of a string (may contain NULs: see len), or NULL. */
const char *rs_json_string(const rs_json *v, size_t *len);
/* An array of exactly n numbers into out[n]. */
bool rs_json_numbers(const rs_json *v, double *out, size_t n);
