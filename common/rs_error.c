/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rs_error: the plain-C libraries' error record. */
#include "rs_error.h"

#include <stdio.h>
#include <string.h>

void rs_error_clear(rs_error *err) {
  if (err)
    memset(err, 0, sizeof *err);
}

bool rs_error_vset(rs_error *err, int code, const char *fmt, va_list ap) {
  if (!err)
    return false;
  rs_error_clear(err);
  err->code = code;
  vsnprintf(err->message, sizeof err->message, fmt, ap);
  return false;
}

bool rs_error_set(rs_error *err, int code, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  rs_error_vset(err, code, fmt, ap);
  va_end(ap);
  return false;
}

void rs_error_prefix(rs_error *err, const char *fmt, ...) {
  if (!err)
    return;
  char prefix[RS_ERROR_MESSAGE_LEN], was[RS_ERROR_MESSAGE_LEN];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(prefix, sizeof prefix, fmt, ap);
  va_end(ap);
  /* assembled by hand: the parts are as long as the whole */
  memcpy(was, err->message, sizeof was);
  size_t pl = strlen(prefix), wl = strlen(was), cap = sizeof err->message - 1;
  if (pl > cap)
    pl = cap;
  memcpy(err->message, prefix, pl);
  size_t at = pl;
  for (const char *sep = ": "; *sep && at < cap; sep++)
    err->message[at++] = *sep;
  if (wl > cap - at)
    wl = cap - at;
  memcpy(err->message + at, was, wl);
  err->message[at + wl] = '\0';
}
