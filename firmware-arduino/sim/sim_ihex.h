/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Intel hex images (what the Arduino IDE, avrdude and arduino-core-avr's
 * bootloaders come as) into a flash image. simavr 1.6's own reader stops
 * at record type 03 (start segment address), which Optiboot's hex ends
 * with, so rig-sim reads them itself. Plain C, no I/O but the file.
 */
#ifndef SIM_IHEX_H
#define SIM_IHEX_H

#include <stddef.h>
#include <stdint.h>

/* Reads path into flash (cap bytes, left as it was where the file has no
 * data): 0 with *lo and *hi the first and one past the last address
 * written, -1 with a message in err (bad record, checksum, past cap). */
int sim_ihex_load(const char *path, uint8_t *flash, size_t cap, uint32_t *lo, uint32_t *hi,
                  char *err, size_t errlen);
/* The same from text in memory (line numbers in the messages). */
int sim_ihex_parse(const char *text, uint8_t *flash, size_t cap, uint32_t *lo, uint32_t *hi,
                   char *err, size_t errlen);

#endif
