#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The Arduino IDE's build of the sketch, for real: arduino-builder (the IDE
# 1.8's build engine) with arduino-core-avr, board arduino:avr:uno, on a copy
# of the sketch folder alone as a user opens it (after prepare-arduino.sh).
# It must compile with no warning in the sketch's own files at the IDE's
# highest warning level ("All": -Wall -Wextra), fit the 16 KB / 1 KB budget
# as the meson build does (both sizes are printed), and its hex, run in
# rig-sim, must stream the same frames as the meson build's ELF, every one
# in protocol version 2 (the sketch's default, fw_config.h, as meson's:
# the IDE cannot pass meson's size flags, so this is the tight one).
#
# The DECIMAL_DIG define: arduino-core-avr 1.8.7's WString.cpp (C++11) uses
# DECIMAL_DIG from <float.h>, which Debian 12's avr-gcc 5.4 defines for C99
# C only (later GCCs, like the 7.3 the IDE bundles, define it for C++11
# too), so without it the core does not compile. The value given is the
# compiler's own __DECIMAL_DIG__ (9 for the AVR's 32-bit double), what a
# newer float.h would define. The core's String is not linked in: the
# firmware uses no Arduino library.
#
# usage: arduino-builder.sh SOURCE_ROOT AVR_SIZE PYTHON MESON_ELF RIG_SIM SAME_FRAMES
set -eu
root=$1 size=$2 python=$3 meson_elf=$4 rig_sim=$5 same_frames=$6
hardware=/usr/share/arduino/hardware        # arduino-core-avr: boards.txt, the core
builder_dir=/usr/share/arduino-builder      # Debian's platform.txt (ctags, compiler path)
if ! command -v arduino-builder >/dev/null || [ ! -f "$hardware/arduino/avr/boards.txt" ] ||
   ! command -v arduino-ctags >/dev/null; then
  echo "arduino-builder, arduino-core-avr or arduino-ctags is not installed (./dev installs them): skipped"
  exit 77
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
sketch=$tmp/firmware-arduino
cp -r "$root/firmware-arduino" "$sketch"
rm -rf "$sketch/src"
sh "$sketch/prepare-arduino.sh" "$root/proto" >/dev/null
mkdir "$tmp/build"
log=$tmp/build.log
if ! arduino-builder -compile -verbose -hardware "$hardware" -hardware "$builder_dir" \
    -tools "$builder_dir" -fqbn arduino:avr:uno -warnings all \
    -prefs=compiler.cpp.extra_flags=-DDECIMAL_DIG=__DECIMAL_DIG__ \
    -build-path "$tmp/build" "$sketch/firmware-arduino.ino" >"$log" 2>&1; then
  cat "$log"
  echo "error: arduino-builder could not build the sketch (its output is above)" >&2
  exit 1
fi
# the warning level reached the sketch's files (else "no warning" proves nothing)
if ! grep -E 'avr-gcc.* -Wall -Wextra .*rig_main\.c' "$log" >/dev/null; then
  echo "error: rig_main.c was not compiled with the IDE's -Wall -Wextra" >&2
  exit 1
fi
# warnings in the sketch's files (its folder, or the build's copy of it); the
# core's own (arduino-core-avr's new.cpp) are listed but are not ours
ours=$(grep -E "^($sketch|$tmp/build/sketch)/[^:]*:[0-9]+:[0-9]+: warning:" "$log" || true)
core=$(grep -E ': warning:' "$log" | grep -c "^$hardware/" || true)
echo "arduino-builder: $core warning(s) in arduino-core-avr's own files (not the sketch's)"
if [ -n "$ours" ]; then
  printf '%s\n' "$ours"
  echo "error: the sketch compiles with warnings at the IDE's level (above)" >&2
  exit 1
fi
grep -E '^(Sketch uses|Global variables use)' "$log"
hex=$tmp/build/firmware-arduino.ino.hex
elf=$tmp/build/firmware-arduino.ino.elf
[ -s "$hex" ] || { echo "error: no hex in $tmp/build" >&2; exit 1; }
printf 'Arduino IDE build  '
"$python" "$root/firmware-arduino/fw-size.py" "$size" "$elf" --check 16384 1024
printf 'meson build        '
"$python" "$root/firmware-arduino/fw-size.py" "$size" "$meson_elf" --check 16384 1024
# both in rig-sim, still and without noise (the same readings for both), 20 s
for fw in "$meson_elf" "$hex"; do
  "$rig_sim" --firmware "$fw" --speed 0 --duration 20 --no-noise --seed 7 --quiet \
    --capture "$tmp/$(basename "$fw").bin"
done
"$same_frames" "$tmp/$(basename "$meson_elf").bin" "$tmp/$(basename "$hex").bin" --b-version 2
