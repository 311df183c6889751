/* SPDX-License-Identifier: GPL-3.0-or-later */
/* CSV by header name: reading strictly, streaming, writing, round trips. */
#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "rs_csv.h"

static const rs_csv_column MAG[] = {
    {"mx", RS_CSV_REQUIRED}, {"my", RS_CSV_REQUIRED}, {"mz", RS_CSV_REQUIRED}, {"t", 0}};

static rs_error load_fails(const char *text, const rs_csv_column *cols, size_t n) {
  rs_csv_table t;
  rs_error e;
  memset(&e, 0, sizeof e);
  CHECK(!rs_csv_load_text(text, strlen(text), cols, n, &t, &e));
  CHECK(t.nrows == 0 && t.v == NULL);
  rs_csv_table_free(&t);
  return e;
}

static void test_by_name(void) {
  const char *text = "# recorded by hand\n"
                     "\n"
                     "extra,mz,my,mx\n"
                     "a,3,2,1\n"
                     "  # a comment between rows\n"
                     "b, -6.5 ,5e-1,  4\n";
  rs_csv_table t;
  rs_error e;
  CHECK(rs_csv_load_text(text, strlen(text), MAG, 4, &t, &e));
  CHECK(t.nrows == 2 && t.ncols == 4);
  CHECK(rs_csv_at(&t, 0, 0) == 1 && rs_csv_at(&t, 0, 1) == 2 && rs_csv_at(&t, 0, 2) == 3);
  CHECK(rs_csv_at(&t, 1, 0) == 4 && rs_csv_at(&t, 1, 1) == 0.5 && rs_csv_at(&t, 1, 2) == -6.5);
  CHECK(isnan(rs_csv_at(&t, 0, 3)) && !t.present[3] && t.present[0]);
  CHECK(t.line[0] == 4 && t.line[1] == 6);
  rs_csv_table_free(&t);
}

static void test_errors(void) {
  rs_error e = load_fails("t,mx,my\n0,1,2\n", MAG, 4);
  CHECK_HAS(e.message, "'mz' is missing");
  CHECK_HAS(e.message, "t, mx, my");
  CHECK(e.line == 1);
  CHECK_STR(e.field, "mz");

  e = load_fails("mx,my,mz\n1,2,3\n4,abc,6\n", MAG, 4);
  CHECK(e.line == 3);
  CHECK_STR(e.field, "my");
  CHECK_HAS(e.message, "line 3, column 'my'");
  CHECK_HAS(e.message, "'abc' is not a number");

  const char *bad[] = {"nan", "NaN", "inf", "-Infinity", "0x10", "1.2.3",
                       "1e",  "--1", "1 2", ".",         "e5",   "1,5x"};
  for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
    char text[128];
    snprintf(text, sizeof text, "mx,my,mz\r\n1,2,3\r\n%s,2,3\r\n", bad[i]);
    e = load_fails(text, MAG, 4);
    CHECK(e.line == 3);
    /* "1,5x" shifts the fields: that is a field-count error, the rest are bad numbers */
    if (strchr(bad[i], ','))
      CHECK_HAS(e.message, "4 fields but the header has 3");
    else
      CHECK_HAS(e.message, "column 'mx'");
  }
  e = load_fails("mx,my,mz\n1,2,1e999\n", MAG, 4);
  CHECK_HAS(e.message, "too large");
  e = load_fails("mx,my,mz\n1,,3\n", MAG, 4);
  CHECK_HAS(e.message, "line 2, column 'my': the field is empty");
  e = load_fails("mx,my,mz\n1,2\n", MAG, 4);
  CHECK_HAS(e.message, "line 2, column 'mz'");
  CHECK_HAS(e.message, "2 fields but the header has 3");
  e = load_fails("mx,my,mz,mx\n1,2,3,4\n", MAG, 4);
  CHECK_HAS(e.message, "twice");
  e = load_fails("", MAG, 4);
  CHECK_HAS(e.message, "empty");
  e = load_fails("# only a comment\n\n", MAG, 4);
  CHECK_HAS(e.message, "empty");
  e = load_fails("mx,my,mz\n\"1,2,3\n", MAG, 4);
  CHECK_HAS(e.message, "closing quote");
  e = load_fails("mx,my,mz\n\"1\"x,2,3\n", MAG, 4);
  CHECK_HAS(e.message, "after its closing quote");

  /* an empty field is accepted where the caller allows it */
  const rs_csv_column opt[] = {{"a", RS_CSV_REQUIRED}, {"b", RS_CSV_EMPTY_OK}};
  rs_csv_table t;
  CHECK(rs_csv_load_text("a,b\n1,\n2,3\n", 11, opt, 2, &t, &e));
  CHECK(t.nrows == 2 && isnan(rs_csv_at(&t, 0, 1)) && rs_csv_at(&t, 1, 1) == 3);
  rs_csv_table_free(&t);
}

static void test_quotes_bom_text(void) {
  const char *text = "\xEF\xBB\xBF\"mx\",my,\"m z\",label\r\n"
                     "\"1\", 2 ,3,\"hello, \"\"world\"\"\"\r\n";
  const rs_csv_column cols[] = {{"mx", RS_CSV_REQUIRED},
                                {"my", RS_CSV_REQUIRED},
                                {"m z", RS_CSV_REQUIRED},
                                {"label", RS_CSV_TEXT}};
  rs_error e;
  rs_csv_reader *r = rs_csv_open_text(text, strlen(text), cols, 4, &e);
  CHECK(r);
  CHECK(rs_csv_header_count(r) == 4);
  CHECK_STR(rs_csv_header_name(r, 0), "mx");
  double v[4];
  CHECK(rs_csv_next(r, v, &e) == 1);
  CHECK(v[0] == 1 && v[1] == 2 && v[2] == 3 && isnan(v[3]));
  CHECK_STR(rs_csv_text(r, 3), "hello, \"world\"");
  CHECK(rs_csv_line(r) == 2);
  CHECK(rs_csv_next(r, v, &e) == 0);
  rs_csv_close(r);
}

/* A source that hands out one byte at a time, then optionally fails. */
typedef struct {
  const char *s;
  size_t pos, len, fail_at;
} trickle;

static size_t trickle_read(void *ctx, char *buf, size_t cap) {
  trickle *t = ctx;
  if (t->pos >= t->fail_at)
    return RS_CSV_READ_FAILED;
  if (t->pos >= t->len || cap == 0)
    return 0;
  buf[0] = t->s[t->pos++];
  return 1;
}

/* A generated source: a header, then n rows, never held in memory. */
typedef struct {
  unsigned long row, n;
  char pending[64];
  size_t plen, ppos;
} generated;

static size_t gen_read(void *ctx, char *buf, size_t cap) {
  generated *g = ctx;
  size_t out = 0;
  while (out < cap) {
    if (g->ppos == g->plen) {
      if (g->row > g->n)
        break;
      int k = g->row == 0 ? snprintf(g->pending, sizeof g->pending, "t,mx,my,mz\n")
                          : snprintf(g->pending, sizeof g->pending, "%lu,%lu.5,-%lu,1e-3\n", g->row,
                                     g->row, g->row);
      g->plen = (size_t)k;
      g->ppos = 0;
      g->row++;
    }
    buf[out++] = g->pending[g->ppos++];
  }
  return out;
}

static void test_streaming(void) {
  const char *text = "mx,my,mz\n1,2,3\n4,5,6\n7,8,9";
  trickle src = {text, 0, strlen(text), (size_t)-1};
  rs_error e;
  rs_csv_reader *r = rs_csv_open(trickle_read, &src, MAG, 4, &e);
  CHECK(r);
  double v[4];
  int rows = 0;
  while (rs_csv_next(r, v, &e) == 1) {
    rows++;
    CHECK(v[0] == 3 * rows - 2 && v[2] == 3 * rows);
  }
  CHECK(rows == 3); /* the last line has no newline */
  rs_csv_close(r);

  trickle failing = {text, 0, strlen(text), 18};
  r = rs_csv_open(trickle_read, &failing, MAG, 4, &e);
  CHECK(r);
  CHECK(rs_csv_next(r, v, &e) == 1);
  CHECK(rs_csv_next(r, v, &e) == -1);
  CHECK_HAS(e.message, "could not be read");
  CHECK(rs_csv_next(r, v, &e) == -1); /* stays failed */
  rs_csv_close(r);

  generated g = {0, 200000, "", 0, 0};
  r = rs_csv_open(gen_read, &g, MAG, 4, &e);
  CHECK(r);
  unsigned long n = 0;
  int got;
  while ((got = rs_csv_next(r, v, &e)) == 1) {
    n++;
    CHECK(v[3] == (double)n && v[0] == (double)n + 0.5 && v[1] == -(double)n && v[2] == 1e-3);
  }
  CHECK(got == 0 && n == 200000);
  rs_csv_close(r);
}

static void test_writer_roundtrip(void) {
  rs_strbuf b = RS_STRBUF_INIT;
  rs_csv_writer w;
  rs_csv_writer_init(&w, &b);
  const char *names[] = {"t", "heading_deg", "note, with comma"};
  rs_csv_write_header(&w, names, 3);
  double row[3] = {0.1, 359.99999999, 1.0 / 3.0};
  rs_csv_write_row(&w, row, 3);
  double row2[3] = {-0.0, NAN, 1e-20};
  rs_csv_write_row(&w, row2, 3);
  CHECK_STR(rs_strbuf_str(&b), "t,heading_deg,\"note, with comma\"\n"
                               "0.1,360,0.333333333\n"
                               "-0,,1e-20\n");
  /* what the writer wrote, the reader reads back */
  const rs_csv_column cols[] = {{"t", RS_CSV_REQUIRED},
                                {"heading_deg", RS_CSV_EMPTY_OK},
                                {"note, with comma", RS_CSV_REQUIRED}};
  rs_csv_table t;
  rs_error e;
  CHECK(rs_csv_load_text(b.data, b.len, cols, 3, &t, &e));
  CHECK(t.nrows == 2 && rs_csv_at(&t, 0, 1) == 360 && isnan(rs_csv_at(&t, 1, 1)));
  CHECK(rs_csv_at(&t, 1, 2) == 1e-20);
  rs_csv_table_free(&t);

  /* 17 digits round-trip every double exactly */
  rs_strbuf_clear(&b);
  w.digits = 17;
  test_rng rng = {42};
  const char *one[] = {"v"};
  rs_csv_write_header(&w, one, 1);
  double vals[500];
  for (int i = 0; i < 500; i++) {
    vals[i] = (test_uniform(&rng) - 0.5) * pow(10, (int)(test_uniform(&rng) * 40) - 20);
    rs_csv_write_row(&w, &vals[i], 1);
  }
  const rs_csv_column vc[] = {{"v", RS_CSV_REQUIRED}};
  CHECK(rs_csv_load_text(b.data, b.len, vc, 1, &t, &e));
  CHECK(t.nrows == 500);
  for (int i = 0; i < 500; i++)
    CHECK(rs_csv_at(&t, (size_t)i, 0) == vals[i]);
  rs_csv_table_free(&t);
  rs_strbuf_free(&b);
}

static void test_locale(void) {
  /* a comma-decimal locale must not change what the files mean */
  const char *names[] = {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "ru_RU.UTF-8"};
  const char *got = NULL;
  for (size_t i = 0; i < 4 && !got; i++)
    got = setlocale(LC_NUMERIC, names[i]);
  if (!got) {
    /* the locale test in meson builds one and sets this */
    CHECK(!getenv("RS_TEST_NEED_LOCALE"));
    printf("no comma-decimal locale installed: the locale case is covered only in C\n");
    return;
  }
  printf("checking under the %s locale\n", got);
  rs_csv_table t;
  rs_error e;
  CHECK(rs_csv_load_text("mx,my,mz\n1.5,2,3\n", 17, MAG, 4, &t, &e));
  CHECK(rs_csv_at(&t, 0, 0) == 1.5);
  rs_csv_table_free(&t);
  rs_strbuf b = RS_STRBUF_INIT;
  rs_csv_writer w;
  rs_csv_writer_init(&w, &b);
  double v = 2.25;
  rs_csv_write_row(&w, &v, 1);
  CHECK_STR(rs_strbuf_str(&b), "2.25\n");
  rs_strbuf_free(&b);
  setlocale(LC_NUMERIC, "C");
}

/* A wanted column may list alternative names (a unit-suffixed export). */
static void test_alternatives(void) {
  const rs_csv_column cols[] = {{"t|t_s", RS_CSV_REQUIRED}, {"ax|ax_m_s2", RS_CSV_REQUIRED}};
  rs_csv_table t;
  rs_error e;
  CHECK(rs_csv_load_text("ax_m_s2,t_s\n-9.8,0.5\n", 20, cols, 2, &t, &e));
  CHECK(rs_csv_at(&t, 0, 0) == 0.5 && rs_csv_at(&t, 0, 1) == -9.8);
  rs_csv_table_free(&t);
  CHECK(rs_csv_load_text("t,ax\n1,2\n", 9, cols, 2, &t, &e));
  CHECK(rs_csv_at(&t, 0, 1) == 2);
  rs_csv_table_free(&t);
  /* missing: the message names the first name and the others */
  CHECK(!rs_csv_load_text("t,ay\n1,2\n", 9, cols, 2, &t, &e));
  CHECK(strstr(e.message, "'ax' (or ax_m_s2)") && !strcmp(e.field, "ax"));
  rs_csv_table_free(&t);
  /* both spellings at once is ambiguous */
  CHECK(!rs_csv_load_text("t,ax,ax_m_s2\n1,2,3\n", 19, cols, 2, &t, &e));
  CHECK(strstr(e.message, "twice"));
  rs_csv_table_free(&t);
  /* a bad field names the column as the file spells it */
  CHECK(!rs_csv_load_text("t_s,ax_m_s2\n1,x\n", 17, cols, 2, &t, &e));
  CHECK(strstr(e.message, "ax_m_s2") && e.line == 2);
  rs_csv_table_free(&t);
}

int main(void) {
  test_alternatives();
  test_by_name();
  test_errors();
  test_quotes_bom_text();
  test_streaming();
  test_writer_roundtrip();
  test_locale();
  printf("csv: all checks passed\n");
  return 0;
}
