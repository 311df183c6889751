/* SPDX-License-Identifier: GPL-3.0-or-later */
#define _POSIX_C_SOURCE 200809L
#include "rs_num.h"

#include <errno.h>
#include <locale.h>
#include <math.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The "C" locale object, made once; uselocale() switches only the calling
 * thread, so this is safe next to a GUI that set its own locale. */
static locale_t c_locale(void) {
  static _Atomic(locale_t) cached = (locale_t)0;
  locale_t l = atomic_load(&cached);
  if (l)
    return l;
  locale_t made = newlocale(LC_ALL_MASK, "C", (locale_t)0);
  if (!made)
    return (locale_t)0;
  locale_t expected = (locale_t)0;
  if (!atomic_compare_exchange_strong(&cached, &expected, made)) {
    freelocale(made);
    return expected;
  }
  return made;
}

static bool is_digit(char c) { return c >= '0' && c <= '9'; }

rs_num_status rs_num_parse(const char *s, size_t n, double *out) {
  if (n == 0)
    return RS_NUM_EMPTY;
  /* validate the grammar ourselves: strtod would also take "nan", "inf",
   * hex floats and leading blanks */
  size_t i = 0, digits = 0;
  if (s[i] == '+' || s[i] == '-')
    i++;
  while (i < n && is_digit(s[i]))
    i++, digits++;
  if (i < n && s[i] == '.') {
    i++;
    while (i < n && is_digit(s[i]))
      i++, digits++;
  }
  if (digits == 0)
    return RS_NUM_SYNTAX;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    i++;
    if (i < n && (s[i] == '+' || s[i] == '-'))
      i++;
    size_t ed = 0;
    while (i < n && is_digit(s[i]))
      i++, ed++;
    if (ed == 0)
      return RS_NUM_SYNTAX;
  }
  if (i != n)
    return RS_NUM_SYNTAX;

  char small[64];
  char *tmp = n < sizeof small ? small : malloc(n + 1);
  if (!tmp)
    return RS_NUM_SYNTAX;
  memcpy(tmp, s, n);
  tmp[n] = '\0';
  locale_t c = c_locale();
  locale_t old = c ? uselocale(c) : (locale_t)0;
  errno = 0;
  char *end = NULL;
  double v = strtod(tmp, &end);
  int e = errno;
  if (old)
    uselocale(old);
  bool whole = end == tmp + n;
  if (tmp != small)
    free(tmp);
  if (!whole)
    return RS_NUM_SYNTAX;
  if (e == ERANGE && isinf(v))
    return RS_NUM_RANGE;
  *out = v;
  return RS_NUM_OK;
}

const char *rs_num_status_phrase(rs_num_status st) {
  switch (st) {
  case RS_NUM_OK: return "is a number";
  case RS_NUM_EMPTY: return "is empty";
  case RS_NUM_SYNTAX: return "is not a number";
  case RS_NUM_RANGE: return "is out of range";
  }
  return "is not a number";
}

static size_t format_c(char buf[RS_NUM_BUF], double v, int digits) {
  locale_t c = c_locale();
  locale_t old = c ? uselocale(c) : (locale_t)0;
  int n = snprintf(buf, RS_NUM_BUF, "%.*g", digits, v);
  if (old)
    uselocale(old);
  return n < 0 ? 0 : (size_t)n;
}

size_t rs_num_format(char buf[RS_NUM_BUF], double v, int digits) {
  if (isnan(v))
    return (size_t)snprintf(buf, RS_NUM_BUF, "nan");
  if (isinf(v))
    return (size_t)snprintf(buf, RS_NUM_BUF, v < 0 ? "-inf" : "inf");
  if (digits > 0)
    return format_c(buf, v, digits > 17 ? 17 : digits);
  size_t n = 0;
  for (int d = 15; d <= 17; d++) {
    n = format_c(buf, v, d);
    double back = 0;
    if (rs_num_parse(buf, n, &back) == RS_NUM_OK && back == v)
      break;
  }
  return n;
}
