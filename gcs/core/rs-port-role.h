/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The USB serial adapters of this rig, by VID:PID: what each is and which
 * end of the link it likely is (the Uno itself, for flashing, or the
 * APC-220's adapter, for the live link). Plain C, no I/O.
 */
#ifndef RS_PORT_ROLE_H
#define RS_PORT_ROLE_H

#include <stdint.h>

typedef enum {
  RS_PORT_ROLE_UNKNOWN = 0,
  RS_PORT_ROLE_BOARD, /* an Arduino Uno (or a clone): flash it here */
  RS_PORT_ROLE_RADIO, /* a USB-serial adapter as APC-220 kits come with */
  RS_PORT_ROLE_EITHER /* a chip found on both */
} rs_port_role;

typedef struct {
  uint16_t vid, pid;
  const char *chip; /* "Arduino Uno R3 (ATmega16U2)" */
  rs_port_role role;
  const char *hint; /* "likely the Uno" */
} rs_port_kind;

/* The entry for vid:pid, or NULL for an adapter this rig does not use. */
const rs_port_kind *rs_port_kind_lookup(uint16_t vid, uint16_t pid);
/* "board", "radio", "board or radio", "" */
const char *rs_port_role_name(rs_port_role role);

#endif
