#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Where the rig is, on the emulated rig: its field set to the World
# Magnetic Model's at a place (Sydney: 12.8 deg east, dip -64 deg), a
# session recorded there with --location stores it; calibrate mag checks
# the field and the dip against the Earth's (accepted there, refused with
# the reasons at the wrong place, the range only without one); heading and
# model give true north from the location without --declination, and stay
# magnetic (saying so) without one.
#   cli-location-sim.sh CLI RIG-SIM SCRATCH-DIR
set -u
cli=$1 sim=$2 d=$3
mkdir -p "$d" || exit 1
. "$(dirname "$0")/../cli-expect.sh"
unset RIGSCOPE_LOCATION RIGSCOPE_WMM
rm -f "$d"/l.db* "$d"/*.bin
here=-33.9,151.2 wrong=64.1,-21.9

# the Earth's field there today, as the emulated rig's
"$cli" field --location $here --json > "$d/field.json" || fail "field: exit $?"
F=$(awk '/"total_nT"/ { gsub(/[^0-9.e+-]/, "", $2); print $2 / 1000 }' "$d/field.json")
I=$(json_num inclination_deg "$d/field.json")
D=$(json_num declination_deg "$d/field.json")
field="--field-ut $F --incl-deg $I --decl-deg $D --accel-bias-mg 0,0,0"
echo "the emulated rig at $here: $F uT, dip $I deg, declination $D deg"

# calibrations against the Earth there, elsewhere, and nowhere
sim --scenario tumble --turn-back-s 90 $field --speed 0 --duration 182 --capture "$d/tumble.bin" --quiet &&
  "$cli" import "$d/tumble.bin" --db "$d/l.db" > /dev/null || fail "emulated tumble"
"$cli" calibrate mag --session last --db "$d/l.db" --location $here --output "$d/mag.json" > "$d/here.txt" ||
  { cat "$d/here.txt"; fail "calibrated where the rig is: exit $?"; }
grep "Earth's here" "$d/here.txt"
grep -q "checked against the Earth's field here" "$d/here.txt" || fail "no note of the Earth's field"
expect 1 "above the Earth's here" "$cli" calibrate mag --session last --db "$d/l.db" --location $wrong
grep -q "the dip between the calibrated field and gravity is -6[0-9].[0-9]°, the Earth's here is 75" "$d/err" ||
  fail "no dip reason: $(cat "$d/err")"
"$cli" calibrate mag --session last --db "$d/l.db" > "$d/nowhere.txt" || fail "no location: exit $?"
grep -q "no location" "$d/nowhere.txt" || fail "no location: not said"
echo "calibration: accepted at its place, refused elsewhere with the reasons, the range alone without one"

# a live session recorded with the location, the rig still at 100 deg true
sim --scenario static --heading-deg 100 --roll-deg 10 $field --speed 2 --duration 16 \
  --link "$d/pty" --truth "$d/still-truth.csv" --quiet > /dev/null 2>&1 &
spid=$!
for _ in $(seq 300); do [ -e "$d/pty" ] && break; sleep 0.2; done # polled, 60 s at most
[ -e "$d/pty" ] || fail "rig-sim made no link in 60 s"
"$cli" record --port "$d/pty" --db "$d/l.db" --duration 5 --location $here -q > /dev/null 2>&1
rec=$?
wait "$spid" 2> /dev/null # its truth file whole
[ $rec -eq 0 ] || fail "record with --location: exit $rec"
"$cli" info last --db "$d/l.db" > "$d/info.txt" || fail "info: exit $?"
grep "^  location" "$d/info.txt"
grep -q "location  *33.9000° S, 151.2000° E" "$d/info.txt" || fail "the location was not stored"
"$cli" info last --db "$d/l.db" --json | grep -q '"lat_deg": -33.9' || fail "info --json location"

# heading: true north from the location, magnetic without one
"$cli" export last --db "$d/l.db" --csv "$d/still.csv" 2> /dev/null || fail "export"
"$cli" heading --calib "$d/mag.json" --input "$d/still.csv" --location $here > "$d/h.csv" 2> "$d/h.err" ||
  fail "heading --location: exit $?"
grep -q "true north: declination +12" "$d/h.err" || fail "heading did not say the declination: $(cat "$d/h.err")"
awk -F, 'NR > 1 && $2 != "" { e = $2 - 100; s += e; n++ } END { printf "still rig at 100 deg true: heading %.2f deg\n", 100 + s / n
  exit !(n > 20 && s / n < 1.5 && s / n > -1.5) }' "$d/h.csv" || fail "true heading"
"$cli" heading --calib "$d/mag.json" --input "$d/still.csv" > "$d/m.csv" 2> "$d/m.err" || fail "heading: exit $?"
grep -q "no location: heading_deg is magnetic" "$d/m.err" || fail "heading without a location did not say so"
awk -F, 'NR > 1 && $2 != "" && $2 != $3 { bad++ } END { exit bad > 0 }' "$d/m.csv" || fail "magnetic heading_deg"

# model: the session's location gives true north against the truth
"$cli" model --session last --db "$d/l.db" --calib "$d/mag.json" --filter accmag --truth "$d/still-truth.csv" \
  --truth-shift auto --json > "$d/model.json" 2> "$d/model.err" || { cat "$d/model.err"; fail "model: exit $?"; }
grep -q "compared in true north: declination +12" "$d/model.err" || fail "model: no declination: $(cat "$d/model.err")"
"$cli" model --session last --db "$d/l.db" --calib "$d/mag.json" --filter accmag --truth "$d/still-truth.csv" \
  --truth-shift auto --declination-deg 0 --json > "$d/model0.json" 2> /dev/null || fail "model --declination-deg 0"
h=$(truth_heading "$d/model.json") h0=$(truth_heading "$d/model0.json")
printf 'model against the truth: heading %.2f deg with the location, %.2f deg compared in magnetic north\n' "$h" "$h0"
awk -v a="$h" -v b="$h0" 'BEGIN { exit !(a < 1.5 && b > 10) }' || fail "model heading $h / $h0"
echo "location on the emulated rig: all checks passed"
