/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-port-role.h"

#include <stddef.h>

/* The Uno enumerates through its own USB chip (2341:0043 on the R3's
 * ATmega16U2, 2341:0001 on the first Uno's 8U2); clones use a CH340.
 * APC-220 kits come with a CP2102 adapter; FTDI and PL2303 adapters are
 * common for the radio too, and FTDI for older Arduinos. */
static const rs_port_kind kinds[] = {
    {0x2341, 0x0043, "Arduino Uno R3 (ATmega16U2)", RS_PORT_ROLE_BOARD, "likely the Uno"},
    {0x2341, 0x0001, "Arduino Uno (ATmega8U2)", RS_PORT_ROLE_BOARD, "likely the Uno"},
    {0x2a03, 0x0043, "Arduino Uno R3 (arduino.org)", RS_PORT_ROLE_BOARD, "likely the Uno"},
    {0x1a86, 0x7523, "CH340 (Uno clones)", RS_PORT_ROLE_BOARD, "likely an Uno clone"},
    {0x10c4, 0xea60, "CP210x (APC-220 USB adapters)", RS_PORT_ROLE_RADIO,
     "likely the radio's adapter"},
    {0x0403, 0x6001, "FTDI FT232R", RS_PORT_ROLE_EITHER,
     "a radio adapter, or an FTDI-based Arduino"},
    {0x067b, 0x2303, "Prolific PL2303", RS_PORT_ROLE_RADIO, "likely a radio adapter"},
};

const rs_port_kind *rs_port_kind_lookup(uint16_t vid, uint16_t pid) {
  for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++)
    if (kinds[i].vid == vid && kinds[i].pid == pid)
      return &kinds[i];
  return NULL;
}

const char *rs_port_role_name(rs_port_role role) {
  switch (role) {
  case RS_PORT_ROLE_BOARD: return "board";
  case RS_PORT_ROLE_RADIO: return "radio";
  case RS_PORT_ROLE_EITHER: return "board or radio";
  default: return "";
  }
}
