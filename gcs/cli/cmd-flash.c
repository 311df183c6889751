/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rigscope-cli flash: the rig firmware onto the Uno through its bootloader. */
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "rs-flash.h"

typedef struct {
  gboolean tty;
  int last_step; /* without a terminal: a line every 10 % */
  RsFlashStage last_stage;
} flash_ctx;

static void on_progress(RsFlashStage stage, double f, const char *message, gpointer data) {
  flash_ctx *c = data;
  int pct = (int)(f * 100 + 0.5);
  if (c->tty) {
    int w = 30, fill = (int)(f * w + 0.5);
    printf("\r\033[K[%.*s%*s] %3d %% %s", fill, "##############################", w - fill, "", pct,
           message);
    if (stage == RS_FLASH_STAGE_DONE)
      putchar('\n');
    fflush(stdout);
    return;
  }
  if (stage != c->last_stage || pct / 10 != c->last_step || stage == RS_FLASH_STAGE_DONE) {
    printf("%3d %% %s\n", pct, message);
    fflush(stdout);
  }
  c->last_stage = stage;
  c->last_step = pct / 10;
}

int rs_cli_flash(int argc, char **argv) {
  char *port = NULL, *hex = NULL, *version = NULL;
  int baud = 9600;
  GOptionEntry entries[] = {
      {"port", 'p', 0, G_OPTION_ARG_STRING, &port, "the Uno's USB port", "PORT"},
      {"hex", 0, 0, G_OPTION_ARG_FILENAME, &hex,
       "the firmware (default: the one rigscope was built or installed with)", "FILE"},
      {"baud", 'b', 0, G_OPTION_ARG_INT, &baud,
       "the firmware's link rate, for its IDENTIFY answer (9600)", "BAUD"},
      {"expect-version", 0, 0, G_OPTION_ARG_STRING, &version,
       "the version the file holds (default: this rigscope's, " RIGSCOPE_VERSION ")", "X.Y.Z"},
      {NULL}};
  gboolean ok = rs_cli_parse_options(
      &argc, &argv, "- put the rig firmware on the Uno", entries,
      "Writes the firmware through the Uno's Optiboot bootloader with avrdude\n"
      "(STK500v1, 115200 baud; opening the port resets the board), verifies it, then\n"
      "asks the new firmware to IDENTIFY at the link's baud and checks its version.\n"
      "Plug the Uno in by USB, take the APC-220 off D0/D1, and disconnect rigscope\n"
      "from the port first.\n"
      "\n"
      "  rigscope-cli flash --port /dev/ttyACM0\n"
      "  rigscope-cli flash --port /dev/ttyUSB0 --hex build/firmware-arduino/firmware.hex");
  g_autofree char *port_f = port, *hex_f = hex, *version_f = version;
  if (!ok || !rs_cli_no_arguments(argc, argv))
    return RS_EXIT_USAGE;
  if (!port) {
    rs_cli_error("--port is needed: the Uno's USB port ('rigscope-cli ports' names it: "
                 "2341:0043, or 1a86:7523 on CH340 clones)");
    return RS_EXIT_USAGE;
  }
  if (baud != 9600 && baud != 19200) {
    rs_cli_error("--baud %d: the rig firmware runs at 9600 or 19200", baud);
    return RS_EXIT_USAGE;
  }
  const char *file = hex ? hex : rs_flash_default_hex();
  if (!file) {
    rs_cli_error("no firmware to flash: build it (ninja -C build) or give --hex FILE");
    return RS_EXIT_RUNTIME;
  }
  printf("flashing %s onto %s\n", file, port);
  flash_ctx c = {.tty = isatty(STDOUT_FILENO), .last_step = -1, .last_stage = -1};
  RsFlashOptions o = {.port = port,
                      .hex = file,
                      .link_baud = (guint)baud,
                      .expect_version = version,
                      .progress = on_progress,
                      .user_data = &c};
  g_autoptr(GError) error = NULL;
  g_autofree char *answer = NULL;
  if (!rs_flash_run(&o, &answer, &error)) {
    if (c.tty)
      putchar('\n');
    rs_cli_error("%s", error->message);
    return RS_EXIT_RUNTIME;
  }
  printf("flashed, verified, and the rig answers: %s\n", answer);
  return RS_EXIT_OK;
}
