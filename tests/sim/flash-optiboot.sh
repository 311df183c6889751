#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Flashing end to end without hardware: rig-sim runs Optiboot (built from
# arduino-core-avr's source by build-optiboot.sh, since the hex Debian
# ships does not fit a chip) in the emulated Uno's boot section with the
# application flash erased; rigscope-cli flash writes the firmware through
# it with avrdude, verifies, and the new firmware answers IDENTIFY; the
# board then streams. Then the failures, each in words: the shipped hex
# refused with the reason, rigscope holding the port, the wrong board (an
# ATmega168's signature), a flash cell that does not take the write,
# avrdude missing.
# usage: flash-optiboot.sh RIG_SIM RIGSCOPE_CLI FIRMWARE_HEX BUILD_OPTIBOOT
set -u
rig_sim=$1 cli=$2 hex=$3 build_optiboot=$4
command -v avrdude >/dev/null || { echo "avrdude is not installed (./dev installs it): skipped"; exit 77; }
[ -f /usr/share/arduino/hardware/arduino/avr/bootloaders/optiboot/optiboot.c ] ||
  { echo "arduino-core-avr is not installed (./dev installs it): skipped"; exit 77; }
d=$(mktemp -d)
. "$(dirname "$0")/../cli-expect.sh"
cleanup() { for p in ${sims:-}; do kill "$p" 2>/dev/null; done; wait 2>/dev/null; rm -rf "$d"; }
trap cleanup EXIT
sims=

sh "$build_optiboot" "$d/optiboot328.hex" || fail "Optiboot did not build"
sh "$build_optiboot" "$d/optiboot168.hex" atmega168 >/dev/null || fail "Optiboot (168) did not build"

# the hex Debian ships: refused, with the reason
shipped=/usr/share/arduino/hardware/arduino/avr/bootloaders/optiboot/optiboot_atmega328.hex
if [ -f "$shipped" ] && grep -q '^:10800000' "$shipped"; then
  expect 1 "532 bytes, over the Uno's 512-byte boot section" "$rig_sim" --bootloader "$shipped" --duration 1
fi

start_uno() { # start_uno NAME BOOTLOADER [rig-sim options]: the link in $link
  name=$1 boot=$2
  shift 2
  link=$d/$name
  "$rig_sim" --bootloader "$boot" --link "$link" --duration 300 "$@" 2>"$d/$name.log" &
  sims="$sims $!"
  for _ in $(seq 600); do [ -e "$link" ] && break; sleep 0.1; done # polled, 60 s at most
  [ -e "$link" ] || fail "rig-sim made no link for $name"
}

start_uno uno "$d/optiboot328.hex" --stats "$d/uno.json"
uno=$link
uno_pid=${sims##* }
"$cli" flash --port "$uno" --hex "$hex" >"$d/out" 2>"$d/err" || { cat "$d/out" "$d/err"; fail "flash failed"; }
cat "$d/out"
grep -q "writing 100 %" "$d/out" || fail "flash showed no write progress"
grep -q "verifying 100 %" "$d/out" || fail "flash showed no verification"
grep -q "flashed, verified, and the rig answers: rigscope-fw 0.1.0 m328p uart 9600" "$d/out" ||
  fail "the new firmware's IDENTIFY answer was not checked"
# the board runs what was written: it streams
"$cli" record --port "$uno" --duration 3 --db "$d/lib.db" >"$d/rec" 2>&1
n=$(sed -n 's/^session [0-9]*: \([0-9]*\) frames stored.*/\1/p' "$d/rec")
[ "${n:-0}" -ge 20 ] || { cat "$d/rec"; fail "the flashed board streamed only '$n' frames in 3 s"; }
echo "after flashing: $n frames in 3 s"

# rigscope connected to the port: disconnect first (the recorder runs until
# it is stopped; rig-sim logs each opening of the port, the auto-reset)
opened=$(grep -c "the port was opened" "$d/uno.log")
"$cli" record --port "$uno" --duration 120 --db "$d/lib.db" >/dev/null 2>&1 &
rec=$!
for _ in $(seq 600); do
  [ "$(grep -c "the port was opened" "$d/uno.log")" -gt "$opened" ] && break
  sleep 0.1
done
[ "$(grep -c "the port was opened" "$d/uno.log")" -gt "$opened" ] || fail "the recorder did not open $uno"
expect 1 "is in use (rigscope connected to it" "$cli" flash --port "$uno" --hex "$hex"
kill -INT "$rec"
wait "$rec"

# the wrong board
start_uno m168 "$d/optiboot168.hex"
expect 1 "is not an Arduino Uno (ATmega328P, signature 0x1e950f): it says 0x1e9406" \
  "$cli" flash --port "$link" --hex "$hex"

# a flash cell that keeps reading 0xFF
start_uno worn "$d/optiboot328.hex" --flash-stuck 0x0000
expect 1 "verification failed" "$cli" flash --port "$link" --hex "$hex"

# avrdude not there
expect 1 "avrdude is not installed" env PATH=/nonexistent "$cli" flash --port "$uno" --hex "$hex"
# nothing to flash
expect 1 "is not an Intel hex file" "$cli" flash --port "$uno" --hex "$d/uno.log"

kill -INT "$uno_pid"
wait "$uno_pid"
echo "flash-optiboot: ok"
