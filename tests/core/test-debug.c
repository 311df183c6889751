/* SPDX-License-Identifier: GPL-3.0-or-later */
/* RIGSCOPE_DEBUG, the one variable behind the test and demo hooks:
 * key=value items, bare keys, the last of a repeated key, absent keys. */
#include "rs-debug.h"

static void values(void) {
  g_setenv("RIGSCOPE_DEBUG", "quit-after=5,screenshot=/tmp/a b.png,max-pages=60", TRUE);
  g_autofree char *q = rs_debug_get("quit-after");
  g_autofree char *s = rs_debug_get("screenshot");
  g_autofree char *m = rs_debug_get("max-pages");
  g_autofree char *none = rs_debug_get("quit");
  g_assert_cmpstr(q, ==, "5");
  g_assert_cmpstr(s, ==, "/tmp/a b.png");
  g_assert_cmpstr(m, ==, "60");
  g_assert_null(none); /* a prefix of a key is not the key */
}

static void bare_and_repeated(void) {
  g_setenv("RIGSCOPE_DEBUG", "screenshot,quit-after=1,,quit-after=2", TRUE);
  g_autofree char *s = rs_debug_get("screenshot");
  g_autofree char *q = rs_debug_get("quit-after");
  g_assert_cmpstr(s, ==, "");
  g_assert_cmpstr(q, ==, "2");
}

static void unset(void) {
  g_unsetenv("RIGSCOPE_DEBUG");
  g_autofree char *a = rs_debug_get("max-pages");
  g_assert_null(a);
  g_setenv("RIGSCOPE_DEBUG", "", TRUE);
  g_autofree char *b = rs_debug_get("max-pages");
  g_assert_null(b);
}

/* an unknown key is said (the known ones named), not taken */
static void unknown_key(void) {
  if (g_test_subprocess()) {
    g_setenv("RIGSCOPE_DEBUG", "quit-after=1,qiut-after=2", TRUE);
    rs_debug_check();
    return;
  }
  g_test_trap_subprocess(NULL, 0, G_TEST_SUBPROCESS_DEFAULT);
  g_test_trap_assert_passed();
  g_test_trap_assert_stderr("*'qiut-after' is not a debug key*quit-after, screenshot, max-pages*");
  g_test_trap_assert_stderr_unmatched("*'quit-after' is not*");
}

int main(int argc, char **argv) {
  g_test_init(&argc, &argv, NULL);
  g_test_add_func("/debug/values", values);
  g_test_add_func("/debug/bare-and-repeated", bare_and_repeated);
  g_test_add_func("/debug/unset", unset);
  g_test_add_func("/debug/unknown-key", unknown_key);
  return g_test_run();
}
