/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rigscope-cli ports: the serial ports of this machine. */
#include <stdio.h>

#include "cli.h"
#include "rs-port-role.h"
#include "rs-serial.h"

int rs_cli_ports(int argc, char **argv) {
  gboolean ok = rs_cli_parse_options(
      &argc, &argv, "- list serial ports", NULL,
      "Lists the serial ports libserialport sees, with the USB description, VID:PID,\n"
      "what this rig's adapters likely are (the Uno, to flash; the APC-220's adapter,\n"
      "for the link) and the serial number (record matches it to find an adapter again\n"
      "when it comes back under another name). Pseudo-terminals (the emulated\n"
      "board's --link path, socat bridges) are not listed: give their path to record.");
  if (!ok)
    return RS_EXIT_USAGE;
  if (!rs_cli_no_arguments(argc, argv))
    return RS_EXIT_USAGE;
  g_autoptr(GError) error = NULL;
  g_autoptr(GPtrArray) ports = rs_serial_list_ports(&error);
  if (!ports) {
    rs_cli_error("%s", error->message);
    return RS_EXIT_RUNTIME;
  }
  if (ports->len == 0) {
    printf("no serial ports found (plug in the adapter; for the emulated board use its "
           "--link path, e.g. /tmp/rig0)\n");
    return RS_EXIT_OK;
  }
  printf("%-20s %-9s %-28s %-16s %s\n", "PORT", "VID:PID", "LIKELY", "SERIAL", "DESCRIPTION");
  for (guint i = 0; i < ports->len; i++) {
    const RsPortInfo *p = ports->pdata[i];
    char ids[16] = "-";
    const rs_port_kind *k = p->usb ? rs_port_kind_lookup(p->vid, p->pid) : NULL;
    if (p->usb)
      g_snprintf(ids, sizeof ids, "%04x:%04x", p->vid, p->pid);
    printf("%-20s %-9s %-28s %-16s %s%s%s\n", p->path, ids, k ? k->hint : "-",
           p->usb_serial ? p->usb_serial : "-",
           p->description ? p->description : (k ? k->chip : "-"), p->manufacturer ? ", " : "",
           p->manufacturer ? p->manufacturer : "");
  }
  return RS_EXIT_OK;
}
