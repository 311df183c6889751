/* SPDX-License-Identifier: GPL-3.0-or-later */
/* JSON: the writer's output, exact number round trips, the reader's
 * lookups and its refusals with line and column. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "rs_json.h"

static void write_sample(rs_json_writer *w) {
  rs_json_begin_object(w);
  rs_json_key(w, "method");
  rs_json_write_string(w, "ellipsoid");
  rs_json_key(w, "offset");
  double off[3] = {1.5, -2, 0.1};
  rs_json_write_numbers(w, off, 3);
  rs_json_key(w, "matrix");
  rs_json_begin_array(w);
  for (int i = 0; i < 2; i++) {
    double row[2] = {i == 0 ? 1 : 0, i == 1 ? 1 : 0};
    rs_json_write_numbers(w, row, 2);
  }
  rs_json_end_array(w);
  rs_json_key(w, "accepted");
  rs_json_write_bool(w, false);
  rs_json_key(w, "reasons");
  rs_json_begin_array(w);
  rs_json_end_array(w);
  rs_json_key(w, "n");
  rs_json_write_int(w, -42);
  rs_json_key(w, "bad");
  rs_json_write_number(w, NAN);
  rs_json_key(w, "empty");
  rs_json_begin_object(w);
  rs_json_end_object(w);
  rs_json_end_object(w);
}

static void test_optional_string(void) {
  rs_strbuf b = RS_STRBUF_INIT;
  rs_json_writer w;
  rs_json_writer_init(&w, &b, false);
  rs_json_begin_array(&w);
  rs_json_write_string_or_null(&w, "port");
  rs_json_write_string_or_null(&w, NULL);
  rs_json_write_string_or_null(&w, "");
  rs_json_end_array(&w);
  CHECK(rs_json_writer_finish(&w));
  CHECK_STR(rs_strbuf_str(&b), "[\"port\",null,\"\"]");
  rs_strbuf_free(&b);
}

static void test_writer(void) {
  rs_strbuf b = RS_STRBUF_INIT;
  rs_json_writer w;
  rs_json_writer_init(&w, &b, false);
  write_sample(&w);
  CHECK(rs_json_writer_finish(&w));
  CHECK_STR(rs_strbuf_str(&b), "{\"method\":\"ellipsoid\",\"offset\":[1.5,-2,0.1],"
                               "\"matrix\":[[1,0],[0,1]],\"accepted\":false,\"reasons\":[],"
                               "\"n\":-42,\"bad\":null,\"empty\":{}}");
  rs_strbuf_clear(&b);
  rs_json_writer_init(&w, &b, true);
  write_sample(&w);
  CHECK(rs_json_writer_finish(&w));
  CHECK_STR(rs_strbuf_str(&b), "{\n"
                               "  \"method\": \"ellipsoid\",\n"
                               "  \"offset\": [1.5, -2, 0.1],\n"
                               "  \"matrix\": [\n"
                               "    [1, 0],\n"
                               "    [0, 1]\n"
                               "  ],\n"
                               "  \"accepted\": false,\n"
                               "  \"reasons\": [],\n"
                               "  \"n\": -42,\n"
                               "  \"bad\": null,\n"
                               "  \"empty\": {}\n"
                               "}\n");

  /* calls out of order are caught, not written into broken JSON silently */
  rs_strbuf_clear(&b);
  rs_json_writer_init(&w, &b, false);
  rs_json_begin_object(&w);
  rs_json_write_number(&w, 1); /* no key */
  rs_json_end_object(&w);
  CHECK(!rs_json_writer_finish(&w));
  rs_json_writer_init(&w, &b, false);
  rs_json_begin_array(&w);
  rs_json_end_object(&w); /* wrong closer */
  CHECK(!rs_json_writer_finish(&w));
  rs_json_writer_init(&w, &b, false);
  rs_json_begin_array(&w);
  CHECK(!rs_json_writer_finish(&w)); /* unclosed */
  rs_json_writer_init(&w, &b, false);
  rs_json_write_number(&w, 1);
  rs_json_write_number(&w, 2); /* two top-level values */
  CHECK(!rs_json_writer_finish(&w));
  rs_strbuf_free(&b);
}

static rs_json *parse(const char *s) {
  rs_error e;
  rs_json *v = rs_json_parse(s, strlen(s), &e);
  if (!v)
    fprintf(stderr, "unexpected parse error: %s\n", e.message);
  CHECK(v);
  return v;
}

static void test_roundtrip(void) {
  /* doubles survive exactly, strings with every kind of escape too */
  test_rng rng = {7};
  rs_strbuf b = RS_STRBUF_INIT;
  rs_json_writer w;
  rs_json_writer_init(&w, &b, true);
  rs_json_begin_array(&w);
  double v[2000];
  for (int i = 0; i < 2000; i++) {
    union {
      unsigned long long u;
      double d;
    } x;
    do
      x.u = test_next(&rng);
    while (!isfinite(x.d));
    v[i] = i < 1000 ? x.d : (test_uniform(&rng) - 0.5) * 100;
    rs_json_write_number(&w, v[i]);
  }
  const char *s = "tab\there \"quoted\" back\\slash \x01 nul-free \xC3\xA9 \xF0\x9F\x98\x80 /";
  rs_json_write_string(&w, s);
  rs_json_write_string(&w, "broken \xC3 utf8");
  rs_json_end_array(&w);
  CHECK(rs_json_writer_finish(&w));
  rs_json *root = parse(b.data);
  CHECK(rs_json_type_of(root) == RS_JSON_ARRAY && rs_json_count(root) == 2002);
  for (int i = 0; i < 2000; i++) {
    double d = 0;
    CHECK(rs_json_number(rs_json_at(root, (size_t)i), &d));
    CHECK(memcmp(&d, &v[i], sizeof d) == 0);
  }
  size_t len = 0;
  CHECK_STR(rs_json_string(rs_json_at(root, 2000), &len), s);
  CHECK(len == strlen(s));
  CHECK_STR(rs_json_string(rs_json_at(root, 2001), NULL), "broken \xEF\xBF\xBD utf8");
  rs_json_free(root);
  rs_strbuf_free(&b);
}

static void test_reader(void) {
  rs_json *v = parse(" {\"offset\": [1, 2.5e1, -3E-1], \"a\": {\"b\": [true, null]},\n"
                     "  \"s\": \"\\u00e9\\ud83d\\ude00\\n\", \"z\": -0, \"nul\": \"a\\u0000b\"} ");
  double off[3];
  CHECK(rs_json_numbers(rs_json_get(v, "offset"), off, 3));
  CHECK(off[0] == 1 && off[1] == 25 && off[2] == -0.3);
  CHECK(!rs_json_numbers(rs_json_get(v, "offset"), off, 2));
  bool flag = false;
  CHECK(rs_json_bool(rs_json_at(rs_json_get(rs_json_get(v, "a"), "b"), 0), &flag) && flag);
  CHECK(rs_json_type_of(rs_json_at(rs_json_get(rs_json_get(v, "a"), "b"), 1)) == RS_JSON_NULL);
  CHECK(rs_json_at(rs_json_get(rs_json_get(v, "a"), "b"), 2) == NULL);
  CHECK(rs_json_get(v, "missing") == NULL);
  CHECK(rs_json_get(rs_json_get(v, "missing"), "deeper") == NULL);
  CHECK_STR(rs_json_string(rs_json_get(v, "s"), NULL), "\xC3\xA9\xF0\x9F\x98\x80\n");
  size_t len = 0;
  const char *nul = rs_json_string(rs_json_get(v, "nul"), &len);
  CHECK(len == 3 && nul[1] == '\0' && nul[2] == 'b');
  CHECK(rs_json_count(v) == 5);
  CHECK_STR(rs_json_key_at(v, 2), "s");
  double z = 1;
  CHECK(rs_json_number(rs_json_get(v, "z"), &z) && z == 0 && signbit(z));
  CHECK(!rs_json_number(rs_json_get(v, "s"), &z));
  CHECK_STR(rs_json_type_name(rs_json_type_of(rs_json_get(v, "a"))), "object");
  rs_json_free(v);
}

static void refuse(const char *text, unsigned line, unsigned col, const char *says) {
  rs_error e;
  rs_json *v = rs_json_parse(text, strlen(text), &e);
  if (v)
    fprintf(stderr, "accepted what it should refuse: %s\n", text);
  CHECK(v == NULL);
  if (e.line != line || e.column != col)
    fprintf(stderr, "'%s': %s (expected line %u column %u)\n", text, e.message, line, col);
  CHECK(e.line == line && e.column == col);
  CHECK_HAS(e.message, says);
}

static void test_refusals(void) {
  refuse("", 1, 1, "end of the input");
  refuse("{} x", 1, 4, "unexpected text after");
  refuse("[1, 2,]", 1, 7, "trailing comma");
  refuse("{\"a\": 1,}", 1, 9, "trailing comma");
  refuse("[01]", 1, 2, "leading zeros");
  refuse("[NaN]", 1, 2, "expected a value");
  refuse("[1.]", 1, 4, "decimal point");
  refuse("[.5]", 1, 2, "expected a value");
  refuse("[-]", 1, 3, "digit must follow '-'");
  refuse("[1e]", 1, 4, "exponent");
  refuse("[1e400]", 1, 2, "out of range");
  refuse("{\n  \"a\": 1\n  \"b\": 2\n}", 3, 3, "expected ',' or '}'");
  refuse("{'a': 1}", 1, 2, "double quotes");
  refuse("// c\n{}", 1, 1, "expected a value");
  refuse("{\"a\": 1, \"a\": 2}", 1, 10, "appears twice");
  refuse("[\"a\tb\"]", 1, 4, "control character");
  refuse("[\"\\x\"]", 1, 3, "unknown escape");
  refuse("[\"\\ud800\"]", 1, 3, "high surrogate");
  refuse("[\"\\udc00\"]", 1, 3, "low surrogate");
  refuse("[\"\\u12g4\"]", 1, 7, "hex digits");
  refuse("[\"\xC3(\"]", 1, 3, "invalid UTF-8");
  refuse("[\"\xED\xA0\x80\"]", 1, 3, "invalid UTF-8"); /* an encoded surrogate */
  refuse("[\"abc", 1, 2, "no closing quote");
  refuse("[1, 2", 1, 1, "never closed");
  refuse("tru", 1, 1, "expected a value");
  refuse("{\"a\" 1}", 1, 6, "expected ':'");

  /* the depth limit: 64 levels parse, 65 do not */
  char deep[200];
  memset(deep, '[', 64);
  memset(deep + 64, ']', 64);
  deep[128] = '\0';
  rs_json_free(parse(deep));
  memset(deep, '[', 65);
  memset(deep + 65, ']', 65);
  deep[130] = '\0';
  refuse(deep, 1, 65, "deeper than 64");
  /* an embedded NUL byte is not JSON */
  rs_error e;
  CHECK(rs_json_parse("[1]\0", 4, &e) == NULL);
}

int main(void) {
  test_writer();
  test_optional_string();
  test_roundtrip();
  test_reader();
  test_refusals();
  printf("json: all checks passed\n");
  return 0;
}
