/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rs_csv: the reader (rs_csv.h has the contract). */
#include "rs_csv.h"

#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rs_num.h"

#define CHUNK 65536
#define LINE_MAX_BYTES (1u << 20)

struct rs_csv_reader {
  rs_csv_read_fn read;
  void *ctx;
  const char *mem; /* rs_csv_open_text: the text itself */
  size_t mem_len, mem_pos;

  const rs_csv_column *cols;
  size_t ncols;
  long *index; /* header field of each wanted column, -1 when absent */

  char *chunk;
  size_t chunk_len, chunk_pos;
  bool eof;

  char *line;
  size_t line_len, line_cap;
  unsigned long lineno;

  char *fbuf;     /* the current line's fields, unquoted, NUL-separated */
  size_t *fstart; /* offset of each field in fbuf */
  size_t nf, fcap;

  char **header;
  size_t nheader;

  bool failed;
  rs_error last;
};

static void set_error(rs_csv_reader *r, rs_error *err, int code, unsigned long line,
                      const char *column, const char *fmt, ...)
    __attribute__((format(printf, 6, 7)));

static void set_error(rs_csv_reader *r, rs_error *err, int code, unsigned long line,
                      const char *column, const char *fmt, ...) {
  rs_error e;
  rs_error_clear(&e);
  e.code = code;
  e.line = line;
  if (column)
    snprintf(e.field, sizeof e.field, "%s", column);
  char what[256];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(what, sizeof what, fmt, ap);
  va_end(ap);
  if (line && column)
    snprintf(e.message, sizeof e.message, "line %lu, column '%s': %s", line, e.field, what);
  else if (line)
    snprintf(e.message, sizeof e.message, "line %lu: %s", line, what);
  else
    snprintf(e.message, sizeof e.message, "%s", what);
  if (r) {
    r->failed = true;
    r->last = e;
  }
  if (err)
    *err = e;
}

static size_t mem_read(void *ctx, char *buf, size_t cap) {
  rs_csv_reader *r = ctx;
  size_t n = r->mem_len - r->mem_pos;
  if (n > cap)
    n = cap;
  memcpy(buf, r->mem + r->mem_pos, n);
  r->mem_pos += n;
  return n;
}

static bool line_append(rs_csv_reader *r, const char *s, size_t n) {
  if (r->line_len + n + 1 > r->line_cap) {
    size_t cap = r->line_cap ? r->line_cap : 256;
    while (cap < r->line_len + n + 1)
      cap *= 2;
    char *p = realloc(r->line, cap);
    if (!p)
      return false;
    r->line = p;
    r->line_cap = cap;
  }
  memcpy(r->line + r->line_len, s, n);
  r->line_len += n;
  r->line[r->line_len] = '\0';
  return true;
}

/* Next physical line into r->line (without "\n" or "\r\n"). Returns 1, 0 at
 * the end, -1 on error. */
static int next_line(rs_csv_reader *r, rs_error *err) {
  r->line_len = 0;
  if (r->line)
    r->line[0] = '\0';
  bool any = false;
  for (;;) {
    if (r->chunk_pos == r->chunk_len) {
      if (r->eof)
        break;
      size_t n = r->mem ? mem_read(r, r->chunk, CHUNK) : r->read(r->ctx, r->chunk, CHUNK);
      if (n == RS_CSV_READ_FAILED || n > CHUNK) {
        set_error(r, err, RS_ERR_READ, r->lineno + 1, NULL, "the input could not be read");
        return -1;
      }
      r->chunk_len = n;
      r->chunk_pos = 0;
      if (n == 0) {
        r->eof = true;
        break;
      }
    }
    any = true;
    const char *start = r->chunk + r->chunk_pos;
    size_t avail = r->chunk_len - r->chunk_pos;
    const char *nl = memchr(start, '\n', avail);
    size_t take = nl ? (size_t)(nl - start) : avail;
    if (r->line_len + take > LINE_MAX_BYTES) {
      set_error(r, err, RS_ERR_SYNTAX, r->lineno + 1, NULL, "the line is longer than %u bytes",
                LINE_MAX_BYTES);
      return -1;
    }
    if (!line_append(r, start, take)) {
      set_error(r, err, RS_ERR_NO_MEMORY, r->lineno + 1, NULL, "out of memory");
      return -1;
    }
    r->chunk_pos += take + (nl ? 1 : 0);
    if (nl)
      break;
  }
  if (!any && r->line_len == 0)
    return 0;
  r->lineno++;
  if (r->line_len && r->line[r->line_len - 1] == '\r')
    r->line[--r->line_len] = '\0';
  /* a UTF-8 byte order mark (spreadsheets write one) */
  if (r->lineno == 1 && r->line_len >= 3 && !memcmp(r->line, "\xEF\xBB\xBF", 3)) {
    memmove(r->line, r->line + 3, r->line_len - 2);
    r->line_len -= 3;
  }
  return 1;
}

static char *dup(const char *s) {
  size_t n = strlen(s) + 1;
  char *p = malloc(n);
  if (p)
    memcpy(p, s, n);
  return p;
}

static bool is_blank(char c) { return c == ' ' || c == '\t'; }

/* A line to skip: empty, blanks only, or a '#' comment. */
static bool skip_line(const rs_csv_reader *r) {
  for (size_t i = 0; i < r->line_len; i++) {
    if (is_blank(r->line[i]))
      continue;
    return r->line[i] == '#';
  }
  return true;
}

/* Split r->line into fields in r->fbuf. */
static bool split(rs_csv_reader *r, rs_error *err) {
  /* fields are never longer than the line; one NUL per field */
  size_t fields_max = 1;
  for (size_t i = 0; i < r->line_len; i++)
    fields_max += r->line[i] == ',';
  char *fb = realloc(r->fbuf, r->line_len + fields_max + 1);
  if (!fb) {
    set_error(r, err, RS_ERR_NO_MEMORY, r->lineno, NULL, "out of memory");
    return false;
  }
  r->fbuf = fb;
  if (fields_max > r->fcap) {
    size_t *fs = realloc(r->fstart, fields_max * sizeof *fs);
    if (!fs) {
      set_error(r, err, RS_ERR_NO_MEMORY, r->lineno, NULL, "out of memory");
      return false;
    }
    r->fstart = fs;
    r->fcap = fields_max;
  }
  r->nf = 0;
  size_t o = 0, i = 0;
  const char *s = r->line;
  size_t n = r->line_len;
  for (;;) {
    while (i < n && is_blank(s[i]))
      i++;
    r->fstart[r->nf++] = o;
    if (i < n && s[i] == '"') {
      i++;
      for (;;) {
        if (i >= n) {
          set_error(r, err, RS_ERR_SYNTAX, r->lineno, NULL,
                    "field %zu has an opening quote but no closing quote", r->nf);
          return false;
        }
        if (s[i] == '"') {
          if (i + 1 < n && s[i + 1] == '"') {
            fb[o++] = '"';
            i += 2;
            continue;
          }
          i++;
          break;
        }
        fb[o++] = s[i++];
      }
      while (i < n && is_blank(s[i]))
        i++;
      if (i < n && s[i] != ',') {
        set_error(r, err, RS_ERR_SYNTAX, r->lineno, NULL,
                  "field %zu has text after its closing quote", r->nf);
        return false;
      }
    } else {
      size_t a = i;
      while (i < n && s[i] != ',')
        i++;
      size_t b = i;
      while (b > a && is_blank(s[b - 1]))
        b--;
      memcpy(fb + o, s + a, b - a);
      o += b - a;
    }
    fb[o++] = '\0';
    if (i >= n)
      break;
    i++; /* the comma */
  }
  return true;
}

static const char *field(const rs_csv_reader *r, size_t k) { return r->fbuf + r->fstart[k]; }

static void free_header(rs_csv_reader *r) {
  for (size_t k = 0; k < r->nheader; k++)
    free(r->header[k]);
  free(r->header);
  r->header = NULL;
  r->nheader = 0;
}

/* A wanted name may list alternatives, "ax|ax_m_s2": any one matches. */
static bool name_matches(const char *want, const char *have) {
  size_t hl = strlen(have);
  for (const char *p = want;;) {
    const char *bar = strchr(p, '|');
    size_t len = bar ? (size_t)(bar - p) : strlen(p);
    if (len == hl && !strncmp(p, have, len))
      return true;
    if (!bar)
      return false;
    p = bar + 1;
  }
}

/* "'ax'" or "'ax' (or ax_m_s2)" for messages. */
static void display_name(const char *want, char *out, size_t cap) {
  const char *bar = strchr(want, '|');
  if (!bar)
    snprintf(out, cap, "'%s'", want);
  else
    snprintf(out, cap, "'%.*s' (or %s)", (int)(bar - want), want, bar + 1);
  for (char *c = strchr(out, '('); c && *c; c++)
    if (*c == '|')
      *c = '/';
}

static bool read_header(rs_csv_reader *r, rs_error *err) {
  int got;
  while ((got = next_line(r, err)) == 1 && skip_line(r))
    ;
  if (got < 0)
    return false;
  if (got == 0) {
    set_error(r, err, RS_ERR_MISSING, 0, NULL,
              "the input is empty: expected a header line naming the columns");
    return false;
  }
  if (!split(r, err))
    return false;
  r->header = calloc(r->nf, sizeof *r->header);
  if (!r->header) {
    set_error(r, err, RS_ERR_NO_MEMORY, r->lineno, NULL, "out of memory");
    return false;
  }
  r->nheader = r->nf;
  for (size_t k = 0; k < r->nf; k++) {
    r->header[k] = dup(field(r, k));
    if (!r->header[k]) {
      set_error(r, err, RS_ERR_NO_MEMORY, r->lineno, NULL, "out of memory");
      return false;
    }
  }
  for (size_t i = 0; i < r->ncols; i++) {
    r->index[i] = -1;
    for (size_t k = 0; k < r->nheader; k++) {
      if (!name_matches(r->cols[i].name, r->header[k]))
        continue;
      if (r->index[i] >= 0) {
        set_error(r, err, RS_ERR_INVALID, r->lineno, r->header[k],
                  "the header names this column twice (fields %ld and %zu)", r->index[i] + 1,
                  k + 1);
        return false;
      }
      r->index[i] = (long)k;
    }
    if (r->index[i] < 0 && (r->cols[i].flags & RS_CSV_REQUIRED)) {
      rs_strbuf names = RS_STRBUF_INIT;
      for (size_t k = 0; k < r->nheader && names.len < 200; k++) {
        if (k)
          rs_strbuf_puts(&names, ", ");
        rs_strbuf_puts(&names, r->header[k]);
      }
      char want[160];
      display_name(r->cols[i].name, want, sizeof want);
      set_error(r, err, RS_ERR_MISSING, r->lineno, NULL,
                "the required column %s is missing (the header has: %s)", want,
                rs_strbuf_str(&names));
      snprintf(r->last.field, sizeof r->last.field, "%.*s", (int)strcspn(r->cols[i].name, "|"),
               r->cols[i].name);
      if (err)
        *err = r->last;
      rs_strbuf_free(&names);
      return false;
    }
  }
  r->nf = 0; /* no current row yet */
  return true;
}

static rs_csv_reader *open_common(rs_csv_reader *r, const rs_csv_column *cols, size_t ncols,
                                  rs_error *err) {
  r->cols = cols;
  r->ncols = ncols;
  r->index = calloc(ncols ? ncols : 1, sizeof *r->index);
  r->chunk = malloc(CHUNK);
  if (!r->index || !r->chunk) {
    set_error(NULL, err, RS_ERR_NO_MEMORY, 0, NULL, "out of memory");
    rs_csv_close(r);
    return NULL;
  }
  if (!read_header(r, err)) {
    rs_csv_close(r);
    return NULL;
  }
  return r;
}

rs_csv_reader *rs_csv_open(rs_csv_read_fn read, void *ctx, const rs_csv_column *cols, size_t ncols,
                           rs_error *err) {
  rs_csv_reader *r = calloc(1, sizeof *r);
  if (!r) {
    set_error(NULL, err, RS_ERR_NO_MEMORY, 0, NULL, "out of memory");
    return NULL;
  }
  r->read = read;
  r->ctx = ctx;
  return open_common(r, cols, ncols, err);
}

rs_csv_reader *rs_csv_open_text(const char *text, size_t len, const rs_csv_column *cols,
                                size_t ncols, rs_error *err) {
  rs_csv_reader *r = calloc(1, sizeof *r);
  if (!r) {
    set_error(NULL, err, RS_ERR_NO_MEMORY, 0, NULL, "out of memory");
    return NULL;
  }
  r->mem = text ? text : "";
  r->mem_len = text ? len : 0;
  return open_common(r, cols, ncols, err);
}

void rs_csv_close(rs_csv_reader *r) {
  if (!r)
    return;
  free_header(r);
  free(r->index);
  free(r->chunk);
  free(r->line);
  free(r->fbuf);
  free(r->fstart);
  free(r);
}

/* Quote a field for a message, shortened. */
static void shown(char out[48], const char *s) {
  size_t n = strlen(s);
  if (n <= 40)
    snprintf(out, 48, "'%s'", s);
  else
    snprintf(out, 48, "'%.37s...'", s);
}

int rs_csv_next(rs_csv_reader *r, double *values, rs_error *err) {
  if (r->failed) {
    if (err)
      *err = r->last;
    return -1;
  }
  int got;
  while ((got = next_line(r, err)) == 1 && skip_line(r))
    ;
  if (got <= 0) {
    r->nf = 0;
    return got;
  }
  if (!split(r, err))
    return -1;
  if (r->nf != r->nheader) {
    if (r->nf < r->nheader)
      set_error(r, err, RS_ERR_MISSING, r->lineno, r->header[r->nf],
                "the row has %zu fields but the header has %zu: this field and the ones after "
                "it are missing",
                r->nf, r->nheader);
    else
      set_error(r, err, RS_ERR_SYNTAX, r->lineno, NULL,
                "the row has %zu fields but the header has %zu", r->nf, r->nheader);
    return -1;
  }
  for (size_t i = 0; i < r->ncols; i++) {
    values[i] = NAN;
    if (r->index[i] < 0 || (r->cols[i].flags & RS_CSV_TEXT))
      continue;
    const char *f = field(r, (size_t)r->index[i]);
    size_t n = strlen(f);
    if (n == 0 && (r->cols[i].flags & RS_CSV_EMPTY_OK))
      continue;
    rs_num_status st = rs_num_parse(f, n, &values[i]);
    if (st == RS_NUM_OK)
      continue;
    char q[48];
    shown(q, f);
    if (st == RS_NUM_EMPTY)
      set_error(r, err, RS_ERR_MISSING, r->lineno, r->header[r->index[i]],
                "the field is empty; a number is needed");
    else if (st == RS_NUM_RANGE)
      set_error(r, err, RS_ERR_INVALID, r->lineno, r->header[r->index[i]],
                "%s is too large for a number", q);
    else
      set_error(r, err, RS_ERR_SYNTAX, r->lineno, r->header[r->index[i]],
                "%s is not a number (expected decimal digits such as -12.5 or 3e-4; NaN and "
                "infinities are not accepted)",
                q);
    return -1;
  }
  return 1;
}

bool rs_csv_has(const rs_csv_reader *r, size_t i) { return i < r->ncols && r->index[i] >= 0; }

const char *rs_csv_text(const rs_csv_reader *r, size_t i) {
  if (i >= r->ncols || r->index[i] < 0 || (size_t)r->index[i] >= r->nf)
    return "";
  return field(r, (size_t)r->index[i]);
}

unsigned long rs_csv_line(const rs_csv_reader *r) { return r->lineno; }

size_t rs_csv_header_count(const rs_csv_reader *r) { return r->nheader; }

const char *rs_csv_header_name(const rs_csv_reader *r, size_t k) {
  return k < r->nheader ? r->header[k] : NULL;
}

static bool load(rs_csv_reader *r, rs_csv_table *out, rs_error *err) {
  size_t cap = 0, nc = r->ncols ? r->ncols : 1;
  double *row = calloc(nc, sizeof *row);
  out->present = calloc(nc, sizeof *out->present);
  if (!row || !out->present) {
    free(row);
    set_error(r, err, RS_ERR_NO_MEMORY, 0, NULL, "out of memory");
    return false;
  }
  for (size_t i = 0; i < r->ncols; i++)
    out->present[i] = rs_csv_has(r, i);
  int got;
  while ((got = rs_csv_next(r, row, err)) == 1) {
    if (out->nrows == cap) {
      size_t ncap = cap ? cap * 2 : 1024;
      if (ncap > SIZE_MAX / sizeof(double) / nc) {
        got = -1;
        set_error(r, err, RS_ERR_NO_MEMORY, r->lineno, NULL, "out of memory");
        break;
      }
      double *v = realloc(out->v, ncap * nc * sizeof *v);
      if (v)
        out->v = v;
      unsigned long *l = realloc(out->line, ncap * sizeof *l);
      if (l)
        out->line = l;
      if (!v || !l) {
        got = -1;
        set_error(r, err, RS_ERR_NO_MEMORY, r->lineno, NULL, "out of memory");
        break;
      }
      cap = ncap;
    }
    memcpy(out->v + out->nrows * r->ncols, row, r->ncols * sizeof *row);
    out->line[out->nrows] = r->lineno;
    out->nrows++;
  }
  free(row);
  return got == 0;
}

static bool load_finish(rs_csv_reader *r, rs_csv_table *out, rs_error *err) {
  if (!r)
    return false;
  bool ok = load(r, out, err);
  rs_csv_close(r);
  if (!ok) {
    size_t nc = out->ncols;
    rs_csv_table_free(out);
    out->ncols = nc;
  }
  return ok;
}

bool rs_csv_load_text(const char *text, size_t len, const rs_csv_column *cols, size_t ncols,
                      rs_csv_table *out, rs_error *err) {
  memset(out, 0, sizeof *out);
  out->ncols = ncols;
  return load_finish(rs_csv_open_text(text, len, cols, ncols, err), out, err);
}

void rs_csv_table_free(rs_csv_table *t) {
  free(t->v);
  free(t->line);
  free(t->present);
  memset(t, 0, sizeof *t);
}
