/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Internal to gcs/model: the parsers' error path. */
#pragma once

#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>

/* Write the message into err (when there is room) and return false. */
static inline bool rs_model_fail(char *err, size_t len, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static inline bool rs_model_fail(char *err, size_t len, const char *fmt, ...) {
  if (err && len) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, len, fmt, ap);
    va_end(ap);
  }
  return false;
}
