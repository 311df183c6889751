#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# End to end: `rigscope --sim` starts the emulated rig, connects, shows
# live telemetry; the window is saved as a PNG and its state printed.
# usage: test-sim.sh RIGSCOPE SCREENSHOT-DIR
set -eu
rigscope=$1
shots=$2
mkdir -p "$shots"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export RIGSCOPE_LINK="$tmp/rig0" RIGSCOPE_DB="$tmp/lib.db"
export RIGSCOPE_DEBUG="quit-after=9,screenshot=$shots/sim-live.png"
out=$("$rigscope" --sim 2>"$tmp/err" || true)
echo "$out"
if echo "$out" | grep -q '^banner: .*\(was not found\|firmware.elf\)'; then
  echo "rig-sim or its firmware is not built: skipped"
  exit 77
fi
echo "$out" | grep -q '^state: live$' || { cat "$tmp/err"; echo "not live"; exit 1; }
# the port chooser shows the link it is connected to, not another port
echo "$out" | grep -q "^port: $tmp/rig0 — emulated rig\$" || { echo "port chooser does not show the emulated rig's link"; exit 1; }
frames=$(echo "$out" | sed -n 's/^frames: \([0-9]*\) ok.*/\1/p')
[ "${frames:-0}" -gt 50 ] || { echo "only ${frames:-0} frames"; exit 1; }
echo "$out" | grep -q '^rig: firmware' || { echo "no STATUS from the rig"; exit 1; }
[ -s "$shots/sim-live.png" ] || { echo "no screenshot"; exit 1; }
# Xvfb's pointer rests at the screen's centre, over the Magnetometer chart:
# a pointer that has not moved reads nothing (a stray time was drawn beside
# that chart's title in every screenshot)
echo "$out" | grep -q '^pointer: none$' || { echo "a chart reads the pointer that never moved"; exit 1; }
# the emulated rig stopped with the window
! pgrep -f "rig-sim .*--link $tmp/rig0" >/dev/null || { echo "rig-sim left running"; exit 1; }
