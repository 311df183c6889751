/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-debug.h"

#include <string.h>

static const char *const known_keys[] = {"quit-after", "screenshot", "max-pages", NULL};

char *rs_debug_get(const char *key) {
  const char *env = g_getenv("RIGSCOPE_DEBUG");
  if (!env || !*env)
    return NULL;
  g_auto(GStrv) items = g_strsplit(env, ",", -1);
  char *found = NULL;
  /* the last one wins, as with repeated options */
  for (char **it = items; *it; it++) {
    const char *eq = strchr(*it, '=');
    size_t n = eq ? (size_t)(eq - *it) : strlen(*it);
    if (strlen(key) == n && !strncmp(*it, key, n)) {
      g_free(found);
      found = g_strdup(eq ? eq + 1 : "");
    }
  }
  return found;
}

void rs_debug_check(void) {
  const char *env = g_getenv("RIGSCOPE_DEBUG");
  if (!env || !*env)
    return;
  g_auto(GStrv) items = g_strsplit(env, ",", -1);
  for (char **it = items; *it; it++) {
    if (!**it)
      continue;
    g_autofree char *key = g_strndup(*it, strcspn(*it, "="));
    if (!g_strv_contains(known_keys, key)) {
      g_autofree char *known = g_strjoinv(", ", (char **)known_keys);
      g_printerr("RIGSCOPE_DEBUG: '%s' is not a debug key (known: %s); ignored\n", key, known);
    }
  }
}
