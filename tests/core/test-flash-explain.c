/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What avrdude 7.1 says, in words: each failure rs_flash_explain knows, from
 * the lines avrdude prints for it. */
#include <glib.h>

#include "rs-flash.h"

static void check(const char *out, int status, int code, const char *needle) {
  g_autoptr(GError) e = NULL;
  gboolean ok = rs_flash_explain(out, status, "/dev/ttyACM0", &e);
  if (code < 0) {
    g_assert_true(ok);
    g_assert_no_error(e);
    return;
  }
  g_assert_false(ok);
  g_assert_error(e, RS_FLASH_ERROR, code);
  if (!strstr(e->message, needle))
    g_error("\"%s\" does not say \"%s\"", e->message, needle);
}

static void test_explain(void) {
  check("avrdude: AVR device initialized and ready to accept instructions\n"
        "avrdude: device signature = 0x1e950f (probably m328p)\n"
        "Writing | ################################################## | 100% 5.02s\n"
        "avrdude: 15034 bytes of flash written\n"
        "avrdude: 15034 bytes of flash verified\n\navrdude done.  Thank you.\n",
        0, -1, NULL);
  check("avrdude OS error: cannot open port /dev/ttyACM0: No such file or directory\n"
        "avrdude error: unable to open programmer arduino on port /dev/ttyACM0\n",
        1, RS_FLASH_ERROR_NO_PORT, "there is no port /dev/ttyACM0");
  check("avrdude OS error: cannot open port /dev/ttyACM0: Permission denied\n", 1,
        RS_FLASH_ERROR_PERMISSION, "', then log out and in again");
  /* the line to type, with this user's name in it */
  g_autofree char *line = g_strdup_printf("'sudo usermod -aG dialout %s'", g_get_user_name());
  check("avrdude OS error: cannot open port /dev/ttyACM0: Permission denied\n", 1,
        RS_FLASH_ERROR_PERMISSION, line);
  check("avrdude OS error: cannot open port /dev/ttyACM0: Device or resource busy\n", 1,
        RS_FLASH_ERROR_BUSY, "disconnect first");
  check("avrdude error: programmer is not responding\n"
        "avrdude warning: attempt 3 of 3: not in sync: resp=0x00\n"
        "avrdude error: unable to open programmer arduino on port /dev/ttyACM0\n",
        1, RS_FLASH_ERROR_NO_BOARD, "press its reset button");
  check("avrdude: device signature = 0x1e9406 (probably m168)\n"
        "avrdude error: expected signature for ATmega328P is 1E 95 0F\n"
        "        double check chip or use -F to override this check\n",
        1, RS_FLASH_ERROR_WRONG_BOARD, "it says 0x1e9406");
  check("avrdude: verifying flash memory against fw.hex\n"
        "avrdude error: verification mismatch, first mismatch at byte 0x0000\n"
        "               0xff != 0x0c\n",
        1, RS_FLASH_ERROR_VERIFY, "verification failed");
  check("avrdude error: address 0x8010 out of range at line 33 of x.hex\n"
        "avrdude error: read from file x.hex failed\n",
        1, RS_FLASH_ERROR_BAD_HEX, "could not use the firmware file");
  /* anything else: avrdude's own last error line */
  check("avrdude error: something new went wrong\n", 1, RS_FLASH_ERROR_FAILED,
        "something new went wrong");
}

int main(int argc, char **argv) {
  g_test_init(&argc, &argv, NULL);
  g_test_add_func("/core/flash/explain", test_explain);
  return g_test_run();
}
