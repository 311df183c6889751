#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The Arduino IDE build, imitated: the sketch folder alone (its root files
# and src/, nothing else on the include path), the proto sources copied in
# by prepare-arduino.sh, the IDE's compiler flags (-DARDUINO, -flto), no
# simavr headers. It must compile, link and fit the Uno (32256 B of flash
# next to Optiboot; the 16 KB budget is the meson build's, whose
# -mcall-prologues and -mstrict-X the IDE does not use), static RAM within
# the same 1 KB. The
# .ino itself needs the Arduino core and is not compiled here: it holds
# only a comment.
# usage: arduino-layout.sh AVR_GCC AVR_SIZE PYTHON SOURCE_ROOT
set -eu
gcc=$1 size=$2 python=$3 root=$4
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
sketch=$tmp/firmware-arduino
mkdir -p "$sketch"
cp "$root"/firmware-arduino/*.c "$root"/firmware-arduino/*.h "$root"/firmware-arduino/*.ino \
   "$root"/firmware-arduino/prepare-arduino.sh "$sketch"/
sh "$sketch/prepare-arduino.sh" "$root/proto" >/dev/null
if grep -v '^ *\*\|^/\*\|^ *$' "$sketch/firmware-arduino.ino" | grep -q .; then
  echo "firmware-arduino.ino holds code: this check would not cover it" >&2
  exit 1
fi
flags="-c -g -Os -w -std=gnu11 -ffunction-sections -fdata-sections -MMD -flto -fno-fat-lto-objects
  -mmcu=atmega328p -DF_CPU=16000000L -DARDUINO=10819 -DARDUINO_AVR_UNO -DARDUINO_ARCH_AVR"
objs=
for src in "$sketch"/*.c "$sketch"/src/proto/*.c; do
  obj=$tmp/$(basename "$src").o
  # shellcheck disable=SC2086
  "$gcc" $flags "$src" -o "$obj"
  objs="$objs $obj"
done
# shellcheck disable=SC2086
"$gcc" -w -Os -g -flto -fuse-linker-plugin -Wl,--gc-sections -mmcu=atmega328p -o "$tmp/sketch.elf" $objs -lm
"$python" "$root/firmware-arduino/fw-size.py" "$size" "$tmp/sketch.elf" --check 32256 1024
