#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# End to end: `rigscope --sim` starts the emulated rig, connects, shows
# live telemetry; the window is saved as a PNG and its state printed.
# usage: test-sim.sh RIGSCOPE SCREENSHOT-DIR
# meson defines this test only when it builds rig-sim, and names it and its
# firmware in RS_RIG_SIM and RS_RIG_SIM_FIRMWARE: either missing fails.
set -eu
rigscope=$1
shots=$2
for part in "${RS_RIG_SIM:?meson sets RS_RIG_SIM to the rig-sim it built}" \
  "${RS_RIG_SIM_FIRMWARE:?meson sets RS_RIG_SIM_FIRMWARE to the firmware it built}"; do
  [ -e "$part" ] || { echo "FAIL: $part is not there, though meson built it for this test"; exit 1; }
done
mkdir -p "$shots"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export RIGSCOPE_LINK="$tmp/rig0" RIGSCOPE_DB="$tmp/lib.db"
export RIGSCOPE_DEBUG="quit-after=9,screenshot=$shots/sim-live.png"
out=$("$rigscope" --sim 2>"$tmp/err" || true)
echo "$out"
echo "$out" | grep -q '^state: live$' || { cat "$tmp/err"; echo "FAIL: not live (rig-sim: $RS_RIG_SIM)"; exit 1; }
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
