/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rs_csv: comma-separated tables read by header name, and written.
 *
 * Reading. The caller names the columns it wants; the file may hold them in
 * any order, with other columns besides (ignored). A column is required or
 * optional; a missing required column is an error that lists the header.
 * Each wanted field is parsed strictly as a decimal number (rs_num_parse):
 * an empty field, "abc", "nan", "inf" or a row with the wrong number of
 * fields is an error naming the line and the column (an rs_error: its line,
 * its field the column's name, its message starting with both). Lines
 * whose first non-blank character is '#' and blank lines are skipped
 * anywhere, also before the header. CRLF line ends are accepted. Blanks around fields are
 * trimmed. A field may be double-quoted ("a,b", "say ""hi""") within one
 * line; quoted newlines are not supported.
 *
 * The reader pulls bytes through a callback, so it works on files, pipes or
 * memory without doing I/O itself, and it keeps one line in memory: use the
 * streaming calls (rs_csv_open / rs_csv_next) for large inputs, or
 * rs_csv_load_text for a whole table in memory at once.
 *
 * Writing appends to an rs_strbuf: a header, then rows of numbers written
 * with 9 significant digits by default (enough for a float, and for sensor
 * data with margin), in the C locale.
 */
#pragma once

#include <stdbool.h>
#include <stddef.h>

#include "rs_error.h"
#include "rs_strbuf.h"

/* ---- reading ------------------------------------------------------------ */

/* Fill buf with up to cap bytes; return the count, 0 at the end of the
 * input, or RS_CSV_READ_FAILED (the reader then reports a read error). */
typedef size_t (*rs_csv_read_fn)(void *ctx, char *buf, size_t cap);
#define RS_CSV_READ_FAILED ((size_t)-1)

enum {
  RS_CSV_REQUIRED = 1u << 0, /* missing from the header: error */
  RS_CSV_TEXT = 1u << 1,     /* not a number: read it with rs_csv_text() */
  RS_CSV_EMPTY_OK = 1u << 2  /* an empty field reads as NaN instead of an error */
};

typedef struct {
  const char *name; /* header name, matched exactly (after trimming); may list
                       alternatives: "ax|ax_m_s2" matches either */
  unsigned flags;   /* RS_CSV_* */
} rs_csv_column;

typedef struct rs_csv_reader rs_csv_reader;

/* Start reading: reads up to and including the header line and matches the
 * wanted columns. Returns NULL and fills err (if not NULL) on failure:
 * empty input, a missing required column, a column named twice, a read
 * error, out of memory. cols must stay valid while the reader is used. */
rs_csv_reader *rs_csv_open(rs_csv_read_fn read, void *ctx, const rs_csv_column *cols, size_t ncols,
                           rs_error *err);
/* The same over text in memory (which must stay valid while reading). */
rs_csv_reader *rs_csv_open_text(const char *text, size_t len, const rs_csv_column *cols,
                                size_t ncols, rs_error *err);
void rs_csv_close(rs_csv_reader *r);

/* Read the next data row into values[ncols], in the order of cols. Absent
 * optional columns and text columns read as NaN. Returns 1 for a row, 0 at
 * the end of the input, -1 on an error (err filled; the reader stays at the
 * end, further calls return -1 again). */
int rs_csv_next(rs_csv_reader *r, double *values, rs_error *err);

/* Whether wanted column i is in the header. */
bool rs_csv_has(const rs_csv_reader *r, size_t i);
/* The text of wanted column i in the current row ("" when absent); valid
 * until the next rs_csv_next call. */
const char *rs_csv_text(const rs_csv_reader *r, size_t i);
/* The input line of the current row (or of the header before any row). */
unsigned long rs_csv_line(const rs_csv_reader *r);
/* The header as read: its field count and names. */
size_t rs_csv_header_count(const rs_csv_reader *r);
const char *rs_csv_header_name(const rs_csv_reader *r, size_t k);

/* A whole table: rows of ncols numbers, row-major. */
typedef struct {
  size_t nrows, ncols;
  double *v;           /* v[row * ncols + col] */
  unsigned long *line; /* input line of each row */
  bool *present;       /* present[col]: the column was in the header */
} rs_csv_table;

/* Read every row of text in memory. Returns false with err filled on the
 * first bad line; the table is then empty. Free with rs_csv_table_free
 * either way. */
bool rs_csv_load_text(const char *text, size_t len, const rs_csv_column *cols, size_t ncols,
                      rs_csv_table *out, rs_error *err);
void rs_csv_table_free(rs_csv_table *t);
/* t->v[row * t->ncols + col] */
static inline double rs_csv_at(const rs_csv_table *t, size_t row, size_t col) {
  return t->v[row * t->ncols + col];
}

/* ---- writing ------------------------------------------------------------ */

typedef struct {
  rs_strbuf *out;
  int digits;   /* significant digits for numbers: 9 unless changed */
  size_t field; /* fields written in the current row */
} rs_csv_writer;

void rs_csv_writer_init(rs_csv_writer *w, rs_strbuf *out);
/* Text field, quoted when it holds a comma, quote, blank edge or newline. */
void rs_csv_write_text(rs_csv_writer *w, const char *s);
/* Number field; a non-finite value writes an empty field (which the
 * reader rejects unless the column is RS_CSV_EMPTY_OK). */
void rs_csv_write_number(rs_csv_writer *w, double v);
/* End the row with "\n". */
void rs_csv_end_row(rs_csv_writer *w);
/* A whole header line / a whole row of numbers. */
void rs_csv_write_header(rs_csv_writer *w, const char *const *names, size_t n);
void rs_csv_write_row(rs_csv_writer *w, const double *v, size_t n);
