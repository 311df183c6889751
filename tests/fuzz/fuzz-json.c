/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * libFuzzer harness for the JSON reader and writer (common/rs_json). The
 * reader must refuse with a line and column or give a tree; a tree
 * written back (compact and pretty) must read again to the same tree:
 * same types, keys in order, numbers to the bit, strings to the byte.
 */
#include "fuzz-common.h"
#include "rs_json.h"

/* a \u0000 escape anywhere: keys are C strings, so such a tree cannot be
 * written back as it was (strings keep their length, keys do not) */
static int has_nul_escape(const uint8_t *data, size_t size) {
  for (size_t i = 0; i + 5 < size; i++)
    if (data[i] == '\\' && data[i + 1] == 'u' && !memcmp(data + i + 2, "0000", 4))
      return 1;
  return 0;
}

static void write_tree(rs_json_writer *w, const rs_json *v) {
  switch (rs_json_type_of(v)) {
  case RS_JSON_NULL: rs_json_write_null(w); break;
  case RS_JSON_BOOL: {
    bool b = false;
    FUZZ_CHECK(rs_json_bool(v, &b));
    rs_json_write_bool(w, b);
    break;
  }
  case RS_JSON_NUMBER: {
    double d = 0;
    FUZZ_CHECK(rs_json_number(v, &d));
    FUZZ_CHECK(isfinite(d));
    rs_json_write_number(w, d);
    break;
  }
  case RS_JSON_STRING: rs_json_write_string(w, rs_json_string(v, NULL)); break;
  case RS_JSON_ARRAY:
    rs_json_begin_array(w);
    for (size_t i = 0; i < rs_json_count(v); i++)
      write_tree(w, rs_json_at(v, i));
    rs_json_end_array(w);
    break;
  case RS_JSON_OBJECT:
    rs_json_begin_object(w);
    for (size_t i = 0; i < rs_json_count(v); i++) {
      rs_json_key(w, rs_json_key_at(v, i));
      write_tree(w, rs_json_at(v, i));
    }
    rs_json_end_object(w);
    break;
  }
}

static int same_tree(const rs_json *a, const rs_json *b) {
  rs_json_type t = rs_json_type_of(a);
  if (t != rs_json_type_of(b))
    return 0;
  switch (t) {
  case RS_JSON_NULL: return 1;
  case RS_JSON_BOOL: {
    bool x = false, y = false;
    rs_json_bool(a, &x);
    rs_json_bool(b, &y);
    return x == y;
  }
  case RS_JSON_NUMBER: {
    double x = 0, y = 0;
    rs_json_number(a, &x);
    rs_json_number(b, &y);
    return memcmp(&x, &y, sizeof x) == 0;
  }
  case RS_JSON_STRING: {
    size_t la = 0, lb = 0;
    const char *x = rs_json_string(a, &la), *y = rs_json_string(b, &lb);
    return la == lb && memcmp(x, y, la) == 0;
  }
  case RS_JSON_ARRAY:
  case RS_JSON_OBJECT:
    if (rs_json_count(a) != rs_json_count(b))
      return 0;
    for (size_t i = 0; i < rs_json_count(a); i++) {
      if (t == RS_JSON_OBJECT && strcmp(rs_json_key_at(a, i), rs_json_key_at(b, i)) != 0)
        return 0;
      if (!same_tree(rs_json_at(a, i), rs_json_at(b, i)))
        return 0;
    }
    return 1;
  }
  return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  char *text = fuzz_exact(data, size);
  rs_error e;
  memset(&e, 0, sizeof e);
  rs_json *root = rs_json_parse(text, size, &e);
  free(text);
  if (!root) {
    FUZZ_CHECK(e.message[0] != '\0' && e.line >= 1 && e.column >= 1);
    return 0;
  }
  /* lookups by every key find the member of that key */
  for (size_t i = 0; i < rs_json_count(root); i++) {
    const char *k = rs_json_key_at(root, i);
    if (k)
      FUZZ_CHECK(rs_json_get(root, k) == rs_json_at(root, i));
  }
  FUZZ_CHECK(rs_json_at(root, rs_json_count(root)) == NULL);
  if (!has_nul_escape(data, size)) {
    for (int pretty = 0; pretty < 2; pretty++) {
      rs_strbuf out = RS_STRBUF_INIT;
      rs_json_writer w;
      rs_json_writer_init(&w, &out, pretty);
      write_tree(&w, root);
      FUZZ_CHECK(rs_json_writer_finish(&w));
      rs_error e2;
      rs_json *again = rs_json_parse(rs_strbuf_str(&out), out.len, &e2);
      if (!again)
        fprintf(stderr, "written back:\n%s\nerror: %s\n", rs_strbuf_str(&out), e2.message);
      FUZZ_CHECK(again != NULL);
      FUZZ_CHECK(same_tree(root, again));
      rs_json_free(again);
      rs_strbuf_free(&out);
    }
  }
  rs_json_free(root);
  return 0;
}
