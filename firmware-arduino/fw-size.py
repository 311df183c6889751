#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Flash and static RAM of the firmware ELF, from avr-size -A.

usage: fw-size.py AVR_SIZE ELF [OUT]            print (and write OUT)
       fw-size.py AVR_SIZE ELF --check FLASH RAM  exit 1 above the limits
Flash is .text + .data (the initial values are stored in flash); static
RAM is .data + .bss + .noinit (the stack uses the rest of the 2 KB).
"""
import subprocess
import sys

FLASH_TOTAL, RAM_TOTAL = 32768, 2048


def sizes(avr_size, elf):
    out = subprocess.run([avr_size, '-A', elf], check=True, capture_output=True, text=True).stdout
    sec = {}
    for line in out.splitlines():
        parts = line.split()
        if len(parts) >= 2 and parts[0].startswith('.') and parts[1].isdigit():
            sec[parts[0]] = int(parts[1])
    flash = sec.get('.text', 0) + sec.get('.data', 0)
    ram = sec.get('.data', 0) + sec.get('.bss', 0) + sec.get('.noinit', 0)
    return flash, ram


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    flash, ram = sizes(argv[1], argv[2])
    line = ('firmware: flash %d B of %d (%.1f %%), static RAM %d B of %d (%.1f %%)'
            % (flash, FLASH_TOTAL, 100.0 * flash / FLASH_TOTAL, ram, RAM_TOTAL, 100.0 * ram / RAM_TOTAL))
    print(line)
    if len(argv) >= 6 and argv[3] == '--check':
        flash_max, ram_max = int(argv[4]), int(argv[5])
        ok = True
        if flash > flash_max:
            print('error: flash %d B is over the budget of %d B' % (flash, flash_max))
            ok = False
        if ram > ram_max:
            print('error: static RAM %d B is over the budget of %d B' % (ram, ram_max))
            ok = False
        sys.exit(0 if ok else 1)
    if len(argv) >= 4:
        with open(argv[3], 'w') as f:
            f.write(line + '\n')


if __name__ == '__main__':
    main(sys.argv)
