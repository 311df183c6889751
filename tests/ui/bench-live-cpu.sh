#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# CPU use of the application while live: `rigscope --sim` on the emulated
# rig (tumble, default rates), the rigscope process's user + system time
# (GTK, its GL renderer's threads, the charts, the estimator; not rig-sim,
# not the X server) from 10 s to 40 s after start, in % of one core.
# usage (under xvfb-run): bench-live-cpu.sh RIGSCOPE
set -eu
rigscope=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export RIGSCOPE_LINK="$tmp/rig0" RIGSCOPE_DB="$tmp/lib.db"
export RIGSCOPE_DEBUG="quit-after=42,screenshot=$tmp/live.png"
"$rigscope" --sim >"$tmp/out" 2>"$tmp/err" &
pid=$!
ticks() { awk '{print $14 + $15}' "/proc/$1/stat"; }
sleep 10
a=$(ticks "$pid")
sim=$(pgrep -f "rig-sim .*--link $tmp/rig0" | head -1 || true)
[ -n "$sim" ] && sa=$(ticks "$sim")
sleep 30
b=$(ticks "$pid")
[ -n "$sim" ] && sb=$(ticks "$sim")
wait "$pid" || true
grep -q '^state: live$' "$tmp/out" || { cat "$tmp/out" "$tmp/err"; echo "rigscope was not live"; exit 1; }
hz=$(getconf CLK_TCK)
grep -E '^(frames|renderer|frames painted):' "$tmp/out"
awk -v a="$a" -v b="$b" -v hz="$hz" 'BEGIN { printf "rigscope while live: %.1f %% of one core (30 s)\n", (b - a) * 100 / hz / 30 }'
[ -n "$sim" ] && awk -v a="$sa" -v b="$sb" -v hz="$hz" 'BEGIN { printf "rig-sim (the emulated rig, real time): %.1f %% of one core\n", (b - a) * 100 / hz / 30 }'
echo "machine load average: $(cut -d' ' -f1 /proc/loadavg) on $(nproc) cores"
