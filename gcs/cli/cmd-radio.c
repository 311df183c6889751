/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rigscope-cli radio read|write: an APC-220's settings through its adapter. */
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "rs-radio.h"

static void notify(const char *message, gpointer user_data) {
  (void)user_data;
  fprintf(stderr, "rigscope-cli: %s\n", message);
}

static void print_settings(const char *port, const char *what, const rs_apc220_settings *s) {
  char d[160];
  rs_apc220_describe(s, d, sizeof d);
  printf("radio on %s: %s%s\n", port, what, d);
}

int rs_cli_radio(int argc, char **argv) {
  char *port = NULL, *set_name = NULL, *parity = NULL;
  int freq = -1, air = -1, power = -1, uart = -1, wait_s = 60;
  GOptionEntry entries[] = {
      {"port", 'p', 0, G_OPTION_ARG_STRING, &port, "the radio's USB adapter", "PORT"},
      {"set-line", 0, 0, G_OPTION_ARG_STRING, &set_name,
       "how SET is pulled low: manual (by hand, the default), rts or dtr (wired to that line "
       "of the adapter)",
       "LINE"},
      {"wait", 0, 0, G_OPTION_ARG_INT, &wait_s, "manual: seconds to wait for SET (60)", "S"},
      {"frequency-khz", 0, 0, G_OPTION_ARG_INT, &freq, "write: 418000 to 455000", "F"},
      {"air-rate", 0, 0, G_OPTION_ARG_INT, &air, "write: 2400, 4800, 9600 or 19200 bps", "B"},
      {"power", 0, 0, G_OPTION_ARG_INT, &power, "write: 0 to 9 (9 = 20 mW)", "P"},
      {"uart-baud", 0, 0, G_OPTION_ARG_INT, &uart,
       "write: 1200, 2400, 4800, 9600, 19200, 38400 or 57600", "B"},
      {"parity", 0, 0, G_OPTION_ARG_STRING, &parity, "write: none, even or odd", "P"},
      {NULL}};
  gboolean ok = rs_cli_parse_options(
      &argc, &argv, "read|write - an APC-220 radio's settings", entries,
      "Reads or writes the settings of the APC-220 on the adapter at PORT through its\n"
      "configuration mode (SET low, 9600 8N1). write changes only the settings given,\n"
      "checks them before anything is written, and reads them back. Both radios of a\n"
      "pair need the same frequency and air rate; each one's UART rate must be the rate\n"
      "of what it is wired to (the rig's firmware, rigscope's --baud).\n"
      "\n"
      "  rigscope-cli radio read --port /dev/ttyUSB0\n"
      "  rigscope-cli radio write --port /dev/ttyUSB0 --set-line rts --air-rate 19200");
  g_autofree char *port_f = port, *set_f = set_name, *parity_f = parity;
  if (!ok)
    return RS_EXIT_USAGE;
  if (argc != 2 || (strcmp(argv[1], "read") && strcmp(argv[1], "write"))) {
    rs_cli_error("say read or write (see 'rigscope-cli radio --help')");
    return RS_EXIT_USAGE;
  }
  gboolean write = !strcmp(argv[1], "write");
  if (!port) {
    rs_cli_error("--port is needed: the radio's USB adapter ('rigscope-cli ports' lists them)");
    return RS_EXIT_USAGE;
  }
  int line = set_name ? rs_radio_set_line_from_name(set_name) : RS_RADIO_SET_MANUAL;
  if (line < 0) {
    rs_cli_error("--set-line %s: say manual, rts or dtr", set_name);
    return RS_EXIT_USAGE;
  }
  if (wait_s < 1 || wait_s > 3600) {
    rs_cli_error("--wait %d: 1 to 3600 seconds", wait_s);
    return RS_EXIT_USAGE;
  }
  gboolean any = freq >= 0 || air >= 0 || power >= 0 || uart >= 0 || parity;
  if (!write && any) {
    rs_cli_error("the settings are for 'radio write'; 'radio read' only reads");
    return RS_EXIT_USAGE;
  }
  if (write && !any) {
    rs_cli_error("write what? give --frequency-khz, --air-rate, --power, --uart-baud or --parity");
    return RS_EXIT_USAGE;
  }
  /* every value checked before the radio is touched */
  rs_apc220_settings want;
  rs_apc220_default(&want);
  guint fields = 0;
  if (freq >= 0)
    want.freq_khz = (uint32_t)freq, fields |= RS_RADIO_FREQ;
  if (air >= 0)
    want.air_bps = (uint32_t)air, fields |= RS_RADIO_AIR;
  if (power >= 0)
    want.power = power > 255 ? 255 : (uint8_t)power, fields |= RS_RADIO_POWER;
  if (uart >= 0)
    want.uart_baud = (uint32_t)uart, fields |= RS_RADIO_UART;
  uint8_t par = 0;
  if (parity && !rs_apc220_parity_parse(parity, &par)) {
    rs_cli_error("--parity %s: say none, even or odd; nothing was written", parity);
    return RS_EXIT_USAGE;
  }
  want.parity = par;
  if (parity)
    fields |= RS_RADIO_PARITY;
  rs_error why;
  if (write && !rs_apc220_check(&want, &why)) {
    rs_cli_error("%s; nothing was written", why.message);
    return RS_EXIT_USAGE;
  }

  RsRadioOptions o = {
      .port = port, .set_line = (RsRadioSetLine)line, .wait_s = (guint)wait_s, .notify = notify};
  g_autoptr(GError) error = NULL;
  rs_apc220_settings s, now;
  if (!write) {
    if (!rs_radio_read(&o, &s, &error)) {
      rs_cli_error("%s", error->message);
      return RS_EXIT_RUNTIME;
    }
    print_settings(port, "", &s);
    return RS_EXIT_OK;
  }
  /* what is not given stays as the radio has it */
  if (!rs_radio_write(&o, &want, fields, &s, &now, &error)) {
    rs_cli_error("%s", error->message);
    return error->code == RS_RADIO_ERROR_BAD_VALUE ? RS_EXIT_USAGE : RS_EXIT_RUNTIME;
  }
  print_settings(port, "was ", &s);
  print_settings(port, "now ", &now);
  printf("radio on %s: written and read back the same\n", port);
  if (now.uart_baud != s.uart_baud)
    printf("its UART now runs at %lu baud: connect rigscope at --baud %lu (and, for the rig's "
           "radio, build the firmware with -Drig_baud=%lu)\n",
           (unsigned long)now.uart_baud, (unsigned long)now.uart_baud,
           (unsigned long)now.uart_baud);
  if (now.freq_khz != s.freq_khz || now.air_bps != s.air_bps)
    printf("set the other radio of the pair to %lu kHz and %lu bps on the air too, or they "
           "will not hear each other\n",
           (unsigned long)now.freq_khz, (unsigned long)now.air_bps);
  return RS_EXIT_OK;
}
