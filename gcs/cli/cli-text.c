/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rigscope-cli: text from files, libraries and the rig shown on a
 * terminal (cli.h). A note, a column name or an airframe's name may hold
 * control characters that would move the cursor, clear the screen or
 * retitle the window: they are shown as \xHH instead, as are bytes that
 * are not UTF-8. */
#include <stdio.h>
#include <stdarg.h>
#include <string.h>

#include "cli.h"

char *rs_cli_printable(const char *text) {
  if (!text)
    return NULL;
  GString *s = g_string_sized_new(strlen(text));
  const char *p = text, *end = text + strlen(text);
  while (p < end) {
    gunichar c = g_utf8_get_char_validated(p, end - p);
    if (c == (gunichar)-1 || c == (gunichar)-2) {
      g_string_append_printf(s, "\\x%02x", (unsigned char)*p);
      p++;
      continue;
    }
    const char *next = g_utf8_next_char(p);
    if (c < 0x20 || c == 0x7f || (c >= 0x80 && c < 0xa0)) /* C0, DEL, C1 */
      g_string_append_printf(s, "\\x%02x", (unsigned)c);
    else
      g_string_append_len(s, p, next - p);
    p = next;
  }
  return g_string_free(s, FALSE);
}

void rs_cli_error(const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  g_autofree char *msg = g_strdup_vprintf(fmt, ap);
  va_end(ap);
  g_autofree char *shown = rs_cli_printable(msg);
  fprintf(stderr, "rigscope-cli: %s\n", shown);
}
