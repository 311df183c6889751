#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Optiboot for the emulated Uno, built from the source arduino-core-avr
# ships (bootloaders/optiboot/optiboot.c), as its Makefile's atmega328
# target does (115200 baud, 3 LED flashes, .text at 0x7e00, .version at
# 0x7ffe), plus two flags that make Debian 12's avr-gcc 5.4 fit it into the
# Uno's 512-byte boot section. Without them it comes out at 532 bytes, and
# so does the optiboot_atmega328.hex Debian ships (rebuilt from source with
# that compiler): its last 20 bytes lie past the 32 KB flash (0x8000-0x8013)
# and its version word covers two bytes of code, so no chip can hold it
# (avrdude refuses it: "address 0x8010 out of range"). MCU other than
# atmega328p builds the same bootloader with that chip's signature, still at
# the Uno's addresses (a test's wrong board).
# usage: build-optiboot.sh OUT.hex [MCU]
set -eu
out=$1 mcu=${2:-atmega328p}
src=${OPTIBOOT_SRC:-/usr/share/arduino/hardware/arduino/avr/bootloaders/optiboot}
[ -f "$src/optiboot.c" ] || { echo "build-optiboot: no optiboot.c in $src (install arduino-core-avr)" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
avr-gcc -g -Wall -Os -fno-inline-small-functions -fno-split-wide-types -mshort-calls \
  -fno-move-loop-invariants -fno-tree-scev-cprop \
  -mmcu="$mcu" -DF_CPU=16000000L -DLED_START_FLASHES=3 -DBAUD_RATE=115200 \
  -I"$src" -c "$src/optiboot.c" -o "$tmp/optiboot.o"
avr-gcc -mmcu="$mcu" -Wl,--section-start=.text=0x7e00 -Wl,--section-start=.version=0x7ffe \
  -Wl,--relax -Wl,--gc-sections -nostartfiles -nostdlib -o "$tmp/optiboot.elf" "$tmp/optiboot.o"
text=$(avr-size -A "$tmp/optiboot.elf" | awk '$1 == ".text" {print $2}')
if [ "$text" -gt 510 ]; then
  echo "build-optiboot: .text is $text bytes, more than the 510 before the version word" >&2
  exit 1
fi
avr-objcopy -j .text -j .data -j .version --set-section-flags .version=alloc,load -O ihex \
  "$tmp/optiboot.elf" "$out"
echo "build-optiboot: $out, $text bytes of code for $mcu"
