/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Build-time settings of the rig firmware. The meson build passes the
 * version and the baud rate; the Arduino IDE build uses the fallbacks here
 * (edit RS_BAUD below for a radio set to 19200, RS_FW_PROTO for version 1).
 */
#ifndef FW_CONFIG_H
#define FW_CONFIG_H

#ifndef F_CPU
#define F_CPU 16000000UL
#endif

#ifndef RS_BAUD
#define RS_BAUD 9600UL /* APC-220 default; 19200 is the other supported rate */
#endif

/* The protocol version the rig sends (docs/protocol.md): 2 codes IMU and
 * MAG as differences and carries about 1.4 times the samples of version 1
 * in the same bytes; 1 for a ground station that reads only version 1.
 * The meson build passes it (-Drig_proto, 2 by default); the Arduino IDE's
 * build sends version 2 too (edit the fallback below for version 1). Both
 * fit the 16 KB budget in either version, the IDE's without the meson
 * build's size flags (firmware-arduino/README.md has the sizes). */
#ifndef RS_FW_PROTO
#define RS_FW_PROTO 2
#endif

/* keep equal to the meson project version (tests/firmware checks it) */
#ifndef RS_FW_MAJOR
#define RS_FW_MAJOR 0
#define RS_FW_MINOR 1
#define RS_FW_PATCH 0
#endif

#define FW_TX_RING_SIZE 256u /* power of two; holds the largest frame twice */
#define FW_RX_RING_SIZE 32u  /* uplink bytes waiting for the main loop */
#define FW_RX_FRAME_CAP 32u  /* decoder buffer: CMD frames are <= 18 bytes */

/* Times are unsigned long (UL): int is 16 bits on the AVR. */

/* Per-transfer TWI deadline: a base plus a per-byte allowance (a byte is
 * 22.5 us at 400 kHz; the allowance covers slaves that stretch SCL). */
#define FW_TWI_TIMEOUT_BASE_US 500UL
#define FW_TWI_TIMEOUT_PER_BYTE_US 100UL
/* After a recovery that left a line low, no transfer for this long. */
#define FW_TWI_BACKOFF_US 100000UL

/* HC-SR04: the echo rises a few hundred us after the trigger (some clones
 * ~2.3 ms); without a target it stays high ~38 ms. */
#define FW_SONAR_RISE_TIMEOUT_US 10000UL
#define FW_SONAR_ECHO_TIMEOUT_US 38000UL
/* an echo this close to the timeout is the no-target pulse (4 m, the
 * sensor's range, is a 23.5 ms echo) */
#define FW_SONAR_NO_ECHO_MARGIN_US 500UL

/* Temperature assumed for the speed of sound without a sensor, 0.01 degC */
#define FW_DEFAULT_TEMP_CC 2000

#endif
