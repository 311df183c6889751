/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The rig's USB adapters by VID:PID and the end of the link each likely is. */
#include "../common/check.h"
#include "rs-port-role.h"

int main(void) {
  const rs_port_kind *k = rs_port_kind_lookup(0x2341, 0x0043);
  CHECK(k && k->role == RS_PORT_ROLE_BOARD);
  CHECK_HAS(k->chip, "Uno R3");
  CHECK_STR(k->hint, "likely the Uno");
  k = rs_port_kind_lookup(0x2341, 0x0001);
  CHECK(k && k->role == RS_PORT_ROLE_BOARD);
  k = rs_port_kind_lookup(0x1a86, 0x7523);
  CHECK(k && k->role == RS_PORT_ROLE_BOARD);
  CHECK_HAS(k->chip, "CH340");
  k = rs_port_kind_lookup(0x10c4, 0xea60);
  CHECK(k && k->role == RS_PORT_ROLE_RADIO);
  CHECK_HAS(k->chip, "APC-220");
  k = rs_port_kind_lookup(0x0403, 0x6001);
  CHECK(k && k->role == RS_PORT_ROLE_EITHER);
  k = rs_port_kind_lookup(0x067b, 0x2303);
  CHECK(k && k->role == RS_PORT_ROLE_RADIO);
  CHECK(rs_port_kind_lookup(0x1d6b, 0x0002) == NULL); /* a hub: not ours */
  CHECK(rs_port_kind_lookup(0x2341, 0x0042) == NULL); /* a Mega 2560 */
  CHECK_STR(rs_port_role_name(RS_PORT_ROLE_RADIO), "radio");
  CHECK_STR(rs_port_role_name(RS_PORT_ROLE_UNKNOWN), "");
  printf("core-port-role: ok\n");
  return 0;
}
