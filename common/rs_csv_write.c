/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rs_csv: the writer (rs_csv.h has the contract). */
#include "rs_csv.h"

#include <math.h>
#include <string.h>

#include "rs_num.h"

void rs_csv_writer_init(rs_csv_writer *w, rs_strbuf *out) {
  w->out = out;
  w->digits = 9;
  w->field = 0;
}

static void sep(rs_csv_writer *w) {
  if (w->field++)
    rs_strbuf_putc(w->out, ',');
}

void rs_csv_write_text(rs_csv_writer *w, const char *s) {
  sep(w);
  size_t n = strlen(s);
  bool quote =
      n && (s[0] == ' ' || s[0] == '\t' || s[n - 1] == ' ' || s[n - 1] == '\t' || s[0] == '#');
  quote = quote || strpbrk(s, ",\"\r\n") != NULL;
  if (!quote) {
    rs_strbuf_append(w->out, s, n);
    return;
  }
  rs_strbuf_putc(w->out, '"');
  for (const char *p = s; *p; p++) {
    if (*p == '"')
      rs_strbuf_putc(w->out, '"');
    rs_strbuf_putc(w->out, *p);
  }
  rs_strbuf_putc(w->out, '"');
}

void rs_csv_write_number(rs_csv_writer *w, double v) {
  sep(w);
  if (!isfinite(v))
    return;
  char buf[RS_NUM_BUF];
  size_t n = rs_num_format(buf, v, w->digits);
  rs_strbuf_append(w->out, buf, n);
}

void rs_csv_end_row(rs_csv_writer *w) {
  rs_strbuf_putc(w->out, '\n');
  w->field = 0;
}

void rs_csv_write_header(rs_csv_writer *w, const char *const *names, size_t n) {
  for (size_t i = 0; i < n; i++)
    rs_csv_write_text(w, names[i]);
  rs_csv_end_row(w);
}

void rs_csv_write_row(rs_csv_writer *w, const double *v, size_t n) {
  for (size_t i = 0; i < n; i++)
    rs_csv_write_number(w, v[i]);
  rs_csv_end_row(w);
}
