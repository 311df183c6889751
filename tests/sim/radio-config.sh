#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# rigscope-cli radio read|write against rig-sim's emulated APC-220: its
# configuration mode (SET through rig-sim's --radio-set file: a pty has no
# modem lines), values refused before anything is written, and the rates
# written applying to the link (the rig's radio is at 19200 bps on the air,
# the ground's at 9600: nothing arrives until the ground's is set to 19200;
# a new UART rate needs the host at that baud).
# usage: radio-config.sh RIG_SIM RIGSCOPE_CLI
set -u
rig_sim=$1 cli=$2
d=$(mktemp -d)
. "$(dirname "$0")/../cli-expect.sh"
link=$d/rig0 set=$d/set
cleanup() { [ -n "${sim:-}" ] && kill "$sim" 2>/dev/null; wait 2>/dev/null; rm -rf "$d"; }
trap cleanup EXIT
"$rig_sim" --link "$link" --radio-set "$set" --rig-radio 434000,19200,9,auto,none \
  --duration 120 --stats "$d/stats.json" 2>"$d/sim.log" &
sim=$!
for _ in $(seq 600); do [ -e "$link" ] && break; sleep 0.1; done # polled, 60 s at most
[ -e "$link" ] || fail "rig-sim made no link"
# rig-sim has said $1 (on its log) $2 times: it looks at the SET file
# between slices of emulated time, and says what it saw
said() {
  for _ in $(seq 600); do
    [ "$(grep -c "$1" "$d/sim.log")" -ge "$2" ] && return 0
    sleep 0.1
  done
  fail "rig-sim did not say '$1' ($2 times) in 60 s"
}

frames() { # frames a 2 s recording at baud $1 stored
  "$cli" record --port "$link" --baud "$1" --duration 2 --db "$d/lib.db" >"$d/rec" 2>&1
  sed -n 's/^session [0-9]*: \([0-9]*\) frames stored.*/\1/p' "$d/rec"
}

n=$(frames 9600)
[ "$n" = 0 ] || fail "the radios are set apart (9600 / 19200 bps on the air), yet $n frames arrived"

# read, SET held low by hand a second after the command started waiting
# (the scenario: the user's hand comes after the command's prompt)
(sleep 1; touch "$set") &
"$cli" radio read --port "$link" --wait 20 >"$d/out" 2>"$d/err" || { cat "$d/err"; fail "radio read failed"; }
grep -q "hold the radio's SET pin low" "$d/err" || fail "radio read did not say to hold SET low"
grep -q "radio on $link: 434000 kHz, air 9600 bps, power 9 of 9 (20 mW), UART 9600 baud, parity none" \
  "$d/out" || { cat "$d/out"; fail "radio read did not print the ground radio's settings"; }
cat "$d/out"

# refused before anything is written
expect 2 "power 12 is out of range: 0 to 9" "$cli" radio write --port "$link" --power 12
grep -q "nothing was written" "$d/err" || fail "the refusal did not say nothing was written"
expect 2 "air rate 38400 bps is not one the module has" "$cli" radio write --port "$link" --air-rate 38400
expect 2 "frequency 470000 kHz is out of range" "$cli" radio write --port "$link" --frequency-khz 470000
expect 2 "parity" "$cli" radio write --port "$link" --parity mark
expect 2 "write what" "$cli" radio write --port "$link"
# a pty has no RTS: said in words
expect 1 "has no RTS line to drive SET" "$cli" radio write --port "$link" --set-line rts --air-rate 19200

"$cli" radio write --port "$link" --air-rate 19200 >"$d/out" 2>"$d/err" || { cat "$d/err"; fail "radio write failed"; }
cat "$d/out"
grep -q "now 434000 kHz, air 19200 bps" "$d/out" || fail "radio write did not print the new settings"
grep -q "written and read back the same" "$d/out" || fail "radio write did not compare the read-back"
"$cli" radio read --port "$link" --wait 5 >"$d/out" 2>"$d/err" || fail "radio read after write failed"
grep -q "air 19200 bps" "$d/out" || fail "the air rate written was not read back"
rm -f "$set"
said "SET high" 1
n=$(frames 9600)
[ "${n:-0}" -ge 10 ] || { cat "$d/rec"; fail "both radios at 19200 bps on the air, yet only '$n' frames in 2 s"; }
echo "after the write: $n frames in 2 s"

# SET high: the radio is transparent and says nothing
expect 1 "no APC-220 answered on $link within 2 s" "$cli" radio read --port "$link" --wait 2

# a new UART rate: the host must follow it
touch "$set"
said "SET low" 2
"$cli" radio write --port "$link" --uart-baud 19200 >"$d/out" 2>"$d/err" || { cat "$d/err"; fail "uart write failed"; }
grep -q "connect rigscope at --baud 19200" "$d/out" || fail "radio write did not say to change the baud"
rm -f "$set"
said "SET high" 2
n=$(frames 9600)
[ "${n:-0}" = 0 ] || fail "the ground radio's UART is at 19200 baud, yet $n frames arrived at 9600"
n=$(frames 19200)
[ "${n:-0}" -ge 10 ] || fail "at 19200 baud only '$n' frames in 2 s"
echo "UART at 19200: $n frames in 2 s at --baud 19200, 0 at 9600"

kill -INT "$sim"
wait "$sim"
sim=
grep -q '"writes": 2' "$d/stats.json" || { grep apc220 "$d/stats.json"; fail "rig-sim saw other than the two valid writes"; }
grep -q '"ground": "434000,19200,9,19200,none"' "$d/stats.json" || fail "rig-sim's ground radio does not hold what was written"
echo "radio-config: ok"
